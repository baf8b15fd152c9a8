// What the study e2e specs watch on a participant's page and how they open a downloaded study folder.
import { unzipSync } from 'fflate';
import fs from 'node:fs';
import path from 'node:path';

/** Requests outside `origin` (and `allowed` origins), page errors and CSP refusals, as they happen. */
export function watchStudyPage(page, origin, allowed = []) {
  const problems = [];
  page.on('request', (r) => {
    const url = new URL(r.url());
    if (['http:', 'https:'].includes(url.protocol) && url.origin !== origin && !allowed.includes(url.origin)) problems.push(`request to ${r.url()}`);
  });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    if (/Content Security Policy|Refused to/.test(m.text())) problems.push(`CSP: ${m.text()}`);
  });
  return problems;
}

/** Unpacks a downloaded zip into `dir`; returns its file names. */
export async function unpackDownload(download, dir) {
  const files = unzipSync(new Uint8Array(fs.readFileSync(await download.path())));
  for (const [name, bytes] of Object.entries(files)) {
    fs.mkdirSync(path.dirname(path.join(dir, name)), { recursive: true });
    fs.writeFileSync(path.join(dir, name), bytes);
  }
  return Object.keys(files);
}

/** Clicks the button named `name` and returns the text of the file it downloads. */
export async function downloadedText(page, name) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name, exact: true }).click()]);
  return fs.readFileSync(await download.path(), 'utf8');
}
