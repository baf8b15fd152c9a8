// The Learn path's panel: the step's title, its text with the live numbers, the method's names as a small
// secondary label, the step's own actions, and Back / Next / Close. A non-modal dialog: the app stays usable
// beside it. Keys inside it: ← / → step back and on, Esc closes; they do not reach the player's shortcuts.
// It places itself in the corner of the window that covers the highlighted elements least.
import { t } from '../i18n/i18n.js';

const MARGIN = 12;

// Written only when it changed: the live line updates with the playhead, and a screen reader should hear a
// new number, not the same sentence sixty times a second.
/** @param {HTMLElement} element @param {string} text */
function setText(element, text) {
  if (element.textContent !== text) element.textContent = text;
}

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {string} [className]
 * @returns {HTMLElementTagNameMap[K]}
 */
function el(tag, className) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  return e;
}

/**
 * One step as the panel shows it; strings are already in the current language.
 * @typedef {{index: number, total: number, title: string, body: string, live?: string | null, symbols?: string,
 *   actions?: {label: string, run: () => void, disabled?: boolean}[]}} StepView
 */

export class TourPanel {
  /** @param {{onBack: () => void, onNext: () => void, onClose: () => void}} actions */
  constructor({ onBack, onNext, onClose }) {
    const panel = el('section', 'learn-panel');
    panel.setAttribute('role', 'dialog');
    panel.setAttribute('aria-modal', 'false');
    panel.hidden = true;
    this.counter = el('p', 'learn-counter');
    this.title = el('h2', 'learn-title');
    this.title.id = 'learn-title';
    panel.setAttribute('aria-labelledby', this.title.id);
    this.body = el('p', 'learn-body');
    this.live = el('p', 'learn-live');
    this.live.setAttribute('aria-live', 'polite');
    this.symbols = el('p', 'learn-symbols');
    this.actions = el('div', 'learn-actions');
    this.back = el('button', 'learn-back');
    this.next = el('button', 'learn-next primary');
    this.close = el('button', 'learn-close');
    for (const b of [this.back, this.next, this.close]) b.type = 'button';
    this.back.addEventListener('click', onBack);
    this.next.addEventListener('click', onNext);
    this.close.addEventListener('click', onClose);
    const nav = el('div', 'learn-nav');
    nav.append(this.back, this.next, this.close);
    panel.append(this.counter, this.title, this.body, this.live, this.symbols, this.actions, nav);
    panel.addEventListener('keydown', (e) => {
      /** @type {Record<string, (() => void) | undefined>} */
      const keys = { ArrowLeft: onBack, ArrowRight: onNext, Escape: onClose };
      const step = keys[e.key];
      if (step) {
        e.preventDefault();
        step();
      }
      // Space and Enter press the focused button; the player's space shortcut must not also fire.
      if (step || e.key === ' ' || e.key === 'Enter') e.stopPropagation();
    });
    this.element = panel;
    /** @type {(() => void)[]} the shown actions' runs */
    this.runs = [];
    /** @type {string | undefined} the shown actions, to rebuild them only when they change */
    this.actionSignature = undefined;
    document.body.append(panel);
  }

  get open() {
    return !this.element.hidden;
  }

  /**
   * Show one step: {index, total, title, body, live, symbols, actions: [{label, run, disabled}]}; strings
   * are already in the current language.
   * @param {StepView} step
   */
  show({ index, total, title, body, live, symbols, actions = [] }) {
    const wasOpen = this.open;
    this.element.hidden = false;
    this.element.setAttribute('aria-label', t('learn:panelLabel'));
    this.element.dataset.step = String(index);
    setText(this.counter, t('learn:stepOf', { n: index + 1, total }));
    setText(this.title, title);
    setText(this.body, body);
    setText(this.live, live ?? '');
    this.live.hidden = !live;
    setText(this.symbols, symbols ? t('learn:symbols', { symbols }) : '');
    this.symbols.hidden = !symbols;
    // Rebuilt only when they change, so a focused action keeps its focus while the live numbers update.
    const signature = JSON.stringify(actions.map(({ label, disabled }) => [label, !!disabled]));
    this.runs = actions.map(({ run }) => run);
    if (signature !== this.actionSignature) {
      this.actionSignature = signature;
      this.actions.replaceChildren(...actions.map(({ label, disabled }, i) => {
        const b = el('button', 'learn-action');
        b.type = 'button';
        b.textContent = label;
        b.disabled = !!disabled;
        b.addEventListener('click', () => this.runs[i]?.());
        return b;
      }));
    }
    setText(this.back, t('learn:back'));
    this.back.disabled = index === 0;
    setText(this.next, index === total - 1 ? t('learn:finish') : t('learn:next'));
    setText(this.close, t('learn:close'));
    this.close.title = t('learn:closeTitle');
    if (!wasOpen) this.next.focus();
  }

  /**
   * Move to the window corner that overlaps `rects` (the highlighted elements) least, below the header.
   * @param {{left: number, right: number, top: number, bottom: number}[]} rects
   * @param {number} [top]
   */
  place(rects, top = 0) {
    const { offsetWidth: w, offsetHeight: h } = this.element;
    const right = window.innerWidth - w - MARGIN;
    const bottom = window.innerHeight - h - MARGIN;
    /** @type {[number, number][]} */
    const corners = [[right, top + MARGIN], [MARGIN, top + MARGIN], [right, bottom], [MARGIN, bottom]];
    const overlap = (/** @type {[number, number]} */ [x, y]) => rects.reduce((sum, r) =>
      sum + Math.max(0, Math.min(x + w, r.right) - Math.max(x, r.left)) * Math.max(0, Math.min(y + h, r.bottom) - Math.max(y, r.top)), 0);
    const [x, y] = corners.reduce((best, c) => (overlap(c) < overlap(best) ? c : best));
    Object.assign(this.element.style, { left: `${Math.max(0, x)}px`, top: `${Math.max(0, y)}px` });
  }

  hide() {
    this.element.hidden = true;
  }
}
