// The owner PIN asked for in kiosk mode before the owner view opens: a keypad with large keys for a touch
// screen (and the keyboard's digits). Keeps visitors out of export and settings; it is not a secret store.
import { t } from '../i18n/i18n.js';


/**
 * Resolves true when the entered digits equal `pin`, false when cancelled.
 * @param {HTMLElement} container
 * @param {string} pin
 * @returns {Promise<boolean>}
 */
export function askForPin(container, pin) {
  return new Promise((resolve) => {
    const box = document.createElement('div');
    box.className = 'pin-gate';
    box.setAttribute('role', 'dialog');
    box.setAttribute('aria-label', t('study:pin.title'));
    const title = document.createElement('h2');
    title.textContent = t('study:pin.title');
    const display = document.createElement('output');
    display.className = 'pin-display';
    const message = document.createElement('p');
    message.className = 'pin-message';
    message.setAttribute('role', 'alert');
    const pad = document.createElement('div');
    pad.className = 'pin-pad';
    let entered = '';
    const show = () => { display.textContent = '•'.repeat(entered.length) || ' '; };
    /** @param {boolean} ok */
    const close = (ok) => {
      document.removeEventListener('keydown', onKey);
      box.remove();
      resolve(ok);
    };
    /** @param {string} key */
    const press = (key) => {
      if (key === 'cancel') return close(false);
      if (key === 'back') entered = entered.slice(0, -1);
      else if (entered.length < 8) entered += key;
      message.textContent = '';
      if (entered.length >= pin.length) {
        if (entered === pin) return close(true);
        entered = '';
        message.textContent = t('study:pin.wrong');
      }
      show();
    };
    for (const key of ['1', '2', '3', '4', '5', '6', '7', '8', '9', 'cancel', '0', 'back']) {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'pin-key';
      b.dataset.key = key;
      b.textContent = key === 'cancel' ? t('study:pin.cancel') : key === 'back' ? '⌫' : key;
      if (key === 'back') b.setAttribute('aria-label', t('study:pin.back'));
      b.addEventListener('click', () => press(key));
      pad.append(b);
    }
    /** @param {KeyboardEvent} e */
    const onKey = (e) => {
      if (/^[0-9]$/.test(e.key)) press(e.key);
      else if (e.key === 'Backspace') press('back');
      else if (e.key === 'Escape') press('cancel');
    };
    document.addEventListener('keydown', onKey);
    box.append(title, display, message, pad);
    container.append(box);
    show();
  });
}
