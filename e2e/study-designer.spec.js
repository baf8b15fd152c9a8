// The designer's own study, end to end: the owner edits the question and the answer buttons and chooses the
// no-reference design ("which looks more natural?"), a participant arriving by the Prolific link runs it, the
// exported rows carry the design and the condition; the Results tab says it counts only this browser's answers
// and counts a collected JSON Lines file's participants instead once loaded; takes opened as a dataset folder are
// named by their folders. In English and in Japanese, with no English left in Japanese.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { readCsvRows } from '../tests/web/support/read-csv.mjs';
import { englishLeft } from './support/english-left.js';
import { requireData } from './support/fixtures.js';
import { downloadedText, watchStudyPage } from './support/study-pages.js';

const ready = (page) => expect(page.locator('body')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });

function csvObjects(text) {
  const [header, ...rows] = readCsvRows(text);
  return rows.map((r) => Object.fromEntries(header.map((h, i) => [h, r[i]])));
}

async function openDesigner(page) {
  await page.goto('/study.html?owner=1');
  await ready(page);
  await page.getByRole('button', { name: 'Design' }).click();
}

test('a study with an edited question and the no-reference design runs end to end, and Results count a collected JSON Lines file', async ({ page, baseURL }, testInfo) => {
  test.setTimeout(180_000);
  await openDesigner(page);
  // A new study gets an id of its own, not the demo's.
  await expect(page.locator('input[name="id"]')).toHaveValue(/^study-\d{8}-[0-9a-f]{6}$/);
  await page.locator('input[name="id"]').fill('e2e-natural');
  await page.locator('select[name="design"]').selectOption('no-reference');
  await page.locator('input[name="question"]').fill('Which dancer moves more smoothly?');
  await page.locator('input[name="question-ja"]').fill('どちらのダンサーの動きが滑らか？');
  await page.locator('input[name="answerLeft"]').fill('Smoother on the left');
  await page.locator('input[name="answerRight"]').fill('Smoother on the right');
  for (const p of [2, 3, 4, 5, 6, 7]) await page.locator(`input[name="performer"][value="${p}"]`).uncheck();
  await page.locator('input[name="attentionCheck"]').uncheck();
  await page.locator('input[name="askWhatLookedAt"]').uncheck();
  await expect(page.locator('.designer-errors')).toHaveText('');
  const saved = JSON.parse(await downloadedText(page, 'Save study file'));
  expect(saved).toMatchObject({ id: 'e2e-natural', design: 'no-reference', question: { en: 'Which dancer moves more smoothly?', ja: 'どちらのダンサーの動きが滑らか？' },
    answerLabels: { left: 'Smoother on the left', right: 'Smoother on the right' } });

  // The Prolific link: for a folder served elsewhere, and for this study's own link.
  const placeholders = 'PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID={{%STUDY_ID%}}&SESSION_ID={{%SESSION_ID%}}';
  await page.locator('input[name="studyUrl"]').fill('https://lab.example.org/natural/');
  await expect(page.locator('input[name="prolific-link"]')).toHaveValue(`https://lab.example.org/natural/study.html?${placeholders}`);
  await page.locator('input[name="studyUrl"]').fill('');
  const prolific = await page.locator('input[name="prolific-link"]').inputValue();
  expect(prolific).toMatch(new RegExp(`/study\\.html\\?${placeholders.replace(/[{}%]/g, (c) => `\\${c}`)}#study=`));

  // The participant, as Prolific sends them.
  const problems = watchStudyPage(page, new URL(baseURL).origin);
  await page.goto(prolific.replace('{{%PROLIFIC_PID%}}', 'pid-nat').replace('{{%STUDY_ID%}}', 'st-nat').replace('{{%SESSION_ID%}}', 'se-nat'));
  await ready(page);
  await page.locator('#start-button').click();
  await page.getByRole('button', { name: 'I agree — continue' }).click();
  await expect(page.locator('.study-page')).toContainText('two dancers');
  await page.getByRole('button', { name: 'Start' }).click();
  await expect(page.locator('.ab-prompt')).toHaveText('Practice: Which dancer moves more smoothly?');
  await expect(page.locator('.ab-label-original')).toHaveCount(0);
  await expect(page.locator('.ab-choice-left .ab-choice-label')).toHaveText('Smoother on the left');
  await page.locator('.ab-choice-left').click();
  await page.getByRole('button', { name: 'Continue' }).click();
  for (const side of ['right', 'left']) {
    await expect(page.locator('.ab-prompt')).toHaveText('Which dancer moves more smoothly?');
    await page.locator(`.ab-choice-${side}`).click();
  }
  await expect(page.locator('#finished-title')).toHaveText('Thank you!');
  expect(problems).toEqual([]);

  // The owner's export: every A/B row with its design and condition.
  await page.goto(prolific.replace(/\?[^#]*/, '?owner=1'));
  await ready(page);
  await page.getByRole('button', { name: 'Data' }).click();
  const rows = csvObjects(await downloadedText(page, 'Export CSV')).filter((r) => r.trial_type === 'ab-motion');
  expect(rows.map((r) => r.trial_kind)).toEqual(['practice', 'test', 'test']);
  for (const r of rows) {
    expect(r).toMatchObject({ study_id: 'e2e-natural', participant_id: 'pid-nat', design: 'no-reference', dimensions: '3' });
    expect(['A', 'B']).toContain(r.condition);
    expect([r.left_method, r.right_method].sort()).toEqual(['keypose', 'uniform']);
    expect(r.chosen_method).toBe(r.response_side === 'left' ? r.left_method : r.right_method);
  }
  expect(new Set(rows.filter((r) => r.trial_kind === 'test').map((r) => r.stimulus_take_index))).toEqual(new Set(['0', '1']));
  const jsonl = await downloadedText(page, 'Export JSON Lines');

  // Results: this browser's answers, said to be only these.
  await page.getByRole('button', { name: 'Results' }).click();
  await expect(page.locator('.results-counting')).toHaveAttribute('data-counting', 'local');
  await expect(page.locator('.results-counted')).toContainText('only the answers stored in this browser, on this device — 1 participant, 3 trials');
  await expect(page.locator('.results-table tr[data-condition="no-reference/1/3"]')).toContainText('/ 2');

  // A collected file: the same participant's rows (sent to the endpoint too) and two more participants'.
  const mine = jsonl.trim().split('\n').map((l) => JSON.parse(l));
  const others = ['pid-b', 'pid-c'].flatMap((pid) => mine.map((r) => ({ ...r, participant_id: pid, session_id: `se-${pid}`, row_id: r.row_id.replace('pid-nat', pid).replace('se-nat', `se-${pid}`) })));
  const collected = testInfo.outputPath('collect.jsonl');
  fs.writeFileSync(collected, [...mine, ...others].map((r) => JSON.stringify(r)).join('\n'));
  await page.locator('input[name="collected-files"]').setInputFiles(collected);
  await expect(page.locator('.results-counting')).toHaveAttribute('data-counting', 'files');
  await expect(page.locator('.results-counted')).toContainText('the answers in the loaded files — 3 participants, 9 trials');
  await expect(page.locator('.results-files')).toContainText('collect.jsonl');
  await expect(page.locator('.results-files')).toContainText('JSON Lines');
  await expect(page.locator('.results-table tr[data-condition="no-reference/1/3"]')).toContainText('/ 6');
  await expect(page.locator('.condition-plot rect.plot-bar')).toHaveCount(1);
  const conditions = csvObjects(await downloadedText(page, 'Export results per condition (CSV)'));
  expect(conditions.map((c) => [c.condition, c.n, c.design])).toEqual([['no-reference/1/3', '6', 'no-reference'], ['total', '6', '']]);

  // The same in Japanese: nothing left in English but the file's own words.
  await page.locator('.owner-head .language-select').selectOption('ja');
  await expect(page.locator('.results-counted')).toContainText('参加者 3 人');
  const allowed = ['JSON', 'Lines', 'CSV', 'JATOS', 'DataPipe', 'OSF', 'row_id', 'trial_type', 'zip', 'Export', 'results', 'e2e', 'natural', 'approach'];
  expect(await englishLeft(page, { rootSelector: '.owner-results', allowed })).toEqual([]);
  await page.getByRole('button', { name: 'このブラウザの回答を集計する' }).click();
  await expect(page.locator('.results-counting')).toHaveAttribute('data-counting', 'local');
  await page.getByRole('button', { name: '設計' }).click();
  // (names of formats, fields and services, and the placeholder addresses, as the i18n spec allows them)
  expect(await englishLeft(page, { rootSelector: '.owner-design', allowed: ['DataPipe', 'POST', 'OSF', 'stimulus_take', 'study_id', 'row_id', 'JSON', 'Lines', 'ASF', 'AMC', 'TRC', 'BVH',
    'config', 'dance', 'with', 'melody', 'Prolific', 'design', 'your', 'server', 'collect', 'Content', 'Security', 'Policy', 'study', 'zip', 'JATOS', 'app', 'com',
    'submissions', 'complete'] })).toEqual([]);
  await page.locator('.owner-head .language-select').selectOption('en');
});

test('takes opened as a dataset folder are named by their folders, each name its own', async ({ page }, testInfo) => {
  test.setTimeout(120_000);
  const dataset = testInfo.outputPath('dance-with-melody');
  for (const take of ['DANCE_C_2', 'DANCE_W_14']) {
    fs.mkdirSync(path.join(dataset, take), { recursive: true });
    fs.copyFileSync(requireData(test, `dance-with-melody/${take}/skeletons.json`), path.join(dataset, take, 'skeletons.json'));
  }
  fs.writeFileSync(path.join(dataset, 'SOURCE.txt'), 'where the takes come from\n');
  await openDesigner(page);
  await page.locator('input[name="take-folder"]').setInputFiles(dataset);
  await expect(page.locator('.designer-take')).toHaveCount(2, { timeout: 90_000 });
  await expect(page.locator('input[name="take-name-0"]')).toHaveValue('DANCE_C_2');
  await expect(page.locator('input[name="take-name-1"]')).toHaveValue('DANCE_W_14');
  // Renamed to a name in use: told apart.
  await page.locator('input[name="take-name-1"]').fill('DANCE_C_2');
  await page.locator('input[name="take-name-1"]').press('Tab');
  await expect(page.locator('input[name="take-name-1"]')).toHaveValue('DANCE_C_2 (2)');
  await expect(page.locator('.designer-performers')).toContainText('DANCE_C_2 (2)');
});
