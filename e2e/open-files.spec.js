// Opening real motion capture: a C3D dropped on the page, a CMU AMC with its ASF picked together, a BVH, and a
// broken file that gets a precise message while everything else stays.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { dropFiles, openApp, takeRows } from './support/app.js';
import { requireData, screenshotDir } from './support/fixtures.js';

const waitForTakes = (page, n) => expect.poll(() => page.evaluate(() => window.keyposeStudio.state.takes.length), { timeout: 60_000 }).toBe(n);

test('a dropped C3D replaces the demo and is listed with its duration, rate and mapping', async ({ page }) => {
  const file = requireData(test, 'hdm05-cmu/85_02.c3d');
  await openApp(page);
  await dropFiles(page, [{ name: '85_02.c3d', bytes: fs.readFileSync(file) }]);
  await waitForTakes(page, 1);
  const [row] = await takeRows(page);
  // 810 frames at 120 fps; the 41-marker CMU set (behind its 'Male:' prefix) maps onto all 33 body markers.
  expect(row).toContain('6.8 s · 120 fps · 33/33 markers');
  expect(row).toContain('85_02.c3d');
  const take = await page.evaluate(() => {
    const t = window.keyposeStudio.state.takes[0];
    return { frames: t.frameCount, length: t.positions.length, finite: t.positions.every(Number.isFinite) };
  });
  expect(take).toEqual({ frames: 810, length: 810 * 99, finite: true });
});

test('an AMC picked together with its ASF, and a BVH, become two performers', async ({ page }) => {
  const amc = requireData(test, 'cmu-amc/05_02.amc');
  const asf = requireData(test, 'cmu-amc/05.asf');
  const bvh = requireData(test, 'bvh/parser-tests/test_freebvh.bvh');
  await openApp(page);
  await page.locator('#file-input').setInputFiles([amc, asf, bvh]);
  await waitForTakes(page, 2);
  const rows = await takeRows(page);
  expect(rows.find((r) => r.includes('05_02.amc'))).toMatch(/120 fps assumed · \d+\/33 markers/);
  expect(rows.find((r) => r.includes('test_freebvh.bvh'))).toMatch(/fps · \d+\/33 markers/);
  await page.screenshot({ path: path.join(screenshotDir, 'open-amc-bvh.png') });
});

test('a broken C3D names the file and what is wrong; the takes already open stay', async ({ page }) => {
  const file = requireData(test, 'conformance/Eb015pi.c3d');
  await openApp(page);
  const takesBefore = await page.evaluate(() => window.keyposeStudio.state.takes.length);
  // The first 700 bytes: a header and part of the parameter section, no data.
  await dropFiles(page, [{ name: 'cut-short.c3d', bytes: fs.readFileSync(file).subarray(0, 700) }]);
  const message = page.locator('#status .message.error').last();
  await expect(message).toContainText('cut-short.c3d');
  await expect(message).toContainText(/C3D/);
  expect(await page.evaluate(() => window.keyposeStudio.state.takes.length)).toBe(takesBefore);
  // And the app still works: the demo plays.
  await page.locator('#play-button').click();
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.time)).toBeGreaterThan(0.2);
});
