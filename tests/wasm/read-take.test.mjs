import assert from 'node:assert/strict';
import { test } from 'node:test';
import { dataFile, loadCore } from './load-core.mjs';

const noCompanion = new Uint8Array(0);

test('readTake maps a real Vicon C3D onto the 33-marker body', async (t) => {
  const bytes = dataFile(t, 'choreonet/c3d/1.c3d');
  if (!bytes) return;
  const core = await loadCore();
  const r = core.readTake(bytes, '1.c3d', noCompanion, {});
  assert.equal(r.ok, true, JSON.stringify(r.error));
  const take = r.take;
  assert.equal(take.format, 'c3d');
  assert.equal(take.fps, 80);
  assert.equal(take.frameCount, 4156);
  assert.equal(take.positions.constructor, Float32Array);
  assert.equal(take.positions.length, 4156 * 33 * 3);
  assert.equal(take.found.reduce((a, b) => a + b, 0), 33);
  assert.equal(take.sourceMarkerCount, 41);
  assert.equal(take.unit, 'mm');
  assert.equal(take.name, 'vskvskok2');
  assert.ok(take.positions.every(Number.isFinite));
  // Metres, Z up: the head markers are well above the ankles.
  const head = take.positions[2];      // LFHD z, frame 0
  const ankle = take.positions[3 * 23 + 2];  // RANK z, frame 0
  assert.ok(head > 1.2 && head < 2.2, `LFHD z ${head}`);
  assert.ok(ankle < 0.3, `RANK z ${ankle}`);
});

test('readTake reads an AMC with its ASF given as companion', async (t) => {
  const amc = dataFile(t, 'cmu-amc/05_02.amc');
  const asf = dataFile(t, 'cmu-amc/05.asf');
  if (!amc || !asf) return;
  const core = await loadCore();
  const r = core.readTake(amc, '05_02.amc', asf, {});
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.take.format, 'amc');
  assert.equal(r.take.fps, 120);
  assert.equal(r.take.frameCount, 1123);
  const alone = core.readTake(amc, '05_02.amc', noCompanion, {});
  assert.equal(alone.ok, false);
  assert.equal(alone.error.code, 'invalid_argument');
  assert.match(alone.error.message, /ASF/);
});

test('readTake errors arrive as {ok:false, error:{code, message}}', async () => {
  const core = await loadCore();
  const garbage = core.readTake(new TextEncoder().encode('not a mocap file'), 'x.c3d', noCompanion, {});
  assert.equal(garbage.ok, false);
  assert.equal(garbage.error.code, 'unsupported_format');
  assert.match(garbage.error.message, /C3D/);
  const unknown = core.readTake(new TextEncoder().encode('hello'), 'notes.txt', noCompanion, {});
  assert.equal(unknown.error.code, 'unsupported_format');
  const empty = core.readTake(new Uint8Array(0), 'empty.trc', noCompanion, {});
  assert.equal(empty.error.code, 'empty_input');
  const wrongType = core.readTake('bytes?', 'x.c3d', noCompanion, {});
  assert.equal(wrongType.error.code, 'invalid_argument');
  const noName = core.readTake(new Uint8Array(4), 42, noCompanion, {});
  assert.equal(noName.error.code, 'invalid_argument');
  const truncated = core.readTake(new TextEncoder().encode('HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n'), 'cut.bvh', noCompanion, {});
  assert.equal(truncated.ok, false);
  assert.equal(truncated.error.code, 'malformed_file');
  assert.match(truncated.error.message, /BVH/);
});

test('readTake refuses unlabelled markers with the file labels, opens them once assigned, and says when fps was assumed', async (t) => {
  const core = await loadCore();
  const dance = dataFile(t, 'conformance/Dance.c3d');
  if (dance) {
    const r = core.readTake(dance, 'Dance.c3d', noCompanion, {});
    assert.equal(r.ok, false);
    assert.equal(r.error.code, 'not_enough_data');
    assert.match(r.error.message, /40 markers are unlabelled/);
    assert.equal(r.error.labels.length, 40);
    assert.equal(r.error.labels[0], 'Channel101');
    // Hand-assigned body markers take the marker route (here only the four waist markers: the rest is said missing).
    const parts = { LFWT: 'Channel101', RFWT: 'Channel102', LBWT: 'Channel103', RBWT: 'Channel104' };
    const assigned = core.readTake(dance, 'Dance.c3d', noCompanion, { mapping: { parts } });
    assert.equal(assigned.ok, true, JSON.stringify(assigned.error));
    assert.equal(assigned.take.mapping.rig, 'hand-assigned markers');
    assert.equal(assigned.take.fpsAssumed, false);
  }
  const skeleton = dataFile(t, 'dance-with-melody/DANCE_C_2/skeletons.json');
  if (!skeleton) return;
  const r = core.readTake(skeleton, 'skeletons.json', noCompanion, {});
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.take.fpsAssumed, true);
  assert.ok(r.take.warnings.includes('skeleton JSON: no frame rate in the file; 25 fps assumed'), r.take.warnings.join('\n'));
});
