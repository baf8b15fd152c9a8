import assert from 'node:assert/strict';
import { test } from 'node:test';
import { rigName } from '../../web/src/ui/rig-name.js';

test("the core's generic rig names become the app's messages; a set's or rig's own name stays a name", () => {
  assert.deepEqual(rigName('unlabelled marker clusters (a guess)'), { key: 'rigs:rigName.unlabelledClusters', values: {} });
  assert.deepEqual(rigName('hand-assigned markers'), { key: 'rigs:rigName.handAssigned', values: {} });
  assert.deepEqual(rigName('Plug-in Gait markers'), { key: 'rigs:rigName.markerSet', values: { set: 'Plug-in Gait' } });
  assert.equal(rigName('Mixamo'), 'Mixamo');
});
