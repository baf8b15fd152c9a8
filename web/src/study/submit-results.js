// Where a participant is sent at the end (e.g. Prolific's completion link): checked again at run time (http and
// https only) so that a crafted study cannot send participants to script. Sending the answers is
// delivery-queue.js's job; the redirect happens only after it has delivered all (finish-page.js).

/**
 * The completion URL, or null when there is none or it is not an http(s) address.
 * @param {string|null|undefined} url
 */
export function completionTarget(url) {
  if (!url) return null;
  try {
    const target = new URL(url, location.href);
    return target.protocol === 'https:' || target.protocol === 'http:' ? target.href : null;
  } catch {
    return null;
  }
}
