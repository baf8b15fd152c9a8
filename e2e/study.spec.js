// The perception study as participants meet it: a whole run with the mouse (arriving from Prolific, sent back
// to the completion URL) and with the keyboard (reloading half-way), the export with every trial and column,
// the kiosk's idle reset, the owner's results; all under the page's CSP with no request leaving the origin.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { readCsvRows } from '../tests/web/support/read-csv.mjs';
import { studyShot } from './support/study-shots.js';

const screenshotDir = path.join(path.dirname(new URL(import.meta.url).pathname), 'screenshots');

const COLUMNS = ['study_id', 'participant_id', 'session_id', 'platform', 'platform_study_id', 'condition', 'seed', 'participant_seed',
  'trial_type', 'trial_index', 'trial_number', 'time_elapsed', 'rt', 'trial_kind', 'is_practice', 'is_attention_check', 'sequence_id',
  'stimulus_take', 'stimulus_take_index', 'approach', 'repetition', 'left_method', 'right_method', 'left_dimensions', 'right_dimensions',
  'keypose_side', 'response_side', 'response_source', 'chosen_method', 'chose_keypose', 'attention_passed', 'plays_watched', 'replays',
  'looked_at', 'kiosk', 'app_version', 'user_agent', 'saved_at'];

const studyLink = (study, query = '') => `/study.html${query}#study=${Buffer.from(JSON.stringify({ schemaVersion: 1, ...study })).toString('base64url')}`;

/** Collects requests leaving the origin, page errors and CSP refusals. */
function watch(page, baseURL) {
  const problems = [];
  const origin = new URL(baseURL).origin;
  page.on('request', (r) => {
    const url = new URL(r.url());
    if (['http:', 'https:'].includes(url.protocol) && url.origin !== origin) problems.push(`request to ${r.url()}`);
  });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    if (/Content Security Policy|Refused to/.test(m.text())) problems.push(`CSP: ${m.text()}`);
  });
  return problems;
}

// The exported file as header and rows of objects.
function readCsv(text) {
  const rows = readCsvRows(text);
  const [header, ...body] = rows;
  return { header, rows: body.map((r) => Object.fromEntries(header.map((h, i) => [h, r[i]]))) };
}

async function exportFrom(page, button) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: button, exact: true }).click()]);
  return fs.readFileSync(await download.path(), 'utf8');
}

const trial = (page) => page.locator('.ab-trial');

async function answerTrialsWithMouse(page, count) {
  for (let i = 0; i < count; i++) {
    await expect(trial(page)).toBeVisible();
    await page.locator(i % 2 ? '.ab-choice-right' : '.ab-choice-left').click();
    if (i === 0) await page.getByRole('button', { name: 'Continue' }).click();  // after the practice
  }
}

test('a Prolific participant runs the whole study with the mouse, is sent to the completion URL, and every trial is exported', async ({ page, baseURL }) => {
  const problems = watch(page, baseURL);
  await page.route('**/prolific-complete**', (route) => route.fulfill({ contentType: 'text/plain', body: 'completed' }));
  const posted = [];
  await page.route('**/collect', (route) => {
    posted.push({ type: route.request().headers()['content-type'], body: route.request().postData() });
    return route.fulfill({ status: 204 });
  });
  const study = { id: 'e2e-mouse', stimuli: { performers: [0, 1, 2] }, seed: 11, completionUrl: `${baseURL}/prolific-complete?cc=ABC123`, postEndpoint: `${baseURL}/collect` };
  await page.goto(studyLink(study, '?PROLIFIC_PID=pid-42&STUDY_ID=st-7&SESSION_ID=se-9'));
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect(page.locator('#owner-button')).toBeHidden();
  await page.screenshot({ path: studyShot('study-welcome.png') });
  await page.locator('#start-button').click();
  await expect(page.getByRole('button', { name: 'I agree — continue' })).toBeVisible();
  await page.screenshot({ path: path.join(screenshotDir, 'study-consent.png') });
  await page.getByRole('button', { name: 'I agree — continue' }).click();
  await page.screenshot({ path: path.join(screenshotDir, 'study-instructions.png') });
  await page.getByRole('button', { name: 'Start' }).click();

  // practice + 3 sequences + the attention check
  await expect(trial(page)).toBeVisible();
  await expect(page.locator('.ab-trial canvas')).toBeVisible();
  await page.locator('.ab-replay').click();
  await page.waitForTimeout(600);
  await page.screenshot({ path: studyShot('study-trial.png') });
  await answerTrialsWithMouse(page, 5);
  await page.getByText('Hands and arms').click();
  await page.screenshot({ path: path.join(screenshotDir, 'study-question.png') });
  await page.getByRole('button', { name: 'Continue' }).click();
  await page.waitForURL('**/prolific-complete?cc=ABC123');
  // Posted (to the owner's endpoint on this origin) as each answer was stored, and before the redirect: every
  // trial of the session, one a line, each with its row_id.
  expect(posted.every((p) => p.type === 'application/x-ndjson')).toBe(true);
  const postedRows = [...new Map(posted.flatMap((p) => p.body.trim().split('\n').map((l) => JSON.parse(l))).map((r) => [r.row_id, r])).values()];
  expect(postedRows.filter((r) => r.trial_type === 'ab-motion')).toHaveLength(5);
  expect(postedRows.every((r) => r.participant_id === 'pid-42' && !('row_key' in r) && r.row_id.startsWith('e2e-mouse/pid-42/se-9/'))).toBe(true);

  // The owner opens the same study on this browser and exports.
  await page.goto(studyLink(study, '?owner=1'));
  await page.getByRole('button', { name: 'Data' }).click();
  const { header, rows } = readCsv(await exportFrom(page, 'Export CSV'));
  expect(header.slice(0, COLUMNS.length)).toEqual(COLUMNS);
  const ab = rows.filter((r) => r.trial_type === 'ab-motion');
  expect(ab).toHaveLength(5);
  for (const r of rows) {
    expect(r).toMatchObject({ study_id: 'e2e-mouse', participant_id: 'pid-42', platform: 'prolific', platform_study_id: 'st-7', session_id: 'se-9', seed: '11' });
    expect(r.user_agent).toContain('Chrome');
    expect(r.app_version).toMatch(/^\d+\.\d+\.\d+/);
  }
  for (const r of ab) {
    expect(['mouse']).toContain(r.response_source);
    expect(Number(r.rt)).toBeGreaterThan(0);
    expect(Number(r.time_elapsed)).toBeGreaterThan(Number(r.rt));
    expect(r.trial_index).toMatch(/^\d+$/);
    expect(r.chosen_method).toBe(r.response_side === 'left' ? r.left_method : r.right_method);
    expect(['A', 'B']).toContain(r.condition);
  }
  expect(ab.map((r) => r.trial_kind).sort()).toEqual(['attention', 'practice', 'test', 'test', 'test']);
  const tests = ab.filter((r) => r.trial_kind === 'test');
  expect(new Set(tests.map((r) => r.stimulus_take_index))).toEqual(new Set(['0', '1', '2']));
  for (const r of tests) {
    expect([r.left_method, r.right_method].sort()).toEqual(['keypose', 'uniform']);
    expect(r.left_dimensions).toBe('3');
    expect(r.chose_keypose).toBe(String(r.chosen_method === 'keypose'));
  }
  expect(rows.find((r) => r.trial_kind === 'question').looked_at).toBe('Hands and arms');
  const jsonl = (await exportFrom(page, 'Export JSON Lines')).trim().split('\n').map((l) => JSON.parse(l));
  expect(jsonl).toHaveLength(rows.length);
  expect(jsonl.filter((r) => r.trial_type === 'ab-motion').every((r) => typeof r.rt === 'number')).toBe(true);

  await page.getByRole('button', { name: 'Results' }).click();
  await expect(page.locator('.results-table tr[data-sequence="total"]').first()).toContainText('/ 3');
  // Pooled per condition (approach 1, 3 dims: all three performers), plotted, and exported.
  await expect(page.locator('.results-table tr[data-condition="1/3"]')).toContainText('/ 3');
  await expect(page.locator('.condition-plot rect.plot-bar')).toHaveCount(1);
  await expect(page.locator('.owner-study')).toContainText('Demo performers');
  const conditions = readCsv(await exportFrom(page, 'Export results per condition (CSV)'));
  expect(conditions.header).toEqual(['condition', 'approach', 'dimensions', 'chose_keypose', 'n', 'percent', 'p_value_two_sided', 'median_rt_ms', 'mean_rt_ms', 'design']);
  expect(conditions.rows.map((r) => [r.condition, r.n])).toEqual([['1/3', '3'], ['total', '3']]);
  expect(Number(conditions.rows[0].p_value_two_sided)).toBeGreaterThan(0);
  await page.screenshot({ path: studyShot('study-results.png'), fullPage: true });
  await page.getByRole('button', { name: 'Design' }).click();
  await page.screenshot({ path: path.join(screenshotDir, 'study-designer.png'), fullPage: true });
  expect(problems).toEqual([]);
});

test('an anonymous participant answers with the keyboard, survives a worker crash and a reload half-way, and finishes without losing or repeating a trial', async ({ page, baseURL }) => {
  const problems = watch(page, baseURL);
  const study = { id: 'e2e-keys', stimuli: { performers: [0, 1, 2] }, repetitions: 2, askWhatLookedAt: false, seed: 5 };
  await page.goto(studyLink(study));
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect(page.locator('#start-button')).toBeFocused();
  await page.keyboard.press('Enter');
  await page.getByRole('button', { name: 'I agree — continue' }).focus();
  await page.keyboard.press('Enter');
  await page.getByRole('button', { name: 'Start' }).focus();
  await page.keyboard.press('Enter');
  const keys = ['f', 'j', 'ArrowLeft', 'ArrowRight'];
  const answer = async (i) => {
    await expect(trial(page)).toBeVisible();
    await page.keyboard.press(keys[i % keys.length]);
  };
  await answer(0);  // the practice
  await page.getByRole('button', { name: 'Continue' }).focus();
  await page.keyboard.press('Enter');
  await answer(1);
  // The analysis worker crashes mid-study: the participant goes on (the stimuli are on the page) and nothing
  // already answered is lost.
  await page.evaluate(() => window.keyposeStudy.analysis.restartWorker('the analysis worker stopped: test crash'));
  await answer(2);
  const before = await page.evaluate(() => window.keyposeStudy.session.completed.slice());
  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  // Straight back into the trials: no welcome, consent or instructions again.
  await expect(trial(page)).toBeVisible();
  expect(await page.evaluate(() => window.keyposeStudy.session.completed)).toEqual(before);
  // 3 sequences × 2 repetitions + the attention check = 7 after the practice; 2 answered.
  for (let i = 0; i < 5; i++) await answer(i);
  await expect(page.locator('#finished-title')).toHaveText('Thank you!');

  await page.goto(studyLink(study, '?owner=1'));
  await page.getByRole('button', { name: 'Data' }).click();
  const { rows } = readCsv(await exportFrom(page, 'Export CSV'));
  const ab = rows.filter((r) => r.trial_type === 'ab-motion');
  expect(ab).toHaveLength(8);
  expect(new Set(ab.map((r) => r.trial_number)).size).toBe(8);
  expect(new Set(rows.map((r) => r.participant_id)).size).toBe(1);
  expect(rows[0].participant_id).toMatch(/^anon-/);
  expect(ab.every((r) => r.response_source === 'keyboard')).toBe(true);
  expect(ab.map((r) => r.response_side)).toEqual(['left', 'right', 'left', 'left', 'right', 'left', 'right', 'left']);
  // Sides balanced within each sequence (2 repetitions: once each side).
  const tests = ab.filter((r) => r.trial_kind === 'test');
  for (const id of new Set(tests.map((r) => r.sequence_id))) {
    expect(tests.filter((r) => r.sequence_id === id).map((r) => r.keypose_side).sort()).toEqual(['left', 'right']);
  }
  expect(problems).toEqual([]);
});

test('in kiosk mode an idle visitor is reset to the welcome screen, the next visitor is a new participant, and the owner needs the PIN', async ({ page, baseURL }) => {
  const problems = watch(page, baseURL);
  const study = { id: 'e2e-kiosk', stimuli: { performers: [0, 1] }, kiosk: { enabled: true, idleSeconds: 10, pin: '2468' } };
  await page.setViewportSize({ width: 1080, height: 1350 });
  await page.goto(studyLink(study));
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect(page.locator('body')).toHaveClass(/kiosk/);
  await page.locator('#start-button').tap().catch(() => page.locator('#start-button').click());
  await page.getByRole('button', { name: 'I agree — continue' }).click();
  await page.getByRole('button', { name: 'Start' }).click();
  await expect(trial(page)).toBeVisible();
  await page.waitForTimeout(500);
  await page.screenshot({ path: path.join(screenshotDir, 'study-kiosk-trial.png') });
  await page.locator('.ab-choice-left').click();
  const first = await page.evaluate(() => window.keyposeStudy.session.participant_id);
  expect(first).toMatch(/^visitor-/);

  // Nobody touches the screen: back to the welcome screen, the session kept as abandoned.
  await expect(page.locator('#start-button')).toBeEnabled({ timeout: 25_000 });
  await expect(trial(page)).toBeHidden();
  const sessions = await page.evaluate(() => window.keyposeStudy.store.sessions('e2e-kiosk'));
  expect(sessions).toHaveLength(1);
  expect(sessions[0]).toMatchObject({ participant_id: first, status: 'abandoned' });
  expect(sessions[0].completed).toContain('consent');

  await page.locator('#start-button').click();
  await expect(page.getByRole('button', { name: 'I agree — continue' })).toBeVisible();
  expect(await page.evaluate(() => window.keyposeStudy.session.participant_id)).not.toBe(first);

  // The owner's way in: reload to the welcome screen, the owner button, the PIN.
  await page.evaluate(async () => {
    const { store, session } = window.keyposeStudy;
    session.status = 'abandoned';
    await store.saveSession(session);
  });
  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await page.locator('#owner-button').click();
  for (const k of '1111') await page.locator(`.pin-key[data-key="${k}"]`).click();
  await expect(page.locator('.pin-message')).toHaveText('Wrong PIN');
  for (const k of '2468') await page.locator(`.pin-key[data-key="${k}"]`).click();
  await expect(page.locator('#owner')).toBeVisible();
  await page.getByRole('button', { name: 'Data' }).click();
  await expect(page.locator('.owner-data')).toContainText('from 2 sessions');
  expect(problems).toEqual([]);
});

test('a participant who does not consent sees a kind end page and nothing more is recorded', async ({ page, baseURL }) => {
  const problems = watch(page, baseURL);
  await page.goto(studyLink({ id: 'e2e-decline', stimuli: { performers: [0] } }));
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await page.locator('#start-button').click();
  await page.getByRole('button', { name: 'I do not agree' }).click();
  await expect(page.locator('#finished-title')).toHaveText('No problem');
  await expect(trial(page)).toHaveCount(0);
  const sessions = await page.evaluate(() => window.keyposeStudy.store.sessions('e2e-decline'));
  expect(sessions.map((s) => s.status)).toEqual(['declined']);
  const rows = await page.evaluate(() => window.keyposeStudy.store.trials('e2e-decline'));
  expect(rows.map((r) => [r.trial_kind, r.consented])).toEqual([['consent', false]]);
  expect(problems).toEqual([]);
});

test('touch answers are recorded as touch', async ({ browser, baseURL }) => {
  const context = await browser.newContext({ hasTouch: true, isMobile: true, viewport: { width: 800, height: 1100 }, baseURL });
  const page = await context.newPage();
  const problems = watch(page, baseURL);
  await page.goto(studyLink({ id: 'e2e-touch', stimuli: { performers: [0] }, practice: false, attentionCheck: false, askWhatLookedAt: false }));
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await page.locator('#start-button').tap();
  await page.getByRole('button', { name: 'I agree — continue' }).tap();
  await page.getByRole('button', { name: 'Start' }).tap();
  await page.locator('.ab-choice-right').tap();
  await expect(page.locator('#finished-title')).toHaveText('Thank you!');
  const rows = await page.evaluate(() => window.keyposeStudy.store.trials('e2e-touch'));
  expect(rows.filter((r) => r.trial_type === 'ab-motion').map((r) => [r.response_side, r.response_source])).toEqual([['right', 'touch']]);
  expect(problems).toEqual([]);
  await context.close();
});

test('the owner designs a study, saves it as a file, loads it back, and a wrong file is told field by field', async ({ page }, testInfo) => {
  await page.goto('/study.html?owner=1');
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await page.getByRole('button', { name: 'Design' }).click();
  await page.locator('input[name="id"]').fill('designed-study');
  await page.locator('input[name="dimensions"]').fill('1, 3');
  await page.locator('input[name="performer"][value="7"]').uncheck();
  await page.locator('input[name="seed"]').fill('99');
  await page.locator('input[name="repetitions"]').fill('0');
  await expect(page.locator('.designer-errors')).toHaveText('repetitions must be a whole number from 1 to 10, got 0');
  await expect(page.getByRole('button', { name: 'Save study file' })).toBeDisabled();
  await page.locator('input[name="repetitions"]').fill('2');
  await expect(page.locator('.designer-errors')).toHaveText('');
  const saved = JSON.parse(await exportFrom(page, 'Save study file'));
  expect(saved).toMatchObject({ schemaVersion: 1, id: 'designed-study', dimensions: [1, 3], seed: 99, repetitions: 2, stimuli: { performers: [0, 1, 2, 3, 4, 5, 6] } });
  expect(await page.locator('input[name="link"]').inputValue()).toMatch(/study\.html#study=[A-Za-z0-9_-]+$/);

  const wrong = testInfo.outputPath('wrong.study.json');
  fs.writeFileSync(wrong, JSON.stringify({ schemaVersion: 1, id: 'w', approach: 5, kiosk: { idleSeconds: 2 } }));
  await page.locator('input[name="study-file"]').setInputFiles(wrong);
  await expect(page.locator('.designer-errors')).toContainText('wrong.study.json:');
  await expect(page.locator('.designer-errors')).toContainText('approach must be one of 1, 2, got 5');
  await expect(page.locator('.designer-errors')).toContainText('kiosk.idleSeconds must be a whole number from 10 to 3600, got 2');

  const good = testInfo.outputPath('good.study.json');
  fs.writeFileSync(good, JSON.stringify(saved));
  await page.locator('input[name="study-file"]').setInputFiles(good);
  await expect(page.locator('input[name="id"]')).toHaveValue('designed-study');
  await expect(page.locator('input[name="dimensions"]')).toHaveValue('1, 3');
  await page.getByRole('button', { name: 'Use this study on this device' }).click();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect(page.locator('#start-button')).toBeEnabled();
  expect(await page.evaluate(() => [window.keyposeStudy.config.id, window.keyposeStudy.config.dimensions])).toEqual(['designed-study', [1, 3]]);
  await page.evaluate(() => localStorage.clear());
});

test('a broken study link says which field is wrong', async ({ page }) => {
  await page.goto(studyLink({ id: 'bad', dimensions: [0], approach: 3 }));
  await expect(page.locator('#study-error')).toContainText('dimensions[0] must be a whole number from 1 to 20, got 0');
  await expect(page.locator('#study-error')).toContainText('approach must be one of 1, 2, got 3');
});

test('a kiosk keeps working offline once it has loaded (the service worker caches the built app)', async ({ page, context, baseURL }) => {
  const study = { id: 'e2e-offline', stimuli: { performers: [0] }, kiosk: { enabled: true, idleSeconds: 60, pin: '1357' } };
  await page.goto(studyLink(study));
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect.poll(() => page.evaluate(async () => Boolean((await navigator.serviceWorker.ready).active)), { timeout: 30_000 }).toBe(true);
  const cached = await page.evaluate(async () => {
    const names = await caches.keys();
    const cache = await caches.open(names.find((n) => n.startsWith('keypose-study-')));
    return (await cache.keys()).map((r) => new URL(r.url).pathname);
  });
  expect(cached).toContain('/study.html');
  expect(cached.some((p) => /\/assets\/keypose_core-.*\.wasm$/.test(p))).toBe(true);
  expect(cached.some((p) => /\/assets\/core-worker-.*\.js$/.test(p))).toBe(true);

  await context.setOffline(true);
  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await page.locator('#start-button').click();
  await page.getByRole('button', { name: 'I agree — continue' }).click();
  await page.getByRole('button', { name: 'Start' }).click();
  await expect(trial(page)).toBeVisible();
  await context.setOffline(false);
  expect(new URL(page.url()).origin).toBe(new URL(baseURL).origin);
});
