// A message for the user kept as data — {key, values} — and turned into text in the current language only when
// it is shown, so that a language switch re-renders it. Values are what the message is about: a string value
// (a file or take name, the core's English detail) is data from outside the app and is shown as it is, in its
// own element marked translate="no"; a number is formatted by the catalogue (and picks plurals as `count`);
// a value that is itself a message ({key, values}) is translated in turn; an array is a list of such values,
// joined the language's way.
import { t } from '../i18n/i18n.js';

/** @typedef {{key: string, values?: Record<string, any>}} Message */

/**
 * A message of `key` with `values` (a shorthand that reads well at the call sites).
 * @param {string} key
 * @param {Record<string, any>} [values]
 * @returns {Message}
 */
export function message(key, values = {}) {
  return { key, values };
}

/** @returns {value is Message} */
const isMessage = (/** @type {any} */ value) => typeof value === 'object' && value !== null && typeof value.key === 'string';

// Placeholders are filled with numbered marks, then the translated text is cut at the marks, so that each value
// becomes its own node wherever the language puts it.
const MARK = /\u0001(\d+)\u0002/;  // eslint-disable-line no-control-regex -- the marks are control characters on purpose: never in a catalogue

/**
 * The nodes of a message (or of plain text, for a string): text nodes for the sentence, a span for each value.
 * @param {Message | string} content
 * @returns {Node[]}
 */
export function messageNodes(content) {
  if (typeof content === 'string' || !isMessage(content)) return [document.createTextNode(String(content ?? ''))];
  /** @type {unknown[]} */
  const slots = [];
  /** @type {Record<string, string | number>} */
  const filled = {};
  for (const [name, value] of Object.entries(content.values ?? {})) {
    if (typeof value === 'number') {
      filled[name] = value;
    } else {
      filled[name] = `\u0001${slots.length}\u0002`;
      slots.push(value);
    }
  }
  const parts = t(content.key, filled).split(MARK);
  // Even parts are the sentence's text, odd ones the number of a value.
  return parts.flatMap((part, i) => /** @type {Node[]} */ (i % 2 === 0 ? (part ? [document.createTextNode(part)] : []) : [valueNode(slots[Number(part)])]));
}

/** @param {unknown} value @returns {HTMLSpanElement} */
function valueNode(value) {
  const span = document.createElement('span');
  if (isMessage(value)) {
    span.append(...messageNodes(value));
  } else if (Array.isArray(value)) {
    value.forEach((item, i) => span.append(...(i ? [document.createTextNode(t('studio:listSeparator'))] : []), valueNode(item)));
  } else {
    span.translate = false;  // from a file or the core: not the page's language
    span.textContent = String(value ?? '');
  }
  return span;
}

/**
 * The message as plain text in the current language (titles, canvas captions, file contents).
 * @param {Message | string | null | undefined} content
 * @returns {string}
 */
export function messageText(content) {
  if (typeof content === 'string' || !isMessage(content)) return String(content ?? '');
  return t(content.key, Object.fromEntries(Object.entries(content.values ?? {}).map(([name, value]) => [name, valueText(value)])));
}

/** @param {unknown} value @returns {unknown} */
function valueText(value) {
  if (Array.isArray(value)) return value.map(valueText).join(t('studio:listSeparator'));
  return isMessage(value) ? messageText(value) : value;
}

/**
 * Show a message as the content of `element` (replacing what was there).
 * @param {Element} element
 * @param {Message | string} content
 */
export function showMessage(element, content) {
  element.replaceChildren(...messageNodes(content));
}
