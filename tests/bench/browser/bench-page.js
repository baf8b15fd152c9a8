// The benchmark page: decodes audio with Web Audio, runs our wasm trackBeats and essentia.js's
// BeatTrackerDegara and BeatTrackerMultiFeature on the same mono 44.1 kHz signal, all on this page's main
// thread, and times each call (input conversion and output copy included). The driver calls window.bench.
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

function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = Math.floor(sorted.length / 2);
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

/**
 * Times every tracker on one signal in interleaved rounds: first one untimed call of each (the wasm tiers up
 * and each heap grows to the file's size; discarded for all alike), then `rounds` rounds in which every tracker
 * runs once, the order rotating from round to round (ours, Degara, MultiFeature; Degara, MultiFeature, ours;
 * ...) so that a change of load on a shared machine, or a collection after a long call, falls on all of them
 * alike. Every call gets the same decoded Float32Array. Beats from the last round; each time, their median.
 */
function timeInRounds(trackers, rounds, audio) {
  const names = Object.keys(trackers);
  const out = {};
  for (const name of names) {
    trackers[name](audio.samples, audio.sampleRate); // warm-up, not timed
    out[name] = { beats: null, ms: [] };
  }
  for (let round = 0; round < rounds; round++) {
    for (let k = 0; k < names.length; k++) {
      const name = names[(round + k) % names.length];
      const start = performance.now();
      const beats = trackers[name](audio.samples, audio.sampleRate);
      out[name].ms.push(performance.now() - start);
      out[name].beats = Array.from(beats);
    }
  }
  for (const result of Object.values(out)) {
    result.medianMs = median(result.ms);
    result.minMs = Math.min(...result.ms);
    result.maxMs = Math.max(...result.ms);
  }
  return out;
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

  window.bench = {
    essentiaVersion: essentia.version,
    coreVersion: core.version(),
    /** Decodes `url` once, runs every tracker in `rounds` interleaved rounds, returns beats and timings. */
    async runFile(url, rounds) {
      status.textContent = `decoding ${url}`;
      const audio = await decodeMono(url);
      const out = { durationS: audio.samples.length / audio.sampleRate, sampleRate: audio.sampleRate,
        channels: audio.channels, trackers: {} };
      status.textContent = `tracking ${url}`;
      out.trackers = timeInRounds(trackers, rounds, audio);
      status.textContent = `done ${url}`;
      return out;
    },
  };
  status.textContent = 'ready';
}

setUp().catch((error) => {
  status.textContent = `failed: ${error.message ?? error}`;
  window.benchError = String(error.message ?? error);
});
