// The study's service worker: caches the built app (the file list is written in at build time, see
// vite.config.js) so that a kiosk keeps running without a network. Pages are fetched network-first (a new
// build is picked up when online); hashed files are immutable and served from the cache first.
const BUILD = self.__STUDY_BUILD__;
const PRECACHE = self.__STUDY_PRECACHE__;
// The studio's page (for exhibit mode), cached when there is one: an exported study folder has none.
const OPTIONAL = self.__STUDY_OPTIONAL__;
const CACHE = `keypose-study-${BUILD}`;

self.addEventListener('install', (event) => {
  event.waitUntil(caches.open(CACHE)
    .then((cache) => cache.addAll(PRECACHE).then(() => Promise.all(OPTIONAL.map((file) => cache.add(file).catch(() => {})))))
    .then(() => self.skipWaiting()));
});

self.addEventListener('activate', (event) => {
  event.waitUntil(caches.keys()
    .then((keys) => Promise.all(keys.filter((k) => k.startsWith('keypose-study-') && k !== CACHE).map((k) => caches.delete(k))))
    .then(() => self.clients.claim()));
});

// A folder's address ("/", "/exhibit/") is its index.html.
const pageOf = (url) => (url.pathname.endsWith('/') ? new URL('index.html', url).href : url.href);

self.addEventListener('fetch', (event) => {
  const request = event.request;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  if (request.mode === 'navigate') {
    event.respondWith(fetch(request)
      .then((response) => {
        const copy = response.clone();
        caches.open(CACHE).then((cache) => cache.put(request, copy));
        return response;
      })
      .catch(async () => (await caches.match(request, { ignoreSearch: true, ignoreVary: true }))
        ?? caches.match(pageOf(new URL(request.url)), { ignoreSearch: true, ignoreVary: true })));
    return;
  }
  event.respondWith(caches.match(request, { ignoreVary: true }).then((hit) => hit ?? fetch(request).then((response) => {
    if (response.ok) {
      const copy = response.clone();
      caches.open(CACHE).then((cache) => cache.put(request, copy));
    }
    return response;
  })));
});
