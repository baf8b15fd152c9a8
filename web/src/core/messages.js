// The messages the page sends to the core worker: one per core stage. Each one's args and result are declared
// in boundary.d.ts (CoreCalls), which `npm run lint` checks the worker and every caller against.
export const CoreMessage = Object.freeze(/** @type {const} @satisfies {Record<string, import('./boundary').CoreMessageType>} */ ({
  SYNTHESIZE_DEMO: 'synthesizeDemo',
  READ_TAKE: 'readTake',
  TRACK_BEATS: 'trackBeats',
  BEATS_FROM_MOTION: 'beatsFromMotion',
  COUNT_BEATS: 'countBeats',
  EXTRACT_KEYPOSES: 'extractKeyposes',
  SWEEP_THRESHOLDS: 'sweepThresholds',
  STYLE_RECOGNIZE: 'recognizeStyle',
  SEARCH_POSES: 'searchPoses',
  WRITE_TRC: 'writeTrc',
  LOW_DIM: 'lowDim',
  LOW_DIM_MODEL: 'lowDimModel',
  LOW_DIM_REBUILD: 'lowDimRebuild',
  LOW_DIM_RELEASE: 'lowDimRelease',
}));
