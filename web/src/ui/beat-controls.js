// Beat tools beside the music: the metronome switch, tap-along, and undoing corrections.
import { StateEvent } from '../app-state.js';
import { localize } from '../i18n/i18n.js';
import { loadSettings, saveSettings } from '../settings-store.js';

/**
 * @param {HTMLElement} element
 * @param {import('../app-state.js').AppState} state
 * @param {{metronome: import('../audio/metronome.js').Metronome, tapAlong: import('../beats/tap-along.js').TapAlong,
 *   keeper: import('../beats/keep-beat-edits.js').BeatEditKeeper}} tools
 */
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
  click.append(box, document.createTextNode(' '), localize(document.createElement('span'), { text: 'studio:beats.metronome' }));

  const tap = document.createElement('button');
  tap.type = 'button';
  tap.id = 'tap-button';
  localize(tap, { text: 'studio:beats.tap', title: 'studio:beats.tapTitle' });
  tap.addEventListener('click', () => tapAlong.tap());
  window.addEventListener('keydown', (e) => {
    if (e.key !== 'b' && e.key !== 'B') return;
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement || e.target instanceof HTMLTextAreaElement) return;
    tapAlong.tap();
  });

  const reset = document.createElement('button');
  reset.type = 'button';
  reset.id = 'reset-beats';
  localize(reset, { text: 'studio:beats.reset', title: 'studio:beats.resetTitle' });
  reset.addEventListener('click', () => keeper.reset());
  const showReset = () => { reset.disabled = !state.beats || state.beats === state.trackedBeats; };
  state.on(StateEvent.BEATS, showReset);
  showReset();

  const hint = document.createElement('p');
  hint.className = 'muted hint';
  localize(hint, { text: 'studio:beats.editHint' });

  const row = document.createElement('div');
  row.className = 'button-row';
  row.append(tap, reset);
  element.replaceChildren(click, row, hint);
}
