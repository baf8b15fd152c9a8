// The study's service worker (study-sw.js, emitted by the build with the list of files to cache) keeps the
// study working offline in a kiosk once it has loaded. The dev server has no such file, so only built pages
// register it.
export function registerStudyServiceWorker() {
  if (!('serviceWorker' in navigator) || !/** @type {ImportMeta & {env: {PROD: boolean}}} */ (import.meta).env.PROD)  // vite sets import.meta.env return Promise.resolve(null);
  return navigator.serviceWorker.register('./study-sw.js', { scope: './' }).catch((error) => {
    console.warn(`offline support is not available: ${error.message}`);
    return null;
  });
}
