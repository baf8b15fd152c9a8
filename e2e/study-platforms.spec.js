// The platforms researchers collect on. JATOS: the designer's .jzip has the layout JATOS imports (<dirName>.jas
// beside <dirName>/), its study runs under /publix/ with jatos.js from the serving server — here a stand-in
// jatos.js (JATOS cannot be installed here) over HTTP to a local server — appending each answer, resuming from
// the study session data in a fresh browser, ending with the redirect. DataPipe: the exported folder's policy
// allows its one origin, and the plugin's requests to it are routed to a local stand-in: nothing leaves.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { startStudyServer } from './support/study-server.js';
import { unpackDownload, watchStudyPage } from './support/study-pages.js';

/** Designs a demo study in the owner view and downloads it with the given button. */
async function designAndDownload(page, { id, target, fill = {}, button }) {
  await page.goto('/study.html?owner=1');
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await page.getByRole('button', { name: 'Design' }).click();
  await page.locator('input[name="id"]').fill(id);
  for (const p of [2, 3, 4, 5, 6, 7]) await page.locator(`input[name="performer"][value="${p}"]`).uncheck();
  await page.locator('input[name="askWhatLookedAt"]').uncheck();
  await page.locator('select[name="target"]').selectOption(target);
  for (const [name, value] of Object.entries(fill)) await page.locator(`input[name="${name}"]`).fill(value);
  await expect(page.locator('.designer-errors')).toHaveText('');
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: button }).click()]);
  return download;
}

async function runTrials(page, count, { continueAfterFirst = true } = {}) {
  for (let i = 0; i < count; i++) {
    await expect(page.locator('.ab-trial')).toBeVisible();
    await page.keyboard.press(i % 2 ? 'j' : 'f');
    if (i === 0 && continueAfterFirst) await page.getByRole('button', { name: 'Continue' }).click();
  }
}

test('the JATOS archive imports as JATOS lays it out, and on (a stand-in for) JATOS each answer is appended, a fresh browser resumes from the study session data, and the run ends with the redirect', async ({ page, browser }, testInfo) => {
  test.setTimeout(180_000);
  const PORT = 8153;
  const download = await designAndDownload(page, { id: 'jatos-study', target: 'jatos', fill: { completionUrl: `http://127.0.0.1:${PORT}/complete?cc=JAT` }, button: 'Download for JATOS (.jzip)' });
  expect(download.suggestedFilename()).toBe('jatos-study.jzip');
  const dir = testInfo.outputPath('jzip');
  const names = await unpackDownload(download, dir);
  // JATOS's import: the study description <dirName>.jas at the top, the study assets in <dirName>/.
  expect(names.filter((n) => !n.includes('/'))).toEqual(['jatos-study.jas']);
  expect(names.filter((n) => n.includes('/')).every((n) => n.startsWith('jatos-study/'))).toBe(true);
  const jas = JSON.parse(fs.readFileSync(path.join(dir, 'jatos-study.jas'), 'utf8'));
  expect(jas).toMatchObject({ version: '3', data: { dirName: 'jatos-study', groupStudy: false, componentList: [{ htmlFilePath: 'study.html', reloadable: true, active: true }] } });
  expect(jas.data.uuid).toMatch(/^[0-9a-f-]{36}$/);
  expect(fs.existsSync(path.join(dir, 'jatos-study', jas.data.componentList[0].htmlFilePath))).toBe(true);
  const study = JSON.parse(fs.readFileSync(path.join(dir, 'jatos-study/study.json'), 'utf8'));
  expect(study.collection).toEqual({ target: 'jatos', endpoint: '', experimentId: '' });
  const html = fs.readFileSync(path.join(dir, 'jatos-study/study.html'), 'utf8');
  expect(/connect-src ([^;]+);/.exec(html)[1]).toBe("'self'");
  expect(/script-src ([^;]+);/.exec(html)[1]).toBe("'self' 'wasm-unsafe-eval'");
  expect(html).toContain('<script src="jatos.js"></script>');  // in the head: jatos.js starts on the load event

  const server = await startStudyServer({ root: path.join(dir, 'jatos-study'), port: PORT, mount: '/publix/7/' });
  try {
    const url = `${server.origin}/publix/7/study.html?PROLIFIC_PID=pid-jatos&STUDY_ID=st-j&SESSION_ID=se-j`;
    const problems = watchStudyPage(page, server.origin);
    server.setMode(500);
    await page.goto(url);
    await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
    await page.locator('#start-button').click();
    await page.getByRole('button', { name: 'I agree — continue' }).click();
    await page.getByRole('button', { name: 'Start' }).click();
    await runTrials(page, 2);  // the practice, one test
    expect(server.state.rows.size).toBe(0);
    server.setMode('ok');
    await expect.poll(() => server.state.rows.size, { timeout: 30_000 }).toBe(5);
    const completed = await page.evaluate(() => window.keyposeStudy.session.completed.slice());
    expect(server.state.jatosSession.keyposeSession.completed).toEqual(completed);
    expect(problems).toEqual([]);

    // Another browser (nothing in its IndexedDB): JATOS's study session data resumes where the participant was.
    const fresh = await browser.newContext();
    const other = await fresh.newPage();
    const otherProblems = watchStudyPage(other, server.origin);
    await other.goto(url);
    await expect(other.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
    await expect(other.locator('.ab-trial')).toBeVisible();
    expect(await other.evaluate(() => window.keyposeStudy.session.completed)).toEqual(completed);
    await runTrials(other, 2, { continueAfterFirst: false });  // one test, the attention check
    await other.waitForURL('**/complete?cc=JAT', { timeout: 40_000 });
    expect(server.state.jatosEnded).toMatchObject({ successful: true, url: `${server.origin}/complete?cc=JAT` });
    expect(server.state.jatosEnded.at).toBeGreaterThanOrEqual(server.state.lastNewRowAt);
    const rows = [...server.state.rows.values()];
    expect(rows).toHaveLength(7);
    expect(new Set(rows.map((r) => r.session_id))).toEqual(new Set(['se-j']));
    expect(rows.every((r) => r.participant_id === 'pid-jatos' && r.platform === 'prolific')).toBe(true);
    expect(rows.filter((r) => r.trial_type === 'ab-motion').map((r) => r.trial_kind).sort()).toEqual(['attention', 'practice', 'test', 'test']);
    expect(otherProblems).toEqual([]);
    await fresh.close();
  } finally {
    await server.close();
  }
});

test('DataPipe: the exported page may reach only DataPipe\'s origin, and its plugin\'s saves (routed to a local stand-in) arrive once per answer after failures', async ({ page }, testInfo) => {
  test.setTimeout(180_000);
  const PORT = 8154;
  const download = await designAndDownload(page, { id: 'pipe-study', target: 'datapipe', fill: { experimentId: 'kpTest1234ab' }, button: 'Download study folder (.zip)' });
  const dir = testInfo.outputPath('pipe-folder');
  await unpackDownload(download, dir);
  const html = fs.readFileSync(path.join(dir, 'study.html'), 'utf8');
  expect(/connect-src ([^;]+);/.exec(html)[1]).toBe("'self' https://pipe.jspsych.org");
  const server = await startStudyServer({ root: dir, port: PORT });
  try {
    // The plugin posts to https://pipe.jspsych.org/api/data/ (written into it); the test routes that to the stand-in.
    const forwarded = [];
    await page.route('https://pipe.jspsych.org/**', async (route) => {
      const request = route.request();
      const cors = { 'access-control-allow-origin': server.origin, 'access-control-allow-headers': 'content-type', 'access-control-allow-methods': 'POST' };
      if (request.method() === 'OPTIONS') return route.fulfill({ status: 204, headers: cors });
      forwarded.push(new URL(request.url()).pathname);
      try {
        const response = await route.fetch({ url: `${server.origin}/pipe${new URL(request.url()).pathname}`, timeout: 10_000 });
        return route.fulfill({ response, headers: { ...response.headers(), ...cors } });
      } catch {
        return route.abort('timedout');
      }
    });
    const problems = watchStudyPage(page, server.origin, ['https://pipe.jspsych.org']);
    server.setMode(500);
    await page.goto(`${server.origin}/study.html`);
    await expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
    await page.locator('#start-button').click();
    await page.getByRole('button', { name: 'I agree — continue' }).click();
    await page.getByRole('button', { name: 'Start' }).click();
    await runTrials(page, 4);
    await expect(page.locator('body')).toHaveAttribute('data-delivery', 'retrying', { timeout: 30_000 });
    server.setMode('ok');
    await expect(page.locator('body')).toHaveAttribute('data-delivery', 'saved', { timeout: 40_000 });
    const stored = await page.evaluate(async () => (await window.keyposeStudy.store.trials('pipe-study')).map((r) => r.row_id).sort());
    expect(stored).toHaveLength(7);
    expect([...server.state.rows.keys()].sort()).toEqual(stored);
    expect([...server.state.pipeFiles.values()].every((f) => f.experimentID === 'kpTest1234ab')).toBe(true);
    expect(server.state.pipeFiles.size).toBe(7);
    expect(forwarded.every((p) => p === '/api/data/')).toBe(true);
    expect(server.state.requests[500]).toBeGreaterThan(0);
    expect(problems).toEqual([]);
  } finally {
    await server.close();
  }
});
