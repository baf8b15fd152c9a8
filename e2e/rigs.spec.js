// Any humanoid file opens as a dancer: the ten rig conventions of ../shared/data/rigs (BVH of six rigs, FBX and
// GLB through three.js, two C3D marker sets), each upright and of human height; a take without music gets
// keyposes from its own motion; a rig the mapper is unsure of is fixed by hand, and the fix is remembered.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import { dropFiles, openApp } from './support/app.js';
import { dataFile, requireData } from './support/fixtures.js';

const RIGS = [
  'bvh_mixamo_gangnam_style.bvh', 'bvh_daz_cmu_60_10_salsa.bvh', 'bvh_makehuman_legacy_zombiewalk.bvh',
  'bvh_unity_humanoid_shadermotion_test.bvh', 'bvh_xsens_chest4_ammr_S01_Trial02.bvh', 'bvh_zed_uppercase_skeletons.bvh',
  'fbx_mixamo_samba.fbx', 'glb_michelle.glb', 'c3d_vicon_subjectprefix_sub_labels.c3d', 'c3d_qualisys_isb_labels_adl_gait.c3d',
];

const takeCount = (page) => page.evaluate(() => window.keyposeStudio.state.takes.length);

/** Waits for the n-th take, answering the animation chooser (the default) and closing a mapping dialog. */
async function waitForTake(page, n) {
  await expect.poll(async () => {
    const dialog = page.locator('dialog[open]');
    if (await dialog.count()) {
      const open = dialog.getByRole('button', { name: 'Open' });
      if (await open.count()) await open.click();
      else await dialog.getByRole('button', { name: 'Close' }).click();
    }
    return takeCount(page);
  }, { timeout: 120_000, intervals: [250] }).toBe(n);
}

test('every rig file opens upright, of human height, with a message saying what it is', async ({ page }) => {
  test.setTimeout(300_000);
  requireData(test, 'rigs/SOURCE.txt');
  await openApp(page);
  const summaries = [];
  for (const [i, name] of RIGS.entries()) {
    await dropFiles(page, [{ name, bytes: fs.readFileSync(dataFile(`rigs/${name}`)) }]);
    await waitForTake(page, i + 1);
    summaries.push(...await page.evaluate(() => window.keyposeStudio.state.messages.map((m) => window.keyposeStudio.messageText(m.text))));
  }
  const names = JSON.parse(fs.readFileSync(new URL('../shared/body-model.json', import.meta.url))).markers.map((m) => m.name);
  const index = ['LFHD', 'RFHD', 'LANK', 'RANK'].map((n) => names.indexOf(n));
  const takes = await page.evaluate(([lf, rf, la, ra]) => window.keyposeStudio.state.takes.map((t) => {
    const z = (m, f) => t.positions[f * 99 + 3 * m + 2];
    let up = 0;
    for (let f = 0; f < t.frameCount; f++) up += z(lf, f) + z(rf, f) > z(la, f) + z(ra, f) ? 1 : 0;
    return { file: t.fileName, height: t.mapping?.heightM, upright: up / t.frameCount, finite: t.positions.every(Number.isFinite) };
  }), index);
  for (const t of takes) {
    expect(t.finite, t.file).toBe(true);
    expect(t.height, t.file).toBeGreaterThanOrEqual(1.0);
    expect(t.height, t.file).toBeLessThanOrEqual(2.2);
    expect(t.upright, t.file).toBeGreaterThan(0.9);
  }
  expect(takes.map((t) => t.file)).toEqual(RIGS);
  expect(summaries.some((s) => /bvh_mixamo_gangnam_style\.bvh: BVH, rig recognised as Mixamo, 3\d\/33 body markers, \d\.\d\d m tall/.test(s))).toBe(true);
  expect(summaries.some((s) => /glb_michelle\.glb: GLB \(animation/.test(s))).toBe(true);
});

test('a take without music shows keyposes from its own motion, labelled so', async ({ page }) => {
  const file = requireData(test, 'rigs/bvh_mixamo_gangnam_style.bvh');  // 12 s of dance, no music
  await openApp(page);
  await dropFiles(page, [{ name: 'gangnam.bvh', bytes: fs.readFileSync(file) }]);
  await waitForTake(page, 1);
  await expect.poll(() => page.evaluate(() => {
    const s = window.keyposeStudio.state;
    return s.keyposes.get(s.takes[0].id)?.keyposes.length ?? 0;
  }), { timeout: 60_000 }).toBeGreaterThan(0);
  const shown = await page.evaluate(() => {
    const s = window.keyposeStudio.state;
    return { source: s.beats?.source, music: s.music, curve: window.keyposeStudio.timeline.curve?.label };
  });
  expect(shown).toEqual({ source: 'motion', music: null, curve: 'studio:timeline.motionEnergy' });  // the lane's legend, by key
  await expect(page.locator('#beat-info')).toContainText('from the motion (no music)');
});

test('a rig with a joint renamed beyond recognition is fixed by hand, and a reload remembers the fix', async ({ page }) => {
  const file = requireData(test, 'rigs/bvh_mixamo_gangnam_style.bvh');
  const text = fs.readFileSync(file, 'utf8').replaceAll('mixamorig:LeftForeArm', 'qx_17');
  const bytes = Buffer.from(text);
  await openApp(page);
  await dropFiles(page, [{ name: 'renamed.bvh', bytes }]);
  // The mapper placed the left elbow by the hierarchy only: the dialog opens and says so.
  const dialog = page.locator('dialog[open]');
  await expect(dialog).toBeVisible({ timeout: 60_000 });
  await expect(dialog.locator('tr', { hasText: 'left elbow' }).locator('td.unsure')).toHaveCount(1);
  await dialog.getByRole('combobox', { name: 'left elbow', exact: true }).selectOption('qx_17');
  await dialog.getByRole('button', { name: 'Apply' }).click();
  const elbow = () => page.evaluate(() => {
    const t = window.keyposeStudio.state.takes.find((x) => x.fileName === 'renamed.bvh');
    if (!t) return null;
    const i = t.mapping.parts.indexOf('left elbow');
    return { source: t.mapping.sources[i], confidence: t.mapping.confidence[i] };
  });
  await expect.poll(elbow, { timeout: 60_000 }).toEqual({ source: 'qx_17', confidence: 1 });

  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  await dropFiles(page, [{ name: 'renamed.bvh', bytes }]);
  await expect.poll(elbow, { timeout: 60_000 }).toEqual({ source: 'qx_17', confidence: 1 });
  await expect(page.locator('dialog[open]')).toHaveCount(0);
  await expect(page.locator('#status')).toContainText('your mapping for this rig was applied');
});

test('takes can be renamed in the list', async ({ page }) => {
  const file = requireData(test, 'rigs/bvh_xsens_chest4_ammr_S01_Trial02.bvh');
  await openApp(page);
  await dropFiles(page, [{ name: 'skeletons.bvh', bytes: fs.readFileSync(file) }]);
  await waitForTake(page, 1);
  await page.locator('#take-list .take-name').first().dblclick();
  const input = page.locator('#take-list input.take-rename');
  await input.fill('Anna, trial 2');
  await input.press('Enter');
  await expect(page.locator('#take-list .take-name').first()).toHaveText('Anna, trial 2');
});
