// The study page's composition root: which study (a study folder, a link, this device's saved study, or the
// default), who the participant is (Prolific, MTurk, JATOS, anonymous, kiosk visitor), the stimuli from the
// core worker, the stored session to resume, then the jsPsych timeline. Every answer is stored in IndexedDB,
// then sent to the study's collection target; "saved" and the redirect come only when it acknowledged all.
import 'jspsych/css/jspsych.css';
import './study.css';
import { initJsPsych } from 'jspsych';
import { version as appVersion } from '../../../package.json';
import { CoreClient } from '../core/core-client.js';
import { makeCollectionTarget } from './collection-target.js';
import { createDeliveryQueue } from './delivery-queue.js';
import { showFinishPage } from './finish-page.js';
import { endOnJatos, jatosIdentity, jatosParams, keepSessionInJatos, letJatosLoadItsHelpers, loadJatos, sessionFromJatos } from './jatos-bridge.js';
import { requestFullscreen, startIdleTimer } from './kiosk-mode.js';
import { renderOwnerView } from './owner-view.js';
import { askForPin } from './pin-gate.js';
import { platformIdentity } from './platform-ids.js';
import { registerStudyServiceWorker } from './register-service-worker.js';
import { openResponseStore } from './response-store.js';
import { collectionOf, describeConfigErrors, parseStudyConfig } from './study-config.js';
import { findSession, newSession, SessionStatus, studyFingerprint } from './study-session.js';
import { ACTIVE_STUDY_KEY, chooseStudy } from './study-source.js';
import { makeStudyStimuli } from './study-stimuli.js';
import { buildStudyTimeline } from './study-timeline.js';
import { completionTarget } from './submit-results.js';
import { trialRow } from './trial-row.js';

letJatosLoadItsHelpers();  // now, before the window's load event starts jatos.js (a JATOS archive's page loads it in its head)

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const kioskParam = params.get('kiosk') === '1';
let ownerLinkShown = false;
// A phone or tablet: trials and instructions speak of tapping, not of keys.
const touchScreen = matchMedia('(pointer: coarse)').matches;

function showOnly(id) {
  for (const section of ['welcome', 'experiment', 'finished', 'owner']) $(section).hidden = section !== id;
  $('owner-button').hidden = id !== 'welcome' || !ownerLinkShown;
}

function showError(message) {
  const box = $('study-error');
  box.textContent = message;
  box.hidden = false;
}

async function main() {
  const chosen = await chooseStudy(params);
  const config = chosen.ok ? chosen.config : null;
  const kiosk = kioskParam || Boolean(config?.kiosk.enabled);
  document.body.classList.toggle('kiosk', kiosk);
  document.body.classList.toggle('touch', touchScreen);
  if (!chosen.ok) {
    showOnly('welcome');
    $('welcome-title').textContent = 'This study link is broken';
    showError(`The study could not be read:\n${describeConfigErrors(chosen.errors)}`);
    return;
  }
  const collection = collectionOf(config);
  $('welcome-title').textContent = config.title;
  showOnly('welcome');
  const status = (text) => { $('welcome-status').textContent = text; };

  let jatos = null;
  if (collection.target === 'jatos') {
    try {
      jatos = await loadJatos();
    } catch (error) {
      showError(error.message);
      return;
    }
  }
  const identity = jatos ? (platformIdentity(jatosParams(jatos)) ?? jatosIdentity(jatos)) : platformIdentity(params);
  // A participant who came with a link or platform id sees no way into the owner view; a kiosk keeps it, behind the PIN.
  ownerLinkShown = kiosk || (!identity && chosen.source !== 'link' && chosen.source !== 'folder') || params.has('owner');
  showOnly('welcome');
  if (identity?.preview) {
    status('Please accept the HIT to start the study.');
    return;
  }
  if (kiosk) registerStudyServiceWorker();

  const core = new CoreClient(() => new Worker(new URL('../core/core-worker.js', import.meta.url), { type: 'module' }));
  let store;
  let stimuli;
  try {
    store = await openResponseStore();
  } catch (error) {
    showError(`This browser cannot store your answers (${error.message}). Please use a normal (not private) window.`);
    return;
  }
  const prepareStart = performance.now();
  try {
    stimuli = await makeStudyStimuli(core, config, status, { baseUrl: chosen.baseUrl });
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
  const target = makeCollectionTarget(collection, { jatos });
  const page = {
    config, store, stimuli, core, session: null, identity, kiosk, jatos, target, source: chosen.source, baseUrl: chosen.baseUrl,
    prepareMs: performance.now() - prepareStart, deliveryStatus: null, finishPage: null,
  };
  // A target this page's policy refuses (a header CSP narrower than the study's) is named as the reason.
  let refused = null;
  document.addEventListener('securitypolicyviolation', (event) => {
    if (event.effectiveDirective === 'connect-src') refused = event.blockedURI;
  });
  page.delivery = target && createDeliveryQueue({
    store, studyId: config.id, target,
    onChange: (s) => {
      page.deliveryStatus = refused && s.lastError
        ? { ...s, lastError: `this page's Content-Security-Policy does not allow sending to ${refused}; tell the study team` } : s;
      page.finishPage?.update(page.deliveryStatus);
    },
  });
  // Answers left unsent by an earlier visit (a reload, a closed tab) go out now.
  page.delivery?.kick();
  window.keyposeStudy = page;

  $('owner-button').addEventListener('click', () => openOwner(page));
  if (params.has('owner')) {
    await openOwner(page);
  } else {
    let existing = await findSession(store, config, identity);
    const kept = jatos && !existing ? sessionFromJatos(jatos, studyFingerprint(config)) : null;
    if (kept) {
      await store.saveSession(kept);
      existing = kept;
    }
    if (existing?.status === SessionStatus.FINISHED) showFinished(page, existing, { again: true });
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
    if (page.kiosk) requestFullscreen();
    const session = newSession(page.config, { identity: page.identity, kiosk: page.kiosk, performerCount: page.stimuli.performerCount });
    await page.store.saveSession(session);
    runSession(page, session);
  };
}

function sessionFields(page, session) {
  return {
    session_key: session.session_key, study_id: session.study_id, participant_id: session.participant_id,
    session_id: session.session_id, platform: session.platform, platform_study_id: session.platform_study_id,
    condition: session.condition, seed: page.config.seed, participant_seed: session.participant_seed, approach: page.config.approach,
    kiosk: page.kiosk, app_version: appVersion, user_agent: navigator.userAgent,
  };
}

function runSession(page, session) {
  const { config } = page;
  page.session = session;
  showOnly('experiment');
  const idle = page.kiosk ? startIdleTimer(config.kiosk.idleSeconds, () => abandon(page, session)) : null;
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
      await Promise.all([page.store.saveTrial({ ...trialRow(data, sessionFields(page, session)) }), page.store.saveSession(session)]);
    } catch (error) {
      showError(`Your answer could not be stored in this browser: ${error.message}`);
      return;
    }
    page.delivery?.kick();
    if (page.jatos) keepSessionInJatos(page.jatos, session);
  };
  const onDeclined = () => {
    session.status = SessionStatus.DECLINED;
    page.store.saveSession(session);
    idle?.stop();
    jsPsych.abortExperiment('');
    showFinished(page, session, { declined: true });
  };
  jsPsych.run(buildStudyTimeline({ config, session, stimuli: page.stimuli, onStepDone, onDeclined, touch: touchScreen }));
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
  $('finished-title').textContent = 'Almost done';
  $('finished-text').textContent = 'Storing your answers…';
  session.status = SessionStatus.FINISHED;
  session.finished_at = new Date().toISOString();
  try {
    await page.store.saveSession(session);
    await page.store.flush();
  } catch (error) {
    showError(`Your answers could not be stored: ${error.message}. Please do not close this page; tell the study team.`);
    return;
  }
  if (page.jatos) keepSessionInJatos(page.jatos, session);
  showFinished(page, session, {});
}

function showFinished(page, session, { again = false, declined = false }) {
  showOnly('finished');
  document.body.dataset.finished = 'true';
  const link = $('completion-link');
  if (declined) {
    $('finished-title').textContent = 'No problem';
    $('finished-text').textContent = 'You chose not to take part; nothing more is recorded.';
    link.hidden = true;
    return;
  }
  const target = completionTarget(page.config.completionUrl);
  page.finishPage = showFinishPage({
    store: page.store, session, hasTarget: Boolean(page.target),
    retryNow: () => page.delivery?.retryNow(),
    onSaved: (how) => {
      if (again && how) $('finished-text').textContent = 'You have already completed this study. Your answers are saved.';
      if (page.jatos) {
        endOnJatos(page.jatos, target);
        return;
      }
      link.hidden = !target;
      if (!target) {
        if (page.kiosk) setTimeout(() => location.reload(), 8000);
        return;
      }
      link.href = target;
      // Sent on only when the answers are with the study team; with none, the participant decides.
      if (how === 'saved') {
        $('finished-text').textContent += ' Taking you back…';
        setTimeout(() => location.assign(target), 800);
      }
    },
  });
  page.finishPage.update(page.deliveryStatus ?? { lastError: null });
  page.delivery?.kick();
}

async function openOwner(page) {
  if (page.kiosk && !(await askForPin(document.body, page.config.kiosk.pin))) return;
  showOnly('owner');
  await renderOwnerView($('owner'), {
    config: page.config, performers: page.stimuli.performers, store: page.store, core: page.core, source: page.source, baseUrl: page.baseUrl,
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
