#!/usr/bin/env bash
# A real Slurm test of `riser sweep --emit-slurm` (issue #8): starts munged, slurmctld and
# slurmd on localhost with a private configuration, emits the job array of a 2 x 2 sweep of
# tiny cases, validates it with `sbatch --test-only`, runs it with `sbatch --wait`, then
# checks that every case is done in the manifest, that `riser sweep --resume` afterwards has
# nothing left to run, and that the table it writes has the 4 rows.
#
#   scripts/slurm_localhost_test.sh RISER_BINARY TINY_CASE_YAML
#
# Exit 0: passed; 1: failed; 77: cannot run here (no Slurm/munge installed, or not root,
# which the daemons need) - CTest reports that as skipped, not passed.
set -euo pipefail
RISER=${1:?riser binary}
TINY=${2:?tiny case yaml}

for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null || { echo "skip: $tool not installed (apt-get install slurm-wlm munge)"; exit 77; }
done
[[ $(id -u) -eq 0 ]] || { echo "skip: the Slurm daemons need root here"; exit 77; }

D=$(mktemp -d /tmp/riser_slurm.XXXXXX)
export SLURM_CONF=$D/slurm.conf
KEEP=0  # set on failure: keep the logs
cleanup() {
  for pid in "$D/slurmd.pid" "$D/slurmctld.pid"; do
    [[ -f $pid ]] && kill "$(cat "$pid")" 2>/dev/null || true
  done
  sleep 1
  ((KEEP)) || rm -rf "$D"
}
trap cleanup EXIT
fail() {
  KEEP=1
  echo "FAIL: $* (logs kept in $D)"
  for f in "$D"/slurmctld.log "$D"/slurmd.log "$D"/out/slurm-*.out; do [[ -f $f ]] && { echo "--- $f"; tail -20 "$f"; }; done
  exit 1
}

# munge: one daemon per machine, shared with any already running.
if ! munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; then
  [[ -f /etc/munge/munge.key ]] || mungekey -c
  mkdir -p /run/munge && chown munge:munge /run/munge 2>/dev/null || true
  munged --force || fail "munged did not start"
  sleep 1
fi

# Private ports and state, so a real cluster configuration on the machine is not touched.
mkdir -p "$D/state" "$D/spool"
cat >"$SLURM_CONF" <<EOF
ClusterName=riser-test
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
SlurmctldPort=16917
SlurmdPort=16918
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=localhost NodeHostname=$(hostname) NodeAddr=127.0.0.1 CPUs=2 RealMemory=500 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -c || fail "slurmctld did not start"
slurmd -N localhost || fail "slurmd did not start"
for _ in $(seq 60); do sinfo -h -o %T 2>/dev/null | grep -q idle && break; sleep 1; done
sinfo -h -o %T | grep -q idle || fail "the node did not become idle"

# A 2 x 2 sweep of tiny cases.
cp "$TINY" "$D/tiny.yaml"
cat >"$D/sweep.yaml" <<EOF
base: tiny.yaml
output: $D/out
axes:
  cohesion.hamaker: [1e-19, 1e-18]
  particles.restitution: [0.5, 0.8]
EOF
"$RISER" sweep "$D/sweep.yaml" --emit-slurm "$D/job.sh" || fail "--emit-slurm"
sbatch --test-only "$D/job.sh" 2>&1 | tee "$D/test-only.log"
grep -q "to start at" "$D/test-only.log" || fail "sbatch --test-only did not accept the script"
sbatch --wait "$D/job.sh" || fail "the job array failed"

/usr/bin/python3 - "$D/out" <<'EOF' || fail "manifest after the cluster run"
import json, sys
cases = json.load(open(f"{sys.argv[1]}/manifest.json"))["cases"]
states = {name: c["state"] for name, c in cases.items()}
assert sorted(states.values()) == ["done"] * 4, states
print("manifest: 4 cases done by the array tasks")
EOF
# The array tasks share the manifest; --resume then runs nothing and writes the table.
"$RISER" sweep "$D/sweep.yaml" --resume 2>&1 | tee "$D/resume.log"
grep -q "(0 to run)" "$D/resume.log" || fail "--resume after the cluster run was not a no-op"
/usr/bin/python3 - "$D/out" <<'EOF' || fail "results table"
import csv, sys
rows = list(csv.DictReader(open(f"{sys.argv[1]}/results.csv")))
pairs = sorted((float(r["cohesion.hamaker"]), float(r["particles.restitution"])) for r in rows)
assert pairs == [(1e-19, 0.5), (1e-19, 0.8), (1e-18, 0.5), (1e-18, 0.8)], pairs
assert all(r["state"] == "done" for r in rows)
print("results.csv:", pairs)
EOF
echo "PASS: a Slurm job array of 4 cases ran on localhost; --resume found nothing left to run"
