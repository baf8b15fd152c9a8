// Which study the page runs: a study folder's study.json (?study=<path>, or the path an exported study.html
// names in <meta name="keypose-study">), a study carried in the link (#study=…), the one saved on this
// device, or the default. A study file is read only from the page's own origin.
import { t } from '../i18n/i18n.js';
import { decodeStudyHash, defaultStudyConfig, parseStudyConfig, parseStudyJson } from './study-config.js';

/**
 * @typedef {({ok: true, config: import('./study-types').StudyConfig} | {ok: false, errors: import('./study-types').ConfigError[]})
 *   & {source: 'folder'|'link'|'device'|'default', baseUrl: string}} StudyChoice
 */

export const ACTIVE_STUDY_KEY = 'keypose-study:active-study';

/**
 * The study.json address the page was given, or null.
 * @param {URLSearchParams} params
 */
export function studyFileAddress(params, doc = document, here = location.href) {
  const path = params.get('study') ?? /** @type {HTMLMetaElement|null} */ (doc.querySelector('meta[name="keypose-study"]'))?.content ?? null;
  return path ? new URL(path, here) : null;
}

/**
 * @param {URLSearchParams} params
 * @returns {Promise<StudyChoice>}
 *   baseUrl: the address take files are relative to
 */
export async function chooseStudy(params) {
  const file = studyFileAddress(params);
  if (file) {
    /** @param {string} message @returns {StudyChoice} */
    const fail = (message) => ({ ok: false, errors: [{ path: '(the study file)', message }], source: 'folder', baseUrl: file.href });
    if (file.origin !== location.origin) return fail(t('study:errors.otherOrigin', { here: location.origin, there: file.origin }));
    let response;
    try {
      response = await fetch(file, { credentials: 'same-origin', cache: 'no-cache' });
    } catch (error) {
      return fail(t('study:errors.fileNotLoaded', { file: file.pathname, status: error instanceof Error ? error.message : String(error) }));
    }
    if (!response.ok) return fail(t('study:errors.fileNotLoaded', { file: file.pathname, status: `${response.status} ${response.statusText}`.trim() }));
    return { ...parseStudyJson(await response.text()), source: 'folder', baseUrl: file.href };
  }
  const fromHash = decodeStudyHash(location.hash);
  if (fromHash !== null) return { ...parseStudyJson(fromHash), source: 'link', baseUrl: location.href };
  const saved = localStorage.getItem(ACTIVE_STUDY_KEY);
  if (saved) {
    const r = parseStudyJson(saved);
    if (r.ok) return { ...r, source: 'device', baseUrl: location.href };
  }
  return { ...parseStudyConfig(structuredClone(defaultStudyConfig)), source: 'default', baseUrl: location.href };
}
