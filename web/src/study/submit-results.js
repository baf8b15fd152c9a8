// The end of a session: everything on disk first, then (if the owner configured one) the session's trials sent
// to their endpoint, then (if configured) the participant sent on to the completion URL. Nothing leaves the
// browser unless the study names an endpoint, and the page's CSP (connect-src 'self') lets a POST reach only
// the app's own origin: an owner with an endpoint elsewhere serves the app from that origin or widens the CSP.
import { toJsonLines } from './data-writers.js';

/**
 * @returns {Promise<{posted: boolean|null, postError: string|null}>} posted: null when no endpoint is configured
 */
export async function postSessionTrials(endpoint, rows) {
  if (!endpoint) return { posted: null, postError: null };
  try {
    const response = await fetch(endpoint, {
      method: 'POST',
      headers: { 'Content-Type': 'application/x-ndjson' },
      body: toJsonLines(rows),
      credentials: 'omit',
    });
    if (!response.ok) return { posted: false, postError: `the server answered ${response.status} ${response.statusText}` };
    return { posted: true, postError: null };
  } catch (error) {
    return { posted: false, postError: `the data could not be sent (${error.message}); it is kept in this browser` };
  }
}

/** The completion URL, checked again (http/https only) so a crafted link cannot send participants to script. */
export function completionTarget(url) {
  if (!url) return null;
  try {
    const target = new URL(url, location.href);
    return target.protocol === 'https:' || target.protocol === 'http:' ? target.href : null;
  } catch {
    return null;
  }
}
