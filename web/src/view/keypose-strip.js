// The strip of keypose thumbnails under the timeline: the selected performer's keyposes in dance order (and a
// second performer's beside them when comparing), each a button that jumps there; the keypose now showing is
// highlighted. Reads the state; seeking goes through onSeek.
import { StateEvent } from '../app-state.js';
import { countOf, countLabel } from '../beats/count-label.js';
import { onLanguageChanged, t } from '../i18n/i18n.js';
import { performerColor } from './performer-colors.js';

const THUMB = { width: 72, height: 96 };

/**
 * @typedef {import('../app-state.js').Take} Take
 * @typedef {import('../video/video-types').VideoTake} VideoTake
 */

export class KeyposeStrip {
  /**
   * @param {HTMLElement} element
   * @param {import('../app-state.js').AppState} state
   * @param {import('./pose-thumbnails.js').PoseThumbnails} thumbnails
   * @param {{onSeek: (time: number) => void}} handlers
   */
  constructor(element, state, thumbnails, { onSeek }) {
    this.element = element;
    this.state = state;
    this.thumbnails = thumbnails;
    this.onSeek = onSeek;
    /** @type {Map<string, string>} `${takeId}:${frame}` → data URL */
    this.pictures = new Map();
    for (const e of [StateEvent.KEYPOSES, StateEvent.SELECTION, StateEvent.COMPARE, StateEvent.COUNTS]) state.on(e, () => this.render());
    onLanguageChanged(() => this.render());
    state.on(StateEvent.TAKES, () => { this.pictures.clear(); this.render(); });
    state.on(StateEvent.TIME, () => this.highlight());
    state.on(StateEvent.TAKE_NAMES, () => this.render());
  }

  /**
   * @param {Take} take
   * @param {number} frame
   * @returns {string}
   */
  picture(take, frame) {
    const key = `${take.id}:${frame}`;
    if (!this.pictures.has(key)) {
      const color = performerColor(this.state.takes.indexOf(take));
      const canvas = this.thumbnails.draw(take.positions, Math.min(frame, take.frameCount - 1), { color, ...THUMB });
      this.pictures.set(key, canvas.toDataURL('image/png'));
    }
    return /** @type {string} */ (this.pictures.get(key));  // set just above when missing
  }

  /** @param {VideoTake} take */
  row(take) {
    const analysis = this.state.keyposes.get(take.id);
    const row = document.createElement('div');
    row.className = 'strip-row';
    row.dataset.takeId = String(take.id);
    const label = document.createElement('span');
    label.className = 'strip-label';
    const name = document.createElement('span');
    name.className = 'strip-name';
    name.textContent = take.name;
    name.translate = false;  // the performer's name, from a file or given by the user
    label.append(name);
    if (analysis) {
      const method = document.createElement('span');
      method.className = 'strip-method';
      method.dataset.method = analysis.method === 'optimal' ? 'optimal' : 'energy';
      method.textContent = t(`keyposes:strip.${method.dataset.method}`);
      label.append(method);
    }
    if (analysis) label.title = analysis.method === 'optimal'
      ? t('keyposes:strip.byOptimal', { name: take.name, error: analysis.optimalRmsMm.toFixed(1) })
      : t('keyposes:strip.byEnergy', { name: take.name });
    row.append(label);
    if (!analysis) {
      const wait = document.createElement('span');
      wait.className = 'muted';
      wait.textContent = t(this.state.beats ? 'keyposes:strip.finding' : 'keyposes:strip.noBeats');
      row.append(wait);
      return row;
    }
    analysis.keyposes.forEach((k, i) => {
      const time = k.frame / analysis.energy.fps;
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'keypose-thumb';
      button.dataset.time = String(time);
      button.dataset.source = k.source;
      const how = t(`keyposes:source.${k.source}`, { defaultValue: k.source });
      const seen = take.video ? t('keyposes:strip.seen', { share: Math.round(take.video.confidence[k.frame] * 100) }) : '';
      button.title = t('keyposes:strip.thumb', { number: i + 1, time: time.toFixed(2), beat: k.beat + 1, how }) + seen;
      const img = document.createElement('img');
      img.alt = t('keyposes:strip.thumbAlt', { number: i + 1, name: take.name });
      img.width = THUMB.width;
      img.height = THUMB.height;
      img.src = this.picture(take, k.frame);
      const caption = document.createElement('span');
      caption.textContent = `${i + 1} · ${time.toFixed(1)}s`;
      // The dancers' count of the keypose's beat ("bar 5 · 1"), the same as on the sheet and in the CSV.
      const beats = this.state.beatsFor(take);
      const counts = this.state.countsFor(take);  // each take's own grid: the compared take's may come from its motion
      const counted = countOf(counts, beats, k.beat);
      const count = Object.assign(document.createElement('span'), { className: 'keypose-count', textContent: countLabel(counts, beats, k.beat) });
      button.dataset.beat = String(k.beat);
      if (counted) Object.assign(button.dataset, { bar: String(counted.bar), count: String(counted.count) });
      const still = take.video?.stills.get(k.frame);  // a video take's frame beside its pose (web/src/video)
      if (still) button.append(Object.assign(document.createElement('img'), { className: 'keypose-still', alt: t('keyposes:strip.stillAlt', { number: i + 1 }), height: THUMB.height, src: still.toDataURL('image/jpeg', 0.85) }));
      button.classList.toggle('has-still', !!still);
      button.append(img, caption, count);
      button.addEventListener('click', () => this.onSeek(time));
      row.append(button);
    });
    return row;
  }

  render() {
    const takes = [this.state.selectedTake, this.state.takes.find((t) => t.id === this.state.compareTakeId)]
      .filter((t, i, all) => t && all.indexOf(t) === i);
    // The filter leaves out the missing ones (tsc does not narrow through it).
    this.element.replaceChildren(.../** @type {Take[]} */ (takes).map((t) => this.row(t)));
    this.highlight();
  }

  /** Marks, in each row, the last keypose at or before the current time. */
  highlight() {
    for (const row of this.element.querySelectorAll('.strip-row')) {
      const buttons = [.../** @type {NodeListOf<HTMLButtonElement>} */ (row.querySelectorAll('.keypose-thumb'))];
      const current = buttons.findLast((b) => Number(b.dataset.time) <= this.state.time + 1e-3);
      for (const b of buttons) b.classList.toggle('current', b === current);
    }
  }
}
