#!/usr/bin/env bash
# A real one-node Slurm cluster, started for this test: munged, slurmctld and slurmd on loopback
# only, with their config, keys, state and logs in a temporary directory. tools/slurm/submit
# runs 4 shards of a small suite on it, merges them and compares with a baseline; the merged
# per-seed records must equal those of a local `--workers 2` batch of the same suite. The
# daemons are stopped by their pids whatever happens. Skips (exit 77) only when not root.
#   tests/slurm/slurm_test.sh GRASPSIM_BINARY
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
graspsim="$(realpath "${1:?usage: slurm_test.sh GRASPSIM_BINARY}")"
if [[ $(id -u) -ne 0 ]]; then
  echo "SKIP: a private Slurm cluster needs root (slurmd runs jobs as their users); run as root"
  exit 77
fi
for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" > /dev/null || { echo "FAIL: $tool is missing (tools/setup installs slurm-wlm and munge)"; exit 1; }
done

# slurmd 22.05 initializes its cgroup plugin whatever the config says; a chroot or container
# without the cgroup file system cannot run it.
if ! mountpoint -q /sys/fs/cgroup; then
  echo "FAIL: no cgroup file system at /sys/fs/cgroup, which slurmd needs (mount -t cgroup2 none /sys/fs/cgroup)"
  exit 1
fi

tmp="$(mktemp -d /tmp/graspsim-slurm.XXXXXX)"
pids=()
cleanup() {
  local status=$?
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
  if [[ $status -ne 0 ]]; then
    for log in "$tmp"/*.log "$tmp"/out/logs/*; do
      [[ -f "$log" ]] && { echo "---- $log"; tail -n 40 "$log"; }
    done
  fi
  rm -rf "$tmp"
  exit $status
}
trap cleanup EXIT
# The daemon's pid from its pid file, once it wrote one.
pid_of() {
  for _ in $(seq 100); do
    [[ -s "$1" ]] && { cat "$1"; return; }
    sleep 0.1
  done
  echo "FAIL: no pid file $1" >&2
  return 1
}
free_port() { /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

start=$(date +%s.%N)
# munge: a private key and socket; --force because /tmp is not a directory munged trusts.
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge.key"
munged --force --key-file="$tmp/munge.key" --socket="$tmp/munge.socket" --pid-file="$tmp/munged.pid" \
  --log-file="$tmp/munged.log" --seed-file="$tmp/munge.seed"
pids+=("$(pid_of "$tmp/munged.pid")")

mkdir -p "$tmp/state" "$tmp/spool"
cat > "$tmp/slurm.conf" << EOF
ClusterName=graspsim-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
SchedulerType=sched/builtin
NodeName=graspsim-node NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=2 State=UNKNOWN
PartitionName=test Nodes=graspsim-node Default=YES MaxTime=60 State=UP
EOF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -i
pids+=("$(pid_of "$tmp/slurmctld.pid")")
slurmd -N graspsim-node
pids+=("$(pid_of "$tmp/slurmd.pid")")
for _ in $(seq 300); do
  state="$(sinfo --noheader --nodes=graspsim-node --format=%t 2> /dev/null || true)"
  [[ "$state" == idle ]] && break
  sleep 0.1
done
[[ "$state" == idle ]] || { echo "FAIL: the node is '$state', not idle"; exit 1; }
echo "slurm: one node up in $(/usr/bin/python3 -c "print(f'{$(date +%s.%N) - $start:.1f}')") s"

# A small suite: 2 scenarios x 4 seeds, 4 shards of 2 episodes.
cat > "$tmp/suite.yaml" << EOF
- {scenario: $root/scenarios/pick_cylinder.yaml, seeds: 1-4}
- {scenario: $root/scenarios/clutter.yaml, seeds: 1-4}
EOF
"$graspsim" batch "$tmp/suite.yaml" --workers 2 --quiet --out "$tmp/local" --write-baseline "$tmp/baseline.json"

set +e
"$root/tools/slurm/submit" "$tmp/suite.yaml" "$tmp/out" --shards 4 --baseline "$tmp/baseline.json" \
  --graspsim "$graspsim" -- --cpus-per-task=1 --time=10
status=$?
set -e
[[ $status -eq 0 ]] || { echo "FAIL: tools/slurm/submit exited $status"; exit 1; }

# Each shard ran as its own array task, and the merged records are the local batch's.
for i in 0 1 2 3; do
  n=$(wc -l < "$tmp/out/shard-$i/episodes.jsonl")
  [[ $n -eq 2 ]] || { echo "FAIL: shard $i holds $n episodes, not 2"; exit 1; }
  grep -q "\"shard\": \"$i/4\"" "$tmp/out/shard-$i/summary.json" || { echo "FAIL: shard $i's summary"; exit 1; }
done
/usr/bin/python3 - "$tmp/local/episodes.jsonl" "$tmp/out/merged/episodes.jsonl" << 'EOF'
import json, sys
def records(path):
    out = {}
    for line in open(path):
        r = json.loads(line)
        for key in ("wall_time_s", "timings_ms", "stage_ms", "dir"):
            r.pop(key, None)
        out[(r["scenario"], r["seed"])] = r
    return out
local, merged = records(sys.argv[1]), records(sys.argv[2])
if local != merged or len(local) != 8:
    sys.exit(f"FAIL: merged records differ from the local batch's ({len(merged)} against {len(local)})")
print(f"slurm: the merged records of 4 shards equal the local batch's, {len(local)} episodes")
EOF
[[ -f "$tmp/out/merged/report.html" && -f "$tmp/out/merged/junit.xml" && -f "$tmp/out/merged/compare.xml" ]] \
  || { echo "FAIL: the merge's report, JUnit or the compare's JUnit is missing"; exit 1; }
echo "PASS in $(/usr/bin/python3 -c "print(f'{$(date +%s.%N) - $start:.1f}')") s"
