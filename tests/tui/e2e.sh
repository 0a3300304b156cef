#!/bin/bash
# End-to-end through tmux: start on the default preset, raise the crack
# depth and see the frequency ratio fall, change the speed and see the
# peaks change, set the TMD mass ratio to zero and see the control % vanish,
# cycle plots and views, export a PNG (or, without gnuplot, see the hint)
# and a CSV, type an invalid value and see the refusal, run Lua scenarios
# and edit one's declared parameters, resize small and back, undo,
# presets, help, quit. MODE "none" hides gnuplot from PATH.
VBIX=$1
MODE=${2:-gnuplot}
source "$(dirname "$0")/lib.sh"

if [ "$MODE" = none ]; then
	ENVS=(TERM=xterm PATH="$WORK/empty-path")
else
	need gnuplot
	ENVS=(TERM=xterm)
fi

# press KEYS... then wait for TEXT; prints how long the screen took
press() {
	local text=$1
	shift
	local t0
	t0=$(ms)
	keys "$@"
	wait_for "$text"
	echo "   ($* -> '$text' on screen after $(( $(ms) - t0 )) ms)"
}

# wait_prompt NAME: until the status line is the empty prompt "NAME = "
wait_prompt() {
	local limit=$(( $(ms) + 10000 ))
	while ! screen | grep -qxE -- "$1 = *"; do
		[ "$(ms)" -gt "$limit" ] && fail "timed out waiting for the prompt '$1 = '"
		sleep 0.02
	done
}

# a bad --set is refused before curses starts
"$VBIX" tui --set crack.depth=2 </dev/null >/dev/null 2>"$WORK/err"; rc=$?
[ $rc = 2 ] || fail "bad --set: exit $rc"
grep -q "crack.depth" "$WORK/err" || fail "bad --set message"
ok "bad --set refused before curses (exit 2)"

start 100 30 "${ENVS[@]}" -- --debug-timing
wait_for "Peaks"
wait_for "x1.0000"
if [ "$MODE" = none ]; then
	wait_for "built-in plot"
	wait_for "apt-get install gnuplot-nox"
	ok "no gnuplot: built-in plot and the install hint"
else
	wait_for "time (s)"
fi
screen >"$WORK/first-screen.txt"
ok "first screen on the default preset"

# crack depth 0 -> 0.3 (selected first): ratio falls below 1
press "crack depth (CDR)  0.3" 3 0 +
wait_gone "x1.0000"
row "f1 " | grep -q "x0.9" || fail "ratio did not fall: $(row 'f1 ')"
wait_for "detuned"
ok "CDR 0.3: $(row 'f1 ' | sed 's/ *|.*//')"

# speed 80 -> 120 km/h: the peaks change
before=$(row "bridge disp mm" | cut -c1-40)
# a count is dropped by the next key that is not one of its digits (j,
# then the help and the key that closes it), and the speed's range is in
# km/h like the field
keys 7
wait_for " count 7"
keys j
wait_gone "count 7"
keys 4
wait_for " count 4"
press "vbix explorer: keys" "?"
keys Space
wait_gone "vbix explorer: keys"
screen | grep -q "count 4" && fail "count 4 outlived ? and Space"
ok "a count is dropped by other keys"
press "allowed [0, 540] km/h" j
press "vehicle speed      120 km/h" ">" ">"
wait_for "recomputed"
after=$(row "bridge disp mm" | cut -c1-40)
[ "$before" != "$after" ] || fail "peaks did not change with the speed: $before"
ok "speed 120 km/h: '$before' -> '$after'"

# TMD mass ratio to zero: no control %
keys j j
press "tmd.mu = 0  (recomputed" 6 -
wait_for "TMD none"
row "bridge disp mm" | grep -q "%" && fail "control % still shown with mu = 0"
ok "mu = 0: control gone: $(row 'body acc m/s2' | cut -c1-40)"
press "undone" u
wait_for "TMD mass ratio     0.03"
row "body acc m/s2" | grep -q "%" || fail "undo did not bring the TMD back"
ok "undo restores the TMD"

# peaks of the passage, of the free phase, overall
press "Peaks passage" f
press "Peaks free" f
press "Peaks overall" f
ok "peak phases cycle"

# an invalid value is refused, the explorer keeps running
keys k k k k
wait_for "> crack depth (CDR)"
keys Enter
wait_for "crack.depth ="
press "refused" 2 Enter
row "crack depth (CDR)" | grep -q "0.3" || fail "old value not kept"
keys Enter
wait_for "crack.depth ="
keys -l "0.1x"
press "refused" Enter
ok "invalid values refused: $(row refused | cut -c1-90)"
keys Enter
wait_for "crack.depth ="
keys -l "0.25"
press "crack depth (CDR)  0.25" Enter
ok "typed value accepted"

# plots: cycle the quantities, then the views
press "Plot 2/15 bridge velocity" n
press "Plot 6/15 body acceleration" 4 n
press "Plot 12/15 mode contributions" N 7 n
press "Plot 1/15 bridge displacement" 4 n
press "Plot: control vs speed" v
wait_for "speed (km/h)" 20
press "Plot: detuning vs CDR" v
wait_for "crack depth ratio" 20
wait_for "re-tuned" 20
press "Plot: moment envelope (kN m)" v
wait_for "position along the span (m)" 20
press "Plot: shear envelope (kN)" v
wait_for "min TMD" 20
press "Plot 1/15" n # back to the time plot (v goes on to the crossing and the other views of issue 12)
ok "quantities and views cycle"

# exports
if [ "$MODE" = none ]; then
	press "apt-get install gnuplot-nox" P
	ok "PNG without gnuplot: $(row 'export failed' | cut -c1-90)"
else
	press "wrote vbix-bridge_disp-001.png" P
	[ "$(head -c 4 "$WORK/vbix-bridge_disp-001.png" | tail -c 3)" = PNG ] || fail "not a PNG"
	press "wrote vbix-bridge_disp-001.svg" S
	grep -q "<svg" "$WORK/vbix-bridge_disp-001.svg" || fail "not an SVG"
	press "wrote vbix-bridge_disp-001.pdf" D
	[ "$(head -c 4 "$WORK/vbix-bridge_disp-001.pdf")" = "%PDF" ] || fail "not a PDF"
	ok "PNG, SVG and PDF written"
fi
press "wrote vbix-run-001.csv" C
head -1 "$WORK/vbix-run-001.csv" | grep -q "bridge_disp" || fail "CSV header"
[ "$(wc -l <"$WORK/vbix-run-001.csv")" -gt 100 ] || fail "CSV too short"
ok "CSV written"

# gnuplot killed behind the explorer's back: the next plot respawns it
if [ "$MODE" != none ]; then
	pane=$(T list-panes -t main -F '#{pane_pid}')
	vpid=$(pgrep -P "$pane" -x vbix | head -1)
	gpid=$(pgrep -P "$vpid" -x gnuplot | head -1)
	[ -n "$gpid" ] || fail "no gnuplot child"
	kill -KILL "$gpid"
	press "Plot 2/15" n
	wait_for "time (s)"
	gpid2=$(pgrep -P "$vpid" -x gnuplot | head -1)
	[ -n "$gpid2" ] && [ "$gpid2" != "$gpid" ] || fail "gnuplot not respawned ($gpid -> $gpid2)"
	screen | grep -q "built-in plot" && fail "fell back although gnuplot could be respawned"
	press "Plot 1/15" N
	ok "gnuplot killed ($gpid), respawned ($gpid2), plots continue"
fi

# help, presets, all parameters, panes, redraw
press "vbix explorer: keys" "?"
press "Peaks" Escape
wait_gone "vbix explorer: keys"
press "vbix explorer: keys" F1
keys x
wait_gone "vbix explorer: keys"
# big steps back and forth, zoom, Shift-Tab, the full list with PgDn
keys "<"
wait_gone "crack depth (CDR)  0.25"
wait_for "crack depth (CDR)  0.2"
press "crack depth (CDR)  0.25" ">"
keys Tab Tab
wait_for ">Plot"
keys z
wait_gone "Peaks"
wait_for ">Plot 1/15"
press "Peaks" z
keys BTab
wait_for ">Peaks"
keys BTab
wait_for ">Parameters"
press "All parameters" a
press "vehicle.axle" NPage
press "bridge.L" PPage PPage
keys Enter
wait_for "bridge.L ="
keys -l "44"
press "bridge.L = 44 m" Enter
press "undone" u
keys a
wait_gone "All parameters"
press "presets (Enter loads" p
press "Peaks" Escape
keys Tab Tab Tab C-l
wait_for "Peaks"
ok "help, presets, all parameters, Tab, Ctrl-L"

# a Lua scenario from the explorer: Table 3 in the plot pane
press "scenarios (Enter opens" o
keys j j j j j j j
wait_for "> paper/table3.lua"
press "finished in" Enter
wait_for "largest difference"
wait_for ">Scenario paper/table3.lua"
# its log wraps at the pane's width and scrolls: Home shows the first line
# whole (92 characters in a 55-column pane), End and PgDn go back down
wait_gone "Table 3: optimal"
press "rows below (End)" Home
wait_for "Table 3: optimal tuning ratio"
wait_for "a/L = 0.4"
press "largest difference" End
wait_gone "rows below"
press "rows below (End)" PgUp
keys PgDn
wait_gone "rows below"
ok "the scenario log wraps and scrolls (Home, End, PgUp, PgDn)"
press "Plot 1/15" n
ok "scenario paper/table3.lua ran inside the explorer"

# its declared parameters: step one, refuse a bad value, type one, toggle a
# boolean, rerun with them (x) and see them in the output
press "o O x" "?"
keys Escape
wait_gone "vbix explorer: keys"
press "scenarios (Enter opens" o
keys j j
wait_for "> teaching/crack_frequencies.lua"
press "finished in" Enter
wait_for ">Scenario teaching/crack_frequencies.lua"
wait_for "3. the same crack (CDR 0.30 at 18 m)"
wait_for "> cdr"
screen | grep -qE "^> cdr +0\.3 " || fail "cdr default: $(row '> cdr')"
screen | grep -qE "^  x +18 m " || fail "x default"
press "cdr = 0.35" +
row "> cdr" | grep -q "0.35 \*" || fail "cdr not stepped: $(row '> cdr')"
keys Enter
wait_prompt "cdr"
keys -l "2"
press "refused: cdr=2: allowed [0.01, 0.9]" Enter
row "> cdr" | grep -q "0.35" || fail "old value not kept: $(row '> cdr')"
ok "scenario parameter stepped, bad value refused: $(row refused | cut -c1-70)"
keys Enter
wait_prompt "cdr"
keys -l "0.2"
press "cdr = 0.2  (x runs" Enter
keys j j
wait_for "> fast"
press "fast = true" +
# the "running ... with cdr=0.2 fast=true" status can be gone before a poll
# sees it (the scenario takes milliseconds): wait for the rerun's output
keys x
wait_for "finished in" 20
wait_for "3. the same crack (CDR 0.20 at 18 m)"
wait_gone "CDR 0.30"
ok "rerun with cdr=0.2 fast=true: $(row '3. the same crack' | sed 's/.*\(3. the\)/\1/' | cut -c1-40)"
press "> crack depth (CDR)" O
press "> fast" O
press "Plot 1/15" Escape
press "> crack depth (CDR)" Escape
ok "back to the model parameters, the explorer keeps running"

# reset to the preset
press "reset to the preset" r
wait_for "crack depth (CDR)  0 "
ok "reset"

# resize: 80x23 (80x24 under tmux's status line) and 79x24 use the compact
# layout; below 64x16 the screen says so and names the minimum, even at 40x10
for size in "80 23" "79 24" "64 16"; do
	set -- $size
	T resize-window -t main -x "$1" -y "$2"
	wait_for "Peaks"
	wait_for "crack depth (CDR)"
	screen | grep -qF "terminal too small" && fail "$1x$2 refused"
	ok "$1x$2: the compact layout"
done
T resize-window -t main -x 40 -y 10
wait_for "terminal too small: 40x10"
wait_for "vbix needs at least 64x16"
T resize-window -t main -x 120 -y 40
wait_for "Peaks"
wait_gone "terminal too small"
ok "resize to 40x10 (too small, the minimum named) and back to 120x40"

# key-press latency as seen through tmux (polling every 20 ms)
lat=()
for i in 1 2 3 4 5 6 7 8; do
	t0=$(ms)
	keys "+"
	wait_for "crack depth (CDR)  0.0$i "
	lat+=($(( $(ms) - t0 )))
done
echo "   tmux-observed key-to-screen (ms, 20 ms polling): ${lat[*]}"

# q while the help is open closes the help; F10 quits
keys "?"
wait_for "vbix explorer: keys"
keys q
wait_gone "vbix explorer: keys"
keys F10
st=$(wait_exit 10)
[ "$st" = 0 ] || fail "quit: exit $st"
wait_gone "Peaks" 5
grep -v -E "key-to-screen|key-to-numbers|plot renders|no key presses" "$WORK/stderr" | grep -q . && fail "stderr not empty"
sed "s/^/   /" "$WORK/stderr"
ok "quit: exit 0, screen restored"
echo "e2e ($MODE): all passed"
