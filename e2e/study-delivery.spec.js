// "Saved" only when it is: the study's answers go to a real local server (started here, 127.0.0.1 only) that
// answers HTTP 500 and then nothing at all for the first half of the study, then recovers. The participant never
// reads "Your answers are saved" and is never sent to the completion URL before the server has acknowledged every
// row, and the server ends with every row exactly once — through a failing network, a reload and a worker crash.
import { expect, test } from '@playwright/test';
import path from 'node:path';
import { contentSecurityPolicy } from '../web/src/study/study-csp.js';
import { startStudyServer } from './support/study-server.js';
import { studyShot } from './support/study-shots.js';

const dist = path.join(path.dirname(new URL(import.meta.url).pathname), '..', 'dist');
const PORT = 8151;
let server;

test.beforeEach(async () => {
  server = await startStudyServer({ root: dist, port: PORT, headers: { 'Content-Security-Policy': contentSecurityPolicy() } });
});
test.afterEach(async () => server.close());

const link = (study, query) => `${server.origin}/study.html${query}#study=${Buffer.from(JSON.stringify({ schemaVersion: 1, ...study })).toString('base64url')}`;

/** Remembers, in the page, when "saved" was first shown (a MutationObserver set up before any script). */
async function recordSavedMoment(page) {
  await page.addInitScript(() => {
    new MutationObserver(() => {
      const text = document.getElementById('finished-text')?.textContent ?? '';
      if (!window.savedShownAt && /Your answers are saved/.test(text)) window.savedShownAt = Date.now();
    }).observe(document, { subtree: true, childList: true, characterData: true });
  });
}

function watch(page) {
  const problems = [];
  page.on('request', (r) => {
    const url = new URL(r.url());
    if (['http:', 'https:'].includes(url.protocol) && url.origin !== server.origin) problems.push(`request to ${r.url()}`);
  });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    if (/Content Security Policy|Refused to/.test(m.text())) problems.push(`CSP: ${m.text()}`);
  });
  return problems;
}

const trial = (page) => page.locator('.ab-trial');
async function answer(page, i) {
  await expect(trial(page)).toBeVisible();
  await page.keyboard.press(i % 2 ? 'j' : 'f');
}
async function begin(page) {
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await page.locator('#start-button').click();
  await page.getByRole('button', { name: 'I agree — continue' }).click();
  await page.getByRole('button', { name: 'Start' }).click();
}
const storedRowIds = (page, studyId) => page.evaluate(async (id) => (await window.keyposeStudy.store.trials(id)).map((r) => r.row_id).sort(), studyId);

// Waiting, with the server still down, shows the truth and sends no one anywhere.
async function expectNotSavedWhileDown(page, completionPath) {
  await expect(page.locator('body')).toHaveAttribute('data-delivery', 'retrying', { timeout: 30_000 });
  await expect(page.locator('#finished-title')).toHaveText('Your answers are not saved yet');
  await expect(page.locator('#finished-text')).toContainText('sent again automatically');
  await expect(page.getByRole('button', { name: 'Download my answers' })).toBeVisible();
  await page.screenshot({ path: studyShot('study-not-saved-yet.png') });
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download my answers' }).click()]);
  expect(download.suggestedFilename()).toMatch(/answers\.csv$/);
  await page.waitForTimeout(1500);
  expect(new URL(page.url()).pathname).not.toBe(completionPath);
  expect(await page.evaluate(() => window.savedShownAt ?? null)).toBeNull();
}

test('with the endpoint failing (500, then no answer) for the first half, the participant is told "saved" and redirected only after every row is acknowledged, each kept once', async ({ page }) => {
  test.setTimeout(150_000);
  const problems = watch(page);
  await recordSavedMoment(page);
  server.setMode(500);
  const study = { id: 'e2e-delivery', stimuli: { performers: [0, 1, 2] }, seed: 3, askWhatLookedAt: false,
    collection: { target: 'post', endpoint: `${server.origin}/collect` }, completionUrl: `${server.origin}/complete?cc=DONE1` };
  await page.goto(link(study, '?PROLIFIC_PID=pid-del&STUDY_ID=st&SESSION_ID=se-del'));
  await begin(page);
  await answer(page, 0);  // the practice
  await page.getByRole('button', { name: 'Continue' }).click();
  await answer(page, 1);
  server.setMode('hang');  // half-way: the server now takes requests and never answers
  for (let i = 2; i < 5; i++) await answer(page, i);
  await expectNotSavedWhileDown(page, '/complete');
  expect(server.state.rows.size).toBe(0);
  expect(server.state.requests[500]).toBeGreaterThan(0);
  expect(server.state.requests.hang).toBeGreaterThan(0);

  const rowIds = await storedRowIds(page, 'e2e-delivery');
  server.setMode('ok');
  await page.waitForURL('**/complete?cc=DONE1', { timeout: 40_000 });
  const redirectedAt = server.state.completions[0].at;
  expect([...server.state.rows.keys()].sort()).toEqual(rowIds);
  expect(rowIds).toHaveLength(8);  // consent, instructions, practice, after-practice, 3 tests, the attention check
  expect(redirectedAt).toBeGreaterThanOrEqual(server.state.lastNewRowAt);
  expect(problems).toEqual([]);
});

test('a reload mid-study while the endpoint fails loses and repeats nothing: after recovery the server has every row once', async ({ page }) => {
  test.setTimeout(150_000);
  const problems = watch(page);
  await recordSavedMoment(page);
  server.setMode(500);
  const study = { id: 'e2e-delivery-reload', stimuli: { performers: [0, 1] }, seed: 4, askWhatLookedAt: false, collection: { target: 'post', endpoint: `${server.origin}/collect` } };
  await page.goto(link(study, ''));
  await begin(page);
  await answer(page, 0);
  await page.getByRole('button', { name: 'Continue' }).click();
  await answer(page, 1);
  server.setMode('hang');
  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await answer(page, 2);
  await answer(page, 3);
  await expectNotSavedWhileDown(page, null);
  const rowIds = await storedRowIds(page, 'e2e-delivery-reload');
  server.setMode('ok');
  await expect(page.locator('body')).toHaveAttribute('data-delivery', 'saved', { timeout: 40_000 });
  await expect(page.locator('#finished-text')).toHaveText('Your answers are saved.');
  expect(await page.evaluate(() => window.savedShownAt)).toBeGreaterThanOrEqual(server.state.lastNewRowAt);
  expect([...server.state.rows.keys()].sort()).toEqual(rowIds);
  expect(rowIds).toHaveLength(7);  // consent, instructions, practice, after-practice, 2 tests, the attention check
  expect(new Set(rowIds).size).toBe(rowIds.length);
  expect(problems).toEqual([]);
});

test('a worker crash mid-study while the endpoint fails loses nothing: the answers given before and after it all reach the server once', async ({ page }) => {
  test.setTimeout(150_000);
  const problems = watch(page);
  await recordSavedMoment(page);
  server.setMode(500);
  const study = { id: 'e2e-delivery-crash', stimuli: { performers: [0, 1] }, seed: 5, askWhatLookedAt: false, collection: { target: 'post', endpoint: `${server.origin}/collect` } };
  await page.goto(link(study, ''));
  await begin(page);
  await answer(page, 0);
  await page.getByRole('button', { name: 'Continue' }).click();
  await answer(page, 1);
  await page.evaluate(() => window.keyposeStudy.analysis.restartWorker('the analysis worker stopped: test crash'));
  server.setMode('hang');
  await answer(page, 2);
  await answer(page, 3);
  await expectNotSavedWhileDown(page, null);
  server.setMode('ok');
  await page.getByRole('button', { name: 'Try again now' }).click();
  await expect(page.locator('body')).toHaveAttribute('data-delivery', 'saved', { timeout: 40_000 });
  const rowIds = await storedRowIds(page, 'e2e-delivery-crash');
  expect(rowIds).toHaveLength(7);
  expect([...server.state.rows.keys()].sort()).toEqual(rowIds);
  expect(await page.evaluate(() => window.savedShownAt)).toBeGreaterThanOrEqual(server.state.lastNewRowAt);
  expect(problems).toEqual([]);
});
