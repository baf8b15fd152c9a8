// A study is a folder: the owner opens a real take with its music (dance-with-melody, not the demo) in the
// designer, downloads the study folder, and it is served as it is by a plain static server (started here,
// 127.0.0.1 only, no CSP header: the folder's study.html carries its own). Participants run it with keys and
// with touch; the rows that reach the server name the take, its file and the conditions shown.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { requireData } from './support/fixtures.js';
import { studyShot } from './support/study-shots.js';
import { startStudyServer } from './support/study-server.js';
import { unpackDownload, watchStudyPage } from './support/study-pages.js';

const PORT = 8152;
const TAKE = 'dance-with-melody/DANCE_W_14';

test('a study folder made from a real waltz with its music is served by a static host, run with keys and with touch, and every row names the take and the conditions shown', async ({ page, browser }, testInfo) => {
  test.setTimeout(240_000);
  const takeDir = requireData(test, TAKE);
  await page.goto('/study.html?owner=1');
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await page.getByRole('button', { name: 'Design' }).click();
  await page.locator('input[name="take-files"]').setInputFiles(['skeletons.json', 'audio.mp3', 'config.json'].map((f) => path.join(takeDir, f)));
  await expect(page.locator('.designer-take')).toHaveCount(1, { timeout: 150_000 });
  await expect(page.locator('.designer-take')).toContainText('skeletons.json + audio.mp3');
  await page.locator('input[name="take-name-0"]').fill('DANCE_W_14');
  await page.locator('input[name="take-name-0"]').press('Tab');
  await expect(page.locator('input[name="performer"]')).toHaveCount(1);
  await expect(page.locator('.designer-performers')).toContainText('DANCE_W_14');
  await page.locator('input[name="id"]').fill('waltz-folder');
  await page.locator('input[name="askWhatLookedAt"]').uncheck();
  await page.locator('input[name="watchBeforeAnswer"]').check();
  // A completion URL with nowhere for the answers to go is warned about.
  await page.locator('input[name="completionUrl"]').fill(`http://127.0.0.1:${PORT}/complete?cc=WALTZ`);
  await expect(page.locator('.designer-warnings')).toContainText('a completion URL is set but the answers go nowhere');
  await page.locator('select[name="target"]').selectOption('post');
  await page.locator('input[name="endpoint"]').fill(`http://127.0.0.1:${PORT}/collect`);
  await expect(page.locator('.designer-errors')).toHaveText('');
  await expect(page.locator('.designer-warnings')).not.toContainText('go nowhere');
  await expect(page.locator('.designer-warnings')).toContainText(`allows sending to http://127.0.0.1:${PORT} only`);
  // This page (connect-src 'self') could not send there, and take files need their folder: no link, no "use here".
  await expect(page.getByRole('button', { name: 'Use this study on this device' })).toBeDisabled();
  // The core's lowDim on this one take (the core's excerpt rule: its cycle, else its first five keyposes), as participants' browsers
  // will run it: more dimensions than its eigen prototypes have are refused.
  await page.locator('input[name="dimensions"]').fill('20');
  await page.getByRole('button', { name: 'Download study folder (.zip)' }).click();
  await expect(page.locator('.designer-notes')).toContainText(/The study folder was not made: dimensions asks for 20, but the eigen prototypes of these takes have only \d+/);
  await page.locator('input[name="dimensions"]').fill('2');
  await page.screenshot({ path: studyShot('study-designer-takes.png'), fullPage: true });

  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Download study folder (.zip)' }).click()]);
  expect(download.suggestedFilename()).toBe('waltz-folder-study-folder.zip');
  const folder = testInfo.outputPath('waltz-folder');
  const names = await unpackDownload(download, folder);
  expect(names).toEqual(expect.arrayContaining(['study.html', 'study.json', 'stimuli.bin', 'index.html', 'study-sw.js', 'takes/1-DANCE_W_14/skeletons.json', 'takes/1-DANCE_W_14/audio.mp3']));
  expect(names.some((n) => /^assets\/keypose_core-.*\.wasm$/.test(n))).toBe(true);
  const study = JSON.parse(fs.readFileSync(path.join(folder, 'study.json'), 'utf8'));
  expect(study.stimuli).toMatchObject({ source: 'file', takes: [{ file: 'takes/1-DANCE_W_14/skeletons.json', name: 'DANCE_W_14', music: 'takes/1-DANCE_W_14/audio.mp3', musicStartS: 0 }] });
  expect(study.stimuli.takes[0].keyposeFrames.length).toBeGreaterThan(5);
  expect(fs.readFileSync(path.join(folder, 'takes/1-DANCE_W_14/skeletons.json'))).toEqual(fs.readFileSync(path.join(takeDir, 'skeletons.json')));
  const policy = /http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(fs.readFileSync(path.join(folder, 'study.html'), 'utf8'))[1];
  expect(policy).toContain(`connect-src 'self' http://127.0.0.1:${PORT};`);
  expect(policy).not.toMatch(/unsafe-inline|'unsafe-eval'/);

  const server = await startStudyServer({ root: folder, port: PORT });
  try {
    // With keys.
    const problems = watchStudyPage(page, server.origin);
    await page.goto(`${server.origin}/study.html?PROLIFIC_PID=pid-keys&STUDY_ID=st-w&SESSION_ID=se-keys`);
    await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 120_000 });
    const measured = await page.evaluate(() => ({ prepareMs: window.keyposeStudy.prepareMs, stimulusBytes: window.keyposeStudy.stimuli.bytes }));
    const takeBytes = fs.statSync(path.join(folder, 'takes/1-DANCE_W_14/skeletons.json')).size;
    console.log(`study folder stimuli (pin): ready in the participant's browser in ${Math.round(measured.prepareMs)} ms from the folder's precomputed stimuli.bin (${measured.stimulusBytes} bytes of arrays; the take is ${takeBytes} bytes)`);
    await page.locator('#start-button').click();
    await page.getByRole('button', { name: 'I agree — continue' }).click();
    await expect(page.locator('.study-page')).toContainText('keys F (left) and J (right)');
    await page.getByRole('button', { name: 'Start' }).click();
    const keys = ['f', 'j', 'ArrowLeft'];
    for (let i = 0; i < 3; i++) {  // practice, the one test, the attention check
      await expect(page.locator('.ab-trial')).toBeVisible();
      await expect(page.locator('.ab-choice-keys').first()).toHaveText('key F or ←');
      // "Watch at least once": the answer buttons open after one full play of the cycle.
      await expect(page.locator('.ab-choice-left')).toBeDisabled();
      await expect(page.locator('.ab-choice-left')).toBeEnabled({ timeout: 30_000 });
      await page.keyboard.press(keys[i]);
      if (i === 0) await page.getByRole('button', { name: 'Continue' }).click();
    }
    await page.waitForURL('**/complete?cc=WALTZ', { timeout: 60_000 });
    expect(problems).toEqual([]);

    // With touch, on a phone-sized screen.
    const phone = await browser.newContext({ hasTouch: true, isMobile: true, viewport: { width: 420, height: 860 } });
    const tapper = await phone.newPage();
    const tapProblems = watchStudyPage(tapper, server.origin);
    await tapper.goto(`${server.origin}/study.html?PROLIFIC_PID=pid-touch&STUDY_ID=st-w&SESSION_ID=se-touch`);
    await expect(tapper.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 120_000 });
    await tapper.locator('#start-button').tap();
    await tapper.getByRole('button', { name: 'I agree — continue' }).tap();
    await expect(tapper.locator('.study-page')).toContainText('Tap the large button under the side you choose.');
    await expect(tapper.locator('.study-page')).not.toContainText('keys');
    await tapper.getByRole('button', { name: 'Start' }).tap();
    for (let i = 0; i < 3; i++) {
      await expect(tapper.locator('.ab-trial')).toBeVisible();
      await expect(tapper.locator('.ab-choice-keys').first()).toHaveText('tap here');
      await expect(tapper.locator('.ab-prompt, .ab-trial').first()).toContainText('Tap it.');
      if (i === 0) await tapper.screenshot({ path: studyShot('study-phone-trial.png') });
      await expect(tapper.locator('.ab-choice-left')).toBeEnabled({ timeout: 30_000 });
      await tapper.locator(i % 2 ? '.ab-choice-right' : '.ab-choice-left').tap();
      if (i === 0) await tapper.getByRole('button', { name: 'Continue' }).tap();
    }
    await tapper.waitForURL('**/complete?cc=WALTZ', { timeout: 60_000 });
    expect(tapProblems).toEqual([]);
    await phone.close();

    const rows = [...server.state.rows.values()];
    const ab = rows.filter((r) => r.trial_type === 'ab-motion');
    expect(ab).toHaveLength(6);
    for (const r of ab) {
      expect(r).toMatchObject({ study_id: 'waltz-folder', stimulus_take: 'DANCE_W_14', stimulus_file: 'takes/1-DANCE_W_14/skeletons.json', stimulus_take_index: 0, dimensions: 2, approach: 1 });
      expect(r.plays_watched).toBeGreaterThanOrEqual(1);  // "watch at least once before answering"
    }
    expect(ab.filter((r) => r.participant_id === 'pid-keys').every((r) => r.response_source === 'keyboard')).toBe(true);
    expect(ab.filter((r) => r.participant_id === 'pid-touch').every((r) => r.response_source === 'touch')).toBe(true);
    for (const r of ab.filter((x) => x.trial_kind === 'test')) {
      expect([r.left_method, r.right_method].sort()).toEqual(['keypose', 'uniform']);
      expect([r.left_dimensions, r.right_dimensions]).toEqual([2, 2]);
    }
    // The folder's policy is in force and no wider: another origin is refused.
    await page.goto(`${server.origin}/study.html`);
    const violated = await page.evaluate(() => new Promise((resolve) => {
      document.addEventListener('securitypolicyviolation', (e) => resolve(e.effectiveDirective), { once: true });
      fetch('http://127.0.0.1:8159/elsewhere').catch(() => {});
    }));
    expect(violated).toBe('connect-src');
  } finally {
    await server.close();
  }
});
