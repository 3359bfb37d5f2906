#!/usr/bin/env bash
# A real Slurm run of `dynav sweep --slurm` (docs/CLUSTER.md): starts a
# single-node cluster on this machine (slurmctld, slurmd and a private munged
# from Debian's slurm-wlm and munge), submits the 4-task array with
# `sbatch --wait`, runs the merge step, and checks that every file equals the
# same sweep run locally (all but manifest.json and timings.csv, which hold
# times, hosts and command lines). Cleans up after itself. It prints SKIPPED
# and exits 0 only where scripts/install_deps.sh has not run (Slurm or munge
# not installed) or as a user who cannot start daemons; once they are
# installed, a daemon that does not start is a FAIL (exit 1), so CI cannot
# pass with this test silently off.
# usage: tests/cluster/slurm_sweep_test.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
dynav="$(pwd)/${1:-build}/dynav"
skip() { echo "slurm_sweep_test: SKIPPED: $*"; exit 0; }
fail() { echo "slurm_sweep_test: FAIL: $*"; exit 1; }

for tool in slurmctld slurmd sbatch sinfo munged mungekey; do
  command -v "$tool" >/dev/null || skip "$tool not installed (Debian: apt-get install slurm-wlm munge)"
done
[ "$(id -u)" = 0 ] || skip "the single-node cluster runs its daemons as root (SlurmUser=root), and this is uid $(id -u)"
[ -x "$dynav" ] || { echo "slurm_sweep_test: FAIL: no $dynav (build first)"; exit 1; }

tmp="$(mktemp -d /tmp/dynav-slurm.XXXXXX)"
cleanup() {
  for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munged.pid"; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  sleep 0.5
  for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munged.pid"; do
    [ -s "$pidfile" ] && kill -9 "$(cat "$pidfile")" 2>/dev/null || true
  done
  rm -rf "$tmp"
}
trap cleanup EXIT

# A munged of our own on a private socket: another munged (or test) on this
# machine is neither needed nor touched.
mungekey -c -k "$tmp/munge.key" >/dev/null
munged --force -S "$tmp/munge.sock" --key-file="$tmp/munge.key" --log-file="$tmp/munged.log" \
  --pid-file="$tmp/munged.pid" --seed-file="$tmp/munged.seed" ||
  fail "munged does not start: $(tail -n 2 "$tmp/munged.log" 2>/dev/null)"

# Ports from this process's id, so two tests on one machine do not meet.
port=$((20000 + ($$ % 2000) * 2))
host="$(hostname -s)"
mkdir -p "$tmp/state" "$tmp/spool"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=dynavtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.sock
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
SlurmctldPort=$port
SlurmdPort=$((port + 1))
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=2 RealMemory=2000 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "slurmctld does not start: $(tail -n 3 "$tmp/slurmctld.log" 2>/dev/null)"
slurmd -f "$SLURM_CONF" || fail "slurmd does not start: $(tail -n 3 "$tmp/slurmd.log" 2>/dev/null)"
for _ in $(seq 60); do
  state="$(sinfo -h -o %t 2>/dev/null || true)"
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fail "the node did not come up idle within 30 s (state '$state'): $(tail -n 3 "$tmp/slurmd.log")"

sweep=(worlds/paper/table1-sparse.yaml --vary obstacles.count=1,5 --vary obstacles.max_speed=0.5,1 --runs 8)
"$dynav" sweep "${sweep[@]}" --slurm 4 --out "$tmp/cluster" >/dev/null
grep -q -- '--array=1-4' "$tmp/cluster/sweep.sbatch"
timeout 90 sbatch --wait "$tmp/cluster/sweep.sbatch" >/dev/null ||
  { echo "slurm_sweep_test: FAIL: the array job failed"; tail -n 5 "$tmp"/cluster/logs/*.log; exit 1; }
[ "$(ls "$tmp/cluster/shards")" = "$(printf '1\n2\n3\n4')" ] || { echo "slurm_sweep_test: FAIL: shards missing"; exit 1; }
bash "$tmp/cluster/merge.sh" >/dev/null
"$dynav" sweep "${sweep[@]}" --quiet --out "$tmp/local" >/dev/null

# Every file but the manifests and timings, byte for byte.
compare=$(cd "$tmp/local" && find . -type f ! -name manifest.json ! -name timings.csv | sort)
[ "$compare" = "$(cd "$tmp/cluster/sweep" && find . -type f ! -name manifest.json ! -name timings.csv | sort)" ] ||
  { echo "slurm_sweep_test: FAIL: the merged sweep holds other files than the local one"; exit 1; }
for f in $compare; do
  cmp -s "$tmp/local/$f" "$tmp/cluster/sweep/$f" || { echo "slurm_sweep_test: FAIL: $f differs"; exit 1; }
done
echo "slurm_sweep_test: 4 Slurm array tasks merged: $(echo "$compare" | wc -l) files byte-identical to the local sweep"
