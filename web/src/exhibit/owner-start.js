// Every visitor starts from the owner's choices: the keypose settings, the view tab, the eigen dimensions, the
// language, the camera, the first performer at the start of the dance at normal speed, no message left. Applied when the exhibit opens and at
// every idle reset, so nothing a visitor changed is left for the next one.
import { DEFAULT_KEYPOSE_OPTIONS } from '../app-state.js';
import { language, setLanguage } from '../i18n/i18n.js';
import { validKeyposeOptions } from '../settings-store.js';

/**
 * @param {{state: import('../app-state.js').AppState, player: import('../audio/player.js').Player,
 *   stage: import('../view/stage-view.js').StageView, viewTabs: {show: (name: string) => void}, panel: {setDims: (d: number) => void}}} context
 * @param {import('./exhibit-settings.js').ExhibitStart} start the owner's stored
 *   start (exhibit-settings.js)
 * @param {string} openedIn the language the page opened in (the owner's when the start names none)
 */
export function applyOwnerStart({ state, player, stage, viewTabs, panel }, start, openedIn) {
  const ownerLanguage = start.language ?? openedIn;
  if (language() !== ownerLanguage) setLanguage(ownerLanguage);
  for (const m of [...state.messages]) state.dismiss(m.id);
  if (state.playing) player.pause();
  player.setSpeed(1);
  const options = { ...DEFAULT_KEYPOSE_OPTIONS, ...validKeyposeOptions(start.keyposeOptions) };
  const changed = /** @type {(keyof typeof options)[]} */ (Object.keys(options)).some((k) => options[k] !== state.keyposeOptions[k]);
  if (changed) state.setKeyposeOptions(options);
  if (state.takes.length && state.selectedTakeId !== state.takes[0].id) state.select(state.takes[0].id);
  if (state.compareTakeId !== null) state.setCompare(null);
  player.seek(0);
  panel.setDims(start.dims);
  viewTabs.show(start.tab);
  stage.frameAll();
}

/**
 * What is on screen now as a start the owner can store.
 * @param {{state: import('../app-state.js').AppState, panel: {dims: () => number}}} context
 * @returns {import('./exhibit-settings.js').ExhibitStart}
 */
export function currentStart({ state, panel }) {
  const pressed = /** @type {HTMLElement | null} a view tab button */ (document.querySelector('.view-tabs [aria-pressed="true"]'));
  const tab = pressed?.dataset.view ?? 'studio';
  return { tab, dims: panel.dims(), keyposeOptions: { ...state.keyposeOptions }, language: language() };
}
