#!/usr/bin/env bash
# fpx sweep --slurm against a real Slurm: starts munged, slurmctld and slurmd
# on localhost (Debian's slurm-wlm + munge, every file in a temporary
# directory, own ports and munge socket), submits a tiny sweep's job array,
# waits for it (5 min at most) and checks that every run is complete exactly
# once. Exit 77 (skip) when not root or when slurm-wlm / munge are missing.
#   usage: slurm_localhost_test.sh /path/to/fpx
set -euo pipefail

FPX=${1:?usage: $0 /path/to/fpx}
skip() { echo "SKIP: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root to start slurmctld, slurmd and munged"
for tool in slurmctld slurmd sbatch squeue sinfo munged mungekey; do
  command -v "$tool" > /dev/null || PATH=$PATH:/usr/sbin command -v "$tool" > /dev/null \
    || skip "$tool not found (apt-get install slurm-wlm munge)"
done
export PATH=$PATH:/usr/sbin

WORK=$(mktemp -d /tmp/fpx_slurm_test.XXXXXX)
chmod 700 "$WORK"
PIDS=()
cleanup() {
  local status=$?
  for pid in "${PIDS[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
  if [ "$status" -ne 0 ] && [ "$status" -ne 77 ]; then
    for log in "$WORK"/log/*.log "$WORK"/sweep/slurm/*.out; do
      [ -f "$log" ] && { echo "---- $log"; tail -n 30 "$log"; }
    done
  fi
  [ -n "${FPX_SLURM_TEST_KEEP:-}" ] && echo "kept $WORK" || rm -rf "$WORK"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

mkdir -p "$WORK"/{munge,log,spool/ctld,spool/d,run}
chmod 700 "$WORK/munge"

# munge: its own key and socket, so a system munged (if any) is left alone.
mungekey --create --keyfile="$WORK/munge/munge.key" > /dev/null
chmod 600 "$WORK/munge/munge.key"
munged --force --key-file="$WORK/munge/munge.key" --socket="$WORK/munge/munge.socket" \
  --pid-file="$WORK/run/munged.pid" --log-file="$WORK/log/munged.log" \
  --seed-file="$WORK/munge/munge.seed"
for _ in $(seq 50); do [ -s "$WORK/run/munged.pid" ] && break; sleep 0.1; done
PIDS+=("$(cat "$WORK/run/munged.pid")")

# A port pair nobody listens on (the defaults 6817/6818 may be taken).
port_free() { ! (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }
CTLD_PORT=""
for base in 17817 18817 19817 20817 21817; do
  if port_free "$base" && port_free $((base + 1)); then CTLD_PORT=$base; break; fi
done
[ -n "$CTLD_PORT" ] || { echo "no free port pair for slurmctld/slurmd"; exit 1; }
D_PORT=$((CTLD_PORT + 1))

CPUS=$(nproc)
MEM_MB=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2))
export SLURM_CONF="$WORK/slurm.conf"
cat > "$SLURM_CONF" << CONF
ClusterName=fpxtest
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$CTLD_PORT
SlurmdPort=$D_PORT
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$WORK/munge/munge.socket
StateSaveLocation=$WORK/spool/ctld
SlurmdSpoolDir=$WORK/spool/d
SlurmctldPidFile=$WORK/run/slurmctld.pid
SlurmdPidFile=$WORK/run/slurmd.pid
SlurmctldLogFile=$WORK/log/slurmctld.log
SlurmdLogFile=$WORK/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
MailProg=/bin/true
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -D -f "$SLURM_CONF" > "$WORK/log/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" > "$WORK/log/slurmd.out" 2>&1 &
PIDS+=($!)

# Wait until the node is idle (the controller answers and slurmd registered).
state=""
for _ in $(seq 120); do
  state=$(sinfo -h -n localhost -o %T 2> /dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || { echo "the localhost node did not come up (state '$state')"; exit 1; }
echo "slurm up: node localhost idle, $CPUS CPUs"

# The sweep: 1 planner x 2 seeds of 10 simulated seconds, at most 2 tasks at a time.
# FPX_SLURM_TEST_RELOC=1: with a query set of 4 (both tasks race for it under its lock).
RELOC=(--no-reloc)
[ -n "${FPX_SLURM_TEST_RELOC:-}" ] && RELOC=(--queries-n 4)
SWEEP="$WORK/sweep"
"$FPX" sweep --envs maze --planners rcp --seeds 1-2 --duration 10s "${RELOC[@]}" -j 2 --slurm \
  -o "$SWEEP" | tee "$WORK/log/sweep.out"
grep -q "^sbatch $SWEEP/sweep.sbatch\$" "$WORK/log/sweep.out"
grep -q '^#SBATCH --array=0-1%2$' "$SWEEP/sweep.sbatch"

JOB=$(sbatch --parsable "$SWEEP/sweep.sbatch")
echo "submitted job array $JOB"
deadline=$((SECONDS + 300))
while [ -n "$(squeue -h -j "$JOB" 2> /dev/null)" ]; do
  [ $SECONDS -lt $deadline ] || { echo "job $JOB still queued/running after 5 min"; squeue; exit 1; }
  sleep 1
done

fail=0
for seed in 1 2; do
  run="$SWEEP/runs/maze/rcp/seed-$seed"
  files=(DONE summary.json ate.json run.log gt.tum est.tum)
  [ -n "${FPX_SLURM_TEST_RELOC:-}" ] && files+=(reloc/reloc.json)
  for f in "${files[@]}"; do
    [ -f "$run/$f" ] || { echo "FAIL: $run/$f missing"; fail=1; }
  done
  [ -e "$run.partial" ] && { echo "FAIL: $run.partial left behind"; fail=1; }
done
n_done=$(find "$SWEEP/runs" -name DONE | wc -l)
[ "$n_done" -eq 2 ] || { echo "FAIL: $n_done DONE markers, want 2"; fail=1; }
# Writing the script again finds nothing left to do.
"$FPX" sweep --envs maze --planners rcp --seeds 1-2 --duration 10s "${RELOC[@]}" -j 2 --slurm \
  -o "$SWEEP" | grep -q "nothing to submit" || { echo "FAIL: a second --slurm still submits"; fail=1; }
[ "$fail" -eq 0 ] || exit 1
echo "PASS: slurm job array $JOB completed 2 of 2 runs"
