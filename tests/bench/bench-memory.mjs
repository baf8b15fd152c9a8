// Memory at scale: the wasm heap's high-water mark while a 30-minute, 120 fps, 41-marker C3D is read
// (readTake) and while its keyposes are extracted, against the decoded input (#frames × 41 × 3 × 4 bytes) and
// the target of 3×. Each call runs on a fresh module (its heap holds only what that call needed). The take is
// the one tests/wasm/memory.test.mjs pins.
//
//   node tests/bench/bench-memory.mjs        (KEYPOSE_WASM_DIR)
//
// Writes build/bench/memory.md and .json and prints the table.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { FPS, FRAMES, MINUTES, freshCore, mb, thirtyMinuteC3d } from '../wasm/thirty-minute-take.mjs';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const outDir = path.join(repo, 'build/bench');
const TARGET_RATIO = 3;

async function main() {
  const { file, decodedBytes } = await thirtyMinuteC3d();
  const reader = await freshCore();
  const read = reader.readTake(file, 'long.c3d', undefined, {});
  const readPeak = reader.HEAP8.buffer.byteLength;
  if (!read.ok) throw new Error(`readTake: ${read.error.code}: ${read.error.message}`);
  const analyser = await freshCore();
  const beatTimes = Float64Array.from({ length: MINUTES * 60 * 2 - 1 }, (_, i) => 0.5 * (i + 1));
  const keyposes = analyser.extractKeyposes(read.take.positions, FPS, beatTimes, {});
  const keyposePeak = analyser.HEAP8.buffer.byteLength;
  if (!keyposes.ok) throw new Error(`extractKeyposes: ${keyposes.error.code}: ${keyposes.error.message}`);

  const row = (what, peak) => {
    const ratio = peak / decodedBytes;
    return `| ${what} | ${mb(peak)} | ${ratio.toFixed(2)}× | ≤ ${TARGET_RATIO}× ${ratio <= TARGET_RATIO ? 'met' : 'missed'} |`;
  };
  const table = [
    `Wasm heap peak, ${MINUTES} min of ${FPS} fps motion, 41 markers (${FRAMES} frames): C3D ${mb(file.length)}, ` +
      `decoded input ${mb(decodedBytes)}.`,
    '',
    '| call | heap peak | × decoded | target |',
    '|---|---|---|---|',
    row('readTake (parse, map to the body, fill, smooth)', readPeak),
    row('extractKeyposes', keyposePeak),
    '',
  ].join('\n');
  fs.mkdirSync(outDir, { recursive: true });
  fs.writeFileSync(path.join(outDir, 'memory.md'), table);
  fs.writeFileSync(path.join(outDir, 'memory.json'), JSON.stringify({
    fileBytes: file.length, decodedBytes, readPeakBytes: readPeak, keyposePeakBytes: keyposePeak, targetRatio: TARGET_RATIO,
  }, null, 2));
  console.log(table);
}

main().catch((error) => {
  console.error(error.message ?? error);
  process.exit(1);
});
