// The study page in Japanese (a browser set to ja-JP): welcome, consent, instructions, a trial, the question and
// the end page with no English left; a study file's texts given per language shown in the participant's one; the
// visitor kiosk on a touch screen: no key names, the language switch and the attract loop on its welcome screen,
// a tap on the loop starting the visit, the age-neutral visitor consent, the next visitor back in the browser's language.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import { englishLeft } from './support/english-left.js';
import { watchStudyPage } from './support/study-pages.js';
import { studyShot } from './support/study-shots.js';

const studyLink = (study, query = '') => `/study.html${query}#study=${Buffer.from(JSON.stringify({ schemaVersion: 1, ...study })).toString('base64url')}`;
const ready = (page) => expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
// Key names as the instructions, prompts and buttons would give them, in either language.
const KEY_NAMES = /\b[FJ]\b|\bkeys?\b|キー|←|→/;

async function expectNoEnglish(page, where, rootSelector = 'body') {
  expect(await englishLeft(page, { rootSelector }), `English left on ${where}`).toEqual([]);
}

test('in Japanese the study page has no English left from the welcome screen through a trial to the end page, and the rows record the language', async ({ browser, baseURL }) => {
  const context = await browser.newContext({ locale: 'ja-JP', baseURL });
  const page = await context.newPage();
  const problems = watchStudyPage(page, new URL(baseURL).origin);
  await page.goto(studyLink({ id: 'e2e-ja', stimuli: { performers: [0] }, attentionCheck: false }));
  await ready(page);
  await expect(page.locator('html')).toHaveAttribute('lang', 'ja');
  await expect(page.locator('#language-select')).toHaveValue('ja');
  await expectNoEnglish(page, 'the welcome screen');
  await page.locator('#start-button').click();
  await expect(page.locator('.study-page')).toContainText('18歳以上');
  await expectNoEnglish(page, 'the consent');
  await page.getByRole('button', { name: '同意して進む' }).click();
  await expect(page.locator('.study-page h2')).toHaveText('進め方');
  await expectNoEnglish(page, 'the instructions');
  await page.getByRole('button', { name: 'はじめる' }).click();
  for (let i = 0; i < 2; i++) {  // the practice, the one test
    await expect(page.locator('.ab-trial')).toBeVisible();
    await expect(page.locator('.ab-status')).toContainText('再生中');
    await expectNoEnglish(page, `trial ${i}`);
    await page.locator('.ab-choice-left').click();
    if (i === 0) {
      await expectNoEnglish(page, 'the page after the practice');
      await page.getByRole('button', { name: '次へ' }).click();
    }
  }
  await expect(page.locator('.choice-question legend')).toContainText('何を見て決めましたか');
  await expectNoEnglish(page, 'the question');
  await page.getByText('手と腕').click();
  await page.getByRole('button', { name: '次へ' }).click();
  await expect(page.locator('#finished-title')).toHaveText('ありがとうございました！');
  await expectNoEnglish(page, 'the end page');
  const rows = await page.evaluate(() => window.keyposeStudy.store.trials('e2e-ja'));
  expect(rows.length).toBeGreaterThan(3);
  expect(rows.every((r) => r.language === 'ja')).toBe(true);
  // The export stays the same in every language: the option is recorded as it is named in the study's code.
  expect(rows.find((r) => r.trial_kind === 'question').looked_at).toBe('Hands and arms');
  expect(problems).toEqual([]);
  await context.close();
});

test('a study file\'s texts given per language are shown in the participant\'s language, marked with it, and the switch changes them', async ({ browser, baseURL }) => {
  const context = await browser.newContext({ locale: 'ja-JP', baseURL });
  const page = await context.newPage();
  const study = {
    id: 'e2e-texts', stimuli: { performers: [0] }, practice: false, attentionCheck: false, askWhatLookedAt: false,
    title: { en: 'The dance study', ja: '踊りの調査' },
    consentText: { en: 'Our consent in English.', ja: '日本語の同意文です。' },
    instructionsText: { en: 'Our instructions in English.', ja: '日本語の説明です。' },
    finishedText: { en: 'Read more at the front desk.', ja: '詳しくは受付でどうぞ。' },
  };
  await page.goto(studyLink(study));
  await ready(page);
  await expect(page.locator('#welcome-title')).toHaveText('踊りの調査');
  await expect(page.locator('#welcome-title')).toHaveAttribute('lang', 'ja');
  // The switch on the welcome screen: English texts, <html lang> in step, and back.
  await page.locator('#language-select').selectOption('en');
  await expect(page.locator('#welcome-title')).toHaveText('The dance study');
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await expect(page.locator('#start-button')).toHaveText('Start');
  await page.locator('#language-select').selectOption('ja');
  await expect(page.locator('#welcome-title')).toHaveText('踊りの調査');
  await expectNoEnglish(page, 'the welcome screen');
  await page.locator('#start-button').click();
  await expect(page.locator('.study-page')).toContainText('日本語の同意文です。');
  await expect(page.locator('.study-page')).not.toContainText('Our consent');
  await page.getByRole('button', { name: '同意して進む' }).click();
  await expect(page.locator('.study-page')).toContainText('日本語の説明です。');
  await expectNoEnglish(page, 'the instructions');
  await page.getByRole('button', { name: 'はじめる' }).click();
  await page.locator('.ab-choice-right').click();
  await expect(page.locator('#finished-extra')).toHaveText('詳しくは受付でどうぞ。');
  await expectNoEnglish(page, 'the end page');
  await context.close();
});

test('the designer in Japanese has no English left and edits each study text in English and Japanese', async ({ browser, baseURL }) => {
  const context = await browser.newContext({ locale: 'ja-JP', baseURL, acceptDownloads: true });
  const page = await context.newPage();
  await page.goto('/study.html?owner=1');
  await ready(page);
  await page.getByRole('button', { name: '設計' }).click();
  // Names of formats, fields, data columns (stimulus_take, design) and services are the same in every language.
  const allowed = ['DataPipe', 'POST', 'OSF', 'stimulus_take', 'study_id', 'row_id', 'JSON', 'Lines', 'ASF', 'AMC', 'TRC', 'BVH', 'config', 'dance',
    'with', 'melody', 'Prolific', 'PROLIFIC_PID', 'STUDY_ID', 'SESSION_ID', 'prolific', 'app', 'com', 'submissions', 'complete', 'your', 'server',
    'collect', 'Content', 'Security', 'Policy', 'study', 'zip', 'design'];
  expect(await englishLeft(page, { rootSelector: '#owner', allowed })).toEqual([]);
  await page.locator('input[name="title"]').fill('The dance study');
  await page.locator('input[name="title-ja"]').fill('踊りの調査');
  await page.locator('textarea[name="kioskConsentText-ja"]').fill('ようこそ。参加してみませんか？');
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: '調査ファイルを保存' }).click()]);
  const saved = JSON.parse(fs.readFileSync(await download.path(), 'utf8'));
  expect(saved.title).toEqual({ en: 'The dance study', ja: '踊りの調査' });
  expect(saved.kiosk.consentText).toEqual({ ja: 'ようこそ。参加してみませんか？' });
  // Switching the language redraws the designer and keeps what was typed.
  await page.locator('.owner-head .language-select').selectOption('en');
  await expect(page.getByRole('button', { name: 'Save study file' })).toBeVisible();
  await expect(page.locator('input[name="title-ja"]')).toHaveValue('踊りの調査');
  await context.close();
});

test('a touch kiosk names no keys, has the language switch and the attract loop on its welcome screen, and a tap on the loop starts the visit', async ({ browser, baseURL }) => {
  const context = await browser.newContext({ locale: 'ja-JP', baseURL, hasTouch: true, isMobile: true, viewport: { width: 1024, height: 768 } });
  const page = await context.newPage();
  const problems = watchStudyPage(page, new URL(baseURL).origin);
  const study = { id: 'e2e-visitor', stimuli: { performers: [0, 1] }, practice: false, attentionCheck: false, askWhatLookedAt: false, kiosk: { enabled: true, idleSeconds: 60, pin: '2468' } };
  await page.goto(studyLink(study));
  await ready(page);
  await expect(page.locator('body')).toHaveClass(/touch/);
  await expect(page.locator('#attract-stage')).toHaveAttribute('data-playing', 'true');
  await expect(page.locator('#attract-stage canvas')).toBeVisible();
  await expect(page.locator('#language-select')).toBeVisible();
  await expectNoEnglish(page, 'the kiosk welcome');
  expect(await page.locator('body').innerText()).not.toMatch(KEY_NAMES);
  await page.waitForTimeout(800);  // the loop a little way in
  await page.screenshot({ path: studyShot('study-kiosk-welcome-ja.png') });

  // A visitor who reads English switches, taps the dancers, and meets a consent that asks no age.
  await page.locator('#language-select').selectOption('en');
  await expect(page.locator('.attract-hint')).toHaveText('Tap the dancers to start');
  await page.locator('#attract-stage').tap();
  await expect(page.locator('#attract')).toBeHidden();
  await expect(page.locator('.study-page')).toContainText('Would you like to take part?');
  await expect(page.locator('.study-page')).not.toContainText('18');
  await page.getByRole('button', { name: 'I agree — continue' }).tap();
  await expect(page.locator('.study-page')).toContainText('Tap the large button under the side you choose.');
  expect(await page.locator('body').innerText()).not.toMatch(KEY_NAMES);
  await page.getByRole('button', { name: 'Start' }).tap();
  for (let i = 0; i < 2; i++) {
    await expect(page.locator('.ab-trial')).toBeVisible();
    expect(await page.locator('body').innerText()).not.toMatch(KEY_NAMES);
    await page.locator(i ? '.ab-choice-right' : '.ab-choice-left').tap();
  }
  await expect(page.locator('#finished-title')).toHaveText('Thank you!');
  expect((await page.evaluate(() => window.keyposeStudy.store.trials('e2e-visitor'))).every((r) => r.language === 'en')).toBe(true);

  // The next visitor: back at the welcome screen, in the browser's language, the loop playing again.
  await expect(page.locator('#attract-stage')).toHaveAttribute('data-playing', 'true', { timeout: 30_000 });
  await expect(page.locator('html')).toHaveAttribute('lang', 'ja');
  await expectNoEnglish(page, 'the next visitor\'s welcome');
  await page.locator('#attract-stage').tap();
  await expect(page.locator('.study-page')).toContainText('参加してみませんか');
  await expect(page.locator('.study-page')).not.toContainText('18歳');
  await expectNoEnglish(page, 'the visitor consent');
  await page.getByRole('button', { name: '同意して進む' }).tap();
  await page.getByRole('button', { name: 'はじめる' }).tap();
  await expect(page.locator('.ab-trial')).toBeVisible();
  await expect(page.locator('.ab-choice-keys').first()).toHaveText('ここをタップ');
  expect(await page.locator('body').innerText()).not.toMatch(KEY_NAMES);
  await expectNoEnglish(page, 'a kiosk trial');
  expect(problems).toEqual([]);
  await context.close();
});
