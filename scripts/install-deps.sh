#!/usr/bin/env bash
# Installs exactly the Debian 12 packages cglab needs to build, test and run. Idempotent and quiet:
# does nothing (and needs no root) when everything is already installed.
set -euo pipefail

packages=(
  cmake ninja-build g++ clang-14 clang-tidy-14 clang-format-14 libclang-rt-14-dev pkg-config
  libglfw3-dev libimgui-dev libstb-dev libmd4c-dev fonts-dejavu-core
  libgl-dev libegl-dev libgl1-mesa-dri libegl-mesa0 libglx-mesa0
  libgtest-dev libgmock-dev libbenchmark-dev libglm-dev libeigen3-dev libembree-dev libglu1-mesa-dev
  xvfb xauth xdotool ccache ffmpeg
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get -o DPkg::Lock::Timeout=600 update -qq
$sudo apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
