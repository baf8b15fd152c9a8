// Dancers' counts: the demo's beats counted in bars ("bar 5 · 1") on the timeline, under each keypose of the
// strip and in the CSV, all read against the state's beat grid; choosing 3/4 recounts them (and is kept for
// the music); the comparison sheet stands two performers side by side; the counts' controls speak Japanese.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { dropFiles, openApp } from './support/app.js';
import { englishLeft } from './support/english-left.js';
import { clickTrackWav, requireData, screenshotDir } from './support/fixtures.js';

/** The state's grid and its counts, as plain arrays. */
const counted = (page) => page.evaluate(() => {
  const { beats, counts } = window.keyposeStudio.state;
  if (!beats || !counts || counts.beats !== beats) return null;
  return { times: Array.from(beats.times), bars: Array.from(counts.bars), counts: Array.from(counts.counts), meter: counts.meter };
});

const keyposesReady = (page) => expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 30_000 }).toBe(8);

async function exportCsv(page) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#export-csv').click()]);
  const [header, ...lines] = fs.readFileSync(await download.path(), 'utf8').trim().split('\n');
  const names = header.split(',');
  return lines.map((line) => Object.fromEntries(line.split(',').map((v, i) => [names[i], v])));
}

/** Every CSV row's bar and count are its (1-based) beat's in the grid's counts. */
function expectRowsMatch(rows, grid) {
  expect(rows.length).toBeGreaterThan(5);
  for (const row of rows) {
    const beat = Number(row.beat) - 1;
    expect(Number(row.beat_time_s)).toBeCloseTo(grid.times[beat], 3);
    expect([Number(row.bar), Number(row.count)]).toEqual([grid.bars[beat], grid.counts[beat]]);
  }
}

test('the demo\'s timeline and strip show bars and counts that match the beat grid', async ({ page }) => {
  await openApp(page);
  await keyposesReady(page);
  await expect.poll(() => counted(page)).not.toBeNull();
  const grid = await counted(page);
  expect(grid.meter.beatsPerBar).toBe(4);
  await expect(page.locator('#meter-controls')).toHaveAttribute('data-beats-per-bar', '4');

  // Strip: under each keypose, its beat's bar and count.
  const thumbs = page.locator('#keypose-strip .strip-row').first().locator('.keypose-thumb');
  const n = await thumbs.count();
  expect(n).toBeGreaterThan(5);
  for (let i = 0; i < n; i++) {
    const thumb = thumbs.nth(i);
    const beat = Number(await thumb.getAttribute('data-beat'));
    await expect(thumb.locator('.keypose-count')).toHaveText(`bar ${grid.bars[beat]} · ${grid.counts[beat]}`);
    await expect(thumb).toHaveAttribute('data-count', String(grid.counts[beat]));
  }

  // Timeline, the whole dance in view: bar numbers at the downbeats.
  const drawn = () => page.evaluate(() => window.keyposeStudio.timeline.drawnCounts);
  await expect.poll(async () => (await drawn()).length).toBeGreaterThan(3);
  for (const label of await drawn()) {
    expect(grid.times[label.index]).toBeCloseTo(label.time, 6);
    expect([label.bar, label.count]).toEqual([grid.bars[label.index], grid.counts[label.index]]);
  }
  // Zoomed in around the middle: every beat in view carries its count, every downbeat its bar number.
  const box = await page.locator('#timeline').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 4);
  for (let i = 0; i < 2; i++) await page.mouse.wheel(0, -400);  // about a fifth of the dance in view
  await expect.poll(async () => (await drawn()).filter((l) => l.count !== 1).length).toBeGreaterThan(3);
  const zoomed = await drawn();
  for (const label of zoomed) {
    expect([label.bar, label.count]).toEqual([grid.bars[label.index], grid.counts[label.index]]);
    expect(label.text).toBe(String(label.count === 1 ? label.bar : label.count));
  }
  await page.locator('#timeline').screenshot({ path: path.join(screenshotDir, 'timeline-counts.png') });
  const indexes = zoomed.map((l) => l.index);
  expect(indexes).toEqual(Array.from({ length: indexes.length }, (_, k) => indexes[0] + k));  // no beat skipped
});

test('the CSV\'s bar and count columns match the grid; choosing 3/4 recounts them and is kept for the music', async ({ page }) => {
  await openApp(page);
  await keyposesReady(page);
  await expect.poll(() => counted(page)).not.toBeNull();
  const four = await counted(page);
  const rows = await exportCsv(page);
  expectRowsMatch(rows, four);
  for (const r of rows) expect(Number(r.count)).toBeLessThanOrEqual(4);

  await page.locator('#meter-select').selectOption('3');
  await expect.poll(async () => (await counted(page))?.meter.beatsPerBar).toBe(3);
  const three = await counted(page);
  expect(three.meter.chosen).toBe(true);
  const recounted = await exportCsv(page);
  expectRowsMatch(recounted, three);
  for (const r of recounted) expect(Number(r.count)).toBeLessThanOrEqual(3);
  expect(recounted.map((r) => r.count)).not.toEqual(rows.map((r) => r.count));
  await expect(page.locator('#keypose-strip .keypose-count').first()).toHaveText(/^bar \d+ · [123]$/);

  // Count 1 one beat later: every count moves on by one.
  await page.locator('#downbeat-later').click();
  await expect.poll(async () => (await counted(page))?.meter.downbeatPhase).toBe((three.meter.downbeatPhase + 1) % 3);
  const shifted = await counted(page);
  shifted.counts.forEach((c, i) => expect(c).toBe(((three.counts[i] - 2 + 3) % 3) + 1));

  // Kept for this music across a reload.
  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  await expect.poll(async () => (await counted(page))?.meter.beatsPerBar).toBe(3);
  await expect(page.locator('#meter-select')).toHaveValue('3');
  expect((await counted(page)).meter.downbeatPhase).toBe(shifted.meter.downbeatPhase);
  await page.locator('#meter-select').selectOption('auto');
  await expect.poll(async () => (await counted(page))?.meter.beatsPerBar).toBe(4);
});

/** Width and height from a PNG's IHDR chunk. */
const pngSize = (bytes) => ({ width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) });

test('compared with a second performer, the sheet shows the two side by side on A4 pages, one row per bar and count either has a keypose on', async ({ page }) => {
  await openApp(page);
  await keyposesReady(page);
  const [single] = await Promise.all([page.waitForEvent('download'), page.locator('#export-sheet').click()]);
  const alone = pngSize(fs.readFileSync(await single.path()));
  expect(await page.evaluate(() => window.keyposeStudio.lastSheet.performers)).toBe(1);

  const second = await page.evaluate(() => window.keyposeStudio.state.takes[1].id);
  await page.locator('#compare-select').selectOption(String(second));
  const [pair] = await Promise.all([page.waitForEvent('download'), page.locator('#export-sheet').click()]);
  const png = fs.readFileSync(await pair.path());
  fs.copyFileSync(await pair.path(), path.join(screenshotDir, 'keypose-sheet-compare.png'));
  const size = pngSize(png);
  const layout = await page.evaluate(() => window.keyposeStudio.lastSheet);
  expect(layout).toMatchObject({ performers: 2, columns: 2, align: 'count', width: size.width, height: size.height });
  // One row per bar and count on which either performer has a keypose (the demo's performers share the music's grid).
  const keys = await page.evaluate((id) => {
    const { state } = window.keyposeStudio;
    const keysOf = (takeId) => {
      const take = state.takes.find((t) => t.id === takeId);
      const counts = state.countsFor(take);
      return state.keyposes.get(takeId).keyposes.map((k) => `${counts.bars[k.beat]}·${counts.counts[k.beat]}`);
    };
    return new Set([...keysOf(state.selectedTakeId), ...keysOf(id)]).size;
  }, second);
  expect(layout.rows).toBe(keys);
  // A4 pages (1240 × 1754 px) of 8 rows, about 16 keyposes a page.
  expect(layout.perPage).toBe(8);
  expect(layout.pages).toBe(Math.ceil(keys / 8));
  expect([size.width, size.height]).toEqual([1240, 1754 * layout.pages]);
  expect(alone.width).toBeGreaterThan(0);
});

test('two takes with different beat sources (music, motion) each show their own counts; their compared sheet is at most two pages', async ({ page }) => {
  const file = (relative) => ({ name: path.basename(relative), bytes: fs.readFileSync(requireData(test, relative)) });
  const asf = file('cmu-amc/05.asf');
  await openApp(page);
  // 05_02 opened with music (a click track), 05_06 alone: its beats come from its motion.
  await dropFiles(page, [asf, file('cmu-amc/05_02.amc'), { name: 'clicks.wav', bytes: clickTrackWav({ seconds: 10, bpm: 120 }) }]);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.takes.some((t) => t.fileName === '05_02.amc')), { timeout: 60_000 }).toBe(true);
  await dropFiles(page, [asf, file('cmu-amc/05_06.amc')]);
  const opened = () => page.evaluate(() => {
    const { state } = window.keyposeStudio;
    const takes = ['05_02.amc', '05_06.amc'].map((name) => state.takes.find((t) => t.fileName === name));
    if (!takes.every((t) => t && state.keyposes.has(t.id))) return null;
    return { ids: takes.map((t) => t.id), sources: takes.map((t) => state.beatsFor(t)?.source) };
  });
  await expect.poll(opened, { timeout: 60_000 }).not.toBeNull();
  const { ids, sources } = await opened();
  expect(sources).toEqual(['music', 'motion']);
  const [musicTake, motionTake] = ids;
  await page.locator(`#take-list li[data-take-id="${motionTake}"]`).click();
  // The take whose beats came from its motion has bars and counts on its strip.
  await expect(page.locator('.strip-row .keypose-thumb[data-bar]').first()).toBeVisible({ timeout: 20_000 });
  await page.locator(`#take-list li[data-take-id="${musicTake}"]`).click();
  await page.locator('#compare-select').selectOption(String(motionTake));
  // The compared take's strip row is counted in its own (motion) beats too.
  await expect(page.locator('.strip-row').nth(1).locator('.keypose-thumb[data-bar]').first()).toBeVisible({ timeout: 20_000 });
  const total = await page.evaluate((takeIds) => takeIds.reduce((n, id) => n + window.keyposeStudio.state.keyposes.get(id).keyposes.length, 0), ids);
  for (const align of ['count', 'time']) {
    await page.locator('#compare-align').selectOption(align);
    const [pair] = await Promise.all([page.waitForEvent('download'), page.locator('#export-sheet').click()]);
    const size = pngSize(fs.readFileSync(await pair.path()));
    if (align === 'count') fs.copyFileSync(await pair.path(), path.join(screenshotDir, 'keypose-sheet-compare-sources.png'));
    const layout = await page.evaluate(() => window.keyposeStudio.lastSheet);
    console.log(`compared sheet by ${align}: ${total} keyposes in ${layout.rows} rows on ${layout.pages} pages`);
    expect(layout).toMatchObject({ performers: 2, align, shown: total, width: size.width, height: size.height });
    expect(layout.rows).toBeLessThanOrEqual(total);  // every row holds a keypose: none says "no keypose on this beat"
    expect(layout.pages).toBeLessThanOrEqual(2);
  }
});

test('the meter controls and the strip\'s counts have no English left in Japanese', async ({ page }) => {
  await page.addInitScript(() => localStorage.setItem('keypose.language', 'ja'));
  await openApp(page);
  await keyposesReady(page);
  await expect.poll(() => counted(page)).not.toBeNull();
  await expect(page.locator('#meter-info')).toContainText('小節');
  expect(await englishLeft(page, { rootSelector: '#meter-controls' })).toEqual([]);
  await expect(page.locator('#keypose-strip .keypose-count').first()).toHaveText(/^\d+小節 · \d$/);
  const counts = await page.locator('#keypose-strip .keypose-count').allTextContents();
  expect(counts.filter((c) => /[A-Za-z]{3,}/.test(c))).toEqual([]);
});
