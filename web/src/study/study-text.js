// A text of the study file in the participant's language: a study text is either one string (the same in every
// language) or an object of texts per language ({"en": "...", "ja": "..."}). Shown: the participant's language,
// else English, else the first language given.

/**
 * @param {string|Record<string, string>|undefined} text a study text as the study file gives it
 * @param {string} language the participant's language code ("en", "ja")
 * @returns {{text: string, language: string|null}|null} the text shown and its language (null for a plain
 *   string, whose language the file does not say); null when the file gives no text
 */
export function studyTextIn(text, language) {
  if (typeof text === 'string') return text.trim() ? { text, language: null } : null;
  if (!text || typeof text !== 'object') return null;
  const given = Object.entries(text).filter(([, value]) => typeof value === 'string' && value.trim());
  const [code, value] = given.find(([c]) => c === language) ?? given.find(([c]) => c === 'en') ?? given[0] ?? [];
  return code ? { text: value, language: code } : null;
}

/**
 * The study text in `language` (as studyTextIn), or `fallback` when the file gives none.
 * @param {string|Record<string, string>|undefined} text
 * @param {string} language
 */
export function studyText(text, language, fallback = '') {
  return studyTextIn(text, language)?.text ?? fallback;
}

/**
 * Sets `element`'s text to a study text and its `lang` to the text's language (kept when the file does not say).
 * @template {HTMLElement} E
 * @param {E} element
 * @param {string|Record<string, string>|undefined} text
 * @param {string} language
 * @param {string} [fallback]
 * @returns {E}
 */
export function showStudyText(element, text, language, fallback) {
  const shown = studyTextIn(text, language);
  element.textContent = shown?.text ?? fallback ?? null;
  if (shown?.language) element.lang = shown.language;
  else element.removeAttribute('lang');
  return element;
}
