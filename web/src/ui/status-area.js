// Every message the app has for the user, where they look: errors stay until dismissed.
import { StateEvent } from '../app-state.js';

export function mountStatusArea(element, state) {
  const render = () => {
    element.replaceChildren(...state.messages.map((m) => {
      const row = document.createElement('div');
      row.className = `message ${m.level}`;
      row.setAttribute('role', m.level === 'error' ? 'alert' : 'status');
      const text = document.createElement('span');
      text.textContent = m.text;  // file names and messages are text, never HTML
      const close = document.createElement('button');
      close.className = 'dismiss';
      close.type = 'button';
      close.title = 'Dismiss';
      close.setAttribute('aria-label', 'Dismiss message');
      close.textContent = '×';
      close.addEventListener('click', () => state.dismiss(m.id));
      row.append(text, close);
      return row;
    }));
  };
  state.on(StateEvent.MESSAGES, render);
  render();
}

export function mountBusyIndicator(element, label, state, { onStop } = {}) {
  let timer = null;
  element.querySelector('button')?.addEventListener('click', () => onStop?.());
  state.on(StateEvent.BUSY, () => {
    clearTimeout(timer);
    if (!state.busy) {
      element.hidden = true;
      return;
    }
    label.textContent = state.busy.label;
    // Only work that lasts longer than half a second shows progress (no flicker for quick steps).
    timer = setTimeout(() => { element.hidden = !state.busy; }, 500);
  });
}
