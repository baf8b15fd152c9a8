// The video beside the 3D stage: plays in step with the app's playback clock (the music drives the clock, the
// video follows it, as the skeleton does), lets the user click the dancer(s) to follow, choose the sample rate,
// start and stop pose estimation, and says plainly what one camera cannot know.
import { StateEvent } from '../app-state.js';
import { localize, onLanguageChanged } from '../i18n/i18n.js';
import { message, showMessage } from '../ui/message-text.js';

const RATES = [5, 10, 15, 25, 30];
const DRIFT_S = 0.12;  // a playing video further than this from the clock is put back

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {Partial<HTMLElementTagNameMap[K]>} [props]
 * @param {...(Node | string)} children
 * @returns {HTMLElementTagNameMap[K]}
 */
function element(tag, props = {}, ...children) {
  const e = Object.assign(document.createElement(tag), props);
  e.append(...children);
  return e;
}

/**
 * @typedef {import('./video-types').VideoProgress} VideoProgress
 * @typedef {import('./video-types').VideoTake} VideoTake
 * @typedef {import('./open-video.js').VideoOpener} VideoOpener
 */

/**
 * @param {HTMLElement} panel
 * @param {import('../app-state.js').AppState} state
 * @param {VideoOpener} opener
 */
export function mountVideoPanel(panel, state, opener) {
  const title = element('span', { className: 'video-title' });
  const video = element('video', { muted: true, playsInline: true, preload: 'auto', className: 'video-picture' });
  localize(video, { ariaLabel: 'video:video' });
  const marks = element('div', { className: 'video-picks' });
  const frame = localize(element('div', { className: 'video-frame' }, video, marks), { title: 'video:frameTitle' });
  const rate = localize(element('select', { id: 'video-rate' },
    ...RATES.map((r) => element('option', { value: String(r), textContent: `${r} fps` }))), { title: 'video:rateTitle' });
  const find = localize(element('button', { type: 'button', id: 'video-find' }), { text: 'video:find' });
  const stop = localize(element('button', { type: 'button', id: 'video-stop', className: 'small' }), { text: 'video:stop' });
  const clear = localize(element('button', { type: 'button', id: 'video-clear-picks', className: 'small' }), { text: 'video:wholeFrame', title: 'video:wholeFrameTitle' });
  const save = localize(element('button', { type: 'button', id: 'video-save', className: 'small' }), { text: 'video:save', title: 'video:saveTitle' });
  const progress = element('progress', { id: 'video-progress', max: 1, value: 0 });
  const status = element('p', { id: 'video-status', className: 'muted' });
  const note = localize(element('p', { className: 'video-note' }), { text: 'video:note' });
  title.translate = false;  // the video's file name
  panel.replaceChildren(title, frame, element('div', { className: 'video-controls' },
    element('label', {}, localize(element('span'), { text: 'video:rate' }), ' ', rate), find, stop, clear, save), progress, status, note);

  rate.addEventListener('change', () => opener.setRate(Number(rate.value)));
  find.addEventListener('click', () => opener.findPoses());
  stop.addEventListener('click', () => opener.stop());
  clear.addEventListener('click', () => opener.clearPicks());
  save.addEventListener('click', () => opener.saveJoints());
  frame.addEventListener('click', (e) => {
    const r = video.getBoundingClientRect();
    opener.pick({ x: (e.clientX - r.left) / r.width, y: (e.clientY - r.top) / r.height });
  });

  // Which video shows: the selected take's, else the one just opened.
  const selected = () => /** @type {VideoTake | null} */ (state.selectedTake);
  const shown = () => selected()?.video?.url ?? opener.current?.url ?? null;
  const showVideo = () => {
    const url = shown();
    panel.hidden = !url;
    if (url && video.src !== url) { video.src = url; video.currentTime = state.time; }
  };
  /**
   * @param {VideoOpener} o
   * @param {VideoProgress | null} [step]
   */
  const render = (o, step) => {
    showVideo();
    if (!o.current) return;
    title.textContent = o.current.file.name;  // a file name is text
    if (!RATES.includes(o.options.rate)) rate.append(element('option', { value: String(o.options.rate), textContent: `${o.options.rate} fps` }));
    rate.value = String(o.options.rate);
    rate.disabled = find.disabled = clear.disabled = o.running;
    stop.disabled = !o.running;
    progress.value = step ? step.done / step.total : 0;
    progress.hidden = !o.running;
    const take = selected()?.video ? selected() : null;
    save.disabled = !take;
    const following = message('video:following', { who: message(o.picks.length ? 'video:picked' : 'video:anyone', { count: o.picks.length }) });
    showMessage(status, step?.label ?? (take?.video ? take.video.note : following));
    marks.replaceChildren(...o.picks.map((p, i) => {
      const mark = element('span', { className: 'video-pick', textContent: String(i + 1) });
      Object.assign(mark.style, { left: `${p.x * 100}%`, top: `${p.y * 100}%` });  // CSSOM: allowed by the CSP
      return mark;
    }));
  };
  /** @type {VideoProgress | null} */
  let lastStep = null;
  opener.onChange((o, step) => { lastStep = step; render(o, step); });
  // Redrawn for a switch or another take, the panel keeps showing the estimation's progress while it runs.
  onLanguageChanged(() => render(opener, lastStep));
  state.on(StateEvent.SELECTION, () => render(opener, lastStep));
  state.on(StateEvent.TAKES, () => render(opener, lastStep));

  // Following the clock.
  state.on(StateEvent.PLAYING, () => {
    video.playbackRate = state.speed;
    video.currentTime = state.time;
    if (state.playing) video.play().catch(() => {});
    else video.pause();
  });
  state.on(StateEvent.TIME, () => {
    if (panel.hidden || !Number.isFinite(video.duration)) return;
    const t = Math.min(state.time, video.duration);
    if (!state.playing ? Math.abs(video.currentTime - t) > 1e-3 : Math.abs(video.currentTime - t) > DRIFT_S) video.currentTime = t;
  });
  render(opener);
  return { video };
}
