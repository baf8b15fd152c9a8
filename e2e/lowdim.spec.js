// A teacher looks at the demo's dance in a few dimensions: the Eigen motion tab shows the selected performer's
// cycle rebuilt with 1..6 dimensions from keypose- and uniform-based prototypes, the eigen space, ρ(K′) and
// the end-effector errors, plays with the transport, and exports the rebuild (TRC) and the prototype (JSON).
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { openApp, watchRequests } from './support/app.js';
import { danceWithMelodyFiles, screenshotDir } from './support/fixtures.js';

// Pixels of a WebGL canvas (drawing buffer preserved) that differ from its background colour.
const drawnPixels = (page, selector) => page.evaluate((s) => {
  const source = document.querySelector(s);
  const copy = document.createElement('canvas');
  copy.width = source.width;
  copy.height = source.height;
  const g = copy.getContext('2d');
  g.drawImage(source, 0, 0);
  const { data } = g.getImageData(0, 0, copy.width, copy.height);
  const [r0, g0, b0] = data;
  let count = 0;
  for (let i = 0; i < data.length; i += 4) {
    if (Math.abs(data[i] - r0) + Math.abs(data[i + 1] - g0) + Math.abs(data[i + 2] - b0) > 40) count++;
  }
  return count;
}, selector);

test('the Eigen motion tab shows the 1–6D rebuilds, the eigen space and ρ rising', async ({ page, baseURL }) => {
  const outside = watchRequests(page, baseURL);
  const errors = await openApp(page);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 30_000 }).toBe(8);

  await page.getByRole('button', { name: 'Eigen motion' }).click();
  const view = page.locator('#lowdim-view');
  await expect(view).toBeVisible();
  await expect(view).toHaveAttribute('data-state', 'ready', { timeout: 60_000 });
  await expect(page.locator('#stage')).toBeHidden();

  const snap = await page.evaluate(() => window.keyposeStudio.lowdim.snapshot());
  expect(snap.takes).toBe(8);
  expect(snap.dims).toEqual([1, 2, 3, 4, 5, 6]);
  expect(snap.figureRows).toEqual({ keypose: 6, uniform: 6 });
  expect(snap.eigenKeyposes).toBeGreaterThanOrEqual(8 * 2);
  await expect(view.locator('.lowdim-column-label')).toHaveText(['1D', '2D', '3D', '4D', '5D', '6D', 'original']);
  await expect(view.locator('.lowdim-row-label')).toHaveText(['keypose', 'uniform']);

  // ρ rises with the dimensions and stays within 1, for both prototypes; the chart says so in its label.
  for (const rho of [snap.variance.keypose, snap.variance.uniform]) {
    for (let k = 1; k < rho.length; k++) expect(rho[k]).toBeGreaterThanOrEqual(rho[k - 1] - 1e-12);
    expect(rho[2]).toBeGreaterThan(rho[0]);
    expect(rho.at(-1)).toBeLessThanOrEqual(1 + 1e-9);
  }
  await expect(view.locator('canvas.lowdim-variance')).toHaveAttribute('aria-label', /Keypose prototype 1: [\d.]+ %, 2: /);
  const chartInk = await page.evaluate(() => {
    const c = document.querySelector('canvas.lowdim-variance');
    const { data } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
    let blue = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i + 2] > 200 && data[i] < 120) blue++;  // the keypose curve
    return blue;
  });
  expect(chartInk).toBeGreaterThan(100);

  // The figures and the eigen space are drawn.
  expect(await drawnPixels(page, '.lowdim-figures canvas')).toBeGreaterThan(2000);
  expect(await drawnPixels(page, '.lowdim-eigen canvas')).toBeGreaterThan(300);

  // The error table: one row per dimension, the keypose prototype's hands and feet closer with more dimensions.
  await expect(view.locator('.lowdim-errors thead th')).toHaveText(['Σ m', '1D', '2D', '3D', '4D', '5D', '6D']);
  await expect(view.locator('.lowdim-errors tbody tr')).toHaveCount(3);
  await expect(view.locator('.lowdim-errors tbody tr').first().locator('td').nth(2))
    .toHaveText((snap.endEffectorError.keypose[2] / 1000).toFixed(1));
  expect(snap.endEffectorError.keypose[5]).toBeLessThan(snap.endEffectorError.keypose[0]);

  // The slider focuses one pair.
  await view.locator('input[name="lowdim-dims"]').fill('4');
  await expect(view.locator('.lowdim-column-label.focused')).toHaveText('4D');
  await expect(view.locator('.lowdim-errors thead th.focused')).toHaveText('4D');

  // The transport drives the figures: the frame shown is the take's frame within the looped cycle.
  const at = snap.cycle.start + Math.floor((snap.cycle.end - snap.cycle.start) / 3);
  await page.evaluate((t) => window.keyposeStudio.player.seek(t), at / 60);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.lowdim.snapshot().frame)).toBe(at - snap.cycle.start);
  const later = snap.cycle.end + 5;  // past the cycle: it loops
  await page.evaluate((t) => window.keyposeStudio.player.seek(t), later / 60);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.lowdim.snapshot().frame)).toBe(5);

  // Another performer, rebuilt from the model kept in the worker (not recomputed), then the stretched-limb
  // colouring on.
  await view.locator('select[name="lowdim-performer"]').selectOption({ index: 4 });
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.lowdim.snapshot().performer))
    .toBe(await page.evaluate(() => window.keyposeStudio.state.takes[4].id));
  const other = await page.evaluate(() => window.keyposeStudio.lowdim.snapshot());
  expect(other.model).toBe(snap.model);
  expect(other.figureRows).toEqual({ keypose: 6, uniform: 6 });
  expect(other.endEffectorError.keypose).not.toEqual(snap.endEffectorError.keypose);
  await view.locator('input[name="lowdim-stretched"]').check();
  // One dimension cannot keep the limb lengths: some of its limbs are marked.
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.lowdim.snapshot().stretchedLimbs.keypose[0])).toBeGreaterThan(0);

  // The uniform prototype's eigen space (figure 3.3) and back.
  await view.locator('select[name="lowdim-space"]').selectOption('uniform');
  await expect(view.locator('.lowdim-eigen-panel .lowdim-legend')).toContainText('uniform poses');
  expect(await drawnPixels(page, '.lowdim-eigen canvas')).toBeGreaterThan(300);
  await view.locator('select[name="lowdim-space"]').selectOption('keypose');
  await expect(view.locator('.lowdim-eigen-panel .lowdim-legend')).toContainText('keyposes of every cycle');

  // Exports.
  const [json] = await Promise.all([page.waitForEvent('download'), view.locator('.lowdim-export-json').click()]);
  const prototype = JSON.parse(fs.readFileSync(await json.path(), 'utf8'));
  expect(prototype.mean).toHaveLength(99);
  expect(prototype.components[0]).toHaveLength(99);
  expect(prototype.takes).toHaveLength(8);
  const [trc] = await Promise.all([page.waitForEvent('download'), view.locator('.lowdim-export-trc').click()]);
  expect(trc.suggestedFilename()).toMatch(/keypose-4d-approach1\.trc$/);
  const text = fs.readFileSync(await trc.path(), 'utf8');
  expect(text.startsWith('PathFileType')).toBe(true);
  // One TRC frame per frame of the shown performer's cycle (NumFrames is the third header value).
  const shown = await page.evaluate(() => window.keyposeStudio.lowdim.snapshot().cycle);
  expect(Number(text.split('\n')[2].split('\t')[2])).toBe(shown.end - shown.start);

  // Approach 2 recomputes.
  await view.locator('select[name="lowdim-approach"]').selectOption('2');
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.lowdim.snapshot()?.approach), { timeout: 60_000 }).toBe(2);
  await view.locator('select[name="lowdim-approach"]').selectOption('1');
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.lowdim.snapshot()?.approach), { timeout: 60_000 }).toBe(1);
  await view.locator('input[name="lowdim-dims"]').fill('3');

  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  await page.screenshot({ path: path.join(screenshotDir, 'lowdim.png') });

  // The worker restarts and loses the kept model: another performer is computed afresh, not refused.
  const before = await page.evaluate(() => window.keyposeStudio.lowdim.snapshot().model);
  await page.evaluate(() => window.keyposeStudio.session.restartWorker('the analysis worker stopped: test crash'));
  await view.locator('select[name="lowdim-performer"]').selectOption({ index: 6 });
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.lowdim.snapshot().performer), { timeout: 60_000 })
    .toBe(await page.evaluate(() => window.keyposeStudio.state.takes[6].id));
  await expect(view).toHaveAttribute('data-state', 'ready');
  expect(await page.evaluate(() => window.keyposeStudio.lowdim.snapshot().model)).not.toBe(before);

  // A performer with too few keyposes to repeat gets the core's excerpt, not a refusal.
  await page.evaluate(() => {
    const { state } = window.keyposeStudio;
    const take = state.takes[2];
    const analysis = state.keyposes.get(take.id);
    state.setKeyposes(take.id, { ...analysis, keyposes: analysis.keyposes.slice(0, 2) });
    state.select(take.id);
  });
  await expect(view).toHaveAttribute('data-cycle', 'excerpt', { timeout: 60_000 });
  await expect(view).toHaveAttribute('data-state', 'ready');
  // One without any keypose has nothing to rebuild from: the view's status line names it, with no banner over it.
  const name = await page.evaluate(() => {
    const { state } = window.keyposeStudio;
    const take = state.takes[2];
    state.setKeyposes(take.id, { ...state.keyposes.get(take.id), keyposes: [] });
    return take.name;
  });
  await expect(view).toHaveAttribute('data-state', 'error', { timeout: 30_000 });
  await expect(view.locator('.lowdim-status')).toContainText(`take '${name}'`);
  await expect(page.locator('#status .message.error')).toHaveCount(0);
  expect(errors).toEqual([]);
  expect(outside).toEqual([]);
});

test('a cycle marked at the playhead replaces the one found, and Auto brings the found one back', async ({ page }) => {
  await openApp(page);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 30_000 }).toBe(8);
  await page.getByRole('button', { name: 'Eigen motion' }).click();
  const view = page.locator('#lowdim-view');
  await expect(view).toHaveAttribute('data-state', 'ready', { timeout: 60_000 });
  await expect(view.locator('.lowdim-status')).toContainText('cycle (found)');
  // The demo's second cycle, from its 9th to its 17th true keypose.
  const [start, end] = await page.evaluate(() => {
    const { state } = window.keyposeStudio;
    const truth = state.demoTruth.performers[0].keyposes.times_s;
    return [truth[8], truth[16]];
  });
  await page.evaluate((t) => window.keyposeStudio.player.seek(t), start);
  await view.locator('.lowdim-cycle-start').click();
  await page.evaluate((t) => window.keyposeStudio.player.seek(t), end);
  await view.locator('.lowdim-cycle-end').click();
  await expect(view.locator('.lowdim-status')).toContainText('cycle (marked)', { timeout: 60_000 });
  const fps = await page.evaluate(() => window.keyposeStudio.state.selectedTake.fps);
  await expect(view.locator('.lowdim-status')).toContainText(`frames ${Math.round(start * fps)}–${Math.round(end * fps)}`);
  await view.locator('.lowdim-cycle-auto').click();
  await expect(view.locator('.lowdim-status')).toContainText('cycle (found)', { timeout: 60_000 });
});

test('a dance-with-melody take that does not repeat shows its excerpt of the first keyposes, said in words; a marked cycle replaces it', async ({ page }) => {
  test.setTimeout(180_000);
  const files = danceWithMelodyFiles(test, 'DANCE_C_2');
  await openApp(page);
  await page.locator('#file-input').setInputFiles(files);
  // The take in place of the demo, with its keyposes (the demo's own would pass a plain count).
  await expect.poll(() => page.evaluate(() => {
    const { state } = window.keyposeStudio;
    return state.takes.length === 1 && state.takes[0].source === 'file' ? state.selectedKeyposes?.keyposes.length ?? -1 : -1;
  }), { timeout: 90_000 }).toBeGreaterThan(10);
  await page.getByRole('button', { name: 'Eigen motion' }).click();
  const view = page.locator('#lowdim-view');
  await expect(view).toHaveAttribute('data-state', 'ready', { timeout: 60_000 });
  await expect(view).toHaveAttribute('data-cycle', 'excerpt');
  await expect(view.locator('.lowdim-status')).toContainText(/this dance does not repeat, so its first \d+ keyposes are used/);
  await expect(view.locator('.lowdim-status')).toContainText('Start here / End here');
  // The excerpt runs from the first keypose to the fifth (the core's keypose_excerpt), and its rebuild is drawn.
  const { snap, frames } = await page.evaluate(() => ({
    snap: window.keyposeStudio.lowdim.snapshot(),
    frames: [...new Set(window.keyposeStudio.state.selectedKeyposes.keyposes.map((k) => k.frame))].sort((a, b) => a - b),
  }));
  expect(snap.cycle).toMatchObject({ source: 'excerpt', start: frames[0], end: frames[4] });
  expect(snap.figureRows.keypose).toBeGreaterThan(0);
  // No error banner over the view: the status line says it all.
  await expect(page.locator('#status .message.error')).toHaveCount(0);
  // Marking a cycle by hand works: 4 s from the playhead at 2 s.
  await page.evaluate(() => window.keyposeStudio.player.seek(2));
  await view.locator('.lowdim-cycle-start').click();
  await page.evaluate(() => window.keyposeStudio.player.seek(12));
  await view.locator('.lowdim-cycle-end').click();
  await expect(view).toHaveAttribute('data-state', 'ready', { timeout: 60_000 });
  await expect(view.locator('.lowdim-status')).toContainText('cycle (marked)');
});
