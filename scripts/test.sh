#!/usr/bin/env bash
# README command (b): build everything and run the whole test suite with CTest — the release
# build, then (unless CGLAB_SKIP_ASAN=1) the same suite under ASan + UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
export EGL_PLATFORM=surfaceless
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release
bash scripts/check-style.sh build
# The ray tracer as a CPU without AVX2 gets it (-DCGLAB_AVX2=OFF: the portable box and leaf tests),
# compiled only: the sections it keeps are otherwise never compiled here.
cmake --preset release -B build-portable -DCGLAB_AVX2=OFF >/dev/null
cmake --build build-portable --target cglab_raytrace
if [ "${CGLAB_SKIP_ASAN:-0}" != "1" ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan
  # Mesa unloads its DRI driver when GLFW/GLX terminate; blocks that only the driver's globals
  # still pointed to then look leaked (112 bytes, "<unknown module>" frames) although nothing was
  # lost. With the driver kept loaded LeakSanitizer sees those references, and nothing of ours
  # needs suppressing (docs/hardening.md).
  mesa_driver=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
  [ -f "$mesa_driver" ] || mesa_driver=""
  LD_PRELOAD="$mesa_driver" ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0" \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --preset asan
fi
if [ "${CGLAB_SKIP_FUZZ:-0}" != "1" ]; then
  bash scripts/fuzz-smoke.sh  # every libFuzzer target a few seconds on its seeds (docs/hardening.md)
fi
