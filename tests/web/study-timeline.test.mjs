import assert from 'node:assert/strict';
import { test } from 'node:test';
import './support/aliases.mjs';

// jsPsych registers itself on `window` when imported; the timeline is plain objects and needs nothing more.
globalThis.window ??= globalThis;
const { parseStudyConfig } = await import('../../web/src/study/study-config.js');
const { newSession } = await import('../../web/src/study/study-session.js');
const { buildStudyTimeline } = await import('../../web/src/study/study-timeline.js');
const { AbMotionPlugin } = await import('../../web/src/study/plugin-ab-motion.js');
const { setLanguage } = await import('../../web/src/i18n/i18n.js');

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

const setup = (fields = {}, { touch = false, kiosk = false } = {}) => {
  const { config } = parseStudyConfig({ schemaVersion: 1, id: 't', repetitions: 2, dimensions: [2, 3], ...fields });
  const session = newSession(config, { identity: null, kiosk, performerCount: 2 });
  const stored = [];
  const timeline = buildStudyTimeline({
    config, session, stimuli: fakeStimuli(), onStepDone: async (step, data) => stored.push({ step, data }), onDeclined: () => stored.push('declined'),
    touch, kiosk,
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

// Everything the participant reads on a step: the page's HTML, the buttons, the prompt, the question and its options.
const shown = (step) => [step.stimulus, ...(step.choices ?? []), step.prompt, step.question, ...(step.option_labels ?? [])].filter(Boolean).join('\n');

test('a kiosk asks its visitors for consent without asking their age; online, the built-in consent asks for 18 or older', () => {
  assert.match(shown(setup().timeline[0]), /18 or older/);
  const visitor = shown(setup({}, { kiosk: true }).timeline[0]);
  assert.doesNotMatch(visitor, /18|older|adult/);
  assert.match(visitor, /Would you like to take part\?/);
  const own = shown(setup({ kiosk: { enabled: true, consentText: 'Our museum asks you kindly.' } }, { kiosk: true }).timeline[0]);
  assert.match(own, /Our museum asks you kindly\./);
});

test('on a touch screen no step names a key; with a keyboard the instructions and buttons do', () => {
  const keyNames = /\b[FJ]\b|\bkeys?\b|←|→/;
  assert.ok(setup({}, { touch: true }).timeline.every((step) => !keyNames.test(shown(step))));
  assert.match(shown(setup().timeline[1]), /keys F \(left\) and J \(right\)/);
  assert.ok(setup({}, { touch: true }).timeline.filter((step) => step.type === AbMotionPlugin).every((step) => step.key_hints === false));
});

test('in Japanese the built-in texts are Japanese and the study\'s texts are its Japanese ones, marked lang="ja"; the question still records the English option', async () => {
  await setLanguage('ja');
  try {
    const { timeline } = setup({ title: { en: 'Dance', ja: '踊り' }, instructionsText: { en: 'Watch closely.', ja: 'よく見てください。' } });
    assert.match(shown(timeline[0]), /<h2>踊り<\/h2>/);
    assert.match(shown(timeline[0]), /18歳以上/);
    assert.deepEqual(timeline[0].choices, ['同意して進む', '同意しない']);
    assert.match(shown(timeline[1]), /<div lang="ja"><p>よく見てください。<\/p><\/div>/);
    assert.doesNotMatch(shown(timeline[1]), /Watch closely/);
    const question = timeline.at(-1);
    assert.equal(question.option_labels[0], '手と腕');
    assert.equal(question.options[0], 'Hands and arms');
  } finally {
    await setLanguage('en');
  }
});

test('the no-reference design shows no original, asks which looks more natural, and records its design on every trial', () => {
  const { session, timeline } = setup({ design: 'no-reference' });
  const trials = timeline.filter((t) => t.type === AbMotionPlugin);
  assert.equal(trials.length, session.plan.length);
  for (const t of trials) {
    assert.equal(t.original, null);
    assert.equal(t.data.design, 'no-reference');
    assert.equal(t.left_answer, null);
  }
  assert.equal(trials.find((t) => t.data.trial_kind === 'test').prompt, 'Which one looks more natural?');
  assert.equal(trials.find((t) => t.data.trial_kind === 'practice').prompt, 'Practice: which one looks more natural?');
  const instructions = timeline.find((t) => t.data.trial_id === 'instructions');
  assert.match(instructions.stimulus, /two dancers/);
  assert.equal(setup().timeline.find((t) => t.type === AbMotionPlugin).data.design, 'reference');
});

test("the study's own question and answer buttons are shown in the participant's language", () => {
  const fields = { question: { en: 'Which is smoother?', ja: 'どちらが滑らか？' }, answerLabels: { left: { en: 'Left is smoother', ja: '左' }, right: 'Right is smoother' } };
  const english = setup(fields).timeline.filter((t) => t.type === AbMotionPlugin);
  assert.deepEqual([english[0].prompt, english[1].prompt], ['Practice: Which is smoother?', 'Which is smoother?']);
  assert.deepEqual([english[1].left_answer, english[1].right_answer], ['Left is smoother', 'Right is smoother']);
  setLanguage('ja');
  try {
    const japanese = setup(fields).timeline.filter((t) => t.type === AbMotionPlugin);
    assert.equal(japanese[1].prompt, 'どちらが滑らか？');
    assert.deepEqual([japanese[1].left_answer, japanese[1].right_answer], ['左', 'Right is smoother']);
  } finally {
    setLanguage('en');
  }
});
