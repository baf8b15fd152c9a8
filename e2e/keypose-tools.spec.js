// A teacher's path: open a real dance with its music, see its keyposes in the strip, move a threshold and watch
// them change, export the printable sheet and the table; compare two performers; a researcher's sweep.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { openApp } from './support/app.js';
import { danceWithMelodyFiles, screenshotDir } from './support/fixtures.js';

const keyposeCount = (page) => page.evaluate(() => window.keyposeStudio.state.selectedKeyposes?.keyposes.length ?? -1);

test('a real take with its music gets keyposes; a slider changes them; the sheet and table export', async ({ page }) => {
  test.setTimeout(180_000);
  const files = danceWithMelodyFiles(test, 'DANCE_C_2');
  await openApp(page);
  // The dataset's folder as it is: the skeletons, the music and where in the music the dance starts.
  await page.locator('#file-input').setInputFiles(files);
  await expect(page.locator('#status')).toContainText('the dance starts 6.24 s into the music');
  await expect(page.locator('#music-info')).toContainText('from 6.24 s');
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.music?.name ?? ''), { timeout: 60_000 }).toBe('audio.mp3');
  await expect.poll(() => keyposeCount(page), { timeout: 90_000 }).toBeGreaterThan(10);
  const strip = page.locator('#keypose-strip .strip-row').first();
  await expect(strip.locator('.keypose-thumb')).toHaveCount(await keyposeCount(page));

  // A higher prime threshold admits more minima as candidates: more keyposes (or as many), never fewer.
  const before = await keyposeCount(page);
  const beforeFrames = await page.evaluate(() => window.keyposeStudio.state.selectedKeyposes.keyposes.map((k) => k.frame).join());
  const slider = page.locator('input[data-option="globalPrime"]');
  await slider.fill('0');
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.selectedKeyposes.keyposes.map((k) => k.frame).join()), { timeout: 30_000 })
    .not.toBe(beforeFrames);
  const atZero = await keyposeCount(page);
  await slider.fill('10');
  await expect.poll(() => keyposeCount(page), { timeout: 30_000 }).toBeGreaterThanOrEqual(Math.max(before, atZero));
  // The setting survives a reload.
  expect(await page.evaluate(() => JSON.parse(localStorage.getItem('keypose-studio.settings.v1')).keyposeOptions.globalPrime)).toBe(10);

  // Clicking a thumbnail jumps there.
  const third = strip.locator('.keypose-thumb').nth(2);
  const target = Number(await third.getAttribute('data-time'));
  await third.click();
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.time)).toBeCloseTo(target, 5);
  await expect(third).toHaveClass(/current/);

  const [sheet] = await Promise.all([page.waitForEvent('download'), page.locator('#export-sheet').click()]);
  expect(sheet.suggestedFilename()).toBe('skeletons-keyposes.png');
  const png = fs.readFileSync(await sheet.path());
  expect(png.subarray(1, 4).toString()).toBe('PNG');
  expect(png.length).toBeGreaterThan(20_000);
  fs.copyFileSync(await sheet.path(), path.join(screenshotDir, 'keypose-sheet.png'));

  const [csv] = await Promise.all([page.waitForEvent('download'), page.locator('#export-csv').click()]);
  const lines = fs.readFileSync(await csv.path(), 'utf8').trim().split('\n');
  expect(lines[0]).toBe('performer,index,frame,time_s,beat,beat_time_s,source,energy_global,energy_local');
  expect(lines.length - 1).toBe(await keyposeCount(page));
  expect(lines[1]).toMatch(/^skeletons,1,\d+,[\d.]+,\d+,[\d.]+,(global|local),/);
  await page.screenshot({ path: path.join(screenshotDir, 'keypose-tools.png') });
});

test('two demo performers compared side by side, and the precision/recall sweep against the truth', async ({ page }) => {
  await openApp(page);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 30_000 }).toBe(8);
  const second = await page.evaluate(() => window.keyposeStudio.state.takes[1]);
  await page.locator('#compare-select').selectOption(String(second.id));
  await expect(page.locator('#keypose-strip .strip-row')).toHaveCount(2);
  await expect(page.locator('#keypose-strip .strip-row').nth(1).locator('.strip-name')).toHaveText(second.name);

  await page.locator('#accuracy-details summary').click();
  await expect(page.locator('#accuracy-summary')).toContainText(/precision 0\.\d\d|precision 1\.00/);
  await page.locator('#sweep-button').click();
  await expect(page.locator('.sweep-plot').first()).toBeVisible();
  await page.screenshot({ path: path.join(screenshotDir, 'keypose-compare.png') });
});
