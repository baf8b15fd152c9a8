import assert from 'node:assert/strict';
import { test } from 'node:test';
import { platformIdentity } from '../../web/src/study/platform-ids.js';

const from = (query) => platformIdentity(new URLSearchParams(query));

test("Prolific's PROLIFIC_PID, STUDY_ID and SESSION_ID", () => {
  assert.deepEqual(from('?PROLIFIC_PID=5f1a&STUDY_ID=st9&SESSION_ID=se3'), { platform: 'prolific', participant_id: '5f1a', platform_study_id: 'st9', session_id: 'se3' });
});

test("MTurk's workerId, hitId and assignmentId, and its preview", () => {
  assert.deepEqual(from('workerId=W1&hitId=H2&assignmentId=A3'), { platform: 'mturk', participant_id: 'W1', platform_study_id: 'H2', session_id: 'A3', preview: false });
  assert.equal(from('assignmentId=ASSIGNMENT_ID_NOT_AVAILABLE&hitId=H2').preview, true);
});

test('no platform ids, blank ids and overlong ids', () => {
  assert.equal(from('kiosk=1'), null);
  assert.equal(from('PROLIFIC_PID=%20%20'), null);
  assert.equal(from(`PROLIFIC_PID=${'x'.repeat(500)}`).participant_id.length, 128);
});
