// The study's service worker (study-sw.js, emitted by the build with the list of files to cache) keeps the
// study working offline in a kiosk once it has loaded. The dev server has no such file, so only built pages
// register it.
/// <reference types="vite/client" />
// (for import.meta.env, which vite replaces at build time: it must stay written out in full)
export function registerStudyServiceWorker() {
  if (!('serviceWorker' in navigator) || !import.meta.env.PROD) return Promise.resolve(null);
  return navigator.serviceWorker.register('./study-sw.js', { scope: './' }).catch((error) => {
    console.warn(`offline support is not available: ${error.message}`);
    return null;
  });
}
