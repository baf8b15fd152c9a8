# shellcheck shell=bash
# A real single-node Slurm (Debian's slurm-wlm 22.05 and munge), started by hand and stopped after, for the engine
# tests. Source it, then:
#   slurm_start DIR   # munged, slurmctld and slurmd with everything (key, socket, config, state, logs) under DIR;
#                     # exports SLURM_CONF so sbatch/sinfo/squeue talk to this cluster; waits for the node idle
#   slurm_stop        # stops every daemon slurm_start started, by its pid (safe to call twice, or from a trap)
# DIR's parent folders must be open to the munge user (o+x). Nothing outside DIR is written: a private munge key and socket (a munged already running on the machine is left
# alone), ports away from Slurm's defaults (SLURM_TEST_PORTS, default 16817/16818). Needs root (slurmd runs jobs as
# their submitter, munged runs as the munge user) and the packages slurm-wlm and munge (scripts/setup.sh).

slurm_started_pids=()

slurm_fail() {
  echo "single-node Slurm: $*" >&2
  local log
  for log in "$slurm_dir"/log/*.log; do
    [ -s "$log" ] && { echo "--- last lines of $log" >&2; tail -n 15 "$log" >&2; }
  done
  return 1
}

# Waits up to $1 seconds for the command "${@:2}" to succeed.
slurm_wait_for() {
  local seconds=$1; shift
  local deadline=$((SECONDS + seconds))
  until "$@" >/dev/null 2>&1; do
    [ $SECONDS -lt $deadline ] || return 1
    sleep 0.2
  done
}

slurm_pid_of() { [ -s "$1" ] && cat "$1"; }

slurm_start() {
  slurm_dir=$1
  local ports=${SLURM_TEST_PORTS:-16817/16818}
  local host cpus
  host=$(hostname -s)
  cpus=$(nproc)
  [ "$(id -u)" -eq 0 ] || { echo "single-node Slurm: needs root (slurmd starts jobs as their user)" >&2; return 1; }
  local tool
  for tool in munged mungekey slurmctld slurmd sbatch sinfo; do
    command -v "$tool" >/dev/null || PATH="$PATH:/usr/sbin" command -v "$tool" >/dev/null ||
      { echo "single-node Slurm: '$tool' is missing (install slurm-wlm and munge: bash scripts/setup.sh)" >&2; return 1; }
  done
  export PATH="$PATH:/usr/sbin"
  local port
  for port in ${ports%/*} ${ports#*/}; do   # a Slurm (or anything) already there would take our messages
    if (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      slurm_fail "port $port is in use (choose others with SLURM_TEST_PORTS=CTLD/SLURMD)"
      return 1
    fi
  done

  # munged runs as the munge user and checks that its key and socket folders are its own and not open to others.
  mkdir -p "$slurm_dir"/{munge,state,spool,log}
  chmod 755 "$slurm_dir"
  su -s /bin/sh munge -c "test -x '$slurm_dir'" ||
    slurm_fail "the munge user cannot reach $slurm_dir (its parent folders need o+x, e.g. chmod 755 on a mktemp -d)" ||
    return 1
  chown munge:munge "$slurm_dir/munge"
  chmod 700 "$slurm_dir/munge"
  mkdir -p "$slurm_dir/munge-socket"
  chown munge:munge "$slurm_dir/munge-socket"
  chmod 755 "$slurm_dir/munge-socket"
  local socket=$slurm_dir/munge-socket/munge.socket
  su -s /bin/sh munge -c "mungekey --create --keyfile '$slurm_dir/munge/munge.key'" ||
    slurm_fail "mungekey could not write a key in $slurm_dir/munge" || return 1
  su -s /bin/sh munge -c "munged --key-file='$slurm_dir/munge/munge.key' --socket='$socket' \
      --pid-file='$slurm_dir/munge/munged.pid' --log-file='$slurm_dir/munge/munged.log' \
      --seed-file='$slurm_dir/munge/munged.seed'" ||
    { cp "$slurm_dir/munge/munged.log" "$slurm_dir/log/munged.log" 2>/dev/null; slurm_fail "munged did not start"; return 1; }
  slurm_started_pids+=("$(slurm_pid_of "$slurm_dir/munge/munged.pid")")
  munge --socket="$socket" -n | unmunge --socket="$socket" >/dev/null ||
    slurm_fail "munge credentials do not round-trip through $socket" || return 1

  export SLURM_CONF=$slurm_dir/slurm.conf
  cat >"$SLURM_CONF" <<EOF
# Written by tests/engine/single-node-slurm.sh for one test run; everything lives under $slurm_dir.
ClusterName=keypose-test
# The loopback address, so that the test does not depend on the host name resolving.
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmctldPort=${ports%/*}
SlurmdPort=${ports#*/}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SchedulerType=sched/backfill
StateSaveLocation=$slurm_dir/state
SlurmdSpoolDir=$slurm_dir/spool
SlurmctldPidFile=$slurm_dir/slurmctld.pid
SlurmdPidFile=$slurm_dir/slurmd.pid
SlurmctldLogFile=$slurm_dir/log/slurmctld.log
SlurmdLogFile=$slurm_dir/log/slurmd.log
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  # -i: ignore state a previous run might have left (there is none: the state folder is new).
  slurmctld -i -f "$SLURM_CONF" || slurm_fail "slurmctld did not start" || return 1
  slurm_wait_for 10 test -s "$slurm_dir/slurmctld.pid" || slurm_fail "slurmctld wrote no pid file" || return 1
  slurm_started_pids+=("$(slurm_pid_of "$slurm_dir/slurmctld.pid")")
  slurmd -f "$SLURM_CONF" || slurm_fail "slurmd did not start" || return 1
  slurm_wait_for 10 test -s "$slurm_dir/slurmd.pid" || slurm_fail "slurmd wrote no pid file" || return 1
  slurm_started_pids+=("$(slurm_pid_of "$slurm_dir/slurmd.pid")")

  slurm_wait_for 30 slurm_node_idle "$host" ||
    slurm_fail "node $host is not idle after 30 s (sinfo: $(sinfo -h -n "$host" -o %T 2>&1))" || return 1
}

slurm_node_idle() { [ "$(sinfo -h -n "$1" -o %T 2>/dev/null)" = idle ]; }

slurm_stop() {
  local pid i
  for ((i = ${#slurm_started_pids[@]} - 1; i >= 0; i--)); do   # slurmd, slurmctld, then munged
    pid=${slurm_started_pids[i]}
    [ -n "$pid" ] && kill "$pid" 2>/dev/null
  done
  for pid in "${slurm_started_pids[@]}"; do
    [ -n "$pid" ] || continue
    local deadline=$((SECONDS + 10))
    while kill -0 "$pid" 2>/dev/null && [ $SECONDS -lt $deadline ]; do sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null
  done
  slurm_started_pids=()
}
