// Checking and correcting the beats: a dragged beat stays where it was put, survives a reload, and can be reset;
// the metronome clicks while playing; tapped beats replace the grid where they were tapped.
import { expect, test } from '@playwright/test';
import { openApp } from './support/app.js';

const beats = (page) => page.evaluate(() => {
  const b = window.keyposeStudio.state.beats;
  return { times: Array.from(b.times), source: b.source };
});

test('a beat dragged on the timeline moves, is kept across a reload, and Reset brings the tracked grid back', async ({ page }) => {
  await openApp(page);
  // The strip fills in when every performer's keyposes are made, which moves the timeline: measure after that.
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size)).toBe(8);
  const tracked = await beats(page);
  const index = 6;
  const box = await page.locator('#timeline').boundingBox();
  const x = await page.evaluate((t) => window.keyposeStudio.timeline.clientXOf(t), tracked.times[index]);
  const spacing = await page.evaluate((t) => window.keyposeStudio.timeline.clientXOf(t[1]) - window.keyposeStudio.timeline.clientXOf(t[0]), [tracked.times[index], tracked.times[index + 1]]);
  const y = box.y + box.height * 0.2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + spacing * 0.3, y, { steps: 5 });
  await page.mouse.up();
  const edited = await beats(page);
  expect(edited.source).toBe('edited');
  expect(edited.times[index]).toBeGreaterThan(tracked.times[index] + 0.05);
  expect(edited.times[index + 1]).toBeCloseTo(tracked.times[index + 1], 6);

  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  await expect.poll(async () => (await beats(page)).source).toBe('edited');
  expect((await beats(page)).times[index]).toBeCloseTo(edited.times[index], 6);
  await expect(page.locator('#status')).toContainText('corrected beat grid');

  await page.locator('#reset-beats').click();
  expect(await beats(page)).toEqual(tracked);
  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  expect(await beats(page)).toEqual(tracked);
});

test('the metronome clicks on the beats while playing, and tapping replaces the grid', async ({ page }) => {
  await openApp(page);
  await page.locator('#metronome-toggle').check();
  await page.locator('#play-button').click();
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.metronome.clicks), { timeout: 10_000 }).toBeGreaterThan(2);

  await page.locator('#stage').click({ position: { x: 5, y: 5 } });
  for (let i = 0; i < 6; i++) {
    await page.keyboard.press('b');
    await page.waitForTimeout(400);
  }
  await page.locator('#play-button').click();  // stopping ends the tapping
  const grid = await beats(page);
  expect(grid.source).toBe('tapped');
  await expect(page.locator('#status')).toContainText('6 tapped beats');
});
