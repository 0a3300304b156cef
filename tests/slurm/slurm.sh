#!/usr/bin/env bash
# A real single-node Slurm cluster from Debian's packages (munged,
# slurmctld, slurmd), configured and started under a temporary directory
# and stopped after, even when the test fails: scripts/cluster/sweep.sbatch
# as a 4-task job array, its shards merged and compared byte for byte with
# the sweep run here. Never skipped: without the packages (./setup.sh
# installs them) or when a daemon does not come up, it fails.
#   slurm.sh path/to/vbix SOURCE_DIR
set -uo pipefail
VBIX=$(realpath "${1:?usage: $0 path/to/vbix SOURCE_DIR}")
SRC=$(realpath "${2:?usage: $0 path/to/vbix SOURCE_DIR}")
pass=0
fail=0
ok() {
	local what=$1
	shift
	if "$@"; then
		pass=$((pass + 1))
	else
		fail=$((fail + 1))
		echo "FAIL: $what" >&2
	fi
}
# give_up WHY: fail now, with the daemons' logs
give_up() {
	echo "FAIL: $1" >&2
	for log in "$tmp"/*.log; do
		[ -f "$log" ] && { echo "---- $log (last lines)" >&2; tail -n 15 "$log" >&2; }
	done
	exit 1
}

tmp=$(mktemp -d /tmp/vbix-slurm.XXXXXX) || exit 1
# stop what was started, by its pid file, whatever happens
stop_daemons() {
	local d pid pids=() t0
	t0=$(date +%s%N)
	for d in slurmd slurmctld munged; do
		pid=$(cat "$tmp/$d.pid" 2>/dev/null) && kill -TERM "$pid" 2>/dev/null && pids+=("$pid")
	done
	for pid in "${pids[@]}"; do
		for _ in $(seq 100); do
			kill -0 "$pid" 2>/dev/null || break
			sleep 0.1
		done
		kill -KILL "$pid" 2>/dev/null && echo "process $pid did not stop on SIGTERM in 10 s: killed" >&2
	done
	[ ${#pids[@]} -eq 0 ] || echo "${#pids[@]} daemons stopped in $((($(date +%s%N) - t0) / 1000000)) ms"
	rm -rf "$tmp"
}
trap stop_daemons EXIT

missing=()
for tool in munged /usr/sbin/mungekey slurmctld slurmd sbatch squeue scontrol sinfo; do
	command -v "$tool" >/dev/null || missing+=("$tool")
done
[ ${#missing[@]} -eq 0 ] ||
	give_up "missing ${missing[*]}: apt-get install slurmctld slurmd slurm-client munge (./setup.sh does)"

# ---- munge: a key of our own, its socket under $tmp
chmod 711 "$tmp" # the socket must be reachable
/usr/sbin/mungekey --create --keyfile="$tmp/munge.key" || give_up "mungekey could not create a key"
munged --socket="$tmp/munge.socket" --key-file="$tmp/munge.key" --pid-file="$tmp/munged.pid" \
	--log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed" -f || give_up "munged did not start"
for _ in $(seq 50); do [ -S "$tmp/munge.socket" ] && break; sleep 0.1; done
munge -n -S "$tmp/munge.socket" | unmunge -S "$tmp/munge.socket" >/dev/null || give_up "munge does not work"

# ---- Slurm: two free ports, the node by its real name
listening() {
	awk -v p="$(printf ':%04X' "$1")" '$4 == "0A" && substr($2, length($2) - 4) == p { f = 1 } END { exit !f }' \
		/proc/net/tcp /proc/net/tcp6 2>/dev/null
}
port=$((20000 + ($$ * 7 + RANDOM) % 30000))
while listening $port || listening $((port + 1)); do port=$((port + 2)); done
host=$(hostname -s)
user=$(id -un)
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/work"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=vbixtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$port
SlurmdPort=$((port + 1))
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
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=vbix Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
started=$(date +%s%N)
slurmctld -f "$SLURM_CONF" || give_up "slurmctld did not start"
slurmd -f "$SLURM_CONF" || give_up "slurmd did not start"
state=
for _ in $(seq 100); do
	state=$(sinfo -h -n "$host" -o %t 2>/dev/null)
	[ "$state" = idle ] && break
	sleep 0.2
done
[ "$state" = idle ] || give_up "the node is not idle after 20 s (state '$state')"
echo "slurm up in $((($(date +%s%N) - started) / 1000000)) ms on $host, ports $port-$((port + 1))"

# ---- the sweep as a 4-task array, merged, against the sweep run here
A=(--set sim.modes=3 --vary crack.depth=0:0.3:0.1 --vary vehicle.v0=20:30:2.5 --vary tmd.mu=0,0.02)
cd "$tmp/work" || give_up "no work directory"
"$VBIX" sweep "${A[@]}" --csv direct.csv || give_up "the direct sweep failed"
"$VBIX" sweep "${A[@]}" --json >direct.json || give_up "the direct sweep failed"
submitted=$(date +%s%N)
job=$(VBIX=$VBIX sbatch --parsable --array=0-3 --chdir="$tmp/work" --output="$tmp/work/task-%a.log" \
	"$SRC/scripts/cluster/sweep.sbatch" "${A[@]}" 2>sbatch.err)
ok "sbatch --array=0-3 gave a job id ($job$(cat sbatch.err))" grep -Eq '^[0-9]+$' <<<"$job"
# until the array has left the queue (sbatch --wait polls every few seconds)
for _ in $(seq 600); do
	[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
	sleep 0.2
done
echo "array done in $((($(date +%s%N) - submitted) / 1000000)) ms"
info=$(scontrol show job "$job" 2>/dev/null)
states=$(grep -o 'JobState=[A-Z]*' <<<"$info" | sort | uniq -c | tr -s ' ')
codes=$(grep -o ' ExitCode=[0-9:]*' <<<"$info" | sort | uniq -c | tr -s ' ')
ok "4 array tasks COMPLETED ($states)" test "$states" = " 4 JobState=COMPLETED"
ok "4 exit codes 0 ($codes)" test "$codes" = " 4 ExitCode=0:0"
for k in 0 1 2 3; do
	ok "task $k wrote shard $k/4" grep -q "\"rows\": 40, \"shard\": \\[$k, 4\\]" "shards/part-$k.jsonl"
	ok "shard $k/4 has its 10 rows" test "$(wc -l <"shards/part-$k.jsonl")" -eq 11
done
"$VBIX" merge shards/part-*.jsonl --csv merged.csv
ok "merge exits 0" test $? -eq 0
ok "merged CSV = the direct sweep's, byte for byte" cmp direct.csv merged.csv
"$VBIX" merge shards/part-*.jsonl --json >merged.json
ok "merged JSON = the direct sweep's, byte for byte" cmp direct.json merged.json
[ "$fail" -eq 0 ] || give_up "$fail checks failed (task logs: $(cat task-*.log 2>/dev/null | head -c 600))"
echo "$pass passed, $fail failed"
