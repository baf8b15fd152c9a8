// The "Eigen motion" view (dissertation chapter 3 in the app): the selected performer's cycle and its
// rebuilds with 1..6 dimensions from the keypose-based and the uniform-based eigen prototype, the eigen space,
// the variance plot and the end-effector errors. It renders the session's eigen analysis
// (web/src/session/eigen-analysis.js: the model kept in the worker, the shown performer's rebuild) and sends
// intents (show me, this approach, mark a cycle); it never calls the core. Played in sync with state.time
// (looping the cycle). A dance that does not repeat shows the core's excerpt, said in words in the status line.
import './lowdim-view.css';
import { StateEvent } from '../app-state.js';
import { localize, onLanguageChanged, t } from '../i18n/i18n.js';
import { errorMessage } from '../ui/error-message.js';
import { message, showMessage } from '../ui/message-text.js';
import { EigenSpaceView, AXIS_COLORS, CURVE_COLOR } from './eigen-space-view.js';
import { renderErrorTable } from './error-table.js';
import { exportPrototypeJson, exportTrc } from './lowdim-export.js';
import { REBUILT_DIMS } from '../session/lowdim-request.js';
import { ReconstructionFigures, STRETCH_LIMIT } from './reconstruction-figures.js';
import { describeVariance, drawVarianceChart } from './variance-chart.js';

/** The status line's key for each source of a take's cycle (boundary.d.ts CycleSource). */
const CYCLE_STATUS = { found: 'lowdim:status.foundCycle', marked: 'lowdim:status.markedCycle', excerpt: 'lowdim:cycle.excerpt' };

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
 * An element whose text (and title) are the keys `text` (and `title`), in the current language.
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {string} className
 * @param {string} text
 * @param {string} [title]
 */
function tr(tag, className, text, title) {
  return localize(el(tag, className), { text, title });
}

/** @param {string} key @param {HTMLElement} control */
function labelled(key, control) {
  const label = el('label', 'lowdim-control');
  label.append(tr('span', '', key), ' ', control);
  return label;
}

/** @param {HTMLElement} container */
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
  // A panel with its heading (and what follows the heading's text, after it).
  const panel = (/** @type {string} */ className, /** @type {string} */ title, /** @type {HTMLElement[]} */ headingExtra,
    /** @type {HTMLElement[]} */ ...children) => {
    const p = el('div', `lowdim-panel ${className}`);
    const heading = el('h2');
    heading.append(tr('span', '', title), ' ', ...headingExtra);
    p.append(heading, ...children);
    return p;
  };
  const variancePanel = panel('lowdim-variance-panel', 'lowdim:variance.heading', [el('span', 'lowdim-math', 'ρ(K′)')], variance);
  const side = el('div', 'lowdim-side');
  const eigenPanel = panel('lowdim-eigen-panel', 'lowdim:eigen.heading', [space], eigen, eigenLegend);
  side.append(eigenPanel, variancePanel,
    panel('lowdim-errors-panel', 'lowdim:errors.heading', [], errors, errorNote));
  const body = el('div', 'lowdim-body');
  body.append(figureArea, side);
  container.replaceChildren(toolbar, body);
  return { performer, approach, dims, dimsValue, stretched, stretchedLabel, cycleStart, cycleEnd, cycleAuto, exportTrcButton, exportJsonButton, status, figures, eigen,
    eigenLegend, space, variance, errors };
}

/**
 * @typedef {ReturnType<typeof buildDom>} LowDimDom
 * @typedef {import('../session/analysis-session.js').AnalysisSession} AnalysisSession
 */

/**
 * What the view draws from the session's eigen analysis: the figures, the eigen space, the variance chart, the
 * error table and the status line, each drawn again on a change, a new frame or a language switch.
 * @param {HTMLElement} container
 * @param {LowDimDom} dom
 * @param {AnalysisSession} session
 */
function eigenRenderer(container, dom, session) {
  const { state, eigen: analysis } = session;
  const figures = new ReconstructionFigures(dom.figures);
  const eigen = new EigenSpaceView(dom.eigen);
  const focusIndex = () => Number(dom.dims.value) - 1;
  /** @type {import('../ui/message-text.js').Message | string} */
  let statusMessage = '';
  const setStatus = (/** @type {import('../ui/message-text.js').Message | string} */ text) => {
    statusMessage = text;
    showMessage(dom.status, text);
  };

  const cycleFrame = () => {
    const take = analysis.shownTake();
    if (!take) return 0;
    const length = take.cycle.end - take.cycle.start;
    const frame = Math.floor(state.time * take.fps + 1e-6) - take.cycle.start;
    return ((frame % length) + length) % length;
  };

  const showTime = () => {
    if (container.hidden || !analysis.shown) return;
    const frame = cycleFrame();
    figures.setFrame(frame);
    eigen.setFrame(frame);
  };

  const showFocus = () => {
    const i = focusIndex();
    const { result, shown } = analysis;
    dom.dimsValue.textContent = `${REBUILT_DIMS[i]}D`;
    figures.setFocus(i);
    if (result && shown) renderErrorTable(dom.errors, Array.from(result.dims), shown.endEffectorError, i);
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

  // The legend under the eigen space and the status line: text only, drawn again after a language switch.
  const describePerformer = () => {
    const r = analysis.shownTake();
    const { result } = analysis;
    if (!r || !result) return;
    const uniformSpace = dom.space.value === 'uniform';
    const name = el('span', '', state.takes.find((x) => x.id === analysis.shownTakeId())?.name ?? '');
    name.translate = false;
    dom.eigenLegend.replaceChildren(
      ...Array.from(result.eigenAxes).map((axis, a) => {
        const s = el('span', 'lowdim-axis', axis);
        s.style.color = AXIS_COLORS[a];
        return s;
      }),
      el('span', '', ` · ${t(uniformSpace ? 'lowdim:eigen.pointsUniform' : 'lowdim:eigen.pointsKeyposes')} · `),
      curveLabel(), ': ', name);
    const cycleSeconds = (r.cycle.end - r.cycle.start) / r.fps;
    container.dataset.cycle = r.cycle.source;
    setStatus(message(CYCLE_STATUS[r.cycle.source] ?? CYCLE_STATUS.found, {
      start: r.cycle.start, end: r.cycle.end, seconds: cycleSeconds.toFixed(2), keyposes: r.keyposeFrames.length,
      performers: message('lowdim:status.performers', { count: result.takes.length }),
    }));
  };

  const showPerformer = () => {
    const { result, shown } = analysis;
    if (!result || !shown) return;
    figures.setData({ original: shown.original, keypose: shown.keypose, uniform: shown.uniform, dims: Array.from(result.dims) });
    const uniformSpace = dom.space.value === 'uniform';
    eigen.setData(uniformSpace ? result.eigenUniformPoses : result.eigenKeyposes,
      uniformSpace ? shown.eigenCurveUniform : shown.eigenCurve, shown.take);
    describePerformer();
    showFocus();
    showTime();
  };

  const clear = () => {
    figures.clear();
    eigen.clear();
    dom.errors.replaceChildren();
    dom.variance.getContext('2d')?.clearRect(0, 0, dom.variance.width, dom.variance.height);
  };

  /** The analysis changed: its status, its model or the shown performer. */
  const render = () => {
    container.dataset.state = analysis.status;
    if (analysis.status === 'ready') showPerformer();
    else {
      if (analysis.status === 'empty') clear();
      delete container.dataset.cycle;
      setStatus(analysis.statusMessage);
    }
  };

  const relabel = () => {
    if (analysis.status === 'ready' && analysis.shown) {
      describePerformer();
      showFocus();  // the error table's and the variance chart's words
    } else {
      showMessage(dom.status, statusMessage);
    }
  };
  return { figures, render, showTime, showFocus, showPerformer, describePerformer, relabel, cycleFrame, focusIndex };
}

/**
 * The toolbar's controls as intents to the session; the exports of what is on screen.
 * @param {LowDimDom} dom
 * @param {AnalysisSession} session
 * @param {ReturnType<typeof eigenRenderer>} view
 */
function wireControls(dom, session, view) {
  const { state, eigen: analysis } = session;
  dom.cycleStart.addEventListener('click', () => session.markCycle('start'));
  dom.cycleEnd.addEventListener('click', () => session.markCycle('end'));
  dom.cycleAuto.addEventListener('click', () => session.forgetCycle());
  dom.performer.addEventListener('change', () => {
    const take = state.takes.find((x) => String(x.id) === dom.performer.value);
    if (take) state.select(take.id);
  });
  dom.approach.addEventListener('change', () => analysis.setApproach(Number(dom.approach.value)));
  dom.dims.addEventListener('input', view.showFocus);
  dom.space.addEventListener('change', () => { if (analysis.status === 'ready') view.showPerformer(); });
  dom.stretched.addEventListener('change', () => view.figures.setMarkStretched(dom.stretched.checked));
  new ResizeObserver(() => { if (analysis.result) view.showFocus(); }).observe(dom.variance);

  dom.exportTrcButton.addEventListener('click', async () => {
    const { result, shown } = analysis;
    const take = analysis.shownTake();
    if (!take || !result || !shown) return;
    const i = view.focusIndex();
    const name = state.takes.find((x) => x.id === analysis.shownTakeId())?.name ?? 'take';
    try {
      await exportTrc(session, shown.keypose[i], take.fps, `${name}-keypose-${result.dims[i]}d-approach${result.prototype.approach}`);
    } catch (error) {
      state.report('error', message('lowdim:export.trcFailed', { error: errorMessage(error) }));
    }
  });
  dom.exportJsonButton.addEventListener('click', () => {
    const { result } = analysis;
    if (!result) return;
    exportPrototypeJson(result, analysis.takeIds.map((id) => state.takes.find((x) => x.id === id)?.name ?? String(id)));
  });
}

/**
 * @param {HTMLElement} container
 * @param {{session: AnalysisSession}} context
 */
export function mountLowDimView(container, { session }) {
  const { state, eigen: analysis } = session;
  const dom = buildDom(container);
  const view = eigenRenderer(container, dom, session);
  const showStretchedLabel = () => {
    const limit = Math.round(STRETCH_LIMIT * 100);
    const label = /** @type {HTMLElement} */ (dom.stretchedLabel.firstChild);
    label.textContent = t('lowdim:stretched', { limit });
    dom.stretchedLabel.title = t('lowdim:stretchedTitle', { limit });
  };
  const fillPerformers = () => {
    dom.performer.replaceChildren(...state.takes.map((take) => {
      const option = /** @type {HTMLOptionElement} */ (el('option', '', take.name));
      option.value = String(take.id);
      option.translate = false;  // a performer's name
      return option;
    }));
    dom.performer.value = String(state.selectedTakeId ?? '');
  };
  showStretchedLabel();
  wireControls(dom, session, view);
  state.on(StateEvent.EIGEN, view.render);
  state.on(StateEvent.TAKES, fillPerformers);
  state.on(StateEvent.SELECTION, () => { dom.performer.value = String(state.selectedTakeId ?? ''); });
  state.on(StateEvent.TIME, view.showTime);
  state.on(StateEvent.TAKE_NAMES, () => {
    fillPerformers();
    if (analysis.shown) view.describePerformer();
  });
  onLanguageChanged(() => {
    showStretchedLabel();
    view.relabel();
  });
  fillPerformers();

  return {
    /** @param {boolean} show */
    setVisible(show) {
      container.hidden = !show;
      analysis.want(show);
      if (show) view.render();
    },
    /** What is on screen, for tests and Learn: the result's numbers for the shown performer. */
    snapshot() {
      const { result, shown } = analysis;
      const take = analysis.shownTake();
      return take && result && shown ? {
        dims: Array.from(result.dims), approach: result.prototype.approach, performer: analysis.shownTakeId(), model: result.handle,
        takes: result.takes.length, cycle: { ...take.cycle }, keyposes: take.keyposeFrames.length, frame: view.cycleFrame(),
        variance: { keypose: Array.from(result.variance.keypose), uniform: Array.from(result.variance.uniform) },
        endEffectorError: { keypose: Array.from(shown.endEffectorError.keypose), uniform: Array.from(shown.endEffectorError.uniform) },
        figureRows: { keypose: shown.keypose.length, uniform: shown.uniform.length }, eigenKeyposes: result.eigenKeyposes.order.length,
        stretchedLimbs: dom.stretched.checked
          ? { keypose: [...view.figures.stretchedCounts.keypose], uniform: [...view.figures.stretchedCounts.uniform] } : null,
      } : null;
    },
  };
}
