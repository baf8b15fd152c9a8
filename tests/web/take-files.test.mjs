// Takes picked as a folder: one per folder holding a motion file, named by its folder and told apart.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { takeGroups, takeName } from '../../web/src/study/take-files.js';

const file = (webkitRelativePath) => ({ name: webkitRelativePath.split('/').pop(), webkitRelativePath });

test('a dataset folder gives one take per folder with a motion file; its other files are left out', () => {
  const picked = ['dance-with-melody/SOURCE.txt', 'dance-with-melody/DANCE_W_14/skeletons.json', 'dance-with-melody/DANCE_W_14/audio.mp3',
    'dance-with-melody/DANCE_W_14/config.json', 'dance-with-melody/DANCE_C_2/config.json', 'dance-with-melody/DANCE_C_2/skeletons.json',
    'dance-with-melody/notes/config.json'].map(file);
  const groups = takeGroups(picked);
  assert.deepEqual(groups.map((g) => [g.folder, g.files.map((f) => f.name)]), [
    ['dance-with-melody/DANCE_C_2', ['config.json', 'skeletons.json']],
    ['dance-with-melody/DANCE_W_14', ['skeletons.json', 'audio.mp3', 'config.json']],
  ]);
});

test('files picked one by one are one take, all of them given to the loader (which names what it cannot read)', () => {
  const picked = [{ name: 'walk.c3d', webkitRelativePath: '' }, { name: 'readme.txt', webkitRelativePath: '' }];
  assert.deepEqual(takeGroups(picked), [{ folder: '', files: picked }]);
});

test("a take is named by its folder, else by the loader's name, told apart from the names in use", () => {
  assert.equal(takeName('skeletons', 'dance-with-melody/DANCE_W_14', []), 'DANCE_W_14');
  assert.equal(takeName('skeletons', '', ['skeletons']), 'skeletons (2)');
  assert.equal(takeName('skeletons', 'a/DANCE_W_14', ['DANCE_W_14', 'DANCE_W_14 (2)']), 'DANCE_W_14 (3)');
});
