#!/usr/bin/env node
// Pose takes for a folder of dance videos, for `keypose index build`: each video goes through the studio's own pose
// pipeline (the built app's pose-take.html, served on 127.0.0.1 by vite preview with the app's CSP, in Debian's
// headless Chromium; MediaPipe runs only in the browser), and its joint take — the keypose-joints JSON the video
// panel's "Save pose take" writes — is written beside it, where `index build` finds it like any take.
//
//   node scripts/estimate-videos.mjs DIR [--shard I/N] [--out-suffix .joints.json] [--rate FPS] [--seconds S]
//        [--model lite|full|heavy] [--estimator cpu|webgl] [--force] [--port P]
//
// --shard I/N takes the videos whose path relative to DIR hashes to I (the rule of `index build --shard`,
// scripts/path-shard.mjs; by default the Slurm array task's). A video whose joint file is newer than it is skipped
// (--force estimates it again); a joint file is written whole or not at all. A video that fails is reported and
// the rest go on. Progress on stderr; one JSON line at the end on stdout:
// {"estimated", "skipped", "failed", "frames", "seconds", "framesPerSecond", "shard", "errors": [{path, message}]}.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { preview } from 'vite';
import { inShard, parseShard, slurmShard } from './path-shard.mjs';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
// Formats Chromium plays (the studio's open-video.js takes the same); others are reported as unplayable.
export const VIDEO_EXTENSIONS = ['.mp4', '.m4v', '.webm', '.mov', '.ogv', '.mkv'];
export const CHROMIUM_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--no-first-run', '--disable-quic', '--mute-audio'];

const USAGE = 'usage: estimate-videos.mjs DIR [--shard I/N] [--out-suffix .joints.json] [--rate FPS] [--seconds S] '
  + '[--model lite|full|heavy] [--estimator cpu|webgl] [--force] [--port P]';

function fail(text) {
  process.stderr.write(`estimate-videos: ${text}\n${USAGE}\n`);
  process.exit(2);
}

export function parseArguments(argv, env = process.env) {
  const options = { dir: null, shard: null, outSuffix: '.joints.json', rate: undefined, seconds: undefined,
    model: undefined, estimator: undefined, force: false, port: 0 };
  const value = (i, name) => (i + 1 < argv.length ? argv[i + 1] : fail(`${name} needs a value`));
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--shard') options.shard = value(i++, a);
    else if (a === '--out-suffix') options.outSuffix = value(i++, a);
    else if (a === '--rate') options.rate = Number(value(i++, a));
    else if (a === '--seconds') options.seconds = Number(value(i++, a));
    else if (a === '--model') options.model = value(i++, a);
    else if (a === '--estimator') options.estimator = value(i++, a);
    else if (a === '--port') options.port = Number(value(i++, a));
    else if (a === '--force') options.force = true;
    else if (a.startsWith('--')) fail(`unknown option ${a}`);
    else if (options.dir) fail(`one folder only (have '${options.dir}', then '${a}')`);
    else options.dir = a;
  }
  if (!options.dir) fail('no folder of videos given');
  const shardText = options.shard ?? slurmShard(env) ?? '0/1';
  options.shard = parseShard(shardText) ?? fail(`--shard: '${shardText}' is not I/N with 0 <= I < N`);
  for (const name of ['rate', 'seconds']) {
    if (options[name] !== undefined && !(options[name] > 0)) fail(`--${name}: expected a positive number`);
  }
  if (!options.outSuffix.endsWith('.json')) fail(`--out-suffix '${options.outSuffix}': the joint take is JSON, so it must end in .json`);
  return options;
}

/** The videos under `dir` (dot-folders and dot-files skipped, as index build skips them), by relative path. */
export function listVideos(dir) {
  const found = [];
  const walk = (folder) => {
    for (const entry of fs.readdirSync(folder, { withFileTypes: true })) {
      if (entry.name.startsWith('.')) continue;
      const full = path.join(folder, entry.name);
      // As index build: folders are walked but not folder links; a link to a file counts as the file.
      const isFile = entry.isFile() || (entry.isSymbolicLink() && fs.statSync(full, { throwIfNoEntry: false })?.isFile());
      if (entry.isDirectory()) walk(full);
      else if (isFile && VIDEO_EXTENSIONS.includes(path.extname(entry.name).toLowerCase())) {
        found.push({ path: full, key: path.relative(dir, full).split(path.sep).join('/') });
      }
    }
  };
  walk(dir);
  return found.sort((a, b) => (a.key < b.key ? -1 : a.key > b.key ? 1 : 0));
}

/** The joint file beside a video: its name without the extension, then the suffix (dance.mp4 → dance.joints.json). */
export const jointPath = (video, suffix) => video.slice(0, video.length - path.extname(video).length) + suffix;

/**
 * The built app's pose-take.html in headless Chromium, served by vite preview on 127.0.0.1 with the app's CSP.
 * @returns {Promise<{estimate(file: string, options: object): Promise<object>, reload(): Promise<void>,
 *   pageErrors: string[], close(): Promise<void>}>} estimate: the page's poseTake result for the video at `file`
 *   (pose-take-page.js)
 */
export async function openPoseTakePage({ port = 0 } = {}) {
  const server = await preview({ root: repo, configFile: path.join(repo, 'vite.config.js'), logLevel: 'warn',
    preview: { host: '127.0.0.1', port, strictPort: true, open: false } });
  let browser = null;
  const close = async () => { await browser?.close().catch(() => {}); await server.close().catch(() => {}); };
  try {
    browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
    const page = await browser.newPage();
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    const ready = () => page.locator('body[data-ready="true"]').waitFor();
    const estimate = async (file, options) => {
      await page.setInputFiles('#video-input', file);
      return page.evaluate((o) => window.keyposePoseTake.fromInput(o), options);
    };
    // A page of its own for a run that must not share the page with another estimator (a benchmark's peers).
    const reload = async () => { await page.reload(); await ready(); };
    await page.goto(new URL('pose-take.html', server.resolvedUrls.local[0]).href);
    await ready();
    return { estimate, reload, pageErrors, close, page };
  } catch (error) {
    await close();
    throw error;
  }
}

const isFresh = (video, out) => fs.existsSync(out) && fs.statSync(out).mtimeMs >= fs.statSync(video).mtimeMs;

async function main() {
  const options = parseArguments(process.argv.slice(2));
  const dir = path.resolve(options.dir);
  if (!fs.statSync(dir, { throwIfNoEntry: false })?.isDirectory()) fail(`'${options.dir}' is not a folder`);
  if (!fs.existsSync(path.join(repo, 'dist/pose-take.html'))) fail('dist/pose-take.html is missing: build the app first (bash scripts/build.sh)');

  const mine = listVideos(dir).filter((v) => inShard(v.key, options.shard));
  const summary = { estimated: 0, skipped: 0, failed: 0, frames: 0, seconds: 0, framesPerSecond: null,
    shard: `${options.shard.index}/${options.shard.count}`, errors: [] };
  const started = performance.now();
  const todo = mine.filter((v) => options.force || !isFresh(v.path, jointPath(v.path, options.outSuffix)));
  if (!todo.length) {
    summary.skipped = mine.length;
    summary.seconds = Number(((performance.now() - started) / 1000).toFixed(2));
    process.stdout.write(`${JSON.stringify(summary)}\n`);
    return;
  }
  const session = await openPoseTakePage({ port: options.port });
  process.once('SIGINT', () => { session.close().finally(() => process.exit(130)); });
  process.once('SIGTERM', () => { session.close().finally(() => process.exit(143)); });
  let estimatingSeconds = 0;
  try {
    for (const [i, video] of mine.entries()) {
      const out = jointPath(video.path, options.outSuffix);
      const label = `[${i + 1}/${mine.length}] ${video.key}`;
      if (!options.force && isFresh(video.path, out)) {
        summary.skipped++;
        process.stderr.write(`${label}: skipped (${path.basename(out)} is newer)\n`);
        continue;
      }
      const t0 = performance.now();
      const result = await session.estimate(video.path,
        { rate: options.rate, maxSeconds: options.seconds, model: options.model, estimator: options.estimator });
      const seconds = (performance.now() - t0) / 1000;
      if (!result.ok) {
        summary.failed++;
        summary.errors.push({ path: video.key, message: result.error });
        process.stderr.write(`${label}: failed: ${result.error}\n`);
        continue;
      }
      // Written whole or not at all: a run stopped here leaves no half file for index build to trip on.
      const partial = `${out}.partial`;
      fs.writeFileSync(partial, `${result.joints}\n`);
      fs.renameSync(partial, out);
      summary.estimated++;
      summary.frames += result.frames;
      estimatingSeconds += result.frames * result.secondsPerFrame;
      process.stderr.write(`${label}: ${result.frames} frames (${result.confidentFrames} confident) of ${result.width}×${result.height}, `
        + `${(1 / result.secondsPerFrame).toFixed(1)} frames/s, ${seconds.toFixed(1)} s → ${path.basename(out)}\n`);
    }
    if (session.pageErrors.length) process.stderr.write(`page errors: ${session.pageErrors.join('; ')}\n`);
  } finally {
    await session.close();
  }
  summary.seconds = Number(((performance.now() - started) / 1000).toFixed(2));
  summary.framesPerSecond = estimatingSeconds > 0 ? Number((summary.frames / estimatingSeconds).toFixed(2)) : null;
  process.stdout.write(`${JSON.stringify(summary)}\n`);
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main().catch((error) => {
    process.stderr.write(`estimate-videos: ${error?.stack ?? error}\n`);
    process.exit(1);
  });
}
