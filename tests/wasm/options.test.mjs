// The bindings' option reader (js_convert.h OptionReader): a wrong type or an out-of-range value is an
// invalid_argument error that names the function, the option and what it got; nothing silently falls back.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadCore } from './load-core.mjs';

let demo = null;
async function demoPerformer() {
  const core = await loadCore();
  demo ??= core.synthesizeDemo({ performers: 1, cycles: 2, music: false });
  assert.equal(demo.ok, true, JSON.stringify(demo.error));
  return { core, p: demo.performers[0], beats: demo.beats.times };
}

function assertRefused(result, message) {
  assert.equal(result.ok, false, `accepted, expected: ${message}`);
  assert.equal(result.error.code, 'invalid_argument');
  assert.equal(result.error.message, message);
}

test('extractKeyposes refuses a threshold of the wrong type or range, naming the option and the value', async () => {
  const { core, p, beats } = await demoPerformer();
  const extract = (options) => core.extractKeyposes(p.positions, p.fps, beats, options);
  assertRefused(extract({ globalPrime: '3' }), 'extractKeyposes: option globalPrime must be a number, got string "3"');
  assertRefused(extract({ weights: 'Mass' }), 'extractKeyposes: option weights must be one of "uniform", "mass", got "Mass"');
  assertRefused(extract({ weights: 1 }), 'extractKeyposes: option weights must be one of "uniform", "mass", got 1');
  assertRefused(extract({ localDistanceS: -0.1 }), 'extractKeyposes: option localDistanceS must be at least 0, got -0.1');
  assertRefused(extract({ localHeight: NaN }), 'extractKeyposes: option localHeight must be at least 0, got NaN');
  assertRefused(extract({ globalIntervalS: null }), 'extractKeyposes: option globalIntervalS must be a number, got null');
  assertRefused(extract('fast'), 'extractKeyposes: options must be an object, got string "fast"');
  assertRefused(extract([2.5]), 'extractKeyposes: options must be an object, got an array');
});

test('extractKeyposes reads the options it accepts: mass weights change the energy, absent ones are the defaults', async () => {
  const { core, p, beats } = await demoPerformer();
  const uniform = core.extractKeyposes(p.positions, p.fps, beats, {});
  const mass = core.extractKeyposes(p.positions, p.fps, beats, { weights: 'mass' });
  const defaults = core.extractKeyposes(p.positions, p.fps, beats, core.coreDefaults().keypose);
  assert.equal(mass.ok, true, JSON.stringify(mass.error));
  assert.notDeepEqual(Array.from(mass.energy.local), Array.from(uniform.energy.local), 'weights: "mass" was ignored');
  assert.deepEqual(Array.from(defaults.candidates.global), Array.from(uniform.candidates.global));
  assert.deepEqual(defaults.keyposes, uniform.keyposes);
});

test('sweepThresholds refuses threshold lists that are not lists of non-negative numbers', async () => {
  const { core, p, beats } = await demoPerformer();
  const reference = new Float64Array([1, 2]);
  const sweep = (options) => core.sweepThresholds(p.positions, p.fps, beats, reference, options);
  assertRefused(sweep({ primes: 2.5 }), 'sweepThresholds: option primes must be an array of numbers, got 2.5');
  assertRefused(sweep({ heightsAtBasePrime: [1, -2] }), 'sweepThresholds: option heightsAtBasePrime[1] must be at least 0, got -2');
  assertRefused(sweep({ heights: [1, '2'] }), 'sweepThresholds: option heights[1] must be a number, got string "2"');
  assertRefused(sweep({ toleranceS: '0.1' }), 'sweepThresholds: option toleranceS must be a number, got string "0.1"');
  assertRefused(sweep({ globalPrime: true }), 'sweepThresholds: option globalPrime must be a number, got boolean true');
  const one = sweep({ primes: [2.5], heights: [4.8], heightsAtBasePrime: [] });
  assert.equal(one.ok, true, JSON.stringify(one.error));
  assert.equal(one.rows.length, 1);
});

test('trackBeats refuses a tempo option of the wrong type or a non-positive tempo', async () => {
  const core = await loadCore();
  const samples = new Float32Array(22050);
  assertRefused(core.trackBeats(samples, 22050, { minBpm: '60' }), 'trackBeats: option minBpm must be a number, got string "60"');
  assertRefused(core.trackBeats(samples, 22050, { priorBpm: 0 }), 'trackBeats: option priorBpm must be above 0, got 0');
  assertRefused(core.trackBeats(samples, 22050, { maxBpm: Infinity }), 'trackBeats: option maxBpm must be above 0, got Infinity');
});

test('synthesizeDemo refuses counts that are not whole numbers and flags that are not booleans', async () => {
  const core = await loadCore();
  assertRefused(core.synthesizeDemo({ performers: 2.5 }), 'synthesizeDemo: option performers must be a whole number, got 2.5');
  assertRefused(core.synthesizeDemo({ cycles: '4' }), 'synthesizeDemo: option cycles must be a whole number, got string "4"');
  assertRefused(core.synthesizeDemo({ keyposesPerCycle: 0 }), 'synthesizeDemo: option keyposesPerCycle must be at least 1, got 0');
  assertRefused(core.synthesizeDemo({ music: 'no' }), 'synthesizeDemo: option music must be true or false, got string "no"');
  assertRefused(core.synthesizeDemo({ seed: -1 }), 'synthesizeDemo: option seed must be between 0 and 9007199254740991, got -1');
  assertRefused(core.synthesizeDemo({ fps: 0 }), 'synthesizeDemo: option fps must be above 0, got 0');
  assertRefused(core.synthesizeDemo(7), 'synthesizeDemo: options must be an object, got 7');
});

test('lowDim refuses an approach other than 1 or 2 and a take name that is not a string', async () => {
  const { core, p } = await demoPerformer();
  const take = { positions: p.positions, fps: p.fps, keyposeFrames: Int32Array.from([10, 40, 70, 100]) };
  const dims = Int32Array.from([1, 2]);
  assertRefused(core.lowDim({ takes: [take], dims, approach: 3 }), 'lowDim: option approach must be between 1 and 2, got 3');
  assertRefused(core.lowDim({ takes: [take], dims, approach: '1' }), 'lowDim: option approach must be a whole number, got string "1"');
  assertRefused(core.lowDim({ takes: [{ ...take, name: 42 }], dims, approach: 1 }), 'lowDim: takes[0]: option name must be a string, got 42');
});

test('recognizeStyle refuses options of the wrong type, naming the option (nested ones with their parent)', async () => {
  const { core, p } = await demoPerformer();
  const truth = JSON.parse(demo.truthJson).performers[0];
  const takes = [{ positions: p.positions, fps: p.fps, keyposeFrames: Int32Array.from(truth.keyposes.frames), person: 'A' }];
  const recognize = (options) => core.recognizeStyle({ takes, ...options });
  assertRefused(recognize({ alien: 'yes' }), 'recognizeStyle: option alien must be true or false, got string "yes"');
  assertRefused(recognize({ epsilon: '0.1' }), 'recognizeStyle: option epsilon must be a number, got string "0.1"');
  assertRefused(recognize({ epsilon: { task: '0.1' } }), 'recognizeStyle: epsilon: option task must be a number, got string "0.1"');
  assertRefused(recognize({ leaveOut: { person: 3 } }), 'recognizeStyle: leaveOut: option person must be a string, got 3');
  assertRefused(recognize({ trainCycle: 0.5 }), 'recognizeStyle: option trainCycle must be a whole number, got 0.5');
});
