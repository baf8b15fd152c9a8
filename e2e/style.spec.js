// A choreographer asks who danced what: the Style tab builds the tensor model from the demo's first cycle
// (8 performers × 8 tasks), recognises every segment of the other cycles as a task and a person, shows a
// picked probe's scores and the confusion matrices, and with a performer left out and alien recognition on,
// declares that performer new.
import { expect, test } from '@playwright/test';
import path from 'node:path';
import { openApp, watchRequests } from './support/app.js';
import { screenshotDir } from './support/fixtures.js';

// The row of one segment in the segment table.
const segmentRow = (view, performer, cycle, task) => view.locator('.style-segments tbody tr')
  .filter({ has: view.page().locator('td.style-performer', { hasText: new RegExp(`^${performer}$`) }) })
  .filter({ has: view.page().locator('td:nth-child(2)', { hasText: new RegExp(`^${cycle}$`) }) })
  .filter({ has: view.page().locator('td:nth-child(3)', { hasText: new RegExp(`^${task}$`) }) });

test('the Style tab builds the model, recognises a probe of another cycle and shows the confusion', async ({ page, baseURL }) => {
  const outside = watchRequests(page, baseURL);
  const errors = await openApp(page);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.keyposes.size), { timeout: 30_000 }).toBe(8);

  await page.getByRole('button', { name: 'Style' }).click();
  const view = page.locator('#style-view');
  await expect(view).toBeVisible();
  await expect(page.locator('#stage')).toBeHidden();
  await expect(view).toHaveAttribute('data-state', 'idle');

  await view.getByRole('button', { name: 'Build the model' }).click();
  await expect(view).toHaveAttribute('data-state', 'ready', { timeout: 60_000 });
  await expect(view.locator('.style-status')).toContainText('model: 8 people × 8 tasks');
  const snap = await page.evaluate(() => window.keyposeStudio.style.snapshot());
  expect(snap.model.tasks).toEqual(['T1', 'T2', 'T3', 'T4', 'T5', 'T6', 'T7', 'T8']);
  expect(snap.probes).toBe(192);  // 8 performers × cycles 2-4 × 8 tasks
  await expect(view.locator('.style-segments tbody tr')).toHaveCount(snap.segments);
  await expect(view.locator('.style-segments tbody tr[data-role="train"]')).toHaveCount(64);

  // A probe from cycle 3: task and person recognised as they are, and the player jumps to its start.
  const row = segmentRow(view, 'Performer 2', 3, 'T4');
  await expect(row).toHaveCount(1);
  await row.click();
  await expect(row).toHaveAttribute('aria-selected', 'true');
  const picked = await page.evaluate(() => window.keyposeStudio.style.snapshot());
  expect(picked.pickedSegment).toMatchObject({ cycle: 2, task: 'T4', person: 'Performer 2', role: 'probe' });
  const taskVerdict = view.locator('.style-verdict[data-mode="task"]');
  const personVerdict = view.locator('.style-verdict[data-mode="person"]');
  await expect(taskVerdict).toHaveAttribute('data-predicted', 'T4');
  await expect(taskVerdict).toHaveAttribute('data-correct', 'true');
  await expect(taskVerdict.locator('.style-predicted')).toHaveText('T4');
  await expect(personVerdict).toHaveAttribute('data-predicted', 'Performer 2');
  await expect(personVerdict.locator('.style-predicted')).toHaveText('Performer 2');
  await expect(personVerdict.locator('.style-truth')).toHaveText('✓ truth Performer 2');
  await expect(view.locator('.style-bars').first().locator('.style-bar')).toHaveCount(8);
  await expect(view.locator('.style-bars').first().locator('.style-bar.predicted')).toHaveAttribute('data-label', 'T4');
  const fps = await page.evaluate(() => window.keyposeStudio.state.selectedTake.fps);
  expect(await page.evaluate(() => window.keyposeStudio.state.selectedTake.name)).toBe('Performer 2');
  expect(await page.evaluate(() => window.keyposeStudio.state.time)).toBeCloseTo(picked.pickedSegment.startFrame / fps, 3);

  // The confusion matrices over all 192 probes. Measured when written: tasks 192/192, people 173/192 (90.1 %).
  for (const [mode, least] of [['task', 0.95], ['person', 0.84]]) {
    const accuracy = view.locator(`.style-accuracy[data-mode="${mode}"]`);
    await expect(accuracy).toContainText('of 192 probes right');
    expect(Number(await accuracy.getAttribute('data-accuracy'))).toBeGreaterThanOrEqual(least);
    const matrix = view.locator(`.style-confusion-panel[data-mode="${mode}"] table`);
    await expect(matrix.locator('tbody tr')).toHaveCount(8);
    const counts = (await matrix.locator('tbody td').allTextContents()).map(Number);
    expect(counts.reduce((s, v) => s + v, 0)).toBe(192);
  }

  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  await page.screenshot({ path: path.join(screenshotDir, 'style.png') });

  // The picked performer left out of the model, alien recognition on: their probes are mostly declared new,
  // the picked one among them (measured when written: 29 of 32 at ε = 0.05; its task still T4).
  await view.locator('input[name="style-alien"]').check();
  await expect(view.locator('input[name="style-epsilon-person"]')).toBeEnabled();
  // Empty share fields: the core's shares, shown as placeholders (the method's 0.12 for tasks, 0.05 for people).
  await expect(view.locator('input[name="style-epsilon-task"]')).toHaveValue('');
  await expect(view.locator('input[name="style-epsilon-task"]')).toHaveAttribute('placeholder', '0.12');
  await expect(view.locator('input[name="style-epsilon-person"]')).toHaveAttribute('placeholder', '0.05');
  await view.locator('select[name="style-leave-out"]').selectOption('person:Performer 2');
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.style.snapshot()?.model.people.length), { timeout: 60_000 }).toBe(7);
  await expect(view).toHaveAttribute('data-state', 'ready');
  await expect(view.locator('.style-status')).toContainText('model: 7 people × 8 tasks');
  const alienRows = view.locator('.style-segments tbody tr[data-role="probe"]')
    .filter({ has: page.locator('td.style-performer', { hasText: /^Performer 2$/ }) });
  await expect(alienRows).toHaveCount(32);  // every cycle of the left-out performer is a probe
  expect(await alienRows.locator('td:nth-child(7).right').count()).toBeGreaterThanOrEqual(24);
  await expect(row).toHaveAttribute('aria-selected', 'true');
  await expect(personVerdict).toHaveAttribute('data-predicted', 'new');
  await expect(personVerdict.locator('.style-predicted')).toHaveText('new person');
  await expect(personVerdict.locator('.style-truth')).toHaveText('✓ truth Performer 2 (not in the model)');
  await expect(taskVerdict).toHaveAttribute('data-predicted', 'T4');
  await expect(view.locator('.style-confusion-panel[data-mode="person"] thead th').last()).toHaveText('new');
  await expect(view.locator('.style-confusion-panel[data-mode="person"] tbody th').last()).toHaveText('new');
  await page.screenshot({ path: test.info().outputPath('style-alien.png') });

  // A take recognised without its name (as a dropped new take would be): not in the model, no truth shown.
  await view.locator('input[name="style-alien"]').uncheck();
  await view.locator('select[name="style-leave-out"]').selectOption('');
  await view.locator('select[name="style-probe-only"]').selectOption({ label: 'Performer 8' });
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.style.snapshot().model.people.join()), { timeout: 60_000 })
    .toBe(['1', '2', '3', '4', '5', '6', '7'].map((i) => `Performer ${i}`).join());
  await expect(view).toHaveAttribute('data-state', 'ready');
  const unlabelled = segmentRow(view, 'Performer 8', 2, 'T6');
  await unlabelled.click();
  await expect(personVerdict.locator('.style-truth')).toHaveText('no truth');
  await expect(taskVerdict).toHaveAttribute('data-predicted', 'T6');

  // The demo's ground-truth keyposes instead of the extracted ones: the same protocol (core test: 192, 171 of 192).
  await view.locator('select[name="style-probe-only"]').selectOption('');
  await view.locator('select[name="style-keyposes"]').selectOption('truth');
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.style.snapshot().options.source), { timeout: 60_000 }).toBe('truth');
  await expect(view).toHaveAttribute('data-state', 'ready');
  const truthRun = await page.evaluate(() => window.keyposeStudio.style.snapshot());
  expect(truthRun.options.probeOnlyTakeId).toBeNull();
  expect(truthRun.model.people).toHaveLength(8);
  expect(truthRun.probes).toBe(192);
  expect(truthRun.accuracy.task).toBeGreaterThanOrEqual(0.97);
  expect(truthRun.accuracy.person).toBeGreaterThanOrEqual(0.84);

  expect(errors).toEqual([]);
  expect(outside).toEqual([]);
});
