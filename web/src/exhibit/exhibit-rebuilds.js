// The rebuilds the mini study shows: the session's rebuild of every loaded take (the core's lowDim, on the same
// request the Eigen motion view sends, web/src/session/lowdim-request.js), computed once for each set of takes and
// keyposes and then reused. A dance that does not repeat gets the core's excerpt, as in the Eigen motion view.
export const EXHIBIT_APPROACH = 1;

export class ExhibitRebuilds {
  /** @param {import('../session/analysis-session.js').AnalysisSession} session */
  constructor(session) {
    this.session = session;
    this.state = session.state;
  }

  /**
   * One take's cycle with its keypose-based and uniform-based rebuild from `dims` eigen dimensions.
   * @param {number | null} takeId
   * @param {number} dims
   * @returns {Promise<{original: Float32Array, keypose: Float32Array, uniform: Float32Array, fps: number,
   *   take: {name: string, index: number}}>} positions #frames·99
   */
  async pair(takeId, dims) {
    const { result, takeIds } = await this.session.rebuildAll(EXHIBIT_APPROACH);
    const i = Math.max(0, takeIds.indexOf(takeId ?? -1));
    const t = result.takes[i];
    const d = Array.from(result.dims).indexOf(dims);
    if (!t || d < 0) throw new Error(`no rebuild with ${dims} dimensions (the prototypes have ${result.maxDims ?? result.dims.length})`);
    const take = this.state.takes.find((x) => x.id === takeIds[i]);
    return { original: t.original, keypose: t.keypose[d], uniform: t.uniform[d], fps: t.fps,
      take: { name: take?.name ?? '', index: take ? this.state.takes.indexOf(take) : -1 } };
  }
}
