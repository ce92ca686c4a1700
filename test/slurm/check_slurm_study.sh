#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# scripts/slurm-study on a real single-node Slurm (Debian's munge, slurmctld and slurmd, started here as root with a
# slurm.conf of their own in a temporary folder): the study merged from 4 array tasks is byte-identical to the same
# study made in one process (metrics.csv, report.md, every time series), also when a task is cancelled midway and
# requeued. Every daemon started here is stopped by its process id, and no process they started is left.
# Usage: check_slurm_study.sh <sovs-experiments> <source dir>
# Exit status 77 (skipped) without root or without the packages (apt-get install slurm-wlm munge).
set -euo pipefail
exe=$(readlink -f "$1") src=$(cd "$2" && pwd)
skip() {
  echo "SKIPPED: $*"
  exit 77
}
fail() {
  echo "FAIL: $*"
  exit 1
}
[ "$(id -u)" -eq 0 ] || skip "the Slurm test starts munged, slurmctld and slurmd, which needs root"
export PATH="$(dirname "$exe"):$PATH:/usr/sbin:/sbin"
for c in munged munge unmunge slurmctld slurmd sbatch sinfo squeue scontrol scancel setpriv; do
  command -v "$c" >/dev/null || skip "$c not found (Debian: apt-get install slurm-wlm munge)"
done

# A study small enough for the 2-core machine: fixed-L1 and tracking-L2, two seeds (33 runs).
study="--scenario fixed-L1,tracking-L2 --seeds 2"
tasks=4 cpus=1
deadline=$((SECONDS + ${SOVS_SLURM_TEST_SECONDS:-280}))
work=$(mktemp -d /tmp/sovs-slurm-test.XXXXXX)
# Every process started here, the daemons' and the jobs', carries this in its environment; the final check looks for it.
mark="SOVS_SLURM_TEST=$work"
pids=() controller=""

# The daemons in reverse order of their start, each by its process id, then a look for any process left.
cleanup() {
  local status=$?
  set +e
  if [ -n "$controller" ]; then
    scancel --quiet --user=root 2>/dev/null
    local until=$((SECONDS + 20))
    while [ -n "$(squeue -h -o %i 2>/dev/null)" ] && ((SECONDS < until)); do sleep 0.5; done
  fi
  local i
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    kill -TERM "${pids[i]}" 2>/dev/null
    local until=$((SECONDS + 15))
    while kill -0 "${pids[i]}" 2>/dev/null && ((SECONDS < until)); do sleep 0.2; done
    kill -KILL "${pids[i]}" 2>/dev/null
    wait "${pids[i]}" 2>/dev/null
  done
  local left=()
  for e in /proc/[0-9]*/environ; do
    { tr '\0' '\n' <"$e"; } 2>/dev/null | grep -qxF "$mark" || continue
    local p=${e#/proc/}
    p=${p%/environ}
    left+=("$p $({ tr '\0' ' ' <"/proc/$p/cmdline"; } 2>/dev/null)")
    kill -KILL "$p" 2>/dev/null
  done
  if [ ${#left[@]} -gt 0 ]; then
    printf 'FAIL: processes left by the test (now killed): %s\n' "${left[@]}"
    status=1
  elif [ ${#pids[@]} -gt 0 ]; then
    echo "no process of the test's munged, slurmctld or slurmd left"
  fi
  if [ $status -ne 0 ]; then
    for log in "$work"/*.log; do
      [ -f "$log" ] && { echo "--- $log (end)"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$work"
  exit $status
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# wait_for <seconds> <what> <command...>: until the command succeeds, at most that long
wait_for() {
  local limit=$((SECONDS + $1)) what=$2
  shift 2
  until "$@"; do
    ((SECONDS < limit && SECONDS < deadline)) || fail "timed out waiting for $what"
    sleep 0.2
  done
}

# munge: the running daemon if one answers, else one started here as user munge, with Debian's key and socket.
munge_works() { munge -n 2>/dev/null | unmunge >/dev/null 2>&1; }
if ! munge_works; then
  if [ ! -f /etc/munge/munge.key ]; then
    if command -v mungekey >/dev/null; then
      mungekey --create --keyfile=/etc/munge/munge.key
    else
      create-munge-key
    fi
    chown munge:munge /etc/munge/munge.key
    chmod 0400 /etc/munge/munge.key
  fi
  mkdir -p /run/munge
  chown munge:munge /run/munge
  chmod 0755 /run/munge
  env "$mark" setpriv --reuid=munge --regid=munge --init-groups munged --foreground >"$work/munged.log" 2>&1 &
  pids+=($!)
  wait_for 15 "munged to answer" munge_works
fi

# Two free TCP ports for slurmctld and slurmd (a connection refused means free).
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
for try in $(seq 20); do
  port=$((20000 + RANDOM % 20000))
  port_free "$port" && port_free $((port + 1)) && break
  [ "$try" -lt 20 ] || fail "no two free ports found for slurmctld and slurmd"
done
node=$(hostname -s)
mkdir -p "$work/state" "$work/spool"
cat >"$work/slurm.conf" <<EOF
ClusterName=sovs-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
KillWait=10
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"
env "$mark" slurmctld -D -i -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 &
pids+=($!) controller=$!
env "$mark" slurmd -D -f "$SLURM_CONF" >"$work/slurmd.out" 2>&1 &
pids+=($!)
node_idle() { [ "$(sinfo -h -n "$node" -o %T 2>/dev/null)" = idle ]; }

# The same study in one process, while the node registers.
"$exe" $study --no-plots --quiet --out "$work/one" || fail "the single-process study failed"
series=$(cd "$work/one" && ls | grep '\.csv$' | grep -v '^metrics\.csv$')
n=$(printf '%s\n' "$series" | wc -l)
[ "$n" -ge 30 ] || fail "the single-process study wrote $n time series, expected 33"
wait_for 60 "node $node to be idle in Slurm" node_idle

# field <job> <name>: a field of scontrol show job
field() { scontrol -o show job "$1" 2>/dev/null | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1; }
ended() {
  case $(field "$1" JobState) in
  COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE | PREEMPTED) return 0 ;;
  *) return 1 ;;
  esac
}

# submit <SCRATCH>: the Slurm recipe of doc/scaling.md; sets array and merge, the job ids.
submit() {
  local output
  output=$(
    export SCRATCH=$1 "$mark"
    cd "$src"
    # recipe slurm-study: begin (doc/scaling.md, word for word)
    scripts/slurm-study --tasks "$tasks" --cpus-per-task "$cpus" $study --out "$SCRATCH/study"
    # recipe slurm-study: end
  ) || fail "scripts/slurm-study failed: $output"
  echo "$output"
  array=$(echo "$output" | sed -n 's/^array job \([0-9]*\):.*/\1/p')
  merge=$(echo "$output" | sed -n 's/^merge job \([0-9]*\):.*/\1/p')
  [ -n "$array" ] && [ -n "$merge" ] || fail "no job ids in the output of scripts/slurm-study: $output"
}

# merged <study dir>: the merge job completed and wrote what the single process wrote, byte for byte
merged() {
  local dir=$1
  wait_for $((deadline - SECONDS)) "merge job $merge" ended "$merge"
  [ "$(field "$merge" JobState)" = COMPLETED ] ||
    fail "merge job $merge ended $(field "$merge" JobState): $(cat "$dir/slurm/merge.log")"
  for f in metrics.csv report.md $series; do
    [ -f "$dir/$f" ] || fail "the merged study has no $f"
    cmp -s "$work/one/$f" "$dir/$f" || fail "$f of the merged study differs from the single process's"
  done
  local m
  m=$(cd "$dir" && ls | grep '\.csv$' | grep -vc '^metrics\.csv$')
  [ "$m" -eq "$n" ] || fail "the merged study holds $m time series, the single process $n"
}

start=$SECONDS
submit "$work/run1"
merged "$work/run1/study"
echo "4 array tasks merged: metrics.csv, report.md and $n time series byte-identical ($((SECONDS - start)) s)"

# Again; task 1 cancelled midway, while tasks 3 and 4 still wait for a CPU, then requeued.
start=$SECONDS
submit "$work/run2"
shards="$work/run2/study/shards"
midway() {
  local part
  [ "$(field "${array}_1" JobState)" = RUNNING ] || return 1
  [ "$(field "${array}_4" JobState)" = PENDING ] || fail "task 4 started before task 1 had made a run"
  for part in "$shards"/.1.*; do
    [ -f "$part/metrics.csv" ] && [ "$(grep -c . "$part/metrics.csv")" -ge 2 ] && return 0
  done
  return 1
}
wait_for 60 "array task ${array}_1 to have made a run" midway
scancel "${array}_1"
wait_for 30 "array task ${array}_1 to end" ended "${array}_1"
[ "$(field "${array}_1" JobState)" = CANCELLED ] || fail "task ${array}_1 ended $(field "${array}_1" JobState)"
[ ! -e "$shards/1" ] || fail "the cancelled task left a shard in $shards/1"
scontrol requeue "${array}_1" || fail "scontrol requeue ${array}_1 failed"
# Slurm holds a requeued job back for about two minutes (Reason=BeginTime); an operator may start it at once.
scontrol update JobId="${array}_1" StartTime=now || fail "scontrol update ${array}_1 StartTime=now failed"
merged "$work/run2/study"
[ "$(field "${array}_1" Restarts)" -ge 1 ] || fail "task ${array}_1 was not restarted"
ls -a "$shards" | grep -q '^\.1\.' && fail "the requeued task left a partial folder in $shards"
echo "task 1 cancelled midway and requeued, merged: byte-identical again ($((SECONDS - start)) s)"

# A task that fails (task 4, cancelled before it starts): the merge job fails, naming the shard, its task and its log.
start=$SECONDS
study="--scenario fixed-L1 --noise 0 --duration 1" submit "$work/run3"
scancel "${array}_4"
wait_for $((deadline - SECONDS)) "merge job $merge" ended "$merge"
[ "$(field "$merge" JobState)" = FAILED ] || fail "merge job $merge ended $(field "$merge" JobState), not FAILED"
log="$work/run3/study/slurm/shard-4.log"
expected="slurm-study: shard 4/4 is missing: array task ${array}_4 did not complete (see $log)"
grep -qxF "$expected" "$work/run3/study/slurm/merge.log" ||
  fail "the merge's log does not say '$expected': $(cat "$work/run3/study/slurm/merge.log")"
[ ! -e "$work/run3/study/metrics.csv" ] || fail "the failed merge wrote metrics.csv"
echo "task 4 cancelled: the merge job failed with '$expected' ($((SECONDS - start)) s)"
