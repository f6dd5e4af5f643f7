#!/usr/bin/env bash
# The Slurm recipe of docs/workflows.md run for real, on a single-node cluster started here:
# munged, slurmctld and slurmd (Debian's slurm-wlm 22.05 and munge), localhost only (127.0.0.1,
# two free ports above 20000), with their own key, sockets, config (SLURM_CONF), state, spool and
# logs in the test's temporary directory; no cgroups, no accounting. A sweep of 40 runs is written
# as 4 chunks (scripts/sweep_gains.sh --chunks 4), submitted as the job array of the documented
# sbatch script (taken from docs/workflows.md itself), waited for (bounded), collected with
# --no-run, and every CSV compared with a local `tiltsim batch` of the same runs. Every daemon
# is stopped and the directory removed on exit.
#   tests/cluster/slurm_test.sh TILTSIM [--require] [--measure]
# Needs root (it installs the packages if missing and runs the daemons as root); without it, or
# when the packages cannot be installed, prints "skipped: needs root (...)" and exits 0, or fails
# with --require (.ci/run). --measure adds the figures of docs/workflows.md: the per-task overhead
# (20 array tasks of `true` against 20 `true` started directly) and runs/s for one run per array
# task against the chunks and a local batch.
set -uo pipefail
source "$(dirname "$0")/../support/lib.sh"
source "$(dirname "$0")/common.sh"
parse_args "$@"
need_root_and_packages "installs slurm-wlm and munge, runs munged, slurmctld and slurmd" \
  slurm-wlm munge iproute2 procps
t_start=$(now)

# --- The cluster -------------------------------------------------------------------------------
C="$WORK/cluster"
mkdir -p "$C/etc" "$C/run" "$C/log" "$C/state" "$C/spool"
# munged wants its socket's directories searchable by all, and its key readable by it only.
chmod 711 "$WORK" "$C"
chmod 755 "$C/run"
chmod 700 "$C/etc"
dd if=/dev/urandom of="$C/etc/munge.key" bs=1024 count=1 status=none
chmod 600 "$C/etc/munge.key"
munge_socket="$C/run/munge.socket"
ctld_port=$(free_port) && slurmd_port=$(free_port) && [[ $ctld_port != "$slurmd_port" ]] ||
  fatal "no two free ports"
export SLURM_CONF="$C/etc/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=tiltsimtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
CommunicationParameters=NoInAddrAny,NoCtldInAddrAny
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$C/state
SlurmdSpoolDir=$C/spool
SlurmctldPidFile=$C/run/slurmctld.pid
SlurmdPidFile=$C/run/slurmd.pid
SlurmctldLogFile=$C/log/slurmctld.log
SlurmdLogFile=$C/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
# Run inside a Slurm job, the test still talks to its own cluster only.
for v in $(compgen -e); do [[ "$v" == SLURM_* && "$v" != SLURM_CONF ]] && unset "$v"; done

munged_pid="" ctld_pid="" slurmd_pid=""
stop_cluster() {
  # Jobs first (a timeout leaves some), then the daemons in reverse order of their start.
  if [[ -n "$ctld_pid" ]] && alive "$ctld_pid"; then
    scancel --quiet --user=root 2>/dev/null
    for ((i = 0; i < 100; i++)); do
      [[ -z "$(squeue -h -o %i 2>/dev/null)" ]] && break
      sleep 0.2
    done
  fi
  stop_pid slurmd "$slurmd_pid"
  stop_pid slurmctld "$ctld_pid"
  stop_pid munged "$munged_pid"
}
on_exit stop_cluster

munged -F --socket="$munge_socket" --key-file="$C/etc/munge.key" --pid-file="$C/run/munged.pid" \
  --seed-file="$C/etc/munged.seed" --log-file="$C/log/munged.log" >"$C/log/munged.out" 2>&1 &
munged_pid=$!
for ((i = 0; i < 100; i++)); do [[ -S "$munge_socket" ]] && break; sleep 0.1; done
must "munged answers on its own socket" \
  bash -c "munge -n -S '$munge_socket' | unmunge -S '$munge_socket' >/dev/null || { cat '$C/log/munged.out'; false; }"

slurmctld -D -i >"$C/log/slurmctld.out" 2>&1 &
ctld_pid=$!
slurmd -D -N localhost >"$C/log/slurmd.out" 2>&1 &
slurmd_pid=$!
for ((i = 0; i < 300; i++)); do
  [[ "$(sinfo -h -N -o %t 2>/dev/null)" == idle ]] && break
  sleep 0.1
done
node_idle() {
  [[ "$(sinfo -h -N -o %t 2>/dev/null)" == idle ]] && return 0
  sinfo; tail -n 5 "$C/log/slurmctld.out" "$C/log/slurmd.out"
  return 1
}
must "the node is up and idle" node_idle
listening="$(ss -Htlnp 2>/dev/null | grep -E "pid=($ctld_pid|$slurmd_pid)," | awk '{print $4}' | sort | tr '\n' ' ')"
check "slurmctld and slurmd listen on 127.0.0.1 only ($listening)" \
  [ "$listening" = "$(printf '127.0.0.1:%s\n' "$ctld_port" "$slurmd_port" | sort | tr '\n' ' ')" ]

# wait_job JOBID SECONDS: until no task of the job is pending or running (at most SECONDS).
wait_job() {
  local deadline=$((SECONDS + $2))
  while [[ $SECONDS -lt $deadline ]]; do
    [[ -z "$(squeue -h -j "$1" -o %i 2>/dev/null)" ]] && return 0
    sleep 0.2
  done
  echo "note: job $1 still queued or running after $2 s: $(squeue -j "$1" 2>&1 | tail -n 3)" >&2
  return 1
}
# tasks_ok JOBID N: all N array tasks of the job COMPLETED with exit code 0.
tasks_ok() {
  local info
  info="$(scontrol show job "$1" 2>/dev/null)"
  [[ "$(grep -c 'JobState=COMPLETED' <<<"$info")" == "$2" && "$(grep -c 'ExitCode=0:0' <<<"$info")" == "$2" ]]
}

# --- The documented recipe: --chunks, the sbatch script, collect -------------------------------
D="$WORK/sweeps/theta"
must "the sweep is written as 4 chunks" make_sweep "$D" --chunks 4
check "4 chunks of 10 runs" [ "$(wc -l <"$D/chunks.txt")" = 4 -a "$(cat "$D"/chunks/*.txt | wc -l)" = $SWEEP_RUNS ]
mkdir -p "$WORK/submit"
awk '/^cat > sweep_chunks.sbatch <<.EOF.$/ { f = 1; next } /^EOF$/ { f = 0 } f' \
  "$ROOT/docs/workflows.md" >"$WORK/submit/sweep_chunks.sbatch"
must "docs/workflows.md holds the sbatch script" grep -q '^#SBATCH ' "$WORK/submit/sweep_chunks.sbatch"
t0=$(now)
jid=$(cd "$WORK/submit" && sbatch --parsable --array=1-"$(wc -l <"$D/chunks.txt")" sweep_chunks.sbatch "$D")
must "sbatch accepted the array (job $jid)" [ -n "$jid" ]
check "the array ends within 300 s" wait_job "$jid" 300
t_chunks=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')
check "its 4 tasks completed with exit code 0" tasks_ok "$jid" 4
check "each task wrote its output file" [ "$(ls "$WORK"/submit/slurm-"$jid"_*.out | wc -l)" = 4 ]
collect_and_compare "$D"

# --- Figures (--measure) -----------------------------------------------------------------------
if [[ $MEASURE -eq 1 ]]; then
  t0=$(now)
  jid=$(cd "$WORK/submit" && sbatch --parsable --array=1-20 --output=/dev/null --wrap true)
  check "20 empty array tasks end" wait_job "$jid" 300
  t_empty=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')
  check "... completed" tasks_ok "$jid" 20
  t0=$(now)
  for ((i = 0; i < 20; i++)); do bash -c true; done
  t_direct=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.3f", b - a }')

  P="$WORK/sweeps/per_run"
  check "the sweep as one run per array task (jobs.txt)" make_sweep "$P" --no-run
  t0=$(now)
  jid=$(cd "$WORK/submit" && sbatch --parsable --array=1-$SWEEP_RUNS --output=/dev/null \
          --wrap "sed -n \"\${SLURM_ARRAY_TASK_ID}p\" '$P/jobs.txt' | bash")
  check "the 40 one-run tasks end" wait_job "$jid" 600
  t_per_run=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')
  check "... completed" tasks_ok "$jid" $SWEEP_RUNS
  make_sweep "$P" --no-run
  check_same_outputs "$P" "$WORK/local"

  cpus=$(nproc)
  echo "measure: node: $cpus CPUs; slurm-wlm $(slurmctld -V | awk '{print $2}'), default SchedulerParameters"
  echo "measure: 20 array tasks of 'true': $t_empty s from sbatch to the last end" \
       "($(awk -v t="$t_empty" 'BEGIN { printf "%.2f", t / 20 }') s per task," \
       "$(awk -v t="$t_empty" -v c="$cpus" 'BEGIN { printf "%.1f", t / 20 * c }') s per task per CPU);" \
       "20 'bash -c true' directly: $t_direct s"
  echo "measure: $SWEEP_RUNS runs, one per array task: $t_per_run s = $(rate $SWEEP_RUNS "$t_per_run") runs/s"
  echo "measure: $SWEEP_RUNS runs in 4 chunks (4 array tasks): $t_chunks s = $(rate $SWEEP_RUNS "$t_chunks") runs/s"
  echo "measure: $SWEEP_RUNS runs, one local tiltsim batch -j $cpus: $t_local s = $(rate $SWEEP_RUNS "$t_local") runs/s"
fi

echo "slurm_test: $(awk -v a="$t_start" -v b="$(now)" 'BEGIN { printf "%.0f", b - a }') s with the cluster up"
finish
