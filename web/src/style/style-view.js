// The "Style" view (dissertation chapter 4 in the app): the loaded performers' takes cut into task segments
// at their keyposes, one cycle per person builds the multi-factor tensor model, and every segment is
// recognised as a task and as a person — with alien recognition, assigned to a known category or declared
// new. A picked segment shows its scores; the confusion matrices show all probes of the other cycles.
// Computed in the worker on "Build the model", again when an option changes or the keyposes change after.
import './style-view.css';
import { StateEvent } from '../app-state.js';
import { CoreMessage } from '../core/messages.js';
import { renderConfusion } from './confusion-table.js';
import { renderScoreBars } from './score-bars.js';
import { markPicked, renderSegmentRows } from './segment-table.js';
import { buildStyleRequest, demoTruthOf, KeyposeSource, MIN_KEYPOSES } from './style-request.js';

// Keypose analyses arrive one take at a time: wait this long after the last one before rebuilding.
const SETTLE_MS = 400;
const MODES = [['task', 'Task'], ['person', 'Person']];

function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

function labelled(text, control, title) {
  const label = el('label', 'style-control');
  label.append(document.createTextNode(text), control);
  if (title) label.title = title;
  return label;
}

function option(value, text) {
  const o = el('option', '', text);
  o.value = value;
  return o;
}

function percent(share) {
  return share === null || share === undefined ? '–' : `${(100 * share).toFixed(1)} %`;
}

function buildDom(container) {
  const build = el('button', 'style-build primary', 'Build the model');
  build.type = 'button';
  build.title = 'Train the tensor model on one cycle of every performer and recognise every other segment';
  const source = el('select');
  source.name = 'style-keyposes';
  source.append(option(KeyposeSource.EXTRACTED, 'extracted'), option(KeyposeSource.TRUTH, 'demo truth'));
  const trainCycle = el('select');
  trainCycle.name = 'style-train-cycle';
  trainCycle.append(option('0', '1'));
  const alien = el('input');
  alien.type = 'checkbox';
  alien.name = 'style-alien';
  // Empty: the core's threshold share (shown as the placeholder once a result says which it used).
  const epsilonInput = (mode) => {
    const input = el('input');
    Object.assign(input, { type: 'number', min: '0', max: '0.95', step: '0.01', name: `style-epsilon-${mode}`, disabled: true });
    return input;
  };
  const epsilon = { task: epsilonInput('task'), person: epsilonInput('person') };
  const leaveOut = el('select');
  leaveOut.name = 'style-leave-out';
  leaveOut.append(option('', 'nothing'));
  const probeOnly = el('select');
  probeOnly.name = 'style-probe-only';
  probeOnly.append(option('', 'none'));
  const status = el('span', 'style-status muted');
  status.setAttribute('role', 'status');
  const toolbar = el('div', 'style-toolbar');
  toolbar.append(build,
    labelled('Keyposes ', source, 'Which keyposes cut the takes into segments'),
    labelled('Train on cycle ', trainCycle, 'The cycle of every performer whose segments build the tensor'),
    labelled('Alien ', alien, 'Alien components (4.4.2): a probe outside every trained range is declared new'),
    labelled('ε task ', epsilon.task, 'Threshold share of the trained and the probe\'s variation in task recognition (empty: the method\'s, Table 4.3)'),
    labelled('ε person ', epsilon.person, 'Threshold share of the trained and the probe\'s variation in person recognition (empty: the method\'s, Table 4.2)'),
    labelled('Leave out ', leaveOut, 'Keep one performer or task out of the model, to see it declared new'),
    labelled('Unlabelled ', probeOnly, 'A take recognised without its name: never trained on, no truth (e.g. a take you dropped)'),
    status);

  const table = el('table', 'style-segments');
  const head = el('thead');
  const headRow = el('tr');
  for (const [text, title] of [['Performer'], ['Cycle'], ['Task'], ['Time'], ['', 'model: in the tensor · F_k: sets the trained variation'],
    ['T', 'task recognised right'], ['P', 'person recognised right']]) {
    const th = el('th', '', text);
    th.scope = 'col';
    if (title) th.title = title;
    headRow.append(th);
  }
  head.append(headRow);
  const rows = el('tbody');
  table.append(head, rows);
  const list = el('div', 'style-list');
  list.append(table);

  const probeTitle = el('h2', 'style-probe-title', 'Probe');
  const probeInfo = el('p', 'style-probe-info muted', 'Build the model, then pick a segment.');
  const verdicts = {};
  const bars = {};
  const confusions = {};
  const accuracies = {};
  const probeColumns = el('div', 'style-probe-columns');
  const confusionColumns = el('div', 'style-confusion-columns');
  for (const [mode, name] of MODES) {
    const column = el('div', 'style-probe-mode');
    column.dataset.mode = mode;
    verdicts[mode] = el('p', 'style-verdict');
    verdicts[mode].dataset.mode = mode;
    bars[mode] = el('div', 'style-bars');
    bars[mode].setAttribute('aria-label', `${name} scores`);
    column.append(el('h3', '', name), verdicts[mode], bars[mode]);
    probeColumns.append(column);

    const panel = el('div', 'style-confusion-panel');
    panel.dataset.mode = mode;
    confusions[mode] = el('table', 'style-confusion');
    confusions[mode].setAttribute('aria-label', `${name} confusion matrix`);
    accuracies[mode] = el('p', 'style-accuracy');
    accuracies[mode].dataset.mode = mode;
    panel.append(el('h3', '', `${name} recognition`), accuracies[mode], confusions[mode]);
    confusionColumns.append(panel);
  }
  const probe = el('div', 'style-panel style-probe');
  probe.append(probeTitle, probeInfo, probeColumns);
  const confusion = el('div', 'style-panel');
  confusion.append(el('h2', '', 'Confusion · the probes of the other cycles'), confusionColumns);
  const side = el('div', 'style-side');
  side.append(probe, confusion);
  const body = el('div', 'style-body');
  body.append(list, side);
  container.replaceChildren(toolbar, body);
  return { build, source, trainCycle, alien, epsilon, leaveOut, probeOnly, status, rows, probeInfo, verdicts, bars, confusions, accuracies };
}

function fillSelect(select, entries) {
  const value = select.value;
  select.replaceChildren(...entries.map(([v, text]) => option(v, text)));
  if (entries.some(([v]) => v === value)) select.value = value;
}

export function mountStyleView(container, { state, core, player }) {
  const dom = buildDom(container);
  let visible = false;
  let built = false;      // the user asked for a model: later changes rebuild it
  let stale = false;      // takes or keyposes changed since the last result
  let generation = 0;
  let settleTimer = null;
  let result = null;      // the last recognizeStyle result
  let resultIds = [];     // state take id of result.segments[i].take
  let picked = -1;        // index into result.segments
  let resultOptions = null;  // the options the result was computed with
  let pickedKey = null;   // {takeId, startFrame} of the segment the user picked, kept across rebuilds
  container.dataset.state = 'idle';

  const setStatus = (text) => { dom.status.textContent = text; };
  const takeOf = (index) => state.takes.find((t) => t.id === resultIds[index]) ?? null;

  const fillProbeOnly = () => fillSelect(dom.probeOnly, [['', 'none'], ...state.takes.map((t) => [String(t.id), t.name])]);

  const showSourceChoice = () => {
    const demo = state.takes.some((t) => demoTruthOf(state, t));
    dom.source.parentElement.hidden = !demo;
    if (!demo) dom.source.value = KeyposeSource.EXTRACTED;
  };

  const options = () => {
    const colon = dom.leaveOut.value.indexOf(':');
    const kind = colon > 0 ? dom.leaveOut.value.slice(0, colon) : '';
    const label = dom.leaveOut.value.slice(colon + 1);
    // Only what the user typed: the core has the defaults.
    const epsilon = {};
    for (const mode of ['task', 'person']) {
      const input = dom.epsilon[mode];
      if (input.value !== '' && Number.isFinite(Number(input.value))) epsilon[mode] = Number(input.value);
    }
    return {
      source: dom.source.value, trainCycle: Number(dom.trainCycle.value), alien: dom.alien.checked, epsilon,
      leaveOut: kind === 'person' ? { person: label } : kind === 'task' ? { task: label } : {},
      probeOnlyTakeId: dom.probeOnly.value ? Number(dom.probeOnly.value) : null,
    };
  };

  const showProbe = () => {
    if (!result || picked < 0) return;
    const s = result.segments[picked];
    const take = takeOf(s.take);
    const fps = take?.fps ?? 1;
    dom.probeInfo.textContent = `${take?.name ?? `take ${s.take + 1}`} · cycle ${s.cycle + 1} · ${s.task} · ` +
      `${(s.startFrame / fps).toFixed(2)}–${(s.endFrame / fps).toFixed(2)} s (frames ${s.startFrame}–${s.endFrame})` +
      (s.role === 'train' ? ' · in the model' : s.role === 'validation' ? ' · sets F_k' : '');
    for (const [mode, name] of MODES) {
      const r = result[mode].results[picked];
      const verdict = dom.verdicts[mode];
      const unseen = r.truthInModel === false;
      const right = r.correct;
      verdict.replaceChildren(
        el('span', `style-predicted${r.newCategory ? ' new' : ''}`, r.newCategory ? `new ${mode}` : r.predicted),
        el('span', `style-truth ${right === null ? '' : right ? 'right' : 'wrong'}`,
          r.truth === null ? 'no truth' : `${right ? '✓' : '✗'} truth ${r.truth}${unseen ? ' (not in the model)' : ''}`));
      verdict.dataset.predicted = r.predicted ?? 'new';
      verdict.dataset.truth = r.truth ?? '';
      verdict.dataset.correct = right === null ? '' : String(right);
      verdict.title = `${name}: nearest neighbour says ${r.nearestNeighbour}` +
        (r.accepted ? ` · within the trained range of: ${r.accepted.join(', ') || 'none'}` : '');
      renderScoreBars(dom.bars[mode], Array.from(result[mode].labels), r);
    }
    markPicked(dom.rows, picked);
  };

  const pick = (segment) => {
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
    const segments = result.segments;
    fillSelect(dom.trainCycle, [...new Set(segments.map((s) => s.cycle))].sort((a, b) => a - b)
      .map((c) => [String(c), String(c + 1)]));
    const people = [...new Set(segments.filter((s) => s.person !== null).map((s) => s.person))];
    const tasks = [...new Set(segments.map((s) => s.task))].sort((a, b) => Number(a.slice(1)) - Number(b.slice(1)));
    fillSelect(dom.leaveOut, [['', 'nothing'], ...people.map((p) => [`person:${p}`, p]), ...tasks.map((t) => [`task:${t}`, `task ${t}`])]);
    renderSegmentRows(dom.rows, result, takeOf, pick);
    for (const mode of ['task', 'person']) dom.epsilon[mode].placeholder = String(result.epsilon[mode]);
    for (const [mode, name] of MODES) {
      const m = result[mode];
      renderConfusion(dom.confusions[mode], m.confusion);
      dom.accuracies[mode].textContent = m.probes
        ? `${m.correct} of ${m.probes} probes right (${percent(m.accuracy)}) · NN ${percent(m.nearestNeighbourAccuracy)}`
        : `${name}: no labelled probes`;
      dom.accuracies[mode].dataset.accuracy = m.accuracy === null ? '' : String(m.accuracy);
      dom.accuracies[mode].title = 'NN: a plain nearest neighbour on the same normalised segments, for comparison';
    }
    const { people: p, tasks: t, ranks } = result.model;
    setStatus(`model: ${p.length} people × ${t.length} tasks (ranks ${Array.from(ranks).join('·')}) · ` +
      `${segments.length} segments · ${result.recognitionMs.toFixed(1)} ms per recognition`);
    // Keep the picked segment when it is still there (same take, start within a few frames); else the first
    // probe of the selected performer.
    picked = -1;
    if (pickedKey) {
      const take = resultIds.indexOf(pickedKey.takeId);
      picked = segments.findIndex((s) => s.take === take && Math.abs(s.startFrame - pickedKey.startFrame) <= 6);
    }
    if (picked < 0) {
      const selected = resultIds.indexOf(state.selectedTakeId);
      picked = Math.max(0, segments.findIndex((s) => s.role === 'probe' && (selected < 0 || s.take === selected)));
    }
    showProbe();
  };

  const compute = async () => {
    clearTimeout(settleTimer);
    stale = false;
    const mine = ++generation;
    const asked = options();
    const { args, transfer, takeIds, skipped } = buildStyleRequest(state, asked);
    const skippedNote = skipped.length ? ` · left out for too few keyposes (< ${MIN_KEYPOSES}): ${skipped.join(', ')}` : '';
    if (args.takes.length === 0) {
      container.dataset.state = 'idle';
      setStatus(state.takes.length ? `waiting for the keyposes…${skippedNote}` : 'no takes loaded: open motion capture files or the demo');
      return;
    }
    container.dataset.state = 'computing';
    dom.build.disabled = true;
    setStatus(`building the model of ${args.takes.length} performers and recognising their segments…`);
    try {
      const r = await core.call(CoreMessage.STYLE_RECOGNIZE, args, { transfer });
      if (mine !== generation) return;
      result = r;
      resultIds = takeIds;
      resultOptions = asked;
      container.dataset.state = 'ready';
      showResult();
      dom.status.textContent += skippedNote;
    } catch (error) {
      if (mine !== generation) return;
      container.dataset.state = 'error';
      setStatus(`could not be built: ${error.message}`);
      state.report('error', `Style: ${error.message}`);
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
  // The demo's truth arrives after its takes: offer the choice once keyposes are there.
  state.on(StateEvent.KEYPOSES, () => {
    showSourceChoice();
    rebuildSoon();
  });
  showSourceChoice();
  fillProbeOnly();

  return {
    setVisible(show) {
      visible = show;
      container.hidden = !show;
      if (show && stale) compute();
    },
    /** What is on screen, for tests. */
    snapshot() {
      if (!result) return null;
      const pickedResult = (mode) => {
        const r = result[mode].results[picked];
        return r ? { predicted: r.predicted, truth: r.truth, newCategory: r.newCategory } : null;
      };
      return {
        options: resultOptions, segments: result.segments.length, probes: result.task.probes, picked,
        pickedSegment: result.segments[picked] ?? null,
        model: { people: [...result.model.people], tasks: [...result.model.tasks] },
        accuracy: { task: result.task.accuracy, person: result.person.accuracy },
        task: pickedResult('task'), person: pickedResult('person'), recognitionMs: result.recognitionMs,
      };
    },
  };
}
