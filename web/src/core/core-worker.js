// The worker that owns the wasm core. Each message runs one stage; results go back with their typed arrays
// transferred. The wasm bytes are fetched here and handed to the module (no reliance on its own loader).
import createCore from '@wasm/keypose_core.mjs';
import wasmUrl from '@wasm/keypose_core.wasm?url';
import { CoreMessage } from './messages.js';

let corePromise = null;
function loadCore() {
  corePromise ??= fetch(wasmUrl)
    .then((response) => {
      if (!response.ok) throw new Error(`could not load the analysis core (${response.status})`);
      return response.arrayBuffer();
    })
    .then((wasmBinary) => createCore({ wasmBinary }));
  return corePromise;
}

// Every ArrayBuffer reachable in a result, so it moves to the page instead of being copied.
function transferables(value, found = new Set()) {
  if (ArrayBuffer.isView(value)) found.add(value.buffer);
  else if (Array.isArray(value)) value.forEach((v) => transferables(v, found));
  else if (value && typeof value === 'object') Object.values(value).forEach((v) => transferables(v, found));
  return [...found];
}

const stages = {
  [CoreMessage.SYNTHESIZE_DEMO]: (core, { options }) => core.synthesizeDemo(options ?? {}),
  [CoreMessage.READ_TAKE]: (core, { bytes, fileName, companion, mapping }) =>
    core.readTake(bytes, fileName, companion?.bytes ?? new Uint8Array(0), { companionName: companion?.fileName ?? '', mapping: mapping ?? null }),
  [CoreMessage.TRACK_BEATS]: (core, { samples, sampleRate, options }) =>
    core.trackBeats(samples, sampleRate, options ?? {}),
  [CoreMessage.BEATS_FROM_MOTION]: (core, { positions, fps }) => core.beatsFromMotion(positions, fps),
  [CoreMessage.EXTRACT_KEYPOSES]: (core, { positions, fps, beatTimes, options }) =>
    core.extractKeyposes(positions, fps, beatTimes, options ?? {}),
  [CoreMessage.SWEEP_THRESHOLDS]: (core, { positions, fps, beatTimes, referenceTimes, options }) =>
    core.sweepThresholds(positions, fps, beatTimes, referenceTimes, options ?? {}),
  [CoreMessage.STYLE_RECOGNIZE]: (core, args) => core.recognizeStyle(args),
  [CoreMessage.WRITE_TRC]: (core, { positions, fps }) => core.writeTrc(positions, fps),
  [CoreMessage.LOW_DIM]: (core, args) => core.lowDim(args),
};

self.onmessage = async ({ data: { id, type, args } }) => {
  try {
    const stage = stages[type];
    if (!stage) throw new Error(`unknown message '${type}'`);
    const core = await loadCore();
    const result = stage(core, args);
    if (!result.ok) {
      self.postMessage({ id, ok: false, error: result.error });
      return;
    }
    self.postMessage({ id, ok: true, result }, transferables(result));
  } catch (error) {
    self.postMessage({ id, ok: false, error: { code: 'worker_crashed', message: String(error?.message ?? error) } });
  }
};
