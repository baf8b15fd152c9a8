// The kiosk's attract loop: while the welcome screen waits for a visitor, the study's dancers play on it (each
// performer's original in the middle, its two reconstructions beside it, one performer after the other) in the
// same three-lane stage as the trials. A tap on it stops the loop and starts the visitor's session.
import { MotionStage } from './motion-stage.js';

/**
 * @param {HTMLElement} container the stage's box (it gets the shared canvas)
 * @param {{sequence: (take: number, dims: number) => {original: Float32Array, keypose: Float32Array, uniform: Float32Array, fps: number}}} stimuli from study-stimuli.js
 * @param {{takes: number[], dimensions: number}} shown the performers to cycle through and the dimensions shown
 * @param {() => void} onTap called once, on the first tap (the loop is stopped by then)
 * @returns {{stop: () => void}}
 */
export function startAttractLoop(container, stimuli, { takes, dimensions }, onTap) {
  /** @type {MotionStage|null} */
  let stage = null;
  let fps = 30;
  let animation = 0;
  let turn = 0;
  let cycleStart = 0;
  let stopped = false;

  const showTurn = () => {
    stage?.dispose();
    const s = stimuli.sequence(takes[turn % takes.length], dimensions);
    stage = new MotionStage(container, [
      { positions: s.uniform, color: '#2f78b4' }, { positions: s.original, color: '#3b4656' }, { positions: s.keypose, color: '#2f78b4' },
    ]);
    fps = s.fps;
    cycleStart = performance.now();
  };
  /** @param {number} now */
  const tick = (now) => {
    if (stopped || !stage) return;  // the stage exists from the first showTurn until stop
    const frame = Math.floor((Math.max(0, now - cycleStart) / 1000) * fps);  // a frame's timestamp may precede cycleStart
    if (frame >= stage.frameCount) {
      turn += 1;
      showTurn();
    } else {
      stage.render(frame);
    }
    animation = requestAnimationFrame(tick);
  };
  const stop = () => {
    if (stopped) return;
    stopped = true;
    cancelAnimationFrame(animation);
    container.removeEventListener('pointerup', tapped);
    container.removeEventListener('keydown', pressed);
    stage?.dispose();
    stage = null;
    delete container.dataset.playing;
  };
  const tapped = () => {
    stop();
    onTap();
  };
  // The stage is a button for keyboards too (Enter or Space).
  /** @param {KeyboardEvent} event */
  const pressed = (event) => {
    if (event.key !== 'Enter' && event.key !== ' ') return;
    event.preventDefault();
    tapped();
  };
  container.addEventListener('pointerup', tapped);
  container.addEventListener('keydown', pressed);
  showTurn();
  container.dataset.playing = 'true';
  animation = requestAnimationFrame(tick);
  return { stop };
}
