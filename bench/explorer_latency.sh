#!/usr/bin/env bash
# Key press to new numbers in the explorer (issue 10: "under 20 ms median at
# 120x40"). Starts the built explorer (build/vbix tui, the default preset
# unless told otherwise) in a private tmux server at 120x40 with
# VBIX_TUI_TRACE set, presses N parameter-changing keys (crack depth, speed,
# TMD mass ratio, crack location: + then - on each, so the case stays near
# the preset), each once the explorer is idle again (the previous key's
# numbers and plot are on screen) plus a pause, quits, reads the trace
# (tui/trace.h) and prints the median and the 90th percentile of the time
# from the key read to the first frame that shows the new case's numbers
# (peaks without and with the TMD, control %: one vbix_run computes both),
# with its parts, and the later background parts separately.
#
#   bench/explorer_latency.sh [-n N] [-p PAUSE_MS] [-b BUILD_DIR] [-s COLSxLINES]
#                             [-i MS] [--rows "0 2 4 1"] [--envelope] [--keep TRACE] [-- VBIX_TUI_ARGS...]
#
#   -n N         key presses measured (default 30)
#   -p PAUSE_MS  pause after the explorer is idle, before the next key (default 300)
#   -i MS        instead, a key every MS ms whether or not the explorer is idle
#                (typing): a key that comes while the loop renders a plot
#                waits to be read, which only the tmux send-keys rows show
#                (beside their idle figure: tmux's own delivery time)
#   -b DIR       the build directory holding vbix (default build/ of this tree)
#   -s WxH       terminal size (default 120x40)
#   --rows LIST  the front parameters stepped, by row: 0 crack depth, 1 crack
#                location, 2 speed, 3 acceleration, 4 TMD mass ratio (default
#                "0 2 4 1"; "0 2 1" with -- --set tmd.mu=0 keeps every case
#                without a TMD)
#   --envelope   measure in the moment envelope view (v v v first): the
#                envelope runs on a worker after each change
#   --keep FILE  keep the trace in FILE
#   -- ARGS      passed to vbix tui, e.g. -- truck2, -- --set tmd.mu=0 (no TMD
#                case), -- --set road.class=C (a rough road: the seed average
#                on a worker after each change)
#
# Percentiles: linear interpolation between the order statistics (type 7,
# as vbix stats). Exit status 0, or 1 when the explorer could not be driven.
set -uo pipefail
export LC_ALL=C # EPOCHREALTIME and awk with a '.'
ROOT=$(cd "$(dirname "$0")/.." && pwd) || exit 1

N=30 PAUSE=300 INTERVAL=0 BUILD=$ROOT/build SIZE=120x40 ENVELOPE=0 KEEP="" ROWLIST="0 2 4 1"
while [ $# -gt 0 ]; do
	case $1 in
	-n) N=$2; shift 2 ;;
	-p) PAUSE=$2; shift 2 ;;
	-i) INTERVAL=$2; shift 2 ;;
	-b) BUILD=$2; shift 2 ;;
	-s) SIZE=$2; shift 2 ;;
	--envelope) ENVELOPE=1; shift ;;
	--rows) ROWLIST=$2; shift 2 ;;
	--keep) KEEP=$2; shift 2 ;;
	--) shift; break ;;
	-h | --help) sed -n '2,/^set -uo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
	*) echo "explorer_latency: unknown option $1 (see --help)" >&2; exit 2 ;;
	esac
done
ARGS=("$@")
read -ra ROWS <<<"$ROWLIST"
for row in "${ROWS[@]}"; do
	case $row in [0-4]) ;; *) echo "explorer_latency: --rows takes rows 0..4, not '$row'" >&2; exit 2 ;; esac
done
[ ${#ROWS[@]} -gt 0 ] || { echo "explorer_latency: --rows is empty" >&2; exit 2; }
COLS=${SIZE%x*} LINES_=${SIZE#*x}
VBIX=$(realpath "$BUILD/vbix" 2>/dev/null) || { echo "explorer_latency: no $BUILD/vbix (run ./setup.sh)" >&2; exit 1; }
[ -n "$KEEP" ] && KEEP=$(realpath -m "$KEEP")
cd "$ROOT" || exit 1
command -v tmux >/dev/null || { echo "explorer_latency: needs tmux" >&2; exit 1; }

WORK=$(mktemp -d "${TMPDIR:-/tmp}/vbix-latency-XXXXXX")
SOCK="vbix-latency-$$-$RANDOM"
TRACE=$WORK/trace SENT=$WORK/sent
T() { tmux -L "$SOCK" "$@"; }
cleanup() {
	T kill-server >/dev/null 2>&1
	[ -n "$KEEP" ] && [ -f "$TRACE" ] && cp "$TRACE" "$KEEP"
	rm -rf "$WORK"
}
trap cleanup EXIT
die() {
	echo "explorer_latency: $*" >&2
	echo "--- screen ---" >&2
	T capture-pane -p -t main >&2 2>/dev/null
	[ -s "$WORK/stderr" ] && { echo "--- stderr ---" >&2; cat "$WORK/stderr" >&2; }
	exit 1
}

# wall-clock milliseconds, without a process (the explorer shares the cores)
now_ms() { local t=${EPOCHREALTIME/./}; NOW=$((t / 1000)); }

# until a line of the trace matches the awk condition COND, or SECONDS pass;
# polled every 50 ms so that the polling takes little from the explorer
wait_trace() {
	local cond=$1
	now_ms
	local limit=$((NOW + ${2:-10} * 1000))
	until [ -f "$TRACE" ] && awk "$cond { found = 1 } END { exit !found }" "$TRACE"; do
		now_ms
		[ "$NOW" -gt "$limit" ] && return 1
		sleep 0.05
	done
}

q=""
for a in "${ARGS[@]}"; do q+=" $(printf '%q' "$a")"; done
T -f /dev/null new-session -d -s main -x "$COLS" -y "$LINES_" \
	"env TERM=xterm VBIX_TUI_TRACE=$(printf '%q' "$TRACE") $(printf '%q' "$VBIX") tui$q 2>$(printf '%q' "$WORK/stderr"); echo \$? > $(printf '%q' "$WORK/exit"); exec sleep 600" ||
	die "cannot start tmux"
T set-option -t main window-size manual >/dev/null 2>&1 || true

wait_trace '$2 == "plot" || $2 == "envelope" || $2 == "sweep"' 20 || die "no first frame"
awk -v c="$COLS" -v l="$LINES_" '$2 == "start" { for (i = 4; i <= NF; i++) { split($i, kv, "="); f[kv[1]] = kv[2] }
	ok = f["cols"] == c && f["lines"] == l } END { exit !ok }' "$TRACE" ||
	die "the explorer did not start at ${COLS}x${LINES_}: $(grep ' start ' "$TRACE")"
sleep 1 # the start's own background parts (a seed average) settle

# the kind of plot event each case ends with, and whether a seed average follows
PLOT_EV=plot
if [ "$ENVELOPE" = 1 ]; then
	T send-keys -t main v v v
	wait_trace '$2 == "envelope"' 20 || die "no envelope view"
	PLOT_EV=envelope
	sleep 0.5
fi
SEEDS=0
grep -q ' seeds ' "$TRACE" && SEEDS=1

# the key plan: front parameter (its row), then + and - on it
sel=0 sent=0 serial=$(awk '$2 == "start" { print $3 }' "$TRACE") misses=0
: >"$SENT"
while [ "$sent" -lt "$N" ]; do
	for ((i = 0; i < ${#ROWS[@]} && sent < N; i++)); do
		row=${ROWS[$i]}
		while [ "$sel" -lt "$row" ]; do T send-keys -t main j; sel=$((sel + 1)); done
		while [ "$sel" -gt "$row" ]; do T send-keys -t main k; sel=$((sel - 1)); done
		sleep 0.1
		for key in + -; do
			[ "$sent" -ge "$N" ] && break
			if [ "$INTERVAL" -gt 0 ]; then
				echo "$EPOCHREALTIME $key $row" >>"$SENT"
				T send-keys -t main "$key"
				sent=$((sent + 1))
				sleep "$(awk -v p="$INTERVAL" 'BEGIN { printf "%.3f", p / 1000 }')"
				continue
			fi
			sleep "$(awk -v p="$PAUSE" 'BEGIN { printf "%.3f", p / 1000 }')"
			nkeys=$(grep -c ' key ' "$TRACE")
			echo "$EPOCHREALTIME $key $row" >>"$SENT"
			T send-keys -t main "$key"
			sent=$((sent + 1))
			sleep 0.15 # no polling while the explorer answers
			# the key read and accepted, then idle: its numbers, plot (and seed average)
			if ! wait_trace "\$2 == \"key\" { n++ } n > $nkeys" 10; then
				misses=$((misses + 1)) # refused (at a limit): no new case
				sed -i '$d' "$SENT"
				continue
			fi
			serial=$(awk '$2 == "key" { s = $3 } END { print s }' "$TRACE")
			wait_trace "\$2 == \"numbers\" && \$3 >= $serial" 20 || die "no numbers for case $serial"
			wait_trace "\$2 == \"$PLOT_EV\" && \$3 >= $serial" 20 || die "no $PLOT_EV for case $serial"
			if [ "$SEEDS" = 1 ]; then
				wait_trace "\$2 == \"seeds\" && \$3 >= $serial" 30 || die "no seed average for case $serial"
			fi
		done
	done
done
if [ "$INTERVAL" -gt 0 ]; then
	# every key read, the last case drawn
	wait_trace "\$2 == \"key\" { n++ } n >= $sent" 20 || die "not every key changed the case (a refusal?)"
	serial=$(awk '$2 == "key" { s = $3 } END { print s }' "$TRACE")
	wait_trace "\$2 == \"$PLOT_EV\" && \$3 >= $serial" 20 || die "no $PLOT_EV for case $serial"
	[ "$SEEDS" = 1 ] && { wait_trace "\$2 == \"seeds\" && \$3 >= $serial" 30 || die "no seed average for case $serial"; }
fi
T send-keys -t main q
now_ms
limit=$((NOW + 10000))
until [ -s "$WORK/exit" ]; do
	now_ms
	[ "$NOW" -gt "$limit" ] && die "the explorer did not quit"
	sleep 0.02
done
[ "$(cat "$WORK/exit")" = 0 ] || die "the explorer exited with status $(cat "$WORK/exit")"
grep -q ' end ' "$TRACE" || die "the trace has no end"

LOAD=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)
MODE="keys to an idle explorer, $PAUSE ms apart"
[ "$INTERVAL" -gt 0 ] && MODE="a key every $INTERVAL ms"
GNUPLOT=$(command -v gnuplot >/dev/null && echo gnuplot || echo "built-in plot (no gnuplot)")
awk -v sentfile="$SENT" -v size="${COLS}x${LINES_}" -v load="$LOAD" -v gp="$GNUPLOT" -v misses="$misses" \
	-v args="${ARGS[*]:-}" -v plotev="$PLOT_EV" -v mode="$MODE" '
function field(name,   i, kv) {
	for (i = 4; i <= NF; i++) { split($i, kv, "="); if (kv[1] == name) return kv[2] }
	return ""
}
function add(list, v) { n[list]++; val[list, n[list]] = v }
function sort(list,   i, j, t) {
	if (sorted[list]++) return
	for (i = 2; i <= n[list]; i++)
		for (j = i; j > 1 && val[list, j - 1] > val[list, j]; j--) {
			t = val[list, j]; val[list, j] = val[list, j - 1]; val[list, j - 1] = t
		}
}
function q(list, p,   h, lo) { # type 7
	if (n[list] == 1) return val[list, 1]
	h = (n[list] - 1) * p + 1; lo = int(h)
	return val[list, lo] + (h - lo) * (val[list, lo + 1] - val[list, lo])
}
function row(label, list) {
	if (!n[list]) return
	sort(list)
	printf "  %-52s %8.2f %8.2f %8.2f %6d\n", label, q(list, 0.5), q(list, 0.9), val[list, n[list]], n[list]
}
FNR == 1 && FILENAME == sentfile { insent = 1 }
FNR == 1 && FILENAME != sentfile { insent = 0 }
insent { sent[++nsent] = $1 * 1000; next }
$2 == "start" { offset = field("realtime_ms") - $1; preset = substr($0, index($0, "preset=") + 7) }
$2 == "key" { nk++; kt[nk] = $1; ks[nk] = $3 }
$2 == "accepted" { at[$3] = $1; bg[$3] = field("bg"); build[$3] = field("build_ms"); what[$3] = field("what"); acpu[$3] = field("cpu_ms") }
$2 == "run" { runat[$3] = $1; late[$3] = field("late_ms") }
$2 == "numbers" { nn++; nt[nn] = $1; ns[nn] = $3; ndraw[$3] = field("draw_ms"); nref[$3] = field("refresh_ms"); fcpu[$3] = field("frame_cpu_ms") }
$2 == plotev { np++; pt[np] = $1; ps[np] = $3; pw[np] = field("worker_ms") }
$2 == "seeds" { nsd++; sdt[nsd] = $1; sds[nsd] = $3; sdw[nsd] = field("worker_ms") }
function first(t, s, cnt, after, serial,   i) { # the first event of case >= serial after the key
	for (i = 1; i <= cnt; i++) if (s[i] >= serial && t[i] >= after) return i
	return 0
}
END {
	for (k = 1; k <= nk; k++) {
		s = ks[k]
		i = first(nt, ns, nn, kt[k], s)
		if (!i) { lost++; continue }
		if (ns[i] > s) superseded++
		add("num", nt[i] - kt[k])
		if (what[s] != "") { add("num:" what[s], nt[i] - kt[k]); params[what[s]] = 1 }
		if (s in at) {
			add("acc", at[s] - kt[k])
			if (build[s] != "") add("build", build[s])
			if (acpu[s] != "") add("acpu", acpu[s])
			if (bg[s] == 0) {
				add("draw", nt[i] - at[s])
				if (ndraw[ns[i]] != "") { add("uidraw", ndraw[ns[i]]); add("refresh", nref[ns[i]]) }
				if (fcpu[ns[i]] != "") add("fcpu", fcpu[ns[i]])
			}
			else { bgn++; if (s in runat) { add("bgrun", runat[s] - at[s]); add("late", late[s]) } }
		}
		if (k <= nsent) {
			add("sent", kt[k] - (sent[k] - offset))
			add("sentnum", nt[i] - (sent[k] - offset))
		}
		if ((j = first(pt, ps, np, kt[k], s))) {
			add("plot", pt[j] - kt[k])
			if (pw[j] != "") add("plotw", pw[j])
		}
		if ((j = first(sdt, sds, nsd, kt[k], s))) { add("seeds", sdt[j] - kt[k]); add("seedw", sdw[j]) }
	}
	printf "vbix explorer latency: %s, preset %s%s, %s, %s, load average %s\n", size, preset,
		args != "" ? " (" args ")" : "", gp, mode, load
	if (!n["num"]) { print "no key press showed new numbers"; exit 1 }
	sort("num")
	printf "key-to-numbers: median %.1f ms, p90 %.1f ms over %d key presses\n", q("num", 0.5), q("num", 0.9), n["num"]
	printf "  %-52s %8s %8s %8s %6s\n", "ms", "median", "p90", "max", "count"
	row("key read -> new numbers on screen", "num")
	row("  key read -> handled (model + run, UI thread)", "acc")
	row("    of which vbix_model_new (modes)", "build")
	row("    its CPU time (the rest: waiting for a core)", "acpu")
	row("  handled -> numbers refreshed (drawing)", "draw")
	row("      of which ui_draw", "uidraw")
	row("      of which refresh (curses to the terminal)", "refresh")
	row("      the frame'"'"'s CPU time", "fcpu")
	row("  handled -> background run taken", "bgrun")
	row("    worker done -> taken (loop poll)", "late")
	row("key read -> " plotev " on screen (after the numbers)", "plot")
	row("  " plotev " on its worker", "plotw")
	row("key read -> seed average on screen", "seeds")
	row("  seed average on its worker", "seedw")
	row("tmux send-keys -> key read (tmux, and a busy loop)", "sent")
	row("tmux send-keys -> new numbers on screen", "sentnum")
	for (w in params) row("key read -> new numbers, " w, "num:" w)
	if (bgn) printf "  %d of the runs went to the background worker\n", bgn
	if (superseded) printf "  %d cases were superseded before drawn (counted to the newer numbers)\n", superseded
	if (lost) printf "  %d key presses never showed numbers\n", lost
	if (misses) printf "  %d key presses were refused (no new case)\n", misses
}' "$SENT" "$TRACE"
