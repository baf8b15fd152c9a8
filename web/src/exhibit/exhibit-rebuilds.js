// The rebuilds the mini study shows: the core's lowDim on the loaded takes (the same request the Eigen motion view
// sends, web/src/lowdim/lowdim-request.js), computed once for each set of takes and keyposes and then reused.
import { StateEvent } from '../app-state.js';
import { CoreMessage } from '../core/messages.js';
import { buildLowDimRequest } from '../lowdim/lowdim-request.js';

export const EXHIBIT_APPROACH = 1;

export class ExhibitRebuilds {
  constructor(state, core) {
    this.state = state;
    this.core = core;
    this.pending = null;  // Promise of {result, takeIds}
    for (const e of [StateEvent.TAKES, StateEvent.KEYPOSES, StateEvent.CYCLES]) state.on(e, () => { this.pending = null; });
  }

  /**
   * One take's cycle with its keypose-based and uniform-based rebuild from `dims` eigen dimensions.
   * @returns {Promise<{original: Float32Array, keypose: Float32Array, uniform: Float32Array, fps: number,
   *   take: {name: string, index: number}}>} positions #frames·99
   */
  async pair(takeId, dims) {
    this.pending ??= this.compute();
    const { result, takeIds } = await this.pending;
    const i = Math.max(0, takeIds.indexOf(takeId));
    const t = result.takes[i];
    const d = Array.from(result.dims).indexOf(dims);
    if (!t || d < 0) throw new Error(`no rebuild with ${dims} dimensions (the prototypes have ${result.maxDims ?? result.dims.length})`);
    const take = this.state.takes.find((x) => x.id === takeIds[i]);
    return { original: t.original, keypose: t.keypose[d], uniform: t.uniform[d], fps: t.fps,
      take: { name: take?.name ?? '', index: this.state.takes.indexOf(take) } };
  }

  async compute() {
    try {
      const { args, transfer, takeIds } = buildLowDimRequest(this.state, EXHIBIT_APPROACH);
      if (!args.takes.length) throw new Error('the keyposes are not found yet');
      return { result: await this.core.call(CoreMessage.LOW_DIM, args, { transfer }), takeIds };
    } catch (error) {
      this.pending = null;  // the next try computes again
      throw error;
    }
  }
}
