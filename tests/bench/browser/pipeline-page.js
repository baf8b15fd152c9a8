// The pipeline benchmark page: a long real take and its music through the wasm core as the app runs them (read
// the C3D, track the beats, energy + candidates + keyposes), the low-dimensional model of the demo's 8 performers
// and one style recognition, each timed on this page's main thread (median of a few runs); essentia.js's fastest
// beat tracker on the same music is the peer measured in the same run. The driver calls window.pipeline.run.
import Essentia from '/essentia/essentia.js-core.es.js';
import createCore from '/wasm/keypose_core.mjs';

const status = document.getElementById('status');

function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = Math.floor(sorted.length / 2);
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

function timed(runs, fn) {
  const ms = [];
  let result;
  for (let i = 0; i < runs; i++) {
    const start = performance.now();
    result = fn();
    ms.push(performance.now() - start);
  }
  return { result, medianMs: median(ms), ms };
}

function ok(r, what) {
  if (!r.ok) throw new Error(`${what}: ${r.error.code}: ${r.error.message}`);
  return r;
}

async function decodeMono(bytes) {
  const context = new OfflineAudioContext(1, 1, 44100);
  const buffer = await context.decodeAudioData(bytes);
  const mono = new Float32Array(buffer.length);
  for (let c = 0; c < buffer.numberOfChannels; c++) {
    const channel = buffer.getChannelData(c);
    for (let i = 0; i < mono.length; i++) mono[i] += channel[i] / buffer.numberOfChannels;
  }
  return { samples: mono, sampleRate: buffer.sampleRate };
}

// The Eigen motion view as the app runs it, one call at a time (the driver times each, wall clock and the main
// thread's CPU): 'model' the model kept in the core with the shown performer's cycle rebuilt with 1-6 dims,
// 'rebuild' another performer from the kept model, 'full' the peer, the full lowDim call (every performer
// rebuilt, as the view made it before and as the study still does). The demo takes come from run().
let eigenTakes = null;
let eigenHandle = 0;
const EIGEN_DIMS = Int32Array.of(1, 2, 3, 4, 5, 6);
function eigenCall(core, name) {
  const start = performance.now();
  if (name === 'model') {
    if (eigenHandle) core.lowDimRelease(eigenHandle);
    eigenHandle = ok(core.lowDimModel({ takes: eigenTakes, dims: EIGEN_DIMS, approach: 1, show: 0 }), 'lowDimModel').handle;
  } else if (name === 'rebuild') {
    ok(core.lowDimRebuild({ handle: eigenHandle, take: 3 }), 'lowDimRebuild');
  } else {
    ok(core.lowDim({ takes: eigenTakes, dims: EIGEN_DIMS, approach: 1 }), 'lowDim');
  }
  return performance.now() - start;
}

async function setUp() {
  const core = await createCore();
  const essentia = new Essentia(await window.EssentiaWASM());
  window.pipeline = {
    eigenCall: (name) => eigenCall(core, name),
    async run({ take, music, runs = 3 }) {
      status.textContent = 'fetching';
      const bytes = new Uint8Array(await (await fetch(take)).arrayBuffer());
      const audio = await decodeMono(await (await fetch(music)).arrayBuffer());
      status.textContent = 'timing the take';
      const read = timed(runs, () => ok(core.readTake(bytes, 'take.c3d', undefined, {}), 'readTake'));
      const t = read.result.take;
      const beats = timed(runs, () => ok(core.trackBeats(audio.samples, audio.sampleRate, {}), 'trackBeats'));
      const keyposes = timed(runs, () => ok(core.extractKeyposes(t.positions, t.fps, beats.result.beats.times, {}), 'extractKeyposes'));
      const degara = timed(1, () => {
        const signal = essentia.arrayToVector(audio.samples);
        const r = essentia.BeatTrackerDegara(signal, 208, 40);
        const n = r.ticks.size();
        r.ticks.delete();
        signal.delete();
        return n;
      });

      status.textContent = 'timing the demo models';
      const demo = ok(core.synthesizeDemo({}), 'synthesizeDemo');
      const takes = demo.performers.map((p, i) => {
        const k = ok(core.extractKeyposes(p.positions, p.fps, demo.beats.times, {}), 'extractKeyposes');
        return { positions: p.positions, fps: p.fps, keyposeFrames: Int32Array.from(k.keyposes.map((x) => x.frame)), person: `Performer ${i + 1}` };
      });
      eigenTakes = takes;
      const style = timed(1, () => ok(core.recognizeStyle({ takes }), 'recognizeStyle'));
      status.textContent = 'done';
      return {
        take: { frames: t.frameCount, fps: t.fps, markers: t.sourceMarkerCount, durationS: t.frameCount / t.fps, bytes: bytes.length },
        music: { durationS: audio.samples.length / audio.sampleRate, sampleRate: audio.sampleRate },
        keyposeCount: keyposes.result.keyposes.length,
        ms: {
          readTake: read.medianMs, trackBeats: beats.medianMs, extractKeyposes: keyposes.medianMs,
          pipeline: read.medianMs + beats.medianMs + keyposes.medianMs, essentiaDegara: degara.medianMs,
          styleCall: style.medianMs,
        },
        style: { recognitionMs: style.result.recognitionMs ?? null, segments: style.result.segments?.length ?? null },
      };
    },
  };
  status.textContent = 'ready';
}

setUp().catch((error) => {
  status.textContent = `failed: ${error.message ?? error}`;
  window.benchError = String(error.message ?? error);
});
