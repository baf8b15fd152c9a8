// The end page, which says only what is true: "saved" (and the redirect to the completion URL) once the
// collection target has acknowledged every answer of the session; while it has not, what is happening, the
// next automatic try, "Try again now" and "Download my answers"; with no target, that the answers are kept
// only in this browser.
import { download } from '../export/download.js';
import { language, t } from '../i18n/i18n.js';
import { toCsv } from './data-writers.js';
import { deliveredRow } from './delivery-queue.js';
import { showStudyText, studyTextIn } from './study-text.js';
import { TRIAL_COLUMNS } from './trial-row.js';

/** The end page's own elements, which study.html always has. @param {string} id */
const $ = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

export const DeliveryState = Object.freeze({ SENDING: 'sending', RETRYING: 'retrying', SAVED: 'saved', BROWSER_ONLY: 'browser-only' });

/**
 * @param {object} p
 * @param {import('./study-types').ResponseStore} p.store the response store
 * @param {Record<string, any>} p.session the finished session
 * @param {boolean} p.hasTarget whether the study has a collection target
 * @param {string|Record<string, string>} [p.finishedText] the study's own words for the end, shown once the answers are kept
 * @param {(text: string|null) => void} p.onSaved called once, when every row is acknowledged (redirect, JATOS end)
 * @param {() => void} [p.retryNow]
 * @returns {{update: (status: import('./study-types').DeliveryStatus) => Promise<void>}} to be called with every status of the delivery queue
 */
export function showFinishPage({ store, session, hasTarget, onSaved, retryNow, finishedText }) {
  const title = $('finished-title');
  const text = $('finished-text');
  const actions = $('finished-actions');
  const extra = $('finished-extra');
  let done = false;
  /** @param {string} state @param {string} heading @param {string} message */
  const set = (state, heading, message) => {
    document.body.dataset.delivery = state;
    title.textContent = heading;
    text.textContent = message;
    // The study's own end text, once the answers are kept (not while they are on their way).
    const kept = state === DeliveryState.SAVED || state === DeliveryState.BROWSER_ONLY;
    extra.hidden = !kept || !studyTextIn(finishedText, language());
    if (!extra.hidden) showStudyText(extra, finishedText, language(), '');
  };
  /** @param {string} label @param {() => void} onClick */
  const button = (label, onClick) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'study-secondary';
    b.textContent = label;
    b.addEventListener('click', onClick);
    return b;
  };
  const downloadAnswers = async () => {
    const rows = (await store.trials(session.study_id)).filter((r) => r.session_key === session.session_key).map(deliveredRow);
    download(new Blob([toCsv(rows, TRIAL_COLUMNS)], { type: 'text/csv' }), `${session.study_id}-${session.participant_id}-answers.csv`);
  };
  actions.replaceChildren();

  if (!hasTarget) {
    set(DeliveryState.BROWSER_ONLY, t('study:finished.thanks'), t('study:finished.browserOnly'));
    actions.append(button(t('study:finished.download'), downloadAnswers));
    onSaved(null);
    return { update: async () => {} };
  }
  set(DeliveryState.SENDING, t('study:finished.almostDone'), t('study:finished.sending'));
  const failing = [button(t('study:finished.tryAgain'), () => retryNow?.()), button(t('study:finished.download'), downloadAnswers)];

  return {
    async update(status) {
      if (done) return;
      const left = (await store.undelivered(session.study_id)).filter((r) => r.session_key === session.session_key).length;
      if (done) return;  // another status arrived while this one was counting
      if (left === 0) {
        done = true;
        actions.replaceChildren();
        set(DeliveryState.SAVED, t('study:finished.thanks'), t('study:finished.saved'));
        onSaved('saved');
        return;
      }
      if (status.lastError) {
        const wait = status.retryAt ? Math.max(1, Math.round((status.retryAt - Date.now()) / 1000)) : 0;
        set(DeliveryState.RETRYING, t('study:finished.notSavedTitle'),
          t(wait ? 'study:finished.notSavedRetryIn' : 'study:finished.notSaved', { n: left, reason: status.lastError, seconds: wait }));
        if (actions.children.length !== failing.length) actions.replaceChildren(...failing);
      } else {
        set(DeliveryState.SENDING, t('study:finished.almostDone'), t('study:finished.sendingLeft', { n: left }));
      }
    },
  };
}
