// Messages for the user are data ({key, values}) turned into text in the language of the moment: nested messages
// and lists translate, names stay as they are; a core error becomes its code's sentence with the core's detail kept.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { CoreError, ErrorCode } from '../../web/src/core/error-codes.js';
import { setLanguage } from '../../web/src/i18n/i18n.js';
import { errorMessage, LocalizedError } from '../../web/src/ui/error-message.js';
import { message, messageText } from '../../web/src/ui/message-text.js';

test('a message with a nested message and a list reads in the language switched to, names left as they are', async () => {
  const summary = message('studio:opened.summary', { file: 'anna.bvh', parts: ['BVH', message('studio:opened.upright'), '60 fps'] });
  await setLanguage('en');
  assert.equal(messageText(summary), 'anna.bvh: BVH, turned upright, 60 fps');
  await setLanguage('ja');
  assert.equal(messageText(summary), 'anna.bvh：BVH、向きを直立に補正、60 fps');
  await setLanguage('en');
});

test('a core error is its code\'s sentence with the core\'s detail kept; the page\'s own errors keep their key', async () => {
  const core = errorMessage(new CoreError(ErrorCode.MALFORMED_FILE, 'C3D: 12 frames announced, 3 present'));
  assert.deepEqual(core, { key: 'errors:malformed_file', values: { detail: 'C3D: 12 frames announced, 3 present' } });
  await setLanguage('ja');
  assert.equal(messageText(core), 'ファイルが壊れているか、不完全です（C3D: 12 frames announced, 3 present）');
  await setLanguage('en');
  assert.deepEqual(errorMessage(new CoreError(ErrorCode.ABORTED, 'the analysis was stopped')), { key: 'errors:aborted', values: {} });
  const own = new LocalizedError('video:notPlayable', { file: 'holiday.mp4' });
  assert.equal(own.message, 'holiday.mp4: not a video this browser can play (WebM and MP4 work)');
  assert.deepEqual(errorMessage(own), { key: 'video:notPlayable', values: { file: 'holiday.mp4' } });
  assert.deepEqual(errorMessage(new TypeError('x is undefined')), { key: 'errors:unexpected', values: { detail: 'x is undefined' } });
});

test('counts pick the plural form in English', () => {
  assert.equal(messageText(message('studio:beats.tooFewTaps', { count: 1 })), 'Only 1 tap: tap at least four beats to correct the grid.');
  assert.equal(messageText(message('studio:beats.tooFewTaps', { count: 3 })), 'Only 3 taps: tap at least four beats to correct the grid.');
});
