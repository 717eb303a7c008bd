#!/usr/bin/env bash
# Starts a single-node Slurm cluster on localhost (munged, slurmctld, slurmd) under a temporary
# folder, for tests. Source it, then call slurm_start; slurm_stop runs on exit.
# Facts from shared/SLURM.md: SLURM_CONF must always be set (otherwise the clients look up a
# controller by DNS); the munge socket folder must be mode 0755; the hostname is not
# "localhost", hence slurmd -N localhost.

slurm_start() {
  SLURM_TMP=$(mktemp -d /tmp/neurohex-slurm.XXXXXX)
  chmod 0755 "$SLURM_TMP"
  mkdir -p "$SLURM_TMP"/{munge,state,spool,log}
  chmod 0755 "$SLURM_TMP/munge"
  export SLURM_CONF="$SLURM_TMP/slurm.conf"
  /usr/sbin/mungekey --create --keyfile="$SLURM_TMP/munge/munge.key" >/dev/null 2>&1
  chmod 0400 "$SLURM_TMP/munge/munge.key"
  /usr/sbin/munged --foreground --key-file="$SLURM_TMP/munge/munge.key" \
    --socket="$SLURM_TMP/munge/munge.socket" --log-file="$SLURM_TMP/log/munged.log" \
    --pid-file="$SLURM_TMP/munge/munged.pid" --seed-file="$SLURM_TMP/munge/munge.seed" \
    --force >/dev/null 2>&1 &
  MUNGED_PID=$!
  cat >"$SLURM_CONF" <<CONF
ClusterName=neurohex-test
SlurmctldHost=localhost
SlurmctldPort=${SLURMCTLD_PORT:-16817}
SlurmdPort=${SLURMD_PORT:-16818}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SLURM_TMP/munge/munge.socket
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=$SLURM_TMP/state
SlurmdSpoolDir=$SLURM_TMP/spool
SlurmctldPidFile=$SLURM_TMP/slurmctld.pid
SlurmdPidFile=$SLURM_TMP/slurmd.pid
SlurmctldLogFile=$SLURM_TMP/log/slurmctld.log
SlurmdLogFile=$SLURM_TMP/log/slurmd.log
ReturnToService=2
MpiDefault=none
SchedulerParameters=batch_sched_delay=0
MinJobAge=4
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES State=UP MaxTime=INFINITE
CONF
  for _ in $(seq 50); do [ -S "$SLURM_TMP/munge/munge.socket" ] && break; sleep 0.1; done
  slurmctld -D -f "$SLURM_CONF" >"$SLURM_TMP/log/slurmctld.out" 2>&1 &
  SLURMCTLD_PID=$!
  slurmd -D -N localhost -f "$SLURM_CONF" >"$SLURM_TMP/log/slurmd.out" 2>&1 &
  SLURMD_PID=$!
  trap slurm_stop EXIT
  for _ in $(seq 100); do
    [ "$(sinfo -h -n localhost -o %T 2>/dev/null)" = "idle" ] && return 0
    sleep 0.2
  done
  echo "slurm did not become idle; logs in $SLURM_TMP/log" >&2
  tail -n 20 "$SLURM_TMP"/log/* >&2 || true
  return 1
}

slurm_stop() {
  if [ -n "${SLURM_CONF:-}" ]; then
    scancel --user=root >/dev/null 2>&1 || true
    for _ in $(seq 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
    scontrol shutdown >/dev/null 2>&1 || true
  fi
  for pid in ${SLURMD_PID:-} ${SLURMCTLD_PID:-} ${MUNGED_PID:-}; do
    kill "$pid" >/dev/null 2>&1 || true
    wait "$pid" 2>/dev/null || true
  done
  [ -n "${SLURM_TMP:-}" ] && rm -rf "$SLURM_TMP"
  SLURM_TMP=""
}
