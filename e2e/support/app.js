// Opening the app and reading its state the way the tests need.
import { expect } from '@playwright/test';

/** Every request that leaves the page's origin (the test asserts there is none). */
export function watchRequests(page, baseURL = `http://127.0.0.1:${process.env.PORT || 8080}`) {
  const origin = new URL(baseURL).origin;
  const outside = [];
  page.on('request', (request) => {
    const url = new URL(request.url());
    if (!['http:', 'https:', 'ws:', 'wss:'].includes(url.protocol)) return;  // data:, blob:
    if (url.origin !== origin) outside.push(request.url());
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

/** Drops files on the page as a person would (a real drop event carrying File objects). */
export async function dropFiles(page, files) {
  const payload = files.map(({ name, bytes }) => ({ name, base64: Buffer.from(bytes).toString('base64') }));
  await page.evaluate((items) => {
    const transfer = new DataTransfer();
    for (const { name, base64 } of items) {
      const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
      transfer.items.add(new File([bytes], name));
    }
    for (const type of ['dragenter', 'dragover', 'drop']) {
      document.body.dispatchEvent(new DragEvent(type, { dataTransfer: transfer, bubbles: true, cancelable: true }));
    }
  }, payload);
}

/** The take list's rows as text. */
export const takeRows = (page) => page.locator('#take-list li').allTextContents();
