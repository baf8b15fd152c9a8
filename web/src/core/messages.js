// The messages the page sends to the core worker: one per core stage.
export const CoreMessage = Object.freeze({
  SYNTHESIZE_DEMO: 'synthesizeDemo',  // {options} → {performers, music, beats, truth}
  READ_TAKE: 'readTake',              // {bytes: Uint8Array, fileName, companion?: {fileName, bytes}, mapping?: {parts: {part: label}, scale}} → {take (with mapping)}
  TRACK_BEATS: 'trackBeats',          // {samples: Float32Array, sampleRate, options} → {beats, onset}
  BEATS_FROM_MOTION: 'beatsFromMotion', // {positions: Float32Array (#frames·99), fps} → {beats, curve: {values, rate}}
  EXTRACT_KEYPOSES: 'extractKeyposes', // {positions: Float32Array, fps, beatTimes: Float64Array, options} → {energy, candidates, keyposes}
  SWEEP_THRESHOLDS: 'sweepThresholds', // {positions, fps, beatTimes, referenceTimes, options} → {rows: [{prime, height, global, combined}]}
  STYLE_RECOGNIZE: 'recognizeStyle',  // {takes: [{positions, fps, keyposeFrames, person?}], trainCycle, alien, epsilon, leaveOut} → see wasm/bindings/bind_recognize_style.cpp
  WRITE_TRC: 'writeTrc',              // {positions: Float32Array (#frames·99), fps} → {text}
  LOW_DIM: 'lowDim',                  // {takes: [{positions, fps, keyposeFrames}], dims, approach} → see docs/architecture.md
});
