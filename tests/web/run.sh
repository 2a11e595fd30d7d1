#!/usr/bin/env bash
# The browser build's tests: installs puppeteer-core from the npm registry at the
# version package-lock.json pins (nothing else is fetched: it drives Debian's /usr/bin/chromium),
# then runs web_test.mjs against build-web/ (bash scripts/web.sh) and the native build/bin/cglab.
# Prints "N passed, N failed"; exits 1 on any failure.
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
