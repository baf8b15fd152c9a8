// Beat tools beside the music: the metronome switch, tap-along, and undoing corrections.
import { StateEvent } from '../app-state.js';
import { loadSettings, saveSettings } from '../settings-store.js';

export function mountBeatControls(element, state, { metronome, tapAlong, keeper }) {
  const click = document.createElement('label');
  click.className = 'inline';
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.id = 'metronome-toggle';
  box.checked = loadSettings().metronome === true;
  metronome.setEnabled(box.checked);
  box.addEventListener('change', () => {
    metronome.setEnabled(box.checked);
    saveSettings({ metronome: box.checked });
  });
  click.append(box, document.createTextNode(' Metronome click'));

  const tap = document.createElement('button');
  tap.type = 'button';
  tap.id = 'tap-button';
  tap.textContent = 'Tap (B)';
  tap.title = 'Tap on each beat while the music plays; the taps replace the grid where you tapped';
  tap.addEventListener('click', () => tapAlong.tap());
  window.addEventListener('keydown', (e) => {
    if (e.key !== 'b' && e.key !== 'B') return;
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement || e.target instanceof HTMLTextAreaElement) return;
    tapAlong.tap();
  });

  const reset = document.createElement('button');
  reset.type = 'button';
  reset.id = 'reset-beats';
  reset.textContent = 'Reset beats';
  reset.title = 'Forget your corrections and use the tracked beats again';
  reset.addEventListener('click', () => keeper.reset());
  const showReset = () => { reset.disabled = !state.beats || state.beats === state.trackedBeats; };
  state.on(StateEvent.BEATS, showReset);
  showReset();

  const hint = document.createElement('p');
  hint.className = 'muted hint';
  hint.textContent = 'On the timeline: drag a beat to move it, double-click to add one, right-click to remove one.';

  const row = document.createElement('div');
  row.className = 'button-row';
  row.append(tap, reset);
  element.replaceChildren(click, row, hint);
}
