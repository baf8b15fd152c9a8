// jsPsych plugin "choice-question": one question with tick boxes (any number) and an optional free-text line.
// Ours rather than @jspsych/plugin-survey-multi-choice because that plugin injects a <style> element and
// style="" attributes, which the page's Content-Security-Policy (style-src 'self') refuses.
import { ParameterType } from 'jspsych';

const info = {
  name: 'choice-question',
  version: '1.0.0',
  parameters: {
    /** The question (plain text). */
    question: { type: ParameterType.STRING, default: undefined },
    /** The options (plain text), any number of which can be ticked; recorded as they are given here. */
    options: { type: ParameterType.STRING, array: true, default: [] },
    /** What each option is shown as (e.g. in the participant's language); empty: the options themselves. */
    option_labels: { type: ParameterType.STRING, array: true, default: [] },
    /** Label of a free-text field below the options; empty for none. */
    other_label: { type: ParameterType.STRING, default: 'Something else:' },
    button_label: { type: ParameterType.STRING, default: 'Continue' },
    /** Whether at least one option (or text) is needed to continue. */
    required: { type: ParameterType.BOOL, default: false },
    /** Shown when `required` and nothing was ticked or written. */
    required_hint: { type: ParameterType.STRING, default: 'Please tick at least one, or write what you looked at.' },
  },
  data: {
    rt: { type: ParameterType.INT },
    /** The ticked options joined with '; ' (and the free text, if any). */
    looked_at: { type: ParameterType.STRING },
    /** The free text alone. */
    looked_at_other: { type: ParameterType.STRING },
  },
};

export class ChoiceQuestionPlugin {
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
    const start = performance.now();
    const form = document.createElement('form');
    form.className = 'choice-question';
    const fieldset = document.createElement('fieldset');
    const legend = document.createElement('legend');
    legend.textContent = trial.question;
    fieldset.append(legend);
    /** @type {HTMLInputElement[]} */
    const boxes = trial.options.map((/** @type {string} */ option, /** @type {number} */ i) => {
      const label = document.createElement('label');
      label.className = 'choice-option';
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.value = option;
      box.id = `choice-option-${i}`;
      label.append(box, document.createTextNode(trial.option_labels[i] ?? option));
      fieldset.append(label);
      return box;
    });
    /** @type {HTMLInputElement|null} */
    let other = null;
    if (trial.other_label) {
      const label = document.createElement('label');
      label.className = 'choice-other';
      label.textContent = trial.other_label;
      other = document.createElement('input');
      other.type = 'text';
      other.maxLength = 200;
      other.autocomplete = 'off';
      label.append(other);
      fieldset.append(label);
    }
    const submit = document.createElement('button');
    submit.type = 'submit';
    submit.className = 'choice-submit';
    submit.textContent = trial.button_label;
    const hint = document.createElement('p');
    hint.className = 'choice-hint';
    hint.setAttribute('role', 'alert');
    form.append(fieldset, hint, submit);
    displayElement.append(form);

    form.addEventListener('submit', (event) => {
      event.preventDefault();
      const ticked = boxes.filter((b) => b.checked).map((b) => b.value);
      const text = other?.value.trim() ?? '';
      if (trial.required && !ticked.length && !text) {
        hint.textContent = trial.required_hint;
        return;
      }
      displayElement.replaceChildren();
      this.jsPsych.finishTrial({
        rt: Math.round(performance.now() - start),
        looked_at: [...ticked, ...(text ? [text] : [])].join('; '),
        looked_at_other: text,
      });
    });
  }
}
