// Measures the dance-video path (issue 18): opens the 25 s dancer clip in the built app (served at PORT),
// estimates its poses, saves the keypose sheet of video stills to build/ (never committed: its stills are frames
// of a clip in ../shared/data), and prints
// the seconds per frame, the share of confident frames and the keyposes found.
//   PORT=8109 npx vite preview --port 8109 &  node scripts/video-sheet.mjs [rate]
// Takes a while on a machine without a GPU (software WebGL): 125 frames at 5 fps.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const rate = Number(process.argv[2] || 5);
const port = Number(process.env.PORT || 8080);
const clip = path.join(process.env.KEYPOSE_DATA || path.join(repo, '../shared/data'), 'video/mgt_dancer_0-25s.webm');
if (!fs.existsSync(clip)) throw new Error(`the dancer clip is not there: ${clip}`);

const browser = await chromium.launch({ executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--mute-audio', '--disable-background-networking', '--autoplay-policy=no-user-gesture-required'] });
const page = await browser.newPage({ viewport: { width: 1400, height: 900 }, acceptDownloads: true });
await page.goto(`http://127.0.0.1:${port}/?videoRate=${rate}`);
await page.waitForSelector('body[data-ready=true]');
await page.setInputFiles('#file-input', clip);
await page.waitForFunction(() => window.keyposeStudio.state.beats?.source === 'music', null, { timeout: 60_000 });
const started = Date.now();
await page.click('#video-find');
await page.waitForFunction(() => window.keyposeStudio.state.takes.some((t) => t.video), null, { timeout: 3_600_000, polling: 5000 });
const wall = (Date.now() - started) / 1000;
await page.waitForFunction(() => {
  const { state } = window.keyposeStudio;
  const take = state.takes.find((t) => t.video);
  const analysis = state.keyposes.get(take.id);
  return analysis && take.video.stills.size >= new Set(analysis.keyposes.map((k) => k.frame)).size;
}, null, { timeout: 120_000 });
const facts = await page.evaluate(() => {
  const { state, video } = window.keyposeStudio;
  const take = state.takes.find((t) => t.video);
  state.select(take.id);
  return { ...video.measured, frames: take.frameCount, found: take.found.reduce((a, b) => a + b, 0),
    confidentShare: take.video.confidentShare, keyposes: state.keyposes.get(take.id).keyposes.length, tempo: state.beats.tempoBpm };
});
console.log(JSON.stringify({ rate, wallSeconds: wall, ...facts }, null, 1));
await page.waitForTimeout(1000);
const download = page.waitForEvent('download');
await page.click('#export-sheet');
fs.mkdirSync(path.join(repo, 'build'), { recursive: true });
fs.copyFileSync(await (await download).path(), path.join(repo, 'build/video-keypose-sheet.png'));
await browser.close();
