#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The seasonal-cycle Snakemake workflow on a real single-node Slurm cluster: munged, slurmctld
# and slurmd (Debian's slurm-wlm and munge) started on localhost under a scratch folder, the
# workflow run with examples/seasonal-cycle/slurm (one sbatch job per rule instance), its frames
# compared with a local Snakemake run, and the daemons stopped. Needs root (munged --force,
# slurmd runs jobs as their user) and no other Slurm on ports 16817-16818.
#   tests/slurm/run.sh [BUILD_DIR]          (default build; tools/install-deps.sh installs the packages)
# Writes its log to tests/slurm/last-run.txt (ctest: to the build's work folder, OCAST_SLURM_LOG).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=$(cd "${1:-$ROOT/build}" && pwd)
EX=$ROOT/examples/seasonal-cycle
LOG=${OCAST_SLURM_LOG:-$ROOT/tests/slurm/last-run.txt}
mkdir -p "$(dirname "$LOG")"
for c in munged slurmctld slurmd sbatch snakemake; do command -v $c >/dev/null || { echo "slurm: $c not installed (tools/install-deps.sh)" >&2; exit 2; }; done
D=$(mktemp -d /tmp/ocast-slurm.XXXXXX)
HOST=$(hostname -s)
cleanup() {
  for p in slurmd slurmctld munged; do [ -f "$D/$p.pid" ] && kill "$(cat "$D/$p.pid")" 2>/dev/null || true; done
  sleep 1
  rm -rf "$D"
}
trap cleanup EXIT
mkdir -p "$D/state" "$D/spool" "$D/run"
munged --force --socket="$D/munge.sock" --key-file=/etc/munge/munge.key --pid-file="$D/munged.pid" \
  --log-file="$D/munged.log" --seed-file="$D/munge.seed"
cat > "$D/slurm.conf" <<CONF
ClusterName=ocast
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$D/munge.sock
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MpiDefault=none
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$(( $(free -m | awk '/^Mem:/ {print $2}') / 2 )) State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$D/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 1 30); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %t | grep -q idle || { echo "slurm: the node did not come up: $(sinfo 2>&1; tail -5 "$D/slurmctld.log" "$D/slurmd.log")" >&2; exit 1; }
{
  echo "# tests/slurm/run.sh, $(date -u +%Y-%m-%dT%H:%MZ), commit $(git -C "$ROOT" rev-parse --short HEAD), $(slurmd -V), $(snakemake --version | sed 's/^/snakemake /')"
  sinfo
} > "$LOG"
cfg=(--config bin="$BUILD/tools" rbin="$BUILD/renderer")
start=$(date +%s.%N)
(cd "$D/run" && snakemake -s "$EX/Snakefile" --profile "$EX/slurm" "${cfg[@]}" > "$D/snakemake-slurm.log" 2>&1) \
  || { cat "$D/snakemake-slurm.log" >&2; tail -20 "$D/slurmctld.log" >&2; exit 1; }
end=$(date +%s.%N)
jobs=$(ls "$D/run"/slurm-*.log | wc -l)
echo "slurm: $jobs sbatch jobs, $(python3 -c "print(f'{$end - $start:.1f}')") s wall" | tee -a "$LOG"
[ "$jobs" -eq 20 ] || { echo "slurm: expected 20 jobs (one per rule instance but all), got $jobs" >&2; exit 1; }
snakemake -s "$EX/Snakefile" --directory "$D/local" --cores 2 --quiet "${cfg[@]}" > "$D/snakemake-local.log" 2>&1
for m in $(seq -w 0 11); do
  cmp -s "$D/run/out/frames/month_$m.png" "$D/local/out/frames/month_$m.png" || { echo "slurm: month $m differs from the local run" >&2; exit 1; }
done
cmp -s "$D/run/out/seasonal.mp4" "$D/local/out/seasonal.mp4" || { echo "slurm: the MP4 differs from the local run" >&2; exit 1; }
echo "slurm: 12 frames and the MP4 identical to a local Snakemake run" | tee -a "$LOG"
