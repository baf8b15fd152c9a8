// A teacher's first look at keyposes: the demo's keyposes appear on the timeline and the keyboard steps
// from one to the next.
import { expect, test } from '@playwright/test';
import path from 'node:path';
import { appTime, openApp } from './support/app.js';
import { screenshotDir } from './support/fixtures.js';

test('the demo gets keyposes on its beats, and . and , step between them', async ({ page }) => {
  await openApp(page);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 30_000 }).toBe(8);
  await expect(page.locator('#take-list li').first()).toContainText('keyposes');
  const first = await page.evaluate(() => {
    const { state } = window.keyposeStudio;
    const a = state.selectedKeyposes;
    const truth = state.demoTruth.performers[0].keyposes.frames;
    return { frames: a.keyposes.map((k) => k.frame), fps: a.energy.fps, truth };
  });
  // Every true keypose of performer 1 is found within 0.1 s.
  for (const f of first.truth) {
    expect(Math.min(...first.frames.map((k) => Math.abs(k - f)))).toBeLessThanOrEqual(0.1 * first.fps);
  }
  await page.locator('#stage').click();
  await page.keyboard.press('.');
  await expect.poll(() => appTime(page)).toBeCloseTo(first.frames[0] / first.fps, 5);
  await page.keyboard.press('.');
  await expect.poll(() => appTime(page)).toBeCloseTo(first.frames[1] / first.fps, 5);
  await page.keyboard.press(',');
  await expect.poll(() => appTime(page)).toBeCloseTo(first.frames[0] / first.fps, 5);
  // Mid-dance, on a keypose, for the README's picture.
  await page.evaluate((t) => window.keyposeStudio.player.seek(t), first.frames[10] / first.fps);
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  await page.screenshot({ path: path.join(screenshotDir, 'keyposes-timeline.png') });
});

test('the demo gets exactly its 33 keyposes each; the optimal method replaces them and the strip says which made them', async ({ page }) => {
  await openApp(page);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 30_000 }).toBe(8);
  const counts = await page.evaluate(() => [...window.keyposeStudio.state.keyposes.values()].map((a) => a.keyposes.length));
  expect(counts).toEqual(Array(8).fill(33));  // the still ready pose before and after the dance is no keypose
  const row = page.locator('#keypose-strip .strip-row').first();
  await expect(row.locator('.strip-method')).toHaveText('energy');

  await page.locator('#keypose-method-select').selectOption('optimal');
  await expect(row.locator('.strip-method')).toHaveText('optimal', { timeout: 30_000 });
  await expect(row.locator('.keypose-thumb')).toHaveCount(33);  // as many as the energy method found
  await expect(row.locator('.keypose-thumb').first()).toHaveAttribute('data-source', 'optimal');
  await expect(row.locator('.keypose-thumb').first()).toHaveAttribute('title', /by the optimal selection/);

  await page.locator('#keypose-count').fill('10');
  await page.locator('#keypose-count').dispatchEvent('change');
  await expect(row.locator('.keypose-thumb')).toHaveCount(10, { timeout: 30_000 });
  const options = await page.evaluate(() => window.keyposeStudio.state.keyposeOptions);
  expect(options).toMatchObject({ method: 'optimal', count: 10 });

  await page.locator('#keypose-method-select').selectOption('energy');
  await expect(row.locator('.strip-method')).toHaveText('energy', { timeout: 30_000 });
  await expect(row.locator('.keypose-thumb')).toHaveCount(33);
  await expect(page.locator('#keypose-count')).toBeDisabled();
});
