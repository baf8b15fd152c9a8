// The study file: parsed and checked against shared/study-schema.json (defaults filled in), the checks the
// schema cannot express, and the study carried in a link (the URL hash, base64url of its JSON).
import schema from '@shared/study-schema.json';
import { t } from '../i18n/i18n.js';
import { validateAgainstSchema } from './schema-validator.js';
import { studyTextIn } from './study-text.js';

export const studySchema = schema;

/** The study's texts, each a string or one per language (study-text.js); the designer edits each language. */
export const STUDY_TEXT_FIELDS = Object.freeze(['title', 'question', 'answerLabels.left', 'answerLabels.right', 'consentText', 'instructionsText',
  'finishedText', 'kiosk.consentText']);

/** The study's designs: the original in the middle (the dissertation's), or the two reconstructions alone. */
export const Design = Object.freeze({ REFERENCE: 'reference', NO_REFERENCE: 'no-reference' });

/** @typedef {import('./study-types').StudyConfig} StudyConfig */
/** @typedef {import('./study-types').ConfigError} ConfigError */

/**
 * The value at a field path like "kiosk.consentText".
 * @param {StudyConfig} config
 * @param {string} path
 * @returns {any}
 */
export const fieldAt = (config, path) => path.split('.').reduce((/** @type {any} */ value, key) => value?.[key], config);

/** The study used when none is given: every demo performer, 3 dimensions, approach 1, the built-in texts. */
export const defaultStudyConfig = Object.freeze({
  schemaVersion: 1,
  id: 'keypose-demo-study',
});

/** A new study's id (not the demo's, so its answers are not mixed with the demo's): study-<date>-<random>. */
export function freshStudyId(now = new Date(), random = crypto.getRandomValues(new Uint8Array(3))) {
  const date = now.toISOString().slice(0, 10).replaceAll('-', '');
  return `study-${date}-${[...random].map((b) => b.toString(16).padStart(2, '0')).join('')}`;
}

/**
 * @param {any} value a parsed study JSON
 * @param {{performerCount?: number}} [known] what the stimuli offer, to check performer indices against
 * @returns {{ok: true, config: StudyConfig} | {ok: false, errors: ConfigError[]}}
 */
export function parseStudyConfig(value, known = {}) {
  const { value: config, errors } = validateAgainstSchema(value, schema);
  if (errors.length) return { ok: false, errors };
  const count = known.performerCount ?? config.stimuli.takes?.length;
  if (count !== undefined) {
    config.stimuli.performers?.forEach((/** @type {number} */ p, /** @type {number} */ i) => {
      if (p >= count) {
        errors.push({ path: `stimuli.performers[${i}]`, message: t('study:schema.noSuchPerformer', { field: `stimuli.performers[${i}]`, p, n: count, last: count - 1 }) });
      }
    });
  }
  const available = (config.stimuli.performers?.length ?? count ?? Infinity) * config.dimensions.length;
  if (config.sequences !== undefined && config.sequences > available) {
    errors.push({ path: 'sequences', message: t('study:schema.tooManySequences', { n: config.sequences, available }) });
  }
  for (const field of ['completionUrl', 'postEndpoint', 'studyUrl']) {
    if (config[field] && !isHttpUrl(config[field])) {
      errors.push({ path: field, message: t('study:schema.notHttp', { field, got: JSON.stringify(config[field]) }) });
    }
  }
  errors.push(...stimulusErrors(config), ...collectionErrors(config), ...textErrors(config));
  return errors.length ? { ok: false, errors } : { ok: true, config };
}

/** @param {StudyConfig} config @returns {ConfigError[]} */
function stimulusErrors(config) {
  const { source, takes, precomputed } = config.stimuli;
  if (source === 'demo') {
    if (precomputed) return [{ path: 'stimuli.precomputed', message: t('study:schema.precomputedNeedsFile') }];
    return takes ? [{ path: 'stimuli.takes', message: t('study:schema.takesNeedFile') }] : [];
  }
  return takes ? [] : [{ path: 'stimuli.takes', message: t('study:schema.takesMissing') }];
}

// An object of texts per language must give at least one text (an empty one would silently show nothing).
/** @param {StudyConfig} config @returns {ConfigError[]} */
function textErrors(config) {
  return STUDY_TEXT_FIELDS.filter((field) => typeof fieldAt(config, field) === 'object' && !studyTextIn(fieldAt(config, field), 'en'))
    .map((field) => ({ path: field, message: t('study:schema.noText', { field }) }));
}

/** @param {StudyConfig} config @returns {ConfigError[]} */
function collectionErrors(config) {
  const c = config.collection;
  if (config.postEndpoint && c.target !== 'browser' && c.target !== 'post') {
    return [{ path: 'postEndpoint', message: t('study:schema.endpointAndTarget', { target: c.target }) }];
  }
  if (c.target === 'post' && !isHttpUrl(c.endpoint)) {
    return [{ path: 'collection.endpoint', message: t('study:schema.postEndpointNotHttp', { got: JSON.stringify(c.endpoint) }) }];
  }
  if (c.target === 'datapipe' && !c.experimentId) {
    return [{ path: 'collection.experimentId', message: t('study:schema.experimentIdMissing') }];
  }
  return [];
}

/**
 * Where the study's answers go: {target, endpoint, experimentId}; the older postEndpoint is a "post" target.
 * @param {StudyConfig} config
 * @returns {{target: string, endpoint: string, experimentId: string}} (the schema fills in endpoint and experimentId)
 */
export function collectionOf(config) {
  if (config.postEndpoint && config.collection.target === 'browser') return { target: 'post', endpoint: config.postEndpoint, experimentId: '' };
  return config.collection;
}

/**
 * Parses the text of a study file; JSON syntax errors are reported like field errors.
 * @param {string} text
 * @param {{performerCount?: number}} [known]
 * @returns {{ok: true, config: StudyConfig} | {ok: false, errors: ConfigError[]}}
 */
export function parseStudyJson(text, known) {
  let value;
  try {
    value = JSON.parse(text);
  } catch (error) {
    return { ok: false, errors: [{ path: '(the file)', message: t('study:schema.notJson', { reason: error instanceof Error ? error.message : String(error) }) }] };
  }
  return parseStudyConfig(value, known);
}

/**
 * One line per error, for showing where the user is looking.
 * @param {ConfigError[]} errors
 */
export function describeConfigErrors(errors) {
  return errors.map((e) => e.message).join('\n');
}

/** @param {unknown} text */
function isHttpUrl(text) {
  try {
    const url = new URL(/** @type {string} */ (text));
    return url.protocol === 'https:' || url.protocol === 'http:';
  } catch {
    return false;
  }
}

// The fields worth keeping in a file or link: the defaults are left out so a link stays short.
/** @param {StudyConfig} config @returns {StudyConfig} */
export function compactStudyConfig(config) {
  /** @type {StudyConfig} */
  const out = {};
  const properties = /** @type {Record<string, {default?: unknown}>} */ (/** @type {unknown} */ (schema.properties));
  for (const [key, value] of Object.entries(config)) {
    const fallback = properties[key]?.default;
    if (fallback !== undefined && JSON.stringify(fallback) === JSON.stringify(value)) continue;
    out[key] = value;
  }
  return { schemaVersion: config.schemaVersion, id: config.id, ...out };
}

/** @param {StudyConfig} config */
export function encodeStudyHash(config) {
  const bytes = new TextEncoder().encode(JSON.stringify(compactStudyConfig(config)));
  let binary = '';
  for (const b of bytes) binary += String.fromCharCode(b);
  return `study=${btoa(binary).replaceAll('+', '-').replaceAll('/', '_').replace(/=+$/, '')}`;
}

/**
 * The study JSON carried in a hash like "#study=...", or null when the hash carries none.
 * @param {string|null|undefined} hash
 */
export function decodeStudyHash(hash) {
  const match = /(?:^#?|&)study=([A-Za-z0-9_-]+)/.exec(hash ?? '');
  if (!match) return null;
  try {
    const binary = atob(match[1].replaceAll('-', '+').replaceAll('_', '/'));
    return new TextDecoder('utf-8', { fatal: true }).decode(Uint8Array.from(binary, (c) => c.charCodeAt(0)));
  } catch {
    return '';  // present but broken: parseStudyJson reports it
  }
}
