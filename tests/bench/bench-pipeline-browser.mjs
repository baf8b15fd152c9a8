// The whole pipeline in Debian's Chromium, on real data made long: 3 minutes of a 120 fps, 44-marker HDM05 C3D
// (played back and forth) with a real song repeated under it — read, beats, energy, candidates and keyposes, as
// the app runs them — plus the Eigen motion view's model of the demo's 8 performers and a style recognition. The
// peers measured in the same run: essentia.js's fastest beat tracker (BeatTrackerDegara) on the same music, and
// the full lowDim call (every performer rebuilt) for the Eigen motion view.
//
//   node tests/bench/bench-pipeline-browser.mjs        (KEYPOSE_WASM_DIR, KEYPOSE_DATA, KEYPOSE_BENCH_PORT)
//
// Writes build/bench/pipeline-browser.md and .json and prints the table.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startStaticServer } from './browser/static-server.mjs';
import { longC3d, longWav, readBytes } from './long-take-input.mjs';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const wasmDir = path.resolve(repo, process.env.KEYPOSE_WASM_DIR || 'build/wasm');
const dataDir = path.resolve(repo, process.env.KEYPOSE_DATA || '../shared/data');
const port = Number(process.env.KEYPOSE_BENCH_PORT || 8092);
const outDir = path.join(repo, 'build/bench');
const inputDir = path.join(outDir, 'pipeline-input');
const MINUTES = 3;
const FPS = 120;
const LAUNCH_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic', '--mute-audio'];

const fixed = (v, d = 1) => (Number.isFinite(v) ? v.toFixed(d) : '–');

function markdown(r, browserVersion) {
  const m = r.ms;
  const e = r.eigen;
  return [
    `Pipeline in Chromium ${browserVersion} (wasm core on the page's main thread, median of 3 runs): ` +
      `${fixed(r.take.durationS / 60, 1)} min of ${r.take.fps} fps motion, ${r.take.markers} markers ` +
      `(${(r.take.bytes / 1e6).toFixed(1)} MB C3D), ${fixed(r.music.durationS, 0)} s of music, ${r.keyposeCount} keyposes.`,
    '',
    '| stage | ms | target |',
    '|---|---|---|',
    `| read the C3D (readTake: parse, map to the body, fill, smooth) | ${fixed(m.readTake)} | |`,
    `| beats (trackBeats) | ${fixed(m.trackBeats)} | |`,
    `| energy, candidates, keyposes (extractKeyposes) | ${fixed(m.extractKeyposes)} | |`,
    `| **the whole pipeline** | **${fixed(m.pipeline)}** | < 300 |`,
    `| peer: essentia.js BeatTrackerDegara on the same music | ${fixed(m.essentiaDegara)} | |`,
    `| one style recognition (both modes, mean over the demo's segments) | ${fixed(r.style.recognitionMs, 2)} | < 5 |`,
    '',
    `The Eigen motion view of the demo's 8 performers (median of ${EIGEN_RUNS} calls; CPU: the page's main thread):`,
    '',
    '| call | ms | CPU ms | target |',
    '|---|---|---|---|',
    `| lowDimModel: the prototypes, the shown performer rebuilt with 1–6 dims | ${fixed(e.model.wallMs)} | ${fixed(e.model.cpuMs)} | < 50 |`,
    `| lowDimRebuild: another performer from the kept model | ${fixed(e.rebuild.wallMs)} | ${fixed(e.rebuild.cpuMs)} | |`,
    `| peer: lowDim, every performer rebuilt with 1–6 dims (the view's call before) | ${fixed(e.full.wallMs)} | ${fixed(e.full.cpuMs)} | |`,
    '',
    `The whole pipeline takes ${fixed(100 * m.pipeline / m.essentiaDegara, 0)} % of the time essentia.js needs ` +
      'for the beats alone.',
    `The Eigen motion view takes ${fixed(e.model.wallMs)} ms (${fixed(e.model.cpuMs)} ms of CPU; target < 50: ` +
      `${Math.max(e.model.wallMs, e.model.cpuMs) < 50 ? 'met' : e.model.cpuMs < 50 ? 'met in CPU time' : 'missed'}), ` +
      `${fixed(e.full.cpuMs / e.model.cpuMs, 1)}× less CPU than the full lowDim call of the same run.`,
    '',
  ].join('\n');
}

// Each Eigen motion call, EIGEN_RUNS times: the page's wall clock and the CPU time of its main thread
// (Chromium's ThreadTime metric), medians. On a shared machine the CPU time is the figure that does not count
// the time other processes took.
const EIGEN_RUNS = 5;
async function timeEigenCalls(page) {
  const session = await page.context().newCDPSession(page);
  await session.send('Performance.enable');
  const threadTime = async () => (await session.send('Performance.getMetrics')).metrics
    .find((m) => m.name === 'ThreadTime').value;
  const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
  const out = {};
  for (const name of ['model', 'rebuild', 'full']) {
    const wall = [];
    const cpu = [];
    for (let i = 0; i < EIGEN_RUNS; i++) {
      const before = await threadTime();
      wall.push(await page.evaluate((n) => window.pipeline.eigenCall(n), name));
      cpu.push(1000 * (await threadTime() - before));
    }
    out[name] = { wallMs: median(wall), cpuMs: median(cpu) };
  }
  return out;
}

async function main() {
  const c3d = path.join(dataDir, 'hdm05-cmu/HDM_bd_05-01_01_120.c3d');
  const wav = path.join(dataDir, 'beats/gtzan_country.00000.wav');
  for (const f of [c3d, wav]) if (!fs.existsSync(f)) throw new Error(`benchmark data absent: ${f}`);
  fs.mkdirSync(inputDir, { recursive: true });
  fs.writeFileSync(path.join(inputDir, 'take.c3d'), longC3d(readBytes(c3d), MINUTES * 60 * FPS));
  fs.writeFileSync(path.join(inputDir, 'music.wav'), longWav(readBytes(wav), MINUTES * 60));

  const server = await startStaticServer({
    '/bench/': path.join(repo, 'tests/bench/browser'),
    '/essentia/': path.join(repo, 'node_modules/essentia.js/dist'),
    '/wasm/': wasmDir,
    '/input/': inputDir,
  }, port);
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: LAUNCH_ARGS });
  let result;
  try {
    const page = await browser.newPage();
    page.on('pageerror', (e) => console.error(`page error: ${e.message}`));
    await page.goto(`http://127.0.0.1:${port}/bench/pipeline.html`);
    await page.waitForFunction(() => window.pipeline || window.benchError, null, { timeout: 60_000 });
    const failed = await page.evaluate(() => window.benchError);
    if (failed) throw new Error(`pipeline page: ${failed}`);
    result = await page.evaluate(() => window.pipeline.run({ take: '/input/take.c3d', music: '/input/music.wav' }));
    result.eigen = await timeEigenCalls(page);
    result.browser = browser.version();
  } finally {
    await browser.close();
    server.close();
  }
  const table = markdown(result, result.browser);
  fs.writeFileSync(path.join(outDir, 'pipeline-browser.md'), table);
  fs.writeFileSync(path.join(outDir, 'pipeline-browser.json'), JSON.stringify(result, null, 2));
  console.log(table);
}

main().catch((error) => {
  console.error(error.message ?? error);
  process.exit(1);
});
