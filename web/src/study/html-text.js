// jsPsych's stock plugins take HTML strings; text from a study file goes through here so that it is shown as
// text, never interpreted as markup.

/** @param {unknown} text */
export function escapeHtml(text) {
  /** @type {Record<string, string>} */
  const entities = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' };
  return String(text).replace(/[&<>"']/g, (c) => entities[c]);
}

/**
 * Plain text as HTML paragraphs: a blank line starts a new paragraph.
 * @param {unknown} text
 */
export function paragraphsHtml(text) {
  return String(text).split(/\n\s*\n/).map((p) => p.trim()).filter(Boolean)
    .map((p) => `<p>${escapeHtml(p)}</p>`).join('');
}
