// The dancers' counts through the wasm core (countBeats, the meter of trackBeats), and one numbering of a
// keypose's beat everywhere it is shown: the CSV and JSON rows and the strip/sheet label all come from the same
// counts (web/src/beats/count-label.js).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { beatNumber, countLabel, countOf } from '../../web/src/beats/count-label.js';
import { effectiveMeter } from '../../web/src/beats/meter-choice.js';
import { keyposesCsv, keyposesJson } from '../../web/src/export/keypose-table.js';
import { loadCore } from './load-core.mjs';

test('countBeats counts every bar from its downbeat, with the beats before it as bar 0', async () => {
  const core = await loadCore();
  for (const beatsPerBar of [2, 3, 4]) {
    for (let downbeatPhase = 0; downbeatPhase < beatsPerBar; downbeatPhase++) {
      const r = core.countBeats(25, { beatsPerBar, downbeatPhase });
      assert.equal(r.ok, true, JSON.stringify(r.error));
      assert.equal(r.bars.constructor, Int32Array);
      for (let i = 0; i < 25; i++) {
        assert.equal(r.counts[i] === 1, (i - downbeatPhase) % beatsPerBar === 0, `beat ${i} of ${beatsPerBar}@${downbeatPhase}`);
        assert.ok(r.counts[i] >= 1 && r.counts[i] <= beatsPerBar);
        assert.equal(r.bars[i], i < downbeatPhase ? 0 : Math.floor((i - downbeatPhase) / beatsPerBar) + 1);
      }
    }
  }
});

test('countBeats refuses a downbeat outside the bar with a message that names it', async () => {
  const core = await loadCore();
  const r = core.countBeats(8, { beatsPerBar: 3, downbeatPhase: 3 });
  assert.equal(r.ok, false);
  assert.equal(r.error.code, 'invalid_argument');
  assert.match(r.error.message, /phase/);
  assert.equal(core.countBeats(-1, {}).error.code, 'invalid_argument');
  assert.equal(core.countBeats(4, { beatsPerBar: 'three' }).error.code, 'invalid_argument');
});

test('the demo music is tracked in 4/4 with count 1 on its bar starts', async () => {
  const core = await loadCore();
  const demo = core.synthesizeDemo({ performers: 1 });
  const r = core.trackBeats(demo.music.samples, demo.music.sampleRate, {});
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.meter.beatsPerBar, 4);
  assert.ok(r.meter.confidence > 0 && r.meter.confidence <= 1);
  assert.ok(r.meter.candidates.some((c) => c.beatsPerBar === 3), 'every bar length that could be judged is listed');
  const counted = core.countBeats(r.beats.times.length, r.meter);
  // The synthesiser's bars start at its beats 0, 4, 8, ...: each tracked beat there is counted 1.
  const truth = Array.from(demo.beats.times);
  r.beats.times.forEach((t, i) => {
    const k = truth.findIndex((s) => Math.abs(s - t) < 0.05);
    if (k >= 0) assert.equal(counted.counts[i] === 1, k % 4 === 0, `beat ${i} at ${t.toFixed(2)} s (synth beat ${k})`);
  });
});

test('a chosen 3/4 takes the downbeat the core found for threes, and the shift moves count 1', () => {
  const estimated = { beatsPerBar: 4, downbeatPhase: 1, confidence: 0.6, candidates: [{ beatsPerBar: 4, downbeatPhase: 1, contrast: 3 }, { beatsPerBar: 3, downbeatPhase: 2, contrast: 1 }] };
  assert.deepEqual(effectiveMeter(estimated, { beatsPerBar: 'auto', shift: 0 }), { beatsPerBar: 4, downbeatPhase: 1, confidence: 0.6, chosen: false });
  assert.equal(effectiveMeter(estimated, { beatsPerBar: 3, shift: 0 }).downbeatPhase, 2);
  assert.equal(effectiveMeter(estimated, { beatsPerBar: 3, shift: 2 }).downbeatPhase, 1);
  assert.equal(effectiveMeter(estimated, { beatsPerBar: 4, shift: -2 }).downbeatPhase, 3);
  assert.equal(effectiveMeter(null, { beatsPerBar: 'auto', shift: 0 }).beatsPerBar, 4);
});

test('the CSV, the JSON and the label number a keypose\'s beat the same way, from the same counts', async () => {
  const core = await loadCore();
  const demo = core.synthesizeDemo({ performers: 1, cycles: 2 });
  const p = demo.performers[0];
  const tracked = core.trackBeats(demo.music.samples, demo.music.sampleRate, {});
  const beats = tracked.beats;
  const analysis = core.extractKeyposes(p.positions, p.fps, beats.times, {});
  for (const meter of [{ beatsPerBar: 4, downbeatPhase: tracked.meter.downbeatPhase }, { beatsPerBar: 3, downbeatPhase: 2 }]) {
    const { bars, counts: perBeat } = core.countBeats(beats.times.length, meter);
    const counts = { beats, meter: { ...meter, chosen: false }, bars, counts: perBeat };
    const take = { name: 'Performer 1', frameCount: p.frameCount };
    const [header, ...lines] = keyposesCsv(take, analysis, beats, counts).trim().split('\n');
    const column = Object.fromEntries(header.split(',').map((h, i) => [h, i]));
    const json = JSON.parse(keyposesJson(take, analysis, beats, {}, counts));
    assert.equal(lines.length, analysis.keyposes.length);
    analysis.keyposes.forEach((k, i) => {
      const cells = lines[i].split(',');
      assert.equal(Number(cells[column.beat]), beatNumber(k));
      assert.equal(Number(cells[column.beat]), k.beat + 1, 'beats are numbered from 1');
      assert.equal(Number(cells[column.bar]), bars[k.beat]);
      assert.equal(Number(cells[column.count]), perBeat[k.beat]);
      assert.equal(json.keyposes[i].beat, k.beat + 1);
      assert.deepEqual(countOf(counts, beats, k.beat), { bar: json.keyposes[i].bar, count: json.keyposes[i].count });
      assert.equal(countLabel(counts, beats, k.beat), `bar ${bars[k.beat]} · ${perBeat[k.beat]}`);
    });
    assert.deepEqual(json.beats.counts, Array.from(perBeat));
    assert.equal(json.beats.meter.beats_per_bar, meter.beatsPerBar);
  }
  // Counts made for another grid are not used: the columns stay empty rather than wrong.
  const stale = { beats: { times: new Float64Array(0) }, meter: {}, bars: new Int32Array(0), counts: new Int32Array(0) };
  const row = keyposesCsv({ name: 'x' }, analysis, beats, stale).trim().split('\n')[1].split(',');
  assert.equal(row[5], '');
  assert.equal(row[6], '');
});
