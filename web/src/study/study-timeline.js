// The jsPsych timeline of one participant's session: consent, instructions, a practice trial, the A/B trials
// (with the attention check among them), the "what did you look at?" question. Steps already done in an
// earlier visit (the session's `completed` list) are left out, so a reload resumes where it stopped.
import HtmlButtonResponsePlugin from '@jspsych/plugin-html-button-response';
import { escapeHtml, paragraphsHtml } from './html-text.js';
import { Method, TrialKind } from './plan-trials.js';
import { AbMotionPlugin } from './plugin-ab-motion.js';
import { ChoiceQuestionPlugin } from './plugin-choice-question.js';

const DEFAULT_CONSENT = `This short study is about how people see dance movement. You will watch a few short animated dancers and pick, each time, the one that moves most like the dancer in the middle. It takes about five minutes.

Your answers are stored without your name. You can stop at any time by closing the page. Please continue only if you are 18 or older and agree to take part.`;

export const LOOKED_AT_OPTIONS = ['Hands and arms', 'Legs and feet', 'Head', 'The whole body', 'The timing of the movement'];

const page = (html, button, data) => ({
  type: HtmlButtonResponsePlugin,
  stimulus: `<div class="study-page">${html}</div>`,
  choices: [button],
  button_html: (choice) => `<button type="button" class="jspsych-btn study-primary">${escapeHtml(choice)}</button>`,
  data,
});

/**
 * @param {object} p
 * @param {object} p.config the parsed study
 * @param {object} p.session from study-session.js
 * @param {object} p.stimuli from study-stimuli.js
 * @param {(step: string, data: object) => Promise<void>} p.onStepDone stores a finished step's data and marks it
 *   done; jsPsych waits for it before the next trial, so a response is on disk before the next one can be given
 * @param {() => void} p.onDeclined
 * @param {boolean} [p.touch] a touch screen: "tap", no keys
 */
export function buildStudyTimeline({ config, session, stimuli, onStepDone, onDeclined, touch = false }) {
  const isDone = (step) => session.completed.includes(step);
  const timeline = [];
  const after = (step) => (data) => onStepDone(step, data);

  if (!isDone('consent')) {
    timeline.push({
      type: HtmlButtonResponsePlugin,
      stimulus: `<div class="study-page"><h2>${escapeHtml(config.title)}</h2>${paragraphsHtml(config.consentText ?? DEFAULT_CONSENT)}</div>`,
      choices: ['I agree — continue', 'I do not agree'],
      button_html: (choice, i) => `<button type="button" class="jspsych-btn ${i === 0 ? 'study-primary' : 'study-secondary'}">${escapeHtml(choice)}</button>`,
      data: { trial_id: 'consent', trial_kind: 'consent' },
      on_finish: async (data) => {
        data.consented = data.response === 0;
        await onStepDone('consent', data);
        if (!data.consented) onDeclined();
      },
    });
  }
  const tests = session.plan.filter((t) => t.kind !== TrialKind.PRACTICE);
  if (!isDone('instructions')) {
    const rounds = `<p class="muted">${config.practice ? 'First, one practice round. Then ' : ''}${tests.length} rounds.</p>`;
    const html = config.instructionsText ? `<h2>How it works</h2>${paragraphsHtml(config.instructionsText)}${rounds}` : `<h2>How it works</h2>
      <p>You will see three dancers. The one in the <strong>middle</strong> is the original dance.
      The dancers on the left (A) and on the right (B) try to copy it, each in its own way.</p>
      <p>Watch them — each dance plays ${config.playsPerTrial === 1 ? 'once' : `${config.playsPerTrial} times`}, and you can replay it as often as you like — then choose the side
      that moves <strong>most like the original</strong>.</p>
      <p>${touch ? 'Tap the large button under the side you choose.' : 'Answer with the large buttons, or with the keys <kbd>F</kbd> (left) and <kbd>J</kbd> (right).'}
      ${config.watchBeforeAnswer ? 'The buttons work once the dance has played through once.' : ''}
      There are no right or wrong answers; go with your impression.</p>${rounds}`;
    timeline.push(page(html,
    'Start', { trial_id: 'instructions', trial_kind: 'instructions' }));
    timeline[timeline.length - 1].on_finish = after('instructions');
  }

  for (const planned of session.plan) {
    if (isDone(planned.trial_id)) continue;
    const s = stimuli.sequence(planned.take, planned.dimensions);
    const motion = { [Method.KEYPOSE]: s.keypose, [Method.UNIFORM]: s.uniform, [Method.ORIGINAL]: s.original, [Method.FROZEN]: s.frozen };
    const dimsOf = (method) => (method === Method.KEYPOSE || method === Method.UNIFORM ? planned.dimensions : null);
    timeline.push({
      type: AbMotionPlugin,
      original: s.original,
      left: motion[planned.left_method],
      right: motion[planned.right_method],
      fps: s.fps,
      left_method: planned.left_method,
      right_method: planned.right_method,
      plays: config.playsPerTrial,
      response_after_plays: config.watchBeforeAnswer ? 1 : 0,
      key_hints: !touch,
      prompt: `${planned.kind === TrialKind.PRACTICE ? 'Practice: which' : 'Which'} side moves most like the original in the middle?${touch ? ' Tap it.' : ''}`,
      data: {
        trial_id: planned.trial_id, trial_number: planned.trial_number, trial_kind: planned.kind,
        is_practice: planned.kind === TrialKind.PRACTICE, is_attention_check: planned.kind === TrialKind.ATTENTION,
        sequence_id: planned.sequence_id, stimulus_take: stimuli.performers[planned.take].name, stimulus_take_index: planned.take,
        stimulus_file: stimuli.performers[planned.take].file ?? null, dimensions: planned.dimensions,
        repetition: planned.repetition, keypose_side: planned.keypose_side,
        left_dimensions: dimsOf(planned.left_method), right_dimensions: dimsOf(planned.right_method),
      },
      on_finish: (data) => {
        data.chose_keypose = planned.kind === TrialKind.ATTENTION ? null : data.chosen_method === Method.KEYPOSE;
        data.attention_passed = planned.kind === TrialKind.ATTENTION ? data.chosen_method === Method.ORIGINAL : null;
        return onStepDone(planned.trial_id, data);
      },
    });
    if (planned.kind === TrialKind.PRACTICE) {
      timeline.push(page(`<h2>That was the practice</h2><p>Now the ${tests.length} real rounds. Take your time with each.</p>`,
        'Continue', { trial_id: 'after-practice', trial_kind: 'instructions' }));
      timeline[timeline.length - 1].on_finish = after('after-practice');
    }
  }
  if (config.askWhatLookedAt && !isDone('question')) {
    timeline.push({
      type: ChoiceQuestionPlugin,
      question: 'What did you look at to decide? Tick all that apply.',
      options: LOOKED_AT_OPTIONS,
      data: { trial_id: 'question', trial_kind: 'question' },
      on_finish: after('question'),
    });
  }
  return timeline;
}
