#!/usr/bin/env bash
# House style checks a compiler does not make: every C++ file is formatted as
# .clang-format says (clang-format-14 --dry-run), and every GoogleTest name is SuiteName.TestName
# with no underscores — clang-tidy's google-readability-avoid-underscore-in-googletest-name
# (.clang-tidy) over every test source, two at a time. Needs a configured build/ (its
# compile_commands.json). Prints each finding as FILE:LINE and exits 1 if there is any.
# `clang-format-14 -i $(git ls-files '*.cpp' '*.h')` formats the tree.
#
#   bash scripts/check-style.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
[ -f "$build/compile_commands.json" ] || { echo "check-style: no $build/compile_commands.json (configure first)" >&2; exit 2; }
tidy="$(command -v clang-tidy-14 || command -v clang-tidy || true)"
[ -n "$tidy" ] || { echo "check-style: clang-tidy not installed (scripts/install-deps.sh installs clang-tidy-14)" >&2; exit 2; }
format="$(command -v clang-format-14 || command -v clang-format || true)"
[ -n "$format" ] || { echo "check-style: clang-format not installed (scripts/install-deps.sh installs clang-format-14)" >&2; exit 2; }
if ! git ls-files '*.cpp' '*.h' | xargs "$format" --dry-run --Werror 2> >(grep -E "^[^ ].*: (warning|error):" | sort -u >&2); then
  echo "check-style: files above are not formatted as .clang-format says (run: $format -i FILE)"
  exit 1
fi
echo "check-style: every C++ file is formatted"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
# gcc's flags in the compile database that clang does not know are not findings.
git ls-files 'tests/*.cpp' | xargs -P2 -n4 "$tidy" -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option > "$log" 2>&1 || true
if grep -E "(warning|error):" "$log" | grep -v "warnings generated" > /dev/null; then
  grep -E "(warning|error):" "$log" | sort -u
  echo "check-style: test names break the house style (SuiteName.TestName, CamelCase, no underscores)"
  exit 1
fi
echo "check-style: every test name follows the house style"
