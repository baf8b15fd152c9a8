// Every message the app has for the user, where they look: errors stay until dismissed; information fades
// after a while, and only the latest few messages show (the rest behind "N earlier"), so the strip below
// stays in view however many files were opened.
import { StateEvent } from '../app-state.js';
import { onLanguageChanged, t } from '../i18n/i18n.js';
import { showMessage } from './message-text.js';

const INFO_FADES_MS = 12000;
const SHOWN = 3;

/**
 * @typedef {import('../app-state.js').StatusMessage} StatusMessage
 */

/** @param {HTMLElement} element @param {import('../app-state.js').AppState} state */
export function mountStatusArea(element, state) {
  /** @type {Map<number, ReturnType<typeof setTimeout>>} info messages' fade timers */
  const timers = new Map();
  let expanded = false;
  const row = (/** @type {StatusMessage} */ m) => {
    const r = document.createElement('div');
    r.className = `message ${m.level}`;
    r.setAttribute('role', m.level === 'error' ? 'alert' : 'status');
    const text = document.createElement('span');
    showMessage(text, m.text);  // file names and messages are text, never HTML
    const close = document.createElement('button');
    close.className = 'dismiss';
    close.type = 'button';
    close.title = t('studio:dismiss');
    close.setAttribute('aria-label', t('studio:dismissMessage'));
    close.textContent = '×';
    close.addEventListener('click', () => state.dismiss(m.id));
    r.append(text, close);
    return r;
  };
  const render = () => {
    for (const m of state.messages) {
      if (m.level === 'info' && !timers.has(m.id)) timers.set(m.id, setTimeout(() => state.dismiss(m.id), INFO_FADES_MS));
    }
    for (const [id, timer] of timers) if (!state.messages.some((m) => m.id === id)) { clearTimeout(timer); timers.delete(id); }
    const errors = state.messages.filter((m) => m.level === 'error');
    const others = state.messages.filter((m) => m.level !== 'error');
    const hidden = expanded ? [] : others.slice(0, Math.max(0, others.length - SHOWN));
    const shown = state.messages.filter((m) => !hidden.includes(m));
    /** @type {HTMLElement[]} */
    const children = shown.map(row);
    if (hidden.length || expanded) {
      const more = document.createElement('button');
      more.type = 'button';
      more.className = 'message-more';
      more.textContent = expanded ? t('studio:fewerMessages') : t('studio:earlierMessages', { count: hidden.length });
      more.addEventListener('click', () => { expanded = !expanded; render(); });
      children.unshift(more);
    }
    element.replaceChildren(...children);
    element.dataset.errors = String(errors.length);
  };
  state.on(StateEvent.MESSAGES, render);
  onLanguageChanged(render);
  render();
}

/**
 * @param {HTMLElement} element
 * @param {HTMLElement} label
 * @param {import('../app-state.js').AppState} state
 * @param {{onStop?: () => void}} [actions]
 */
export function mountBusyIndicator(element, label, state, { onStop } = {}) {
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let timer;
  onLanguageChanged(() => { if (state.busy) showMessage(label, state.busy.label); });
  element.querySelector('button')?.addEventListener('click', () => onStop?.());
  state.on(StateEvent.BUSY, () => {
    clearTimeout(timer);
    if (!state.busy) {
      element.hidden = true;
      return;
    }
    showMessage(label, state.busy.label);
    // Only work that lasts longer than half a second shows progress (no flicker for quick steps).
    timer = setTimeout(() => { element.hidden = !state.busy; }, 500);
  });
}
