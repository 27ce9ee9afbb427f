# A real single-node Slurm cluster on 127.0.0.1 for the tests that submit to it: munged, slurmctld
# and slurmd started here (private config, socket, ports and state under $work), stopped by PID
# when the sourcing script exits. Sourced with `manobra`, `src` and `work` set; defines skip and
# fail. Exit 77 (SKIPPED) when the cluster cannot start, except under CI=true: there
# scripts/install-deps.sh has installed Slurm and runs as root, so a cluster that does not start
# is a broken Slurm path, and a failure. After it, SLURM_CONF points at the cluster.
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


# wait_for_job ID SECONDS: until the job has left the queue; fails after SECONDS.
wait_for_job() {
  for _ in $(seq $(($2 * 5))); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  fail "job $1 did not finish in $2 s"
}
