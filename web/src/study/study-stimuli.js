// The study's stimuli, made by the analysis core in its worker: the demo's performers, each one's keyposes, and
// for every performer × dimensions the original cycle with its keypose-based and uniform-based reconstructions.
import { CoreMessage } from '../core/messages.js';

/**
 * @param {import('../core/core-client.js').CoreClient} core
 * @param {{stimuli: {demoOptions?: import('../core/boundary').SynthesizeDemoOptions, performers?: number[]},
 *   dimensions: number[], approach: number}} config a parsed study
 * @param {(label: string) => void} [onProgress]
 * @returns {Promise<{performers: {index: number, name: string}[], performerCount: number,
 *   sequence: (take: number, dims: number) => {original, keypose, uniform, frozen, fps}}>}
 */
export async function makeStudyStimuli(core, config, onProgress = () => {}) {
  onProgress('Preparing the dancers…');
  const demo = await core.call(CoreMessage.SYNTHESIZE_DEMO, { options: config.stimuli.demoOptions ?? {} });
  const performers = demo.performers.map((p, index) => ({ index, name: p.name || `Performer ${index + 1}` }));
  const chosen = config.stimuli.performers ?? performers.map((p) => p.index);
  for (const index of chosen) {
    if (index >= performers.length) throw new Error(`the study asks for performer ${index}, but the demo has ${performers.length} (0 to ${performers.length - 1})`);
  }

  const takes = [];
  for (const [n, index] of chosen.entries()) {
    onProgress(`Finding keyposes (${n + 1} of ${chosen.length})…`);
    const p = demo.performers[index];
    const { keyposes } = await core.call(CoreMessage.EXTRACT_KEYPOSES, { positions: p.positions, fps: p.fps, beatTimes: demo.beats.times });
    takes.push({ positions: p.positions, fps: p.fps, keyposeFrames: Int32Array.from(keyposes, (k) => k.frame), name: performers[index].name });
  }
  onProgress('Making the low-dimensional motions…');
  const dims = Int32Array.from(config.dimensions);
  const lowDim = await core.call(CoreMessage.LOW_DIM, { takes, dims, approach: config.approach });
  // The core clips dimensions to what its prototypes have; a study must show what it says it shows.
  config.dimensions.forEach((d, i) => {
    if (lowDim.dims && lowDim.dims[i] !== d) {
      throw new Error(`dimensions asks for ${d}, but the eigen prototypes have only ${lowDim.maxDims}: choose at most ${lowDim.maxDims}`);
    }
  });

  const byTake = new Map(chosen.map((index, i) => [index, lowDim.takes[i]]));
  return {
    performers,
    performerCount: performers.length,
    sequence(take, dimensions) {
      const t = byTake.get(take);
      const d = config.dimensions.indexOf(dimensions);
      if (!t || d < 0) throw new Error(`no stimulus for performer ${take} at ${dimensions} dimensions`);
      return { original: t.original, keypose: t.keypose[d], uniform: t.uniform[d], frozen: t.original.slice(0, 99), fps: t.fps };
    },
  };
}
