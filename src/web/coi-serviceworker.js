// cglab's service worker (README "In the browser"): re-serves the page's own files
// with the two headers that make it cross-origin isolated (Cross-Origin-Opener-Policy: same-origin,
// Cross-Origin-Embedder-Policy: require-corp). A browser gives WebAssembly threads
// (SharedArrayBuffer) only to such a page, and a plain static server (GitHub Pages, a university
// web folder, python3 -m http.server) cannot send them. index.html registers it and reloads once;
// where a browser has no service workers (plain http to another host, a private window in some
// browsers) the page runs the single-threaded build instead.
'use strict';
self.addEventListener('install', () => self.skipWaiting());
self.addEventListener('activate', (event) => event.waitUntil(self.clients.claim()));
self.addEventListener('fetch', (event) => {
  const request = event.request;
  // A request the network may not answer from here (a devtools "only-if-cached" one) stays as it is.
  if (request.cache === 'only-if-cached' && request.mode !== 'same-origin') return;
  event.respondWith(fetch(request).then((response) => {
    if (response.status === 0) return response;  // opaque: its headers cannot be read or changed
    const headers = new Headers(response.headers);
    headers.set('Cross-Origin-Opener-Policy', 'same-origin');
    headers.set('Cross-Origin-Embedder-Policy', 'require-corp');
    return new Response(response.body, { status: response.status, statusText: response.statusText, headers });
  }));
});
