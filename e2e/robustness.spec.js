// What protects the user: the page's Content-Security-Policy, labels from files shown as text (a C3D whose
// marker labels and file name are HTML payloads), and a clean restart of the analysis worker after a stop.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { dropFiles, openApp, watchRequests } from './support/app.js';
import { c3dFile } from './support/c3d-fixture.js';

const bodyModel = JSON.parse(fs.readFileSync(path.resolve(import.meta.dirname, '../shared/body-model.json'), 'utf8'));

test('the page is served with a CSP that forbids inline script and eval, and has no inline script', async ({ page }) => {
  const response = await page.goto('/');
  const csp = response.headers()['content-security-policy'];
  expect(csp).toContain("default-src 'self'");
  expect(csp).toMatch(/script-src 'self' 'wasm-unsafe-eval'(;|$)/);
  expect(csp).not.toContain("'unsafe-inline'");
  expect(csp).not.toMatch(/'unsafe-eval'/);
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  expect(await page.locator('script:not([src])').count()).toBe(0);
});

test('marker labels and a file name that are HTML are shown as text, never run', async ({ page }) => {
  const outside = watchRequests(page);
  await openApp(page);
  const payload = '<img src=x onerror="window.pwned=1">';
  const labels = bodyModel.markers.map((m) => `${payload}:${m.name}`);
  const bytes = c3dFile({
    labels, frames: 120, rate: 60,
    positions: (f, m) => bodyModel.markers[m].rest.map((v, axis) => 1000 * v + (axis === 0 ? 20 * Math.sin(f / 10) : 0)),
  });
  const fileName = '<b onmouseover="window.pwned=2">dance</b>.c3d';
  await dropFiles(page, [{ name: fileName, bytes }]);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.takes.length), { timeout: 30_000 }).toBe(1);
  const row = page.locator('#take-list li').first();
  await expect(row).toContainText(payload);
  await expect(row).toContainText(fileName);
  expect(await page.locator('#take-list img, #take-list b').count()).toBe(0);
  await row.hover();
  expect(await page.evaluate(() => window.pwned)).toBeUndefined();
  expect(outside).toEqual([]);
});

test('stopping an analysis restarts the worker, says so, and the app keeps working', async ({ page }) => {
  await openApp(page);
  // A job long enough to stop by hand: a demo of 32 performers dancing 40 cycles.
  const job = page.evaluate(async () => {
    const { state, session } = window.keyposeStudio;
    state.setBusy({ label: 'Synthesising a long dance…' });
    try {
      await session.synthesizeDemo({ performers: 32, cycles: 40 });
      return 'finished';
    } catch (error) {
      return error.code;
    } finally {
      state.setBusy(null);
    }
  });
  await page.locator('#busy-stop').click({ timeout: 10_000 });
  expect(await job).toBe('aborted');
  await expect(page.locator('#status')).toContainText('The analysis was stopped. The analysis worker was restarted');
  // The fresh worker does the next job.
  await page.locator('#demo-button').click();
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 60_000 }).toBe(8);
});
