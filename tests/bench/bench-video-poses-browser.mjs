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

// CPU seconds used by Chromium (every process under this one: the browser, its renderer, its GPU process with
// SwiftShader) from /proc: on a loaded shared machine the wall clock counts other people's work, this does not.
const TICKS_PER_SECOND = 100;  // Linux's USER_HZ
function chromiumCpuSeconds(rootPid) {
  const procs = fs.readdirSync('/proc').filter((d) => /^\d+$/.test(d)).map((pid) => {
    try {
      const stat = fs.readFileSync(`/proc/${pid}/stat`, 'utf8');
      const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      return { pid: Number(pid), parent: Number(fields[1]), ticks: Number(fields[11]) + Number(fields[12]) };
    } catch {
      return null;  // ended meanwhile
    }
  }).filter(Boolean);
  const mine = new Set([rootPid]);  // the root (this node process, serving the page) is left out below
  for (let grew = true; grew;) {
    grew = false;
    for (const p of procs) if (!mine.has(p.pid) && mine.has(p.parent)) { mine.add(p.pid); grew = true; }
  }
  return procs.filter((p) => mine.has(p.pid) && p.pid !== rootPid).reduce((sum, p) => sum + p.ticks, 0) / TICKS_PER_SECOND;
}
const session = await openPoseTakePage();
const rows = [];
try {
  for (const run of RUNS) {
    await session.reload();  // each estimator on a page of its own: the two MediaPipe builds do not share a page
    const before = load();
    // A one-frame run first, then the measured one: the difference of their CPU is the frames' alone, without
    // the model's loading (the CPU landmarker is kept between runs on the page, the WebGL solution is not).
    const options = { rate: RATE, estimator: run.estimator, model: run.model };
    let cpuBefore = chromiumCpuSeconds(process.pid);
    const one = await session.estimate(video, { ...options, maxSeconds: 1 / RATE });
    const oneCpu = chromiumCpuSeconds(process.pid) - cpuBefore;
    cpuBefore = chromiumCpuSeconds(process.pid);
    const r = await session.estimate(video, { ...options, maxSeconds: run.seconds });
    const cpuSeconds = chromiumCpuSeconds(process.pid) - cpuBefore;
    // Nobody found in the whole street frame is a result too (it says so in the table); an estimator that fails is not.
    if (!Number.isFinite(one.secondsPerFrame) || !Number.isFinite(r.secondsPerFrame)) throw new Error(`${run.estimator} ${run.model}: ${one.error ?? r.error}`);
    const row = { ...run, frames: r.frames, posedFrames: r.posedFrames, confidentFrames: r.confidentFrames, secondsPerFrame: r.secondsPerFrame,
      framesPerSecond: 1 / r.secondsPerFrame, loadSeconds: r.loadSeconds,
      cpuSecondsPerFrame: (cpuSeconds - oneCpu) / (r.frames - 1), size: `${r.width}×${r.height}`, load: `${before} → ${load()}` };
    rows.push(row);
    console.log(`${run.estimator} ${run.model}: ${row.framesPerSecond.toFixed(2)} frames/s, ${row.cpuSecondsPerFrame.toFixed(3)} CPU s/frame `
      + `(${row.frames} frames, ${row.posedFrames} with a pose, ${row.confidentFrames} with every limb seen; load ${row.load})`);
  }
} finally {
  await session.close();
}
const webglFull = rows.find((r) => r.estimator === 'webgl' && r.model === 'full');
const table = [
  `Pose estimation of a ${rows[0].size} video (${path.basename(video)}) in headless Chromium, ${os.cpus().length} cores, ` +
    `${os.cpus()[0].model}; frames drawn at most 640 px wide, as the studio does; seek, draw, estimate per frame.`,
  '',
  '| path | model | frames (with a pose) | frames/s (wall) | × WebGL full | Chromium CPU s/frame | load average before → after | model load s |',
  '|---|---|---|---|---|---|---|---|',
  ...rows.map((r) => `| ${r.estimator === 'cpu' ? 'tasks-vision CPU (XNNPACK)' : '@mediapipe/pose WebGL (software)'} | ${r.model} | ${r.frames} (${r.posedFrames}) | ` +
    `${r.framesPerSecond.toFixed(2)} | ${(r.framesPerSecond / webglFull.framesPerSecond).toFixed(1)} | ${r.cpuSecondsPerFrame.toFixed(3)} | ${r.load} | ${r.loadSeconds.toFixed(1)} |`),
  '',
].join('\n');
fs.mkdirSync(outDir, { recursive: true });
fs.writeFileSync(path.join(outDir, 'video-poses-browser.md'), table);
fs.writeFileSync(path.join(outDir, 'video-poses-browser.json'), `${JSON.stringify(rows, null, 2)}\n`);
console.log(`\n${table}`);
