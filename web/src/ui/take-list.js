// The list of loaded takes: performer name (double-click to rename), duration, frame rate, how well it maps
// onto the body model, and the button that shows (and fixes) its body mapping and size.
import { StateEvent } from '../app-state.js';
import { fpsText } from './fps-text.js';
import { performerColor } from '../view/performer-colors.js';

function renameInPlace(nameElement, take, state) {
  const input = document.createElement('input');
  input.type = 'text';
  input.className = 'take-rename';
  input.value = take.name;
  input.setAttribute('aria-label', `New name for ${take.name}`);
  let done = false;
  const finish = (commit) => {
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
      name.title = 'Double-click to rename';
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
      const found = take.found.reduce((a, b) => a + b, 0);
      const height = take.mapping?.heightM;
      meta.textContent = `${take.durationS.toFixed(1)} s · ${fpsText(take.fps, take.fpsAssumed)} · ${found}/33 markers` +
        (height > 0 ? ` · ${height.toFixed(2)} m` : '') +
        (take.filledShare > 0 ? ` · ${(100 * take.filledShare).toFixed(1)} % filled` : '') +
        (state.keyposes.has(take.id) ? ` · ${state.keyposes.get(take.id).keyposes.length} keyposes` : '') +
        (take.withoutMusic ? ' · beats from motion' : '') +
        (take.fileName ? ` · ${take.fileName}` : '');
      item.title = take.warnings.join('\n');
      item.append(name, meta);
      if (take.mapping?.parts?.length && onEditMapping) {
        const edit = document.createElement('button');
        edit.type = 'button';
        edit.className = 'mapping-button';
        edit.textContent = 'Mapping…';
        edit.title = `How ${take.name}'s joints map onto the body (${take.mapping.rig || 'rig not recognised by name'})`;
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
}

export function mountMusicInfo(musicElement, beatElement, state) {
  const showMusic = () => {
    const m = state.music;
    const take = state.selectedTake;
    musicElement.textContent = take?.withoutMusic ? `No music with ${take.name}` :
      m ? `${m.name} · ${m.durationS.toFixed(1)} s · ${m.sampleRate} Hz${m.startS ? ` · from ${m.startS.toFixed(2)} s` : ''}` : 'No music';
  };
  state.on(StateEvent.MUSIC, showMusic);
  state.on(StateEvent.SELECTION, showMusic);
  state.on(StateEvent.TAKE_NAMES, showMusic);
  state.on(StateEvent.BEATS, () => {
    const b = state.beats;
    beatElement.textContent = !b ? '' : b.source === 'motion'
      ? `${b.times.length} beats · ${b.tempoBpm.toFixed(1)} BPM · from the motion (no music): tap along (B) to set your own`
      : `${b.times.length} beats · ${b.tempoBpm.toFixed(1)} BPM · from ${b.source}`;
  });
}
