// The study page's composition root: which study (a study folder, a link, this device's saved study, or the
// default), who the participant is (Prolific, MTurk, JATOS, anonymous, kiosk visitor), the stimuli from the
// core worker, the stored session to resume, then the jsPsych timeline. Every answer is stored in IndexedDB,
// then sent to the study's collection target; "saved" and the redirect come only when it acknowledged all.
import 'jspsych/css/jspsych.css';
import './study.css';
import { initJsPsych } from 'jspsych';
import { version as appVersion } from '../../../package.json';
import { forgetLanguageChoice, language, onLanguageChanged, t, translateElements } from '../i18n/i18n.js';
import { mountLanguageSwitch } from '../i18n/language-switch.js';
import { startAttractLoop } from './attract-loop.js';
import { makeCollectionTarget } from './collection-target.js';
import { createDeliveryQueue } from './delivery-queue.js';
import { showFinishPage } from './finish-page.js';
import { endOnJatos, jatosIdentity, jatosParams, keepSessionInJatos, letJatosLoadItsHelpers, loadJatos, sessionFromJatos } from './jatos-bridge.js';
import { requestFullscreen, startIdleTimer } from './kiosk-mode.js';
import { renderOwnerView } from './owner-view.js';
import { AnalysisSession } from '../session/analysis-session.js';
import { askForPin } from './pin-gate.js';
import { platformIdentity } from './platform-ids.js';
import { registerStudyServiceWorker } from './register-service-worker.js';
import { openResponseStore } from './response-store.js';
import { collectionOf, describeConfigErrors, parseStudyConfig } from './study-config.js';
import { findSession, newSession, SessionStatus, studyFingerprint } from './study-session.js';
import { ACTIVE_STUDY_KEY, chooseStudy } from './study-source.js';
import { makeStudyStimuli } from './study-stimuli.js';
import { showStudyText } from './study-text.js';
import { buildStudyTimeline } from './study-timeline.js';
import { completionTarget } from './submit-results.js';
import { trialRow } from './trial-row.js';
import { errorMessage } from '../ui/error-message.js';
import { messageText } from '../ui/message-text.js';

/** @typedef {import('./study-shapes').StudyConfig} StudyConfig */
/** @typedef {import('./study-shapes').StudySession} StudySession */
/**
 * The page's state, handed from step to step (and shown to the e2e tests as window.keyposeStudy).
 * @typedef {{config: StudyConfig, store: Awaited<ReturnType<typeof openResponseStore>>,
 *   stimuli: import('./study-shapes').StudyStimuli, analysis: AnalysisSession, session: StudySession | null,
 *   identity: ReturnType<typeof platformIdentity> | ReturnType<typeof jatosIdentity>, kiosk: boolean, jatos: any,
 *   target: ReturnType<typeof makeCollectionTarget>, source: string, baseUrl: string, prepareMs: number,
 *   deliveryStatus: import('./study-types').DeliveryStatus | null, finishPage: ReturnType<typeof showFinishPage> | null,
 *   delivery?: ReturnType<typeof createDeliveryQueue> | null, jsPsych?: ReturnType<typeof initJsPsych>}} StudyPage
 *   jatos: jatos.js's global object, which has no types.
 */

letJatosLoadItsHelpers();  // now, before the window's load event starts jatos.js (a JATOS archive's page loads it in its head)

// The page's elements are in study.html, always there.
const $ = (/** @type {string} */ id) => /** @type {HTMLElement} */ (document.getElementById(id));
const params = new URLSearchParams(location.search);
const kioskParam = params.get('kiosk') === '1';
let ownerLinkShown = false;
// A phone, tablet or touch kiosk: trials and instructions speak of tapping and name no keys.
const touchScreen = matchMedia('(pointer: coarse)').matches || navigator.maxTouchPoints > 0 || 'ontouchstart' in window;
/** @type {{stop: () => void} | null} */
let attract = null;

/** @param {string} id */
function showOnly(id) {
  for (const section of ['welcome', 'experiment', 'finished', 'owner']) $(section).hidden = section !== id;
  $('owner-button').hidden = id !== 'welcome' || !ownerLinkShown;
}

/** @param {string} message */
function showError(message) {
  const box = $('study-error');
  box.textContent = message;
  box.hidden = false;
}

async function main() {
  translateElements(document);
  mountLanguageSwitch(/** @type {HTMLSelectElement} */ ($('language-select')));
  const chosen = await chooseStudy(params);
  const kiosk = kioskParam || Boolean(chosen.ok && chosen.config.kiosk.enabled);
  document.body.classList.toggle('kiosk', kiosk);
  document.body.classList.toggle('touch', touchScreen);
  if (!chosen.ok) {
    showOnly('welcome');
    $('welcome-title').textContent = t('study:errors.brokenTitle');
    showError(`${t('study:errors.unreadable')}\n${describeConfigErrors(chosen.errors)}`);
    return;
  }
  /** the study file as parsed (study-types' loose shape, study-shapes' named fields) */
  const config = /** @type {StudyConfig} */ (chosen.config);
  const collection = collectionOf(config);
  const showTitle = () => showStudyText($('welcome-title'), config.title, language(), t('study:defaultTitle'));
  showTitle();
  onLanguageChanged(showTitle);
  showOnly('welcome');
  const status = (/** @type {string} */ text) => { $('welcome-status').textContent = text; };
  status(t('study:welcome.loading'));

  let jatos = null;
  if (collection.target === 'jatos') {
    try {
      jatos = await loadJatos();
    } catch (error) {
      showError(/** @type {Error} */ (error).message);
      return;
    }
  }
  const identity = jatos ? (platformIdentity(jatosParams(jatos)) ?? jatosIdentity(jatos)) : platformIdentity(params);
  // A participant who came with a link or platform id sees no way into the owner view; a kiosk keeps it, behind the PIN.
  ownerLinkShown = kiosk || (!identity && chosen.source !== 'link' && chosen.source !== 'folder') || params.has('owner');
  showOnly('welcome');
  if (/** @type {{preview?: boolean} | null} */ (identity)?.preview) {
    status(t('study:welcome.acceptHit'));
    return;
  }
  if (kiosk) registerStudyServiceWorker();

  // The page's analysis session (the only caller of the core worker): it makes the stimuli and the designer's takes.
  const analysis = new AnalysisSession({ analyseKeyposes: false });
  let store;
  let stimuli;
  try {
    store = await openResponseStore();
  } catch (error) {
    showError(t('study:errors.noStorage', { reason: /** @type {Error} */ (error).message }));
    return;
  }
  const prepareStart = performance.now();
  try {
    stimuli = await makeStudyStimuli(analysis, config, status, { baseUrl: chosen.baseUrl });
  } catch (error) {
    showError(t('study:errors.noStimuli', { reason: messageText(errorMessage(error)) }));  // the core's sentence, not its detail
    return;
  }
  const checked = parseStudyConfig(config, { performerCount: stimuli.performerCount });
  if (!checked.ok) {
    showError(`${t('study:errors.misfit')}\n${describeConfigErrors(checked.errors)}`);
    return;
  }
  status('');
  const target = makeCollectionTarget(collection, { jatos });
  /** @type {StudyPage} */
  const page = {
    config, store, stimuli, analysis, session: null, identity, kiosk, jatos, target, source: chosen.source, baseUrl: chosen.baseUrl,
    prepareMs: performance.now() - prepareStart, deliveryStatus: null, finishPage: null,
  };
  // A target this page's policy refuses (a header CSP narrower than the study's) is named as the reason.
  /** @type {string | null} */
  let refused = null;
  document.addEventListener('securitypolicyviolation', (event) => {
    if (event.effectiveDirective === 'connect-src') refused = event.blockedURI;
  });
  page.delivery = target && createDeliveryQueue({
    store, studyId: config.id, target,
    onChange: (s) => {
      page.deliveryStatus = refused && s.lastError
        ? { ...s, lastError: t('study:delivery.refusedByPolicy', { origin: refused }) } : s;
      page.finishPage?.update(page.deliveryStatus);
    },
  });
  // Answers left unsent by an earlier visit (a reload, a closed tab) go out now.
  page.delivery?.kick();
  /** @type {Window & {keyposeStudy?: StudyPage}} */ (window).keyposeStudy = page;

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
    const found = /** @type {StudySession | null} */ (existing);  // study-session.js's loose row, study-shapes' named fields
    if (found?.status === SessionStatus.FINISHED) showFinished(page, found, { again: true });
    else if (found) runSession(page, found);
    else armStart(page);
  }
  document.body.dataset.ready = 'true';
}

// The kiosk's welcome screen plays the study's dancers until a visitor taps them (or Start).
/**
 * @param {StudyPage} page
 * @param {() => void} begin
 */
function playAttractLoop(page, begin) {
  const takes = page.config.stimuli.performers ?? page.stimuli.performers.map((p) => p.index);
  $('attract').hidden = false;
  attract = startAttractLoop($('attract-stage'), page.stimuli, { takes, dimensions: Math.max(...page.config.dimensions) }, begin);
}

function stopAttractLoop() {
  attract?.stop();
  attract = null;
  $('attract').hidden = true;
}

/** @param {StudyPage} page */
function armStart(page) {
  showOnly('welcome');
  const start = /** @type {HTMLButtonElement} */ ($('start-button'));
  start.disabled = false;
  start.focus();
  const begin = async () => {
    stopAttractLoop();
    if (start.disabled) return;
    start.disabled = true;
    if (page.kiosk) requestFullscreen();
    const session = /** @type {StudySession} */ (newSession(page.config, { identity: page.identity, kiosk: page.kiosk, performerCount: page.stimuli.performerCount }));
    await page.store.saveSession(session);
    runSession(page, session);
  };
  start.onclick = begin;
  if (page.kiosk && !attract) playAttractLoop(page, begin);
}

/**
 * @param {StudyPage} page
 * @param {StudySession} session
 */
function sessionFields(page, session) {
  return {
    session_key: session.session_key, study_id: session.study_id, participant_id: session.participant_id,
    session_id: session.session_id, platform: session.platform, platform_study_id: session.platform_study_id,
    condition: session.condition, seed: page.config.seed, participant_seed: session.participant_seed, approach: page.config.approach,
    kiosk: page.kiosk, app_version: appVersion, user_agent: navigator.userAgent, language: language(),
  };
}

/**
 * @param {StudyPage} page
 * @param {StudySession} session
 */
function runSession(page, session) {
  const { config } = page;
  page.session = session;
  showOnly('experiment');
  const idle = page.kiosk ? startIdleTimer(config.kiosk.idleSeconds, () => abandon(page, session)) : null;
  const rounds = session.plan.filter((t) => t.kind !== 'practice').length;
  const jsPsych = initJsPsych({
    display_element: $('experiment'),
    on_trial_start: (/** @type {{data?: {trial_kind?: string, trial_number?: number}}} */ trial) => {
      const d = trial.data ?? {};
      $('study-progress').textContent = d.trial_kind === 'practice' ? t('study:progress.practice')
        : d.trial_number ? t('study:progress.round', { n: d.trial_number - (config.practice ? 1 : 0), total: rounds }) : '';
    },
    on_finish: async () => {
      idle?.stop();
      if (session.status === SessionStatus.RUNNING) await finishSession(page, session);
    },
  });
  page.jsPsych = jsPsych;
  /** @type {(step: string, data: object) => Promise<void>} */
  const onStepDone = async (step, data) => {
    session.completed.push(step);
    try {
      await Promise.all([page.store.saveTrial({ ...trialRow(/** @type {Record<string, unknown>} */ (data), sessionFields(page, session)) }), page.store.saveSession(session)]);
    } catch (error) {
      showError(t('study:errors.answerNotStored', { reason: /** @type {Error} */ (error).message }));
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
  // jsPsych does not export its TrialDescription type; the timeline's trials are plain descriptions of its plugins.
  jsPsych.run(/** @type {Parameters<typeof jsPsych.run>[0]} */ (buildStudyTimeline({ config, session, stimuli: page.stimuli, onStepDone, onDeclined, touch: touchScreen, kiosk: page.kiosk })));
}

/**
 * @param {StudyPage} page
 * @param {StudySession} session
 */
async function abandon(page, session) {
  session.status = SessionStatus.ABANDONED;
  await page.store.saveSession(session);
  await page.store.flush();
  nextVisitor();
}

// The welcome screen, for the next visitor, in the browser's language (a fresh page also frees the WebGL context).
function nextVisitor() {
  forgetLanguageChoice();
  location.reload();
}

/**
 * @param {StudyPage} page
 * @param {StudySession} session
 */
async function finishSession(page, session) {
  showOnly('finished');
  $('study-progress').textContent = '';
  $('finished-title').textContent = t('study:finished.almostDone');
  $('finished-text').textContent = t('study:finished.storing');
  session.status = SessionStatus.FINISHED;
  session.finished_at = new Date().toISOString();
  try {
    await page.store.saveSession(session);
    await page.store.flush();
  } catch (error) {
    showError(t('study:errors.answersNotStored', { reason: /** @type {Error} */ (error).message }));
    return;
  }
  if (page.jatos) keepSessionInJatos(page.jatos, session);
  showFinished(page, session, {});
}

/**
 * @param {StudyPage} page
 * @param {StudySession} session
 * @param {{again?: boolean, declined?: boolean}} how
 */
function showFinished(page, session, { again = false, declined = false }) {
  showOnly('finished');
  document.body.dataset.finished = 'true';
  const link = /** @type {HTMLAnchorElement} */ ($('completion-link'));
  if (declined) {
    $('finished-title').textContent = t('study:finished.declinedTitle');
    $('finished-text').textContent = t('study:finished.declined');
    link.hidden = true;
    return;
  }
  const target = completionTarget(page.config.completionUrl);
  page.finishPage = showFinishPage({
    store: page.store, session, hasTarget: Boolean(page.target), finishedText: page.config.finishedText,
    retryNow: () => page.delivery?.retryNow(),
    onSaved: (how) => {
      if (again && how) $('finished-text').textContent = t('study:finished.already');
      if (page.jatos) {
        endOnJatos(page.jatos, target);
        return;
      }
      link.hidden = !target;
      if (!target) {
        if (page.kiosk) setTimeout(nextVisitor, 8000);
        return;
      }
      link.href = target;
      // Sent on only when the answers are with the study team; with none, the participant decides.
      if (how === 'saved') {
        $('finished-text').textContent += ` ${t('study:finished.takingBack')}`;
        setTimeout(() => location.assign(target), 800);
      }
    },
  });
  page.finishPage.update(page.deliveryStatus ?? /** @type {import('./study-types').DeliveryStatus} */ ({ lastError: null }));
  page.delivery?.kick();
}

/** @param {StudyPage} page */
async function openOwner(page) {
  if (page.kiosk && !(await askForPin(document.body, page.config.kiosk.pin))) return;
  stopAttractLoop();
  showOnly('owner');
  await renderOwnerView($('owner'), {
    config: page.config, performers: page.stimuli.performers, store: page.store, analysis: page.analysis, source: page.source, baseUrl: page.baseUrl,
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

main().catch((error) => showError(t('study:errors.stopped', { reason: /** @type {Error} */ (error).message })));
