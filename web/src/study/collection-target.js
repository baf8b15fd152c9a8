// The places a study's answers can go besides the participant's browser, each with one `send(rows, signal)`
// that resolves only when the place has acknowledged the rows: a POST endpoint (JSON Lines, 2xx), JATOS
// (jatos.appendResultData of jatos.js, which the JATOS server serves) and DataPipe (the OSF, through the
// @jspsych-contrib/plugin-pipe's own request). "browser" has no target: nothing leaves the browser.
import { t } from '../i18n/i18n.js';
import { toJsonLines } from './data-writers.js';

/** @typedef {import('./study-types').TrialRow} TrialRow */
/** @typedef {{kind: string, send: (rows: TrialRow[], signal?: AbortSignal) => Promise<void>}} CollectionTarget */

/**
 * POST the rows as JSON Lines; any 2xx acknowledges them (the server keeps one row per row_id).
 * @param {string} endpoint
 * @param {typeof fetch} [fetchImpl]
 * @returns {CollectionTarget}
 */
export function postTarget(endpoint, fetchImpl = (...a) => fetch(...a)) {
  return {
    kind: 'post',
    async send(rows, signal) {
      const response = await fetchImpl(endpoint, {
        method: 'POST', headers: { 'Content-Type': 'application/x-ndjson' }, body: toJsonLines(rows), credentials: 'omit', signal,
      });
      if (!response.ok) throw new Error(t('study:delivery.serverAnswered', { status: `${response.status} ${response.statusText}`.trim() }));
    },
  };
}

/**
 * JATOS keeps one result text per component run; each batch is appended to it as JSON Lines. JATOS has no
 * per-row key, so a batch whose acknowledgement was lost is appended again on retry: analyses keep the first
 * row of each row_id (docs/study.md).
 * @param {import('./study-types').Jatos} jatos
 * @returns {CollectionTarget}
 */
export function jatosTarget(jatos) {
  return {
    kind: 'jatos',
    async send(rows) {
      await jatos.appendResultData(toJsonLines(rows));
    },
  };
}

/**
 * DataPipe writes one OSF file per row (named by its row_id); a file that exists already is not written
 * again, so a retry never duplicates. The plugin's saveData returns the error instead of throwing it.
 */
// The plugin is loaded only for a DataPipe study (it brings jsPsych's page code along).
/** @param {[string, string, string]} args experiment id, file name, text */
const pipeSave = async (...args) => (await import('@jspsych-contrib/plugin-pipe')).default.saveData(...args);

// DataPipe's reply when the file (this row) is on the OSF already: the row was stored by an earlier try.
// Its API renamed OSF_FILE_EXISTS to FILE_EXISTS; a 202 (queued for upload) has error null and counts as stored.
const DATAPIPE_ALREADY_STORED = new Set(['OSF_FILE_EXISTS', 'FILE_EXISTS']);

/**
 * @param {string} experimentId
 * @param {(experimentId: string, name: string, text: string) => Promise<any>} [saveData] the plugin's (its reply is untyped)
 * @returns {CollectionTarget}
 */
export function dataPipeTarget(experimentId, saveData = pipeSave) {
  return {
    kind: 'datapipe',
    async send(rows) {
      for (const row of rows) {
        const result = await saveData(experimentId, `${row.row_id.replace(/[^\w.-]+/g, '_')}.json`, JSON.stringify(row));
        if (result instanceof Error) throw new Error(t('study:delivery.dataPipeUnreachable', { reason: result.message }));
        if (result?.error && !DATAPIPE_ALREADY_STORED.has(String(result.error))) {
          throw new Error(t('study:delivery.dataPipeRefused', { reason: `${result.error}${result.message ? ` (${result.message})` : ''}` }));
        }
      }
    },
  };
}

/**
 * @param {{target: string, endpoint: string, experimentId: string}} collection
 * @param {{jatos?: import('./study-types').Jatos}} [where]
 * @returns {CollectionTarget|null} the target, or null
 */
export function makeCollectionTarget(collection, { jatos } = {}) {
  if (collection.target === 'post') return postTarget(collection.endpoint);
  if (collection.target === 'jatos') return jatosTarget(jatos);
  if (collection.target === 'datapipe') return dataPipeTarget(collection.experimentId);
  return null;
}
