import assert from 'node:assert/strict';
import { test } from 'node:test';
import fs from 'node:fs';
import { dataFile, loadCore } from './load-core.mjs';

const bodyModel = JSON.parse(fs.readFileSync(new URL('../../shared/body-model.json', import.meta.url)));

/** A TRC (mm) of `labels.length` markers over `frames` frames at 30 fps; position(f, m) in metres. */
function trcBytes(labels, frames, position) {
  const lines = [
    'PathFileType\t4\t(X/Y/Z)\tgenerated.trc',
    'DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames',
    `30\t30\t${frames}\t${labels.length}\tmm\t30\t1\t${frames}`,
    ['Frame#', 'Time', ...labels.flatMap((l) => [l, '', ''])].join('\t'),
    ['', '', ...labels.flatMap((_, i) => [`X${i + 1}`, `Y${i + 1}`, `Z${i + 1}`])].join('\t'),
    '',
  ];
  for (let f = 0; f < frames; ++f) lines.push([f + 1, (f / 30).toFixed(4), ...labels.flatMap((_, m) => position(f, m).map((v) => (1000 * v).toFixed(2)))].join('\t'));
  return new TextEncoder().encode(lines.join('\n') + '\n');
}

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

test('readTake opens unlabelled segment clusters as a guess, refuses unlabelled markers it cannot place with the file labels and any unsure guess, opens them once assigned, and says when fps was assumed', async (t) => {
  const core = await loadCore();
  const dance = dataFile(t, 'conformance/Dance.c3d');
  if (dance) {
    const r = core.readTake(dance, 'Dance.c3d', noCompanion, {});
    assert.equal(r.ok, true, JSON.stringify(r.error));
    assert.equal(r.take.mapping.rig, 'unlabelled marker clusters (a guess)');
    assert.equal(r.take.found.reduce((a, b) => a + b, 0), 33);
    assert.ok(r.take.mapping.confidence.every((c) => c < 0.8), 'shown as unsure: the mapping dialog opens');
    // Hand-assigned body markers take the marker route (here only the four waist markers: the rest is said missing).
    const parts = { LFWT: 'Channel101', RFWT: 'Channel102', LBWT: 'Channel103', RBWT: 'Channel104' };
    const assigned = core.readTake(dance, 'Dance.c3d', noCompanion, { mapping: { parts } });
    assert.equal(assigned.ok, true, JSON.stringify(assigned.error));
    assert.equal(assigned.take.mapping.rig, 'hand-assigned markers');
    assert.equal(assigned.take.fpsAssumed, false);
  }
  // Twelve numbered markers standing still: too few to label by their places or as clusters.
  const rest = bodyModel.markers.slice(0, 12);
  const few = trcBytes(rest.map((_, i) => `Channel${101 + i}`), 30, (f, m) => rest[m].rest);
  const refused = core.readTake(few, 'few.trc', noCompanion, {});
  assert.equal(refused.ok, false);
  assert.equal(refused.error.code, 'not_enough_data');
  assert.match(refused.error.message, /12 markers are unlabelled/);
  assert.equal(refused.error.labels.length, 12);
  assert.equal(refused.error.labels[0], 'Channel101');
  assert.equal(refused.error.guess, undefined, 'too few markers for a guess');
  // The upper body's 24 markers, standing still: a guess by their places too unsure to open by, and no
  // standing body of clusters (0.7 m tall); the guess travels with the refusal to start the assignment.
  const upper = bodyModel.markers.slice(0, 24);
  const half = trcBytes(upper.map((_, i) => `Channel${101 + i}`), 30, (f, m) => upper[m].rest);
  const unsure = core.readTake(half, 'upper.trc', noCompanion, {});
  assert.equal(unsure.ok, false);
  assert.match(unsure.error.message, /too unsure/);
  const guessed = Object.entries(unsure.error.guess.parts);
  assert.ok(guessed.length >= 12, `${guessed.length} body markers guessed`);
  for (const [marker, label] of guessed) {
    assert.ok(bodyModel.markers.some((m) => m.name === marker), marker);
    assert.ok(upper.some((_, i) => label === `Channel${101 + i}`), label);
    assert.ok(unsure.error.guess.confidence[marker] > 0 && unsure.error.guess.confidence[marker] < 0.8, `${marker} shown as unsure`);
  }
  const skeleton = dataFile(t, 'dance-with-melody/DANCE_C_2/skeletons.json');
  if (!skeleton) return;
  const r = core.readTake(skeleton, 'skeletons.json', noCompanion, {});
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.take.fpsAssumed, true);
  assert.ok(r.take.warnings.includes('skeleton JSON: no frame rate in the file; 25 fps assumed'), r.take.warnings.join('\n'));
});
