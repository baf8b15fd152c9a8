import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadCore } from './load-core.mjs';

test('extractKeyposes with method optimal: as many keyposes as the energy method, or count K, or a budget', async () => {
  const core = await loadCore();
  const demo = core.synthesizeDemo({ performers: 1, cycles: 2 });
  const p = demo.performers[0];
  const energy = core.extractKeyposes(p.positions, p.fps, demo.beats.times, {});
  assert.equal(energy.method, 'energy');
  assert.equal(energy.keyposes.length, JSON.parse(demo.truthJson).performers[0].keyposes.frames.length);
  const optimal = core.extractKeyposes(p.positions, p.fps, demo.beats.times, { method: 'optimal' });
  assert.equal(optimal.ok, true, JSON.stringify(optimal.error));
  assert.equal(optimal.method, 'optimal');
  assert.equal(optimal.keyposes.length, energy.keyposes.length);
  assert.ok(optimal.keyposes.every((k) => k.source === 'optimal'));
  assert.equal(optimal.energy.global.length, p.frameCount);  // the curves stay for the timeline
  const five = core.extractKeyposes(p.positions, p.fps, demo.beats.times, { method: 'optimal', count: 5 });
  assert.equal(five.keyposes.length, 5);
  assert.ok(five.optimalRmsMm > optimal.optimalRmsMm);
  const budget = core.extractKeyposes(p.positions, p.fps, demo.beats.times, { method: 'optimal', budgetMm: five.optimalRmsMm });
  // The fewest keyposes at most max_gap_beats (8) apart that meet the budget: within it, and more than none.
  assert.equal(budget.ok, true, JSON.stringify(budget.error));
  assert.ok(budget.optimalRmsMm <= five.optimalRmsMm + 1e-9);
  assert.ok(budget.keyposes.length >= 1 && budget.keyposes.length <= optimal.keyposes.length);
  const bad = core.extractKeyposes(p.positions, p.fps, demo.beats.times, { method: 'optimal', count: -2 });
  assert.equal(bad.ok, false);
  assert.equal(bad.error.code, 'invalid_argument');
});
