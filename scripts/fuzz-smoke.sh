#!/usr/bin/env bash
# The libFuzzer smoke (docs/hardening.md): builds the `fuzz` preset's targets and runs
# each one on its seed corpus (fuzz/corpus/NAME/) for a few seconds. Exits non-zero if any target
# crashes, trips a sanitizer, leaks, exceeds the memory limit or spends over 10 s on one input;
# the offending input is kept in build-fuzz/artifacts/.
#
#   scripts/fuzz-smoke.sh [NAME ...]     all targets, or the named ones (fuzz_NAME)
#   FUZZ_SECONDS=5                       seconds per target (default 5)
#   FUZZ_RUNS=1000000                    run this many inputs per target instead (the long runs)
#   FUZZ_MAX_LEN=4096                    largest input tried, in bytes (default 4096)
#   FUZZ_TIMEOUT=10                      seconds one input may take before it counts as a hang
#   FUZZ_SEED=1                          libFuzzer's seed (default 1, so a CI smoke tries the same
#                                        inputs every time; 0 picks a random one)
#   FUZZ_BUILD=0                         skip the build (several runs sharing one build)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build-fuzz/bin
if [ "${FUZZ_BUILD:-1}" != "0" ]; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz --target fuzz_all
fi
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for exe in "$bin"/fuzz_*; do names+=("${exe##*/fuzz_}"); done
fi
if [ -n "${FUZZ_RUNS:-}" ]; then limit=(-runs="$FUZZ_RUNS"); else limit=(-max_total_time="${FUZZ_SECONDS:-5}"); fi
artifacts=build-fuzz/artifacts
mkdir -p "$artifacts"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failed=()
for name in "${names[@]}"; do
  # New inputs go to a scratch corpus; the checked-in seeds are only read.
  mkdir -p "$scratch/$name"
  log="$scratch/$name.log"
  if "$bin/fuzz_$name" "${limit[@]}" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -max_len="${FUZZ_MAX_LEN:-4096}" -print_final_stats=1 -seed="${FUZZ_SEED:-1}" \
      -artifact_prefix="$artifacts/$name-" "$scratch/$name" "fuzz/corpus/$name" >"$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "fuzz_$name: ok, $runs executions"
  else
    echo "fuzz_$name: FAILED" >&2
    grep -v -E '^#[0-9]+ ' "$log" | tail -40 >&2
    failed+=("$name")
  fi
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz-smoke: failing targets: ${failed[*]} (inputs in $artifacts/)" >&2
  exit 1
fi
