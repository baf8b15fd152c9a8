// A study text in the participant's language: their language, else English, else the first given; a plain string
// is the same in every language.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { studyText, studyTextIn } from '../../web/src/study/study-text.js';

test('the participant\'s language is shown when the study gives it, with its language code', () => {
  assert.deepEqual(studyTextIn({ en: 'Dance', ja: '踊り' }, 'ja'), { text: '踊り', language: 'ja' });
  assert.deepEqual(studyTextIn({ en: 'Dance', ja: '踊り' }, 'en'), { text: 'Dance', language: 'en' });
});

test('a language the study lacks falls back to English, then to the first language given', () => {
  assert.deepEqual(studyTextIn({ ja: '踊り', en: 'Dance' }, 'fr'), { text: 'Dance', language: 'en' });
  assert.deepEqual(studyTextIn({ ja: '踊り' }, 'en'), { text: '踊り', language: 'ja' });
  assert.deepEqual(studyTextIn({ ja: '', en: 'Dance' }, 'ja'), { text: 'Dance', language: 'en' });
});

test('a plain string is shown in every language and says no language; no text gives the fallback', () => {
  assert.deepEqual(studyTextIn('Dance', 'ja'), { text: 'Dance', language: null });
  assert.equal(studyTextIn(undefined, 'ja'), null);
  assert.equal(studyTextIn({}, 'ja'), null);
  assert.equal(studyText(undefined, 'ja', 'built-in'), 'built-in');
  assert.equal(studyText('  ', 'en', 'built-in'), 'built-in');
});
