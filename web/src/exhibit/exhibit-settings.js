// The exhibit's owner settings, kept in this browser's localStorage: whether the studio opens as an exhibit, the
// idle time, the owner PIN, whether visitors may open files, and what every visitor starts from (the view tab, the
// eigen dimensions, the keypose settings, the language). Only the owner writes them (behind the PIN); a visitor's changes live
// in the page and are gone at the idle reset and at a reload. A stored value that does not fit is ignored.

import { LANGUAGES } from '../i18n/catalogues.js';

const KEY = 'keypose-studio.exhibit.v1';
export const EXHIBIT_TABS = Object.freeze(['studio', 'lowdim']);
export const MIN_OWNER_IDLE_SECONDS = 10;

export const EXHIBIT_DEFAULTS = Object.freeze({
  enabled: false,      // open the studio as an exhibit without ?exhibit=1
  idleSeconds: 90,     // without a touch this long, the exhibit resets and its attract loop plays
  pin: '0000',         // the owner PIN (the study kiosk's default); keeps visitors out, not a secret store
  allowFiles: false,   // whether visitors see "Open files…" and may drop files
  // language null: the one the page opened in (the owner's stored choice, else the browser's)
  start: Object.freeze({ tab: 'studio', dims: 3, keyposeOptions: Object.freeze({}), language: null }),
});

const isPin = (/** @type {unknown} */ v) => typeof v === 'string' && /^[0-9]{4,8}$/.test(v);
const isDims = (/** @type {unknown} */ v) => Number.isInteger(v) && /** @type {number} */ (v) >= 1 && /** @type {number} */ (v) <= 6;

/**
 * @typedef {{tab: string, dims: number, keyposeOptions: Record<string, unknown>, language: string | null}} ExhibitStart
 * @typedef {{enabled: boolean, idleSeconds: number, pin: string, allowFiles: boolean, start: ExhibitStart}} ExhibitSettings
 */

/**
 * Only the known fields, each checked; anything else falls back to the default.
 * @param {any} stored parsed JSON from localStorage, of any shape (each field is checked below)
 * @returns {ExhibitSettings}
 */
export function validExhibitSettings(stored) {
  const s = stored && typeof stored === 'object' ? stored : {};
  const start = s.start && typeof s.start === 'object' ? s.start : {};
  return {
    enabled: typeof s.enabled === 'boolean' ? s.enabled : EXHIBIT_DEFAULTS.enabled,
    idleSeconds: Number.isInteger(s.idleSeconds) && s.idleSeconds >= MIN_OWNER_IDLE_SECONDS ? s.idleSeconds : EXHIBIT_DEFAULTS.idleSeconds,
    pin: isPin(s.pin) ? s.pin : EXHIBIT_DEFAULTS.pin,
    allowFiles: typeof s.allowFiles === 'boolean' ? s.allowFiles : EXHIBIT_DEFAULTS.allowFiles,
    start: {
      tab: EXHIBIT_TABS.includes(start.tab) ? start.tab : EXHIBIT_DEFAULTS.start.tab,
      dims: isDims(start.dims) ? start.dims : EXHIBIT_DEFAULTS.start.dims,
      keyposeOptions: start.keyposeOptions && typeof start.keyposeOptions === 'object' ? { ...start.keyposeOptions } : {},
      language: LANGUAGES.includes(start.language) ? start.language : EXHIBIT_DEFAULTS.start.language,
    },
  };
}

export function loadExhibitSettings(storage = globalThis.localStorage) {
  try {
    return validExhibitSettings(JSON.parse(storage?.getItem(KEY) ?? '{}'));
  } catch {
    return validExhibitSettings({});
  }
}

/** Stores the owner's settings; returns false when the browser refused (they still apply until a reload). */
/** @param {ExhibitSettings} settings */
export function saveExhibitSettings(settings, storage = globalThis.localStorage) {
  try {
    storage.setItem(KEY, JSON.stringify(validExhibitSettings(settings)));
    return true;
  } catch {
    return false;
  }
}

/**
 * Whether this page is an exhibit and its idle time: ?exhibit=1 opens one (?exhibit=0 the plain studio even where the
 * owner enabled it), ?idle=N sets the idle seconds for this visit (to try it out, and for the tests).
 * @param {URLSearchParams} params
 * @param {ReturnType<typeof validExhibitSettings>} settings
 * @returns {{on: boolean, idleSeconds: number}}
 */
export function exhibitFromUrl(params, settings) {
  const asked = params.get('exhibit');
  const on = asked === '1' || (asked !== '0' && settings.enabled);
  const idle = Number(params.get('idle'));
  return { on, idleSeconds: params.has('idle') && Number.isFinite(idle) && idle >= 1 ? idle : settings.idleSeconds };
}
