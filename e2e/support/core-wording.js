// The core's own wording on a page: the visible text (and title, aria-label, placeholder) that names a core
// function — every file name under wasm/core with an underscore (estimate_tempo, find_cycle, read_bvh, ...) — or
// shows a number with more than three decimals ("2.000000 s"). Text behind a closed "details" is not visible and
// is not walked: that is where the core's detail belongs (web/src/ui/message-text.js).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

function coreFileNames(dir) {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    if (entry.isDirectory()) return coreFileNames(path.join(dir, entry.name));
    const name = entry.name.replace(/\.(cpp|h)(\.in)?$/, '');
    return name !== entry.name && name.includes('_') ? [name] : [];
  });
}

/** The core's function names, from wasm/core's file names (one function per file). */
export const CORE_NAMES = [...new Set(coreFileNames(path.join(repo, 'wasm/core')))].sort();

/**
 * Strings under `rootSelector` (default the body) that name a core function or show a number with more than three
 * decimals, visible ones only. Returns [{text, where, why}].
 */
export async function coreWording(page, { rootSelector = 'body' } = {}) {
  return page.evaluate(({ rootSelector, names }) => {
    const root = document.querySelector(rootSelector);
    if (!root) return [];
    const nameSet = new Set(names);
    const why = (text) => {
      const named = (text.match(/[a-z][a-z0-9]*(?:_[a-z0-9]+)+/g) ?? []).find((word) => nameSet.has(word));
      if (named) return `core name ${named}`;
      const long = text.match(/\d\.\d{4,}/);
      return long ? `number ${long[0]}` : null;
    };
    const skipped = (element) => element.closest('canvas, script, style, noscript') !== null;
    // A closed <details>'s content still has a layout box in Chromium (content-visibility: hidden): ask the browser.
    const visible = (element) => {
      if (element.closest('[hidden]') || !element.checkVisibility({ visibilityProperty: true, opacityProperty: false })) return false;
      const box = element.getBoundingClientRect();
      return box.width > 0 && box.height > 0;
    };
    const found = [];
    const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const element = node.parentElement;
      const text = node.textContent.trim();
      if (!text || !element || skipped(element) || !visible(element)) continue;
      const reason = why(text);
      if (reason) found.push({ text, where: element.tagName.toLowerCase() + (element.className ? `.${String(element.className).split(' ')[0]}` : ''), why: reason });
    }
    for (const element of root.querySelectorAll('[title], [aria-label], [placeholder]')) {
      if (skipped(element) || !visible(element)) continue;
      for (const attribute of ['title', 'aria-label', 'placeholder']) {
        const reason = why(element.getAttribute(attribute) ?? '');
        if (reason) found.push({ text: element.getAttribute(attribute), where: `${element.tagName.toLowerCase()}[${attribute}]`, why: reason });
      }
    }
    return found;
  }, { rootSelector, names: CORE_NAMES });
}
