// Who the participant is, as recruitment platforms put it in the study link: Prolific (PROLIFIC_PID, STUDY_ID,
// SESSION_ID) or Amazon MTurk (workerId, hitId, assignmentId). Without either, the participant is anonymous.

const MAX_ID_LENGTH = 128;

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
