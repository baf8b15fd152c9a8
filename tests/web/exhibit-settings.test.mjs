import assert from 'node:assert/strict';
import { test } from 'node:test';
import { EXHIBIT_DEFAULTS, exhibitFromUrl, loadExhibitSettings, saveExhibitSettings, validExhibitSettings } from '../../web/src/exhibit/exhibit-settings.js';

const memoryStorage = () => {
  const items = new Map();
  return { getItem: (k) => items.get(k) ?? null, setItem: (k, v) => items.set(k, String(v)) };
};

test('stored exhibit settings that do not fit fall back to the defaults field by field', () => {
  const s = validExhibitSettings({ enabled: 'yes', idleSeconds: 3, pin: '12a4', allowFiles: true, start: { tab: 'style', dims: 9, keyposeOptions: { globalPrime: 0.2 }, language: 'fr' } });
  assert.equal(s.enabled, EXHIBIT_DEFAULTS.enabled);
  assert.equal(s.idleSeconds, EXHIBIT_DEFAULTS.idleSeconds, 'an owner idle time under 10 s is refused');
  assert.equal(s.pin, EXHIBIT_DEFAULTS.pin);
  assert.equal(s.allowFiles, true);
  assert.deepEqual(s.start, { tab: 'studio', dims: 3, keyposeOptions: { globalPrime: 0.2 }, language: null });
});

test('the owner settings saved are the ones loaded after a reload', () => {
  const storage = memoryStorage();
  assert.ok(saveExhibitSettings({ enabled: true, idleSeconds: 45, pin: '2468', allowFiles: false, start: { tab: 'lowdim', dims: 5, language: 'ja' } }, storage));
  const s = loadExhibitSettings(storage);
  assert.deepEqual([s.enabled, s.idleSeconds, s.pin, s.start.tab, s.start.dims, s.start.language], [true, 45, '2468', 'lowdim', 5, 'ja']);
});

test('a broken stored value does not stop the studio: the defaults apply', () => {
  const storage = memoryStorage();
  storage.setItem('keypose-studio.exhibit.v1', '{not json');
  assert.deepEqual(loadExhibitSettings(storage), validExhibitSettings({}));
});

test('?exhibit=1 opens an exhibit, ?exhibit=0 the studio even where the owner enabled it, ?idle shortens the idle time', () => {
  const owner = validExhibitSettings({ enabled: true, idleSeconds: 60 });
  assert.deepEqual(exhibitFromUrl(new URLSearchParams(''), validExhibitSettings({})), { on: false, idleSeconds: 90 });
  assert.deepEqual(exhibitFromUrl(new URLSearchParams('exhibit=1&idle=3'), validExhibitSettings({})), { on: true, idleSeconds: 3 });
  assert.deepEqual(exhibitFromUrl(new URLSearchParams(''), owner), { on: true, idleSeconds: 60 });
  assert.equal(exhibitFromUrl(new URLSearchParams('exhibit=0'), owner).on, false);
  assert.equal(exhibitFromUrl(new URLSearchParams('exhibit=1&idle=abc'), owner).idleSeconds, 60);
});
