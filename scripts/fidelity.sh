#!/usr/bin/env bash
# Predicted versus simulated at every Pareto vertex of a finished `tradeoff run` directory OUT:
# writes OUT/fidelity/ (one schedule per vertex in vertices/, validation.json/csv) and prints a summary.
#
# usage: scripts/fidelity.sh OUT [RUNS] [TRADEOFF]
# OUT/validation.json of `run` is left alone: the vertices are validated in OUT/fidelity/, which
# holds copies of OUT/mdp.json and OUT/scenario.yaml so that `simulate` writes its files there.
# Where OUT/mdp-held-out.json exists (`tradeoff run --held-out`), every vertex is also evaluated
# on that independently seeded MDP and the summary gives both figures.
set -euo pipefail
out=${1:?usage: scripts/fidelity.sh OUT [RUNS] [TRADEOFF]}
runs=${2:-10000}
tool=${3:-$(dirname "$0")/../build/tradeoff}
for f in mdp.json scenario.yaml pareto.csv; do
  [ -f "$out/$f" ] || { echo "fidelity: $out/$f not found (run \`tradeoff run\` first)" >&2; exit 2; }
done
dir=$out/fidelity
rm -rf "$dir.tmp"
mkdir -p "$dir.tmp/vertices"
cp "$out/mdp.json" "$out/scenario.yaml" "$dir.tmp/"
held=()
if [ -f "$out/mdp-held-out.json" ]; then
  cp "$out/mdp-held-out.json" "$dir.tmp/"
  held=(--held-out)
fi
vertices=$(($(wc -l < "$out/pareto.csv") - 1))
args=()
for k in $(seq 1 "$vertices"); do
  "$tool" schedule "$out" --vertex "$k" -o "$dir.tmp/vertices/vertex-$k.csv" > /dev/null
  args+=(--schedule "$dir.tmp/vertices/vertex-$k.csv")
done
"$tool" simulate "$dir.tmp" "${args[@]}" "${held[@]}" --runs "$runs" -q > "$dir.tmp/simulate.txt"
rm -rf "$dir"
mv "$dir.tmp" "$dir"
# Worst differences: probabilities in percentage points, expectations relative to the prediction.
awk -F, -v name="$(basename "$out")" -v n="$vertices" '
  NR > 1 {
    d = $5 - $4; inside += ($9 == "yes"); consistent += ($11 == "yes"); total++
    if ($12 != "") { held++; held_ok += ($14 == "yes") }
    # The shortfall of P_targ: how far the closed loop falls below the prediction, on average.
    if ($2 == "P_targ") { nt++; short += $4 - $5; if ($12 != "") short_held += $12 - $5 }
    if ($2 ~ /^P_/) { pp = 100 * (d < 0 ? -d : d); if (pp > maxp) { maxp = pp; wp = $1 " " $2 } }
    else if ($4 != 0) { r = 100 * d / $4; r = r < 0 ? -r : r; if (r > maxe) { maxe = r; we = $1 " " $2 } }
  }
  END {
    printf "%s: %d vertices, %d runs each; %d of %d predictions consistent (both errors); %d inside the simulation-only 95%% interval\n", name, n, $3, consistent, total, inside
    printf "  worst probability difference %.2f pp (%s); worst expectation difference %.2f%% (%s)\n", maxp, wp, maxe, we
    printf "  mean P_targ shortfall (predicted - simulated) %+.3f pp\n", 100 * short / nt
    if (held > 0) printf "  held-out MDP: %d of %d consistent; mean P_targ shortfall %+.3f pp\n", held_ok, held, 100 * short_held / nt
  }' "$dir/validation.csv" | tee "$dir/summary.txt"
