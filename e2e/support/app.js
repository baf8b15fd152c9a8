// Opening the app and reading its state the way the tests need.
import { expect } from '@playwright/test';

/** Fails the test on any request that leaves the page's origin. */
export function watchRequests(page) {
  const outside = [];
  page.on('request', (request) => {
    const url = new URL(request.url());
    if (!['http:', 'https:', 'ws:', 'wss:'].includes(url.protocol)) return;  // data:, blob:
    if (url.origin !== 'http://127.0.0.1:8080') outside.push(request.url());
  });
  return outside;
}

export async function openApp(page) {
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  return errors;
}

export const appTime = (page) => page.evaluate(() => window.keyposeStudio.state.time);
