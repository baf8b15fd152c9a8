// Turns what the core returns for one performer into the app's take record.
let nextTakeId = 1;

/**
 * @param {import('./core/boundary').BodyMotion & {name?: string, format?: string, fpsAssumed?: boolean, labels?: string[],
 *   unit?: string, upAxis?: string}} core what the core returned for one performer
 * @param {{fileName?: string, source?: string, fallbackName?: string}} [where]
 * @returns {import('./app-state.js').Take}
 */
export function takeFromCore(core, { fileName = '', source = 'file', fallbackName = 'Take' } = {}) {
  return {
    id: nextTakeId++,
    name: core.name || fallbackName,
    fileName,
    source,
    format: core.format ?? '',
    fps: core.fps,
    fpsAssumed: core.fpsAssumed ?? false,
    frameCount: core.frameCount,
    durationS: core.frameCount / core.fps,
    positions: core.positions,  // Float32Array, #frames · 33 · 3, metres, Z up
    found: core.found,
    synthesized: core.synthesized,
    filledShare: core.filledShare,
    labels: core.labels ?? [],
    unit: core.unit ?? 'm',
    upAxis: core.upAxis ?? 'z',
    warnings: core.warnings ?? [],
  };
}
