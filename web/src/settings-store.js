// The user's settings (keypose thresholds, metronome) kept in localStorage, so a reload keeps what was set.
// A stored value that no longer fits (an old version, a hand edit) is ignored, never fatal.
import { DEFAULT_KEYPOSE_OPTIONS, StateEvent } from './app-state.js';

const KEY = 'keypose-studio.settings.v1';

/**
 * @param {Storage} [storage]
 * @returns {Record<string, unknown>}
 */
export function loadSettings(storage = localStorage) {
  try {
    const stored = JSON.parse(storage.getItem(KEY) ?? '{}');
    return stored && typeof stored === 'object' ? stored : {};
  } catch {
    return {};
  }
}

/** @param {Record<string, unknown>} changes @param {Storage} [storage] */
export function saveSettings(changes, storage = localStorage) {
  try {
    storage.setItem(KEY, JSON.stringify({ ...loadSettings(storage), ...changes }));
  } catch {
    // Storage full or disabled (private mode): the settings still apply for this visit.
  }
}

/**
 * Only the known keypose options, each of the default's type.
 * @param {unknown} stored
 * @returns {import('./core/boundary').KeyposeOptions}
 */
export function validKeyposeOptions(stored) {
  /** @type {Record<string, unknown>} */
  const options = {};
  const given = /** @type {Record<string, unknown> | null | undefined} */ (stored && typeof stored === 'object' ? stored : null);
  for (const [name, fallback] of Object.entries(DEFAULT_KEYPOSE_OPTIONS)) {
    const value = given?.[name];
    if (typeof value === typeof fallback && (typeof value !== 'number' || Number.isFinite(value))) options[name] = value;
  }
  return /** @type {import('./core/boundary').KeyposeOptions} each checked above */ (options);
}

/**
 * Restores the stored keypose options into the state and stores every later change.
 * @param {import('./app-state.js').AppState} state
 */
export function persistKeyposeOptions(state) {
  state.setKeyposeOptions(validKeyposeOptions(loadSettings().keyposeOptions));
  state.on(StateEvent.KEYPOSE_OPTIONS, () => saveSettings({ keyposeOptions: state.keyposeOptions }));
}
