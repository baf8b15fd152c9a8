// Beat trackers side by side in Debian's Chromium: our wasm trackBeats against essentia.js's
// BeatTrackerDegara and BeatTrackerMultiFeature on the same annotated audio, in one run. The page decodes each
// file with Web Audio at 44.1 kHz mono once and times every tracker on its main thread on that signal, in
// interleaved rounds; beats are scored here with our mir_eval implementation (scoreBeats from the node build
// of the same wasm core). The speed-up per file is essentia's fastest median / ours (median over the rounds);
// the table gives it for every file, their mean and their minimum against the target (TARGET_SPEEDUP).
//
//   node tests/bench/bench-beats-browser.mjs
//   KEYPOSE_WASM_DIR=build/h2-wasm KEYPOSE_BENCH_PORT=8091 KEYPOSE_DATA=../shared/data node tests/...
//   KEYPOSE_BENCH_ROUNDS=15 node tests/bench/bench-beats-browser.mjs   (default 9 rounds)
//
// Writes build/bench/beats-browser.md and .json and prints the table.
import fs from 'node:fs';
import os from 'node:os';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startStaticServer } from './browser/static-server.mjs';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const wasmDir = path.resolve(repo, process.env.KEYPOSE_WASM_DIR || 'build/wasm');
const dataDir = path.resolve(repo, process.env.KEYPOSE_DATA || '../shared/data');
const port = Number(process.env.KEYPOSE_BENCH_PORT || 8091);
const outDir = path.join(repo, 'build/bench');

// Annotated files whose beats reach past mir_eval's first 5 s (madmom's 2.8 s sample does not).
const FILES = [
  { audio: 'beats/ballroom_Waltz_Media-105901.wav', beats: 'beats/ballroom_Waltz_Media-105901.beats',
    bpmFile: 'beats/ballroom_Waltz_Media-105901.bpm' },
  { audio: 'beats/gtzan_country.00000.wav', beats: 'beats/gtzan_country.00000.beats',
    bpmFile: 'beats/gtzan_country.00000.bpm' },
  { audio: 'beats/bayesbeat/guitar_duple.flac', beats: 'beats/bayesbeat/guitar_duple.beats' },
  { audio: 'beats/bayesbeat/guitar_triple.flac', beats: 'beats/bayesbeat/guitar_triple.beats' },
  // Pop in 4/4 (steady) and expressive solo piano (rubato): the development files of the varying-tempo tracker.
  { audio: 'beats/more/tbd_easy_example.flac', beats: 'beats/more/tbd_easy_example.beats' },
  { audio: 'beats/more/fmp_chopin.wav', beats: 'beats/more/fmp_chopin.beats' },
];
const TRACKERS = ['ours', 'essentia BeatTrackerDegara', 'essentia BeatTrackerMultiFeature'];
// Interleaved rounds per file (every tracker once per round, after one untimed warm-up call each). Nine keep a
// run of the six files near two minutes (MultiFeature takes 1-2 s a call).
const ROUNDS = Number(process.env.KEYPOSE_BENCH_ROUNDS || 9);
// Issue 17: ours at least this many times faster than essentia's fastest tracker, on every file.
const TARGET_SPEEDUP = 10;

const LAUNCH_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic', '--mute-audio'];

function loadScorer() {
  const require = createRequire(import.meta.url);
  const js = path.join(wasmDir, 'keypose_core_node.cjs');
  const wasm = path.join(wasmDir, 'keypose_core_node.wasm');
  if (!fs.existsSync(js) || !fs.existsSync(path.join(wasmDir, 'keypose_core.mjs')))
    throw new Error(`no wasm build in ${wasmDir}: build keypose_core_web and keypose_core_node first`);
  return require(js)({ wasmBinary: fs.readFileSync(wasm) });
}

/** Beat times (first column) of an annotation file. */
function readBeats(file) {
  return Float64Array.from(fs.readFileSync(file, 'utf8').split('\n')
    .map((line) => line.trim().split(/\s+/)[0]).filter((x) => x !== '' && x !== undefined)
    .map(Number).filter(Number.isFinite));
}

function medianInterval(times) {
  const d = [];
  for (let i = 1; i < times.length; i++) d.push(times[i] - times[i - 1]);
  d.sort((a, b) => a - b);
  return d.length ? d[Math.floor(d.length / 2)] : NaN;
}

/** Reference tempo: the .bpm file when there is one, else 60 / the median annotated interval. */
function referenceBpm(file, beats) {
  if (file.bpmFile && fs.existsSync(path.join(dataDir, file.bpmFile)))
    return Number(fs.readFileSync(path.join(dataDir, file.bpmFile), 'utf8').trim());
  return 60 / medianInterval(beats);
}

function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = Math.floor(sorted.length / 2);
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

/**
 * Times every tracker on the loaded file in interleaved rounds: each round calls every tracker once, the order
 * rotating (ours, Degara, MultiFeature; Degara, MultiFeature, ours; ...), so that a change of load on the shared
 * machine, or a collection after a long call, falls on all of them alike. Two clocks per call: the page's wall
 * clock, and the CPU time of the page's main thread (Chromium's ThreadTime metric, read before and after),
 * which leaves out the time other processes took the core; less the median of an empty call's (the round
 * trip's own CPU). Beats from the last round.
 */
async function timeInRounds(page, threadTime, names, rounds) {
  const out = Object.fromEntries(names.map((n) => [n, { beats: null, ms: [], cpuMs: [] }]));
  const idle = [];
  const call = async (name) => {
    const before = await threadTime();
    const r = await page.evaluate((n) => (n ? window.bench.run(n) : window.bench.idle()), name);
    return { ...r, cpuMs: 1000 * (await threadTime() - before) };
  };
  for (let round = 0; round < rounds; round++) {
    idle.push((await call(null)).cpuMs);
    for (let k = 0; k < names.length; k++) {
      const name = names[(round + k) % names.length];
      const r = await call(name);
      out[name].ms.push(r.ms);
      out[name].cpuMs.push(r.cpuMs);
      out[name].beats = r.beats;
    }
  }
  const idleMs = median(idle);
  for (const t of Object.values(out)) {
    t.cpuMs = t.cpuMs.map((x) => Math.max(0, x - idleMs));
    t.medianMs = median(t.ms);
    t.minMs = Math.min(...t.ms);
    t.maxMs = Math.max(...t.ms);
    t.medianCpuMs = median(t.cpuMs);
  }
  return { trackers: out, idleCpuMs: idleMs };
}

const fixed = (x, digits) => (Number.isFinite(x) ? x.toFixed(digits) : '–');

function markdown(rows, speeds, meta) {
  const lines = [
    '# Beat trackers in Chromium: ours (wasm) vs essentia.js',
    '',
    `Chromium ${meta.browser}, essentia.js ${meta.essentiaVersion} (npm 0.1.3), keypose core ${meta.coreVersion}, ` +
      `wasm from \`${path.relative(repo, wasmDir)}\`, ${meta.cpus} CPUs (load average ${meta.loadBefore} before, ` +
      `${meta.loadAfter} after). Every tracker runs on the page's main thread on the same ` +
      'mono 44.1 kHz signal (Web Audio decodeAudioData at 44.1 kHz, channels averaged, once per file), ' +
      `input conversion and output copy included: per file one untimed warm-up call of each, then ${meta.rounds} ` +
      'rounds in which each runs once, the order rotating. Times are the medians over the rounds, scaled to 30 s ' +
      'of audio: wall clock, and CPU time of the main thread (ThreadTime, less an empty call\'s), which leaves ' +
      'out the time other processes took. Scores: mir_eval definitions (beats before 5 s ignored, ±70 ms), tempo ' +
      'within 4 % (acc1; acc2 also ×2, ×3, ½, ⅓) of 60 / median beat interval.',
    '',
    '| file | tracker | F | CMLt | AMLt | tempo (ref) | tempo ok | ms for 30 s (wall) | its min–max | CPU ms for 30 s |',
    '|---|---|---|---|---|---|---|---|---|---|',
  ];
  for (const r of rows) {
    lines.push(`| ${r.file} | ${r.tracker} | ${fixed(r.fMeasure, 3)} | ${fixed(r.cmlt, 3)} | ${fixed(r.amlt, 3)} | ` +
      `${fixed(r.tempoBpm, 1)} (${fixed(r.referenceBpm, 1)}) | ${r.acc1 ? 'yes' : r.acc2 ? 'multiple' : 'no'} | ` +
      `${fixed(r.msPer30s, 1)} | ${fixed(r.minMs * 30 / r.durationS, 1)}–${fixed(r.maxMs * 30 / r.durationS, 1)} | ` +
      `${fixed(r.cpuMsPer30s, 1)} |`);
  }
  lines.push('');
  const mean = (tracker, key) => {
    const v = rows.filter((r) => r.tracker === tracker).map((r) => r[key]);
    return v.reduce((a, b) => a + b, 0) / v.length;
  };
  lines.push('| tracker | mean F | mean CMLt | mean AMLt | mean ms for 30 s (wall) | mean CPU ms for 30 s |',
    '|---|---|---|---|---|---|');
  for (const tracker of TRACKERS)
    lines.push(`| ${tracker} | ${fixed(mean(tracker, 'fMeasure'), 3)} | ${fixed(mean(tracker, 'cmlt'), 3)} | ` +
      `${fixed(mean(tracker, 'amlt'), 3)} | ${fixed(mean(tracker, 'msPer30s'), 1)} | ` +
      `${fixed(mean(tracker, 'cpuMsPer30s'), 1)} |`);
  lines.push('', `Speed-up per file: essentia's fastest tracker's median time / ours (target ≥ ${TARGET_SPEEDUP}× on ` +
    'every file), in wall-clock and in CPU time.', '',
  '| file | ours, ms for 30 s | essentia\'s fastest, ms | speed-up (wall) | ours, CPU ms | essentia\'s fastest, CPU ms | ' +
    'speed-up (CPU) |', '|---|---|---|---|---|---|---|');
  for (const s of speeds)
    lines.push(`| ${s.file} | ${fixed(s.oursMs, 1)} | ${fixed(s.fastestMs, 1)} (${s.fastest.replace('essentia ', '')}) | ` +
      `${fixed(s.speedup, 1)}× | ${fixed(s.oursCpuMs, 1)} | ${fixed(s.fastestCpuMs, 1)} | ${fixed(s.cpuSpeedup, 1)}× |`);
  const summary = (key, label) => {
    const worst = speeds.reduce((a, b) => (b[key] < a[key] ? b : a));
    const verdict = worst[key] >= TARGET_SPEEDUP ? `every file meets the ${TARGET_SPEEDUP}× target`
      : `BELOW the ${TARGET_SPEEDUP}× target`;
    const m = speeds.reduce((a, s) => a + s[key], 0) / speeds.length;
    return `${label}: mean speed-up over the ${speeds.length} files ${fixed(m, 1)}×, minimum ` +
      `${fixed(worst[key], 1)}× (${worst.file}): ${verdict}.`;
  };
  lines.push('', summary('speedup', 'Wall clock'), '', summary('cpuSpeedup', 'CPU time'), '');
  return lines.join('\n');
}

async function main() {
  const scorer = await loadScorer();
  const mounts = {
    '/bench/': path.join(repo, 'tests/bench/browser'),
    '/essentia/': path.join(repo, 'node_modules/essentia.js/dist'),
    '/wasm/': wasmDir,
    '/data/': dataDir,
  };
  const server = await startStaticServer(mounts, port);
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: LAUNCH_ARGS });
  const rows = [];
  const speeds = [];
  const load = () => os.loadavg().map((x) => x.toFixed(2)).join(' ');
  const meta = { browser: browser.version(), rounds: ROUNDS, cpus: os.cpus().length, loadBefore: load() };
  try {
    const page = await browser.newPage();
    page.on('pageerror', (e) => console.error(`page error: ${e.message}`));
    const outside = [];
    page.on('request', (request) => {
      if (!request.url().startsWith(`http://127.0.0.1:${port}/`)) outside.push(request.url());
    });
    await page.goto(`http://127.0.0.1:${port}/bench/bench.html`);
    await page.waitForFunction(() => window.bench || window.benchError, null, { timeout: 60_000 });
    const failed = await page.evaluate(() => window.benchError);
    if (failed) throw new Error(`bench page: ${failed}`);
    Object.assign(meta, await page.evaluate(() => ({
      essentiaVersion: window.bench.essentiaVersion, coreVersion: window.bench.coreVersion })));
    const pageTrackers = await page.evaluate(() => window.bench.trackers);
    if (pageTrackers.join() !== TRACKERS.join()) throw new Error(`bench page has trackers ${pageTrackers.join(', ')}`);
    const session = await page.context().newCDPSession(page);
    await session.send('Performance.enable');
    const threadTime = async () => (await session.send('Performance.getMetrics')).metrics
      .find((m) => m.name === 'ThreadTime').value;

    for (const file of FILES) {
      if (!fs.existsSync(path.join(dataDir, file.audio))) {
        console.error(`skipped (absent): ${file.audio}`);
        continue;
      }
      const reference = readBeats(path.join(dataDir, file.beats));
      const refBpm = referenceBpm(file, reference);
      const result = await page.evaluate((url) => window.bench.load(url), `/data/${file.audio}`);
      Object.assign(result, await timeInRounds(page, threadTime, TRACKERS, ROUNDS));
      const perFile = [];
      for (const [tracker, t] of Object.entries(result.trackers)) {
        const estimated = Float64Array.from(t.beats);
        const s = scorer.scoreBeats(reference, estimated);
        if (!s.ok) throw new Error(`scoreBeats(${file.audio}, ${tracker}): ${s.error.message}`);
        const tempoBpm = 60 / medianInterval(estimated);
        const tempo = Number.isFinite(tempoBpm) ? scorer.scoreTempo(tempoBpm, refBpm) : { acc1: false, acc2: false };
        perFile.push({ file: path.basename(file.audio), tracker, fMeasure: s.fMeasure, cmlt: s.cmlt, amlt: s.amlt,
          tempoBpm, referenceBpm: refBpm, acc1: tempo.acc1, acc2: tempo.acc2, beats: t.beats.length,
          medianMs: t.medianMs, minMs: t.minMs, maxMs: t.maxMs, runsMs: t.ms, medianCpuMs: t.medianCpuMs,
          runsCpuMs: t.cpuMs, durationS: result.durationS, msPer30s: t.medianMs * 30 / result.durationS,
          cpuMsPer30s: t.medianCpuMs * 30 / result.durationS });
      }
      const ours = perFile.find((r) => r.tracker === 'ours');
      const essentia = perFile.filter((r) => r.tracker.startsWith('essentia'));
      const fastest = essentia.reduce((a, b) => (b.medianMs < a.medianMs ? b : a));
      const fastestCpu = essentia.reduce((a, b) => (b.medianCpuMs < a.medianCpuMs ? b : a));
      speeds.push({ file: ours.file, oursMs: ours.msPer30s, fastest: fastest.tracker, fastestMs: fastest.msPer30s,
        speedup: fastest.medianMs / ours.medianMs, oursCpuMs: ours.cpuMsPer30s, fastestCpu: fastestCpu.tracker,
        fastestCpuMs: fastestCpu.cpuMsPer30s, cpuSpeedup: fastestCpu.medianCpuMs / ours.medianCpuMs,
        idleCpuMs: result.idleCpuMs });
      rows.push(...perFile);
    }
    if (outside.length) throw new Error(`the bench page asked outside the machine: ${outside.join(', ')}`);
    meta.loadAfter = load();
    meta.meanSpeedup = speeds.reduce((a, s) => a + s.speedup, 0) / speeds.length;
    meta.minSpeedup = Math.min(...speeds.map((s) => s.speedup));
    meta.meanCpuSpeedup = speeds.reduce((a, s) => a + s.cpuSpeedup, 0) / speeds.length;
    meta.minCpuSpeedup = Math.min(...speeds.map((s) => s.cpuSpeedup));
  } finally {
    await browser.close();
    server.close();
  }
  const table = markdown(rows, speeds, meta);
  fs.mkdirSync(outDir, { recursive: true });
  fs.writeFileSync(path.join(outDir, 'beats-browser.md'), table);
  fs.writeFileSync(path.join(outDir, 'beats-browser.json'), JSON.stringify({ meta, targetSpeedup: TARGET_SPEEDUP, speeds, rows },
    null, 2));
  console.log(table);
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
