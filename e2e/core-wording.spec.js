// No core wording reaches people: the studio (each view and each Learn step), the exhibit and the study page, in
// English and Japanese, with the demo and with real files that the core refuses (music too short for a beat, a
// dance whose keyposes do not repeat), show no core function name (estimate_tempo, find_cycle, read_bvh, ...) and
// no number with more than three decimals; a refusal is a plain sentence with the core's text behind "details".
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import { dropFiles } from './support/app.js';
import { coreWording } from './support/core-wording.js';
import { clickTrackWav, danceWithMelodyFiles, requireData } from './support/fixtures.js';

const LANGUAGES = ['en', 'ja'];
const setLanguage = (page, code) => page.locator('#language-select').selectOption(code);

async function expectNoCoreWording(page, where, rootSelector = 'body') {
  expect(await coreWording(page, { rootSelector }), `core wording on ${where}`).toEqual([]);
}

/** Each view of the studio and each step of Learn, walked in the page's language. */
async function walkStudio(page, lng) {
  for (const view of ['studio', 'lowdim', 'style']) {
    await page.locator(`.view-tabs [data-view="${view}"]`).click();
    if (view !== 'studio') {
      await expect(page.locator(`#${view}-view`)).not.toHaveAttribute('data-state', 'computing', { timeout: 90_000 });
    }
    await expectNoCoreWording(page, `the ${view} view (${lng})`);
  }
  await page.locator('.view-tabs [data-view="studio"]').click();
  await page.locator('#learn-button').click();
  const panel = page.locator('.learn-panel');
  await expect(panel).toBeVisible();
  for (let step = 1; step <= 5; step++) {
    await page.waitForTimeout(300);  // the step's view settles (the eigen view computes)
    await expectNoCoreWording(page, `Learn step ${step} (${lng})`);
    if (step < 5) await panel.locator('.learn-next').click();
  }
  await panel.locator('.learn-close').click();
}

/** The studio with its demo, given the time a busy machine needs. */
async function openStudio(page) {
  await page.goto('/');
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 90_000 });
}

test('the studio with the demo shows no core wording in any view or Learn step, in English and Japanese', async ({ page }) => {
  test.setTimeout(240_000);
  await openStudio(page);
  await expect(page.locator('.keypose-thumb').first()).toBeVisible({ timeout: 30_000 });
  for (const lng of LANGUAGES) {
    await setLanguage(page, lng);
    await walkStudio(page, lng);
  }
});

test('music too short for a beat and a short take without music are refused in a plain sentence, the core\'s text behind "details"', async ({ page }) => {
  const amc = requireData(test, 'cmu-amc/05_03.amc');
  const asf = requireData(test, 'cmu-amc/05.asf');
  await openStudio(page);
  await dropFiles(page, [{ name: 'short.wav', bytes: clickTrackWav({ seconds: 1.5, bpm: 120 }) }]);
  const error = page.locator('#status .message.error').filter({ hasText: 'short.wav' });
  await expect(error).toHaveCount(1, { timeout: 30_000 });
  // The sentence says what a person can act on, the values as people write them ("1.5 s", "50 BPM").
  await expect(error).toContainText(/too short to find a beat: 1\.5 s.*\(50 BPM\) needs 2\.4 s/);
  const details = error.locator('details.message-detail');
  await expect(details.locator('summary')).toHaveText('details');
  await expect(details).toContainText('estimate_tempo');  // kept for whoever needs it, closed
  await expectNoCoreWording(page, 'the studio with a refused music file (en)');
  await dropFiles(page, [{ name: '05.asf', bytes: fs.readFileSync(asf) }, { name: '05_03.amc', bytes: fs.readFileSync(amc) }]);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.takes.some((t) => t.fileName === '05_03.amc')), { timeout: 60_000 }).toBe(true);
  for (const lng of LANGUAGES) {
    await setLanguage(page, lng);
    await expectNoCoreWording(page, `the studio with a short take and refused music (${lng})`);
  }
  await setLanguage(page, 'ja');
  await expect(error.locator('details.message-detail summary')).toHaveText('詳細');
  await expect(error).toContainText('録音が短すぎて');
  await details.locator('summary').click();
  await expect(details.locator('span')).toBeVisible();  // opened on request, it shows the core's own text
});

test('a dance whose keyposes do not repeat is shown by its excerpt, said plainly in every view and Learn step, in English and Japanese', async ({ page }) => {
  test.setTimeout(360_000);
  const files = danceWithMelodyFiles(test, 'DANCE_C_2');
  await openStudio(page);
  await page.locator('#file-input').setInputFiles(files);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.selectedKeyposes?.keyposes.length ?? -1), { timeout: 90_000 }).toBeGreaterThan(10);
  await page.locator('.view-tabs [data-view="lowdim"]').click();
  await expect(page.locator('#lowdim-view')).toHaveAttribute('data-state', 'ready', { timeout: 60_000 });
  await expect(page.locator('#lowdim-view')).toHaveAttribute('data-cycle', 'excerpt');
  await expect(page.locator('#lowdim-view .lowdim-status')).toContainText('does not repeat');
  for (const lng of LANGUAGES) {
    await setLanguage(page, lng);
    await walkStudio(page, lng);
  }
});

test('the exhibit shows no core wording, in English and Japanese', async ({ page }) => {
  test.setTimeout(180_000);
  for (const lng of LANGUAGES) {
    await page.addInitScript((code) => localStorage.setItem('keypose.language', code), lng);
    await page.goto('/?exhibit=1&idle=600');
    await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
    await expect(page.locator('.keypose-thumb').first()).toBeVisible({ timeout: 30_000 });
    await expectNoCoreWording(page, `the exhibit (${lng})`);
    await page.locator('.exhibit-natural').click();
    await expect(page.locator('.exhibit-study')).toHaveAttribute('data-state', /asking|error/, { timeout: 60_000 });
    await expectNoCoreWording(page, `the exhibit's mini study (${lng})`);
    await page.locator('.exhibit-study-close').click();
  }
});

test('a study session shows no core wording and logs no console error (no NaN-radius geometry, no missing favicon), in English and Japanese', async ({ browser, baseURL }) => {
  test.setTimeout(180_000);
  for (const locale of ['en-GB', 'ja-JP']) {
    const context = await browser.newContext({ locale, baseURL });
    const page = await context.newPage();
    const consoleErrors = [];
    page.on('console', (m) => { if (m.type() === 'error' || /Computed radius is NaN/.test(m.text())) consoleErrors.push(m.text()); });
    page.on('pageerror', (e) => consoleErrors.push(`page error: ${e.message}`));
    const failed = [];
    page.on('response', (r) => { if (r.status() >= 400) failed.push(`${r.status()} ${r.url()}`); });
    const study = { schemaVersion: 1, id: `e2e-wording-${locale}`, stimuli: { performers: [0] }, attentionCheck: false };
    await page.goto(`/study.html#study=${Buffer.from(JSON.stringify(study)).toString('base64url')}`);
    await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
    await expectNoCoreWording(page, `the study's welcome (${locale})`);
    await page.locator('#start-button').click();
    // The welcome's Start is a primary button too: take the study's own pages' buttons, each once its page is up.
    const primary = page.locator('#jspsych-content button.study-primary');
    await expect(primary).toBeVisible();
    const consent = await primary.textContent();
    await primary.click();  // consent
    await expect(primary).not.toHaveText(consent ?? '');
    await primary.click();  // instructions
    for (let i = 0; i < 2; i++) {  // the practice, the one test
      await expect(page.locator('.ab-trial')).toBeVisible();
      await page.waitForTimeout(1500);  // the motions play for a while
      await expectNoCoreWording(page, `trial ${i} (${locale})`);
      await page.locator('.ab-choice-left').click();
      if (i === 0) await page.locator('button.study-primary:visible').click();
    }
    await page.locator('.choice-question input[type="checkbox"]').first().check();
    await page.locator('.choice-question button').click();
    await expect(page.locator('#finished-title')).toBeVisible();
    await expectNoCoreWording(page, `the end page (${locale})`);
    expect(consoleErrors, `console errors (${locale})`).toEqual([]);
    expect(failed, `failed requests (${locale})`).toEqual([]);
    await context.close();
  }
});
