#!/usr/bin/env bash
# Opens models in the real PRISM GUI the way a user cross-checking an export does: a fresh export
# of scenarios/tiny.yaml (model.prism + model.props in PRISM, model-games.prism + model-games.props
# in PRISM-games) and a shipped paper model (prism-models/hardware-ipc2), each must parse with every
# property valid and build in the GUI to as many states as PRISM's command line builds; then two
# broken copies (a stray line in the model, a property naming a label the
# model lacks) must be refused, so the check is seen to fail where it should.
# Usage: prism_gui_test.sh TRADEOFF_BINARY SOURCE_DIR. Exit 77 (skip) where the GUI or a display
# server is not available, unless TRADEOFF_REQUIRE_GUI=1 (CI), where that is a failure.
set -uo pipefail
tradeoff="$1"
source_dir="$2"
check="$source_dir/scripts/prism-gui-check.sh"
work="$(mktemp -d "${TMPDIR:-/tmp}/tradeoff-gui-test.XXXXXX")"
trap 'rm -rf -- "$work"' EXIT
failures=0

# expect RC LABEL ARGS...: runs the check and compares its exit code.
expect() {
  local want="$1" label="$2"
  shift 2
  "$check" "$@" > "$work/check.log" 2>&1
  local rc=$?
  sed 's/^/    /' "$work/check.log"
  if [ "$rc" -eq 77 ]; then
    if [ "${TRADEOFF_REQUIRE_GUI:-0}" = 1 ]; then
      echo "FAILED: $label: the GUI check could not run, and TRADEOFF_REQUIRE_GUI=1 says it must"
      exit 1
    fi
    echo "SKIPPED: $label: the PRISM GUI check cannot run here (see above)"
    exit 77
  fi
  if [ "$rc" -eq "$want" ]; then
    echo "ok: $label (exit $rc)"
  else
    echo "FAILED: $label: exit $rc, expected $want"
    failures=$((failures + 1))
  fi
}

# The reachable states PRISM's command line builds (its "States:" line), for the GUI to agree with.
cli_states() {
  local launcher="$1" model="$2"
  [ -n "$launcher" ] || return 0
  (cd "$(dirname -- "$model")" && "$launcher" "$(basename -- "$model")" 2> /dev/null) |
    awk '/^States:/ { print $2; exit }'
}
# states ARGS: "--states N" when PRISM's command line gave a count, else nothing.
states() { local n; n="$(cli_states "$@")"; [ -n "$n" ] && echo "--states $n"; }

"$tradeoff" export "$source_dir/scenarios/tiny.yaml" -o "$work/tiny" --particles 500 -q > /dev/null ||
  { echo "FAILED: tradeoff export of scenarios/tiny.yaml"; exit 1; }
paper="$source_dir/prism-models/hardware-ipc2"
# shellcheck disable=SC2046  # states prints two words or none
expect 0 "fresh export of tiny: model.prism in PRISM, built" \
  $(states "${TRADEOFF_PRISM:-}" "$work/tiny/model.prism") "$work/tiny/model.prism" "$work/tiny/model.props"
# shellcheck disable=SC2046
expect 0 "fresh export of tiny: model-games.prism in PRISM-games, built" --type SMG \
  $(states "${TRADEOFF_PRISM_GAMES:-}" "$work/tiny/model-games.prism") \
  "$work/tiny/model-games.prism" "$work/tiny/model-games.props"
# shellcheck disable=SC2046
expect 0 "shipped paper model prism-models/hardware-ipc2, built" \
  $(states "${TRADEOFF_PRISM:-}" "$paper/model.prism") "$paper/model.prism" "$paper/model.props"

mkdir -p "$work/broken-model" "$work/broken-props"
sed '/^module mission/i module evil' "$work/tiny/model.prism" > "$work/broken-model/model.prism"
cp "$work/tiny/model.props" "$work/broken-model/"
cp "$work/tiny/model.prism" "$work/broken-props/"
{ cat "$work/tiny/model.props"; echo 'Pmax=? [ F "no_such_label" ]'; } > "$work/broken-props/model.props"
expect 1 "negative control: a model with a stray 'module evil' line is refused" \
  "$work/broken-model/model.prism" "$work/broken-model/model.props"
expect 1 "negative control: a property naming an unknown label is marked invalid" \
  "$work/broken-props/model.prism" "$work/broken-props/model.props"

[ "$failures" -eq 0 ] || { echo "$failures GUI check(s) failed"; exit 1; }
echo "every GUI check passed"
