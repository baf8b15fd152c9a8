// The Learn path for students: the header's "Learn" button opens a guided path of five steps over the loaded
// take (the demo or the user's own). It runs the steps (learn-steps.js) in the panel (tour-panel.js) with their
// targets outlined (highlight.js), and keeps the text live: it is redrawn when the state changes, when a view
// finishes computing, and on a language switch. Closing returns to the view that was open.
import './learn.css';
import { StateEvent } from '../app-state.js';
import { onLanguageChanged } from '../i18n/i18n.js';
import { Highlight } from './highlight.js';
import { LEARN_STEPS } from './learn-steps.js';
import { TourPanel } from './tour-panel.js';

const LIVE_EVENTS = [StateEvent.TIME, StateEvent.BEATS, StateEvent.KEYPOSES, StateEvent.TAKES, StateEvent.SELECTION, StateEvent.PLAYING];

/**
 * Plays with the metronome on for the beats step; switches it off again after if it was off before.
 * @param {import('../app-state.js').AppState} state
 * @param {import('../audio/player.js').Player} player
 * @param {HTMLInputElement} checkbox
 */
function metronomeForTour(state, player, checkbox) {
  let switchedOn = false;
  return {
    start() {
      if (!checkbox.checked) {
        checkbox.click();  // the real control: the side panel shows it on
        switchedOn = true;
      }
      player.play();
    },
    stop() {
      if (state.playing) player.pause();
      if (switchedOn && checkbox.checked) checkbox.click();
      switchedOn = false;
    },
  };
}

/**
 * @param {HTMLButtonElement} button the header's Learn button
 * @param {Omit<import('./learn-steps.js').Studio, 'dom' | 'metronomeTour'>} app
 */
export function mountLearn(button, { state, player, lowdim, style, showView }) {
  const $ = (/** @type {string} */ selector) => document.querySelector(selector);
  /**
   * A studio element the steps outline (the page and its views have made each one by now).
   * @template {HTMLElement} E
   * @param {string} selector
   * @param {new () => E} kind
   * @returns {E}
   */
  const need = (selector, kind) => {
    const element = document.querySelector(selector);
    if (!(element instanceof kind)) throw new Error(`Learn: the studio has no ${selector}`);
    return element;
  };
  /** @type {import('./learn-steps.js').LearnDom} */
  const dom = {
    timeline: need('#timeline', HTMLCanvasElement), metronome: need('#metronome-toggle', HTMLInputElement),
    strip: need('#keypose-strip', HTMLElement), takeList: need('#take-list', HTMLElement), lowdimView: need('#lowdim-view', HTMLElement),
    dimsSlider: need('#lowdim-view input[name="lowdim-dims"]', HTMLInputElement), styleView: need('#style-view', HTMLElement),
  };
  const studio = { state, player, lowdim, style, showView, dom, metronomeTour: metronomeForTour(state, player, dom.metronome) };
  const highlight = new Highlight();
  let index = -1;
  let viewBefore = 'studio';
  const panel = new TourPanel({
    onBack: () => go(index - 1),
    onNext: () => (index === LEARN_STEPS.length - 1 ? close() : go(index + 1)),
    onClose: () => close(),
  });

  const render = () => {
    if (index < 0) return;
    const step = LEARN_STEPS[index];
    panel.show({ index, total: LEARN_STEPS.length, ...step.content(studio) });
    const targets = step.targets(studio).flatMap((x) => (x ? [x] : []));
    // Outlined again only when a target was replaced (the strip redraws its rows).
    const shown = highlight.elements();
    if (targets.length !== shown.length || targets.some((x, i) => (x instanceof HTMLElement ? x : x.element) !== shown[i])) highlight.show(targets);
    const rects = highlight.elements().map((e) => e.getBoundingClientRect());
    panel.place(rects, $('header.bar')?.getBoundingClientRect().bottom ?? 0);
  };

  const go = (/** @type {number} */ to) => {
    if (to < 0 || to >= LEARN_STEPS.length) return;
    if (index === 0 && to !== 0) studio.metronomeTour.stop();
    index = to;
    highlight.clear();
    LEARN_STEPS[index].enter(studio);
    render();
  };

  const close = () => {
    if (index < 0) return;
    studio.metronomeTour.stop();
    index = -1;
    highlight.clear();
    panel.hide();
    showView(viewBefore);
    button.setAttribute('aria-expanded', 'false');
    button.focus();
  };

  const open = () => {
    if (index >= 0) return;
    const pressed = $('.view-tabs [aria-pressed="true"]');
    viewBefore = (pressed instanceof HTMLElement ? pressed.dataset.view : undefined) ?? 'studio';
    button.setAttribute('aria-expanded', 'true');
    go(0);
  };

  for (const event of LIVE_EVENTS) state.on(event, render);
  const watch = new MutationObserver(render);
  for (const view of [dom.lowdimView, dom.styleView]) watch.observe(view, { attributes: true, attributeFilter: ['data-state'] });
  dom.dimsSlider?.addEventListener('input', render);
  onLanguageChanged(render);
  button.setAttribute('aria-expanded', 'false');
  button.addEventListener('click', () => (index >= 0 ? close() : open()));

  return {
    open, close, next: () => panel.next.click(), back: () => panel.back.click(),
    /** The step shown (its id), or null when closed. */
    get step() { return index < 0 ? null : LEARN_STEPS[index].id; },
    /** The outlined elements, for tests. */
    targets: () => highlight.elements(),
  };
}
