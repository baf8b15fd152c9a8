// The one i18n layer (i18next): every visible string of the studio, the study page and the exhibit is looked
// up here by "namespace:key". The language is the one the user chose (kept in localStorage), else the browser's;
// English is the fallback for a key a catalogue lacks. `<html lang>` follows the language.
import i18next from 'i18next';
import { CATALOGUES, LANGUAGES } from './catalogues.js';

const STORAGE_KEY = 'keypose.language';
const listeners = new Set();
let remembering = true;

/** The first of the browser's languages that we have a catalogue for, else English. */
export function preferredLanguage(stored = safeStored(), browserLanguages = globalThis.navigator?.languages ?? []) {
  for (const tag of [stored, ...browserLanguages]) {
    const base = String(tag ?? '').toLowerCase().split('-')[0];
    if (LANGUAGES.includes(base)) return base;
  }
  return 'en';
}

function safeStored() {
  try {
    return globalThis.localStorage?.getItem(STORAGE_KEY) ?? null;
  } catch {
    return null;  // storage blocked (private mode, sandboxed frame): the browser's language decides
  }
}

i18next.init(/** @type {import('i18next').InitOptions} */ ({
  resources: CATALOGUES,
  lng: preferredLanguage(),
  fallbackLng: 'en',
  ns: Object.keys(CATALOGUES.en),
  defaultNS: 'common',
  interpolation: { escapeValue: false },  // strings are set with textContent, never as HTML
  initAsync: false,
  showSupportNotice: false,  // i18next's console notice (an option its type file does not list yet)
}));
syncDocumentLanguage();

/**
 * The string of `key` ("namespace:key") in the current language, with {{placeholders}} filled from `values`.
 * @param {string} key
 * @param {Record<string, unknown>} [values]
 * @returns {string}
 */
export function t(key, values) {
  return /** @type {string} */ (i18next.t(key, values));
}

/** The current language's code ("en", "ja"). */
export function language() {
  return i18next.language;
}

/**
 * Switch the language, remember the choice, retranslate the marked elements and tell the views.
 * @param {string} code one of LANGUAGES
 */
export async function setLanguage(code) {
  if (!LANGUAGES.includes(code)) throw new Error(`unknown language "${code}"; have ${LANGUAGES.join(', ')}`);
  await i18next.changeLanguage(code);
  try {
    if (remembering) globalThis.localStorage?.setItem(STORAGE_KEY, code);
  } catch {
    // not remembered across reloads where storage is blocked; the switch still applies now
  }
  syncDocumentLanguage();
  if (globalThis.document) translateElements(globalThis.document);
  for (const listener of listeners) listener(code);
}

/**
 * Whether a switch is remembered for the next page load (yes by default). An exhibit turns it off: a visitor's
 * language lasts until the idle reset and never becomes the next visitor's (or the owner's) start.
 * @param {boolean} on
 */
export function rememberLanguageChoices(on) {
  remembering = on;
}

/** Forget the stored choice (for a kiosk's next visitor): after a reload the browser's language applies again. */
export function forgetLanguageChoice() {
  try {
    globalThis.localStorage?.removeItem(STORAGE_KEY);
  } catch {
    // nothing was stored where storage is blocked
  }
}

/**
 * Call `listener(code)` after every language switch (views redraw their own text); returns an unsubscribe.
 * @param {(code: string) => void} listener
 */
export function onLanguageChanged(listener) {
  listeners.add(listener);
  return () => listeners.delete(listener);
}

// Static markup names its strings in attributes: data-i18n (text), data-i18n-title, data-i18n-aria-label,
// data-i18n-placeholder. Elements made in code use localize() below.
const ATTRIBUTES = [['i18nTitle', 'title'], ['i18nAriaLabel', 'aria-label'], ['i18nPlaceholder', 'placeholder']];

/**
 * Translate every marked element under `root` (the document at start-up and after each switch).
 * @param {ParentNode} root
 */
export function translateElements(root) {
  /** @type {NodeListOf<HTMLElement>} the marked elements are HTML ones */
  const marked = root.querySelectorAll('[data-i18n], [data-i18n-title], [data-i18n-aria-label], [data-i18n-placeholder]');
  for (const element of marked) {
    if (element.dataset.i18n) element.textContent = t(element.dataset.i18n);
    for (const [dataName, attribute] of ATTRIBUTES) {
      if (element.dataset[dataName]) element.setAttribute(attribute, t(element.dataset[dataName]));
    }
  }
}

/**
 * Mark an element made in code so it is translated now and after every switch: `text` is the key of its text,
 * `title`/`ariaLabel`/`placeholder` the keys of those attributes. Returns the element.
 * @template {HTMLElement} E
 * @param {E} element
 * @param {{text?: string, title?: string, ariaLabel?: string, placeholder?: string}} [keys]
 * @returns {E}
 */
export function localize(element, { text, title, ariaLabel, placeholder } = {}) {
  if (text) element.dataset.i18n = text;
  if (title) element.dataset.i18nTitle = title;
  if (ariaLabel) element.dataset.i18nAriaLabel = ariaLabel;
  if (placeholder) element.dataset.i18nPlaceholder = placeholder;
  if (text) element.textContent = t(text);
  for (const [dataName, attribute] of ATTRIBUTES) {
    if (element.dataset[dataName]) element.setAttribute(attribute, t(element.dataset[dataName]));
  }
  return element;
}

function syncDocumentLanguage() {
  if (globalThis.document) globalThis.document.documentElement.lang = i18next.language;
}
