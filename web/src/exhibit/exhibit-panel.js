// The exhibit's simplified panel in place of the studio's side panel: play, the previous and next keypose, the
// eigen dimensions slider (which shows the rebuilds in the Eigen motion view) and the "which one looks more
// natural?" mini study, each a large touch target; a short line says what a keypose is.
import { StateEvent } from '../app-state.js';
import { localize } from '../i18n/i18n.js';

const MAX_DIMS = 6;

/**
 * @param {string} className
 * @param {{text?: string, ariaLabel?: string}} keys
 */
function button(className, keys) {
  const b = localize(document.createElement('button'), keys);
  b.type = 'button';
  b.className = className;
  return b;
}

/**
 * @param {HTMLElement} panel
 * @param {{state: import('../app-state.js').AppState, player: import('../audio/player.js').Player, onDims: (dims: number) => void, onNatural: () => void, onOwner: () => void}} context
 *   onDims: the visitor moved the slider
 */
export function mountExhibitPanel(panel, { state, player, onDims, onNatural, onOwner }) {
  const intro = localize(document.createElement('p'), { text: 'exhibit:panel.intro' });
  intro.className = 'exhibit-intro';

  const play = button('exhibit-play', { ariaLabel: 'exhibit:panel.play' });
  const previous = button('exhibit-previous', { text: 'exhibit:panel.previous', ariaLabel: 'exhibit:panel.previousLabel' });
  const next = button('exhibit-next', { text: 'exhibit:panel.next', ariaLabel: 'exhibit:panel.nextLabel' });
  const row = document.createElement('div');
  row.className = 'exhibit-row';
  row.append(play, previous, next);

  const dims = document.createElement('input');
  Object.assign(dims, { type: 'range', min: '1', max: String(MAX_DIMS), step: '1', value: '3', name: 'exhibit-dims' });
  const dimsValue = document.createElement('output');
  dimsValue.className = 'exhibit-dims-value';
  const dimsLabel = document.createElement('label');
  dimsLabel.className = 'exhibit-dims';
  const dimsTitle = localize(document.createElement('span'), { text: 'exhibit:panel.dims' });
  const dimsHint = localize(document.createElement('span'), { text: 'exhibit:panel.dimsHint' });
  dimsHint.className = 'exhibit-hint';
  dimsLabel.append(dimsTitle, dims, dimsValue, dimsHint);

  const natural = button('exhibit-natural', { text: 'exhibit:panel.natural' });
  const owner = button('exhibit-owner-button', { text: 'exhibit:panel.owner', ariaLabel: 'exhibit:panel.ownerLabel' });
  panel.replaceChildren(intro, row, dimsLabel, natural);
  // The owner's button sits in the header, always on screen (at the panel's foot it ran under the timeline at 1024×768).
  (document.querySelector('.bar .bar-actions') ?? panel).prepend(owner);

  const showPlaying = () => {
    play.textContent = state.playing ? '❚❚' : '▶';
    localize(play, { ariaLabel: state.playing ? 'exhibit:panel.pause' : 'exhibit:panel.play' });
  };
  state.on(StateEvent.PLAYING, showPlaying);
  showPlaying();
  play.addEventListener('click', () => player.toggle());

  const keyposeTimes = () => {
    const a = state.selectedKeyposes;
    return a ? a.keyposes.map((k) => k.frame / a.energy.fps) : [];
  };
  previous.addEventListener('click', () => {
    const before = keyposeTimes().filter((s) => s < state.time - 0.05);
    if (before.length) player.seek(/** @type {number} */ (before.at(-1)));
  });
  next.addEventListener('click', () => {
    const after = keyposeTimes().find((s) => s > state.time + 0.05);
    if (after !== undefined) player.seek(after);
  });

  const showDims = () => { dimsValue.textContent = dims.value; };
  dims.addEventListener('input', () => {
    showDims();
    onDims(Number(dims.value));
  });
  natural.addEventListener('click', onNatural);
  owner.addEventListener('click', onOwner);
  showDims();

  return {
    dims: () => Number(dims.value),
    /** @param {number} value */
    setDims(value) {
      dims.value = String(value);
      showDims();
    },
  };
}
