// A message for the user kept as data — {key, values} — and turned into text in the current language only when
// it is shown, so that a language switch re-renders it. Values are what the message is about: a string value
// (a file or take name, the core's English detail) is data from outside the app and is shown as it is, in its
// own element marked translate="no"; a number is formatted by the catalogue (and picks plurals as `count`);
// a value that is itself a message ({key, values}) is translated in turn; an array is a list of such values,
// joined the language's way. A message may carry a `detail` (the core's English what-and-where): it is never
// part of the sentence, and is shown behind a "details" disclosure after it (a nested message's detail too).
// Numbers are rounded for people (at most two decimals, three below 1) before the catalogue sees them.
import { t } from '../i18n/i18n.js';

/** @typedef {{key: string, values?: Record<string, any>, detail?: string}} Message */

/**
 * A message of `key` with `values` (a shorthand that reads well at the call sites), and the technical `detail`
 * to keep behind "details" when there is one.
 * @param {string} key
 * @param {Record<string, any>} [values]
 * @param {string} [detail]
 * @returns {Message}
 */
export function message(key, values = {}, detail = undefined) {
  return detail ? { key, values, detail } : { key, values };
}

/**
 * A number as people read it: integers as they are, others to at most two decimals (three below 1).
 * @param {number} value
 * @returns {number}
 */
export function humanNumber(value) {
  if (!Number.isFinite(value) || Number.isInteger(value)) return value;
  return Math.abs(value) >= 1 ? Math.round(value * 100) / 100 : Math.round(value * 1000) / 1000;
}

/**
 * The technical details of a message and of the messages in its values, in order.
 * @param {unknown} content
 * @returns {string[]}
 */
export function messageDetails(content) {
  if (!isMessage(content)) return Array.isArray(content) ? content.flatMap(messageDetails) : [];
  const nested = Object.values(content.values ?? {}).flatMap(messageDetails);
  return [...nested, ...(content.detail ? [content.detail] : [])];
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
  const details = messageDetails(content);
  return details.length ? [...sentenceNodes(content), detailsNode(details)] : sentenceNodes(content);
}

/**
 * "details" that opens on the core's own text (English, as the core wrote it).
 * @param {string[]} details
 */
function detailsNode(details) {
  const box = document.createElement('details');
  box.className = 'message-detail';
  const summary = document.createElement('summary');
  summary.textContent = t('errors:details');
  const text = document.createElement('span');
  text.translate = false;
  text.textContent = details.join(' · ');
  box.append(summary, text);
  return box;
}

/** @param {Message} content @returns {Node[]} */
function sentenceNodes(content) {
  /** @type {unknown[]} */
  const slots = [];
  /** @type {Record<string, string | number>} */
  const filled = {};
  for (const [name, value] of Object.entries(content.values ?? {})) {
    if (typeof value === 'number') {
      filled[name] = humanNumber(value);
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
    span.append(...sentenceNodes(value));
  } else if (Array.isArray(value)) {
    value.forEach((item, i) => span.append(...(i ? [document.createTextNode(t('studio:listSeparator'))] : []), valueNode(item)));
  } else {
    span.translate = false;  // from a file or the core: not the page's language
    span.textContent = String(value ?? '');
  }
  return span;
}

/**
 * The message as plain text in the current language (titles, canvas captions, file contents), details left out.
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
  if (typeof value === 'number') return humanNumber(value);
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
