// Service worker template: scripts/serviceWorkerPlugin.ts fills in the precache list and cache name and emits it as dist/sw.js.
/* global PRECACHE_URLS, CACHE_NAME */
// The two placeholders below are replaced with literals at build time; the plugin fails the build if either is missing.
const PRECACHE = PRECACHE_URLS;
const CACHE = CACHE_NAME;
const CACHE_PREFIX = 'm-parola-';

const sw = self;

// URLs in the list are relative to this file, which sits next to index.html, so the app works from any sub-path.
const PRECACHED = new Set(PRECACHE.map((url) => new URL(url, sw.location.href).href));
const INDEX_URL = new URL('index.html', sw.location.href).href;
// Hosts may answer with `Vary: Origin` (vite preview does); a module script's request carries an Origin header that the
// precache request did not, so matching must ignore Vary. Same-origin files do not differ by Origin.
const MATCH = { ignoreVary: true };

sw.addEventListener('install', (event) => {
  // cache: 'reload' skips the HTTP cache, so a new version never precaches a stale file.
  // No skipWaiting: an open tab of the old version keeps its own cache until it closes, so its lazy chunks stay loadable.
  event.waitUntil(
    caches.open(CACHE).then((cache) => cache.addAll(PRECACHE.map((url) => new Request(url, { cache: 'reload' })))),
  );
});

sw.addEventListener('activate', (event) => {
  // Old versions' caches go; claim() lets the very first visit's page work offline without a reload.
  event.waitUntil(
    caches
      .keys()
      .then((keys) => Promise.all(keys.filter((key) => key.startsWith(CACHE_PREFIX) && key !== CACHE).map((key) => caches.delete(key))))
      .then(() => sw.clients.claim()),
  );
});

sw.addEventListener('fetch', (event) => {
  const request = event.request;
  if (request.method !== 'GET') return;
  const url = new URL(request.url);
  // Other origins are never touched (the lab makes no such requests, and an embedding page's must pass untouched).
  if (url.origin !== sw.location.origin) return;
  if (request.mode === 'navigate') {
    // Network first: online, every load gets the newest index.html (and with it the newest hashed assets) and the
    // browser notices a new sw.js; offline, the precached index.html answers for any query string (?robot=…).
    // The fresh page is not written to the cache: it may reference assets of a newer build that this cache lacks.
    event.respondWith(
      fetch(request).catch(() =>
        caches.open(CACHE).then((cache) => cache.match(INDEX_URL, MATCH)).then((cached) => cached ?? Response.error()),
      ),
    );
    return;
  }
  // Anything else of this origin (not part of the build) goes to the network as if there were no service worker.
  if (!PRECACHED.has(url.href)) return;
  // Cache first for precached files: their names carry content hashes, or the cache name changes with their content.
  // The network fallback only matters if the browser evicted an entry.
  event.respondWith(
    caches.open(CACHE).then((cache) => cache.match(request, MATCH)).then((cached) => cached ?? fetch(request)),
  );
});
