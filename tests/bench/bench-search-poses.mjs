// Pose search at archive scale: one query's latency over 1,000,000 synthetic descriptors through the wasm core
// (searchPoses: SIMD f32x4 brute force, core/archive/nearest_poses.cpp) against a plain JavaScript loop over
// the same descriptors in the same run, for Float32Array (body heights) and the archive's Int16Array blob values,
// with and without the mirror image. The first call copies the descriptors into the core (timed apart); the
// target is a query over 1,000,000 keyposes in under 20 ms.
//
//   node tests/bench/bench-search-poses.mjs [COUNT]      (KEYPOSE_WASM_DIR)
//
// Writes build/bench/search-poses.md and .json and prints the table.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadCore } from '../wasm/load-core.mjs';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const outDir = path.join(repo, 'build/bench');
const DIM = 96;
const COUNT = Number(process.argv[2] || 1_000_000);
const RUNS = 7;
const TARGET_MS = 20;

function synthetic(count) {
  let s = 12345;
  const out = new Float32Array(count * DIM);
  for (let i = 0; i < out.length; i++) {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    out[i] = (s / 2 ** 32 - 0.5) * 1.8;
  }
  return out;
}

/** The plain JavaScript peer: one pass, a running top k (k = 10), squared distances. */
function jsSearch(data, count, query, k) {
  const best = [];
  let worst = Infinity;
  for (let i = 0; i < count; i++) {
    let sum = 0;
    const base = i * DIM;
    for (let d = 0; d < DIM; d++) {
      const diff = data[base + d] - query[d];
      sum += diff * diff;
    }
    if (sum < worst || best.length < k) {
      best.push({ index: i, squared: sum });
      best.sort((a, b) => a.squared - b.squared);
      if (best.length > k) best.pop();
      worst = best.length === k ? best[k - 1].squared : Infinity;
    }
  }
  return best.map((b) => ({ index: b.index, distance: Math.sqrt(b.squared) }));
}

function median(times) {
  const s = [...times].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

function timeRuns(fn) {
  const times = [];
  let result = null;
  for (let r = 0; r < RUNS; r++) {
    const start = performance.now();
    result = fn();
    times.push(performance.now() - start);
  }
  return { ms: median(times), result };
}

async function main() {
  const core = await loadCore();
  const floats = synthetic(COUNT);
  const blobs = Int16Array.from(floats, (v) => Math.round(v * 8192));
  const query = floats.slice(DIM * 777, DIM * 778);
  const queryBlob = blobs.slice(DIM * 777, DIM * 778);
  const rows = [];
  for (const [name, data, q] of [
    ['Float32Array', floats, query],
    ['Int16Array (blob values)', blobs, queryBlob],
  ]) {
    const start = performance.now();
    const first = core.searchPoses(data, COUNT, q, { k: 10 });
    const firstMs = performance.now() - start;
    if (!first.ok) throw new Error(`searchPoses: ${first.error.message}`);
    for (const mirror of [false, true]) {
      const wasm = timeRuns(() => core.searchPoses(data, COUNT, q, { k: 10, mirror }));
      const js = mirror ? null : timeRuns(() => jsSearch(data, COUNT, q, 10));
      if (js && js.result.map((m) => m.index).join() !== wasm.result.results.map((m) => m.index).join())
        throw new Error(`${name}: the core and the JavaScript loop rank differently`);
      rows.push({ descriptors: name, mirror, first_call_ms: mirror ? null : firstMs, core_ms: wasm.ms, js_ms: js ? js.ms : null });
    }
  }
  const heapMb = core.HEAP8.buffer.byteLength / 2 ** 20;
  const table = [
    `One query (k = 10, whole body) over ${COUNT.toLocaleString('en')} synthetic descriptors, median of ${RUNS}, node ${process.version}; wasm heap ${heapMb.toFixed(0)} MB.`,
    '',
    '| descriptors | mirror | first call (copy in) | core query | JavaScript loop | JS / core | target < 20 ms |',
    '|---|---|---|---|---|---|---|',
    ...rows.map(
      (r) =>
        `| ${r.descriptors} | ${r.mirror ? 'yes' : 'no'} | ${r.first_call_ms === null ? '' : `${r.first_call_ms.toFixed(0)} ms`} | ` +
        `${r.core_ms.toFixed(1)} ms | ${r.js_ms === null ? '' : `${r.js_ms.toFixed(1)} ms`} | ` +
        `${r.js_ms === null ? '' : `${(r.js_ms / r.core_ms).toFixed(2)}×`} | ${r.core_ms < TARGET_MS ? 'met' : 'missed'} |`,
    ),
  ].join('\n');
  fs.mkdirSync(outDir, { recursive: true });
  fs.writeFileSync(path.join(outDir, 'search-poses.md'), `${table}\n`);
  fs.writeFileSync(path.join(outDir, 'search-poses.json'), JSON.stringify({ count: COUNT, rows, heap_mb: heapMb }, null, 2));
  console.log(table);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
