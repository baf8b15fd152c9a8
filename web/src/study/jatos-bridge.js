// The study on a JATOS server: jatos.js is served by JATOS itself (the page's own origin, so the CSP needs
// nothing more), loaded only for a study whose answers go to JATOS. It gives the participant's ids (the
// study link's URL parameters, e.g. Prolific's), the study session data used to resume, and the end of the run.
import { t } from '../i18n/i18n.js';

/** @typedef {import('./study-types').Jatos} Jatos */

// jatos.js sets window.jatos (untyped: see study-types.d.ts).
const jatosOfWindow = () => /** @type {{jatos?: Jatos}} */ (/** @type {unknown} */ (globalThis.window))?.jatos;
const pageJatos = () => /** @type {{jatos?: Jatos}} */ (/** @type {unknown} */ (window)).jatos;

/**
 * jatos.js fetches its helper scripts with jQuery's getScript, which for a same-origin URL runs the fetched text as
 * an inline script: the page's CSP (no 'unsafe-inline') forbids that. Marked cross-domain, jQuery loads them with
 * <script src>, which 'self' (the JATOS server) allows. Must run before the window's load event, when jatos.js starts.
 * @param {Jatos} [jatos]
 */
export function letJatosLoadItsHelpers(jatos = jatosOfWindow()) {
  jatos?.jQuery?.ajaxPrefilter?.('script', (/** @type {{crossDomain?: boolean}} */ options) => {
    options.crossDomain = true;
  });
}

/**
 * Waits for jatos.onLoad. jatos.js is in the page's head in a JATOS archive (jatosPageHtml); a page without it
 * loads ./jatos.js (relative to the page, where JATOS serves it).
 * @returns {Promise<Jatos>}
 */
export function loadJatos(timeoutMs = 15000) {
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(t('study:errors.jatosNotStarted'))), timeoutMs);
    /** @param {Jatos} jatos */
    const started = (jatos) => jatos.onLoad(() => {
      clearTimeout(timer);
      resolve(jatos);
    });
    if (pageJatos()) return started(pageJatos());
    const script = document.createElement('script');
    script.src = 'jatos.js';
    script.onload = () => started(pageJatos());
    script.onerror = () => {
      clearTimeout(timer);
      reject(new Error(t('study:errors.jatosMissing')));
    };
    document.head.append(script);
  });
}

/** The URL parameters JATOS passed on from the study link (Prolific's PROLIFIC_PID…, MTurk's workerId…). */
/** @param {Jatos} jatos */
export function jatosParams(jatos) {
  const params = new URLSearchParams();
  for (const [key, value] of Object.entries(jatos.urlQueryParameters ?? {})) params.set(key, String(value));
  return params;
}

/** Without a recruitment platform's ids: JATOS's own worker and study-run ids. */
/**
 * @param {Jatos} jatos
 * @returns {import('./study-types').Identity}
 */
export function jatosIdentity(jatos) {
  return { platform: 'jatos', participant_id: `jatos-${jatos.workerId}`, platform_study_id: String(jatos.studyId ?? ''), session_id: `jatos-${jatos.studyResultId}` };
}

/** The session kept in JATOS's study session data (resume on another device or after storage was cleared). */
/** @param {Jatos} jatos @param {string} fingerprint */
export function sessionFromJatos(jatos, fingerprint) {
  const saved = jatos.studySessionData?.keyposeSession;
  return saved && saved.fingerprint === fingerprint ? saved : null;
}

/** @param {Jatos} jatos @param {object} session */
export function keepSessionInJatos(jatos, session) {
  return Promise.resolve(jatos.setStudySessionData({ ...(jatos.studySessionData ?? {}), keyposeSession: session })).catch(() => {});
}

/** The end of the run on JATOS, after every answer was acknowledged: to the completion URL, or JATOS's end page. */
/** @param {Jatos} jatos @param {string|null} [completionUrl] */
export function endOnJatos(jatos, completionUrl) {
  if (completionUrl) return jatos.endStudyAndRedirect(completionUrl, true);
  return jatos.endStudy(true);
}
