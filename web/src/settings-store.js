// The user's settings (keypose thresholds, metronome) kept in localStorage, so a reload keeps what was set.
// A stored value that no longer fits (an old version, a hand edit) is ignored, never fatal.
import { DEFAULT_KEYPOSE_OPTIONS, StateEvent } from './app-state.js';

const KEY = 'keypose-studio.settings.v1';

export function loadSettings(storage = localStorage) {
  try {
    const stored = JSON.parse(storage.getItem(KEY) ?? '{}');
    return stored && typeof stored === 'object' ? stored : {};
  } catch {
    return {};
  }
}

export function saveSettings(changes, storage = localStorage) {
  try {
    storage.setItem(KEY, JSON.stringify({ ...loadSettings(storage), ...changes }));
  } catch {
    // Storage full or disabled (private mode): the settings still apply for this visit.
  }
}

/** Only the known keypose options, each of the default's type. */
export function validKeyposeOptions(stored) {
  const options = {};
  for (const [name, fallback] of Object.entries(DEFAULT_KEYPOSE_OPTIONS)) {
    const value = stored?.[name];
    if (typeof value === typeof fallback && (typeof value !== 'number' || Number.isFinite(value))) options[name] = value;
  }
  return options;
}

/** Restores the stored keypose options into the state and stores every later change. */
export function persistKeyposeOptions(state) {
  state.setKeyposeOptions(validKeyposeOptions(loadSettings().keyposeOptions));
  state.on(StateEvent.KEYPOSE_OPTIONS, () => saveSettings({ keyposeOptions: state.keyposeOptions }));
}
