// The "Style" view (dissertation chapter 4 in the app): the loaded performers' takes cut into task segments
// at their keyposes, one cycle per person builds the multi-factor tensor model, and every segment is
// recognised as a task and as a person — with alien recognition, assigned to a known category or declared
// new. A picked segment shows its scores; the confusion matrices show all probes of the other cycles.
// Computed by the session (the core's recognizeStyle in its worker) on "Build the model", again when an option
// changes or the keyposes change after.
import './style-view.css';
import { StateEvent } from '../app-state.js';
import { localize, onLanguageChanged, t } from '../i18n/i18n.js';
import { errorMessage } from '../ui/error-message.js';
import { message, messageNodes, messageText, showMessage } from '../ui/message-text.js';
import { renderConfusion } from './confusion-table.js';
import { renderScoreBars } from './score-bars.js';
import { markPicked, renderSegmentRows } from './segment-table.js';
import { demoTruthOf, KeyposeSource, MIN_KEYPOSES } from './style-request.js';

// Keypose analyses arrive one take at a time: wait this long after the last one before rebuilding.
const SETTLE_MS = 400;
/** @type {readonly ('task' | 'person')[]} */
const MODES = ['task', 'person'];

/**
 * @typedef {[string, import('../ui/message-text.js').Message | string]} SelectEntry an option's value and its content
 */

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {string} [className]
 * @param {string} [text]
 * @returns {HTMLElementTagNameMap[K]}
 */
function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

/**
 * A control with its label; `key` names the label's text and `key`Title its explanation.
 * @param {string} key
 * @param {HTMLElement} control
 */
function labelled(key, control) {
  const label = localize(el('label', 'style-control'), { title: `${key}Title` });
  label.append(localize(el('span'), { text: key }), ' ', control);
  return label;
}

/**
 * An option whose text is a message (in the page's language) or a string: a name from the takes, as it is.
 * @param {string} value
 * @param {SelectEntry[1]} content
 */
function option(value, content) {
  const o = el('option', '', messageText(content));
  o.value = value;
  if (typeof content === 'string') o.translate = false;
  else if (!content.values) localize(o, { text: content.key });
  return o;
}

const key = (/** @type {string} */ k) => ({ key: k });

/** @param {number | null | undefined} share */
function percent(share) {
  return share === null || share === undefined ? '–' : `${(100 * share).toFixed(1)} %`;
}

/** @param {HTMLElement} container */
function buildDom(container) {
  const build = localize(el('button', 'style-build primary'), { text: 'style:build', title: 'style:buildTitle' });
  build.type = 'button';
  const source = el('select');
  source.name = 'style-keyposes';
  source.append(option(KeyposeSource.EXTRACTED, key('style:source.extracted')), option(KeyposeSource.TRUTH, key('style:source.truth')));
  const trainCycle = el('select');
  trainCycle.name = 'style-train-cycle';
  trainCycle.append(option('0', '1'));
  const alien = el('input');
  alien.type = 'checkbox';
  alien.name = 'style-alien';
  // Empty: the core's threshold share (shown as the placeholder once a result says which it used).
  const epsilonInput = (/** @type {string} */ mode) => {
    const input = el('input');
    Object.assign(input, { type: 'number', min: '0', max: '0.95', step: '0.01', name: `style-epsilon-${mode}`, disabled: true });
    return input;
  };
  const epsilon = { task: epsilonInput('task'), person: epsilonInput('person') };
  const leaveOut = el('select');
  leaveOut.name = 'style-leave-out';
  leaveOut.append(option('', key('style:leaveOut.nothing')));
  const probeOnly = el('select');
  probeOnly.name = 'style-probe-only';
  probeOnly.append(option('', key('style:probeOnly.none')));
  const status = el('span', 'style-status muted');
  status.setAttribute('role', 'status');
  const toolbar = el('div', 'style-toolbar');
  toolbar.append(build,
    labelled('style:source.label', source),
    labelled('style:trainCycle', trainCycle),
    labelled('style:alien', alien),
    labelled('style:epsilon.task', epsilon.task),
    labelled('style:epsilon.person', epsilon.person),
    labelled('style:leaveOut.label', leaveOut),
    labelled('style:probeOnly.label', probeOnly),
    status);

  const table = el('table', 'style-segments');
  const head = el('thead');
  const headRow = el('tr');
  for (const [text, title] of [['performer'], ['cycle'], ['task'], ['time'], ['role', 'roleTitle'], ['taskMark', 'taskMarkTitle'], ['personMark', 'personMarkTitle']]) {
    const th = el('th');
    th.scope = 'col';
    localize(th, { text: `style:column.${text}`, title: title && `style:column.${title}` });
    headRow.append(th);
  }
  head.append(headRow);
  const rows = el('tbody');
  table.append(head, rows);
  const list = el('div', 'style-list');
  list.append(table);

  const probeTitle = localize(el('h2', 'style-probe-title'), { text: 'style:probe.heading' });
  const probeInfo = localize(el('p', 'style-probe-info muted'), { text: 'style:probe.hint' });
  /** @type {Record<string, HTMLParagraphElement>} */
  const verdicts = {};
  /** @type {Record<string, HTMLDivElement>} */
  const bars = {};
  /** @type {Record<string, HTMLTableElement>} */
  const confusions = {};
  /** @type {Record<string, HTMLParagraphElement>} */
  const accuracies = {};
  const probeColumns = el('div', 'style-probe-columns');
  const confusionColumns = el('div', 'style-confusion-columns');
  for (const mode of MODES) {
    const column = el('div', 'style-probe-mode');
    column.dataset.mode = mode;
    verdicts[mode] = el('p', 'style-verdict');
    verdicts[mode].dataset.mode = mode;
    bars[mode] = localize(el('div', 'style-bars'), { ariaLabel: `style:${mode}.scores` });
    column.append(localize(el('h3'), { text: `style:${mode}.name` }), verdicts[mode], bars[mode]);
    probeColumns.append(column);

    const panel = el('div', 'style-confusion-panel');
    panel.dataset.mode = mode;
    confusions[mode] = localize(el('table', 'style-confusion'), { ariaLabel: `style:${mode}.confusion` });
    accuracies[mode] = localize(el('p', 'style-accuracy'), { title: 'style:accuracyTitle' });
    accuracies[mode].dataset.mode = mode;
    panel.append(localize(el('h3'), { text: `style:${mode}.recognition` }), accuracies[mode], confusions[mode]);
    confusionColumns.append(panel);
  }
  const probe = el('div', 'style-panel style-probe');
  probe.append(probeTitle, probeInfo, probeColumns);
  const confusion = el('div', 'style-panel');
  confusion.append(localize(el('h2'), { text: 'style:confusionHeading' }), confusionColumns);
  const side = el('div', 'style-side');
  side.append(probe, confusion);
  const body = el('div', 'style-body');
  body.append(list, side);
  container.replaceChildren(toolbar, body);
  return { build, source, trainCycle, alien, epsilon, leaveOut, probeOnly, status, rows, probeInfo, verdicts, bars, confusions, accuracies };
}

/**
 * Fills a select with [value, content] entries (see option()), keeping the chosen value when it is still there.
 * @param {HTMLSelectElement} select
 * @param {SelectEntry[]} entries
 */
function fillSelect(select, entries) {
  const value = select.value;
  select.replaceChildren(...entries.map(([v, content]) => option(v, content)));
  if (entries.some(([v]) => v === value)) select.value = value;
}

/**
 * @typedef {ReturnType<typeof buildDom>} StyleDom
 * @typedef {import('../core/boundary').RecognizeStyleResult} StyleResult
 * @typedef {import('./style-request.js').StyleAsk} StyleAsk
 * @typedef {import('../app-state.js').Take} Take
 * @typedef {import('../ui/message-text.js').Message} Message
 */

/**
 * What the user asked for in the toolbar, as the session's style request takes it.
 * @param {StyleDom} dom
 * @returns {StyleAsk}
 */
function readOptions(dom) {
  const colon = dom.leaveOut.value.indexOf(':');
  const kind = colon > 0 ? dom.leaveOut.value.slice(0, colon) : '';
  const label = dom.leaveOut.value.slice(colon + 1);
  // Only what the user typed: the core has the defaults.
  /** @type {{task?: number, person?: number}} */
  const epsilon = {};
  for (const mode of MODES) {
    const input = dom.epsilon[mode];
    if (input.value !== '' && Number.isFinite(Number(input.value))) epsilon[mode] = Number(input.value);
  }
  return {
    source: /** @type {StyleAsk['source']} */ (dom.source.value), trainCycle: Number(dom.trainCycle.value), alien: dom.alien.checked, epsilon,
    leaveOut: kind === 'person' ? { person: label } : kind === 'task' ? { task: label } : {},
    probeOnlyTakeId: dom.probeOnly.value ? Number(dom.probeOnly.value) : null,
  };
}

/**
 * The picked segment's scores and verdicts, per mode (task, person).
 * @param {StyleDom} dom
 * @param {StyleResult} result
 * @param {number} picked index into result.segments
 * @param {(index: number) => Take | null} takeOf the take of a result's take index
 */
function renderProbe(dom, result, picked, takeOf) {
  const s = result.segments[picked];
  const take = takeOf(s.take);
  const fps = take?.fps ?? 1;
  showMessage(dom.probeInfo, message(`style:probe.info${s.role === 'train' ? 'Train' : s.role === 'validation' ? 'Validation' : ''}`, {
    name: take?.name ?? message('style:takeNumber', { number: s.take + 1 }), cycle: s.cycle + 1, task: s.task,
    from: (s.startFrame / fps).toFixed(2), to: (s.endFrame / fps).toFixed(2), startFrame: s.startFrame, endFrame: s.endFrame,
  }));
  for (const mode of MODES) {
    const r = result[mode].results[picked];
    const verdict = dom.verdicts[mode];
    const unseen = r.truthInModel === false;
    const right = r.correct;
    const predicted = el('span', `style-predicted${r.newCategory ? ' new' : ''}`, r.newCategory ? t(`style:${mode}.new`) : r.predicted ?? '');
    if (!r.newCategory) predicted.translate = false;  // a task code or a performer's name
    const truth = el('span', `style-truth ${right === null ? '' : right ? 'right' : 'wrong'}`);
    showMessage(truth, r.truth === null ? message('style:verdict.noTruth')
      : message(unseen ? 'style:verdict.truthUnseen' : 'style:verdict.truth', { mark: right ? '✓' : '✗', truth: r.truth }));
    verdict.replaceChildren(predicted, truth);
    verdict.dataset.predicted = r.predicted ?? 'new';
    verdict.dataset.truth = r.truth ?? '';
    verdict.dataset.correct = right === null ? '' : String(right);
    verdict.title = t('style:verdict.nearest', { mode: t(`style:${mode}.name`), label: r.nearestNeighbour }) +
      (r.accepted ? t('style:verdict.accepted', { labels: r.accepted.join(t('studio:listSeparator')) || t('style:verdict.acceptedNone') }) : '');
    renderScoreBars(dom.bars[mode], Array.from(result[mode].labels), r);
  }
  markPicked(dom.rows, picked);
}

/**
 * The result's lists (cycles, people and tasks to leave out), its segment table, confusion matrices and
 * accuracies; returns the model's status line.
 * @param {StyleDom} dom
 * @param {StyleResult} result
 * @param {(index: number) => Take | null} takeOf
 * @param {(segment: number) => void} pick
 * @returns {Message}
 */
function renderResult(dom, result, takeOf, pick) {
  const segments = result.segments;
  fillSelect(dom.trainCycle, [...new Set(segments.map((s) => s.cycle))].sort((a, b) => a - b)
    .map((c) => [String(c), String(c + 1)]));
  // People by their takes' current names (a rename or a language switch renames them before the next build).
  const people = [...new Set(segments.filter((s) => s.person !== null).map((s) => takeOf(s.take)?.name ?? s.person ?? ''))];
  const tasks = [...new Set(segments.map((s) => s.task))].sort((a, b) => Number(a.slice(1)) - Number(b.slice(1)));
  fillSelect(dom.leaveOut, [['', key('style:leaveOut.nothing')], ...people.map((p) => /** @type {SelectEntry} */ ([`person:${p}`, p])),
    ...tasks.map((task) => /** @type {SelectEntry} */ ([`task:${task}`, message('style:leaveOut.task', { task })]))]);
  renderSegmentRows(dom.rows, result, takeOf, pick);
  for (const mode of MODES) {
    const epsilon = typeof result.epsilon === 'number' ? result.epsilon : result.epsilon[mode];
    dom.epsilon[mode].placeholder = String(epsilon);
    const m = result[mode];
    renderConfusion(dom.confusions[mode], m.confusion);
    dom.accuracies[mode].textContent = m.probes
      ? t('style:accuracy', { correct: m.correct, probes: m.probes, share: percent(m.accuracy), nn: percent(m.nearestNeighbourAccuracy) })
      : t('style:noProbes', { mode: t(`style:${mode}.name`) });
    dom.accuracies[mode].dataset.accuracy = m.accuracy === null ? '' : String(m.accuracy);
  }
  const { people: modelPeople, tasks: modelTasks, ranks } = result.model;
  return message('style:status.model', { people: modelPeople.length, tasks: modelTasks.length, ranks: Array.from(ranks).join('·'),
    segments: segments.length, ms: result.recognitionMs.toFixed(1) });
}

/**
 * The segment to show after a rebuild: the one the user picked when it is still there (same take, start within a
 * few frames), else the first probe of the selected performer.
 * @param {StyleResult} result
 * @param {number[]} resultIds state take id of each result take index
 * @param {{takeId: number, startFrame: number} | null} pickedKey
 * @param {number | null} selectedTakeId
 */
function segmentToShow(result, resultIds, pickedKey, selectedTakeId) {
  const segments = result.segments;
  if (pickedKey) {
    const take = resultIds.indexOf(pickedKey.takeId);
    const kept = segments.findIndex((s) => s.take === take && Math.abs(s.startFrame - pickedKey.startFrame) <= 6);
    if (kept >= 0) return kept;
  }
  const selected = selectedTakeId === null ? -1 : resultIds.indexOf(selectedTakeId);
  return Math.max(0, segments.findIndex((s) => s.role === 'probe' && (selected < 0 || s.take === selected)));
}

/**
 * @param {HTMLElement} container
 * @param {{session: import('../session/analysis-session.js').AnalysisSession, player: {seek: (seconds: number) => void}}} context
 */
export function mountStyleView(container, { session, player }) {
  const { state } = session;
  const dom = buildDom(container);
  let visible = false;
  let built = false;      // the user asked for a model: later changes rebuild it
  let stale = false;      // takes or keyposes changed since the last result
  let generation = 0;
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let settleTimer;
  /** @type {StyleResult | null} the last recognizeStyle result */
  let result = null;
  /** @type {number[]} state take id of result.segments[i].take */
  let resultIds = [];
  let picked = -1;        // index into result.segments
  /** @type {StyleAsk | null} the options the result was computed with */
  let resultOptions = null;
  /** @type {{takeId: number, startFrame: number} | null} the segment the user picked, kept across rebuilds */
  let pickedKey = null;
  /** @type {Message | null} the status line of the last result */
  let modelStatus = null;
  container.dataset.state = 'idle';

  /** @type {Message[]} the status line's messages, drawn again after a language switch */
  let status = [];
  const showStatus = () => dom.status.replaceChildren(...status.flatMap((m, i) => [...(i ? [' · '] : []), ...messageNodes(m)]));
  const setStatus = (/** @type {(Message | null)[]} */ ...messages) => {
    status = /** @type {Message[]} */ (messages.filter(Boolean));
    showStatus();
  };
  const takeOf = (/** @type {number} */ index) => state.takes.find((x) => x.id === resultIds[index]) ?? null;

  const fillProbeOnly = () => fillSelect(dom.probeOnly, [['', key('style:probeOnly.none')],
    ...state.takes.map((x) => /** @type {SelectEntry} */ ([String(x.id), x.name]))]);

  const showSourceChoice = () => {
    const demo = state.takes.some((x) => demoTruthOf(state, x));
    const label = dom.source.parentElement;
    if (label) label.hidden = !demo;
    if (!demo) dom.source.value = KeyposeSource.EXTRACTED;
  };

  const showProbe = () => {
    if (result && picked >= 0) renderProbe(dom, result, picked, takeOf);
  };

  const pick = (/** @type {number} */ segment) => {
    if (!result) return;
    picked = segment;
    showProbe();
    const s = result.segments[segment];
    const take = takeOf(s.take);
    if (!take) return;
    pickedKey = { takeId: take.id, startFrame: s.startFrame };
    state.select(take.id);
    player.seek(s.startFrame / take.fps);
  };

  const showResult = () => {
    if (!result) return;
    modelStatus = renderResult(dom, result, takeOf, pick);
    picked = segmentToShow(result, resultIds, pickedKey, state.selectedTakeId);
    showProbe();
  };

  const compute = async () => {
    clearTimeout(settleTimer);
    stale = false;
    const mine = ++generation;
    const asked = readOptions(dom);
    const ready = session.styleTakes(asked);
    const skippedNote = ready.skipped.length ? message('style:status.skipped', { least: MIN_KEYPOSES, takes: ready.skipped }) : null;
    if (ready.count === 0) {
      container.dataset.state = 'idle';
      setStatus(message(state.takes.length ? 'style:status.waiting' : 'style:status.noTakes'), state.takes.length ? skippedNote : null);
      return;
    }
    container.dataset.state = 'computing';
    dom.build.disabled = true;
    setStatus(message('style:status.building', { count: ready.count }));
    try {
      const { result: r, takeIds } = await session.recognizeStyle(asked);
      if (mine !== generation || !r) return;
      result = r;
      resultIds = takeIds;
      resultOptions = asked;
      container.dataset.state = 'ready';
      showResult();
      setStatus(modelStatus, skippedNote);
    } catch (error) {
      if (mine !== generation) return;
      container.dataset.state = 'error';
      setStatus(message('style:status.failed', { error: errorMessage(error) }));
      state.report('error', message('style:failed', { error: errorMessage(error) }));
    } finally {
      if (mine === generation) dom.build.disabled = false;
    }
  };

  const rebuildSoon = () => {
    if (!built) return;
    stale = true;
    if (!visible) return;
    clearTimeout(settleTimer);
    settleTimer = setTimeout(compute, SETTLE_MS);
  };

  dom.build.addEventListener('click', () => {
    built = true;
    compute();
  });
  for (const control of [dom.source, dom.trainCycle, dom.leaveOut, dom.epsilon.task, dom.epsilon.person, dom.probeOnly]) {
    control.addEventListener('change', rebuildSoon);
  }
  dom.alien.addEventListener('change', () => {
    dom.epsilon.task.disabled = !dom.alien.checked;
    dom.epsilon.person.disabled = !dom.alien.checked;
    rebuildSoon();
  });
  state.on(StateEvent.TAKES, () => {
    showSourceChoice();
    fillProbeOnly();
    rebuildSoon();
  });
  // A left-out person is kept by take: renamed (by the user, or a demo performer by a language switch), it stays out.
  /** @type {number | null} */
  let leftOutTake = null;
  dom.leaveOut.addEventListener('change', () => {
    const value = dom.leaveOut.value;
    leftOutTake = value.startsWith('person:') ? state.takes.find((take) => `person:${take.name}` === value)?.id ?? null : null;
  });
  state.on(StateEvent.TAKE_NAMES, () => {
    fillProbeOnly();
    const take = state.takes.find((x) => x.id === leftOutTake);
    if (take && dom.leaveOut.value !== `person:${take.name}`) {
      dom.leaveOut.append(option(`person:${take.name}`, take.name));
      dom.leaveOut.value = `person:${take.name}`;
    }
    if (result) showResult();
    rebuildSoon();
  });
  onLanguageChanged(() => {
    showStatus();
    if (result) showResult();
  });
  // The demo's truth arrives after its takes: offer the choice once keyposes are there.
  state.on(StateEvent.KEYPOSES, () => {
    showSourceChoice();
    rebuildSoon();
  });
  showSourceChoice();
  fillProbeOnly();

  return {
    /** @param {boolean} show */
    setVisible(show) {
      visible = show;
      container.hidden = !show;
      if (show && stale) compute();
    },
    /** What is on screen, for tests. */
    snapshot() {
      if (!result) return null;
      const shown = result;
      const pickedResult = (/** @type {'task' | 'person'} */ mode) => {
        const r = shown[mode].results[picked];
        return r ? { predicted: r.predicted, truth: r.truth, newCategory: r.newCategory } : null;
      };
      return {
        options: resultOptions, segments: shown.segments.length, probes: shown.task.probes, picked,
        pickedSegment: shown.segments[picked] ?? null,
        model: { people: [...shown.model.people], tasks: [...shown.model.tasks] },
        accuracy: { task: shown.task.accuracy, person: shown.person.accuracy },
        task: pickedResult('task'), person: pickedResult('person'), recognitionMs: shown.recognitionMs,
      };
    },
  };
}
