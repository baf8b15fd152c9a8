// The 30-minute take of the memory measurements (tests/wasm/memory.test.mjs, tests/bench/bench-memory.mjs): a
// synthetic 120 fps, 41-marker float C3D made from the demo's dancer, and a fresh core module to read it in
// (wasm memory only grows, so HEAP8.buffer.byteLength after one call on a fresh module is that call's peak,
// rounded up to the growth step). The module is build/wasm's node build, or $KEYPOSE_WASM_DIR's.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { repoRoot } from './load-core.mjs';

const require = createRequire(import.meta.url);
const wasmDir = path.resolve(repoRoot, process.env.KEYPOSE_WASM_DIR || 'build/wasm');

// A fresh module per measurement: its heap starts small and holds only what the measured call needed.
export function freshCore() {
  const create = require(path.join(wasmDir, 'keypose_core_node.cjs'));
  return create({ wasmBinary: fs.readFileSync(path.join(wasmDir, 'keypose_core_node.wasm')) });
}

export const FPS = 120;
export const MINUTES = 30;
export const FRAMES = MINUTES * 60 * FPS;

// The 41 markers of the CMU/HDM05 Vicon set: the 33 of the body model and 8 more, each placed between two
// body markers (the mapper ignores them, but the reader and its memory must carry them).
const EXTRA_MARKERS = {
  RBAK: ['C7', 'RSHO'], LUPA: ['LSHO', 'LELB'], RUPA: ['RSHO', 'RELB'], LFRM: ['LELB', 'LWRA'],
  RFRM: ['RELB', 'RWRA'], RTHI: ['RFWT', 'RKNE'], LSHN: ['LKNE', 'LANK'], RSHN: ['RKNE', 'RANK'],
};

export const MB = 1024 * 1024;
export const mb = (bytes) => `${(bytes / MB).toFixed(0)} MB`;

/**
 * An Intel-float C3D (mm, +Z up) of `frames` frames: frame f is frame f of `motion` played forwards, then
 * backwards (no jump at the seams). POINT:FRAMES overflows 16 bits, so the count is in
 * TRIAL:ACTUAL_START_FIELD/ACTUAL_END_FIELD (as Vicon writes long trials).
 */
function longC3d({ motion, labels, frames, rate }) {
  const markers = labels.length;
  const params = [];
  const i8 = (v) => params.push(v & 0xff);
  const i16 = (v) => { i8(v); i8(v >> 8); };
  const bytes = (list) => list.forEach(i8);
  const ascii = (s) => bytes([...Buffer.from(s, 'latin1')]);
  const f32 = (v) => { const b = Buffer.alloc(4); b.writeFloatLE(v); return [...b]; };
  const i16s = (list) => list.flatMap((v) => [v & 0xff, (v >> 8) & 0xff]);
  const group = (id, name) => { i8(name.length); i8(-id); ascii(name); i16(3); i8(0); };
  const entry = (id, name, type, dims, data) => {
    i8(name.length); i8(id); ascii(name);
    i16(2 + 2 + dims.length + data.length + 1);  // offset from this word to the next entry
    i8(type); i8(dims.length); bytes(dims); bytes(data); i8(0);
  };
  const paramBlocks = 4;
  const dataBlock = 2 + paramBlocks;
  group(1, 'POINT');
  entry(1, 'USED', 2, [], i16s([markers]));
  entry(1, 'FRAMES', 2, [], i16s([frames > 0xffff ? 0xffff : frames]));
  entry(1, 'SCALE', 4, [], f32(-1));
  entry(1, 'RATE', 4, [], f32(rate));
  entry(1, 'DATA_START', 2, [], i16s([dataBlock]));
  entry(1, 'UNITS', -1, [2], [...Buffer.from('mm')]);
  entry(1, 'LABELS', -1, [8, markers], [...Buffer.from(labels.map((l) => l.padEnd(8, ' ')).join(''), 'latin1')]);
  group(2, 'TRIAL');
  entry(2, 'ACTUAL_START_FIELD', 2, [2], i16s([1, 0]));
  entry(2, 'ACTUAL_END_FIELD', 2, [2], i16s([frames & 0xffff, frames >>> 16]));
  i16(0);  // end of the chain
  assert.ok(params.length + 4 <= paramBlocks * 512);

  const dataStart = (dataBlock - 1) * 512;
  const file = new Uint8Array(dataStart + frames * markers * 16);
  const view = new DataView(file.buffer);
  file[0] = 2; file[1] = 0x50;
  view.setInt16(2, markers, true);
  view.setInt16(6, 1, true);
  view.setUint16(8, Math.min(frames, 0xffff), true);
  view.setFloat32(12, -1, true);
  view.setInt16(16, dataBlock, true);
  view.setFloat32(20, rate, true);
  file.set([0, 0x50, paramBlocks, 84], 512);
  file.set(params, 516);
  const samples = new Float32Array(file.buffer, dataStart, frames * markers * 4);  // x, y, z, residual 0
  const { positions, frameCount, columns } = motion;
  for (let f = 0; f < frames; f++) {
    const lap = Math.floor(f / frameCount);
    const at = f % frameCount;
    const source = (lap % 2 === 0 ? at : frameCount - 1 - at) * 99;
    const o = f * markers * 4;
    for (let m = 0; m < markers; m++) {
      const [a, b] = columns[m];
      for (let c = 0; c < 3; c++)
        samples[o + 4 * m + c] = 500 * (positions[source + 3 * a + c] + positions[source + 3 * b + c]);
    }
  }
  return file;
}

// One synthetic performer (the demo's dancer at 120 fps), as 41 Vicon markers: columns[m] names the two body
// markers whose mean is marker m (the same one twice for a body marker).
async function fortyOneMarkerMotion() {
  const core = await freshCore();
  const demo = core.synthesizeDemo({ performers: 1, fps: FPS, music: false });
  assert.equal(demo.ok, true, JSON.stringify(demo.error));
  const dancer = demo.performers[0];
  const index = new Map(dancer.labels.map((label, i) => [label.split(':').pop(), i]));
  const labels = [...dancer.labels.map((l) => l.split(':').pop()), ...Object.keys(EXTRA_MARKERS)];
  const columns = labels.map((l) => (EXTRA_MARKERS[l] ?? [l, l]).map((name) => index.get(name)));
  assert.equal(labels.length, 41);
  assert.ok(columns.flat().every((c) => c !== undefined));
  return { labels, motion: { positions: dancer.positions, frameCount: dancer.frameCount, columns } };
}

/** The 30-minute C3D, its labels and its decoded size (#frames × 41 markers × 3 × 4 bytes). */
export async function thirtyMinuteC3d() {
  const { labels, motion } = await fortyOneMarkerMotion();
  const file = longC3d({ motion, labels, frames: FRAMES, rate: FPS });
  return { file, labels, decodedBytes: FRAMES * labels.length * 3 * 4 };
}
