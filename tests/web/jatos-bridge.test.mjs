import assert from 'node:assert/strict';
import { test } from 'node:test';

const { jatosParams, jatosIdentity, sessionFromJatos, endOnJatos } = await import('../../web/src/study/jatos-bridge.js');
const { platformIdentity } = await import('../../web/src/study/platform-ids.js');

test('Prolific ids passed through JATOS\'s URL parameters identify the participant as on Prolific', () => {
  const jatos = { urlQueryParameters: { PROLIFIC_PID: 'p-1', STUDY_ID: 's-1', SESSION_ID: 'x-1' }, workerId: 9, studyResultId: 33 };
  assert.deepEqual(platformIdentity(jatosParams(jatos)), { platform: 'prolific', participant_id: 'p-1', platform_study_id: 's-1', session_id: 'x-1' });
  assert.equal(platformIdentity(jatosParams({ urlQueryParameters: {} })), null);
  assert.deepEqual(jatosIdentity({ workerId: 9, studyId: 4, studyResultId: 33 }), { platform: 'jatos', participant_id: 'jatos-9', platform_study_id: '4', session_id: 'jatos-33' });
});

test('a session kept in JATOS\'s study session data is resumed only under the study it was planned for', () => {
  const jatos = { studySessionData: { keyposeSession: { fingerprint: 'abcd1234', completed: ['consent'] } } };
  assert.deepEqual(sessionFromJatos(jatos, 'abcd1234').completed, ['consent']);
  assert.equal(sessionFromJatos(jatos, 'ffff0000'), null);
  assert.equal(sessionFromJatos({ studySessionData: {} }, 'abcd1234'), null);
});

test('the run ends on JATOS with the redirect to the completion URL when there is one, else with endStudy', () => {
  const calls = [];
  const jatos = { endStudyAndRedirect: (...a) => calls.push(['redirect', ...a]), endStudy: (...a) => calls.push(['end', ...a]) };
  endOnJatos(jatos, 'https://app.prolific.com/submissions/complete?cc=X');
  endOnJatos(jatos, null);
  assert.deepEqual(calls, [['redirect', 'https://app.prolific.com/submissions/complete?cc=X', true], ['end', true]]);
});
