#!/usr/bin/env bash
# The sweep through a real Slurm: a single-node cluster from Debian's packages on this machine
# (scripts/slurm-test-cluster.sh), the small test sweep run as a job array and by the local engine
# with identical summaries and design files byte for byte, a rerun that submits nothing, --no-wait
# with a later --collect, and a failing task reported with its Slurm log while the rest is summarised.
# Usage: slurm_sweep_test.sh TRADEOFF_BINARY SOURCE_DIR. Exit 77 (skip) where Slurm is not installed
# or the cluster cannot start, unless TRADEOFF_REQUIRE_SLURM=1 (CI), where that is a failure.
set -uo pipefail
tradeoff="$1"
source_dir="$2"
cluster_script="$source_dir/scripts/slurm-test-cluster.sh"
failures=0

skip() {
  if [ "${TRADEOFF_REQUIRE_SLURM:-0}" = 1 ]; then
    echo "FAILED: $1, and TRADEOFF_REQUIRE_SLURM=1 says this test must run"
    exit 1
  fi
  echo "SKIPPED: $1"
  exit 77
}
check() {  # check LABEL COMMAND...: counts a failure unless the command succeeds
  local label="$1"
  shift
  if "$@"; then echo "ok: $label"; else echo "FAILED: $label"; failures=$((failures + 1)); fi
}

for program in slurmctld slurmd munged sbatch squeue; do
  command -v "$program" > /dev/null || skip "Slurm is not installed here ($program not found; Debian: slurm-wlm munge)"
done
# munged's socket path must stay short (a Unix socket path has at most 108 bytes).
work="$(mktemp -d /tmp/tradeoff-slurm.XXXXXX)"
cluster="$work/c"
trap '"$cluster_script" stop "$cluster" > /dev/null 2>&1; rm -rf -- "$work"' EXIT
if ! "$cluster_script" start "$cluster"; then
  skip "the single-node Slurm cluster could not start (its logs are above)"
fi
eval "$("$cluster_script" env "$cluster")"

sed "s|^base: .*|base: $source_dir/scenarios/tiny.yaml|" "$source_dir/test/data/sweeps/tiny-sweep.yaml" > "$work/s.yaml"

"$tradeoff" sweep "$work/s.yaml" -o "$work/local" -j 2 -q > "$work/local.out" 2>&1
check "local sweep (exit $?)" grep -q "4 of 4 designs done, 0 failed" "$work/local.out"
"$tradeoff" sweep "$work/s.yaml" -o "$work/slurm" --engine slurm --poll 0.5 -q > "$work/slurm.out" 2>&1
rc=$?
cat "$work/slurm.out"
check "Slurm sweep exits 0 (exit $rc)" test "$rc" = 0
check "submitted as one job array of 4 tasks" grep -q "submitted job array [0-9]* (4 tasks" "$work/slurm.out"
check "Slurm sweep finished every design" grep -q "4 of 4 designs done, 0 failed" "$work/slurm.out"
job=$(sed -n 's/.*submitted job array \([0-9]*\).*/\1/p' "$work/slurm.out")
for i in 0 1 2 3; do
  check "task log logs/slurm-${job}_$i.log" test -s "$work/slurm/logs/slurm-${job}_$i.log"
done
for f in sweep.csv sweep.json sweep.md figures/fronts.dat; do
  check "$f identical to the local engine's" cmp "$work/local/$f" "$work/slurm/$f"
done
for d in d1 d2 d3 d4; do
  for f in mdp.json pareto.json validation.json scenario.yaml; do
    check "designs/$d/$f identical" cmp -s "$work/local/designs/$d/$f" "$work/slurm/designs/$d/$f"
  done
done

# A rerun finds every design finished and submits nothing.
"$tradeoff" sweep "$work/s.yaml" -o "$work/slurm" --engine slurm --poll 0.5 -q > "$work/again.out" 2>&1
check "rerun: nothing to run" grep -q "0 to run, 4 already finished" "$work/again.out"
check "rerun: no submission" bash -c "! grep -q 'submitted job array' '$work/again.out'"

# --force reruns every design through Slurm, with the same results.
"$tradeoff" sweep "$work/s.yaml" -o "$work/slurm" --engine slurm --poll 0.5 -q --force > "$work/force.out" 2>&1
check "--force: every design submitted again" grep -q "4 to run, 0 already finished" "$work/force.out"
check "--force: a new job array" grep -q "submitted job array [0-9]* (4 tasks" "$work/force.out"
check "--force: the same summary" cmp "$work/local/sweep.csv" "$work/slurm/sweep.csv"

# Larger sweeps go as several arrays (here at most 3 tasks each), with the same results.
"$tradeoff" sweep "$work/s.yaml" -o "$work/split" --engine slurm --poll 0.5 -q --array-size 3 > "$work/split.out" 2>&1
check "--array-size 3: two job arrays" grep -q "submitted job arrays [0-9]*,[0-9]* (4 tasks in all, at most 3 per array" "$work/split.out"
check "--array-size 3: the same summary" cmp "$work/local/sweep.csv" "$work/split/sweep.csv"
# Resuming the tail: only d4 unfinished, submitted as task 0 of a one-task array.
rm "$work/split/designs/d4/sweep-design.json"
"$tradeoff" sweep "$work/s.yaml" -o "$work/split" --engine slurm --poll 0.5 -q > "$work/tail.out" 2>&1
check "resume: one task for the one unfinished design" grep -q "1 to run, 3 already finished" "$work/tail.out"
tail_job=$(sed -n 's/.*submitted job array \([0-9]*\) (1 task,.*/\1/p' "$work/tail.out")
check "resume: design index 3 ran as task 0" grep -q "^3$" "$work/split/slurm/tasks-1.txt"
check "resume: its log is logs/slurm-${tail_job}_0.log" test -s "$work/split/logs/slurm-${tail_job}_0.log"
check "resume: the same summary" cmp "$work/local/sweep.csv" "$work/split/sweep.csv"

# A job held in the queue: --collect lists its designs as not run yet (not failed), and a second
# sweep into the same directory is refused (exit 6) instead of writing the designs twice.
"$tradeoff" sweep "$work/s.yaml" -o "$work/held" --engine slurm --no-wait -q --slurm-arg=--begin=now+600 > "$work/held.out" 2>&1
held_job=$(sed -n 's/.*submitted job array \([0-9]*\).*/\1/p' "$work/held.out")
"$tradeoff" sweep "$work/held" --collect > "$work/held-collect.out" 2>&1
rc=$?
check "--collect of a queued job: exit 1, nothing done (got $rc)" test "$rc" = 1
check "--collect of a queued job: designs not run, none failed" grep -q "0 of 4 designs done, 0 failed, 4 not run" "$work/held-collect.out"
check "--collect of a queued job: sweep.md says queued" grep -q "queued or running in Slurm job $held_job" "$work/held/sweep.md"
"$tradeoff" sweep "$work/s.yaml" -o "$work/held" --engine slurm -q > "$work/held-again.out" 2>&1
rc=$?
check "a second sweep while the job is queued: exit 6 (got $rc)" test "$rc" = 6
check "... naming the job" grep -q "Slurm job $held_job of this sweep still has tasks queued" "$work/held-again.out"
scancel "$held_job"

# --no-wait returns at once; --collect after the job has left the queue gives the same summaries.
"$tradeoff" sweep "$work/s.yaml" -o "$work/nowait" --engine slurm --no-wait -q > "$work/nowait.out" 2>&1
check "--no-wait says how to collect" grep -q "tradeoff sweep $work/nowait --collect" "$work/nowait.out"
job2=$(sed -n 's/.*submitted job array \([0-9]*\).*/\1/p' "$work/nowait.out")
for _ in $(seq 1 240); do
  [ -z "$(squeue -h -j "$job2" 2>/dev/null)" ] && break
  sleep 0.5
done
"$tradeoff" sweep "$work/nowait" --collect > "$work/collect.out" 2>&1
check "--collect after --no-wait (exit $?)" grep -q "4 of 4 designs done" "$work/collect.out"
for f in sweep.csv sweep.json sweep.md; do
  check "--collect: $f identical to the local engine's" cmp "$work/local/$f" "$work/nowait/$f"
done

# A task that fails: reported with its Slurm log, the other design summarised, exit 1.
cat > "$work/f.yaml" <<YAML
name: failing
base: $source_dir/scenarios/tiny.yaml
designs:
  - {id: ok, abstraction.particles: 300}
  - {id: huge, abstraction.particles: 4000000000}
run: {runs: 200, figures: false}
YAML
"$tradeoff" sweep "$work/f.yaml" -o "$work/failing" --engine slurm --poll 0.5 -q > "$work/failing.out" 2>&1
rc=$?
cat "$work/failing.out"
check "a failed task: exit 1 (got $rc)" test "$rc" = 1
check "the failed task is named with its Slurm log" grep -q "failed: huge: Slurm task [0-9]*_1 ended without a result.*logs/slurm-[0-9]*_1.log" "$work/failing.out"
check "its log says why" grep -q "memory cap" "$work"/failing/logs/slurm-*_1.log
check "the other design is summarised" grep -q "^ok,300,done,yes," "$work/failing/sweep.csv"
check "the failed one is listed as failed" grep -q "^huge,4000000000,failed," "$work/failing/sweep.csv"

if [ "$failures" -gt 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all Slurm sweep checks passed"
