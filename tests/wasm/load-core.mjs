// Loads the node build of the wasm core (the same objects as the browser's ES module, linked for node).
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const require = createRequire(import.meta.url);

let corePromise = null;
export function loadCore() {
  // $KEYPOSE_WASM_DIR points the tests at another build (a helper's, a benchmark's); build/wasm by default.
  const dir = path.resolve(repo, process.env.KEYPOSE_WASM_DIR || 'build/wasm');
  const js = path.join(dir, 'keypose_core_node.cjs');
  const wasm = path.join(dir, 'keypose_core_node.wasm');
  // Node 20's fetch cannot load file paths in emscripten 3.1.6's loader: hand it the bytes.
  corePromise ??= require(js)({ wasmBinary: fs.readFileSync(wasm) });
  return corePromise;
}

/** The real data folder ($KEYPOSE_DATA or ../shared/data), or null. */
export function dataDir() {
  const dir = process.env.KEYPOSE_DATA || path.join(repo, '../shared/data');
  return fs.existsSync(dir) ? dir : null;
}

/** Reads a data file, or skips the test (fails when KEYPOSE_REQUIRE_DATA=1). */
export function dataFile(t, relative) {
  const dir = dataDir();
  const file = dir && path.join(dir, relative);
  if (!file || !fs.existsSync(file)) {
    if (process.env.KEYPOSE_REQUIRE_DATA === '1') throw new Error(`missing test data: ${relative}`);
    t.skip(`test data absent: ${relative} (set KEYPOSE_DATA)`);
    return null;
  }
  return new Uint8Array(fs.readFileSync(file));
}

export const repoRoot = repo;
