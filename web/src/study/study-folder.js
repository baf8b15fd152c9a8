// A study as a folder any static host can serve: study.json, the take files (with their music) under takes/,
// optionally the stimuli precomputed from them (stimuli.bin), and the built study page, whose study.html
// carries the study's own Content-Security-Policy (study-csp.js) and names its study.json. Zipped with fflate (zipSync: one call, no streams needed for a few MB). The same
// folder under a directory of its own plus a .jas description is a JATOS study archive (.jzip).
import { zipSync } from 'fflate';
import { safeFileName } from '../export/download.js';
import { t } from '../i18n/i18n.js';
import { collectionOf, compactStudyConfig } from './study-config.js';
import { contentSecurityPolicy, targetOrigin, withPolicyMeta } from './study-csp.js';
import { studyText } from './study-text.js';

const encoder = new TextEncoder();

/** @typedef {import('./study-types').StudyConfig} StudyConfig */
/** @typedef {import('./study-types').FolderTake} FolderTake */
/** @typedef {import('./study-types').NamedFile} NamedFile */

/**
 * The path of each take's files in the folder: takes/<n>-<name>/<file name>.
 * @param {Pick<FolderTake, 'name'|'files'>[]} takes
 * @returns {{file: string|undefined, music: string|undefined, companion: string|undefined}[]}
 */
export function takePaths(takes) {
  return takes.map((t, i) => {
    const dir = `takes/${i + 1}-${safeFileName(t.name)}`;
    /** @param {NamedFile|null|undefined} file */
    const path = (file) => (file ? `${dir}/${safeFileName(file.name)}` : undefined);
    return { file: path(t.files.motion), music: path(t.files.music), companion: path(t.files.companion) };
  });
}

export const PRECOMPUTED_FILE = 'stimuli.bin';

/**
 * The study's stimuli block for the takes of a folder (the designer's takes, in performer order).
 * @param {FolderTake[]} takes
 * @param {number[]} [performers]
 * @param {boolean} [precomputed] whether the folder carries the stimuli precomputed (PRECOMPUTED_FILE)
 */
export function fileStimuli(takes, performers, precomputed = false) {
  const paths = takePaths(takes);
  return {
    source: 'file',
    ...(precomputed ? { precomputed: PRECOMPUTED_FILE } : {}),
    takes: takes.map((t, i) => {
      /** @type {{file: string|undefined, name: string, keyposeFrames: number[], companion?: string, music?: string, musicStartS?: number}} */
      const entry = { file: paths[i].file, name: t.name, keyposeFrames: [...t.keyposeFrames] };
      if (paths[i].companion) entry.companion = paths[i].companion;
      if (paths[i].music) {
        entry.music = paths[i].music;
        entry.musicStartS = Math.round(t.musicStartS * 1000) / 1000;
      }
      return entry;
    }),
    ...(performers ? { performers } : {}),
  };
}

/**
 * The exported page: the study's policy (only its target's origin added) and the study it runs.
 * @param {string} html
 * @param {StudyConfig} config
 */
export function studyPageHtml(html, config) {
  const origin = targetOrigin(collectionOf(config));
  const named = html.replace(/<head>/i, (head) => `${head}\n  <meta name="keypose-study" content="study.json">`);
  return withPolicyMeta(named, contentSecurityPolicy(origin ? [origin] : []));
}

// The folder's front door for hosts that serve index.html (a meta refresh: no script), with the app's icon so
// that the browser does not ask the host for a /favicon.ico it lacks.
/** @param {string|undefined} icon */
const indexHtml = (icon) => `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><meta http-equiv="refresh" content="0; url=study.html"><title>Study</title>${icon ? `<link rel="icon" href="${icon}" type="image/svg+xml">` : ''}</head>
<body><p><a href="study.html">Open the study</a></p></body></html>
`;

/**
 * @param {object} p
 * @param {StudyConfig} p.config a parsed study whose stimuli are fileStimuli(takes)
 * @param {Pick<FolderTake, 'name'|'files'>[]} p.takes with p.readFile giving each file's bytes
 * @param {(file: NamedFile) => Promise<Uint8Array>} p.readFile
 * @param {Map<string, Uint8Array>} p.appFiles the built study page (study.html and what it loads)
 * @param {Uint8Array} [p.stimuli] the precomputed stimuli (precomputed-stimuli.js), when config.stimuli.precomputed names them
 * @returns {Promise<Map<string, Uint8Array>>} path in the folder → bytes
 */
export async function studyFolderFiles({ config, takes, readFile, appFiles, stimuli }) {
  const files = new Map();
  for (const [path, bytes] of appFiles) files.set(path, bytes);
  const page = appFiles.get('study.html');
  if (!page) throw new Error('the built study page (study.html) is missing from the app files');
  files.set('study.html', encoder.encode(studyPageHtml(new TextDecoder().decode(page), config)));
  files.set('index.html', encoder.encode(indexHtml([...appFiles.keys()].find((path) => /(^|\/)favicon[^/]*\.svg$/.test(path)))));
  files.set('study.json', encoder.encode(`${JSON.stringify(compactStudyConfig(config), null, 2)}\n`));
  const precomputed = config.stimuli.precomputed;
  if (Boolean(precomputed) !== Boolean(stimuli)) {
    throw new Error(precomputed ? `study.json names ${precomputed}, but no precomputed stimuli were given` : 'precomputed stimuli were given, but study.json does not name them (stimuli.precomputed)');
  }
  if (precomputed && stimuli) files.set(precomputed, stimuli);
  // The take files stay in the folder either way: the rows name them, and the designer re-opens them.
  const paths = takePaths(takes);
  for (const [i, take] of takes.entries()) {
    for (const role of /** @type {const} */ (['motion', 'music', 'companion'])) {
      const file = take.files[role];
      if (file) files.set(/** @type {string} */ (paths[i][role === 'motion' ? 'file' : role]), await readFile(file));  // a path is there for every file given
    }
  }
  return files;
}

// Already-compressed files (music, wasm) are stored; text is deflated.
const STORED = /\.(mp3|ogg|oga|m4a|aac|opus|webm|flac|wasm|png|jpg|zip)$/i;

/**
 * @param {Map<string, Uint8Array>} files path → bytes
 * @param {string} [prefix]
 */
export function zipFolder(files, prefix = '') {
  /** @type {import('fflate').Zippable} */
  const entries = {};
  for (const [path, bytes] of files) entries[`${prefix}${path}`] = [bytes, { level: STORED.test(path) ? 0 : 6 }];
  return zipSync(entries);
}

/**
 * JATOS's study description (.jas, format version 3): one component, the study page, reloadable (resume).
 * @param {StudyConfig} config
 * @param {{dirName: string, uuid?: string, componentUuid?: string, batchUuid?: string}} ids
 */
export function jatosStudyDescription(config, { dirName, uuid = crypto.randomUUID(), componentUuid = crypto.randomUUID(), batchUuid = crypto.randomUUID() }) {
  return {
    version: '3',
    data: {
      uuid, title: studyText(config.title, 'en', t('study:defaultTitle', { lng: 'en' })), description: `Keypose Studio perception study ${config.id}`, groupStudy: false, linearStudy: false,
      allowPreview: false, dirName, comments: '', jsonData: null, endRedirectUrl: '', studyEntryMsg: null,
      componentList: [{ uuid: componentUuid, title: 'Motion study', htmlFilePath: 'study.html', reloadable: true, active: true, comments: '', jsonData: null }],
      batchList: [{
        uuid: batchUuid, title: 'Default', active: true, maxActiveMembers: null, maxTotalMembers: null, maxTotalWorkers: null,
        allowedWorkerTypes: ['Jatos', 'PersonalSingle', 'PersonalMultiple', 'GeneralSingle', 'GeneralMultiple', 'MT'], comments: null, jsonData: null,
      }],
    },
  };
}

// Directory names JATOS refuses for a study's assets (StudyProperties' validation).
const JATOS_RESERVED_DIRS = new Set(['jatos', 'publix', 'public', 'assets', 'study_assets_root', 'study_assets']);

/**
 * The study's assets directory on JATOS: its id made safe, never one of the names JATOS reserves.
 * @param {string} id
 */
export function jatosDirName(id) {
  const safe = safeFileName(id).replace(/^\.+/, '') || 'study';
  return JATOS_RESERVED_DIRS.has(safe.toLowerCase()) ? `study-${safe}` : safe;
}

/**
 * The study page as JATOS runs it: jatos.js in the head, as JATOS requires (it starts on the window's load event,
 * so a script added later would never start).
 * @param {string} html
 */
export function jatosPageHtml(html) {
  return html.replace(/<head>/i, (head) => `${head}\n  <script src="jatos.js"></script>`);
}

/**
 * The .jzip: <dirName>/ holding the study folder (its page loading jatos.js), and <dirName>.jas describing it.
 * @param {Map<string, Uint8Array>} files
 * @param {StudyConfig} config
 * @param {{uuid?: string, componentUuid?: string, batchUuid?: string}} [ids]
 */
export function jatosArchive(files, config, ids = {}) {
  const dirName = jatosDirName(config.id);
  const pages = new Map([...files].map(([path, bytes]) => /** @type {[string, Uint8Array]} */ ([path, path === 'study.html' ? encoder.encode(jatosPageHtml(new TextDecoder().decode(bytes)))  : bytes])));
  const all = new Map([...pages].map(([path, bytes]) => [`${dirName}/${path}`, bytes]));
  all.set(`${dirName}.jas`, encoder.encode(JSON.stringify(jatosStudyDescription(config, { dirName, ...ids }), null, 2)));
  return zipFolder(all);
}
