// Precision and recall of the keyposes against a take's known keyposes (the demo's ground truth), for the current
// thresholds and as Th_Pr^G and Diff_Ht^G vary (the method's figures 2.27–2.30).
import { DEFAULT_SWEEP, StateEvent } from '../app-state.js';
import { localize, onLanguageChanged } from '../i18n/i18n.js';
import { drawSweepPlot } from '../view/sweep-plot.js';
import { errorMessage } from './error-message.js';
import { message, showMessage } from './message-text.js';

const PRIMES = [...DEFAULT_SWEEP.primes];
const HEIGHTS = [...DEFAULT_SWEEP.heightsAtBasePrime];

/**
 * @param {HTMLElement} element
 * @param {import('../session/analysis-session.js').AnalysisSession} session
 */
export function mountSweepPanel(element, session) {
  const { state } = session;
  const summary = document.createElement('p');
  summary.id = 'accuracy-summary';
  const run = document.createElement('button');
  run.type = 'button';
  run.id = 'sweep-button';
  localize(run, { text: 'keyposes:accuracy.sweep' });
  const primePlot = document.createElement('canvas');
  const heightPlot = document.createElement('canvas');
  primePlot.className = heightPlot.className = 'sweep-plot';
  primePlot.hidden = heightPlot.hidden = true;
  element.replaceChildren(summary, run, primePlot, heightPlot);

  const reference = () => state.selectedTake?.referenceKeyposes ?? null;
  /**
   * @param {import('../app-state.js').Take & {referenceKeyposes: {times: ArrayLike<number>, label: string}}} take
   * @param {number[]} primes @param {number[]} heights @param {number[]} heightsAtBasePrime
   */
  const request = (take, primes, heights, heightsAtBasePrime) => session.sweepThresholds(take, { primes, heights, heightsAtBasePrime });

  let generation = 0;
  /** @type {import('./message-text.js').Message | string} */
  let summaryMessage = '';
  /** @type {{prime: Parameters<typeof drawSweepPlot>[1], height: Parameters<typeof drawSweepPlot>[1]} | null} what the sweep plots show, drawn again in a new language */
  let plots = null;
  const drawPlots = () => {
    if (!plots) return;
    drawSweepPlot(primePlot, plots.prime);
    drawSweepPlot(heightPlot, plots.height);
  };
  const showCurrent = async () => {
    const mine = ++generation;
    const take = state.selectedTake;
    const known = reference();
    element.closest('details')?.toggleAttribute('hidden', !known);
    primePlot.hidden = heightPlot.hidden = true;
    if (!take || !known || !state.beats) return;
    try {
      const { rows } = await request({ ...take, referenceKeyposes: known }, [state.keyposeOptions.globalPrime], [state.keyposeOptions.globalHeight], []);
      if (mine !== generation) return;
      const s = rows[0].combined;
      summaryMessage = message('keyposes:accuracy.summary', {
        reference: message(known.label), matched: s.matched, total: s.reference, extracted: s.extracted,
        precision: s.precision.toFixed(2), recall: s.recall.toFixed(2),
      });
    } catch (error) {
      if (mine === generation) summaryMessage = message('keyposes:accuracy.failed', { error: errorMessage(error) });
    }
    if (mine === generation) showMessage(summary, summaryMessage);
  };

  run.addEventListener('click', async () => {
    const take = state.selectedTake;
    const known = reference();
    if (!take || !known || !state.beats) return;
    run.disabled = true;
    try {
      const o = state.keyposeOptions;
      const { rows } = await request({ ...take, referenceKeyposes: known }, PRIMES, [o.globalHeight], HEIGHTS);
      const point = (/** @type {import('../core/boundary').SweepThresholdsResult['rows'][number]} */ r, /** @type {number} */ x) => ({ x, precision: r.combined.precision, recall: r.combined.recall });
      primePlot.hidden = heightPlot.hidden = false;
      plots = {
        prime: { points: rows.slice(0, PRIMES.length).map((r) => point(r, r.prime)), label: message('keyposes:accuracy.primeAxis', { height: o.globalHeight }), current: o.globalPrime },
        height: { points: rows.slice(PRIMES.length).map((r) => point(r, r.height)), label: message('keyposes:accuracy.heightAxis', { prime: o.globalPrime }), current: o.globalHeight },
      };
      drawPlots();
    } catch (error) {
      state.report('error', message('keyposes:accuracy.sweepFailed', { error: errorMessage(error) }));
    } finally {
      run.disabled = false;
    }
  });

  for (const e of [StateEvent.SELECTION, StateEvent.KEYPOSES]) state.on(e, showCurrent);
  onLanguageChanged(() => {
    showMessage(summary, summaryMessage);
    if (!primePlot.hidden) drawPlots();
  });
}
