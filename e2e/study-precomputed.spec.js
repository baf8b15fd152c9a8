// A precomputed study folder in a real browser: the built study page, a study.json naming stimuli.bin and take
// files that are not there, and stimuli.bin written by precomputed-stimuli.js from the arrays the demo study's
// page made with the core. The participant's page must load stimuli.bin and no take file, reach its welcome
// screen, show the same arrays through sequence(), and run a trial. (The designer-made folder of a real take is
// e2e/study-folder.spec.js.)
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import path from 'node:path';
import { writeStimuli } from '../web/src/study/precomputed-stimuli.js';
import { startStudyServer } from './support/study-server.js';

const PORT = 8155;
const DIST = path.resolve('dist');

test('a precomputed folder\'s participant loads stimuli.bin and no take file, and sees the same arrays the core made', async ({ page, browser }, testInfo) => {
  test.setTimeout(120_000);
  await page.goto('/study.html');
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { polling: 'raf', timeout: 60_000 });
  const demo = await page.evaluate(() => ({ readyMs: performance.now(), prepareMs: window.keyposeStudy.prepareMs }));
  const made = await page.evaluate(() => [0, 1].map((take) => {
    const s = window.keyposeStudy.stimuli.sequence(take, 3);
    return { fps: s.fps, original: [...s.original], keypose: [...s.keypose], uniform: [...s.uniform] };
  }));

  const folder = testInfo.outputPath('precomputed-demo');
  for (const file of JSON.parse(fs.readFileSync(path.join(DIST, 'study-app-files.json'), 'utf8'))) {
    fs.mkdirSync(path.dirname(path.join(folder, file)), { recursive: true });
    fs.copyFileSync(path.join(DIST, file), path.join(folder, file));
  }
  const takes = made.map((m, index) => ({
    index, name: `Dancer ${index + 1}`, fps: m.fps, original: Float32Array.from(m.original), keypose: [Float32Array.from(m.keypose)], uniform: [Float32Array.from(m.uniform)],
  }));
  fs.writeFileSync(path.join(folder, 'stimuli.bin'), writeStimuli({ dimensions: [3], approach: 1, takes }));
  fs.writeFileSync(path.join(folder, 'study.json'), JSON.stringify({
    schemaVersion: 1, id: 'precomputed-demo', dimensions: [3], practice: false, attentionCheck: false, askWhatLookedAt: false,
    stimuli: { source: 'file', precomputed: 'stimuli.bin', takes: takes.map((t) => ({ name: t.name, file: `takes/${t.index + 1}/missing.bvh` })) },
  }));

  const server = await startStudyServer({ root: folder, port: PORT });
  const context = await browser.newContext();
  try {
    const participant = await context.newPage();
    const loaded = [];
    participant.on('requestfinished', (r) => loaded.push(r.sizes().then((s) => ({ where: new URL(r.url()).pathname, bytes: s.responseBodySize }))));
    await participant.goto(`${server.origin}/study.html?study=study.json`);
    await participant.waitForFunction(() => document.body.dataset.ready === 'true', null, { polling: 'raf', timeout: 60_000 });
    const seen = await participant.evaluate(() => ({
      readyMs: performance.now(), prepareMs: window.keyposeStudy.prepareMs,
      stimuli: [0, 1].map((take) => {
        const s = window.keyposeStudy.stimuli.sequence(take, 3);
        return { fps: s.fps, original: [...s.original], keypose: [...s.keypose], uniform: [...s.uniform] };
      }),
    }));
    const requests = await Promise.all(loaded);
    const bin = requests.filter((r) => r.where === '/stimuli.bin');
    console.log(`demo study prepared in the browser (pin): ready ${Math.round(demo.readyMs)} ms after navigation, stimuli made in ${Math.round(demo.prepareMs)} ms`);
    console.log(`precomputed folder (pin, demo arrays): ready ${Math.round(seen.readyMs)} ms after navigation, stimuli read in ${Math.round(seen.prepareMs)} ms, stimuli.bin ${bin[0]?.bytes} bytes of ${requests.reduce((n, r) => n + r.bytes, 0)} loaded in all`);
    // On the wire: the file and its chunked framing.
    expect(bin.map((r) => r.where)).toEqual(['/stimuli.bin']);
    expect(bin[0].bytes).toBeGreaterThanOrEqual(fs.statSync(path.join(folder, 'stimuli.bin')).size);
    expect(requests.filter((r) => r.where.startsWith('/takes/'))).toEqual([]);
    expect(seen.stimuli).toEqual(made);

    await participant.locator('#start-button').click();
    await participant.getByRole('button', { name: 'I agree — continue' }).click();
    await participant.getByRole('button', { name: 'Start' }).click();
    await expect(participant.locator('.ab-trial')).toBeVisible();
  } finally {
    await context.close();
    await server.close();
  }
});
