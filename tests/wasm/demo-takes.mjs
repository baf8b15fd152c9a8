// The demo's performers as lowDim takes, each with the demo's true keypose frames (shared by the lowDim tests).
import assert from 'node:assert/strict';
import { loadCore } from './load-core.mjs';

export async function demoTakes(performers = 3) {
  const core = await loadCore();
  const demo = core.synthesizeDemo({ performers, cycles: 3 });
  assert.equal(demo.ok, true, JSON.stringify(demo.error));
  const truth = JSON.parse(demo.truthJson).performers;
  const takes = demo.performers.map((p, i) => ({
    name: `performer ${i + 1}`, positions: p.positions, fps: p.fps, keyposeFrames: Int32Array.from(truth[i].keyposes.frames),
  }));
  return { core, takes };
}
