// The list of loaded takes: performer name (double-click to rename), duration, frame rate, how well it maps
// onto the body model, and the button that shows (and fixes) its body mapping and size.
import { StateEvent } from '../app-state.js';
import { onLanguageChanged, t } from '../i18n/i18n.js';
import { fpsText } from './fps-text.js';
import { performerColor } from '../view/performer-colors.js';
import { message, messageText, showMessage } from './message-text.js';
import { rigName } from './rig-name.js';
import { takeNeedsAttention } from './take-concerns.js';

/**
 * @typedef {import('../app-state.js').AppState} AppState
 * @typedef {import('../app-state.js').Take} Take
 */

/**
 * @param {HTMLElement} nameElement
 * @param {Take} take
 * @param {AppState} state
 */
function renameInPlace(nameElement, take, state) {
  const input = document.createElement('input');
  input.type = 'text';
  input.className = 'take-rename';
  input.value = take.name;
  input.setAttribute('aria-label', t('studio:takes.renameLabel', { name: take.name }));
  let done = false;
  const finish = (/** @type {boolean} */ commit) => {
    if (done) return;
    done = true;
    if (commit) state.renameTake(take.id, input.value);
    state.emit(StateEvent.TAKE_NAMES);  // redraws the list either way
  };
  input.addEventListener('keydown', (e) => {
    e.stopPropagation();
    if (e.key === 'Enter') finish(true);
    if (e.key === 'Escape') finish(false);
  });
  input.addEventListener('blur', () => finish(true));
  input.addEventListener('click', (e) => e.stopPropagation());
  nameElement.replaceChildren(input);
  input.focus();
  input.select();
}

/**
 * @param {HTMLElement} element
 * @param {AppState} state
 * @param {{onEditMapping?: (take: Take) => void}} [handlers]
 */
export function mountTakeList(element, state, { onEditMapping } = {}) {
  const render = () => {
    element.replaceChildren(...state.takes.map((take, index) => {
      const item = document.createElement('li');
      item.setAttribute('role', 'option');
      item.setAttribute('aria-selected', String(take.id === state.selectedTakeId));
      item.dataset.takeId = String(take.id);
      item.tabIndex = 0;
      const name = document.createElement('span');
      name.className = 'take-name';
      name.title = t('studio:takes.renameTitle');
      name.translate = false;  // the performer's name, from a file or given by the user
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = performerColor(index);
      name.append(swatch, document.createTextNode(take.name));
      name.addEventListener('dblclick', (e) => {
        e.stopPropagation();
        renameInPlace(name, take, state);
      });
      const meta = document.createElement('span');
      meta.className = 'take-meta';
      const found = take.found.reduce((/** @type {number} */ a, b) => a + b, 0);
      const height = take.mapping?.heightM;
      const facts = [
        t('studio:takes.seconds', { seconds: take.durationS.toFixed(1) }), fpsText(take.fps, take.fpsAssumed), t('studio:takes.markers', { found }),
        ...(height !== undefined && height > 0 ? [`${height.toFixed(2)} m`] : []),
        ...(take.filledShare > 0 ? [t('studio:takes.filled', { share: (100 * take.filledShare).toFixed(1) })] : []),
        ...(state.keyposes.has(take.id) ? [t('studio:takes.keyposes', { count: /** @type {import('../app-state.js').KeyposeAnalysis} */ (state.keyposes.get(take.id)).keyposes.length })] : []),
        ...(take.withoutMusic ? [t('studio:takes.beatsFromMotion')] : []),
      ];
      meta.textContent = facts.join(' · ');
      if (take.fileName) meta.append(' · ', Object.assign(document.createElement('span'), { translate: false, textContent: take.fileName }));
      item.append(name, meta);
      if (takeNeedsAttention(take)) {
        // Something missing or unsure: the core's warnings about the file, in its words, on hover of the mark.
        const warning = Object.assign(document.createElement('span'), { className: 'take-warning', translate: false, textContent: '⚠' });
        warning.title = take.warnings.join('\n');
        meta.append(' ', warning);
      }
      if (take.mapping?.parts?.length && onEditMapping) {
        const edit = document.createElement('button');
        edit.type = 'button';
        edit.className = 'mapping-button';
        edit.textContent = t('studio:takes.mapping');
        edit.title = t('studio:takes.mappingTitle', { name: take.name, rig: take.mapping.rig ? messageText(rigName(take.mapping.rig)) : t('studio:takes.rigUnknown') });
        edit.addEventListener('click', (e) => {
          e.stopPropagation();
          onEditMapping(take);
        });
        item.append(edit);
      }
      item.addEventListener('click', () => state.select(take.id));
      item.addEventListener('keydown', (e) => { if (e.key === 'Enter') state.select(take.id); });
      return item;
    }));
  };
  state.on(StateEvent.TAKES, render);
  state.on(StateEvent.SELECTION, render);
  state.on(StateEvent.KEYPOSES, render);
  state.on(StateEvent.TAKE_NAMES, render);
  onLanguageChanged(render);
}

/**
 * @param {HTMLElement} musicElement
 * @param {HTMLElement} beatElement
 * @param {AppState} state
 */
export function mountMusicInfo(musicElement, beatElement, state) {
  const showMusic = () => {
    const m = state.music;
    const take = state.selectedTake;
    const name = m?.source === 'demo' ? message('studio:demoMusic') : m?.name;
    showMessage(musicElement, take?.withoutMusic ? message('studio:musicInfo.noneWith', { take: take.name })
      : m ? message(m.startS ? 'studio:musicInfo.aligned' : 'studio:musicInfo.music', { name, seconds: m.durationS.toFixed(1), rate: m.sampleRate, start: m.startS?.toFixed(2) ?? '' })
        : message('studio:musicInfo.none'));
  };
  state.on(StateEvent.MUSIC, showMusic);
  state.on(StateEvent.SELECTION, showMusic);
  state.on(StateEvent.TAKE_NAMES, showMusic);
  const showBeats = () => {
    const b = state.beats;
    beatElement.textContent = !b ? '' : t(b.source === 'motion' ? 'studio:beatInfo.fromMotion' : 'studio:beatInfo.grid',
      { count: b.times.length, tempo: b.tempoBpm.toFixed(1), source: t(`studio:beatSource.${b.source}`, { defaultValue: b.source }) });
  };
  state.on(StateEvent.BEATS, showBeats);
  onLanguageChanged(() => { showMusic(); showBeats(); });
}
