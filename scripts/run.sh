#!/usr/bin/env bash
# README command (a): build cglab and open the launcher. Without a display, cglab says so and
# renders a gallery of every lab into gallery/ instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
exec build/bin/cglab "$@"
