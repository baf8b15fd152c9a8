// Who the participant is, as recruitment platforms put it in the study link: Prolific (PROLIFIC_PID, STUDY_ID,
// SESSION_ID) or Amazon MTurk (workerId, hitId, assignmentId). Without either, the participant is anonymous.

const MAX_ID_LENGTH = 128;

/** @param {string|null} value */
function clean(value) {
  if (value === null) return null;
  const text = value.trim();
  return text ? text.slice(0, MAX_ID_LENGTH) : null;
}

/**
 * @param {URLSearchParams} params
 * @returns {{platform: 'prolific'|'mturk', participant_id: string, platform_study_id: string|null,
 *   session_id: string|null, preview?: boolean} | null}
 */
export function platformIdentity(params) {
  const pid = clean(params.get('PROLIFIC_PID'));
  if (pid) {
    return { platform: 'prolific', participant_id: pid, platform_study_id: clean(params.get('STUDY_ID')), session_id: clean(params.get('SESSION_ID')) };
  }
  const worker = clean(params.get('workerId'));
  const assignment = clean(params.get('assignmentId'));
  if (worker || assignment) {
    return {
      platform: 'mturk', participant_id: worker ?? 'preview', platform_study_id: clean(params.get('hitId')), session_id: assignment,
      // MTurk shows a HIT before it is accepted with this assignment id; nothing should be recorded then.
      preview: assignment === 'ASSIGNMENT_ID_NOT_AVAILABLE',
    };
  }
  return null;
}

/** A random anonymous id (for visitors without a platform id, and every kiosk visitor). */
export function anonymousId(prefix = 'anon') {
  const bytes = crypto.getRandomValues(new Uint8Array(8));
  return `${prefix}-${[...bytes].map((b) => b.toString(16).padStart(2, '0')).join('')}`;
}

/** What Prolific fills in for each participant, written the way Prolific asks for it. */
export const PROLIFIC_PARAMETERS = 'PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID={{%STUDY_ID%}}&SESSION_ID={{%SESSION_ID%}}';

/**
 * The study link to give Prolific: the study's address with Prolific's placeholders, which Prolific replaces by
 * each participant's ids (read back by platformIdentity). A folder's address gets its study.html; a page
 * (…/study.html) or a JATOS study link (…/publix/…) is kept; a link-encoded study keeps its #study=….
 * @param {string} studyUrl an http(s) address
 * @returns {string|null} null when studyUrl is not an http(s) address
 */
export function prolificLink(studyUrl) {
  let url;
  try {
    url = new URL(studyUrl);
  } catch {
    return null;
  }
  if (url.protocol !== 'https:' && url.protocol !== 'http:') return null;
  if (!/\.html?$/i.test(url.pathname) && !url.pathname.includes('/publix/')) url.pathname = `${url.pathname.replace(/\/?$/, '/')}study.html`;
  const kept = new URLSearchParams(url.search);
  for (const name of ['PROLIFIC_PID', 'STUDY_ID', 'SESSION_ID']) kept.delete(name);
  const query = kept.toString();
  // The placeholders' braces and percent signs stay as Prolific wrote them (URLSearchParams would escape them).
  return `${url.origin}${url.pathname}?${query ? `${query}&` : ''}${PROLIFIC_PARAMETERS}${url.hash}`;
}
