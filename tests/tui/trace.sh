#!/bin/bash
# The latency trace that bench/explorer_latency.sh reads (tui/trace.h), not
# its timings: VBIX_TUI_TRACE=FILE gets start (the screen's size), then for
# a parameter key its key, accepted, numbers and plot events for one case in
# that order, monotonic times that do not go back, and end; a key that
# changes nothing (selection) adds no case; an unwritable trace is refused
# before curses starts; without the variable no file appears.
VBIX=$1
source "$(dirname "$0")/lib.sh"

TR=$WORK/trace.txt

# unwritable: refused with a message, the terminal never taken
out=$(VBIX_TUI_TRACE=$WORK/no/such/dir/t "$VBIX" tui </dev/null 2>&1 >/dev/null)
rc=$?
[ $rc -ne 0 ] || fail "unwritable trace: exit 0"
echo "$out" | grep -q "VBIX_TUI_TRACE" || fail "unwritable trace message: $out"
ok "an unwritable trace is refused ($out)"

start 120 40 TERM=xterm VBIX_TUI_TRACE="$TR" --
wait_for "Peaks"
wait_for "crack depth (CDR)  0"
# until the first frame's events are in
limit=$(( $(ms) + 10000 ))
until grep -q ' numbers 1' "$TR" 2>/dev/null; do
	[ "$(ms)" -gt "$limit" ] && fail "no numbers event for the first case"
	sleep 0.02
done
keys j k # selection only: no case
keys +
wait_for "crack depth (CDR)  0.0"
keys q
st=$(wait_exit 20)
[ "$st" = 0 ] || fail "exit $st"
cat "$TR"

grep -qE '^[0-9.]+ start 1 cols=120 lines=40 realtime_ms=[0-9.]+ preset=pakrashi$' "$TR" ||
	fail "start line"
[ "$(grep -c ' key ' "$TR")" = 1 ] || fail "one key event (the selection keys change no case)"
grep -qE '^[0-9.]+ key 2 ch=43$' "$TR" || fail "key event for case 2 (+)"
grep -qE '^[0-9.]+ accepted 2 bg=0 build_ms=[0-9.]+ run_ms=[0-9.]+ cpu_ms=[0-9.]+ what=crack.depth$' "$TR" ||
	fail "accepted event"
grep -qE '^[0-9.]+ numbers 2 run_ms=[0-9.]+ draw_ms=[0-9.]+ refresh_ms=[0-9.]+ frame_cpu_ms=[0-9.]+$' "$TR" ||
	fail "numbers event"
grep -qE '^[0-9.]+ plot 2 view=0$' "$TR" || fail "plot event"
grep -qE '^[0-9.]+ end 0$' "$TR" || fail "end line"
order=$(awk '$3 == 2 { printf "%s ", $2 }' "$TR")
[ "$order" = "key accepted numbers plot " ] || fail "case 2's events in the order key accepted numbers plot: $order"
awk 'NR > 1 && $1 < last { exit 1 } { last = $1 }' "$TR" || fail "times go back"
ok "start, key, accepted, numbers, plot, end in order"

# off by default: no file
rm -f "$TR"
T kill-server
start 100 30 TERM=xterm -- --max-frames 4
st=$(wait_exit 20)
[ "$st" = 0 ] || fail "untraced run: exit $st"
[ -e "$TR" ] && fail "a trace without VBIX_TUI_TRACE"
ok "no trace without VBIX_TUI_TRACE"
