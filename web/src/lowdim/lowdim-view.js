// The "Eigen motion" view (dissertation chapter 3 in the app): the selected performer's cycle and its
// rebuilds with 1..6 dimensions from the keypose-based and the uniform-based eigen prototype, the eigen space,
// the variance plot and the end-effector errors. The model is computed in the worker when shown and when the
// takes or their keyposes change, and kept there (a handle): only the selected performer's cycle is rebuilt
// and sent, and choosing another performer asks the kept model for its rebuild. Played in sync with
// state.time (looping the cycle).
import './lowdim-view.css';
import { StateEvent } from '../app-state.js';
import { CoreMessage } from '../core/messages.js';
import { localize, onLanguageChanged, t } from '../i18n/i18n.js';
import { errorMessage } from '../ui/error-message.js';
import { message, showMessage } from '../ui/message-text.js';
import { EigenSpaceView, AXIS_COLORS, CURVE_COLOR } from './eigen-space-view.js';
import { renderErrorTable } from './error-table.js';
import { exportPrototypeJson, exportTrc } from './lowdim-export.js';
import { buildLowDimRequest, markedCycle, REBUILT_DIMS } from './lowdim-request.js';
import { ReconstructionFigures, STRETCH_LIMIT } from './reconstruction-figures.js';
import { describeVariance, drawVarianceChart } from './variance-chart.js';

// Keypose analyses arrive one take at a time: wait this long after the last one before computing.
const SETTLE_MS = 300;

function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** An element whose text (and title) are the keys `text` (and `title`), in the current language. */
function tr(tag, className, text, title) {
  return localize(el(tag, className), { text, title });
}

function labelled(key, control) {
  const label = el('label', 'lowdim-control');
  label.append(tr('span', '', key), ' ', control);
  return label;
}

function buildDom(container) {
  const performer = el('select');
  performer.name = 'lowdim-performer';
  const approach = el('select');
  approach.name = 'lowdim-approach';
  for (const value of ['1', '2']) {
    const option = tr('option', '', `lowdim:approach.${value}`, `lowdim:approach.${value}Title`);
    option.value = value;
    approach.append(option);
  }
  const dims = el('input');
  Object.assign(dims, { type: 'range', min: '1', max: String(REBUILT_DIMS.length), step: '1', value: '3', name: 'lowdim-dims' });
  const dimsValue = el('output', 'lowdim-dims-value', '3D');
  const dimsLabel = labelled('lowdim:dimensions', dims);
  dimsLabel.append(dimsValue);
  const stretched = el('input');
  stretched.type = 'checkbox';
  stretched.name = 'lowdim-stretched';
  const exportTrcButton = localize(el('button', 'lowdim-export-trc', 'TRC'), { title: 'lowdim:export.trcTitle' });
  exportTrcButton.type = 'button';
  const exportJsonButton = tr('button', 'lowdim-export-json', 'lowdim:export.prototype', 'lowdim:export.prototypeTitle');
  exportJsonButton.type = 'button';
  const cycleStart = tr('button', 'lowdim-cycle-start', 'lowdim:cycle.start', 'lowdim:cycle.startTitle');
  cycleStart.type = 'button';
  const cycleEnd = tr('button', 'lowdim-cycle-end', 'lowdim:cycle.end', 'lowdim:cycle.endTitle');
  cycleEnd.type = 'button';
  const cycleAuto = tr('button', 'lowdim-cycle-auto', 'lowdim:cycle.auto', 'lowdim:cycle.autoTitle');
  cycleAuto.type = 'button';
  const status = el('span', 'lowdim-status muted');
  status.setAttribute('role', 'status');
  const toolbar = el('div', 'lowdim-toolbar');
  const stretchedLabel = el('label', 'lowdim-control');
  stretchedLabel.append(el('span', 'lowdim-stretched-label'), ' ', stretched);
  toolbar.append(labelled('lowdim:performer', performer), labelled('lowdim:approach.label', approach), dimsLabel,
    stretchedLabel, tr('span', 'lowdim-control', 'lowdim:cycle.label'),
    cycleStart, cycleEnd, cycleAuto, tr('span', 'lowdim-control', 'lowdim:export.label'), exportTrcButton, exportJsonButton);

  const figures = el('div', 'lowdim-figures');
  localize(figures, { ariaLabel: 'lowdim:figures' });
  const figureArea = el('div', 'lowdim-figure-area');
  figureArea.append(figures, status);
  const eigen = el('div', 'lowdim-eigen');
  localize(eigen, { ariaLabel: 'lowdim:eigen.label' });
  const eigenLegend = el('p', 'lowdim-legend muted');
  const space = el('select', 'lowdim-space');
  space.name = 'lowdim-space';
  localize(space, { title: 'lowdim:eigen.spaceTitle' });
  for (const value of ['keypose', 'uniform']) {
    const option = tr('option', '', `lowdim:eigen.space.${value}`);
    option.value = value;
    space.append(option);
  }
  const variance = el('canvas', 'lowdim-variance');
  variance.setAttribute('role', 'img');
  const errors = el('table', 'lowdim-errors');
  const errorNote = tr('p', 'lowdim-legend muted', 'lowdim:errors.note');
  const panel = (className, title, ...children) => {
    const p = el('div', `lowdim-panel ${className}`);
    const heading = el('h2');
    heading.append(tr('span', '', title), ' ');
    p.append(heading, ...children);
    return p;
  };
  const variancePanel = panel('lowdim-variance-panel', 'lowdim:variance.heading', variance);
  variancePanel.firstChild.append(el('span', 'lowdim-math', 'ρ(K′)'));
  const side = el('div', 'lowdim-side');
  const eigenPanel = panel('lowdim-eigen-panel', 'lowdim:eigen.heading', eigen, eigenLegend);
  eigenPanel.firstChild.append(space);
  side.append(eigenPanel, variancePanel,
    panel('lowdim-errors-panel', 'lowdim:errors.heading', errors, errorNote));
  const body = el('div', 'lowdim-body');
  body.append(figureArea, side);
  container.replaceChildren(toolbar, body);
  return { performer, approach, dims, dimsValue, stretched, stretchedLabel, cycleStart, cycleEnd, cycleAuto, exportTrcButton, exportJsonButton, status, figures, eigen,
    eigenLegend, space, variance, errors };
}

/**
 * @param {HTMLElement} container
 * @param {{state: import('../app-state.js').AppState, core: import('../core/core-client.js').CoreClient}} context
 */
export function mountLowDimView(container, { state, core }) {
  const dom = buildDom(container);
  const figures = new ReconstructionFigures(dom.figures);
  const eigen = new EigenSpaceView(dom.eigen);
  let visible = false;
  let dirty = true;
  let generation = 0;
  let settleTimer = null;
  let result = null;      // the last lowDimModel result (its model is kept in the worker under result.handle)
  let resultIds = [];     // state take id of result.takes[i]
  let shownIndex = -1;    // index into result.takes of the performer on screen
  let shown = null;       // that performer's rebuilt cycle (lowDimRebuild's result)
  let rebuildAsked = -1;  // the take index of the rebuild on its way

  const focusIndex = () => Number(dom.dims.value) - 1;
  let statusMessage = '';
  const setStatus = (text) => {
    statusMessage = text;
    showMessage(dom.status, text);
  };
  const showStretchedLabel = () => {
    const limit = Math.round(STRETCH_LIMIT * 100);
    dom.stretchedLabel.firstChild.textContent = t('lowdim:stretched', { limit });
    dom.stretchedLabel.title = t('lowdim:stretchedTitle', { limit });
  };
  showStretchedLabel();

  const fillPerformers = () => {
    dom.performer.replaceChildren(...state.takes.map((take) => {
      const option = el('option', '', take.name);
      option.value = String(take.id);
      option.translate = false;  // a performer's name
      return option;
    }));
    dom.performer.value = String(state.selectedTakeId ?? '');
  };

  const cycleFrame = () => {
    const t = shown && result?.takes[shownIndex];
    if (!t) return 0;
    const length = t.cycle.end - t.cycle.start;
    const frame = Math.floor(state.time * t.fps + 1e-6) - t.cycle.start;
    return ((frame % length) + length) % length;
  };

  const showTime = () => {
    if (!visible || shownIndex < 0) return;
    const frame = cycleFrame();
    figures.setFrame(frame);
    eigen.setFrame(frame);
  };

  const showFocus = () => {
    const i = focusIndex();
    dom.dimsValue.textContent = `${REBUILT_DIMS[i]}D`;
    figures.setFocus(i);
    if (shown) renderErrorTable(dom.errors, Array.from(result.dims), shown.endEffectorError, i);
    if (result) {
      drawVarianceChart(dom.variance, result.variance, result.dims[i]);
      dom.variance.setAttribute('aria-label', describeVariance(result.variance));
    }
    dom.exportTrcButton.textContent = `TRC ${REBUILT_DIMS[i]}D`;
  };

  const curveLabel = () => {
    const s = el('span', '', t('lowdim:eigen.curve'));
    s.style.color = CURVE_COLOR;
    return s;
  };

  // The selected performer's rebuild from the kept model, unless it is the one on screen or on its way.
  const rebuildSelected = async () => {
    const index = Math.max(0, resultIds.indexOf(state.selectedTakeId));
    if (index === shown?.take || index === rebuildAsked) return;
    const mine = generation;
    rebuildAsked = index;
    try {
      const r = await core.call(CoreMessage.LOW_DIM_REBUILD, { handle: result.handle, take: index });
      if (mine !== generation || rebuildAsked !== index) return;
      rebuildAsked = -1;
      shown = r;
      showPerformer();
    } catch {
      // The kept model is gone (a restarted worker has none): compute it again, showing this performer.
      if (mine !== generation) return;
      rebuildAsked = -1;
      dirty = true;
      compute();
    }
  };

  // The legend under the eigen space and the status line: text only, drawn again after a language switch.
  const describePerformer = () => {
    const r = result.takes[shownIndex];
    const uniformSpace = dom.space.value === 'uniform';
    const axes = Array.from(result.eigenAxes);
    const name = el('span', '', state.takes.find((x) => x.id === resultIds[shownIndex])?.name ?? '');
    name.translate = false;
    dom.eigenLegend.replaceChildren(
      ...axes.map((axis, a) => {
        const s = el('span', 'lowdim-axis', axis);
        s.style.color = AXIS_COLORS[a];
        return s;
      }),
      el('span', '', ` · ${t(uniformSpace ? 'lowdim:eigen.pointsUniform' : 'lowdim:eigen.pointsKeyposes')} · `),
      curveLabel(), ': ', name);
    const cycleSeconds = (r.cycle.end - r.cycle.start) / r.fps;
    const marked = markedCycle(state.cycles.get(resultIds[shownIndex]));
    setStatus(message(marked ? 'lowdim:status.markedCycle' : 'lowdim:status.foundCycle', {
      start: r.cycle.start, end: r.cycle.end, seconds: cycleSeconds.toFixed(2), keyposes: r.keyposeFrames.length, performers: message('lowdim:status.performers', { count: result.takes.length }),
    }));
  };

  const showPerformer = () => {
    if (!result) return;
    const index = Math.max(0, resultIds.indexOf(state.selectedTakeId));
    if (shown?.take !== index) {
      rebuildSelected();
      if (!shown) return;
    }
    shownIndex = shown.take;
    figures.setData({ original: shown.original, keypose: shown.keypose, uniform: shown.uniform, dims: Array.from(result.dims) });
    const uniformSpace = dom.space.value === 'uniform';
    eigen.setData(uniformSpace ? result.eigenUniformPoses : result.eigenKeyposes,
      uniformSpace ? shown.eigenCurveUniform : shown.eigenCurve, shownIndex);
    describePerformer();
    showFocus();
    showTime();
  };

  // The worker keeps one model: the one before is forgotten.
  const forgetModel = () => {
    if (result) core.call(CoreMessage.LOW_DIM_RELEASE, { handle: result.handle }).catch(() => {});
    result = null;
    shown = null;
    rebuildAsked = -1;
  };

  const compute = async () => {
    clearTimeout(settleTimer);
    if (!visible) return;  // hidden since it was scheduled: computed when shown again (still dirty)
    dirty = false;
    const mine = ++generation;
    const { args, transfer, takeIds } = buildLowDimRequest(state, Number(dom.approach.value));
    if (args.takes.length === 0) {
      forgetModel();
      shownIndex = -1;
      figures.clear();
      eigen.clear();
      dom.errors.replaceChildren();
      dom.variance.getContext('2d').clearRect(0, 0, dom.variance.width, dom.variance.height);
      container.dataset.state = 'empty';
      setStatus(message(state.takes.length ? 'lowdim:status.waiting' : 'lowdim:status.noTakes'));
      return;
    }
    setStatus(message('lowdim:status.computing', { count: args.takes.length }));
    container.dataset.state = 'computing';
    try {
      const show = Math.max(0, takeIds.indexOf(state.selectedTakeId));
      const r = await core.call(CoreMessage.LOW_DIM_MODEL, { ...args, show }, { transfer });
      if (mine !== generation) {
        core.call(CoreMessage.LOW_DIM_RELEASE, { handle: r.handle }).catch(() => {});
        return;
      }
      forgetModel();
      result = r;
      shown = r.shown;
      resultIds = takeIds;
      container.dataset.state = 'ready';
      showPerformer();
    } catch (error) {
      if (mine !== generation) return;
      container.dataset.state = 'error';
      setStatus(message('lowdim:status.failed', { error: errorMessage(error) }));
      state.report('error', message('lowdim:failed', { error: errorMessage(error) }));
    }
  };

  const invalidate = () => {
    dirty = true;
    if (!visible) return;
    clearTimeout(settleTimer);
    settleTimer = setTimeout(compute, SETTLE_MS);
  };

  state.on(StateEvent.TAKES, () => {
    fillPerformers();
    invalidate();
  });
  state.on(StateEvent.KEYPOSES, invalidate);
  state.on(StateEvent.CYCLES, invalidate);
  // Marking a cycle: each end at the playhead, in the selected performer's frames.
  const markCycle = (end) => {
    const take = state.selectedTake;
    if (!take) return;
    const frame = Math.min(take.frameCount - 1, Math.max(0, Math.round(state.time * take.fps)));
    state.setCycle(take.id, { ...state.cycles.get(take.id), [end]: frame });
    const cycle = state.cycles.get(take.id);
    if (cycle.start !== undefined && cycle.end !== undefined && !markedCycle(cycle)) {
      state.report('warning', message('lowdim:cycle.backwards', { take: take.name, start: cycle.start, end: cycle.end }));
    }
  };
  dom.cycleStart.addEventListener('click', () => markCycle('start'));
  dom.cycleEnd.addEventListener('click', () => markCycle('end'));
  dom.cycleAuto.addEventListener('click', () => state.selectedTake && state.setCycle(state.selectedTake.id, null));
  state.on(StateEvent.SELECTION, () => {
    dom.performer.value = String(state.selectedTakeId ?? '');
    if (visible) showPerformer();
  });
  state.on(StateEvent.TIME, showTime);
  dom.performer.addEventListener('change', () => {
    const take = state.takes.find((t) => String(t.id) === dom.performer.value);
    if (take) state.select(take.id);
  });
  dom.approach.addEventListener('change', () => {
    dirty = true;
    if (visible) compute();
  });
  dom.dims.addEventListener('input', showFocus);
  dom.space.addEventListener('change', () => { if (visible) showPerformer(); });
  dom.stretched.addEventListener('change', () => figures.setMarkStretched(dom.stretched.checked));
  new ResizeObserver(() => { if (visible && result) showFocus(); }).observe(dom.variance);

  dom.exportTrcButton.addEventListener('click', async () => {
    const t = shown && result?.takes[shownIndex];
    if (!t) return;
    const i = focusIndex();
    const name = state.takes.find((x) => x.id === resultIds[shownIndex])?.name ?? 'take';
    try {
      await exportTrc(core, shown.keypose[i], t.fps, `${name}-keypose-${result.dims[i]}d-approach${result.prototype.approach}`);
    } catch (error) {
      state.report('error', message('lowdim:export.trcFailed', { error: errorMessage(error) }));
    }
  });
  dom.exportJsonButton.addEventListener('click', () => {
    if (!result) return;
    exportPrototypeJson(result, resultIds.map((id) => state.takes.find((x) => x.id === id)?.name ?? String(id)));
  });
  fillPerformers();
  state.on(StateEvent.TAKE_NAMES, () => {
    fillPerformers();
    if (result && shownIndex >= 0) describePerformer();
  });
  onLanguageChanged(() => {
    showStretchedLabel();
    if (result && shownIndex >= 0) {
      describePerformer();
      showFocus();  // the error table's and the variance chart's words
    } else {
      showMessage(dom.status, statusMessage);
    }
  });

  return {
    setVisible(show) {
      visible = show;
      container.hidden = !show;
      if (show && dirty) compute();
      else if (show) showPerformer();
    },
    /** What is on screen, for tests: the result's numbers for the shown performer. */
    snapshot() {
      const t = shown && result?.takes[shownIndex];
      return t ? {
        dims: Array.from(result.dims), approach: result.prototype.approach, performer: resultIds[shownIndex], model: result.handle,
        takes: result.takes.length, cycle: { ...t.cycle }, frame: cycleFrame(),
        variance: { keypose: Array.from(result.variance.keypose), uniform: Array.from(result.variance.uniform) },
        endEffectorError: { keypose: Array.from(shown.endEffectorError.keypose), uniform: Array.from(shown.endEffectorError.uniform) },
        figureRows: { keypose: shown.keypose.length, uniform: shown.uniform.length }, eigenKeyposes: result.eigenKeyposes.order.length,
        stretchedLimbs: dom.stretched.checked
          ? { keypose: [...figures.stretchedCounts.keypose], uniform: [...figures.stretchedCounts.uniform] } : null,
      } : null;
    },
  };
}
