// "Which one looks more natural?": the selected performer's dance rebuilt from the visitor's number of eigen
// dimensions, once from the keypose-based and once from the uniform-based prototype, side by side on random
// sides (web/src/study/motion-stage.js draws them). One tap answers; the answer is stored with the owner's results
// and the visitor reads what they and the visitors before them chose.
import { localize, onLanguageChanged, t } from '../i18n/i18n.js';
import { MotionStage } from '../study/motion-stage.js';
import { errorMessage } from '../ui/error-message.js';
import { message, showMessage } from '../ui/message-text.js';
import { EXHIBIT_APPROACH } from './exhibit-rebuilds.js';
import { EXHIBIT_STUDY_ID, exhibitAnswerRow } from './exhibit-answer-row.js';
import { visitorFeedback } from './visitor-feedback.js';

const FIGURE_COLOR = '#2f78b4';
/** @type {readonly ('left' | 'right')[]} */
const SIDES = ['left', 'right'];

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {string} className
 * @param {{text?: string}} [keys]
 * @returns {HTMLElementTagNameMap[K]}
 */
function element(tag, className, keys) {
  const e = keys ? localize(document.createElement(tag), keys) : document.createElement(tag);
  if (className) e.className = className;
  if (e instanceof HTMLButtonElement) e.type = 'button';
  return e;
}

/**
 * @typedef {{take: {name: string, index: number}, dims: number, keyposeSide: 'left' | 'right', shownAt: number,
 *   answered: boolean}} ShownPair the pair on screen and whether the visitor answered it
 * @typedef {ReturnType<typeof visitorFeedback> & {unsaved?: boolean}} Feedback
 */

export class MiniStudy {
  /**
   * @param {HTMLElement} parent
   * @param {{state: import('../app-state.js').AppState, rebuilds: import('./exhibit-rebuilds.js').ExhibitRebuilds,
   *   store: Promise<import('../study/study-types').ResponseStore>, visitor: () => {id: string, answers: number}}} context
   */
  constructor(parent, { state, rebuilds, store, visitor }) {
    this.state = state;
    this.rebuilds = rebuilds;
    this.store = store;
    this.visitor = visitor;
    /** @type {number | undefined} */
    this.generation = undefined;
    /** @type {number | undefined} */
    this.dims = undefined;
    /** @type {Feedback | null} */
    this.lastFeedback = null;
    /** @type {ShownPair | null} */
    this.trial = null;
    /** @type {MotionStage | null} */
    this.motion = null;
    /** @type {number | undefined} */
    this.frameRequest = undefined;
    this.dialog = element('div', 'exhibit-study');
    this.dialog.setAttribute('role', 'dialog');
    this.dialog.hidden = true;
    const question = element('h2', 'exhibit-study-question', { text: 'exhibit:study.question' });
    this.dialog.setAttribute('aria-label', question.textContent ?? '');
    this.stageBox = element('div', 'exhibit-study-stage');
    this.choices = element('div', 'exhibit-study-choices');
    this.sideButtons = SIDES.map((side) => {
      const b = element('button', `exhibit-choose exhibit-choose-${side}`, { text: `exhibit:study.${side}` });
      b.dataset.side = side;
      b.addEventListener('click', () => this.answer(side));
      return b;
    });
    this.choices.append(...this.sideButtons);
    this.message = element('p', 'exhibit-study-message');
    this.message.setAttribute('aria-live', 'polite');
    this.feedback = element('p', 'exhibit-feedback');
    this.feedback.setAttribute('aria-live', 'polite');
    const again = element('button', 'exhibit-again', { text: 'exhibit:study.again' });
    // "Again" shows only after an answer, so open() has set the dimensions.
    again.addEventListener('click', () => this.open(/** @type {number} */ (this.dims)));
    const close = element('button', 'exhibit-study-close', { text: 'exhibit:study.close' });
    close.addEventListener('click', () => this.close());
    this.after = element('div', 'exhibit-study-after');
    this.after.append(again);
    const top = element('div', 'exhibit-study-top');
    top.append(question, close);
    this.dialog.append(top, this.stageBox, this.choices, this.message, this.feedback, this.after);
    parent.append(this.dialog);
    onLanguageChanged(() => this.showFeedback());
  }

  get isOpen() {
    return !this.dialog.hidden;
  }

  /**
   * Shows a new pair at `dims` eigen dimensions.
   * @param {number} dims
   */
  async open(dims) {
    const mine = (this.generation = (this.generation ?? 0) + 1);
    this.dims = dims;
    this.dialog.hidden = false;
    this.dialog.dataset.state = 'loading';
    this.after.hidden = true;
    this.feedback.textContent = '';
    this.lastFeedback = null;
    for (const b of this.sideButtons) b.disabled = true;
    localize(this.message, { text: 'exhibit:study.preparing' });
    this.disposeStage();
    let pair;
    try {
      pair = await this.rebuilds.pair(this.state.selectedTakeId, dims);
    } catch (error) {
      if (mine !== this.generation) return;
      this.dialog.dataset.state = 'error';
      this.message.removeAttribute('data-i18n');
      showMessage(this.message, message('exhibit:study.failed', { reason: errorMessage(error) }));
      return;
    }
    if (mine !== this.generation || this.dialog.hidden) return;
    const keyposeSide = Math.random() < 0.5 ? 'left' : 'right';
    const bySide = { [keyposeSide]: pair.keypose, [keyposeSide === 'left' ? 'right' : 'left']: pair.uniform };
    this.trial = { take: pair.take, dims, keyposeSide, shownAt: performance.now(), answered: false };
    this.motion = new MotionStage(this.stageBox, SIDES.map((side) => ({ positions: bySide[side], color: FIGURE_COLOR })));
    this.animate(pair.fps);
    this.message.removeAttribute('data-i18n');
    this.message.textContent = t('exhibit:study.dims', { count: dims });
    for (const b of this.sideButtons) b.disabled = false;
    this.dialog.dataset.state = 'asking';
  }

  /** @param {number} fps */
  animate(fps) {
    const started = performance.now();
    const step = () => {
      if (!this.motion) return;
      this.motion.render(Math.floor(((performance.now() - started) / 1000) * fps) % this.motion.frameCount);
      this.frameRequest = requestAnimationFrame(step);
    };
    step();
  }

  /** @param {'left' | 'right'} responseSide */
  async answer(responseSide) {
    const trial = this.trial;
    if (!trial || trial.answered) return;
    trial.answered = true;
    for (const b of this.sideButtons) b.disabled = true;
    const visitor = this.visitor();
    const row = exhibitAnswerRow({ sessionId: visitor.id, answerNumber: visitor.answers, take: trial.take, dims: trial.dims,
      approach: EXHIBIT_APPROACH, keyposeSide: trial.keyposeSide, responseSide, rtMs: performance.now() - trial.shownAt });
    visitor.answers += 1;
    localize(this.message, { text: `exhibit:study.keyposeWas.${trial.keyposeSide}` });
    try {
      const store = await this.store;
      await store.saveTrial(row);
      this.lastFeedback = visitorFeedback(/** @type {import('./exhibit-types').StoredTrialRow[]} the exhibit's rows have these columns */ (await store.trials(EXHIBIT_STUDY_ID)), visitor.id);
    } catch {
      // The browser refused to store it (private mode, full disk): the visitor still hears about this answer.
      this.lastFeedback = { ...visitorFeedback([row], visitor.id), unsaved: true };
    }
    this.showFeedback();
    this.after.hidden = false;
    this.dialog.dataset.state = 'answered';
  }

  showFeedback() {
    const f = this.lastFeedback;
    if (!f) return;
    // After the first answer there is no "0 of 1 times": the sentence says which version was chosen.
    const first = f.answered === 1 ? `First${f.unsaved ? 'Unsaved' : ''}.${f.chosen ? 'keypose' : 'other'}` : (f.unsaved ? 'Unsaved' : '');
    this.feedback.textContent = t(`exhibit:study.feedback${first}`, { chosen: f.chosen, answered: f.answered, percent: f.percent });
  }

  disposeStage() {
    // No frame asked yet: undefined converts to 0, which cancels nothing.
    cancelAnimationFrame(/** @type {number} */ (this.frameRequest));
    this.motion?.dispose();
    this.motion = null;
  }

  close() {
    this.generation = (this.generation ?? 0) + 1;
    this.disposeStage();
    this.trial = null;
    this.dialog.hidden = true;
  }
}
