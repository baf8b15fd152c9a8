// scripts/estimate-videos.mjs: a folder of videos through the studio's pose pipeline in headless Chromium, one
// joint take written beside each video, sharded by index build's path hash. The end-to-end case runs 2 s of the
// dancer clip at 5 frames/s (the street clip's whole frame, a couple among passers-by, often has nobody with every
// limb seen) and opens the written file with the wasm core, as index build will.
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { promisify } from 'node:util';
import { fnv1a64, inShard, parseShard, slurmShard } from '../../scripts/path-shard.mjs';
import { jointPath, listVideos } from '../../scripts/estimate-videos.mjs';
import { dataDir, loadCore, repoRoot } from '../wasm/load-core.mjs';

const run = promisify(execFile);
const SCRIPT = path.join(repoRoot, 'scripts/estimate-videos.mjs');

test('the shard hash is FNV-1a 64-bit over UTF-8 (the published test vectors), and shards split a folder without overlap', () => {
  assert.equal(fnv1a64('').toString(16), 'cbf29ce484222325');
  assert.equal(fnv1a64('a').toString(16), 'af63dc4c8601ec8c');
  assert.equal(fnv1a64('foobar').toString(16), '85944171f73967e8');
  const keys = Array.from({ length: 60 }, (_, i) => `dances/take-${i}.mp4`);
  const shards = [0, 1, 2].map((index) => keys.filter((k) => inShard(k, { index, count: 3 })));
  assert.deepEqual(shards.flat().sort(), [...keys].sort());
  for (const s of shards) assert.ok(s.length > 5, `a shard of ${s.length} of 60`);
});

test('--shard and Slurm array variables give the shard; out-of-range shards are refused', () => {
  assert.deepEqual(parseShard('2/3'), { index: 2, count: 3 });
  assert.equal(parseShard('3/3'), null);
  assert.equal(parseShard('1/0'), null);
  assert.equal(parseShard('a/b'), null);
  assert.equal(slurmShard({ SLURM_ARRAY_TASK_ID: '5', SLURM_ARRAY_TASK_COUNT: '4', SLURM_ARRAY_TASK_MIN: '4' }), '1/4');
  assert.equal(slurmShard({}), null);
});

test('videos are found recursively by relative path, dot-folders skipped, and the joint file goes beside each', () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'keypose-videos-'));
  try {
    for (const f of ['a/one.MP4', 'a/b/two.webm', '.hidden/three.mp4', 'notes.txt', 'a/take.c3d']) {
      fs.mkdirSync(path.dirname(path.join(dir, f)), { recursive: true });
      fs.writeFileSync(path.join(dir, f), '');
    }
    assert.deepEqual(listVideos(dir).map((v) => v.key), ['a/b/two.webm', 'a/one.MP4']);
    assert.equal(jointPath('/x/y/dance.mp4', '.joints.json'), '/x/y/dance.joints.json');
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
});

const built = fs.existsSync(path.join(repoRoot, 'dist/pose-take.html')) && fs.existsSync('/usr/bin/chromium');

test('the dancer clip becomes a joint take beside it that the core maps onto the body at a person\'s height; a second run skips it', { timeout: 120_000 }, async (t) => {
  const video = dataDir() && path.join(dataDir(), 'video/mgt_dancer_0-25s.webm');
  if (!video || !fs.existsSync(video)) {
    if (process.env.KEYPOSE_REQUIRE_DATA === '1') throw new Error('missing test data: video/mgt_dancer_0-25s.webm');
    t.skip('test data absent: video/mgt_dancer_0-25s.webm (set KEYPOSE_DATA)');
    return;
  }
  if (!built) {
    if (process.env.CI) throw new Error('dist/pose-take.html or /usr/bin/chromium missing');
    t.skip('the app is not built (bash scripts/build.sh) or Debian\'s Chromium is missing');
    return;
  }
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'keypose-videos-'));
  try {
    fs.mkdirSync(path.join(dir, 'studio'));
    fs.symlinkSync(video, path.join(dir, 'studio/dancer.webm'));
    const args = [SCRIPT, dir, '--rate', '5', '--seconds', '2'];
    const first = await run(process.execPath, args, { cwd: repoRoot });
    process.stderr.write(first.stderr);
    const summary = JSON.parse(first.stdout.trim().split('\n').at(-1));
    assert.equal(summary.estimated, 1, first.stdout);
    assert.equal(summary.failed, 0);
    console.log(`estimate-videos (pin): ${summary.frames} frames at ${summary.framesPerSecond} frames/s, the whole run ${summary.seconds} s`);

    const out = path.join(dir, 'studio/dancer.joints.json');
    const bytes = new Uint8Array(fs.readFileSync(out));
    const doc = JSON.parse(new TextDecoder().decode(bytes));
    assert.equal(doc.format, 'keypose-joints');
    assert.equal(doc.fps, 5);
    assert.equal(doc.frames.length, 10);
    const core = await loadCore();
    const r = core.readTake(bytes, 'dancer.joints.json', new Uint8Array(0), {});
    assert.equal(r.ok, true, JSON.stringify(r.error));
    const found = r.take.found.reduce((a, b) => a + b, 0);
    const height = r.take.mapping.heightM;
    console.log(`dancer clip take: ${found} of 33 body markers mapped, height ${height.toFixed(2)} m`);
    assert.equal(r.take.frameCount, 10);
    assert.equal(found, 33, `${found} body markers mapped`);  // the dancer is whole in view: every marker has its joint
    assert.ok(height > 1.2 && height < 2.1, `height ${height} m`);

    const second = JSON.parse((await run(process.execPath, args, { cwd: repoRoot })).stdout.trim().split('\n').at(-1));
    assert.equal(second.estimated, 0);
    assert.equal(second.skipped, 1);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
});
