#!/usr/bin/env bash
# scripts/fidelity.sh (what `make fidelity` runs) on a small `tradeoff run`: every Pareto vertex
# validated into OUT/fidelity/, a summary, and run's own validation left byte for byte.
set -u
tradeoff=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "fidelity_script_test: $*" >&2; exit 1; }
"$tradeoff" run "$src/scenarios/tiny.yaml" -o "$work/out" -N 300 -R 50 --no-figures -q > /dev/null ||
  fail "tradeoff run failed"
cp "$work/out/validation.json" "$work/before.json"
bash "$src/scripts/fidelity.sh" "$work/out" 50 "$tradeoff" > "$work/summary.log" 2>&1 ||
  { cat "$work/summary.log"; fail "scripts/fidelity.sh failed"; }
vertices=$(($(wc -l < "$work/out/pareto.csv") - 1))
[ -s "$work/out/fidelity/summary.txt" ] || fail "no OUT/fidelity/summary.txt"
[ "$(ls "$work/out/fidelity/vertices/"*.csv | wc -l)" -eq "$vertices" ] || fail "not one schedule per vertex ($vertices)"
grep -q "\"name\": \"vertex-$vertices\"" "$work/out/fidelity/validation.json" || fail "vertex $vertices not validated"
cmp -s "$work/before.json" "$work/out/validation.json" || fail "run's validation.json changed"
echo "fidelity_script_test: $vertices vertices validated into OUT/fidelity/; run's validation.json unchanged"
