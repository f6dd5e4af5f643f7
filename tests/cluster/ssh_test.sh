#!/usr/bin/env bash
# The ssh recipe of docs/workflows.md run for real: an sshd (Debian's openssh-server) started here
# on a free port of 127.0.0.1 with a throw-away host key and user key, its config, keys, pid file
# and log in the test's temporary directory; two "hosts" (node1, node2: two ssh aliases of that
# sshd) in an sshloginfile. A sweep of 40 runs is written as 4 chunks (scripts/sweep_gains.sh
# --chunks 4), run by `parallel --sshloginfile nodes.txt < chunks.txt`, collected with --no-run,
# and every CSV compared with a local `tiltsim batch` of the same runs. sshd is stopped and the
# directory removed on exit.
#   tests/cluster/ssh_test.sh TILTSIM [--require] [--measure]
# Needs root (it installs openssh-server if missing; sshd runs as root and needs /run/sshd, which
# it creates if missing and then removes); without it, or when the package cannot be installed,
# prints "skipped: needs root (...)" and exits 0, or fails with --require (.ci/run). --measure
# adds runs/s for one run per ssh job (jobs.txt) against the chunks.
set -uo pipefail
source "$(dirname "$0")/../support/lib.sh"
source "$(dirname "$0")/common.sh"
parse_args "$@"
need_root_and_packages "installs openssh-server, runs sshd" openssh-server iproute2 procps
command -v parallel >/dev/null || skip "needs GNU parallel (scripts/install_deps.sh)"
t_start=$(now)

# --- The sshd and its two logins ---------------------------------------------------------------
H="$WORK/ssh"
mkdir -p "$H" "$WORK/home"
chmod 700 "$H"
ssh-keygen -q -t ed25519 -N '' -C tiltsim-test-host -f "$H/host_key"
ssh-keygen -q -t ed25519 -N '' -C tiltsim-test-user -f "$H/user_key"
printf 'from="127.0.0.1",no-port-forwarding,no-agent-forwarding,no-X11-forwarding %s\n' \
  "$(cat "$H/user_key.pub")" >"$H/authorized_keys"
printf 'tiltsim-test-sshd %s\n' "$(cut -d' ' -f1,2 "$H/host_key.pub")" >"$H/known_hosts"
port=$(free_port) || fatal "no free port"
user="$(id -un)"
cat >"$H/sshd_config" <<EOF
ListenAddress 127.0.0.1
Port $port
HostKey $H/host_key
PidFile $H/sshd.pid
AuthorizedKeysFile $H/authorized_keys
AuthenticationMethods publickey
PasswordAuthentication no
KbdInteractiveAuthentication no
PermitRootLogin prohibit-password
AllowUsers $user
UsePAM no
# The key files live under /tmp (world-writable), which StrictModes refuses.
StrictModes no
AllowTcpForwarding no
AllowAgentForwarding no
X11Forwarding no
PermitTunnel no
MaxStartups 20:30:60
EOF
cat >"$H/ssh_config" <<EOF
Host node1 node2
  HostName 127.0.0.1
  Port $port
  User $user
  IdentityFile $H/user_key
  IdentitiesOnly yes
  HostKeyAlias tiltsim-test-sshd
  UserKnownHostsFile $H/known_hosts
  GlobalKnownHostsFile /dev/null
  StrictHostKeyChecking yes
  BatchMode yes
  ConnectTimeout 10
EOF
printf '1/node1\n1/node2\n' >"$H/nodes.txt"

made_run_sshd=0
sshd_pid=""
stop_sshd() {
  stop_pid sshd "$sshd_pid"
  [[ $made_run_sshd -eq 1 ]] && rmdir /run/sshd 2>/dev/null
  return 0
}
on_exit stop_sshd
# sshd's privilege separation directory (Debian's init script or systemd makes it at boot).
if [[ ! -d /run/sshd ]]; then
  mkdir -m 755 /run/sshd && made_run_sshd=1
fi
must "the sshd config is valid" /usr/sbin/sshd -t -f "$H/sshd_config"
/usr/sbin/sshd -D -f "$H/sshd_config" -E "$H/sshd.log" &
sshd_pid=$!
export PARALLEL_HOME="$WORK/home/.parallel"
ssh_cmd=(ssh -F "$H/ssh_config")
for ((i = 0; i < 100; i++)); do
  "${ssh_cmd[@]}" node1 true 2>/dev/null && break
  sleep 0.1
done
must "node1 answers over ssh" "${ssh_cmd[@]}" node1 true
must "node2 answers over ssh" "${ssh_cmd[@]}" node2 true
listening="$(ss -Htlnp 2>/dev/null | grep "pid=$sshd_pid," | awk '{print $4}' | tr '\n' ' ')"
check "sshd listens on 127.0.0.1:$port only ($listening)" [ "$listening" = "127.0.0.1:$port " ]

# run_parallel LIST JOBLOG: the list's lines over the two hosts, at most 300 s.
run_parallel() {
  run_waited env HOME="$WORK/home" timeout 300 parallel --will-cite --ssh "${ssh_cmd[*]}" \
    --sshloginfile "$H/nodes.txt" --joblog "$2" <"$1" >"$WORK/parallel.out" 2>&1
}

# --- The documented recipe: --chunks, parallel --sshloginfile, collect -------------------------
D="$WORK/sweeps/theta"
must "the sweep is written as 4 chunks" make_sweep "$D" --chunks 4
check "4 chunks of 10 runs" [ "$(wc -l <"$D/chunks.txt")" = 4 -a "$(cat "$D"/chunks/*.txt | wc -l)" = $SWEEP_RUNS ]
t0=$(now)
check "parallel --sshloginfile runs the 4 chunks" run_parallel "$D/chunks.txt" "$H/chunks.joblog"
t_chunks=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }')
check "... each with exit code 0" \
  awk -F'\t' 'NR > 1 { n++; if ($7 != 0) bad = 1 } END { exit bad || n != 4 }' "$H/chunks.joblog"
check "... on both hosts" [ "$(awk -F'\t' 'NR > 1 { print $2 }' "$H/chunks.joblog" | sort -u | tr '\n' ' ')" = "node1 node2 " ]
check "sshd accepted the logins by key" grep -q "Accepted publickey for $user from 127.0.0.1" "$H/sshd.log"
collect_and_compare "$D"

# --- Figures (--measure) -----------------------------------------------------------------------
if [[ $MEASURE -eq 1 ]]; then
  P="$WORK/sweeps/per_run"
  check "the sweep as one run per ssh job (jobs.txt)" make_sweep "$P" --no-run
  t0=$(now)
  check "parallel --sshloginfile runs the 40 jobs.txt lines" run_parallel "$P/jobs.txt" "$H/per_run.joblog"
  t_per_run=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }')
  make_sweep "$P" --no-run
  check_same_outputs "$P" "$WORK/local"
  echo "measure: $SWEEP_RUNS runs, one per ssh job (jobs.txt), 2 hosts x 1 slot: $t_per_run s = $(rate $SWEEP_RUNS "$t_per_run") runs/s"
  echo "measure: $SWEEP_RUNS runs in 4 chunks over ssh, 2 hosts x 1 slot: $t_chunks s = $(rate $SWEEP_RUNS "$t_chunks") runs/s"
  echo "measure: $SWEEP_RUNS runs, one local tiltsim batch -j $(nproc): $t_local s = $(rate $SWEEP_RUNS "$t_local") runs/s"
fi

echo "ssh_test: $(awk -v a="$t_start" -v b="$(now)" 'BEGIN { printf "%.0f", b - a }') s with sshd up"
finish
