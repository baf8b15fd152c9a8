// A participant's session: found again after a reload (same study, same participant, not finished), or started
// with a fresh plan. The session holds the plan (order, sides, condition) and which trials are done.
import { anonymousId } from './platform-ids.js';
import { planTrials } from './plan-trials.js';
import { hashToSeed } from './seeded-random.js';
import { compactStudyConfig } from './study-config.js';

/** @typedef {import('./study-types').StudyConfig} StudyConfig */
/** @typedef {import('./study-types').Identity} Identity */

export const SessionStatus = Object.freeze({ RUNNING: 'running', FINISHED: 'finished', ABANDONED: 'abandoned', DECLINED: 'declined' });

/**
 * A short fingerprint of the study's content: a session is resumed only under the study it was planned for.
 * @param {StudyConfig} config
 */
export function studyFingerprint(config) {
  return hashToSeed(JSON.stringify(compactStudyConfig(config))).toString(16).padStart(8, '0');
}

/**
 * The session to resume, if any: for a platform participant their own latest one (finished too, so a return
 * visit is not a second run); for an anonymous visitor the latest running anonymous session on this device.
 * @param {Pick<import('./study-types').ResponseStore, 'sessions'>} store
 * @param {StudyConfig} config
 * @param {Identity|null} [identity]
 */
export async function findSession(store, config, identity) {
  const fingerprint = studyFingerprint(config);
  const sessions = (await store.sessions(config.id)).filter((s) => s.fingerprint === fingerprint)
    .sort((a, b) => (a.started_at < b.started_at ? 1 : -1));
  if (identity) {
    return sessions.find((s) => s.participant_id === identity.participant_id
      && (!identity.session_id || s.session_id === identity.session_id)
      && s.status !== SessionStatus.ABANDONED) ?? null;
  }
  return sessions.find((s) => s.status === SessionStatus.RUNNING && (s.platform === 'anonymous' || s.platform === 'kiosk')) ?? null;
}

/**
 * @param {StudyConfig} config
 * @param {{identity?: Identity|null, kiosk?: boolean, performerCount: number}} who
 */
export function newSession(config, { identity, kiosk, performerCount }) {
  const participantId = identity?.participant_id ?? anonymousId(kiosk ? 'visitor' : 'anon');
  const sessionId = identity?.session_id ?? anonymousId('s');
  const plan = planTrials(config, { performerCount, participantId });
  return {
    session_key: `${config.id}/${participantId}/${sessionId}`,
    study_id: config.id,
    fingerprint: studyFingerprint(config),
    participant_id: participantId,
    session_id: sessionId,
    platform: identity?.platform ?? (kiosk ? 'kiosk' : 'anonymous'),
    platform_study_id: identity?.platform_study_id ?? null,
    condition: plan.condition,
    participant_seed: plan.seed,
    plan: plan.trials,
    completed: [],
    status: SessionStatus.RUNNING,
    started_at: new Date().toISOString(),
    finished_at: null,
  };
}
