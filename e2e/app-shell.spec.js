// A person's first minutes with the app: the demo dances to its music, a WAV opens, a broken file is told.
import { expect, test } from '@playwright/test';
import path from 'node:path';
import { appTime, openApp, watchRequests } from './support/app.js';
import { clickTrackWav, screenshotDir } from './support/fixtures.js';

test('the demo dancers move with the music playing, and nothing leaves the origin', async ({ page }) => {
  const outside = watchRequests(page);
  const errors = await openApp(page);

  await expect(page.locator('#take-list li')).toHaveCount(8);
  await expect(page.locator('#music-info')).toContainText('Demo music');
  await expect(page.locator('#beat-info')).toContainText('BPM');

  const waistAt = () => page.evaluate(() => {
    const { stage, state } = window.keyposeStudio;
    const p = stage.waistScreenPosition(state.takes[0].id);
    return [p.x, p.y, p.z];
  });
  const before = await waistAt();
  await page.locator('#play-button').click();
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.player.clock.audible)).toBe(true);
  // The dancers stand in the ready pose for the first beats, then dance.
  await expect.poll(() => appTime(page), { timeout: 30_000 }).toBeGreaterThan(4.5);
  // The audio clock drives the picture: the media time follows the AudioContext's time.
  const drift = await page.evaluate(() => {
    const { clock } = window.keyposeStudio.player;
    return Math.abs(clock.now() - (clock.offset + (clock.context.currentTime - clock.startedAt) * clock.speed));
  });
  expect(drift).toBeLessThan(1e-6);
  const after = await waistAt();
  const moved = Math.hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
  expect(moved).toBeGreaterThan(0.005);

  await page.locator('#play-button').click();
  await expect(page.locator('#play-button')).toHaveAttribute('aria-label', 'Play');
  await page.evaluate(() => window.keyposeStudio.player.seek(12.0));
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  await page.screenshot({ path: path.join(screenshotDir, 'app-demo.png') });
  expect(errors).toEqual([]);
  expect(outside).toEqual([]);
});

test('a WAV opened with the file picker is decoded, shown and its beats tracked', async ({ page }) => {
  await openApp(page);
  await page.locator('#file-input').setInputFiles({ name: 'clicks-120.wav', mimeType: 'audio/wav', buffer: clickTrackWav({ seconds: 10, bpm: 120 }) });
  await expect(page.locator('#music-info')).toContainText('clicks-120.wav');
  await expect(page.locator('#beat-info')).toContainText('from music');
  const tempo = await page.evaluate(() => window.keyposeStudio.state.beats.tempoBpm);
  expect(Math.abs(tempo - 120)).toBeLessThan(2);
});

test('a broken file shows its message and the app keeps working', async ({ page }) => {
  await openApp(page);
  const garbage = Buffer.from('this is not motion capture at all, just text pretending to be a C3D file');
  await page.locator('#file-input').setInputFiles({ name: 'broken.c3d', mimeType: 'application/octet-stream', buffer: garbage });
  await expect(page.locator('#status .message.error')).toContainText('broken.c3d');
  await expect(page.locator('#status .message.error')).toContainText('C3D');
  // The demo is still there and still plays.
  await expect(page.locator('#take-list li')).toHaveCount(8);
  await page.keyboard.press('Space');
  await expect.poll(() => appTime(page)).toBeGreaterThan(0.3);
});
