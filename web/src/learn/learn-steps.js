// The five steps of the Learn path, each over the loaded take as it is: what the step shows first (a view, a
// playhead position), which real elements it outlines, and its text with the take's own numbers. Steps read the
// app through `studio` ({state, player, metronome, lowdim, style, showView, dom}) and the facts in
// learn-facts.js; they never analyse anything themselves.
import { t } from '../i18n/i18n.js';
import { beatFacts, eigenFacts, keyposeFacts, styleFacts } from './learn-facts.js';

/**
 * @typedef {{timeline: HTMLCanvasElement, metronome: HTMLInputElement, strip: HTMLElement, takeList: HTMLElement,
 *   lowdimView: HTMLElement, dimsSlider: HTMLInputElement, styleView: HTMLElement}} LearnDom the studio's elements a step outlines
 * @typedef {{state: import('../app-state.js').AppState, player: import('../audio/player.js').Player,
 *   lowdim: Parameters<typeof eigenFacts>[0], style: Parameters<typeof styleFacts>[1], showView: (name: string) => void,
 *   dom: LearnDom, metronomeTour: {start: () => void, stop: () => void}}} Studio what a step reads the app through
 * @typedef {Omit<import('./tour-panel.js').StepView, 'index' | 'total'>} StepContent
 * @typedef {{id: string, enter: (studio: Studio) => void,
 *   targets: (studio: Studio) => (HTMLElement | import('./highlight.js').Target | null | undefined)[],
 *   content: (studio: Studio) => StepContent}} LearnStep
 */

const seconds = (/** @type {number} */ s) => s.toFixed(2);

// The timeline canvas draws its onset/beat lane above its energy lane, over a 14 px seconds axis
// (web/src/view/timeline-view.js): outline one lane, not the whole canvas.
const AXIS_PX = 14;
const onsetLane = (/** @type {import('./highlight.js').Box} */ r) => ({ left: r.left, top: r.top, width: r.width, height: (r.height - AXIS_PX) / 2 });
const energyLane = (/** @type {import('./highlight.js').Box} */ r) => ({ left: r.left, top: r.top + (r.height - AXIS_PX) / 2, width: r.width, height: (r.height - AXIS_PX) / 2 });

/**
 * The keypose nearest the playhead (index into facts.keyposes).
 * @param {{keyposes: {time: number}[]}} facts
 * @param {number} time
 */
function nearestKeypose(facts, time) {
  let best = 0;
  facts.keyposes.forEach((k, i) => { if (Math.abs(k.time - time) < Math.abs(facts.keyposes[best].time - time)) best = i; });
  return best;
}

/** @type {LearnStep} */
const beats = {
  id: 'beats',
  enter: ({ showView }) => showView('studio'),
  targets: ({ dom }) => [{ element: dom.timeline, part: onsetLane }, dom.metronome.closest('label')],
  content({ state, metronomeTour }) {
    const facts = beatFacts(state);
    return {
      title: t('learn:beats.title'),
      body: facts ? t(facts.fromMotion ? 'learn:beats.bodyFromMotion' : 'learn:beats.body', { count: facts.count, bpm: Math.round(facts.bpm) }) : t('learn:beats.none'),
      live: facts?.next != null ? t('learn:beats.next', { time: seconds(facts.next) }) : null,
      symbols: 'BPM',
      actions: facts ? [state.playing
        ? { label: t('learn:beats.stop'), run: () => metronomeTour.stop() }
        : { label: t('learn:beats.listen'), run: () => metronomeTour.start() }] : [],
    };
  },
};

/** @type {LearnStep} */
const energy = {
  id: 'energy',
  enter({ showView, state, player }) {
    showView('studio');
    // Point at a real minimum: the playhead goes to the keypose nearest it.
    const facts = keyposeFacts(state);
    if (facts) player.seek(facts.keyposes[nearestKeypose(facts, state.time)].time);
  },
  targets: ({ dom }) => [{ element: dom.timeline, part: energyLane }],
  content({ state, player }) {
    const facts = keyposeFacts(state);
    if (!facts) return { title: t('learn:energy.title'), body: t('learn:energy.none'), symbols: 'Th_Pr · Diff_Ht · Diff_Dt' };
    const n = nearestKeypose(facts, state.time);
    const k = facts.keyposes[n];
    return {
      title: t('learn:energy.title'),
      body: t('learn:energy.body', { count: facts.count, mean: facts.meanGap === null ? '–' : seconds(facts.meanGap) }),
      live: k.beatGap === null ? null : t('learn:energy.live', { n: n + 1, time: seconds(k.time), distance: seconds(k.beatGap) }),
      symbols: 'Th_Pr · Diff_Ht · Diff_Dt',
      actions: [{ label: t('learn:energy.another'), run: () => player.seek(facts.keyposes[(n + 1) % facts.count].time) }],
    };
  },
};

/** @type {LearnStep} */
const strip = {
  id: 'strip',
  enter: ({ showView }) => showView('studio'),
  targets: ({ dom }) => [dom.strip.querySelector('.strip-row') ?? dom.strip],
  content({ state }) {
    const facts = keyposeFacts(state);
    if (!facts) return { title: t('learn:strip.title'), body: t('learn:strip.none') };
    const k = facts.keyposes[facts.current];
    return {
      title: t('learn:strip.title'),
      body: t('learn:strip.body', { count: facts.count }),
      live: k ? t('learn:strip.at', { n: facts.current + 1, count: facts.count, time: seconds(k.time) }) : t('learn:strip.before'),
    };
  },
};

/** @type {LearnStep} */
const eigen = {
  id: 'eigen',
  enter: ({ showView }) => showView('lowdim'),
  // Without a cycle the slider has nothing to show: point at the buttons that mark one instead.
  targets: ({ dom }) => (dom.lowdimView.dataset.state === 'error'
    ? [dom.lowdimView.querySelector('.lowdim-cycle-start'), dom.lowdimView.querySelector('.lowdim-cycle-end')]
    : [dom.dimsSlider.closest('label'), dom.lowdimView.querySelector('.lowdim-errors')]),
  content({ lowdim, dom }) {
    const facts = eigenFacts(lowdim, dom.lowdimView, dom.dimsSlider);
    const slider = dom.dimsSlider;
    const drive = (/** @type {number} */ by) => () => {
      slider.value = String(Number(slider.value) + by);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
    };
    let live = t('learn:waiting');
    if (facts.view === 'error') live = t('learn:eigen.noCycle');
    if (facts.dims && facts.error !== undefined && facts.uniformError !== undefined) {
      live = t('learn:eigen.live', {
        dims: facts.dims, kept: facts.kept === null ? '–' : (100 * facts.kept).toFixed(1),
        error: facts.error.toFixed(1), uniform: facts.uniformError.toFixed(1),
      });
      if (facts.excerptKeyposes) live = `${t('learn:eigen.excerpt', { count: facts.excerptKeyposes })} ${live}`;
    }
    return {
      title: t('learn:eigen.title'),
      body: t('learn:eigen.body'),
      live,
      symbols: 'PCA · ρ(K′)',
      actions: facts.view === 'error' ? [] : [
        { label: t('learn:eigen.fewer'), run: drive(-1), disabled: Number(slider.value) <= Number(slider.min) },
        { label: t('learn:eigen.more'), run: drive(1), disabled: Number(slider.value) >= Number(slider.max) },
      ],
    };
  },
};

/** @type {LearnStep} */
const style = {
  id: 'style',
  enter: ({ showView }) => showView('style'),
  targets: ({ state, dom }) => (state.takes.length < 2 ? [dom.takeList] : [dom.styleView.querySelector('.style-build')]),
  content({ state, style: view, dom }) {
    const facts = styleFacts(state, view, dom.styleView);
    if (facts.performers < 2) {
      return { title: t('learn:style.title'), body: t('learn:style.one', { count: facts.performers }), symbols: 'HOSVD' };
    }
    let live = null;
    if (facts.view === 'computing') live = t('learn:waiting');
    if (facts.view === 'error') live = t('learn:style.failed');
    if (facts.right !== null) live = t('learn:style.result', { right: facts.right, probes: facts.probes, percent: (100 * (facts.share ?? 0)).toFixed(1) });
    const build = /** @type {HTMLButtonElement | null} */ (dom.styleView.querySelector('button.style-build'));
    return {
      title: t('learn:style.title'),
      body: t('learn:style.body', { count: facts.performers }),
      live,
      symbols: 'HOSVD',
      actions: build ? [{ label: t('learn:style.build'), run: () => build.click(), disabled: build.disabled }] : [],
    };
  },
};

export const LEARN_STEPS = [beats, energy, strip, eigen, style];
