// The worker that owns the wasm core. Each message runs one stage; results go back with their typed arrays
// transferred. The wasm bytes are fetched here and handed to the module (no reliance on its own loader).
// Every stage is typed against boundary.d.ts: the message's args (CoreCalls) and the binding (CoreModule).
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

/**
 * Every ArrayBuffer reachable in a result, so it moves to the page instead of being copied.
 * @param {unknown} value
 * @param {Set<ArrayBufferLike>} [found]
 * @returns {Transferable[]}
 */
function transferables(value, found = new Set()) {
  if (ArrayBuffer.isView(value)) found.add(value.buffer);
  else if (Array.isArray(value)) value.forEach((v) => transferables(v, found));
  else if (value && typeof value === 'object') Object.values(value).forEach((v) => transferables(v, found));
  return /** @type {Transferable[]} */ ([...found]);
}

/** The archive's descriptors the last searchPoses message brought (later ones search them again). */
let archiveDescriptors = /** @type {Float32Array | Int16Array | null} */ (null);

/**
 * @typedef {import('./boundary').CoreCalls} CoreCalls
 * @typedef {import('./boundary').CoreModule} CoreModule
 * @type {{[T in keyof CoreCalls]: (core: CoreModule, args: CoreCalls[T]['args']) =>
 *   import('./boundary').Outcome<CoreCalls[T]['result']>}}
 */

const stages = {
  [CoreMessage.SYNTHESIZE_DEMO]: (core, { options }) => core.synthesizeDemo(options ?? {}),
  [CoreMessage.READ_TAKE]: (core, { bytes, fileName, companion, mapping }) =>
    core.readTake(bytes, fileName, companion?.bytes, { companionName: companion?.fileName ?? '', mapping: mapping ?? null }),
  [CoreMessage.TRACK_BEATS]: (core, { samples, sampleRate, options }) =>
    core.trackBeats(samples, sampleRate, options ?? {}),
  [CoreMessage.BEATS_FROM_MOTION]: (core, { positions, fps }) => core.beatsFromMotion(positions, fps),
  [CoreMessage.COUNT_BEATS]: (core, { beatCount, beatsPerBar, downbeatPhase }) =>
    core.countBeats(beatCount, { beatsPerBar, downbeatPhase }),
  [CoreMessage.EXTRACT_KEYPOSES]: (core, { positions, fps, beatTimes, options }) =>
    core.extractKeyposes(positions, fps, beatTimes, options ?? {}),
  [CoreMessage.SWEEP_THRESHOLDS]: (core, { positions, fps, beatTimes, referenceTimes, options }) =>
    core.sweepThresholds(positions, fps, beatTimes, referenceTimes, options ?? {}),
  [CoreMessage.STYLE_RECOGNIZE]: (core, args) => core.recognizeStyle(args),
  [CoreMessage.SEARCH_POSES]: (core, { descriptors, count, query, options }) => {
    if (descriptors) archiveDescriptors = descriptors;
    if (!archiveDescriptors) {
      return { ok: false, error: { code: 'invalid_argument', message: 'searchPoses: no descriptors were sent yet' } };
    }
    return core.searchPoses(archiveDescriptors, count, query, options ?? {});
  },
  [CoreMessage.WRITE_TRC]: (core, { positions, fps }) => core.writeTrc(positions, fps),
  [CoreMessage.LOW_DIM]: (core, args) => core.lowDim(args),
  [CoreMessage.LOW_DIM_MODEL]: (core, args) => core.lowDimModel(args),
  [CoreMessage.LOW_DIM_REBUILD]: (core, args) => core.lowDimRebuild(args),
  [CoreMessage.LOW_DIM_RELEASE]: (core, { handle }) => core.lowDimRelease(handle),
};

/** @param {MessageEvent<import('./boundary').CoreRequest>} event */
self.onmessage = async ({ data: { id, type, args } }) => {
  try {
    const stage = stages[type];
    if (!stage) throw new Error(`unknown message '${type}'`);
    const core = await loadCore();
    const result = stage(core, /** @type {any} the stage of this very type */ (args));
    if ('error' in result) {
      reply({ id, ok: false, error: result.error });
      return;
    }
    reply({ id, ok: true, result }, transferables(result));
  } catch (error) {
    reply({ id, ok: false, error: { code: 'worker_crashed', message: String(error instanceof Error ? error.message : error) } });
  }
};

/** @param {import('./boundary').CoreReply} message @param {Transferable[]} [transfer] */
function reply(message, transfer = []) {
  self.postMessage(message, { transfer });
}
