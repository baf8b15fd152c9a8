// Messages for the user are data ({key, values}) turned into text in the language of the moment: nested messages
// and lists translate, names stay as they are; a core error becomes a plain sentence with the core's detail kept apart.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { CoreError, ErrorCode } from '../../web/src/core/error-codes.js';
import { setLanguage } from '../../web/src/i18n/i18n.js';
import { errorMessage, LocalizedError } from '../../web/src/ui/error-message.js';
import { humanNumber, message, messageDetails, messageText } from '../../web/src/ui/message-text.js';

test('a message with a nested message and a list reads in the language switched to, names left as they are', async () => {
  const summary = message('studio:opened.summary', { file: 'anna.bvh', parts: ['BVH', message('studio:opened.upright'), '60 fps'] });
  await setLanguage('en');
  assert.equal(messageText(summary), 'anna.bvh: BVH, turned upright, 60 fps');
  await setLanguage('ja');
  assert.equal(messageText(summary), 'anna.bvh：BVH、向きを直立に補正、60 fps');
  await setLanguage('en');
});

test('a core error is its code\'s sentence with the core\'s detail kept behind "details"; the page\'s own errors keep their key', async () => {
  const core = errorMessage(new CoreError(ErrorCode.MALFORMED_FILE, 'C3D: 12 frames announced, 3 present'));
  assert.deepEqual(core, { key: 'errors:malformed_file', values: {}, detail: 'C3D: 12 frames announced, 3 present' });
  await setLanguage('ja');
  assert.equal(messageText(core), 'ファイルが壊れているか、不完全です。');
  await setLanguage('en');
  assert.deepEqual(messageDetails(message('studio:fileError', { file: 'a.c3d', error: core })), ['C3D: 12 frames announced, 3 present']);
  assert.deepEqual(errorMessage(new CoreError(ErrorCode.ABORTED, 'the analysis was stopped')), { key: 'errors:aborted', values: {} });
  const own = new LocalizedError('video:notPlayable', { file: 'holiday.mp4' });
  assert.equal(own.message, 'holiday.mp4: not a video this browser can play (WebM and MP4 work)');
  assert.deepEqual(errorMessage(own), { key: 'video:notPlayable', values: { file: 'holiday.mp4' } });
  assert.deepEqual(errorMessage(new TypeError('x is undefined')), { key: 'errors:unexpected', values: {}, detail: 'x is undefined' });
});

test('a refusal with a common cause is said plainly, its values rounded: "2 s", "50 BPM", not six decimals', async () => {
  const detail = 'estimate_tempo: 2.000000 s of curve is too short for a 50.000000 BPM beat (needs two periods, 2.400000 s)';
  const m = errorMessage(new CoreError(ErrorCode.NOT_ENOUGH_DATA, detail));
  assert.equal(m.key, 'errors:cause.tooShortForTempo');
  assert.equal(messageText(m), 'The recording is too short to find a beat: 2 s, and even the slowest tempo looked for (50 BPM) needs 2.4 s.');
  assert.deepEqual(messageDetails(m), [detail]);
  const noRepeat = errorMessage(new CoreError(ErrorCode.NOT_ENOUGH_DATA, "take 'skeletons': find_cycle: the keyposes do not repeat (the best period, 4 keyposes, scores 0.61, above 0.35)"));
  await setLanguage('ja');
  assert.equal(messageText(noRepeat), 'この踊りのキーポーズは繰り返さないため、周期が見つかりませんでした。「ここから」「ここまで」で周期を指定してください。');
  await setLanguage('en');
});

test('numbers in a message are rounded for people (at most two decimals, three below 1)', () => {
  assert.equal(humanNumber(2.000000), 2);
  assert.equal(humanNumber(2.4000001), 2.4);
  assert.equal(humanNumber(123.456789), 123.46);
  assert.equal(humanNumber(0.0123456), 0.012);
});

test('counts pick the plural form in English', () => {
  assert.equal(messageText(message('studio:beats.tooFewTaps', { count: 1 })), 'Only 1 tap: tap at least four beats to correct the grid.');
  assert.equal(messageText(message('studio:beats.tooFewTaps', { count: 3 })), 'Only 3 taps: tap at least four beats to correct the grid.');
});
