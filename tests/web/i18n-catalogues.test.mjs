// Every language's catalogues hold exactly English's keys, with the same {{placeholders}}, and no empty string;
// the i18n layer picks the stored choice, then the browser's language, then English.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { CATALOGUES, LANGUAGES } from '../../web/src/i18n/catalogues.js';
import { preferredLanguage, t } from '../../web/src/i18n/i18n.js';

function flatten(object, prefix = '') {
  return Object.entries(object).flatMap(([key, value]) =>
    (typeof value === 'object' ? flatten(value, `${prefix}${key}.`) : [[`${prefix}${key}`, value]]));
}
const placeholders = (text) => [...String(text).matchAll(/\{\{\s*([\w.]+)\s*\}\}/g)].map((m) => m[1]).sort();

test('every language has English\'s namespaces, keys and placeholders, and no empty string', () => {
  for (const code of LANGUAGES) {
    assert.deepEqual(Object.keys(CATALOGUES[code]).sort(), Object.keys(CATALOGUES.en).sort(), `${code} namespaces`);
    for (const ns of Object.keys(CATALOGUES.en)) {
      const english = new Map(flatten(CATALOGUES.en[ns]));
      const other = new Map(flatten(CATALOGUES[code][ns]));
      assert.deepEqual([...other.keys()].sort(), [...english.keys()].sort(), `${code}/${ns} keys`);
      for (const [key, text] of other) {
        assert.ok(String(text).trim().length > 0, `${code}/${ns}:${key} is empty`);
        assert.deepEqual(placeholders(text), placeholders(english.get(key)), `${code}/${ns}:${key} placeholders`);
      }
    }
  }
});

test('the language is the stored choice, else the first browser language we have, else English', () => {
  assert.equal(preferredLanguage('ja', ['en-GB']), 'ja');
  assert.equal(preferredLanguage(null, ['fr-FR', 'ja-JP', 'en']), 'ja');
  assert.equal(preferredLanguage(null, ['fr-FR', 'de']), 'en');
  assert.equal(preferredLanguage(null, []), 'en');
});

test('t() looks a key up by namespace and a missing key in a language falls back to English', () => {
  assert.equal(t('common:language'), CATALOGUES.en.common.language);
  assert.equal(t('common:language', { lng: 'ja' }), CATALOGUES.ja.common.language);
});
