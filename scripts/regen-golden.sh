#!/usr/bin/env bash
# Regenerates the exporters' golden files (test/exporters/golden/) from the current code and
# shows what changed. Review the diff like code before committing it: a golden file changes only
# when the exported text is meant to change.
# Usage: scripts/regen-golden.sh [BUILD_DIR]      (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
[ -f "$build/build.ninja" ] || [ -f "$build/Makefile" ] || cmake -S . -B "$build" -G Ninja >/dev/null
tests=(prism_model_writer_test prism_props_writer_test explicit_writer_test dot_writer_test tiny_scenario_test)
cmake --build "$build" --target "${tests[@]}"
for t in "${tests[@]}"; do
  exe=$(find "$build" -name "$t" -type f -perm -u+x | head -n 1)
  [ -n "$exe" ] || { echo "regen-golden: $t not found in $build" >&2; exit 1; }
  TRADEOFF_REGEN_GOLDEN=1 "$exe" >/dev/null
done
# The other exporter tests compare against the same files; they must pass unchanged.
git status --short -- test/exporters/golden
git --no-pager diff --stat -- test/exporters/golden
