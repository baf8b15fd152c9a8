import assert from 'node:assert/strict';
import { test } from 'node:test';
import './support/aliases.mjs';

// jsPsych registers itself on `window` when imported; the timeline is plain objects and needs nothing more.
globalThis.window ??= globalThis;
const { parseStudyConfig } = await import('../../web/src/study/study-config.js');
const { newSession } = await import('../../web/src/study/study-session.js');
const { buildStudyTimeline } = await import('../../web/src/study/study-timeline.js');
const { AbMotionPlugin } = await import('../../web/src/study/plugin-ab-motion.js');

// Distinct motions per take, dimensions and method, so that each side's array says what it is.
function fakeStimuli() {
  const made = new Map();
  const motion = (key) => {
    if (!made.has(key)) made.set(key, Object.assign(new Float32Array(99 * 4), { key }));
    return made.get(key);
  };
  return {
    performers: [{ name: 'Ann' }, { name: 'Ben' }],
    sequence: (take, dims) => ({
      original: motion(`${take}/original`), keypose: motion(`${take}/${dims}/keypose`), uniform: motion(`${take}/${dims}/uniform`),
      frozen: motion(`${take}/frozen`), fps: 30,
    }),
  };
}

const setup = (fields = {}) => {
  const { config } = parseStudyConfig({ schemaVersion: 1, id: 't', repetitions: 2, dimensions: [2, 3], ...fields });
  const session = newSession(config, { identity: null, kiosk: false, performerCount: 2 });
  const stored = [];
  const timeline = buildStudyTimeline({
    config, session, stimuli: fakeStimuli(), onStepDone: async (step, data) => stored.push({ step, data }), onDeclined: () => stored.push('declined'),
  });
  return { config, session, timeline, stored };
};

test('each A/B trial shows the planned method on each side, the original in the middle', () => {
  const { session, timeline } = setup();
  const trials = timeline.filter((t) => t.type === AbMotionPlugin);
  assert.equal(trials.length, session.plan.length);
  assert.equal(session.plan.length, 1 + 2 * 2 * 2 + 1);
  trials.forEach((t, i) => {
    const planned = session.plan[i];
    assert.equal(t.data.trial_id, planned.trial_id);
    assert.equal(t.original.key, `${planned.take}/original`);
    const expected = (method) => (method === 'original' || method === 'frozen' ? `${planned.take}/${method}` : `${planned.take}/${planned.dimensions}/${method}`);
    assert.equal(t.left.key, expected(planned.left_method));
    assert.equal(t.right.key, expected(planned.right_method));
    assert.equal(t.left_method, planned.left_method);
    assert.equal(t.data.stimulus_take, ['Ann', 'Ben'][planned.take]);
    if (planned.kind !== 'attention') assert.equal(planned.keypose_side === 'left' ? t.left.key : t.right.key, expected('keypose'));
  });
});

test('the steps run: consent, instructions, practice, the after-practice page, the trials, the question', () => {
  const { timeline } = setup();
  const ids = timeline.map((t) => t.data.trial_id);
  assert.deepEqual(ids.slice(0, 4), ['consent', 'instructions', ids[2], 'after-practice']);
  assert.match(ids[2], /practice$/);
  assert.equal(ids.at(-1), 'question');
});

test('a resumed session leaves out every step already done', () => {
  const { config, session } = setup();
  session.completed = ['consent', 'instructions', session.plan[0].trial_id, 'after-practice', session.plan[1].trial_id];
  const timeline = buildStudyTimeline({ config, session, stimuli: fakeStimuli(), onStepDone: async () => {}, onDeclined: () => {} });
  const ids = timeline.map((t) => t.data.trial_id);
  assert.deepEqual(ids, [...session.plan.slice(2).map((t) => t.trial_id), 'question']);
});

test('on finishing a trial, chose_keypose and attention_passed are derived from the chosen method and stored', async () => {
  const { session, timeline, stored } = setup();
  const test = timeline.find((t) => t.data.trial_kind === 'test');
  await test.on_finish({ ...test.data, chosen_method: 'keypose' });
  const check = timeline.find((t) => t.data.trial_kind === 'attention');
  await check.on_finish({ ...check.data, chosen_method: 'frozen' });
  assert.deepEqual(stored.map((s) => [s.step, s.data.chose_keypose, s.data.attention_passed]), [
    [test.data.trial_id, true, null], [check.data.trial_id, null, false],
  ]);
  assert.ok(session.plan.some((t) => t.trial_id === check.data.trial_id && t.kind === 'attention'));
});

test('declining consent is stored, then reported', async () => {
  const { timeline, stored } = setup();
  await timeline[0].on_finish({ response: 1, trial_id: 'consent' });
  assert.equal(stored[0].step, 'consent');
  assert.equal(stored[0].data.consented, false);
  assert.equal(stored[1], 'declined');
});

test('without practice and question, the timeline is consent, instructions and the trials', () => {
  const { timeline, session } = setup({ practice: false, askWhatLookedAt: false, attentionCheck: false });
  assert.deepEqual(timeline.map((t) => t.data.trial_id), ['consent', 'instructions', ...session.plan.map((t) => t.trial_id)]);
  assert.ok(session.plan.every((t) => t.kind === 'test'));
});
