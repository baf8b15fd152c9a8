import assert from 'node:assert/strict';
import { test } from 'node:test';
import './support/aliases.mjs';

const { writeStimuli, readStimuli, precomputedStimulusSet } = await import('../../web/src/study/precomputed-stimuli.js');
const { stimulusSet } = await import('../../web/src/study/stimulus-set.js');
const { parseStudyConfig } = await import('../../web/src/study/study-config.js');

// Arrays shaped like lowDim's (#frames·99), with values that are not round in Float32 and a negative zero.
const motion = (frames, seed) => Float32Array.from({ length: frames * 99 }, (_, i) => (i === 5 ? -0 : Math.sin(seed * 7.31 + i * 0.173) * 1.7));
const takes = [
  { index: 0, name: 'Waltz', fps: 25, original: motion(12, 1), keypose: [motion(12, 2), motion(12, 3)], uniform: [motion(12, 4), motion(12, 5)] },
  { index: 2, name: 'Salsa é', fps: 120, original: motion(7, 6), keypose: [motion(7, 7), motion(7, 8)], uniform: [motion(7, 9), motion(7, 10)] },
];
const study = (extra = {}) => {
  const r = parseStudyConfig({
    schemaVersion: 1, id: 'pre', dimensions: [1, 2],
    stimuli: { source: 'file', precomputed: 'stimuli.bin', performers: [0, 2], takes: ['Waltz', 'Tango', 'Salsa é'].map((name, i) => ({ name, file: `takes/${i + 1}/t.bvh` })) },
    ...extra,
  });
  assert.ok(r.ok, JSON.stringify(r.errors));
  return r.config;
};

test('stimuli.bin written and read back gives the identical Float32 arrays, fps, names and conditions', () => {
  const bytes = writeStimuli({ dimensions: [1, 2], approach: 1, takes });
  assert.equal(new TextDecoder().decode(bytes.subarray(0, 8)), 'KPSTIM01');
  const floats = takes.reduce((n, t) => n + [t.original, ...t.keypose, ...t.uniform].reduce((m, a) => m + a.length, 0), 0);
  const header = new DataView(bytes.buffer).getUint32(8, true);
  assert.equal(header % 4, 0, 'the payload starts on a 4-byte boundary');
  assert.equal(bytes.length, 12 + header + floats * 4);
  const read = readStimuli(bytes);
  assert.deepEqual(read.dimensions, [1, 2]);
  assert.equal(read.approach, 1);
  assert.deepEqual(read.takes, takes);
  assert.ok(Object.is(read.takes[0].original[5], -0));
});

test('the precomputed source gives the same sequence() as the in-browser one, with the folder\'s take names and files', () => {
  const config = study();
  const fromFile = precomputedStimulusSet(writeStimuli({ dimensions: [1, 2], approach: 1, takes }), config);
  const performers = config.stimuli.takes.map((t, index) => ({ index, name: t.name, file: t.file }));
  const inBrowser = stimulusSet({ performers, dimensions: [1, 2], byTake: new Map(takes.map((t) => [t.index, t])) });
  assert.deepEqual(fromFile.performers, performers);
  assert.equal(fromFile.performerCount, 3);
  assert.equal(fromFile.bytes, inBrowser.bytes);
  for (const [take, dims] of [[0, 1], [0, 2], [2, 1], [2, 2]]) assert.deepEqual(fromFile.sequence(take, dims), inBrowser.sequence(take, dims));
  assert.deepEqual(fromFile.sequence(2, 2).keypose, takes[1].keypose[1]);
  assert.equal(fromFile.sequence(2, 2).frozen.length, 99);
  assert.throws(() => fromFile.sequence(1, 1), /no stimulus for performer 1 at 1 dimensions/);
});

test('a stimuli.bin made for other dimensions, or missing a shown performer, is refused with what to do', () => {
  const other = writeStimuli({ dimensions: [2], approach: 1, takes: takes.map((t) => ({ ...t, keypose: [t.keypose[1]], uniform: [t.uniform[1]] })) });
  assert.throws(() => precomputedStimulusSet(other, study()), /stimuli\.bin was made for dimensions 2 and approach 1, but study\.json asks for 1, 2 and approach 1: download the study folder again/);
  const fewer = writeStimuli({ dimensions: [1, 2], approach: 1, takes: takes.slice(0, 1) });
  assert.throws(() => precomputedStimulusSet(fewer, study()), /has no stimuli for performer 2 \(Salsa é\)/);
});

test('a file that is not stimuli.bin, or is cut short, is refused by name', () => {
  assert.throws(() => readStimuli(new TextEncoder().encode('{"not": "binary"}'), 'stimuli.bin'), /stimuli\.bin: not a stimuli file/);
  const bytes = writeStimuli({ dimensions: [1, 2], approach: 1, takes });
  assert.throws(() => readStimuli(bytes.subarray(0, bytes.length - 40)), /Salsa é: uniform\[1\] reaches float \d+, but the payload has \d+/);
  assert.throws(() => readStimuli(bytes.subarray(0, 30)), /the header says \d+ bytes/);
});

test('stimuli.precomputed belongs to a study folder: a demo study naming it is refused', () => {
  const r = parseStudyConfig({ schemaVersion: 1, id: 'd', stimuli: { source: 'demo', precomputed: 'stimuli.bin' } });
  assert.equal(r.ok, false);
  assert.match(r.errors[0].message, /stimuli\.precomputed is for source "file"/);
});
