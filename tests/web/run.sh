#!/usr/bin/env bash
# The browser build's tests, as deployed (README "In the browser"): installs puppeteer-core from the
# npm registry at the version package-lock.json pins (nothing else is fetched: it drives Debian's
# /usr/bin/chromium), then runs web_test.mjs against build-web/ (bash scripts/web.sh) and the
# native build/bin/cglab: the whole page suite served by scripts/serve-web.py (COOP/COEP, threads),
# by a plain `python3 -m http.server` (no special headers: threads through the page's service
# worker) and by that server with service workers bypassed (the single-threaded fallback).
# Each mode also runs the page's own features (the legacy-GL self-test, splats behind an obstacle,
# downloads, the file picker) and, threads-headers and single, `?bench=` beside the native
# `cglab bench` (page/native per row, bench-MODE.json). Prints a summary per mode and
# "N passed, N failed"; exits 1 on any failure.
#   CGLAB_WEB_MODES=threads-headers,threads-service-worker,single   the modes to run (default all)
#   CGLAB_WEB_ONLY=features,bench,suite   the parts to run (default all); CGLAB_WEB_BENCH=0 skips
#   the benchmarks, CGLAB_WEB_BENCH_MODES=single runs them in that mode only
set -euo pipefail
cd "$(dirname "$0")/../.."
[ -f build-web/index.html ] || { echo "web tests: build-web/index.html is missing (bash scripts/web.sh)" >&2; exit 1; }
[ -x "${CGLAB_BINARY:-build/bin/cglab}" ] || { echo "web tests: ${CGLAB_BINARY:-build/bin/cglab} is missing (cmake --build --preset release)" >&2; exit 1; }
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
for tool in node npm chromium; do
  if ! command -v "$tool" >/dev/null; then
    package=$tool
    [ "$tool" = node ] && package=nodejs
    echo "web tests: installing $package" >&2
    DEBIAN_FRONTEND=noninteractive $sudo apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "$package" >/dev/null
  fi
done
if [ ! -d tests/web/node_modules/puppeteer-core ]; then
  (cd tests/web && npm ci --no-audit --no-fund --ignore-scripts >/dev/null)
fi
export EGL_PLATFORM=surfaceless
exec node tests/web/web_test.mjs
