// The study page's composition root: which study (link, this device's saved study, or the default), who the
// participant is (Prolific, MTurk, anonymous, kiosk visitor), the stimuli from the core worker, the stored
// session to resume, then the jsPsych timeline, and at the end: saved, optionally posted, then redirected.
import 'jspsych/css/jspsych.css';
import './study.css';
import { initJsPsych } from 'jspsych';
import { version as appVersion } from '../../../package.json';
import { CoreClient } from '../core/core-client.js';
import { requestFullscreen, startIdleTimer } from './kiosk-mode.js';
import { renderOwnerView } from './owner-view.js';
import { askForPin } from './pin-gate.js';
import { platformIdentity } from './platform-ids.js';
import { registerStudyServiceWorker } from './register-service-worker.js';
import { openResponseStore } from './response-store.js';
import { decodeStudyHash, defaultStudyConfig, describeConfigErrors, parseStudyConfig, parseStudyJson } from './study-config.js';
import { findSession, newSession, SessionStatus } from './study-session.js';
import { makeStudyStimuli } from './study-stimuli.js';
import { buildStudyTimeline } from './study-timeline.js';
import { completionTarget, postSessionTrials } from './submit-results.js';
import { trialRow } from './trial-row.js';

const ACTIVE_STUDY_KEY = 'keypose-study:active-study';
const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);

function showOnly(id) {
  for (const section of ['welcome', 'experiment', 'finished', 'owner']) $(section).hidden = section !== id;
  $('owner-button').hidden = id !== 'welcome' || !ownerLinkShown;
}

function showError(message) {
  const box = $('study-error');
  box.textContent = message;
  box.hidden = false;
}

/** The study to run: from the link's hash, else the one saved on this device, else the default. */
function chooseStudy() {
  const fromHash = decodeStudyHash(location.hash);
  if (fromHash !== null) return { ...parseStudyJson(fromHash), source: 'link' };
  const saved = localStorage.getItem(ACTIVE_STUDY_KEY);
  if (saved) {
    const r = parseStudyJson(saved);
    if (r.ok) return { ...r, source: 'device' };
  }
  return { ...parseStudyConfig(structuredClone(defaultStudyConfig)), source: 'default' };
}

const identity = platformIdentity(params);
const chosen = chooseStudy();
const config = chosen.ok ? chosen.config : null;
const kiosk = params.get('kiosk') === '1' || Boolean(config?.kiosk.enabled);
// A participant who came with a link or platform id sees no way into the owner view; a kiosk keeps it, behind the PIN.
const ownerLinkShown = kiosk || (!identity && chosen.source !== 'link');
document.body.classList.toggle('kiosk', kiosk);

async function main() {
  if (!chosen.ok) {
    showOnly('welcome');
    $('welcome-title').textContent = 'This study link is broken';
    showError(`The study could not be read:\n${describeConfigErrors(chosen.errors)}`);
    return;
  }
  if (identity?.preview) {
    showOnly('welcome');
    $('welcome-title').textContent = config.title;
    $('welcome-status').textContent = 'Please accept the HIT to start the study.';
    return;
  }
  $('welcome-title').textContent = config.title;
  showOnly('welcome');
  if (kiosk) registerStudyServiceWorker();

  const core = new CoreClient(() => new Worker(new URL('../core/core-worker.js', import.meta.url), { type: 'module' }));
  const status = (text) => { $('welcome-status').textContent = text; };
  let store;
  let stimuli;
  try {
    store = await openResponseStore();
  } catch (error) {
    showError(`This browser cannot store your answers (${error.message}). Please use a normal (not private) window.`);
    return;
  }
  try {
    stimuli = await makeStudyStimuli(core, config, status);
  } catch (error) {
    showError(`The study's animations could not be made: ${error.message}`);
    return;
  }
  const checked = parseStudyConfig(config, { performerCount: stimuli.performerCount });
  if (!checked.ok) {
    showError(`The study does not fit its stimuli:\n${describeConfigErrors(checked.errors)}`);
    return;
  }
  status('');
  const page = { config, store, stimuli, core, session: null };
  window.keyposeStudy = page;

  $('owner-button').addEventListener('click', () => openOwner(page));
  if (params.has('owner')) {
    await openOwner(page);
  } else {
    const existing = await findSession(store, config, identity);
    if (existing?.status === SessionStatus.FINISHED) await showFinished(page, existing, { again: true });
    else if (existing) runSession(page, existing);
    else armStart(page);
  }
  document.body.dataset.ready = 'true';
}

function armStart(page) {
  showOnly('welcome');
  const start = $('start-button');
  start.disabled = false;
  start.focus();
  start.onclick = async () => {
    start.disabled = true;
    if (kiosk) requestFullscreen();
    const session = newSession(page.config, { identity, kiosk, performerCount: page.stimuli.performerCount });
    await page.store.saveSession(session);
    runSession(page, session);
  };
}

function sessionFields(session) {
  return {
    session_key: session.session_key, study_id: session.study_id, participant_id: session.participant_id,
    session_id: session.session_id, platform: session.platform, platform_study_id: session.platform_study_id,
    condition: session.condition, seed: config.seed, participant_seed: session.participant_seed, approach: config.approach,
    kiosk, app_version: appVersion, user_agent: navigator.userAgent,
  };
}

function runSession(page, session) {
  page.session = session;
  showOnly('experiment');
  const idle = kiosk ? startIdleTimer(config.kiosk.idleSeconds, () => abandon(page, session)) : null;
  const rounds = session.plan.filter((t) => t.kind !== 'practice').length;
  const jsPsych = initJsPsych({
    display_element: $('experiment'),
    on_trial_start: (trial) => {
      const d = trial.data ?? {};
      $('study-progress').textContent = d.trial_kind === 'practice' ? 'Practice'
        : d.trial_number ? `Round ${d.trial_number - (config.practice ? 1 : 0)} of ${rounds}` : '';
    },
    on_finish: async () => {
      idle?.stop();
      if (session.status === SessionStatus.RUNNING) await finishSession(page, session);
    },
  });
  page.jsPsych = jsPsych;
  const onStepDone = async (step, data) => {
    session.completed.push(step);
    try {
      await Promise.all([page.store.saveTrial({ ...trialRow(data, sessionFields(session)) }), page.store.saveSession(session)]);
    } catch (error) {
      showError(`Your answer could not be stored in this browser: ${error.message}`);
    }
  };
  const onDeclined = () => {
    session.status = SessionStatus.DECLINED;
    page.store.saveSession(session);
    idle?.stop();
    jsPsych.abortExperiment('');
    showFinished(page, session, { declined: true });
  };
  jsPsych.run(buildStudyTimeline({ config, session, stimuli: page.stimuli, onStepDone, onDeclined }));
}

async function abandon(page, session) {
  session.status = SessionStatus.ABANDONED;
  await page.store.saveSession(session);
  await page.store.flush();
  location.reload();  // the welcome screen, for the next visitor (a fresh page also frees the WebGL context)
}

async function finishSession(page, session) {
  showOnly('finished');
  $('study-progress').textContent = '';
  $('finished-text').textContent = 'Saving your answers…';
  session.status = SessionStatus.FINISHED;
  session.finished_at = new Date().toISOString();
  try {
    await page.store.saveSession(session);
    await page.store.flush();
  } catch (error) {
    showError(`Your answers could not be saved: ${error.message}. Please do not close this page; tell the study team.`);
    return;
  }
  const rows = (await page.store.trials(config.id)).filter((r) => r.session_key === session.session_key);
  const { posted, postError } = await postSessionTrials(config.postEndpoint, rows.map(({ row_key: _k, session_key: _s, ...r }) => r));
  if (posted !== null) {
    session.posted = posted;
    await page.store.saveSession(session);
  }
  if (postError) console.warn(`study results not posted: ${postError}`);
  await showFinished(page, session, {});
}

async function showFinished(page, session, { again = false, declined = false }) {
  showOnly('finished');
  $('finished-title').textContent = declined ? 'No problem' : 'Thank you!';
  $('finished-text').textContent = declined ? 'You chose not to take part; nothing more is recorded.'
    : again ? 'You have already completed this study. Your answers are saved.' : 'Your answers are saved.';
  document.body.dataset.finished = 'true';
  const target = declined ? null : completionTarget(config.completionUrl);
  const link = $('completion-link');
  link.hidden = !target;
  if (target) {
    link.href = target;
    $('finished-text').textContent += ' Taking you back…';
    setTimeout(() => location.assign(target), 800);
  } else if (kiosk) {
    setTimeout(() => location.reload(), 8000);
  }
}

async function openOwner(page) {
  if (kiosk && !(await askForPin(document.body, config.kiosk.pin))) return;
  showOnly('owner');
  await renderOwnerView($('owner'), {
    config, performers: page.stimuli.performers, store: page.store,
    onUse: (next) => {
      localStorage.setItem(ACTIVE_STUDY_KEY, JSON.stringify(next));
      location.assign(`${location.pathname}${next.kiosk.enabled ? '?kiosk=1' : ''}`);
    },
    onClose: () => {
      if (page.session) showOnly('experiment');
      else armStart(page);
    },
  });
}

main().catch((error) => showError(`The study stopped: ${error.message}`));
