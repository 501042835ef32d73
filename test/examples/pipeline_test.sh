#!/usr/bin/env bash
# The example pipeline (examples/pipeline/Makefile) as a user runs it: `make -j2` over two
# scenarios into a fresh folder, a second `make` with nothing to do, and an edited scenario that
# reruns its own chain only. Where PRISM is set (TRADEOFF_PRISM), its P_targ of the chosen
# schedule must equal the tool's prediction.
set -u
tradeoff=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "pipeline_test: $*" >&2; exit 1; }
mkdir "$work/scenarios"
cp "$src/scenarios/tiny.yaml" "$src/scenarios/rover.yaml" "$work/scenarios/"
mk() {
  make -C "$src/examples/pipeline" TRADEOFF="$tradeoff" SCENARIO_DIR="$work/scenarios" OUT="$work/out" \
    PARTICLES=200 RUNS=200 "$@"
}

mk -j2 > "$work/first.log" 2>&1 || { cat "$work/first.log"; fail "make -j2 failed"; }
for n in tiny rover; do
  for f in mdp.json scenario.yaml pareto.csv schedule.csv sigma_off.csv validation.json; do
    [ -s "$work/out/$n/$f" ] || { cat "$work/first.log"; fail "$n/$f was not made"; }
  done
done
if [ -n "${TRADEOFF_PRISM:-}" ]; then
  for n in tiny rover; do
    prism=$(sed -n 's/^Result: \([0-9.eE+-]*\).*/\1/p' "$work/out/$n/prism-check.txt")
    [ -n "$prism" ] || fail "$n: no PRISM result in prism-check.txt"
    python3 - "$work/out/$n/validation.json" "$prism" <<'PY' || fail "$n: PRISM's P_targ differs from the prediction"
import json, sys
v = json.load(open(sys.argv[1]))
chosen = next(s for s in v["schedules"] if s["name"] == "schedule")
predicted, prism = chosen["predicted"]["P_targ"], float(sys.argv[2])
print(f"pipeline_test: P_targ predicted {predicted}, PRISM {prism}")
sys.exit(0 if abs(predicted - prism) <= 1e-6 else 1)
PY
  done
else
  echo "pipeline_test: TRADEOFF_PRISM not set: the PRISM check of the example was not run"
fi

# Nothing to do the second time (make -q: exit 0 only when every target is up to date).
mk -q || fail "a second make had work to do"

# An edited scenario reruns its own chain, and only its own.
rover_before=$(stat -c %Y.%N "$work/out/rover/validation.json" "$work/out/rover/mdp.json")
sleep 1.1  # file times of one second's resolution must tell the edit from the first build
sed -i 's/sigma_w: 0.01/sigma_w: 0.012/' "$work/scenarios/tiny.yaml"
mk -j2 > "$work/second.log" 2>&1 || { cat "$work/second.log"; fail "make after the edit failed"; }
grep -q "abstract $work/scenarios/tiny.yaml" "$work/second.log" || { cat "$work/second.log"; fail "tiny was not abstracted again"; }
grep -q "rover" "$work/second.log" && { cat "$work/second.log"; fail "rover's chain ran again"; }
[ "$(stat -c %Y.%N "$work/out/rover/validation.json" "$work/out/rover/mdp.json")" = "$rover_before" ] ||
  fail "rover's files changed"
[ "$work/out/tiny/validation.json" -nt "$work/out/tiny/mdp.json" ] || fail "tiny's validation is older than its new MDP"
cmp -s "$work/scenarios/tiny.yaml" "$work/out/tiny/scenario.yaml" || fail "OUT/scenario.yaml is not the edited scenario"
mk -q || fail "make after the edit left work to do"
echo "pipeline_test: make -j2 over tiny and rover, a second make with nothing to do, an edited tiny rerun alone"
