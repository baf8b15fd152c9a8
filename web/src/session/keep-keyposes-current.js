// Keeps every take's keyposes current: whenever the takes, the beat grid or the keypose options change, each
// take is analysed again in the worker (energy, candidates, keyposes), the selected take first. A newer request
// supersedes an older one still running; while it runs the previous result stays on screen (sliders feel live).
// A part of the analysis session (analysis-session.js), which hands it its way to the worker.
import { StateEvent } from '../app-state.js';
import { errorMessage } from '../ui/error-message.js';
import { message } from '../ui/message-text.js';

const SETTLE_MS = 60;  // slider moves closer together than this are one request
// Fewer energy keyposes than one per this many beats: the dance seldom stops (a flowing dance, a walk), which is
// what the energy method looks for; the user is told once per take that the optimal selection summarises it.
const BEATS_PER_KEYPOSE_HINT = 4;
const MIN_BEATS_FOR_HINT = 8;

/**
 * @typedef {import('../core/boundary').CoreCalls['extractKeyposes']} ExtractCall
 * @param {import('../app-state.js').AppState} state
 * @param {(args: ExtractCall['args'], transfer: Transferable[]) => Promise<ExtractCall['result']>} extract the session's
 *   extractKeyposes message
 */
export function keepKeyposesCurrent(state, extract) {
  let generation = 0;
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let timer;
  /** @type {Set<number>} take ids told about the optimal selection */
  const hinted = new Set();
  /**
   * @param {import('../app-state.js').Take} take
   * @param {Float64Array} beatTimes
   * @param {unknown[]} keyposes
   */
  const hintIfFew = (take, beatTimes, keyposes) => {
    if (state.keyposeOptions.method !== 'energy' || hinted.has(take.id)) return;
    const beats = beatTimes.filter((t) => t <= take.durationS).length;
    if (beats < MIN_BEATS_FOR_HINT || keyposes.length * BEATS_PER_KEYPOSE_HINT >= beats) return;
    hinted.add(take.id);
    const perFourBeats = Math.max(2, Math.round(beats / BEATS_PER_KEYPOSE_HINT));
    state.report('info', message('keyposes:fewKeyposes', { take: take.name, count: keyposes.length, beats, perFourBeats }));
  };
  const run = async () => {
    const mine = ++generation;
    const takes = [...state.takes].sort((p, q) => Number(q.id === state.selectedTakeId) - Number(p.id === state.selectedTakeId));
    if (!takes.some((t) => (state.beatsFor(t)?.times.length ?? 0) >= 2)) {
      state.clearKeyposes();
      return;
    }
    for (const take of takes) {
      const beats = state.beatsFor(take);  // a take without music has its own grid, from its motion
      if (!beats || beats.times.length < 2) continue;
      const positions = take.positions.slice();  // the take keeps its copy; this one moves to the worker
      const beatTimes = Float64Array.from(beats.times);
      try {
        const result = await extract({ positions, fps: take.fps, beatTimes, options: state.keyposeOptions },
          [positions.buffer, beatTimes.buffer]);
        if (mine !== generation) return;
        state.setKeyposes(take.id, result);
        hintIfFew(take, beats.times, result.keyposes);
      } catch (error) {
        if (mine !== generation) return;
        state.report('error', message('keyposes:extractFailed', { take: take.name, error: errorMessage(error) }));
      }
    }
  };
  const soon = () => {
    clearTimeout(timer);
    timer = setTimeout(run, SETTLE_MS);
  };
  state.on(StateEvent.TAKES, () => {
    state.clearKeyposes();
    run();
  });
  state.on(StateEvent.BEATS, soon);
  state.on(StateEvent.KEYPOSE_OPTIONS, soon);
}
