// The one interface the study timeline reads its stimuli through, whichever source made them (the core's lowDim
// in this browser, or stimuli.bin precomputed by the designer with the same core): per performer × dimensions
// the original cycle, its keypose-based and uniform-based reconstructions, a frozen pose and the fps.

/**
 * @param {{performers: {index: number, name: string, file: string|null}[], dimensions: number[],
 *   byTake: Map<number, {original: Float32Array, keypose: Float32Array[], uniform: Float32Array[], fps: number}>}} p
 *   byTake: keyed by performer index; keypose[d] and uniform[d] belong to dimensions[d]
 * @returns {{performers: {index: number, name: string, file: string|null}[], performerCount: number, bytes: number, sequence: (take: number, dims: number) =>
 *   {original: Float32Array, keypose: Float32Array, uniform: Float32Array, frozen: Float32Array, fps: number}}}
 */
export function stimulusSet({ performers, dimensions, byTake }) {
  // What a participant's browser holds of the stimuli.
  let bytes = 0;
  for (const t of byTake.values()) bytes += [t.original, ...t.keypose, ...t.uniform].reduce((s, a) => s + a.byteLength, 0);
  return {
    performers,
    performerCount: performers.length,
    bytes,
    sequence(take, dims) {
      const t = byTake.get(take);
      const d = dimensions.indexOf(dims);
      if (!t || d < 0) throw new Error(`no stimulus for performer ${take} at ${dims} dimensions`);
      // The attention check's frozen side: the first pose (33 markers × xyz) held still.
      return { original: t.original, keypose: t.keypose[d], uniform: t.uniform[d], frozen: t.original.slice(0, 99), fps: t.fps };
    },
  };
}
