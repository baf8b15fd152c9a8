// Any humanoid file opens as a dancer: the ten rig conventions of ../shared/data/rigs (BVH of six rigs, FBX and
// GLB through three.js, two C3D marker sets), each upright and of human height; a take without music gets
// keyposes from its own motion; a rig the mapper is unsure of is fixed by hand, and the fix is remembered;
// marker-cluster sets open, unlabelled markers are labelled by their places as a guess to confirm (or, too few
// to guess from, assigned by hand), and the height can be typed over.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';
import { dropFiles, openApp, takeRows } from './support/app.js';
import { c3dFile } from './support/c3d-fixture.js';
import { englishLeft } from './support/english-left.js';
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
  // A dance that seldom stops gets few energy keyposes: the user is told once, and pointed to the optimal selection.
  const counts = await page.evaluate(() => {
    const s = window.keyposeStudio.state, take = s.takes[0];
    return { keyposes: s.keyposes.get(take.id).keyposes.length, beats: s.beatsFor(take).times.filter((t) => t <= take.durationS).length };
  });
  const hint = page.locator('#status').getByText('seldom comes to a stop');
  if (counts.beats >= 8 && counts.keyposes * 4 < counts.beats) {
    await expect(hint).toHaveCount(1);
    await page.locator('#keypose-method-select').selectOption('optimal');
    await page.locator('#keypose-count').fill(String(Math.round(counts.beats / 4)));
    await page.locator('#keypose-count').dispatchEvent('change');
    await expect.poll(() => page.evaluate(() => {
      const s = window.keyposeStudio.state;
      return s.keyposes.get(s.takes[0].id)?.keyposes.length ?? 0;
    }), { timeout: 60_000 }).toBeGreaterThan(counts.keyposes);
  } else {
    await expect(hint).toHaveCount(0);
  }
  console.log(`gangnam: ${counts.keyposes} energy keyposes over ${counts.beats} beats`);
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

test('marker-cluster C3Ds open: OptiTrack Skeleton clusters in full, a lower-body cluster set saying what it lacks, unlabelled PhoeniX clusters as a guess, rates as people say them', async ({ page }) => {
  const optitrack = requireData(test, 'conformance/mocap36.c3d');
  const legs = requireData(test, 'conformance/Eb015pi.c3d');
  const phoenix = requireData(test, 'conformance/Dance.c3d');
  await openApp(page);
  await dropFiles(page, [{ name: 'mocap36.c3d', bytes: fs.readFileSync(optitrack) }]);
  await waitForTake(page, 1);
  await dropFiles(page, [{ name: 'Eb015pi.c3d', bytes: fs.readFileSync(legs) }]);
  await waitForTake(page, 2);
  // Unlabelled Channel101… markers in rigid segment clusters: opened as a guess, the mapping dialog open to confirm.
  await dropFiles(page, [{ name: 'Dance.c3d', bytes: fs.readFileSync(phoenix) }]);
  const dialog = page.locator('dialog[open]');
  await expect(dialog).toBeVisible({ timeout: 60_000 });
  // Each body marker says which of the file's markers it is made from (here a head cluster's centre).
  await expect(dialog.locator('select[name="LFHD"]').locator('option').first()).toHaveText(/^Channel\d+(, Channel\d+)+ \(head cluster\)$/);
  await waitForTake(page, 3);
  const takes = await page.evaluate(() => window.keyposeStudio.state.takes.map((t) => ({
    rig: t.mapping.rig, found: t.found.reduce((a, b) => a + b, 0), height: t.mapping.heightM, unavailable: t.mapping.analysesUnavailable.join('; '),
  })));
  expect(takes[0]).toMatchObject({ rig: 'OptiTrack Skeleton clusters', found: 33 });
  expect(takes[1]).toMatchObject({ rig: 'segment marker clusters', found: 15 });
  expect(takes[2]).toMatchObject({ rig: 'unlabelled marker clusters (a guess)', found: 33 });
  expect(takes[1].unavailable).toContain('normalisation by the trunk');
  for (const t of takes) expect(t.height).toBeGreaterThan(1.0);
  const rows = await takeRows(page);
  expect(rows[0]).toContain('100 fps');
  expect(rows[1]).toContain('50 fps');
  expect(rows[2]).toContain('65.05 fps');  // PhoeniX's rate, as 29.97 fps is said
  expect(rows.slice(0, 2).join(' ')).not.toMatch(/\d\.\d\d fps/);
  const messages = await page.evaluate(() => window.keyposeStudio.state.messages.map((m) => window.keyposeStudio.messageText(m.text)));
  expect(messages.some((m) => /^mocap36\.c3d: C3D, rig recognised as OptiTrack Skeleton clusters, 33\/33 body markers, \d\.\d\d m tall/.test(m))).toBe(true);
  // One line per file: the partial set says what is missing and what cannot run in its summary.
  const eb = messages.filter((m) => m.startsWith('Eb015pi.c3d:'));
  expect(eb).toHaveLength(1);
  expect(eb[0]).toMatch(/15\/33 body markers.*a partial marker set: missing .*not available: normalisation by the trunk/);
});

/** A C3D of the body model's rest pose (mm) whose markers are only numbered: Channel101… */
function unlabelledC3d() {
  const markers = JSON.parse(fs.readFileSync(new URL('../shared/body-model.json', import.meta.url))).markers;
  const labels = markers.map((_, i) => `Channel${101 + i}`);
  return { markers, labels, bytes: c3dFile({ labels, frames: 50, rate: 50, positions: (f, m) => markers[m].rest.map((v, k) => 1000 * v + (k === 0 ? 5 * f : 0)) }) };
}

test('unlabelled markers are labelled by their places on the body as a guess, the dialog opens to confirm it, and the confirmation is remembered', async ({ page }) => {
  const { markers, labels, bytes } = unlabelledC3d();
  await openApp(page);
  await dropFiles(page, [{ name: 'unlabelled.c3d', bytes }]);
  const dialog = page.locator('dialog[open]');
  await expect(dialog).toBeVisible({ timeout: 60_000 });
  const opened = () => page.evaluate(() => window.keyposeStudio.state.takes.filter((t) => t.fileName === 'unlabelled.c3d')
    .map((t) => ({ rig: t.mapping.rig, found: t.found.reduce((a, b) => a + b, 0), unsure: t.mapping.confidence.every((c) => c > 0 && c < 0.8) })));
  // The guess opened the take already; every body marker is given its marker, each shown as unsure.
  expect(await opened()).toEqual([{ rig: 'markers labelled by their places (a guess)', found: 33, unsure: true }]);
  for (const [i, m] of markers.entries()) await expect(dialog.locator(`select[name="${m.name}"]`)).toHaveValue(labels[i]);
  await expect(dialog.locator('td.unsure')).toHaveCount(33);
  await dialog.getByRole('button', { name: 'Apply' }).click();
  await expect.poll(opened, { timeout: 60_000 }).toEqual([{ rig: 'hand-assigned markers', found: 33, unsure: false }]);

  await page.reload();
  await expect(page.locator('body')).toHaveAttribute('data-ready', 'true');
  await dropFiles(page, [{ name: 'unlabelled.c3d', bytes }]);
  await expect.poll(opened, { timeout: 60_000 }).toEqual([{ rig: 'hand-assigned markers', found: 33, unsure: false }]);
  await expect(page.locator('dialog[open]')).toHaveCount(0);
});

test('markers too few to label by their places are refused with the reason and assigned by hand in the dialog', async ({ page }) => {
  const markers = JSON.parse(fs.readFileSync(new URL('../shared/body-model.json', import.meta.url))).markers.slice(0, 12);
  const labels = markers.map((_, i) => `Channel${101 + i}`);
  const bytes = c3dFile({ labels, frames: 50, rate: 50, positions: (f, m) => markers[m].rest.map((v, k) => 1000 * v + (k === 0 ? 5 * f : 0)) });
  await openApp(page);
  await dropFiles(page, [{ name: 'few.c3d', bytes }]);
  const dialog = page.locator('dialog[open]');
  await expect(dialog).toBeVisible({ timeout: 60_000 });
  await expect(page.locator('#status')).toContainText('markers are unlabelled');
  await expect(dialog.locator('.mapping-assign-intro')).toContainText('no names that say where they are on the body');
});

test('a refused unlabelled set opens the assignment dialog started from the core\'s unsure guess, which Apply takes as the fix', async ({ page }) => {
  const upper = JSON.parse(fs.readFileSync(new URL('../shared/body-model.json', import.meta.url))).markers.slice(0, 24);
  const labels = upper.map((_, i) => `Channel${101 + i}`);
  const bytes = c3dFile({ labels, frames: 50, rate: 50, positions: (f, m) => upper[m].rest.map((v) => 1000 * v) });
  await openApp(page);
  await dropFiles(page, [{ name: 'upper.c3d', bytes }]);
  const dialog = page.locator('dialog[open]');
  await expect(dialog.locator('.mapping-assign-intro')).toBeVisible({ timeout: 60_000 });
  await expect(page.locator('#status')).toContainText('too unsure');
  // The guess fills the lists: the head's markers are where the rest pose has them, each shown as unsure.
  for (const [i, m] of upper.slice(0, 4).entries()) await expect(dialog.locator(`select[name="${m.name}"]`)).toHaveValue(labels[i]);
  expect(await dialog.locator('td.unsure').count()).toBeGreaterThanOrEqual(12);
  await dialog.getByRole('button', { name: 'Apply' }).click();
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.takes.filter((t) => t.fileName === 'upper.c3d').map((t) => t.mapping.rig)), { timeout: 60_000 })
    .toEqual(['hand-assigned markers']);
});

test('the height found from the proportions is shown in the mapping dialog and can be typed over', async ({ page }) => {
  const file = requireData(test, 'rigs/bvh_mixamo_gangnam_style.bvh');
  await openApp(page);
  await dropFiles(page, [{ name: 'gangnam.bvh', bytes: fs.readFileSync(file) }]);
  await waitForTake(page, 1);
  const height = () => page.evaluate(() => window.keyposeStudio.state.takes[0]?.mapping.heightM);
  const found = await height();
  await page.locator('#take-list .mapping-button').first().click();
  const dialog = page.locator('dialog[open]');
  const input = dialog.getByRole('spinbutton', { name: 'Height (m)' });
  await expect(input).toHaveValue(found.toFixed(2));
  await input.fill('0.2');
  await dialog.getByRole('button', { name: 'Apply' }).click();
  await expect(dialog.locator('.mapping-status')).toContainText('between 0.5 and 2.5 m');
  await input.fill('1.50');
  await dialog.getByRole('button', { name: 'Apply' }).click();
  await expect.poll(height, { timeout: 60_000 }).toBeCloseTo(1.5, 2);
  await expect.poll(() => page.evaluate(() => window.keyposeStudio.state.takes.length)).toBe(1);
});

test('in Japanese, the height field and the marker assignment have no English left', async ({ page }) => {
  const file = requireData(test, 'rigs/bvh_mixamo_gangnam_style.bvh');
  await page.addInitScript(() => localStorage.setItem('keypose.language', 'ja'));
  await openApp(page);
  await dropFiles(page, [{ name: 'gangnam.bvh', bytes: fs.readFileSync(file) }]);
  await waitForTake(page, 1);
  expect((await takeRows(page))[0]).toMatch(/\d+(\.\d+)? fps/);
  await page.locator('#take-list .mapping-button').first().click();
  await expect(page.locator('dialog[open] .mapping-height')).toBeVisible();
  expect(await englishLeft(page, { rootSelector: 'dialog[open] .mapping-height' })).toEqual([]);
  await page.locator('dialog[open]').evaluate((d) => d.close());
  const few = JSON.parse(fs.readFileSync(new URL('../shared/body-model.json', import.meta.url))).markers.slice(0, 12);
  const fewBytes = c3dFile({ labels: few.map((_, i) => `Channel${101 + i}`), frames: 50, rate: 50, positions: (f, m) => few[m].rest.map((v) => 1000 * v) });
  await dropFiles(page, [{ name: 'few.c3d', bytes: fewBytes }]);
  await expect(page.locator('dialog[open] .mapping-assign-intro')).toBeVisible({ timeout: 60_000 });
  expect(await englishLeft(page, { rootSelector: 'dialog[open] .mapping-assign-intro', allowed: ['LFWT', 'RFWT', 'LBWT', 'RBWT'] })).toEqual([]);
  await page.locator('dialog[open]').evaluate((d) => d.close());
  // The core's generic rig name (unlabelled marker clusters) is the app's words, in Japanese too.
  const phoenix = dataFile('conformance/Dance.c3d');
  if (phoenix) {
    await dropFiles(page, [{ name: 'Dance.c3d', bytes: fs.readFileSync(phoenix) }]);
    await expect(page.locator('dialog[open] > p').first()).toContainText('ラベルのないマーカーのクラスター', { timeout: 60_000 });
    expect(await englishLeft(page, { rootSelector: 'dialog[open] > p' })).toEqual([]);
  }
});
