// The strings of a page that are still English once it shows another language: visible text and the title,
// aria-label and placeholder attributes under a root. Text that comes from the user's files (take names, marker
// labels, file names) is marked with the standard `translate="no"` attribute and is skipped, as are canvases.
// Allowed: codes and units that are the same in every language (BPM, C3D, fps, PCA, ...).

const SAME_IN_EVERY_LANGUAGE = new Set([
  'bpm', 'fps', 'c3d', 'trc', 'bvh', 'asf', 'amc', 'fbx', 'glb', 'gltf', 'json', 'csv', 'png', 'wav', 'mp3', 'ogg',
  'flac', 'webm', 'mp4', 'pca', 'hosvd', 'pin', 'jatos', 'datapipe', 'osf', 'prolific', 'mturk', 'url', 'id',
  'keypose', 'studio', 'vicon', 'mediapipe', 'blazepose', 'english', 'max', 'min', 'th_pr', 'diff_ht', 'diff_dt',
  'diff_in', 'rmse', 'rms', 'f_k', 'nn', 'mm', 'ms', 'jzip', 'jsonl', 'http', 'https', 'www',
  'shift', 'home', 'end',  // key names, printed on the keys in Japan too
]);

/**
 * Strings under `rootSelector` (default the body) with a Latin word of three or more letters that is not in the
 * allow list; `allowed` adds words (e.g. a take's name the test loaded). Returns [{text, where}].
 */
export async function englishLeft(page, { rootSelector = 'body', allowed = [] } = {}) {
  const allow = [...SAME_IN_EVERY_LANGUAGE, ...allowed.map((w) => w.toLowerCase())];
  return page.evaluate(({ rootSelector, allow }) => {
    const allowSet = new Set(allow);
    const root = document.querySelector(rootSelector);
    if (!root) return [];
    const english = (text) => (text.match(/[A-Za-z][A-Za-z_']{2,}/g) ?? []).some((w) => !allowSet.has(w.toLowerCase()));
    const skipped = (element) => element.closest('[translate="no"], canvas, script, style, noscript') !== null;
    const visible = (element) => {
      if (element.closest('[hidden]')) return false;
      const box = element.getBoundingClientRect();
      return box.width > 0 && box.height > 0 && getComputedStyle(element).visibility !== 'hidden';
    };
    const found = [];
    const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const element = node.parentElement;
      const text = node.textContent.trim();
      if (!text || !element || skipped(element) || !visible(element)) continue;
      if (english(text)) found.push({ text, where: element.tagName.toLowerCase() + (element.id ? `#${element.id}` : '') });
    }
    for (const element of root.querySelectorAll('[title], [aria-label], [placeholder]')) {
      if (skipped(element) || !visible(element)) continue;
      for (const attribute of ['title', 'aria-label', 'placeholder']) {
        const text = element.getAttribute(attribute);
        if (text && english(text)) found.push({ text, where: `${element.tagName.toLowerCase()}[${attribute}]` });
      }
    }
    // <option> text is not "visible" by box while the select is closed; check the selects' options too.
    for (const option of root.querySelectorAll('select:not([hidden]) option')) {
      if (!skipped(option) && english(option.textContent)) found.push({ text: option.textContent, where: 'option' });
    }
    return found;
  }, { rootSelector, allow });
}
