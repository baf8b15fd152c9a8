// The list of loaded takes: performer name, duration, frame rate and how well it maps onto the body model.
import { StateEvent } from '../app-state.js';
import { performerColor } from '../view/performer-colors.js';

export function mountTakeList(element, state) {
  const render = () => {
    element.replaceChildren(...state.takes.map((take, index) => {
      const item = document.createElement('li');
      item.setAttribute('role', 'option');
      item.setAttribute('aria-selected', String(take.id === state.selectedTakeId));
      item.dataset.takeId = String(take.id);
      item.tabIndex = 0;
      const name = document.createElement('span');
      name.className = 'take-name';
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = performerColor(index);
      name.append(swatch, document.createTextNode(take.name));
      const meta = document.createElement('span');
      meta.className = 'take-meta';
      const found = take.found.reduce((a, b) => a + b, 0);
      meta.textContent = `${take.durationS.toFixed(1)} s · ${take.fps} fps · ${found}/33 markers` +
        (take.filledShare > 0 ? ` · ${(100 * take.filledShare).toFixed(1)} % filled` : '') +
        (state.keyposes.has(take.id) ? ` · ${state.keyposes.get(take.id).keyposes.length} keyposes` : '') +
        (take.fileName ? ` · ${take.fileName}` : '');
      item.title = take.warnings.join('\n');
      item.append(name, meta);
      item.addEventListener('click', () => state.select(take.id));
      item.addEventListener('keydown', (e) => { if (e.key === 'Enter') state.select(take.id); });
      return item;
    }));
  };
  state.on(StateEvent.TAKES, render);
  state.on(StateEvent.SELECTION, render);
  state.on(StateEvent.KEYPOSES, render);
}

export function mountMusicInfo(musicElement, beatElement, state) {
  state.on(StateEvent.MUSIC, () => {
    const m = state.music;
    musicElement.textContent = m ? `${m.name} · ${m.durationS.toFixed(1)} s · ${m.sampleRate} Hz${m.startS ? ` · from ${m.startS.toFixed(2)} s` : ''}` : 'No music';
  });
  state.on(StateEvent.BEATS, () => {
    const b = state.beats;
    beatElement.textContent = b ? `${b.times.length} beats · ${b.tempoBpm.toFixed(1)} BPM · from ${b.source}` : '';
  });
}
