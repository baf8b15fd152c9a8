// The benchmark page: decodes audio with Web Audio, runs our wasm trackBeats and essentia.js's
// BeatTrackerDegara and BeatTrackerMultiFeature on the same mono 44.1 kHz signal, all on this page's main
// thread, and times each call (input conversion and output copy included). The driver
// (tests/bench/bench-beats-browser.mjs) calls window.bench: load a file, then one call at a time in the order it
// chooses, reading the main thread's CPU time around each.
import Essentia from '/essentia/essentia.js-core.es.js';
import createCore from '/wasm/keypose_core.mjs';

const RATE = 44100; // what essentia's beat trackers expect

const status = document.getElementById('status');

/** Decodes a file's bytes at 44.1 kHz (Web Audio resamples while decoding) and mixes it to mono. */
async function decodeMono(url) {
  const bytes = await (await fetch(url)).arrayBuffer();
  const context = new OfflineAudioContext(1, 1, RATE);
  const buffer = await context.decodeAudioData(bytes);
  const mono = new Float32Array(buffer.length);
  for (let c = 0; c < buffer.numberOfChannels; c++) {
    const channel = buffer.getChannelData(c);
    for (let i = 0; i < mono.length; i++) mono[i] += channel[i] / buffer.numberOfChannels;
  }
  return { samples: mono, sampleRate: buffer.sampleRate, channels: buffer.numberOfChannels };
}

async function setUp() {
  const core = await createCore();
  const essentia = new Essentia(await window.EssentiaWASM());
  const essentiaTracker = (name) => (samples) => {
    const signal = essentia.arrayToVector(samples);
    const result = essentia[name](signal, 208, 40);
    const ticks = result.ticks.size() > 0 ? essentia.vectorToArray(result.ticks) : new Float32Array(0);
    result.ticks.delete();
    signal.delete();
    return ticks;
  };
  const trackers = {
    ours: (samples, rate) => {
      const r = core.trackBeats(samples, rate, {});
      if (!r.ok) throw new Error(`trackBeats: ${r.error.message}`);
      return r.beats.times;
    },
    'essentia BeatTrackerDegara': essentiaTracker('BeatTrackerDegara'),
    'essentia BeatTrackerMultiFeature': essentiaTracker('BeatTrackerMultiFeature'),
  };

  let audio = null;
  window.bench = {
    essentiaVersion: essentia.version,
    coreVersion: core.version(),
    trackers: Object.keys(trackers),
    /**
     * Decodes `url` once (every tracker gets this same Float32Array) and calls each tracker once, untimed: the
     * wasm tiers up and each heap grows to the file's size, for all alike.
     */
    async load(url) {
      status.textContent = `decoding ${url}`;
      audio = await decodeMono(url);
      for (const track of Object.values(trackers)) track(audio.samples, audio.sampleRate);
      status.textContent = `tracking ${url}`;
      return { durationS: audio.samples.length / audio.sampleRate, sampleRate: audio.sampleRate,
        channels: audio.channels };
    },
    /** One timed call of tracker `name` on the loaded signal: its wall-clock ms and its beats. */
    run(name) {
      const start = performance.now();
      const beats = trackers[name](audio.samples, audio.sampleRate);
      return { ms: performance.now() - start, beats: Array.from(beats) };
    },
    /** Nothing: the driver's round trip alone, to take out of the CPU times. */
    idle() {
      return { ms: 0, beats: [] };
    },
  };
  status.textContent = 'ready';
}

setUp().catch((error) => {
  status.textContent = `failed: ${error.message ?? error}`;
  window.benchError = String(error.message ?? error);
});
