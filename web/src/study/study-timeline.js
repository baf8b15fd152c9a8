// The jsPsych timeline of one participant's session: consent, instructions, a practice trial, the A/B trials
// (with the attention check among them), the "what did you look at?" question. Steps already done in an
// earlier visit (the session's `completed` list) are left out, so a reload resumes where it stopped.
import HtmlButtonResponsePlugin from '@jspsych/plugin-html-button-response';
import { language, t } from '../i18n/i18n.js';
import { escapeHtml, paragraphsHtml } from './html-text.js';
import { Method, TrialKind } from './plan-trials.js';
import { AbMotionPlugin } from './plugin-ab-motion.js';
import { ChoiceQuestionPlugin } from './plugin-choice-question.js';
import { Design } from './study-config.js';
import { studyText, studyTextIn } from './study-text.js';

// Recorded as they are here (the export is the same in every language); shown in the participant's language.
export const LOOKED_AT_OPTIONS = ['Hands and arms', 'Legs and feet', 'Head', 'The whole body', 'The timing of the movement'];
const LOOKED_AT_KEYS = ['hands', 'legs', 'head', 'body', 'timing'];

/** @typedef {import('./study-shapes').StudyConfig} StudyConfig */
/** @typedef {import('./study-shapes').PlannedTrial} PlannedTrial */
/**
 * A jsPsych trial description, and the data jsPsych records for a trial (its fields vary by plugin).
 * @typedef {Record<string, unknown>} TrialDescription
 * @typedef {Record<string, unknown>} TrialData
 */

/**
 * @param {string} html
 * @param {string} button
 * @param {TrialData} data
 * @returns {TrialDescription}
 */
const page = (html, button, data) => ({
  type: HtmlButtonResponsePlugin,
  stimulus: `<div class="study-page">${html}</div>`,
  choices: [button],
  button_html: (/** @type {string} */ choice) => `<button type="button" class="jspsych-btn study-primary">${escapeHtml(choice)}</button>`,
  data,
});

/**
 * @param {object} p
 * @param {StudyConfig} p.config the parsed study
 * @param {{completed: string[], plan: PlannedTrial[]}} p.session from study-session.js
 * @param {Pick<import('./study-shapes').StudyStimuli, 'performers' | 'sequence'>} p.stimuli from study-stimuli.js
 * @param {(step: string, data: object) => Promise<void>} p.onStepDone stores a finished step's data and marks it
 *   done; jsPsych waits for it before the next trial, so a response is on disk before the next one can be given
 * @param {() => void} p.onDeclined
 * @param {boolean} [p.touch] a touch screen: "tap", no keys
 * @param {boolean} [p.kiosk] a museum kiosk: the visitor consent (kiosk.consentText, else the built-in one, which asks no age)
 * @returns {TrialDescription[]}
 */
export function buildStudyTimeline({ config, session, stimuli, onStepDone, onDeclined, touch = false, kiosk = false }) {
  const lang = language();
  /** @param {string} step */
  const isDone = (step) => session.completed.includes(step);
  // A study text in its own language (lang attribute), else the built-in text of `key`.
  /** @type {(text: import('./study-shapes').StudyText | undefined, key?: string) => string} */
  const textHtml = (text, key) => {
    const shown = studyTextIn(text, lang);
    // key is left out only for the instructions when the study gives its own (as before: t() of no key when that text is blank)
    if (!shown) return paragraphsHtml(t(/** @type {string} */ (key)));
    return shown.language ? `<div lang="${escapeHtml(shown.language)}">${paragraphsHtml(shown.text)}</div>` : paragraphsHtml(shown.text);
  };
  const title = studyText(config.title, lang, t('study:defaultTitle'));
  const withReference = config.design !== Design.NO_REFERENCE;
  // The question above a trial: the study's own, else the design's built-in one (which names the touch screen).
  /** @param {boolean} practice */
  const prompt = (practice) => {
    const own = studyText(config.question, lang);
    if (own) return practice ? t('study:trial.practiceOwn', { question: own }) : own;
    const key = withReference ? (practice ? 'practicePrompt' : 'prompt') : (practice ? 'naturalPracticePrompt' : 'naturalPrompt');
    return t(`study:trial.${key}${touch ? 'Touch' : ''}`);
  };
  /** @param {'left' | 'right'} side */
  const answerLabel = (side) => studyText(config.answerLabels?.[side], lang) || null;
  /** @type {TrialDescription[]} */
  const timeline = [];
  /** @type {(step: string) => (data: TrialData) => Promise<void>} */
  const after = (step) => (data) => onStepDone(step, data);

  if (!isDone('consent')) {
    timeline.push({
      type: HtmlButtonResponsePlugin,
      stimulus: `<div class="study-page"><h2>${escapeHtml(title)}</h2>${kiosk
        ? textHtml(config.kiosk.consentText, 'kiosk:consent') : textHtml(config.consentText, 'study:consent.text')}</div>`,
      choices: [t('study:consent.agree'), t('study:consent.decline')],
      button_html: (/** @type {string} */ choice, /** @type {number} */ i) => `<button type="button" class="jspsych-btn ${i === 0 ? 'study-primary' : 'study-secondary'}">${escapeHtml(choice)}</button>`,
      data: { trial_id: 'consent', trial_kind: 'consent' },
      on_finish: async (/** @type {TrialData} */ data) => {
        data.consented = data.response === 0;
        await onStepDone('consent', data);
        if (!data.consented) onDeclined();
      },
    });
  }
  const tests = session.plan.filter((planned) => planned.kind !== TrialKind.PRACTICE);
  if (!isDone('instructions')) {
    const rounds = `<p class="muted">${escapeHtml(t(config.practice ? 'study:instructions.roundsWithPractice' : 'study:instructions.rounds', { count: tests.length }))}</p>`;
    const plays = config.playsPerTrial === 1 ? t('study:instructions.playsOnce') : t('study:instructions.playsTimes', { n: config.playsPerTrial });
    // The built-in instructions are ours (markup in the catalogue); a study's own are shown as text.
    const html = config.instructionsText ? `<h2>${escapeHtml(t('study:instructions.title'))}</h2>${textHtml(config.instructionsText)}${rounds}` : `<h2>${escapeHtml(t('study:instructions.title'))}</h2>
      <p>${t(withReference ? 'study:instructions.threeDancers' : 'study:instructions.twoDancers')}</p>
      <p>${t(withReference ? 'study:instructions.watch' : 'study:instructions.watchNatural', { plays: escapeHtml(plays) })}</p>
      <p>${escapeHtml(t(touch ? 'study:instructions.answerTouch' : 'study:instructions.answerKeys'))}
      ${config.watchBeforeAnswer ? escapeHtml(t('study:instructions.watchFirst')) : ''}
      ${escapeHtml(t('study:instructions.noWrongAnswers'))}</p>${rounds}`;
    timeline.push(page(html,
      t('study:instructions.start'), { trial_id: 'instructions', trial_kind: 'instructions' }));
    timeline[timeline.length - 1].on_finish = after('instructions');
  }

  for (const planned of session.plan) {
    if (isDone(planned.trial_id)) continue;
    const s = stimuli.sequence(planned.take, planned.dimensions);
    /** @type {Record<string, Float32Array>} */
    const motion = { [Method.KEYPOSE]: s.keypose, [Method.UNIFORM]: s.uniform, [Method.ORIGINAL]: s.original, [Method.FROZEN]: s.frozen };
    /** @param {string} method */
    const dimsOf = (method) => (method === Method.KEYPOSE || method === Method.UNIFORM ? planned.dimensions : null);
    timeline.push({
      type: AbMotionPlugin,
      original: withReference ? s.original : null,
      left: motion[planned.left_method],
      right: motion[planned.right_method],
      fps: s.fps,
      left_method: planned.left_method,
      right_method: planned.right_method,
      plays: config.playsPerTrial,
      response_after_plays: config.watchBeforeAnswer ? 1 : 0,
      key_hints: !touch,
      prompt: prompt(planned.kind === TrialKind.PRACTICE),
      original_label: t('study:trial.original'),
      left_answer: answerLabel('left'),
      right_answer: answerLabel('right'),
      data: {
        trial_id: planned.trial_id, trial_number: planned.trial_number, trial_kind: planned.kind,
        is_practice: planned.kind === TrialKind.PRACTICE, is_attention_check: planned.kind === TrialKind.ATTENTION, design: config.design,
        sequence_id: planned.sequence_id, stimulus_take: stimuli.performers[planned.take].name, stimulus_take_index: planned.take,
        stimulus_file: stimuli.performers[planned.take].file ?? null, dimensions: planned.dimensions,
        repetition: planned.repetition, keypose_side: planned.keypose_side,
        left_dimensions: dimsOf(planned.left_method), right_dimensions: dimsOf(planned.right_method),
      },
      on_finish: (/** @type {TrialData} */ data) => {
        data.chose_keypose = planned.kind === TrialKind.ATTENTION ? null : data.chosen_method === Method.KEYPOSE;
        data.attention_passed = planned.kind === TrialKind.ATTENTION ? data.chosen_method === Method.ORIGINAL : null;
        return onStepDone(planned.trial_id, data);
      },
    });
    if (planned.kind === TrialKind.PRACTICE) {
      timeline.push(page(`<h2>${escapeHtml(t('study:practiceDone.title'))}</h2><p>${escapeHtml(t('study:practiceDone.text', { count: tests.length }))}</p>`,
        t('study:continue'), { trial_id: 'after-practice', trial_kind: 'instructions' }));
      timeline[timeline.length - 1].on_finish = after('after-practice');
    }
  }
  if (config.askWhatLookedAt && !isDone('question')) {
    timeline.push({
      type: ChoiceQuestionPlugin,
      question: t('study:question.text'),
      options: LOOKED_AT_OPTIONS,
      option_labels: LOOKED_AT_KEYS.map((key) => t(`study:question.${key}`)),
      other_label: t('study:question.other'),
      button_label: t('study:continue'),
      data: { trial_id: 'question', trial_kind: 'question' },
      on_finish: after('question'),
    });
  }
  return timeline;
}
