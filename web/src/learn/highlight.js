// Outlines drawn over the real elements a Learn step talks about (the live timeline, strip, slider…), not a
// picture of them. Each target is an element, or {element, part} where part(rect) picks a band of it (a lane
// of the timeline). The outlines follow their elements while the page scrolls, resizes or re-lays out, and let
// every pointer event through, so the highlighted control stays usable.

/**
 * @typedef {{left: number, top: number, width: number, height: number}} Box
 * @typedef {{element: HTMLElement, part?: (rect: Box) => Box}} Target
 */

export class Highlight {
  /** @param {HTMLElement} [root] */
  constructor(root = document.body) {
    this.root = root;
    /** @type {{target: Target, box: HTMLElement}[]} */
    this.outlines = [];
    this.frame = 0;
  }

  /**
   * Outline `targets` (elements or {element, part}); missing or hidden elements are skipped.
   * @param {(HTMLElement | Target | null | undefined)[]} targets
   */
  show(targets) {
    this.clear();
    for (const target of targets.map((t) => (t instanceof HTMLElement ? { element: t } : t))) {
      if (!target?.element) continue;
      target.element.dataset.learnTarget = 'true';
      const box = document.createElement('div');
      box.className = 'learn-outline';
      box.setAttribute('aria-hidden', 'true');
      this.root.append(box);
      this.outlines.push({ target, box });
    }
    this.follow();
  }

  /** The outlined elements (for tests and the tour). */
  elements() {
    return this.outlines.map((o) => o.target.element);
  }

  follow() {
    cancelAnimationFrame(this.frame);
    if (this.outlines.length === 0) return;
    for (const { target, box } of this.outlines) {
      const whole = target.element.getBoundingClientRect();
      const r = target.part ? target.part(whole) : whole;
      const shown = whole.width > 0 && whole.height > 0 && !target.element.closest('[hidden]');
      box.hidden = !shown;
      if (shown) Object.assign(box.style, { left: `${r.left}px`, top: `${r.top}px`, width: `${r.width}px`, height: `${r.height}px` });
    }
    // Cheap (a few rectangles) and always right, whatever moved the element.
    this.frame = requestAnimationFrame(() => this.follow());
  }

  clear() {
    cancelAnimationFrame(this.frame);
    for (const { target, box } of this.outlines) {
      delete target.element.dataset.learnTarget;
      box.remove();
    }
    this.outlines = [];
  }
}

/**
 * A band of a rectangle, from share `from` to share `to` of its height (0 = top).
 * @param {number} from
 * @param {number} to
 * @returns {(r: Box) => Box}
 */
export function band(from, to) {
  return (r) => ({ left: r.left, top: r.top + from * r.height, width: r.width, height: (to - from) * r.height });
}
