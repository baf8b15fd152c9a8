// The study page's Content-Security-Policy: the app's own (nothing from another origin, no inline script or
// style, no eval; 'wasm-unsafe-eval' is what compiling WebAssembly needs) plus, for a study whose answers go
// to another origin, that one origin in connect-src and nothing else. vite.config.js serves the base policy;
// an exported study folder carries its study's policy in a <meta http-equiv> of its study.html.
import { t } from '../i18n/i18n.js';


/** @type {Readonly<Record<string, string[]>>} */
const BASE = Object.freeze({
  'default-src': ["'self'"],
  'script-src': ["'self'", "'wasm-unsafe-eval'"],
  'worker-src': ["'self'"],
  'style-src': ["'self'"],
  'img-src': ["'self'", 'data:', 'blob:'],
  'media-src': ["'self'", 'blob:'],
  'connect-src': ["'self'"],
  'object-src': ["'none'"],
  'base-uri': ["'none'"],
  'form-action': ["'none'"],
});

/** The origin DataPipe's plugin (@jspsych-contrib/plugin-pipe) posts to; it is written into the plugin. */
export const DATAPIPE_ORIGIN = 'https://pipe.jspsych.org';

/** @param {string[]} connectOrigins origins (scheme://host[:port]) the page may send to besides its own */
export function contentSecurityPolicy(connectOrigins = []) {
  const directives = Object.entries(BASE).map(([name, sources]) => /** @type {[string, string[]]} */ ([name, name === 'connect-src' ? [...sources, ...connectOrigins] : sources]));
  return directives.map(([name, sources]) => `${name} ${sources.join(' ')}`).join('; ');
}

/**
 * The one origin a study's collection target needs in connect-src, or null (browser only, or JATOS: jatos.js
 * and its endpoints are on the JATOS server that serves the study itself).
 * @param {{target: string, endpoint?: string}} collection from study-config.js collectionOf()
 */
export function targetOrigin(collection) {
  // a "post" target's endpoint is checked by parseStudyConfig (an http URL); a missing one throws as before
  if (collection.target === 'post') return new URL(/** @type {string} */ (collection.endpoint)).origin;
  if (collection.target === 'datapipe') return DATAPIPE_ORIGIN;
  return null;
}

/**
 * Why a page under `policyOrigins` (its own origin and the origins its connect-src adds) cannot reach the
 * target, or null when it can.
 * @param {{target: string, endpoint?: string}} collection
 * @param {string} pageOrigin
 * @param {string[]} [policyOrigins]
 */
export function targetBlockedBy(collection, pageOrigin, policyOrigins = []) {
  const origin = targetOrigin(collection);
  if (!origin || origin === pageOrigin || policyOrigins.includes(origin)) return null;
  return t('study:designer.blockedByPolicy', { origin });
}

/**
 * The exported study.html: the study's policy as the first thing in <head>, before any script can run.
 * @param {string} html
 * @param {string} policy
 */
export function withPolicyMeta(html, policy) {
  const meta = `<meta http-equiv="Content-Security-Policy" content="${policy.replaceAll('"', '&quot;')}">`;
  if (!/<head>/i.test(html)) throw new Error('study.html has no <head> to put the Content-Security-Policy in');
  return html.replace(/<head>/i, (head) => `${head}\n  ${meta}`);
}
