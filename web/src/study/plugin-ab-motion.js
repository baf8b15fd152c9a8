// jsPsych plugin "ab-motion": the original motion in the middle (or none: the two alone), two candidate motions
// left and right; the participant picks a side (the one that moves most like the original, or looks more
// natural), by click/touch on a large button or by key (f / ← for left, j / → for right). They loop together,
// `plays` times, and can be replayed at will.
// Usable in any jsPsych 8 timeline: the motions are plain Float32Arrays of body positions (#frames·99).
// Its own words (replay, status, the buttons) come from the study catalogue, in the page's language.
import { ParameterType } from 'jspsych';
import { t } from '../i18n/i18n.js';
import { MotionStage } from './motion-stage.js';

const info = {
  name: 'ab-motion',
  version: '1.0.0',
  parameters: {
    /** The original motion (middle): body positions, #frames·99, metres, Z up; null: no middle figure. */
    original: { type: ParameterType.OBJECT, default: null },
    /** The motion shown on the left (#frames·99; one frame shows a still pose). */
    left: { type: ParameterType.OBJECT, default: undefined },
    /** The motion shown on the right. */
    right: { type: ParameterType.OBJECT, default: undefined },
    /** Frames per second of all three. */
    fps: { type: ParameterType.FLOAT, default: 30 },
    /** What the left motion is (recorded as left_method; chosen_method is the chosen side's). */
    left_method: { type: ParameterType.STRING, default: 'left' },
    right_method: { type: ParameterType.STRING, default: 'right' },
    /** How many times the cycle plays before it stops (the participant can replay). */
    plays: { type: ParameterType.INT, default: 2 },
    /** Responses are accepted only after this many complete plays (0: at once). */
    response_after_plays: { type: ParameterType.INT, default: 0 },
    /** The question above the figures (plain text). */
    prompt: { type: ParameterType.STRING, default: 'Which side moves most like the original in the middle?' },
    left_label: { type: ParameterType.STRING, default: 'A' },
    right_label: { type: ParameterType.STRING, default: 'B' },
    original_label: { type: ParameterType.STRING, default: 'Original' },
    /** The answer buttons' texts; null: "A matches best" (with an original) or "A looks more natural" (without). */
    left_answer: { type: ParameterType.STRING, default: null },
    right_answer: { type: ParameterType.STRING, default: null },
    /** Whether the buttons name their keys; false on touch screens, where they say "tap" instead. */
    key_hints: { type: ParameterType.BOOL, default: true },
    /** Keys (KeyboardEvent.key, lower case) that choose each side. */
    left_keys: { type: ParameterType.KEYS, default: ['f', 'arrowleft'] },
    right_keys: { type: ParameterType.KEYS, default: ['j', 'arrowright'] },
    original_color: { type: ParameterType.STRING, default: '#3b4656' },
    candidate_color: { type: ParameterType.STRING, default: '#2f78b4' },
  },
  data: {
    /** Milliseconds from the first frame shown to the response. */
    rt: { type: ParameterType.INT },
    /** 'left' or 'right'. */
    response_side: { type: ParameterType.STRING },
    /** How the response was given: 'mouse', 'touch' or 'keyboard'. */
    response_source: { type: ParameterType.STRING },
    /** The method of the chosen side (left_method or right_method). */
    chosen_method: { type: ParameterType.STRING },
    left_method: { type: ParameterType.STRING },
    right_method: { type: ParameterType.STRING },
    /** Complete plays of the cycle before the response. */
    plays_watched: { type: ParameterType.INT },
    /** Times the replay button was used. */
    replays: { type: ParameterType.INT },
  },
};

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {string} [className]
 * @param {string} [text]
 * @returns {HTMLElementTagNameMap[K]}
 */
const element = (tag, className, text) => {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
};

/** @param {MouseEvent} event a click (a PointerEvent in the browsers that give its pointerType) */
function sourceOf(event) {
  const { pointerType } = /** @type {Partial<PointerEvent>} */ (event);
  if (pointerType === 'touch' || pointerType === 'pen') return 'touch';
  if (pointerType === 'mouse') return 'mouse';
  return event.detail === 0 ? 'keyboard' : 'mouse';  // a click from Enter/Space on a focused button
}

export class AbMotionPlugin {
  static info = info;

  /** @param {import('jspsych').JsPsych} jsPsych */
  constructor(jsPsych) {
    this.jsPsych = jsPsych;
  }

  /**
   * @param {HTMLElement} displayElement
   * @param {any} trial the parameters `info` declares (jsPsych's TrialType would need `info` declared as const)
   */
  trial(displayElement, trial) {
    const withOriginal = trial.original !== null && trial.original !== undefined;
    for (const side of withOriginal ? ['original', 'left', 'right'] : ['left', 'right']) {
      if (!(trial[side] instanceof Float32Array) || trial[side].length < 99 || trial[side].length % 99) {
        throw new Error(`ab-motion: '${side}' must be a Float32Array of body positions (#frames·99), got ${trial[side]?.length ?? trial[side]} values`);
      }
    }
    const root = element('div', 'ab-trial');
    root.append(element('p', 'ab-prompt', trial.prompt));
    const stageBox = element('div', 'ab-stage');
    const labels = element('div', 'ab-labels');
    labels.append(element('span', 'ab-label', trial.left_label), ...(withOriginal ? [element('span', 'ab-label ab-label-original', trial.original_label)] : []),
      element('span', 'ab-label', trial.right_label));
    root.classList.toggle('ab-no-original', !withOriginal);
    stageBox.append(labels);
    const controls = element('div', 'ab-controls');
    const replay = element('button', 'ab-replay', t('study:trial.replay'));
    replay.type = 'button';
    const status = element('span', 'ab-status');
    status.setAttribute('aria-live', 'polite');
    controls.append(replay, status);
    const choices = element('div', 'ab-choices');
    /** @param {string} side @param {string} label @param {string} keyHint */
    const button = (side, label, keyHint) => {
      const b = element('button', `ab-choice ab-choice-${side}`);
      b.type = 'button';
      b.dataset.side = side;
      b.append(element('span', 'ab-choice-label', label), element('span', 'ab-choice-keys', keyHint));
      return b;
    };
    /** @param {string} side */
    const answer = (side) => trial[`${side}_answer`] ?? t(withOriginal ? 'study:trial.matchesBest' : 'study:trial.looksMoreNatural', { side: trial[`${side}_label`] });
    const leftButton = button('left', answer('left'), trial.key_hints ? t('study:trial.keyLeft') : t('study:trial.tapHere'));
    const rightButton = button('right', answer('right'), trial.key_hints ? t('study:trial.keyRight') : t('study:trial.tapHere'));
    choices.append(leftButton, rightButton);
    root.append(stageBox, controls, choices);
    displayElement.append(root);

    const stage = new MotionStage(stageBox, [
      { positions: trial.left, color: trial.candidate_color },
      ...(withOriginal ? [{ positions: trial.original, color: trial.original_color }] : []),
      { positions: trial.right, color: trial.candidate_color },
    ]);
    const frames = stage.frameCount;
    const cycleMs = (1000 * frames) / trial.fps;

    /** @type {number|null} */
    let startTime = null;  // of the first frame shown: rt counts from there
    let playStart = 0;
    let playsInRun = 0;
    let playsWatched = 0;
    let replays = 0;
    let running = true;
    let done = false;
    let animation = 0;

    const canRespond = () => playsWatched >= trial.response_after_plays;
    const updateStatus = () => {
      const open = canRespond();
      leftButton.disabled = !open;
      rightButton.disabled = !open;
      status.textContent = running ? t('study:trial.playing', { n: Math.min(playsInRun + 1, trial.plays), total: trial.plays }) : t('study:trial.stopped');
      root.dataset.playsWatched = String(playsWatched);
    };
    /** @param {number} now */
    const tick = (now) => {
      if (done || !root.isConnected) return;
      startTime ??= now;
      if (running) {
        // A frame's timestamp can be earlier than the performance.now() that started the play: never a frame before 0
        // (frame -1 posed the figures at NaN, and three.js logged "Computed radius is NaN" for every such frame).
        let elapsed = Math.max(0, now - playStart);
        if (elapsed >= cycleMs) {
          playsInRun++;
          playsWatched++;
          if (playsInRun >= trial.plays) {
            running = false;
            elapsed = cycleMs - 1e-3;
          } else {
            playStart = now;
            elapsed = 0;
          }
          updateStatus();
        }
        stage.render(Math.min(frames - 1, Math.floor((elapsed / 1000) * trial.fps)));
      }
      animation = requestAnimationFrame(tick);
    };
    replay.addEventListener('click', () => {
      replays++;
      playsInRun = trial.plays - 1;  // one more play
      running = true;
      playStart = performance.now();
      updateStatus();
    });

    /** @param {'left'|'right'} side @param {string} source */
    const finish = (side, source) => {
      if (done || !canRespond()) return;
      done = true;
      const rt = Math.round(performance.now() - (startTime ?? performance.now()));
      cancelAnimationFrame(animation);
      document.removeEventListener('keydown', onKey);
      stage.dispose();
      displayElement.replaceChildren();
      this.jsPsych.finishTrial({
        rt, response_side: side, response_source: source,
        chosen_method: side === 'left' ? trial.left_method : trial.right_method,
        left_method: trial.left_method, right_method: trial.right_method, plays_watched: playsWatched, replays,
      });
    };
    /** @param {KeyboardEvent} event */
    const onKey = (event) => {
      if (event.repeat || event.ctrlKey || event.metaKey || event.altKey) return;
      if (!root.isConnected) {
        document.removeEventListener('keydown', onKey);
        return;
      }
      const key = event.key.toLowerCase();
      if (trial.left_keys.includes(key)) finish('left', 'keyboard');
      else if (trial.right_keys.includes(key)) finish('right', 'keyboard');
      else return;
      event.preventDefault();
    };
    document.addEventListener('keydown', onKey);
    leftButton.addEventListener('click', (e) => finish('left', sourceOf(e)));
    rightButton.addEventListener('click', (e) => finish('right', sourceOf(e)));

    playStart = performance.now();
    updateStatus();
    stage.render(0);
    animation = requestAnimationFrame(tick);
  }
}

export default AbMotionPlugin;
