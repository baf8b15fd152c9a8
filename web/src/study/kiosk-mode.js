// Kiosk mode for museums: fullscreen on the visitor's first tap, and an idle timer that ends an unattended
// session (its responses are already stored) and returns to the welcome screen for the next visitor.

export function requestFullscreen() {
  const root = document.documentElement;
  if (document.fullscreenElement || !root.requestFullscreen) return;
  // Refused without a user gesture or by policy; the study works the same in a window.
  root.requestFullscreen({ navigationUI: 'hide' }).catch(() => {});
}

/**
 * Calls onIdle once after `seconds` without pointer, key or touch activity.
 * @param {number} seconds
 * @param {() => void} onIdle
 * @returns {{stop: () => void, reset: () => void}}
 */
export function startIdleTimer(seconds, onIdle) {
  let timer = 0;
  const reset = () => {
    clearTimeout(timer);
    timer = setTimeout(() => {
      stop();
      onIdle();
    }, seconds * 1000);
  };
  const events = ['pointerdown', 'pointermove', 'keydown', 'wheel', 'touchstart'];
  const stop = () => {
    clearTimeout(timer);
    for (const e of events) document.removeEventListener(e, reset, true);
  };
  for (const e of events) document.addEventListener(e, reset, { capture: true, passive: true });
  reset();
  return { stop, reset };
}
