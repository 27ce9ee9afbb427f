#!/usr/bin/env bash
# A real single-node Slurm cluster on 127.0.0.1: munged, slurmctld and slurmd started here
# (private config, socket, ports and state under WORK), a batch run through `sbatch --array`
# (scripts/slurm/submit.sh) and its dependent merge, compared with the same batch run
# directly. Daemons are stopped by PID. Exit 77 (SKIPPED) when the cluster cannot start, except
# under CI=true: there scripts/install-deps.sh has installed Slurm and runs as root, so a cluster
# that does not start is a broken Slurm path, and a failure.
#   slurm_test.sh MANOBRA SOURCE_DIR WORK
set -uo pipefail
manobra=$1 src=$2 work=$3
skip() {
  if [ "${CI:-}" = true ]; then
    echo "FAILED (CI=true, where the cluster must start): $*"
    for f in "$work"/*.log; do [ -f "$f" ] && { echo "== $f"; tail -20 "$f"; }; done
    exit 1
  fi
  echo "SKIPPED: $*"
  exit 77
}
fail() { echo "FAILED: $*"; for f in "$work"/*.log; do echo "== $f"; tail -20 "$f"; done; exit 1; }

for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (scripts/install-deps.sh: slurm-wlm, munge)"
done
[ "$(id -u)" = 0 ] || skip "slurmd needs root here"

pids=()
cleanup() {
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
}
trap cleanup EXIT

rm -rf "$work" && mkdir -p "$work"/{munge,state,spool,out} || fail "cannot make $work"
chmod 711 "$work/munge"
# Free ports (the test may run beside another cluster).
port=$((20000 + RANDOM % 20000))

mungekey -c -k "$work/munge/munge.key" 2>"$work/mungekey.log" || skip "mungekey failed"
munged --foreground --force --key-file="$work/munge/munge.key" \
  --socket="$work/munge/munge.socket" --pid-file="$work/munge/munged.pid" \
  --seed-file="$work/munge/seed" --log-file="$work/munged.log" &
pids+=($!)
for _ in $(seq 50); do [ -S "$work/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$work/munge/munge.socket" ] || skip "munged did not start ($(tail -1 "$work/munged.log" 2>/dev/null))"

cat >"$work/slurm.conf" <<CONF
ClusterName=manobratest
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=10 State=UP
CONF
export SLURM_CONF=$work/slurm.conf

slurmctld -D -i -f "$SLURM_CONF" >"$work/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >"$work/slurmd.out.log" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 150); do
  state=$(sinfo -h -N -o %t 2>/dev/null | head -1)
  case "$state" in idle*|mix*|alloc*) up=1; break ;; esac
  kill -0 "${pids[1]}" 2>/dev/null && kill -0 "${pids[2]}" 2>/dev/null || break
  sleep 0.2
done
[ "$up" = 1 ] || skip "the Slurm cluster did not come up (node state '${state:-none}'; see $work/*.log)"
echo "cluster up: $(sinfo -h -o '%P %D %t')"

# A small spec: shipped missions over seeds; 3 shards.
spec=$work/spec.yaml
cat >"$spec" <<SPEC
cases:
  - {name: vacuum, mission: $src/missions/vacuum_robot.mis, seeds: "1..5", time_limit: 1000,
     expect: {result: completed, visited: [dock]}}
  - {name: route, mission: $src/missions/industrial_robot.mis, seeds: [1, 2, 3], time_limit: 200,
     expect: {result: completed, visited: [pick]}}
  - {name: late, mission: $src/missions/includes.mis, seeds: [7], time_limit: 1000,
     expect: {max_mission_time: 30}}
SPEC
ids=$(MANOBRA=$manobra bash "$src/scripts/slurm/submit.sh" "$spec" 3 "$work/out") \
  || fail "submit failed: $ids"
echo "submitted: $ids"
merge=${ids##* }
for _ in $(seq 300); do
  [ -z "$(squeue -h -j "$merge" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$merge" 2>/dev/null)" ] || fail "the merge job did not finish in 60 s"
[ -f "$work/out/results.json" ] || fail "no merged results (see $work/out/*.out)"
[ -f "$work/out/junit.xml" ] || fail "no merged JUnit"
for i in 0 1 2; do [ -f "$work/out/shard-$i.json" ] || fail "shard $i wrote no results"; done

# The same batch directly: same jobs, verdicts and trace hashes, in the same order.
"$manobra" batch "$spec" --json "$work/single.json" --out "$work/single" >/dev/null 2>&1
key() { grep -E '"(case|seed|verdict|result|trace_hash|trace_bytes)":' "$1"; }
diff <(key "$work/single.json") <(key "$work/out/results.json") >"$work/diff.log" \
  || fail "the Slurm run differs from the direct run"
grep -q '"jobs": 9,' "$work/out/results.json" || fail "the merge does not hold 9 jobs"
grep -q 'tests="9" failures="1" errors="0"' "$work/out/junit.xml" || fail "JUnit counts are wrong"
echo "PASSED: 3 array tasks and the dependent merge give the direct run's 9 verdicts"
