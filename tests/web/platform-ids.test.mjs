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

test("the Prolific link: the study's address with Prolific's placeholders, study.html added to a folder's address", async () => {
  const { prolificLink, PROLIFIC_PARAMETERS } = await import('../../web/src/study/platform-ids.js');
  const q = `?${PROLIFIC_PARAMETERS}`;
  assert.equal(prolificLink('https://lab.example.org/waltz/'), `https://lab.example.org/waltz/study.html${q}`);
  assert.equal(prolificLink('https://lab.example.org/waltz'), `https://lab.example.org/waltz/study.html${q}`);
  assert.equal(prolificLink('https://lab.example.org'), `https://lab.example.org/study.html${q}`);
  assert.equal(prolificLink('https://lab.example.org/waltz/study.html?kiosk=0'), `https://lab.example.org/waltz/study.html?kiosk=0&${PROLIFIC_PARAMETERS}`);
  // A JATOS study link is kept as it is; a link-encoded study keeps its hash after the query.
  assert.equal(prolificLink('https://jatos.example.org/publix/Ab12Cd'), `https://jatos.example.org/publix/Ab12Cd${q}`);
  assert.equal(prolificLink('http://127.0.0.1:8080/study.html#study=eyJ9'), `http://127.0.0.1:8080/study.html${q}#study=eyJ9`);
  // Placeholders already there are not doubled; not an http(s) address: no link.
  assert.equal(prolificLink(`https://lab.example.org/w/study.html?PROLIFIC_PID=x`), `https://lab.example.org/w/study.html${q}`);
  assert.equal(prolificLink('lab.example.org/waltz'), null);
  assert.equal(prolificLink('javascript:alert(1)'), null);
  // What Prolific fills in is what platformIdentity reads.
  const filled = prolificLink('https://lab.example.org/w/').replace('{{%PROLIFIC_PID%}}', 'p1').replace('{{%STUDY_ID%}}', 's1').replace('{{%SESSION_ID%}}', 'x1');
  assert.deepEqual(platformIdentity(new URL(filled).searchParams), { platform: 'prolific', participant_id: 'p1', platform_study_id: 's1', session_id: 'x1' });
});
