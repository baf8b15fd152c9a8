// A Japanese dance student opens the studio: with the browser in Japanese the page is in Japanese
// (<html lang="ja">), and no English is left in any view — the keyposes with the demo, the precision and recall
// panel, the Eigen motion tab once computed, the Style tab once its model is built, and the body mapping dialog.
// Switching to English brings English back (a message already shown too) without losing the takes or a moved
// slider; a reload keeps the choice.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import { dropFiles, openApp } from './support/app.js';
import { englishLeft } from './support/english-left.js';
import path from 'node:path';
import { requireData, screenshotDir } from './support/fixtures.js';

test.use({ locale: 'ja-JP' });

const showTab = (page, view) => page.locator(`.view-tabs [data-view="${view}"]`).click();

test('in a Japanese browser every studio view is in Japanese; English comes back on the switch, keeping the work', async ({ page }) => {
  const errors = await openApp(page);
  await expect(page.locator('html')).toHaveAttribute('lang', 'ja');
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 30_000 }).toBe(8);
  await expect(page.locator('.view-tabs [data-view="studio"]')).toHaveText('キーポーズ');
  await expect(page.locator('#take-list .take-name').first()).toHaveText('演者 1');

  // Keyposes, with the precision and recall panel open and a message in the status area (B while paused).
  await page.keyboard.press('b');
  await expect(page.locator('#status .message.info')).toContainText('音楽の再生中に');
  await page.locator('#accuracy-details summary').click();
  await expect(page.locator('#accuracy-summary')).toContainText('適合率');
  expect(await englishLeft(page)).toEqual([]);
  await page.screenshot({ path: path.join(screenshotDir, 'studio-ja.png') });

  // Eigen motion, computed.
  await showTab(page, 'lowdim');
  await expect(page.locator('#lowdim-view')).toHaveAttribute('data-state', 'ready', { timeout: 60_000 });
  expect(await englishLeft(page)).toEqual([]);

  // Style, with its model built.
  await showTab(page, 'style');
  await page.locator('#style-view .style-build').click();
  await expect(page.locator('#style-view')).toHaveAttribute('data-state', 'ready', { timeout: 60_000 });
  expect(await englishLeft(page)).toEqual([]);

  // A moved slider and the loaded takes survive the switch to English.
  await showTab(page, 'studio');
  await page.locator('input[data-option="globalPrime"]').evaluate((input) => {
    input.value = '3.5';
    input.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.locator('#language-select').selectOption('en');
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await expect(page.locator('.view-tabs [data-view="studio"]')).toHaveText('Keyposes');
  await expect(page.locator('#take-list .take-name').first()).toHaveText('Performer 1');
  await expect(page.locator('.slider', { has: page.locator('[data-option="globalPrime"]') })).toContainText('How still (global)');
  await expect(page.locator('#accuracy-summary')).toContainText('precision');
  await expect(page.locator('#status .message.info')).toContainText('Tap along while the music plays');
  const kept = await page.evaluate(() => ({
    takes: window.keyposeStudio.state.takes.length,
    prime: window.keyposeStudio.state.keyposeOptions.globalPrime,
    slider: document.querySelector('input[data-option="globalPrime"]').value,
  }));
  expect(kept).toEqual({ takes: 8, prime: 3.5, slider: '3.5' });

  // The choice outlasts a reload (the browser still prefers Japanese).
  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await expect(page.locator('.view-tabs [data-view="lowdim"]')).toHaveText('Eigen motion');
  expect(errors).toEqual([]);
});

test('in Japanese the body mapping dialog names the parts in Japanese and shows the file\'s joints as they are', async ({ page }) => {
  const file = requireData(test, 'rigs/bvh_mixamo_gangnam_style.bvh');
  const bytes = Buffer.from(fs.readFileSync(file, 'utf8').replaceAll('mixamorig:LeftForeArm', 'qx_17'));
  await openApp(page);
  await dropFiles(page, [{ name: 'renamed.bvh', bytes }]);
  const dialog = page.locator('dialog[open]');
  await expect(dialog).toBeVisible({ timeout: 60_000 });
  await expect(dialog.locator('tr', { hasText: '左肘' }).locator('td.unsure')).toHaveCount(1);
  await expect(dialog.getByRole('combobox', { name: '左肘', exact: true })).toBeVisible();
  // The file's name is in the dialog's label (an attribute cannot mark it as the file's).
  expect(await englishLeft(page, { rootSelector: 'dialog[open]', allowed: ['renamed'] })).toEqual([]);
});
