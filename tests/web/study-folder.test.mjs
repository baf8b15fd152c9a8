import assert from 'node:assert/strict';
import { test } from 'node:test';
import { unzipSync } from 'fflate';
import './support/aliases.mjs';

const { studyFolderFiles, zipFolder, jatosArchive, jatosDirName, fileStimuli } = await import('../../web/src/study/study-folder.js');
const { parseStudyConfig } = await import('../../web/src/study/study-config.js');

const text = (bytes) => new TextDecoder().decode(bytes);
const bytes = (s) => new TextEncoder().encode(s);
const takes = [
  { name: 'Waltz W 1', keyposeFrames: [3, 40, 77], musicStartS: 1.2345, files: { motion: { name: 'skeletons.json' }, music: { name: 'audio.mp3' } } },
  { name: 'Salsa/lead', keyposeFrames: [0, 9], musicStartS: 0, files: { motion: { name: '60_01.amc' }, companion: { name: '60.asf' } } },
];
const appFiles = new Map([
  ['study.html', bytes('<!doctype html><html><head><meta charset="utf-8"><script type="module" src="./assets/study-1.js"></script></head><body></body></html>')],
  ['assets/study-1.js', bytes('console.log(1)')],
]);
const study = (collection) => {
  const r = parseStudyConfig({ schemaVersion: 1, id: 'waltz-study', stimuli: fileStimuli(takes), ...(collection ? { collection } : {}) });
  assert.ok(r.ok, JSON.stringify(r.errors));
  return r.config;
};
const readFile = async (file) => bytes(`bytes of ${file.name}`);

test('a study folder holds study.json naming each take file beside it, the files, and a study.html with the target\'s policy', async () => {
  const config = study({ target: 'post', endpoint: 'https://data.lab.example/collect' });
  const files = await studyFolderFiles({ config, takes, readFile, appFiles });
  const unzipped = unzipSync(zipFolder(files));
  assert.deepEqual(Object.keys(unzipped).sort(), ['assets/study-1.js', 'index.html', 'study.html', 'study.json',
    'takes/1-Waltz_W_1/audio.mp3', 'takes/1-Waltz_W_1/skeletons.json', 'takes/2-Salsa_lead/60.asf', 'takes/2-Salsa_lead/60_01.amc']);
  const json = JSON.parse(text(unzipped['study.json']));
  assert.deepEqual(json.stimuli.takes[0], { file: 'takes/1-Waltz_W_1/skeletons.json', name: 'Waltz W 1', keyposeFrames: [3, 40, 77], music: 'takes/1-Waltz_W_1/audio.mp3', musicStartS: 1.235 });
  assert.equal(json.stimuli.takes[1].companion, 'takes/2-Salsa_lead/60.asf');
  assert.equal(text(unzipped['takes/2-Salsa_lead/60_01.amc']), 'bytes of 60_01.amc');
  assert.ok(parseStudyConfig(json).ok, 'study.json is a valid study');
  const html = text(unzipped['study.html']);
  assert.match(html, /<meta http-equiv="Content-Security-Policy" content="[^"]*connect-src 'self' https:\/\/data\.lab\.example;/);
  assert.match(html, /<meta name="keypose-study" content="study.json">/);
  assert.doesNotMatch(html, /unsafe-inline/);
});

test('a study kept in the browser gets the base policy (no other origin)', async () => {
  const files = await studyFolderFiles({ config: study(undefined), takes, readFile, appFiles });
  assert.match(text(files.get('study.html')), /connect-src 'self';/);
});

test('the JATOS archive is the folder under its dirName plus a .jas (version 3) whose one component is study.html', async () => {
  const config = study({ target: 'jatos' });
  const files = await studyFolderFiles({ config, takes, readFile, appFiles });
  const unzipped = unzipSync(jatosArchive(files, config, { uuid: 'u-1', componentUuid: 'c-1', batchUuid: 'b-1' }));
  const names = Object.keys(unzipped);
  assert.ok(names.includes('waltz-study.jas'));
  assert.ok(names.filter((n) => n !== 'waltz-study.jas').every((n) => n.startsWith('waltz-study/')));
  assert.ok(names.includes('waltz-study/study.html') && names.includes('waltz-study/takes/1-Waltz_W_1/skeletons.json'));
  const jas = JSON.parse(text(unzipped['waltz-study.jas']));
  assert.equal(jas.version, '3');
  assert.equal(jas.data.uuid, 'u-1');
  assert.equal(jas.data.dirName, 'waltz-study');
  assert.deepEqual(jas.data.componentList.map((c) => [c.htmlFilePath, c.reloadable, c.active]), [['study.html', true, true]]);
  assert.equal(jas.data.batchList.length, 1);
  // JATOS's wire name of the MTurk worker type is "MT" (its display name MTurk would be stored and never match).
  assert.ok(jas.data.batchList[0].allowedWorkerTypes.includes('MT') && !jas.data.batchList[0].allowedWorkerTypes.includes('MTurk'));
  // jatos.js is in the page's head (it starts on the window's load event), before the study's module script.
  const page = text(unzipped['waltz-study/study.html']);
  assert.ok(page.indexOf('<script src="jatos.js"></script>') > 0 && page.indexOf('<script src="jatos.js"></script>') < page.indexOf('type="module"'));
  assert.ok(!text(files.get('study.html')).includes('jatos.js'), 'the plain folder\'s page does not load jatos.js');
});

test('the JATOS assets directory is never a name JATOS reserves', () => {
  assert.equal(jatosDirName('waltz-study'), 'waltz-study');
  for (const reserved of ['jatos', 'publix', 'Assets', 'study_assets_root']) assert.equal(jatosDirName(reserved), `study-${reserved}`);
  assert.equal(jatosDirName('..'), 'study');
});

test('a file study needs its takes, and a target needs what it sends to', () => {
  const messages = (v) => parseStudyConfig({ schemaVersion: 1, id: 'x', ...v }).errors?.map((e) => e.message) ?? [];
  assert.deepEqual(messages({ stimuli: { source: 'file' } }), ['stimuli.takes is missing: source "file" needs the take files of the study folder']);
  assert.match(messages({ stimuli: { source: 'file', takes: [{ file: '../etc/passwd', name: 'x' }] } })[0], /stimuli\.takes\[0\]\.file does not have the expected form/);
  assert.match(messages({ stimuli: { source: 'file', takes: [{ file: 'https://x/y.bvh', name: 'x' }] } })[0], /expected form/);
  assert.deepEqual(messages({ stimuli: { source: 'file', takes: [{ file: 'a.bvh', name: 'A' }], performers: [1] } }), ['stimuli.performers[0] is performer 1, but the stimuli have only 1 (0 to 0)']);
  assert.deepEqual(messages({ collection: { target: 'post' } }), ['collection.endpoint must be an http(s) address for target "post", got ""']);
  assert.deepEqual(messages({ collection: { target: 'datapipe' } }), ['collection.experimentId is missing: target "datapipe" needs the experiment id DataPipe gave you']);
});

test('a precomputed folder holds stimuli.bin beside study.json, which names it and still names every take file', async () => {
  const r = parseStudyConfig({ schemaVersion: 1, id: 'waltz-study', stimuli: fileStimuli(takes, undefined, true) });
  assert.ok(r.ok, JSON.stringify(r.errors));
  const stimuli = bytes('KPSTIM01 pretend');
  const files = await studyFolderFiles({ config: r.config, takes, readFile, appFiles, stimuli });
  assert.equal(files.get('stimuli.bin'), stimuli);
  const json = JSON.parse(text(files.get('study.json')));
  assert.equal(json.stimuli.precomputed, 'stimuli.bin');
  assert.deepEqual(json.stimuli.takes.map((t) => t.file), ['takes/1-Waltz_W_1/skeletons.json', 'takes/2-Salsa_lead/60_01.amc']);
  assert.ok(files.has('takes/1-Waltz_W_1/skeletons.json'));
  await assert.rejects(studyFolderFiles({ config: r.config, takes, readFile, appFiles }), /study\.json names stimuli\.bin, but no precomputed stimuli were given/);
  await assert.rejects(studyFolderFiles({ config: study(undefined), takes, readFile, appFiles, stimuli }), /study\.json does not name them/);
});
