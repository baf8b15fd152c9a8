// A dance video in, keyposes out (issue 18): pose estimation in the browser from the app's own origin, the
// video's music for the beats, the video in step with the skeleton, a dancer picked among several people, and
// clear messages for files that are not dance videos. Short runs: a few seconds of video at 5 fps.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import { expect, test } from '@playwright/test';
import { openApp, watchRequests } from './support/app.js';
import { requireData } from './support/fixtures.js';

const RUN = '/?videoRate=3&videoSeconds=6';  // 18 frames per video: CI stays fast, and past the dancer's opening stillness (a held pose a take starts in is no keypose)
const POSES_TIMEOUT = 300_000;               // a loaded shared machine: the CPU path's 0.1–2 s a frame, the WebGL one's 1–10 s
const PICK = { x: 0.5, y: 0.35 };  // the woman of the couple in the street clip's first frame (looked at)

test.describe.configure({ timeout: 480_000 });

async function openRun(page, url = RUN) {
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  return errors;
}

const videoTakes = (page) => page.evaluate(() => window.keyposeStudio.state.takes.filter((t) => t.video).map((t) => ({
  id: t.id, name: t.name, fps: t.fps, frameCount: t.frameCount, found: t.found.reduce((a, b) => a + b, 0),
  confidentShare: t.video.confidentShare, stills: t.video.stills.size,
  posedShare: t.video.confidence.filter((c) => c > 0).length / t.frameCount,
  meanSeen: t.video.confidence.reduce((a, b) => a + b, 0) / t.frameCount,
})));

const messages = (page) => page.evaluate(() => window.keyposeStudio.state.messages.map((m) => `${m.level}: ${window.keyposeStudio.messageText(m.text)}`));

/** Records a short WebM in the page (MediaRecorder on a canvas) and drops it on the app as a person would. */
async function dropRecordedClip(page, { name, withSound, drawDancerFrom = null }) {
  await page.evaluate(async ({ name, withSound, fromInput }) => {
    const canvas = Object.assign(document.createElement('canvas'), { width: 320, height: 240 });
    const g = canvas.getContext('2d');
    let source = null;
    if (fromInput) {
      source = Object.assign(document.createElement('video'), { muted: true, src: URL.createObjectURL(document.getElementById('test-source').files[0]) });
      await source.play();
    }
    const stream = canvas.captureStream(25);
    let audio = null;
    if (withSound) {
      audio = new AudioContext();
      const osc = audio.createOscillator();
      const gain = audio.createGain();
      const out = audio.createMediaStreamDestination();
      osc.connect(gain).connect(out);
      osc.start();
      // A click every half second: something to track.
      for (let t = 0; t < 4; t += 0.5) { gain.gain.setValueAtTime(0.8, audio.currentTime + t); gain.gain.setValueAtTime(0, audio.currentTime + t + 0.05); }
      stream.addTrack(out.stream.getAudioTracks()[0]);
    }
    const recorder = new MediaRecorder(stream, { mimeType: withSound ? 'video/webm;codecs=vp8,opus' : 'video/webm;codecs=vp8' });
    const chunks = [];
    recorder.ondataavailable = (e) => chunks.push(e.data);
    const stopped = new Promise((resolve) => { recorder.onstop = resolve; });
    recorder.start(250);
    const started = performance.now();
    await new Promise((resolve) => {
      const draw = () => {
        const t = (performance.now() - started) / 1000;
        if (source) g.drawImage(source, 0, 0, canvas.width, canvas.height);
        else { g.fillStyle = `hsl(${(t * 90) % 360}, 60%, 50%)`; g.fillRect(0, 0, 320, 240); g.fillStyle = '#fff'; g.fillRect(40 + 60 * Math.sin(t * 3), 80, 50, 50); }
        if (t < 3.2) requestAnimationFrame(draw); else resolve();
      };
      draw();
    });
    recorder.stop();
    await stopped;
    source?.pause();
    await audio?.close();
    const transfer = new DataTransfer();
    transfer.items.add(new File(chunks, name, { type: 'video/webm' }));
    for (const type of ['dragenter', 'dragover', 'drop']) document.body.dispatchEvent(new DragEvent(type, { dataTransfer: transfer, bubbles: true, cancelable: true }));
  }, { name, withSound, fromInput: !!drawDancerFrom });
}

test('the dancer video becomes a take with 25+ body markers, keyposes on its own music\'s beats, the video in step, no request outside', async ({ page, baseURL }) => {
  const file = requireData(test, 'video/mgt_dancer_0-25s.webm');
  const outside = watchRequests(page, baseURL);
  const errors = await openRun(page);
  await page.setInputFiles('#file-input', file);
  await expect(page.locator('#video-panel')).toBeVisible();
  await expect(page.locator('#video-panel .video-note')).toContainText('depth is estimated');
  // Its music is the video's sound track, and its beats are tracked from it.
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.music?.name)).toBe('mgt_dancer_0-25s.webm');
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.beats?.times.length ?? 0)).toBeGreaterThan(4);

  await page.click('#video-find');
  await expect(page.locator('#video-progress')).toBeVisible();
  await expect.poll(() => videoTakes(page), { timeout: POSES_TIMEOUT }).toHaveLength(1);
  const [take] = await videoTakes(page);
  console.log(`dancer take: ${take.frameCount} frames at ${take.fps} fps, ${take.found} of 33 markers, ${(take.confidentShare * 100).toFixed(0)}% confident frames`);
  expect(take.fps).toBe(3);
  expect(take.frameCount).toBe(18);
  expect(take.found).toBeGreaterThanOrEqual(25);
  expect(take.confidentShare).toBeGreaterThan(0.8);
  // By default on the CPU path (tasks-vision's PoseLandmarker), not the legacy WebGL solution.
  const measured = await page.evaluate(() => window.keyposeStudio.video.measured);
  console.log(`estimator: ${measured.estimator} ${measured.model}, ${measured.secondsPerFrame.toFixed(2)} s a frame`);
  expect(measured).toMatchObject({ estimator: 'cpu', model: 'full', renderer: null });

  // Keyposes, each on a beat of the video's music; their stills are in the strip.
  await page.evaluate((id) => window.keyposeStudio.state.select(id), take.id);
  const beatOffsets = () => page.evaluate((id) => {
    const { state } = window.keyposeStudio;
    const analysis = state.keyposes.get(id);
    return analysis?.keyposes.length ? analysis.keyposes.map((k) => Math.abs(k.frame / analysis.energy.fps - state.beats.times[k.beat])) : null;
  }, take.id);
  await expect.poll(beatOffsets, { timeout: 30_000 }).not.toBeNull();
  const offsets = await beatOffsets();
  expect(Math.max(...offsets)).toBeLessThanOrEqual(1 / 3 + 1e-6);  // within a sample frame of its beat
  await expect(page.locator('#keypose-strip .keypose-still').first()).toBeVisible({ timeout: 30_000 });

  // Its poses saved as joint JSON open in the command line like any take.
  const [saved] = await Promise.all([page.waitForEvent('download'), page.click('#video-save')]);
  const cli = 'build/native/keypose';
  if (fs.existsSync(cli)) {
    const inspected = JSON.parse(execFileSync(cli, ['inspect', await saved.path()], { encoding: 'utf8' }));
    expect(inspected.format).toBe('keypose-joints');
    expect(inspected.frames).toBe(18);
    expect(inspected.body_markers_found).toBeGreaterThanOrEqual(25);
  }

  // The video follows the playback clock.
  await page.click('#play-button');
  await page.waitForTimeout(1500);
  const sync = await page.evaluate(() => ({ app: window.keyposeStudio.state.time, video: document.querySelector('#video-panel video').currentTime, paused: document.querySelector('#video-panel video').paused }));
  await page.click('#play-button');
  console.log(`sync while playing: app ${sync.app.toFixed(3)} s, video ${sync.video.toFixed(3)} s`);
  expect(sync.paused).toBe(false);
  expect(sync.app).toBeGreaterThan(0.5);
  expect(Math.abs(sync.app - sync.video)).toBeLessThan(0.25);
  await page.evaluate(() => window.keyposeStudio.player.seek(1.3));
  await expect.poll(() => page.evaluate(() => document.querySelector('#video-panel video').currentTime)).toBeCloseTo(1.3, 1);

  // Opened again after a reload: the poses come from the browser's cache, no estimation.
  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  await page.setInputFiles('#file-input', file);
  await expect.poll(() => videoTakes(page), { timeout: 20_000 }).toHaveLength(1);
  expect((await messages(page)).some((m) => m.includes("from the browser's cache"))).toBe(true);

  expect(outside).toEqual([]);
  expect(errors).toEqual([]);
});

test('in the street clip the user picks one of the couple: one take, of that dancer', async ({ page }) => {
  const file = requireData(test, 'video/openpose_couple_street.mp4');
  const errors = await openRun(page, '/?videoRate=5&videoSeconds=2');
  await page.setInputFiles('#file-input', file);
  await expect(page.locator('#video-panel video')).toBeVisible();
  // The couple dance left of the middle of the first frame; the click picks the nearer one.
  const box = await page.locator('#video-panel .video-frame').boundingBox();
  await page.mouse.click(box.x + box.width * PICK.x, box.y + box.height * PICK.y);
  await expect(page.locator('#video-panel .video-pick')).toHaveCount(1);
  await page.click('#video-find');
  await expect.poll(() => videoTakes(page), { timeout: POSES_TIMEOUT }).toHaveLength(1);
  const [take] = await videoTakes(page);
  console.log(`street dancer: ${take.found} of 33 markers, pose in ${(take.posedShare * 100).toFixed(0)}% of frames, ${(take.meanSeen * 100).toFixed(0)}% of landmarks seen, ${(take.confidentShare * 100).toFixed(0)}% frames with all limbs seen`);
  expect(take.found).toBeGreaterThanOrEqual(25);
  // Her legs are often hidden behind her partner (30–60 % of frames have every limb landmark seen, run to run),
  // but she is found in most frames and most of her landmarks are seen.
  expect(take.posedShare).toBeGreaterThanOrEqual(0.8);
  expect(take.meanSeen).toBeGreaterThan(0.6);
  // Followed in a region around the couple, never the whole street: the passers-by stand left of it.
  const boxes = await page.evaluate(() => Array.from(window.keyposeStudio.state.takes.find((t) => t.video).video.boxes));
  for (let i = 0; i < boxes.length; i += 4) {
    expect(boxes[i + 2]).toBeLessThan(0.6);
    expect(boxes[i] + boxes[i + 2] / 2).toBeGreaterThan(0.35);
  }
  expect(errors).toEqual([]);
});

test('the legacy WebGL estimator, asked for in the address, still makes the dancer\'s take', async ({ page }) => {
  const file = requireData(test, 'video/mgt_dancer_0-25s.webm');
  const errors = await openRun(page, '/?videoRate=2&videoSeconds=2&videoEstimator=webgl');
  await page.setInputFiles('#file-input', file);
  await expect(page.locator('#video-find')).toBeEnabled();
  await page.click('#video-find');
  await expect.poll(() => videoTakes(page), { timeout: POSES_TIMEOUT }).toHaveLength(1);
  const [take] = await videoTakes(page);
  const measured = await page.evaluate(() => window.keyposeStudio.video?.measured ?? null);
  console.log(`WebGL path: ${take.frameCount} frames, ${take.found} of 33 markers, ${measured ? `${measured.secondsPerFrame.toFixed(2)} s a frame on ${measured.renderer}` : ''}`);
  expect(take.frameCount).toBe(4);
  expect(take.found).toBeGreaterThanOrEqual(25);
  expect(errors).toEqual([]);
});

test('a file that is not a video gets a clear message and the app keeps working', async ({ page }) => {
  const errors = await openApp(page);
  const before = await page.evaluate(() => window.keyposeStudio.state.takes.length);
  await page.evaluate(() => {
    const transfer = new DataTransfer();
    transfer.items.add(new File(['this is a shopping list, not a video'], 'holiday.mp4', { type: 'video/mp4' }));
    for (const type of ['dragenter', 'dragover', 'drop']) document.body.dispatchEvent(new DragEvent(type, { dataTransfer: transfer, bubbles: true, cancelable: true }));
  });
  await expect(page.locator('#status .message.error')).toContainText('holiday.mp4: not a video this browser can play');
  expect(await page.evaluate(() => window.keyposeStudio.state.takes.length)).toBe(before);
  await expect(page.locator('#video-panel')).toBeHidden();
  await page.click('#play-button');
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.time)).toBeGreaterThan(0.2);
  expect(errors).toEqual([]);
});

test('a video with no person in it says so and makes no take; its sound still gives the beats', async ({ page }) => {
  const errors = await openRun(page, '/?videoRate=5&videoSeconds=1');
  await dropRecordedClip(page, { name: 'empty-room.webm', withSound: true });
  await expect(page.locator('#video-panel')).toBeVisible();
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.music?.name)).toBe('empty-room.webm');
  await page.click('#video-find');
  await expect(page.locator('#status .message.error')).toContainText('no person found', { timeout: POSES_TIMEOUT });
  expect(await videoTakes(page)).toHaveLength(0);
  await expect(page.locator('#video-find')).toBeEnabled();
  expect(errors).toEqual([]);
});

test('a video with no sound track says there is no music, and its dancer still becomes a take', async ({ page }) => {
  const file = requireData(test, 'video/mgt_dancer_0-25s.webm');
  const errors = await openRun(page, '/?videoRate=5&videoSeconds=2');
  await page.evaluate(() => document.body.append(Object.assign(document.createElement('input'), { type: 'file', id: 'test-source', hidden: true })));
  await page.setInputFiles('#test-source', file);
  await dropRecordedClip(page, { name: 'silent-dancer.webm', withSound: false, drawDancerFrom: '#test-source' });
  await expect(page.locator('#status .message.warning')).toContainText('silent-dancer.webm: the video has no sound track');
  await page.click('#video-find');
  await expect.poll(() => videoTakes(page), { timeout: POSES_TIMEOUT }).toHaveLength(1);
  expect((await videoTakes(page))[0].found).toBeGreaterThanOrEqual(25);
  await expect(page.locator('#keypose-strip')).toContainText('no beat grid yet');
  expect(errors).toEqual([]);
});

test('Stop ends the estimation early and keeps the frames found so far as a shorter take', async ({ page }) => {
  const file = requireData(test, 'video/mgt_dancer_0-25s.webm');
  const errors = await openRun(page, '/?videoRate=5&videoSeconds=4');
  await page.setInputFiles('#file-input', file);
  await expect(page.locator('#video-find')).toBeEnabled();
  await page.click('#video-find');
  // Any frame from the second on (the CPU estimator can pass a frame between two looks at the status).
  await expect(page.locator('#video-status')).toContainText(/frame ([2-9]|1[0-5]) of 20/, { timeout: POSES_TIMEOUT });
  await page.click('#video-stop');
  await expect.poll(() => videoTakes(page), { timeout: 60_000 }).toHaveLength(1);
  const [take] = await videoTakes(page);
  expect(take.frameCount).toBeGreaterThanOrEqual(2);
  expect(take.frameCount).toBeLessThan(20);
  await expect(page.locator('#status .message.warning').filter({ hasText: 'stopped after' })).toHaveCount(1);
  await expect(page.locator('#video-find')).toBeEnabled();
  expect(errors).toEqual([]);
});
