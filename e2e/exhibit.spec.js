// Exhibit mode and the studio on touch screens (issue 15), in Chromium with touch emulation at a tablet's
// 1024×768 and a phone's 390×844: the attract loop, the idle reset, a drag on the timeline, the layout and its
// touch targets, the mini study with its feedback and the owner's results behind the PIN, and the Japanese exhibit.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { c3dFile } from './support/c3d-fixture.js';
import { danceWithMelodyFiles } from './support/fixtures.js';
import { englishLeft } from './support/english-left.js';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const screenshots = path.join(repo, 'build/screenshots');
const bodyModel = JSON.parse(fs.readFileSync(path.join(repo, 'shared/body-model.json'), 'utf8'));
const SIZES = [{ width: 1024, height: 768 }, { width: 390, height: 844 }];

async function openExhibit(page, query = 'exhibit=1&idle=3') {
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`/?${query}`);
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  return errors;
}

/** Every visible element outside a scrolling or clipping box (those are checked themselves) within the viewport's width. */
const overflow = (page) => page.evaluate(() => {
  const clipped = (element) => {
    for (let p = element.parentElement; p && p !== document.body; p = p.parentElement) {
      if (getComputedStyle(p).overflowX !== 'visible') return true;
    }
    return false;
  };
  const outside = [];
  for (const element of document.body.querySelectorAll('*')) {
    const box = element.getBoundingClientRect();
    if (!box.width || !box.height || getComputedStyle(element).visibility === 'hidden' || clipped(element)) continue;
    if (box.left < -0.5 || box.right > innerWidth + 0.5) {
      outside.push(`${element.tagName.toLowerCase()}.${element.className} ${Math.round(box.left)}–${Math.round(box.right)}`);
    }
  }
  return { scrollWidth: document.documentElement.scrollWidth, innerWidth, outside };
});

/** The visible touch targets and their boxes. */
const targets = (page, selector) => page.evaluate((selector) => [...document.querySelectorAll(selector)]
  .filter((e) => !e.closest('[hidden]') && getComputedStyle(e).visibility !== 'hidden')
  .map((e) => {
    const box = e.getBoundingClientRect();
    return { what: `${e.tagName.toLowerCase()}.${e.className}[${e.getAttribute('aria-label') ?? e.textContent.trim().slice(0, 20)}]`, width: box.width, height: box.height };
  })
  .filter((t) => t.width > 0 && t.height > 0), selector);
const TARGETS = 'button, a[href], select, input:not([type="hidden"]), label.button, summary, [role="button"]';

/** A one-finger drag as the touch screen sends it (real touch events, so touch-action and gestures apply). */
async function touchDrag(page, from, to, steps = 14) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from.x, y: from.y }] });
  for (let i = 1; i <= steps; i++) {
    const x = from.x + ((to.x - from.x) * i) / steps;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y: from.y }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

async function pinch(page, centre, from, to) {
  const cdp = await page.context().newCDPSession(page);
  const points = (d) => [{ x: centre.x - d / 2, y: centre.y, id: 1 }, { x: centre.x + d / 2, y: centre.y, id: 2 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: points(from) });
  for (let i = 1; i <= 10; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: points(from + ((to - from) * i) / 10) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

const tapCentre = async (page) => {
  const size = page.viewportSize();
  await page.touchscreen.tap(size.width / 2, size.height / 3);
};

for (const size of SIZES) {
  test.describe(`exhibit at ${size.width}×${size.height}`, () => {
    test.use({ viewport: size, hasTouch: true });

    test('the attract loop starts within the idle time, plays and announces keyposes, and a tap stops it', async ({ page }) => {
      const errors = await openExhibit(page);
      await expect(page.locator('body')).toHaveAttribute('data-attract', 'on', { timeout: 3000 + 2000 });
      await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.playing)).toBe(true);
      await expect(page.locator('body[data-attract-keypose]')).toHaveCount(1, { timeout: 30_000 });
      await expect(page.locator('.exhibit-attract-keypose')).toHaveText(/^Keypose \d+ of \d+$/);
      await expect(page.locator('.keypose-thumb.current')).toHaveCount(1);
      // The waking tap lands where the play button is: it wakes the exhibit and presses nothing.
      const play = await page.locator('.exhibit-play').boundingBox();
      await page.touchscreen.tap(play.x + play.width / 2, play.y + play.height / 2);
      await expect(page.locator('body')).toHaveAttribute('data-attract', 'off');
      await expect(page.locator('.exhibit-attract')).toBeHidden();
      await page.waitForTimeout(300);
      expect(await page.evaluate(() => window.keyposeStudio.state.playing)).toBe(false);
      expect(errors).toEqual([]);
    });

    test("a visitor's changes are gone after the idle reset and after a reload", async ({ page }) => {
      // A longer idle time than the other tests: the visitor's steps must fit in it on a busy machine.
      await openExhibit(page, 'exhibit=1&idle=12');
      const dims = page.locator('input[name="exhibit-dims"]');
      await expect(dims).toHaveValue('3');
      // A visitor arrives (the tap that ends the attract loop), then moves the slider.
      await expect(page.locator('body')).toHaveAttribute('data-attract', 'on', { timeout: 12_000 + 3000 });
      await tapCentre(page);
      await dims.fill('5');
      await expect(page.locator('.view-tabs [data-view="lowdim"]')).toHaveAttribute('aria-pressed', 'true');
      await expect(page.locator('#lowdim-view input[name="lowdim-dims"]')).toHaveValue('5');
      await page.evaluate(() => window.keyposeStudio.player.seek(20));
      // Still the visitor's visit (the idle reset is yet to come).
      expect(await page.evaluate(() => [document.body.dataset.attract, window.keyposeStudio.state.time])).toEqual(['off', 20]);
      await expect(page.locator('body')).toHaveAttribute('data-attract', 'on', { timeout: 12_000 + 3000 });
      await expect(dims).toHaveValue('3');
      await expect(page.locator('.view-tabs [data-view="studio"]')).toHaveAttribute('aria-pressed', 'true');
      expect(await page.evaluate(() => window.keyposeStudio.state.time)).toBeLessThan(5);

      await tapCentre(page);
      await dims.fill('6');
      await expect(page).toHaveURL(/#view=lowdim/);
      await page.reload();
      await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
      await expect(dims).toHaveValue('3');
      await expect(page.locator('.view-tabs [data-view="studio"]')).toHaveAttribute('aria-pressed', 'true');
      expect(await page.evaluate(() => Object.keys(localStorage).filter((k) => localStorage.getItem(k).includes('"dims":6')))).toEqual([]);
    });

    test('a horizontal drag on the timeline moves the playhead by the dragged share of the visible span and never navigates away', async ({ page }) => {
      await openExhibit(page, 'exhibit=1&idle=60');
      const url = page.url();
      await page.locator('#timeline').scrollIntoViewIfNeeded();
      const box = await page.locator('#timeline').boundingBox();
      const y = box.y + box.height * 0.75;  // the energy lane (the beat lane's beats can be dragged)
      const from = { x: box.x + box.width * 0.1, y };
      const to = { x: box.x + box.width * 0.1 + Math.round(box.width * 0.68), y };
      await touchDrag(page, { x: from.x, y }, { x: from.x, y });  // a touch where the drag starts: the playhead goes there
      const start = await page.evaluate(() => window.keyposeStudio.state.time);
      await touchDrag(page, from, to);
      expect(page.url(), 'a rightward drag must not take the browser back').toBe(url);  // without touch-action it does
      const end = await page.evaluate(() => window.keyposeStudio.state.time);
      const [a, b] = await page.evaluate(() => window.keyposeStudio.timeline.visible());
      const expected = ((to.x - from.x) / box.width) * (b - a);
      console.log(`timeline drag of ${to.x - from.x} px over ${box.width} px: moved ${(end - start).toFixed(2)} s, expected ${expected.toFixed(2)} s`);
      expect(Math.abs(end - start - expected)).toBeLessThan(0.1);
      expect(page.url()).toBe(url);

      // Two fingers spreading zoom in around their centre.
      await pinch(page, { x: box.x + box.width / 2, y }, 80, 240);
      const [a2, b2] = await page.evaluate(() => window.keyposeStudio.timeline.visible());
      expect(b2 - a2).toBeLessThan((b - a) * 0.6);
      expect(page.url()).toBe(url);
    });

    test('no element overflows the viewport and every visible touch target is at least 48×48 px', async ({ page }) => {
      await openExhibit(page, 'exhibit=1&idle=60');
      await expect(page.locator('.keypose-thumb').first()).toBeVisible({ timeout: 30_000 });
      for (const tab of ['studio', 'lowdim']) {
        await page.locator(`.view-tabs [data-view="${tab}"]`).tap();
        const o = await overflow(page);
        expect(o.outside, `${tab}: elements beyond the viewport`).toEqual([]);
        expect(o.scrollWidth).toBeLessThanOrEqual(o.innerWidth);
        const small = (await targets(page, TARGETS)).filter((t) => t.width < 47.5 || t.height < 47.5);
        expect(small, `${tab}: touch targets under 48×48 px`).toEqual([]);
      }
      await page.locator('.view-tabs [data-view="studio"]').tap();
      await expect(page.locator('label[for="file-input"]')).toBeHidden();
      fs.mkdirSync(screenshots, { recursive: true });
      await page.evaluate(() => window.keyposeStudio.player.seek(12));
      await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
      await page.screenshot({ path: path.join(screenshots, `exhibit-${size.width}x${size.height}.png`) });
    });
  });
}

test.describe('exhibit mini study and owner', () => {
  test.use({ viewport: { width: 1024, height: 768 }, hasTouch: true });

  test("after the idle reset the exhibit is back in the owner's language with no banner, and the settings button is on screen", async ({ page }) => {
    await openExhibit(page, 'exhibit=1&idle=4');
    const body = page.locator('body');
    await expect(body).toHaveAttribute('data-attract', 'on', { timeout: 4000 + 3000 });
    await tapCentre(page);
    // A visitor switches to Japanese; the studio reports something technical meanwhile.
    await page.locator('#language-select').selectOption('ja');
    await expect(page.locator('html')).toHaveAttribute('lang', 'ja');
    await page.evaluate(() => window.keyposeStudio.state.report('warning', 'rig recognised as something technical'));
    await expect(page.locator('#status')).toBeHidden();  // visitors see no technical banner
    await expect(body).toHaveAttribute('data-attract', 'on', { timeout: 4000 + 3000 });
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    await expect(page.locator('.exhibit-natural')).toHaveText('Which one looks more natural?');
    expect(await page.evaluate(() => window.keyposeStudio.state.messages.length)).toBe(0);
    expect(await page.evaluate(() => localStorage.getItem('keypose.language'))).not.toBe('ja');
    // Opened again (with a long idle time, so that the attract loop's layer stays away): still the owner's language.
    await page.goto('/?exhibit=1&idle=600');
    await expect(body).toHaveAttribute('data-ready', 'true');
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    // The owner's settings button is on screen, not under the timeline: the point at its centre is the button.
    const button = page.locator('.exhibit-owner-button');
    await expect(button).toBeVisible();
    const box = await button.boundingBox();
    expect(box.y + box.height).toBeLessThanOrEqual(768);
    const hit = await page.evaluate(({ x, y }) => document.elementFromPoint(x, y)?.closest('.exhibit-owner-button') !== null,
      { x: box.x + box.width / 2, y: box.y + box.height / 2 });
    expect(hit, 'the settings button is covered').toBe(true);
  });

  test('the mini study records an answer, the visitor reads the feedback, and the owner PIN opens the results and keeps the start', async ({ page }) => {
    const errors = await openExhibit(page, 'exhibit=1&idle=120');
    const study = page.locator('.exhibit-study');
    for (const [n, side] of [[1, 'left'], [2, 'right']]) {
      if (n === 1) await page.locator('.exhibit-natural').tap();
      else await page.locator('.exhibit-again').tap();
      await expect(study).toHaveAttribute('data-state', 'asking', { timeout: 60_000 });
      const small = (await targets(page, '.exhibit-study button')).filter((t) => t.width < 47.5 || t.height < 47.5);
      expect(small).toEqual([]);
      await page.locator(`.exhibit-choose-${side}`).tap();
      await expect(study).toHaveAttribute('data-state', 'answered');
      await expect(page.locator('.exhibit-feedback')).toHaveText(n === 1
        ? /^You chose the (keypose|other) version; \d+ % of visitors' choices so far (did|went to the keypose version)\.$/
        : new RegExp(`^You chose the keypose version [0-${n}] of ${n} times; \\d+ % of visitors' choices so far did\\.$`));
      await expect(page.locator('.exhibit-study-message')).toHaveText(/^The keypose version was on the (left|right)\.$/);
    }
    fs.mkdirSync(screenshots, { recursive: true });
    await page.screenshot({ path: path.join(screenshots, 'exhibit-mini-study.png') });
    const stored = await page.evaluate(() => new Promise((resolve, reject) => {
      const open = indexedDB.open('keypose-study');
      open.onerror = () => reject(open.error);
      open.onsuccess = () => {
        const all = open.result.transaction('trials').objectStore('trials').index('study_id').getAll('exhibit');
        all.onsuccess = () => resolve(all.result.map((r) => [r.response_side, r.chose_keypose === (r.response_side === r.keypose_side)]));
      };
    }));
    expect(stored).toEqual([['left', true], ['right', true]]);
    await page.locator('.exhibit-study-close').tap();

    // A visitor's slider the owner keeps as everyone's start.
    await page.locator('input[name="exhibit-dims"]').fill('5');
    await page.locator('.exhibit-owner-button').tap();
    await expect(page.locator('.pin-gate')).toBeVisible();
    for (const key of ['1', '2', '3', '4']) await page.locator(`.pin-key[data-key="${key}"]`).tap();
    await expect(page.locator('.pin-message')).toHaveText('Wrong PIN');
    for (const key of ['0', '0', '0', '0']) await page.locator(`.pin-key[data-key="${key}"]`).tap();
    const owner = page.locator('.exhibit-owner');
    await expect(owner).toBeVisible();
    await expect(owner.locator('.exhibit-owner-count')).toHaveText(/^2 answers from 1 visitor,/);
    await expect(owner.locator('.results-total').first()).toContainText('/ 2');
    const [download] = await Promise.all([page.waitForEvent('download'), owner.locator('.exhibit-owner-export').tap()]);
    expect(download.suggestedFilename()).toMatch(/^exhibit-answers-.*\.csv$/);
    const csv = fs.readFileSync(await download.path(), 'utf8').trim().split('\r\n');
    expect(csv).toHaveLength(3);
    expect(csv[1]).toContain('exhibit');
    await owner.locator('.exhibit-owner-start').tap();
    await expect(owner.locator('.exhibit-owner-note')).toHaveText(/^Saved/);
    await owner.locator('.exhibit-owner-close').tap();
    await page.reload();
    await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
    await expect(page.locator('input[name="exhibit-dims"]')).toHaveValue('5');
    expect(errors).toEqual([]);
  });
});

test.describe('exhibit with the owner\'s takes', () => {
  test.use({ viewport: { width: 1024, height: 768 }, hasTouch: true });

  test("the owner's chosen take replaces the demo and opens again at every reload; the demo comes back when chosen", async ({ page }) => {
    const errors = await openExhibit(page, 'exhibit=1&idle=120');
    await page.locator('.exhibit-owner-button').tap();
    for (const key of ['0', '0', '0', '0']) await page.locator(`.pin-key[data-key="${key}"]`).tap();
    const bytes = c3dFile({
      labels: bodyModel.markers.map((m) => m.name), frames: 600, rate: 60,
      positions: (f, m) => bodyModel.markers[m].rest.map((v, axis) => 1000 * v + (axis === 2 ? 80 * Math.abs(Math.sin((Math.PI * f) / 30)) : 0)),
    });
    await page.locator('input[name="exhibit-takes"]').setInputFiles({ name: 'museum-dance.c3d', mimeType: 'application/octet-stream', buffer: bytes });
    await expect(page.locator('.exhibit-owner-note')).toHaveText('The exhibit now opens the chosen files (1).');
    await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.takes.map((t) => t.name))).toEqual(['museum-dance']);
    await page.reload();
    await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
    expect(await page.evaluate(() => window.keyposeStudio.state.takes.map((t) => t.name))).toEqual(['museum-dance']);

    await page.locator('.exhibit-owner-button').tap();
    for (const key of ['0', '0', '0', '0']) await page.locator(`.pin-key[data-key="${key}"]`).tap();
    await page.locator('.exhibit-owner-demo').tap();
    await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.takes.length)).toBe(8);
    await page.reload();
    await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
    expect(await page.evaluate(() => window.keyposeStudio.state.takes.every((t) => t.source === 'demo'))).toBe(true);
    expect(errors).toEqual([]);
  });
});

test.describe("exhibit with a dance that does not repeat", () => {
  test.use({ viewport: { width: 1024, height: 768 }, hasTouch: true });

  test("the owner's dance-with-melody take that does not repeat plays in the mini study, from its excerpt, with no banner", async ({ page }) => {
    test.setTimeout(180_000);
    const files = danceWithMelodyFiles(test, 'DANCE_C_2');
    const errors = await openExhibit(page, 'exhibit=1&idle=120');
    await page.locator('.exhibit-owner-button').tap();
    for (const key of ['0', '0', '0', '0']) await page.locator(`.pin-key[data-key="${key}"]`).tap();
    await page.locator('input[name="exhibit-takes"]').setInputFiles(files);
    await expect(page.locator('.exhibit-owner-note')).toHaveText('The exhibit now opens the chosen files (3).', { timeout: 60_000 });
    await page.locator('.exhibit-owner-close').tap();
    await expect.poll(() => page.evaluate(() => {
      const { state } = window.keyposeStudio;
      return state.takes.length === 1 && state.takes[0].source === 'file' ? state.selectedKeyposes?.keyposes.length ?? -1 : -1;
    }), { timeout: 90_000 }).toBeGreaterThan(10);
    await page.locator('.exhibit-natural').tap();
    const study = page.locator('.exhibit-study');
    await expect(study).toHaveAttribute('data-state', 'asking', { timeout: 90_000 });
    // The two dancers move: the stage's pixels change between two moments.
    const box = study.locator('canvas').first();
    const before = await box.screenshot();
    await page.waitForTimeout(400);
    expect((await box.screenshot()).equals(before)).toBe(false);
    // The rebuild is the core's excerpt (the dance does not repeat), and nothing technical is shown to the visitor.
    const cycle = await page.evaluate(() => window.keyposeStudio.session.allRebuilt.then(({ result }) => result.takes[0].cycle.source));
    expect(cycle).toBe('excerpt');
    await expect(page.locator('#status .message.error')).toHaveCount(0);
    await page.locator('.exhibit-choose-left').tap();
    await expect(study).toHaveAttribute('data-state', 'answered');
    expect(errors).toEqual([]);
  });
});

test.describe('exhibit offline', () => {
  test.use({ viewport: { width: 1024, height: 768 }, hasTouch: true });

  test('the exhibit keeps working offline once it has loaded (the study service worker caches the studio page too)', async ({ page, context }) => {
    await openExhibit(page, 'exhibit=1&idle=120');
    await expect.poll(() => page.evaluate(async () => Boolean((await navigator.serviceWorker.ready).active)), { timeout: 30_000 }).toBe(true);
    const cached = await page.evaluate(async () => {
      const names = await caches.keys();
      const cache = await caches.open(names.find((n) => n.startsWith('keypose-study-')));
      return (await cache.keys()).map((r) => new URL(r.url).pathname);
    });
    expect(cached).toContain('/index.html');
    await context.setOffline(true);
    await page.reload();
    await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
    await expect(page.locator('#exhibit-panel')).toBeVisible();
    expect(await page.evaluate(() => window.keyposeStudio.state.takes.length)).toBe(8);
    await context.setOffline(false);
  });
});

test.describe('the Japanese exhibit', () => {
  test.use({ viewport: { width: 1024, height: 768 }, hasTouch: true });

  test('the Japanese exhibit has no English left (attract loop, the whole page, mini study)', async ({ page }) => {
    await page.addInitScript(() => localStorage.setItem('keypose.language', 'ja'));
    await openExhibit(page, 'exhibit=1&idle=2');
    await expect(page.locator('body')).toHaveAttribute('data-attract', 'on', { timeout: 5000 });
    await expect(page.locator('body[data-attract-keypose]')).toHaveCount(1, { timeout: 30_000 });
    expect(await englishLeft(page, { rootSelector: '.exhibit-attract' })).toEqual([]);
    await openExhibit(page, 'exhibit=1&idle=120');
    expect(await englishLeft(page)).toEqual([]);  // the whole exhibit page, the studio's parts included
    await page.locator('.exhibit-natural').tap();
    await expect(page.locator('.exhibit-study')).toHaveAttribute('data-state', 'asking', { timeout: 60_000 });
    expect(await englishLeft(page, { rootSelector: '.exhibit-study' })).toEqual([]);
    await page.locator('.exhibit-choose-left').tap();
    await expect(page.locator('.exhibit-feedback')).toHaveText(/キーポーズ版/);
    expect(await englishLeft(page, { rootSelector: '.exhibit-study' })).toEqual([]);
    await page.screenshot({ path: path.join(screenshots, 'exhibit-ja.png') });
  });
});

test.describe('the studio on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true });

  test('the studio at 390×844 does not overflow, "Open files…" is on screen, and its buttons and sliders are at least 44 px high', async ({ page }) => {
    await page.goto('/');
    await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
    expect(await page.evaluate(() => matchMedia('(pointer: coarse)').matches)).toBe(true);
    await expect(page.locator('.keypose-thumb').first()).toBeVisible({ timeout: 30_000 });
    const o = await overflow(page);
    expect(o.outside).toEqual([]);
    expect(o.scrollWidth).toBeLessThanOrEqual(o.innerWidth);
    const open = await page.locator('label[for="file-input"]').boundingBox();
    expect(open.x).toBeGreaterThanOrEqual(0);
    expect(open.x + open.width).toBeLessThanOrEqual(390);
    const low = (await targets(page, 'button, .button, select, input[type="range"]')).filter((t) => t.height < 43.5);
    expect(low).toEqual([]);
    // The panels sit under the stage.
    const stage = await page.locator('.stage').boundingBox();
    const side = await page.locator('.side').boundingBox();
    expect(side.y).toBeGreaterThanOrEqual(stage.y + stage.height - 1);
  });
});
