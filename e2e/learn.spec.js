// A dance student's path: the header's Learn button walks through beats, energy, the keypose strip, the eigen
// rebuild and telling dancers apart, each step citing the loaded take's own numbers (read back here from the
// app's state), with Back / Next / Close and the real elements outlined; the Japanese path has no English
// left. The camera can follow a travelling dancer (its root stays near the view's centre) or fit everyone.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { openApp } from './support/app.js';
import { englishLeft } from './support/english-left.js';
import { requireData } from './support/fixtures.js';

const shots = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../build/screenshots');
const TAKE = 'dance-with-melody/DANCE_W_14';  // a waltz that travels about 5 m across the floor

const panel = (page) => page.locator('.learn-panel');
const step = (page) => page.evaluate(() => window.keyposeStudio.learn.step);
const frames = (page, n = 2) => page.evaluate((count) => new Promise((resolve) => {
  const tick = (left) => (left ? requestAnimationFrame(() => tick(left - 1)) : resolve());
  tick(count);
}), n);

/** The numbers the steps should cite, computed here from the state the app shows. */
const stateNumbers = (page) => page.evaluate(() => {
  const { state } = window.keyposeStudio;
  const a = state.selectedKeyposes;
  const times = a ? a.keyposes.map((k) => k.frame / a.energy.fps) : [];
  const gaps = a ? a.keyposes.map((k, i) => Math.abs(times[i] - state.beats.times[k.beat])) : [];
  let nearest = 0;
  times.forEach((t, i) => { if (Math.abs(t - state.time) < Math.abs(times[nearest] - state.time)) nearest = i; });
  return {
    beats: state.beats?.times.length ?? 0, bpm: Math.round(state.beats?.tempoBpm ?? 0), keyposes: times.length,
    meanGap: gaps.reduce((s, g) => s + g, 0) / Math.max(1, gaps.length), nearest, nearestTime: times[nearest],
    nearestGap: gaps[nearest], time: state.time, performers: state.takes.length, times,
  };
});

async function openTake(page, dir) {
  await page.locator('#file-input').setInputFiles(['skeletons.json', 'audio.mp3', 'config.json'].map((f) => path.join(dir, f)));
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.music?.name ?? ''), { timeout: 60_000 }).toBe('audio.mp3');
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.selectedKeyposes?.keyposes.length ?? -1), { timeout: 90_000 })
    .toBeGreaterThan(10);
}

/** Steps 1–3 on whatever is loaded: each cites the state's own numbers and outlines its real element. */
async function walkFirstSteps(page) {
  await page.locator('#learn-button').click();
  await expect(panel(page)).toBeVisible();
  expect(await step(page)).toBe('beats');
  let n = await stateNumbers(page);
  await expect(panel(page).locator('.learn-body')).toContainText(`${n.beats} beats, about ${n.bpm} per minute`);
  await expect(page.locator('#timeline')).toHaveAttribute('data-learn-target', 'true');
  await expect(page.locator('.learn-outline')).toHaveCount(2);
  await expect(panel(page).locator('.learn-counter')).toHaveText('Step 1 of 5');
  await expect(panel(page).locator('.learn-back')).toBeDisabled();

  await panel(page).locator('.learn-next').click();
  expect(await step(page)).toBe('energy');
  // The playhead is put on a keypose (an energy minimum) and the text says how far its beat is.
  await expect.poll(async () => (await stateNumbers(page)).time).toBeGreaterThan(0);
  n = await stateNumbers(page);
  expect(n.time).toBeCloseTo(n.nearestTime, 5);
  await expect(panel(page).locator('.learn-body')).toContainText(`This take has ${n.keyposes} keyposes, on average ${n.meanGap.toFixed(2)} s from their beat`);
  await expect(panel(page).locator('.learn-live'))
    .toHaveText(`The playhead is on keypose ${n.nearest + 1} at ${n.nearestTime.toFixed(2)} s: the nearest beat is ${n.nearestGap.toFixed(2)} s away.`);
  await panel(page).getByRole('button', { name: 'Show the next one' }).click();
  await expect.poll(async () => (await stateNumbers(page)).nearest).toBe((n.nearest + 1) % n.keyposes);
  const after = await stateNumbers(page);
  await expect(panel(page).locator('.learn-live')).toContainText(`keypose ${after.nearest + 1} at ${after.nearestTime.toFixed(2)} s`);

  await panel(page).locator('.learn-next').click();
  expect(await step(page)).toBe('strip');
  await expect(panel(page).locator('.learn-body')).toContainText(`this take's ${n.keyposes} keyposes`);
  await expect(page.locator('#keypose-strip .strip-row').first()).toHaveAttribute('data-learn-target', 'true');
  await page.locator('#keypose-strip .strip-row').first().locator('.keypose-thumb').nth(2).click();
  await expect(panel(page).locator('.learn-live')).toHaveText(`You are at keypose 3 of ${n.keyposes} (${n.times[2].toFixed(2)} s).`);
  return n;
}

test('the Learn path walks the demo step by step with its own numbers; Back, Next and Close work', async ({ page }) => {
  test.setTimeout(150_000);
  const errors = await openApp(page);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 30_000 }).toBe(8);
  await walkFirstSteps(page);

  await panel(page).locator('.learn-next').click();
  expect(await step(page)).toBe('eigen');
  await expect(page.locator('#lowdim-view')).toBeVisible();
  await expect(page.locator('#lowdim-view')).toHaveAttribute('data-state', 'ready', { timeout: 60_000 });
  const eigenLine = () => page.evaluate(() => {
    const snap = window.keyposeStudio.lowdim.snapshot();
    const focus = Number(document.querySelector('#lowdim-view input[name="lowdim-dims"]').value) - 1;
    return `With ${snap.dims[focus]} dimensions, ${(100 * snap.variance.keypose[snap.dims[focus] - 1]).toFixed(1)} % of the variety ` +
      `of poses is kept, and hands and feet are off by ${(snap.endEffectorError.keypose[focus] / 1000).toFixed(1)} m`;
  });
  await expect(panel(page).locator('.learn-live')).toContainText(await eigenLine());
  await panel(page).getByRole('button', { name: 'More dimensions' }).click();
  await expect(page.locator('#lowdim-view input[name="lowdim-dims"]')).toHaveValue('4');
  await expect(page.locator('#lowdim-view .lowdim-dims-value')).toHaveText('4D');
  await expect(panel(page).locator('.learn-live')).toContainText(await eigenLine());
  expect(await eigenLine()).toContain('With 4 dimensions');

  await panel(page).locator('.learn-next').click();
  expect(await step(page)).toBe('style');
  await expect(page.locator('#style-view')).toBeVisible();
  await expect(panel(page).locator('.learn-body')).toContainText('8 performers are loaded');
  await panel(page).getByRole('button', { name: 'Build the model' }).click();
  await expect(page.locator('#style-view')).toHaveAttribute('data-state', 'ready', { timeout: 60_000 });
  const style = await page.evaluate(() => window.keyposeStudio.style.snapshot());
  await expect(panel(page).locator('.learn-live'))
    .toHaveText(`It named the right dancer for ${Math.round(style.accuracy.person * style.probes)} of ${style.probes} steps (${(100 * style.accuracy.person).toFixed(1)} %).`);
  await expect(panel(page).locator('.learn-next')).toHaveText('Finish');

  // Back returns to the eigen step (and its view); Finish closes and returns to the view the path started on.
  await panel(page).locator('.learn-back').click();
  expect(await step(page)).toBe('eigen');
  await expect(page.locator('#lowdim-view')).toBeVisible();
  await page.keyboard.press('ArrowRight');  // focus is in the panel: the arrow steps on, not the playhead
  expect(await step(page)).toBe('style');
  await panel(page).locator('.learn-next').click();
  await expect(panel(page)).toBeHidden();
  expect(await step(page)).toBeNull();
  await expect(page.locator('#stage')).toBeVisible();
  await expect(page.locator('.learn-outline')).toHaveCount(0);
  await expect(page.locator('[data-learn-target]')).toHaveCount(0);

  // Esc closes from any step; the Learn button gets the focus back.
  await page.locator('#learn-button').click();
  await panel(page).locator('.learn-next').click();
  await page.keyboard.press('Escape');
  await expect(panel(page)).toBeHidden();
  await expect(page.locator('#learn-button')).toBeFocused();
  expect(errors).toEqual([]);
});

test('the Learn path on a real dance with its music cites that take, and says what telling dancers apart needs', async ({ page }) => {
  test.setTimeout(240_000);
  const dir = requireData(test, TAKE);
  const errors = await openApp(page);
  await openTake(page, dir);
  const n = await walkFirstSteps(page);
  expect(n.performers).toBe(1);
  await panel(page).locator('.learn-next').click();
  expect(await step(page)).toBe('eigen');
  // Its rebuild (numbers from the view); a waltz that does not repeat is rebuilt from its excerpt, said first.
  await expect(page.locator('#lowdim-view')).toHaveAttribute('data-state', 'ready', { timeout: 90_000 });
  const live = panel(page).locator('.learn-live');
  await expect(live).toContainText(/With 3 dimensions, [\d.]+ % of the variety of poses is kept/);
  if (await page.locator('#lowdim-view').getAttribute('data-cycle') === 'excerpt') {
    await expect(live).toContainText(/^This dance does not repeat, so its first \d+ keyposes stand for it/);
  }
  await page.screenshot({ path: path.join(shots, 'learn-real-take.png') });
  await panel(page).locator('.learn-next').click();
  expect(await step(page)).toBe('style');
  await expect(panel(page).locator('.learn-body')).toContainText('needs at least two performers dancing the same steps, and 1 is loaded');
  await expect(page.locator('#take-list')).toHaveAttribute('data-learn-target', 'true');
  await panel(page).getByRole('button', { name: 'Close' }).click();
  await expect(panel(page)).toBeHidden();
  expect(errors).toEqual([]);
});

test('the Japanese Learn path and camera controls have no English left, and a step is pictured in both languages', async ({ page }) => {
  test.setTimeout(150_000);
  fs.mkdirSync(shots, { recursive: true });
  await openApp(page);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 30_000 }).toBe(8);
  await page.locator('#learn-button').click();
  await panel(page).locator('.learn-next').click();
  await frames(page, 3);
  await page.screenshot({ path: path.join(shots, 'learn-en.png') });
  await panel(page).getByRole('button', { name: 'Close' }).click();

  await page.locator('#language-select').selectOption('ja');
  await expect(page.locator('html')).toHaveAttribute('lang', 'ja');
  await expect(page.locator('#learn-button')).toHaveText('学ぶ');
  expect(await englishLeft(page, { rootSelector: '.camera-controls' })).toEqual([]);
  await page.locator('#learn-button').click();
  for (const id of ['beats', 'energy', 'strip', 'eigen', 'style']) {
    expect(await step(page)).toBe(id);
    if (id === 'eigen') await expect(page.locator('#lowdim-view')).toHaveAttribute('data-state', 'ready', { timeout: 60_000 });
    if (id === 'energy') {
      await page.screenshot({ path: path.join(shots, 'learn-ja.png') });
      const n = await stateNumbers(page);
      await expect(panel(page).locator('.learn-live')).toContainText(`${n.nearestGap.toFixed(2)} 秒`);
    }
    expect(await englishLeft(page), `step ${id}`).toEqual([]);  // the whole page at every step
    await panel(page).locator('.learn-next').click();
  }
  await expect(panel(page)).toBeHidden();
});

/** The selected take's root on the canvas at several moments of play, as offsets from the canvas centre (px). */
async function rootPath(page, from, seconds) {
  await page.evaluate((t) => window.keyposeStudio.player.seek(t), from);
  await frames(page, 40);  // a following camera settles on the dancer first
  await page.evaluate(() => window.keyposeStudio.player.play());
  const offsets = [];
  for (let i = 0; i < seconds * 4; i++) {
    await page.waitForTimeout(250);
    offsets.push(await page.evaluate(() => {
      const { stage, state } = window.keyposeStudio;
      const p = stage.toScreen(stage.waistScreenPosition(state.selectedTakeId));
      const { clientWidth: w, clientHeight: h } = stage.container;
      return { dx: p.x - w / 2, dy: p.y - h / 2, w, h, t: state.time };
    }));
  }
  await page.evaluate(() => window.keyposeStudio.player.pause());
  return offsets;
}

test('following the dancer keeps a travelling dancer\'s root near the view centre; without it the root drifts', async ({ page }) => {
  test.setTimeout(240_000);
  const dir = requireData(test, TAKE);
  await openApp(page);
  await openTake(page, dir);
  const worst = (offsets) => Math.max(...offsets.map((o) => Math.hypot(o.dx, o.dy)));
  const still = await rootPath(page, 10, 4);  // 10–14 s: the couple crosses 2.4 m of the floor
  await page.locator('#camera-follow').click();
  await expect(page.locator('#camera-follow')).toHaveAttribute('aria-pressed', 'true');
  const followed = await rootPath(page, 10, 4);
  const { w, h } = followed[0];
  const band = 0.1 * Math.min(w, h);  // 10 % of the canvas: the glide lags a waltzing couple by about 0.2 m
  const worstAxis = (offsets, axis) => Math.max(...offsets.map((o) => Math.abs(o[axis]))).toFixed(0);
  console.log(`root offset from the centre over 4 s of play: ${worst(still).toFixed(0)} px without following, ` +
    `${worst(followed).toFixed(0)} px following (x ${worstAxis(followed, 'dx')}, y ${worstAxis(followed, 'dy')}); ` +
    `band ${band.toFixed(0)} px, canvas ${w}×${h}`);
  expect(followed.at(-1).t - followed[0].t).toBeGreaterThan(2);  // it really played
  expect(worst(followed)).toBeLessThan(band);
  expect(worst(still)).toBeGreaterThan(3 * band);
  // Off again: the camera stays where it is while the dancer moves on.
  await page.locator('#camera-follow').click();
  await expect(page.locator('#camera-follow')).toHaveAttribute('aria-pressed', 'false');
});

/** Every marker of every performer on the canvas at `count` moments spread over the take. */
async function markersOutside(page, count) {
  const duration = await page.evaluate(() => window.keyposeStudio.state.duration);
  let outside = 0;
  let seen = 0;
  for (let i = 0; i < count; i++) {
    await page.evaluate((t) => window.keyposeStudio.player.seek(t), (duration * i) / (count - 1));
    const r = await page.evaluate(() => {
      const { stage } = window.keyposeStudio;
      const { clientWidth: w, clientHeight: h } = stage.container;
      const points = stage.markersOnScreen().flatMap((m) => m.points);
      return { n: points.length, outside: points.filter((p) => !(p.x >= 0 && p.x <= w && p.y >= 0 && p.y <= h)).length };
    });
    outside += r.outside;
    seen += r.n;
  }
  return { outside, seen };
}

test('fit everyone frames every performer\'s markers over the whole take', async ({ page }) => {
  test.setTimeout(240_000);
  await openApp(page);
  // Zoomed in with the wheel, as a user would, several performers leave the view; fit everyone brings all back.
  const box = await page.locator('#stage').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 8; i++) await page.mouse.wheel(0, -300);
  await frames(page, 3);
  const zoomed = await markersOutside(page, 3);
  expect(zoomed.outside).toBeGreaterThan(0);
  await page.locator('#camera-fit').click();
  const demo = await markersOutside(page, 12);
  expect(demo.seen).toBe(8 * 33 * 12);
  expect(demo.outside).toBe(0);

  const dir = requireData(test, TAKE);
  await openTake(page, dir);
  const before = await markersOutside(page, 12);
  await page.locator('#camera-fit').click();
  const fitted = await markersOutside(page, 12);
  console.log(`demo zoomed in: ${zoomed.outside} of ${zoomed.seen} markers off screen; after fit everyone ${demo.outside}. ` +
    `Travelling waltz: ${before.outside} of ${before.seen} off screen in the default view, ${fitted.outside} after fit everyone`);
  expect(fitted.outside).toBe(0);
});

test.describe('on a touch screen', () => {
  test.use({ hasTouch: true, viewport: { width: 1024, height: 768 } });

  test('the Learn path is walked with taps: Next, a keypose in the strip, Back and Close', async ({ page }) => {
    await openApp(page);
    await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 30_000 }).toBe(8);
    await page.locator('#learn-button').tap();
    await panel(page).locator('.learn-next').tap();
    await panel(page).locator('.learn-next').tap();
    expect(await step(page)).toBe('strip');
    const n = await stateNumbers(page);
    await page.locator('#keypose-strip .keypose-thumb').nth(1).tap();
    await expect(panel(page).locator('.learn-live')).toHaveText(`You are at keypose 2 of ${n.keyposes} (${n.times[1].toFixed(2)} s).`);
    await panel(page).locator('.learn-back').tap();
    expect(await step(page)).toBe('energy');
    await panel(page).locator('.learn-close').tap();
    await expect(panel(page)).toBeHidden();
  });
});
