#!/usr/bin/env bash
# Builds cglab for the browser into build-web/ (README "In the browser"): index.html, the
# threaded cglab.js + cglab.wasm (+ worker, preloaded data), the single-threaded cglab-single.*
# (compiled apart in build-web/single: another exception handling, cmake/web.cmake) and the service worker
# coi-serviceworker.js, so the folder works from any static server. Installs what it needs from
# Debian 12 (like install-deps.sh): emscripten 3.1.6 and, for tests/web, chromium; Dear ImGui's and
# md4c's sources come from Debian's source packages, the versions of libimgui-dev and libmd4c-dev,
# fetched with a private deb-src list (the system's apt sources are not touched). Nothing is
# downloaded from anywhere else.
#   CGLAB_WEB_JOBS=N  parallel compile jobs (default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

need=(emscripten chromium cmake ninja-build libstb-dev libimgui-dev libmd4c-dev fonts-dejavu-core xz-utils)
missing=()
for p in "${need[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  echo "web: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get -o DPkg::Lock::Timeout=600 update -qq
  $sudo apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Dear ImGui sources: Debian's source package of the installed libimgui-dev (1.86+ds-1 on Debian 12).
imgui_version=$(dpkg-query -W -f='${source:Version}' libimgui-dev)
upstream=${imgui_version%%+*}
upstream=${upstream%%-*}
deps=$root/build-web/_deps
imgui_dir=$deps/imgui-$upstream
md4c_version=$(dpkg-query -W -f='${source:Version}' libmd4c-dev)
md4c_upstream=${md4c_version%%-*}
md4c_dir=$deps/md4c-$md4c_upstream
# fetch_source PACKAGE VERSION DIR: the upstream sources of Debian's source package, unpacked.
fetch_source() {
  mkdir -p "$deps/apt/lists/partial" "$deps/apt/cache/archives/partial" "$deps/download"
  cat > "$deps/apt/sources.list" <<SOURCES
deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm main
SOURCES
  apt_private=(-o Dir::Etc::SourceList="$deps/apt/sources.list" -o Dir::Etc::SourceParts=/dev/null
               -o Dir::State::Lists="$deps/apt/lists" -o Dir::Cache="$deps/apt/cache" -o Debug::NoLocking=1
               -o APT::Sandbox::User=root)
  echo "web: fetching $1 $2 sources (Debian source package $1)" >&2
  [ -f "$deps/apt/updated" ] || { apt-get "${apt_private[@]}" update -qq && touch "$deps/apt/updated"; }
  # Only the upstream tarball is used: a missing Debian diff (a mirror without it) is no failure.
  (cd "$deps/download" && apt-get "${apt_private[@]}" source --download-only -qq "$1=$2" >/dev/null 2>&1) || true
  orig=$(ls "$deps/download"/"$1"_*.orig.tar.* 2>/dev/null | head -1)
  [ -n "$orig" ] || { echo "web: could not fetch the sources of $1 $2 from deb.debian.org" >&2; exit 1; }
  mkdir -p "$3"
  tar -xf "$orig" -C "$3" --strip-components=1
}
# Dear ImGui and md4c (the about pages' Markdown parser) are compiled for the page from the sources
# of the Debian packages the desktop build links.
[ -f "$imgui_dir/imgui.cpp" ] || fetch_source imgui "$imgui_version" "$imgui_dir"
[ -f "$md4c_dir/src/md4c.c" ] || fetch_source md4c "$md4c_version" "$md4c_dir"

export NODE_PATH=/usr/share/nodejs
emcmake cmake --preset web -B build-web -DCGLAB_IMGUI_SOURCE_DIR="$imgui_dir" -DCGLAB_MD4C_SOURCE_DIR="$md4c_dir" -DCGLAB_WEB_THREADS=ON >/dev/null
# The single-threaded page in a second tree: Emscripten 3.1.6 needs other exception handling with
# threads than without (cmake/web.cmake), so its objects cannot be the threaded ones.
emcmake cmake --preset web -B build-web/single -DCGLAB_IMGUI_SOURCE_DIR="$imgui_dir" -DCGLAB_MD4C_SOURCE_DIR="$md4c_dir" -DCGLAB_WEB_THREADS=OFF >/dev/null
start=$(date +%s)
cmake --build build-web --target cglab -j "${CGLAB_WEB_JOBS:-2}"
cmake --build build-web/single --target cglab -j "${CGLAB_WEB_JOBS:-2}"
for part in js wasm data; do
  cp build-web/single/cglab-single.$part build-web/cglab-single.$part.tmp
  mv -f build-web/cglab-single.$part.tmp build-web/cglab-single.$part
done
echo "web: build-web/index.html ready in $(( $(date +%s) - start )) s; serve it with: python3 scripts/serve-web.py" \
  "(or copy build-web/ to any static server)" >&2
