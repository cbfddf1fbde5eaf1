#!/bin/bash
# `nmg sweep --backend slurm` against a real Slurm (issue 19): starts munged and a single-node
# slurmctld + slurmd of its own (a slurm.conf generated into a temporary folder: its own ports,
# state, spool and munge socket, no cgroups), submits a tiny sweep of the stand-in scenario as a
# job array, waits for it, collects it, and checks that sweep.csv is the one the local backend
# writes for the same sweep, wall times aside (the runs are deterministic). Everything it started
# is killed and its folder removed on every exit path.
#   slurm_sweep_test.sh NMG SOURCE_DIR       exit 0 pass, 1 fail, 77 skipped (not root, no Slurm)
set -u
nmg=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")  # the test works in its own folder
source_dir=$2
# Bounds of the waits, far above what they take on an idle machine (registration about 1 s,
# the three runs about 3 s), so that a loaded 2-core CI machine still passes; the whole test
# stays under the ctest TIMEOUT (tests/slurm/CMakeLists.txt), so its own cleanup always runs.
node_wait_s=30
array_wait_s=120

skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; exit 1; }

[[ $(id -u) -eq 0 ]] || skip "needs root to start munged, slurmctld and slurmd"
for b in munged slurmctld slurmd sbatch squeue sinfo scancel; do
  command -v "$b" > /dev/null || skip "$b not found (Debian: apt-get install slurm-wlm munge; scripts/install_deps.sh)"
done

work=$(mktemp -d "${TEST_TMPDIR:-/tmp}/nmg-slurm-XXXXXX")
# A unix socket path holds at most 107 bytes.
if (( ${#work} > 80 )); then rmdir "$work"; work=$(mktemp -d /tmp/nmg-slurm-XXXXXX); fi
# Every process this test starts carries this mark in its environment, and so does whatever
# they start (slurmstepd, the array's tasks, their `nmg run`s): the cleanup kills by the mark.
mark="NMG_SLURM_TEST=$work"

processes_with_mark() {
  local e
  for e in /proc/[0-9]*/environ; do
    if { tr '\0' '\n' < "$e"; } 2> /dev/null | grep -qxF "$mark"; then
      e=${e#/proc/}; echo "${e%/environ}"
    fi
  done
}

cleanup() {
  local pids i
  pids=$(processes_with_mark)
  if [[ -n $pids ]]; then
    kill -TERM $pids 2> /dev/null
    for ((i = 0; i < 50; ++i)); do
      pids=$(processes_with_mark); [[ -z $pids ]] && break; sleep 0.1
    done
    [[ -n $pids ]] && kill -KILL $pids 2> /dev/null
  fi
  wait 2> /dev/null
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

# A free TCP port (not listening on any address), drawn at random so that two runs differ.
free_port() {
  local p
  while true; do
    p=$((20000 + RANDOM % 30000))
    grep -qi ":$(printf '%04X' "$p") " /proc/net/tcp /proc/net/tcp6 2> /dev/null || { echo "$p"; return; }
  done
}

mkdir -p "$work/munge" "$work/state" "$work/spool"
chmod 700 "$work/munge"
head -c 1024 /dev/urandom > "$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
env "$mark" munged --foreground --force --socket="$work/munge/socket" --key-file="$work/munge/munge.key" \
  --log-file="$work/munge/munged.log" --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/seed" \
  > "$work/munge/out" 2>&1 &

host=$(uname -n); host=${host%%.*}
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [[ $slurmd_port == "$ctld_port" ]]; do slurmd_port=$(free_port); done
cat > "$work/slurm.conf" <<CONF
ClusterName=nmgtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
NodeName=nmgnode NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=nmgtest Nodes=nmgnode Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf

for ((i = 0; i < 50; ++i)); do [[ -S $work/munge/socket ]] && break; sleep 0.1; done
[[ -S $work/munge/socket ]] || fail "munged did not start: $(cat "$work/munge/out" "$work/munge/munged.log" 2> /dev/null)"
env "$mark" slurmctld -D -c -f "$SLURM_CONF" > "$work/slurmctld.out" 2>&1 &
env "$mark" slurmd -D -N nmgnode -f "$SLURM_CONF" > "$work/slurmd.out" 2>&1 &
# Every Slurm call and loop is bounded (`timeout`, SECONDS deadlines): ctest's TIMEOUT would
# SIGKILL the script, and then the EXIT trap could not stop the daemons.
state=""
deadline=$((SECONDS + node_wait_s))
while ((SECONDS < deadline)); do
  state=$(timeout 5 sinfo -h -n nmgnode -o %T 2> /dev/null)
  [[ $state == idle ]] && break
  sleep 0.5
done
[[ $state == idle ]] || fail "the node is '$state' after ${node_wait_s} s, not idle: $(tail -5 "$work/slurmctld.log" "$work/slurmd.log" 2> /dev/null)"

# The tiny sweep: three points of 2 s of the stand-in scenario in process; the third fails the
# run's own validation (0 ms), so a failed row goes through Slurm too.
cat > "$work/base.yaml" <<YAML
extends: $source_dir/configs/standin_7mg.yaml
time: {duration_s: 2.0}
YAML
cat > "$work/sweep.yaml" <<YAML
name: slurm test
base: base.yaml
seeds: 1
timeout_s: 60
vary:
  time.control_period_ms: [11.1, 22.2, 0]
YAML

cd "$work" || fail "no $work"
submitted=$(env "$mark" timeout 30 "$nmg" sweep sweep.yaml --out slurm_out --backend slurm --slurm-mem 100M 2>&1) \
  || fail "nmg sweep --backend slurm: $submitted"
job=$(sed -n 's/.*Submitted batch job \([0-9]*\).*/\1/p' <<< "$submitted")
[[ -n $job ]] || fail "no job id in: $submitted"
queued() { timeout 5 squeue -h -j "$job" 2> /dev/null || echo "(squeue did not answer)"; }
deadline=$((SECONDS + array_wait_s))
while ((SECONDS < deadline)); do
  [[ -z $(queued) ]] && break
  sleep 0.5
done
if [[ -n $(queued) ]]; then
  timeout 5 scancel "$job"
  fail "job array $job not done after ${array_wait_s} s: $(queued)"
fi
logs=$(ls slurm_out/slurm/logs | wc -l)
(( logs == 3 )) || fail "expected 3 task logs from Slurm in slurm_out/slurm/logs, found $logs"

collected=$(timeout 30 "$nmg" sweep --collect slurm_out 2>&1) || fail "nmg sweep --collect: $collected"
local_run=$(timeout 120 "$nmg" sweep sweep.yaml --out local_out --jobs 2 2>&1) || fail "nmg sweep --backend local: $local_run"

# sweep.csv without the columns of wall-clock figures, the only ones that may differ between the
# two (`real_time_factor`, `results_wall_s.*`, `run_wall_s.*` and `wall_time_s`), and with the
# runs' folders named alike (the Slurm script has the sweep folder's absolute path).
physics_only() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) drop[i] = $i ~ /^(wall_time_s|real_time_factor|results_wall_s\..*|run_wall_s\..*)$/ }
           { line = ""; for (i = 1; i <= NF; ++i) if (!drop[i]) line = line (line == "" ? "" : ",") $i; print line }' "$1" \
    | sed -E 's#[^ ,]*(slurm_out|local_out)/runs/#runs/#g'
}
physics_only slurm_out/sweep.csv > slurm.csv
physics_only local_out/sweep.csv > local.csv
[[ $(wc -l < slurm.csv) -eq 4 ]] || fail "expected a header and 3 rows in the Slurm sweep.csv: $(cat slurm.csv)"
grep -q ',ok,' slurm.csv || fail "no run ok through Slurm: $(cat slurm.csv)"
[[ $(grep -c ',ok,' slurm.csv) -eq 2 && $(grep -c ',failed,' slurm.csv) -eq 1 ]] \
  || fail "expected 2 runs ok and 1 failed: $(cat slurm.csv)"
diff -u local.csv slurm.csv || fail "sweep.csv of the Slurm array differs from the local backend's"
echo "PASSED: job array $job, 3 tasks, sweep.csv equal to the local backend's"
