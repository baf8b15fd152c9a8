// Pose estimation from a 720p video in Debian's headless Chromium on this machine, through the studio's own pipeline
// (the built app's pose-take.html: seek, draw the frame at most 640 px wide, estimate, landmarks to joints): the
// legacy WebGL solution (@mediapipe/pose, software WebGL without a GPU) against the CPU path (@mediapipe/tasks-vision
// PoseLandmarker, XNNPACK in wasm SIMD) with each BlazePose landmark model, in the same run. The load average is
// printed with each row: the machine is shared.
//
//   node tests/bench/bench-video-poses-browser.mjs   (KEYPOSE_DATA; needs dist/, bash scripts/build.sh)
//
// Writes build/bench/video-poses-browser.md and .json and prints the table.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { openPoseTakePage } from '../../scripts/estimate-videos.mjs';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const dataDir = path.resolve(repo, process.env.KEYPOSE_DATA || '../shared/data');
const video = path.join(dataDir, 'video/openpose_couple_street.mp4');  // H.264 1280×720, 4.1 s
const outDir = path.join(repo, 'build/bench');
const RATE = 10;
// The WebGL path takes seconds a frame here: fewer frames, so the run stays within minutes.
const RUNS = [
  { estimator: 'webgl', model: 'lite', seconds: 1 },
  { estimator: 'webgl', model: 'full', seconds: 1 },
  { estimator: 'cpu', model: 'lite', seconds: 4 },
  { estimator: 'cpu', model: 'full', seconds: 4 },
  { estimator: 'cpu', model: 'heavy', seconds: 4 },
];

if (!fs.existsSync(video)) {
  console.log(`skipped: ${video} is missing (KEYPOSE_DATA)`);
  process.exit(0);
}
const load = () => os.loadavg()[0].toFixed(1);
const session = await openPoseTakePage();
const rows = [];
try {
  for (const run of RUNS) {
    const before = load();
    const r = await session.estimate(video, { rate: RATE, maxSeconds: run.seconds, estimator: run.estimator, model: run.model });
    if (!r.ok) throw new Error(`${run.estimator} ${run.model}: ${r.error}`);
    const row = { ...run, frames: r.frames, confidentFrames: r.confidentFrames, secondsPerFrame: r.secondsPerFrame,
      framesPerSecond: 1 / r.secondsPerFrame, loadSeconds: r.loadSeconds, size: `${r.width}×${r.height}`, load: `${before} → ${load()}` };
    rows.push(row);
    console.log(`${run.estimator} ${run.model}: ${row.framesPerSecond.toFixed(2)} frames/s (${row.frames} frames, ${row.confidentFrames} confident; load ${row.load})`);
  }
} finally {
  await session.close();
}
const webglFull = rows.find((r) => r.estimator === 'webgl' && r.model === 'full');
const table = [
  `Pose estimation of a ${rows[0].size} video (${path.basename(video)}) in headless Chromium, ${os.cpus().length} cores, ` +
    `${os.cpus()[0].model}; frames drawn at most 640 px wide, as the studio does; seek, draw, estimate per frame.`,
  '',
  '| path | model | frames | frames/s | s/frame | × WebGL full | load before → after | model load s |',
  '|---|---|---|---|---|---|---|---|',
  ...rows.map((r) => `| ${r.estimator === 'cpu' ? 'tasks-vision CPU (XNNPACK)' : '@mediapipe/pose WebGL (software)'} | ${r.model} | ${r.frames} | ` +
    `${r.framesPerSecond.toFixed(2)} | ${r.secondsPerFrame.toFixed(3)} | ${(r.framesPerSecond / webglFull.framesPerSecond).toFixed(1)} | ${r.load} | ${r.loadSeconds.toFixed(1)} |`),
  '',
].join('\n');
fs.mkdirSync(outDir, { recursive: true });
fs.writeFileSync(path.join(outDir, 'video-poses-browser.md'), table);
fs.writeFileSync(path.join(outDir, 'video-poses-browser.json'), `${JSON.stringify(rows, null, 2)}\n`);
console.log(`\n${table}`);
