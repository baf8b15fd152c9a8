// Play/pause, the time display, the speed selector and the keyboard shortcuts.
import { StateEvent } from '../app-state.js';
import { onLanguageChanged, t } from '../i18n/i18n.js';

/** @param {number} s seconds */
function formatTime(s) {
  const m = Math.floor(s / 60);
  return `${m}:${(s - 60 * m).toFixed(2).padStart(5, '0')}`;
}

/**
 * @param {{playButton: HTMLButtonElement, timeDisplay: HTMLElement, speedSelect: HTMLSelectElement}} elements
 * @param {import('../app-state.js').AppState} state
 * @param {import('../audio/player.js').Player} player
 */
export function mountTransport({ playButton, timeDisplay, speedSelect }, state, player) {
  playButton.addEventListener('click', () => player.toggle());
  const showPlayLabel = () => playButton.setAttribute('aria-label', t(state.playing ? 'studio:transport.pause' : 'studio:transport.play'));
  onLanguageChanged(showPlayLabel);
  showPlayLabel();
  speedSelect.addEventListener('change', () => player.setSpeed(Number(speedSelect.value)));
  const showTime = () => { timeDisplay.textContent = `${formatTime(state.time)} / ${formatTime(state.duration)}`; };
  state.on(StateEvent.TIME, showTime);
  state.on(StateEvent.TAKES, showTime);
  state.on(StateEvent.MUSIC, showTime);
  state.on(StateEvent.PLAYING, () => {
    playButton.textContent = state.playing ? '❚❚' : '▶';
    showPlayLabel();
    speedSelect.value = String(state.speed);
  });

  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement || e.target instanceof HTMLTextAreaElement) return;
    const fps = state.selectedTake?.fps ?? 30;
    const step = e.shiftKey ? 1 : 1 / fps;
    switch (e.key) {
      case ' ':
        e.preventDefault();
        player.toggle();
        break;
      case 'ArrowRight':
        e.preventDefault();
        player.seek(state.time + step);
        break;
      case 'ArrowLeft':
        e.preventDefault();
        player.seek(state.time - step);
        break;
      case '.':
      case ',': {
        // Keypose to keypose: the next (.) or previous (,) keypose of the selected take.
        const analysis = state.selectedKeyposes;
        if (!analysis) break;
        const times = analysis.keyposes.map((k) => k.frame / analysis.energy.fps);
        const target = e.key === '.' ? times.find((t) => t > state.time + 1e-3) : times.findLast((t) => t < state.time - 1e-3);
        if (target !== undefined) player.seek(target);
        break;
      }
      case 'Home':
        player.seek(0);
        break;
      case 'End':
        player.seek(state.duration);
        break;
      default:
    }
  });
}
