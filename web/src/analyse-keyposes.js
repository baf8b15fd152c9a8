// Keeps every take's keyposes current: whenever the takes or the beat grid change, each take is analysed again
// in the worker (energy, candidates, keyposes). A newer request supersedes an older one still running.
import { CoreMessage } from './core/messages.js';
import { StateEvent } from './app-state.js';

export function keepKeyposesCurrent(state, core) {
  let generation = 0;
  const run = async () => {
    const mine = ++generation;
    state.clearKeyposes();
    const beats = state.beats;
    if (!beats || beats.times.length < 2) return;
    for (const take of state.takes) {
      const positions = take.positions.slice();  // the take keeps its copy; this one moves to the worker
      const beatTimes = Float64Array.from(beats.times);
      try {
        const result = await core.call(CoreMessage.EXTRACT_KEYPOSES, { positions, fps: take.fps, beatTimes },
          { transfer: [positions.buffer, beatTimes.buffer] });
        if (mine !== generation) return;
        state.setKeyposes(take.id, result);
      } catch (error) {
        if (mine !== generation) return;
        state.report('error', `${take.name}: keyposes could not be extracted: ${error.message}`);
      }
    }
  };
  state.on(StateEvent.BEATS, run);
  state.on(StateEvent.TAKES, run);
}
