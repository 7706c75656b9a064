# A private single-node Slurm cluster for one test (sourced by the cluster
# tests): munged, slurmctld and slurmd started directly as root (no systemd),
# with a fresh munge key, a minimal slurm.conf for localhost with 2 CPUs
# (proctrack/linuxproc, task/none, no cgroups), state, spool and sockets in a
# temporary directory and free ports. cluster_stop (an EXIT trap) cancels
# every job and stops the three daemons by their process ids.
#
# Exit code 77 (ctest's SKIP_RETURN_CODE) with the reason when the cluster
# cannot exist here: a daemon not installed, not root, or slurmd not starting.

skip() { echo "SKIPPED: $*" >&2; exit 77; }

need_commands() {
  local c
  for c in "$@"; do
    command -v "$c" >/dev/null || skip "'$c' is not installed (setup.sh installs slurm-wlm, munge and parallel)"
  done
}

# A TCP port nobody listens on (state 0A in /proc/net/tcp*), from a random start.
free_port() {
  local p
  for _ in $(seq 1 200); do
    p=$((20000 + RANDOM % 40000))
    if ! grep -qi ":$(printf '%04X' "$p") [0-9A-F:]* 0A" /proc/net/tcp /proc/net/tcp6 2>/dev/null; then
      echo "$p"
      return
    fi
  done
  echo "no free TCP port found" >&2
  return 1
}

write_slurm_conf() {
  local ctld_port=$1 slurmd_port=$2
  cat >"$CLUSTER/slurm.conf" <<CONF
ClusterName=sitesimtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$CLUSTER/munge/socket
StateSaveLocation=$CLUSTER/state
SlurmdSpoolDir=$CLUSTER/spool
SlurmctldPidFile=$CLUSTER/slurmctld.pid
SlurmdPidFile=$CLUSTER/slurmd.pid
SlurmctldLogFile=$CLUSTER/log/slurmctld.log
SlurmdLogFile=$CLUSTER/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
# The main scheduling loop every second (default 60 s): dependent jobs start at once.
SchedulerParameters=sched_interval=1
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
InactiveLimit=0
MinJobAge=600
KillWait=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
}

start_munge() {
  mkdir -p "$CLUSTER/munge"
  chmod 700 "$CLUSTER/munge"
  head -c 1024 /dev/urandom >"$CLUSTER/munge/munge.key"
  chmod 400 "$CLUSTER/munge/munge.key"
  munged --force --foreground --socket="$CLUSTER/munge/socket" --key-file="$CLUSTER/munge/munge.key" \
    --log-file="$CLUSTER/log/munged.log" --pid-file="$CLUSTER/munge/munged.pid" \
    --seed-file="$CLUSTER/munge/seed" >>"$CLUSTER/log/munged.out" 2>&1 &
  MUNGED_PID=$!
  for _ in $(seq 1 50); do
    [ -S "$CLUSTER/munge/socket" ] && return
    sleep 0.1
  done
  skip "munged did not start: $(tail -n 3 "$CLUSTER/log/munged.log" "$CLUSTER/log/munged.out" 2>/dev/null)"
}

wait_node_idle() {
  for _ in $(seq 1 300); do
    case "$(sinfo -h -n localhost -o %t 2>/dev/null)" in idle*|mix*|alloc*) return 0 ;; esac
    kill -0 "$SLURMD_PID" 2>/dev/null || break
    sleep 0.1
  done
  return 1
}

# Skips at once (before the test does any work) where no cluster can start.
cluster_check() {
  [ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to start jobs as their user (this test is not root)"
  need_commands munged slurmctld slurmd sbatch squeue scancel sinfo scontrol
}

cluster_start() {
  cluster_check
  CLUSTER=$(mktemp -d /tmp/sitesim-slurm.XXXXXX)
  mkdir -p "$CLUSTER/state" "$CLUSTER/spool" "$CLUSTER/log"
  trap cluster_stop EXIT
  start_munge
  write_slurm_conf "$(free_port)" "$(free_port)"
  export SLURM_CONF="$CLUSTER/slurm.conf"
  slurmctld -D -i -f "$SLURM_CONF" >>"$CLUSTER/log/slurmctld.out" 2>&1 &
  SLURMCTLD_PID=$!
  slurmd -D -N localhost -f "$SLURM_CONF" >>"$CLUSTER/log/slurmd.out" 2>&1 &
  SLURMD_PID=$!
  wait_node_idle || skip "slurmd did not bring the node up within 30 s: $(grep -h -i -E 'error|fatal' \
    "$CLUSTER"/log/slurm*.out "$CLUSTER"/log/slurm*.log 2>/dev/null | tail -n 5)"
  echo "private Slurm cluster in $CLUSTER is up (slurm.conf there)"
}

stop_pid() {
  [ -n "${1:-}" ] || return 0
  kill "$1" 2>/dev/null || return 0
  for _ in $(seq 1 50); do kill -0 "$1" 2>/dev/null || return 0; sleep 0.1; done
  kill -9 "$1" 2>/dev/null || true
}

cluster_stop() {
  local rc=$?
  if [ -n "${SLURMCTLD_PID:-}" ]; then
    scancel --full --quiet --user="$(id -un)" 2>/dev/null || true
    for _ in $(seq 1 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.1; done
  fi
  stop_pid "${SLURMD_PID:-}"
  stop_pid "${SLURMCTLD_PID:-}"
  stop_pid "${MUNGED_PID:-}"
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ] && [ -n "${CLUSTER:-}" ]; then
    echo "--- cluster logs (test failed) ---" >&2
    tail -n 20 "$CLUSTER"/log/*.log >&2 2>/dev/null || true
  fi
  [ -n "${CLUSTER:-}" ] && rm -rf "$CLUSTER"
  exit "$rc"
}

# Waits until none of the given jobs is pending or running (at most $2 s).
wait_jobs_gone() {
  local jobs=$1 limit=$2
  for _ in $(seq 1 $((limit * 10))); do
    [ -z "$(squeue -h -j "$jobs" 2>/dev/null)" ] && return 0
    sleep 0.1
  done
  echo "jobs $jobs still queued after $limit s:" >&2
  squeue >&2
  return 1
}
