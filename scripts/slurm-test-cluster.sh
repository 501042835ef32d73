#!/usr/bin/env bash
# Starts and stops a throwaway single-node Slurm cluster (Debian's slurm-wlm 22.05 and munge) for
# the tests and CI: a private munged, slurmctld and slurmd on 127.0.0.1, everything under DIR.
#
# Usage: scripts/slurm-test-cluster.sh start|stop|env DIR
#   start  writes DIR/slurm.conf, starts the daemons, waits until the node is idle (exit 0), else
#          prints the logs' tails and exits 1
#   env    prints the `export` lines a caller evals so sbatch/squeue/scontrol use this cluster
#   stop   cancels the jobs, stops the daemons and waits for them; harmless if nothing runs
# SLURM_TEST_PORT (default 16817): slurmctld's port, slurmd gets the next one; unset, start picks
# the first free pair from 16817, 16827, ... SLURM_TEST_LIFETIME_S (default 3600): the daemons
# exit by themselves after this long, so a crashed test never leaves them running.
# No accounting: sacct does not work; scontrol show job keeps finished jobs for an hour.
# The packages' own services do not interfere: Debian's slurmctld/slurmd units need
# /etc/slurm/slurm.conf (none), a system munged has its own key and socket, and the ports
# here are not Slurm's default 6817/6818.
set -euo pipefail

usage() { echo "usage: $0 start|stop|env DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
cmd=$1
dir=$(realpath -m "$2")
conf=$dir/slurm.conf
node=testnode
lifetime=${SLURM_TEST_LIFETIME_S:-3600}

# True if something accepts TCP connections on 127.0.0.1:$1.
port_busy() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

# The live pids (process-group leaders) of our daemons, from their pid files.
live_pids() {
  local f pid
  for f in "$dir"/run/*.pgid; do
    [ -e "$f" ] || continue
    pid=$(cat "$f")
    kill -0 "$pid" 2>/dev/null && echo "$pid"
  done
  return 0
}

# Runs "$@" in a session of its own (so stop can kill the whole process group) under timeout, so
# it dies after $lifetime seconds even if nobody calls stop; $1 names the pid and log files.
spawn() {
  local name=$1; shift
  setsid timeout -k 10 "$lifetime" "$@" </dev/null >>"$dir/log/$name.out" 2>&1 &
  echo $! >"$dir/run/$name.pgid"
}

logs_tail() {
  local f
  for f in "$dir"/log/*.out; do
    [ -e "$f" ] && { echo "==> $f <=="; tail -n 15 "$f"; }
  done >&2
}

# Job processes: slurmstepd daemonizes into a session of its own, so they outlive the daemons
# when the lifetime runs out; they (and only they) carry SLURM_CONF=$conf and a SLURM_JOB_ID or
# the name slurmstepd (a caller that evals env has SLURM_CONF too, but is neither).
job_pids() {
  local p
  for p in /proc/[0-9]*; do
    p=${p#/proc/}
    [ "$p" != $$ ] || continue
    grep -qzxF "SLURM_CONF=$conf" "/proc/$p/environ" 2>/dev/null || continue
    { [ "$(cat "/proc/$p/comm" 2>/dev/null)" = slurmstepd ] ||
      grep -qz '^SLURM_JOB_ID=' "/proc/$p/environ" 2>/dev/null; } && echo "$p"
  done
  return 0
}

do_stop() {
  local pids pid
  [ -e "$conf" ] || return 0
  pids=$(live_pids)
  # slurmd's own shutdown leaves the jobs running, so cancel them while the daemons still answer.
  if [ -n "$pids" ] && SLURM_CONF=$conf timeout 10 scancel --full --quiet --user="$(id -un)" 2>/dev/null; then
    for _ in $(seq 1 20); do
      [ -z "$(SLURM_CONF=$conf timeout 5 squeue -h -t R,CG -o %i 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  for pid in $pids; do kill -TERM -- "-$pid" 2>/dev/null || true; done
  for _ in $(seq 1 40); do
    [ -z "$(live_pids)" ] && break
    sleep 0.25
  done
  for pid in $(live_pids) $(job_pids); do kill -KILL -- "$pid" "-$pid" 2>/dev/null || true; done
  rm -f "$dir"/run/*.pgid
}

do_start() {
  mkdir -p "$dir"
  [ -z "$(live_pids)" ] || { echo "$0: a cluster already runs in $dir; stop it first" >&2; exit 1; }
  for p in munged slurmctld slurmd scontrol sinfo; do
    command -v "$p" >/dev/null || [ -x "/usr/sbin/$p" ] ||
      { echo "$0: $p not found (apt-get install slurm-wlm munge)" >&2; exit 1; }
  done
  export PATH=$PATH:/usr/sbin:/sbin
  # A Unix socket's path has at most 107 bytes (slurmd's step sockets add ~35 to DIR), and
  # slurm.conf cannot quote a path.
  case $dir in *[[:space:]#]*) echo "$0: DIR must not contain blanks or #: $dir" >&2; exit 1 ;; esac
  [ ${#dir} -le 70 ] || { echo "$0: DIR is too long for Unix sockets (max 70 chars): $dir" >&2; exit 1; }
  local port=${SLURM_TEST_PORT:-}
  if [ -z "$port" ]; then
    port=16817
    while port_busy "$port" || port_busy $((port + 1)); do
      port=$((port + 10))
      [ "$port" -lt 17817 ] || { echo "$0: no free port pair in 16817-17816" >&2; exit 1; }
    done
  elif port_busy "$port" || port_busy $((port + 1)); then
    echo "$0: port $port or $((port + 1)) on 127.0.0.1 is in use" >&2; exit 1
  fi
  # A fresh cluster each time: old jobs in the state save would come back otherwise.
  rm -rf "$dir/state" "$dir/spool" "$dir/run" "$dir/log" "$dir/munge"
  mkdir -p "$dir/state" "$dir/spool" "$dir/run" "$dir/log"
  # munged wants its socket's directory to be reachable by all users and the key to be private.
  mkdir -m 755 "$dir/munge"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 600 "$dir/munge/munge.key"
  : >"$dir/plugstack.conf"

  local user hw listen=
  # NoInAddrAny makes the daemons listen on the address the *hostname* resolves to (not on
  # SlurmctldHost's or NodeAddr's), so it keeps them on loopback only where that is loopback;
  # elsewhere they listen on all interfaces (munge still authenticates every request).
  case $(getent ahostsv4 "$(hostname)" | awk 'NR == 1 { print $1 }') in
    127.*) listen=CommunicationParameters=NoInAddrAny,NoCtldInAddrAny ;;
  esac
  user=$(id -un)
  # The machine's real topology and memory, as slurmd sees it (else the node gets drained).
  hw=$(slurmd -C | head -n 1 | sed 's/^NodeName=[^ ]* //')
  cat >"$conf" <<EOF
# Written by slurm-test-cluster.sh; a throwaway test cluster, everything under $dir.
ClusterName=tradeofftest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
PlugStackConfig=$dir/plugstack.conf
# No cgroups (containers, CI): track job processes by parentage, no CPU binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
$listen
ReturnToService=2
# Without accounting, finished jobs (and their exit codes) are only in scontrol show job.
MinJobAge=3600
KillWait=5
# The default MailProg (/usr/bin/mail) is missing; slurmctld logs an error without it.
MailProg=/bin/true
SlurmctldDebug=info
SlurmdDebug=info
NodeName=$node NodeHostname=localhost NodeAddr=127.0.0.1 $hw State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

  # munged refuses to run when an ancestor of its socket is not searchable by all (e.g. a
  # mktemp -d DIR); --force makes that a warning, harmless as every client here is this user.
  spawn munged munged --foreground --force --socket="$dir/munge/munge.socket" \
    --key-file="$dir/munge/munge.key" --pid-file="$dir/run/munged.pid" \
    --seed-file="$dir/munge/munged.seed" --log-file="$dir/log/munged.log"
  local ok=
  for _ in $(seq 1 40); do
    [ -S "$dir/munge/munge.socket" ] && { ok=1; break; }
    sleep 0.25
  done
  [ -n "$ok" ] || { echo "$0: munged did not start" >&2; logs_tail; do_stop; exit 1; }

  export SLURM_CONF=$conf
  spawn slurmctld slurmctld -D -f "$conf"
  spawn slurmd slurmd -D -f "$conf" -N "$node"
  local state=
  for _ in $(seq 1 120); do
    state=$(timeout 5 sinfo -h -n "$node" -o %T 2>/dev/null || true)
    [ "$state" = idle ] && break
    [ "$(live_pids | wc -l)" -eq 3 ] || { state="a daemon exited"; break; }
    sleep 0.5
  done
  if [ "$state" != idle ]; then
    echo "$0: the node did not become idle (${state:-no answer within 60 s}); logs in $dir/log" >&2
    logs_tail; do_stop; exit 1
  fi
  echo "slurm test cluster up in $dir (slurmctld 127.0.0.1:$port)" >&2
}

case $cmd in
  start) do_start ;;
  stop) do_stop ;;
  env) printf 'export SLURM_CONF=%q\n' "$conf" ;;
  *) usage ;;
esac
