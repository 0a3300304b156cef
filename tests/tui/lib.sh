# Helpers for the tmux end-to-end tests of the explorer: a private tmux
# server per test (-L with a unique name, so parallel ctest runs do not
# collide), polling capture-pane for expected text instead of sleeping.
# Source it after setting VBIX.

# need TOOL: a missing tool skips the test (exit 77) on a developer's
# machine, but fails it when CI is set (.ci/run runs with CI=true), so a CI
# image without tmux or gnuplot cannot silently lose the end-to-end tests.
need() {
	command -v "$1" >/dev/null 2>&1 && return 0
	if [ -n "${CI:-}" ]; then
		echo "FAIL: $1 not installed, and CI is set: the end-to-end tests must run in CI"
		exit 1
	fi
	echo "SKIP: $1 not installed (CI unset, so skipping; apt-get install $1)"
	exit 77
}
need tmux

VBIX=$(realpath "$VBIX")
SOCK="vbix-$(basename "$0" .sh)-$$-${RANDOM}"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/vbix-tui-XXXXXX")
mkdir -p "$WORK/empty-path"
FAILS=0

# T ARGS...: tmux on this test's own server. kill-server waits until the
# server process has gone: it exits after the command returns, and a new
# session started meanwhile reaches the dying server and fails with "server
# exited unexpectedly" (seen on loaded machines).
T() {
	if [ "${1:-}" != kill-server ]; then
		tmux -L "$SOCK" "$@"
		return
	fi
	local pid rc=0 n=0
	pid=$(tmux -L "$SOCK" display-message -p '#{pid}' 2>/dev/null) || pid=""
	tmux -L "$SOCK" kill-server || rc=$?
	while [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null && [ $n -lt 500 ]; do
		sleep 0.02
		n=$((n + 1))
	done
	return $rc
}

cleanup() {
	T kill-server >/dev/null 2>&1
	rm -rf "$WORK"
}
trap cleanup EXIT

ms() { date +%s%3N; }

screen() { T capture-pane -p -t main 2>/dev/null; }

fail() {
	echo "FAIL: $*"
	echo "----- screen -----"
	screen
	echo "------------------"
	[ -s "$WORK/stderr" ] && { echo "----- stderr -----"; cat "$WORK/stderr"; }
	exit 1
}

ok() { echo "ok: $*"; }

# wait_for TEXT [SECONDS]: until TEXT is on the screen.
wait_for() {
	local text=$1 limit=$(( $(ms) + ${2:-10} * 1000 ))
	while ! screen | grep -qF -- "$text"; do
		[ "$(ms)" -gt "$limit" ] && fail "timed out waiting for '$text'"
		sleep 0.02
	done
}

# wait_gone TEXT [SECONDS]: until TEXT has left the screen.
wait_gone() {
	local text=$1 limit=$(( $(ms) + ${2:-10} * 1000 ))
	while screen | grep -qF -- "$text"; do
		[ "$(ms)" -gt "$limit" ] && fail "timed out waiting for '$text' to go"
		sleep 0.02
	done
}

# wait_file FILE [SECONDS]
wait_file() {
	local f=$1 limit=$(( $(ms) + ${2:-10} * 1000 ))
	while [ ! -s "$f" ]; do
		[ "$(ms)" -gt "$limit" ] && fail "timed out waiting for $f"
		sleep 0.02
	done
}

# row TEXT: the screen line holding TEXT.
row() { screen | grep -F -- "$1" | head -1; }

# start COLS LINES ENV... -- ARGS...: runs vbix tui in a new tmux server,
# in the directory $CWD (default $WORK); its exit status lands in
# $WORK/exit, its stderr in $WORK/stderr.
start() {
	local cols=$1 lines=$2
	shift 2
	local envs=()
	while [ $# -gt 0 ] && [ "$1" != "--" ]; do envs+=("$1"); shift; done
	[ "${1:-}" = "--" ] && shift
	local q=""
	for a in "$@"; do q+=" $(printf '%q' "$a")"; done
	local e=""
	for a in "${envs[@]}"; do e+=" $(printf '%q' "$a")"; done
	rm -f "$WORK/exit"
	T -f /dev/null new-session -d -s main -x "$cols" -y "$lines" \
		"cd $(printf '%q' "${CWD:-$WORK}") && env$e $(printf '%q' "$VBIX") tui$q 2>$(printf '%q' "$WORK/stderr"); echo \$? > $(printf '%q' "$WORK/exit"); exec sleep 600"
	T set-option -t main window-size manual >/dev/null 2>&1 || true
}

# keys KEY...: sends keys to the explorer.
keys() { T send-keys -t main "$@"; }

# wait_exit [SECONDS]: until vbix has exited; prints its status.
wait_exit() {
	wait_file "$WORK/exit" "${1:-10}"
	cat "$WORK/exit"
}
