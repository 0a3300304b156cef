#!/bin/bash
# End-to-end through tmux for the explorer's views of issue 12, at 80x24
# and 120x40 with TERM=vt100, NO_COLOR=1 and no gnuplot on PATH: the
# crossing (b: the scale, both beams, the crack, the TMD; Space plays and
# the slider moves, . steps, Space pauses), the mode shapes (the ratio, the
# slope jump, the mode shares; . to mode 2), the road profile, the vehicle
# view (a preset loaded from it), the drive-by spectra, the FRF, the
# robust TMD design (Enter computes it), compare (A, a change, the A | B | diff
# columns and the parameter diff; c clears), explain (Enter on a results
# line), the help's second page; then the sixel path (VBIX_GRAPHICS=sixel
# with gnuplot: the pane's output holds ESC P ... q) and a bad
# VBIX_GRAPHICS refused. With VBIX_SCREENS=DIR the 80x24 screens are saved there.
VBIX=$1
source "$(dirname "$0")/lib.sh"

save() { [ -n "${VBIX_SCREENS:-}" ] && [ "$SIZE" = 80x24 ] && screen >"$VBIX_SCREENS/$1.txt"; return 0; }

# slider_t: the time the crossing shows ("t 1.23 s")
slider_t() { screen | grep -o 't [0-9.]* s \[' | head -1; }

for SIZE in 80x24 120x40; do
	T kill-server >/dev/null 2>&1
	start "${SIZE%x*}" "${SIZE#*x}" TERM=vt100 NO_COLOR=1 PATH="$WORK/empty-path" -- \
		--set crack.depth=0.4 --set road.class=C --seeds 0
	wait_for "bridge disp"
	# ---- the crossing ----
	keys b
	wait_for "1 row"
	wait_for "no TMD =: w(L/2)"
	wait_for "TMD #: w(L/2)"
	screen | grep -q "X" || fail "$SIZE: no crack marked"
	screen | grep -q "M" || fail "$SIZE: no TMD mass"
	for i in $(seq 40); do keys .; done
	wait_for "t 0.4"
	screen | grep -q "\[_*\]" || fail "$SIZE: no vehicle body"
	save crossing
	t0=$(slider_t)
	keys Space
	wait_for "playing x1/4"
	sleep 0.5
	[ "$(slider_t)" != "$t0" ] || fail "$SIZE: the slider did not move while playing ($t0)"
	keys j # input while it plays: the parameter selection moves
	wait_for "> crack location"
	keys Space
	wait_for "paused x1/4"
	keys '}'
	wait_for "paused x1/2"
	ok "$SIZE crossing: both beams, crack, TMD, plays ($t0 -> $(slider_t)), pauses, speed"
	# ---- the mode shapes ----
	keys v
	wait_for "mode 1/10"
	wait_for "slope jump"
	wait_for "share of the peak disp"
	screen | grep -q "ratio 0.9[0-9]* (-" || fail "$SIZE: mode 1 ratio below 1"
	save modes
	keys .
	wait_for "mode 2/10"
	ok "$SIZE mode shapes"
	# ---- the road ----
	keys v
	wait_for "Plot: road profile"
	wait_for "road C seed 1"
	save road
	ok "$SIZE road profile"
	# ---- the vehicle ----
	keys v
	wait_for "vehicle presets"
	wait_for "truck5_vbi2d"
	save vehicle
	keys Down # from pakrashi, the current preset
	wait_for "> truck2"
	keys Enter
	wait_for "loaded preset truck2"
	wait_for "2 axles"
	keys u # back to the quarter car: the design below would run on the truck
	wait_for "1 axle,"
	ok "$SIZE vehicle view loads truck2, undone"
	keys u
	wait_for "pakrashi"
	# ---- the drive-by spectra ----
	keys v
	wait_for "identified " 20
	wait_for "F f1 ^ id"
	save driveby
	ok "$SIZE drive-by: $(screen | grep -o 'identified [^,]*Hz' | head -1)"
	# ---- the FRF ----
	keys v
	wait_for "# +TMD, log"
	screen | grep -qE "TMD peaks [0-9.]+ Hz [0-9.e+-]+ m/N" || fail "$SIZE: no TMD peak"
	screen | grep -qE "  and [0-9.]+ Hz [0-9.e+-]+ m/N" || fail "$SIZE: no second TMD peak"
	screen | grep -q "#" || fail "$SIZE: no TMD curve"
	save frf
	ok "$SIZE FRF: $(screen | grep -o 'TMD peaks.*' | head -1)"
	# ---- the robust TMD design, on Enter ----
	keys v
	wait_for "Enter: compute the robust TMD"
	keys Enter
	wait_for "robust  nu " "${VBIX_TEST_SLOW_S:-60}"
	wait_for "ctl nom %  ctl rob %"
	wait_for "robust TMD design done" # the status line no longer says "computing"
	save design
	ok "$SIZE robust TMD: $(screen | grep -o 'robust  nu [0-9.]* zeta [0-9.]*' | head -1)"
	# ---- compare ----
	keys v
	wait_for "view: time"
	keys Tab k # the parameters, crack depth
	wait_for "> crack depth"
	keys A
	wait_for "pinned as A"
	keys +
	wait_for "1 parameter differs"
	wait_for "1 parameter differs (A -> B):"
	wait_for " crack.depth 0.4 -> 0.41"
	wait_for "A no TMD"
	row "bridge disp mm" | grep -qE "[0-9.]+ +[0-9.]+ +[-+][0-9.]+%" || fail "$SIZE: A B diff columns"
	# a narrow pane shortens the label, never its unit (was "bridge acc m/s")
	row " acc m/s2 " | grep -qE "^ *(bridge|br\.) acc m/s2 +[0-9.]+ +[0-9.]+" || fail "$SIZE: the bridge acceleration row lost its unit"
	save compare
	ok "$SIZE compare: $(row 'bridge disp mm')"
	# ---- explain ----
	keys Tab
	keys Down Down Down Down Down Down Down Down Down Down Down Down Down Down Down Down
	keys Enter
	wait_for "(any key closes)"
	save explain
	keys x
	wait_gone "(any key closes)"
	keys c
	wait_for "compare cleared"
	ok "$SIZE explain and clear"
	# ---- the help's pages ----
	keys '?'
	wait_for "compare: A pins"
	if screen | grep -q "Down: more"; then
		keys Down
		wait_for "keys 2/"
	fi
	keys x
	keys q
	[ "$(wait_exit)" = 0 ] || fail "$SIZE exit status"
done

# ---- the new views' errors: a truck (no drive-by) without a TMD (no design) ----
T kill-server >/dev/null 2>&1
start 80 24 TERM=vt100 NO_COLOR=1 PATH="$WORK/empty-path" -- --set vehicle.model=truck2 --set tmd.count=0 --seeds 0
wait_for "bridge disp"
keys V # from the time plot back to the design, the FRF, the drive-by
wait_for "Enter: compute the robust TMD"
keys Enter
wait_for "the design failed:"
keys V
wait_for "no TMD peaks (tmd.count 0)"
keys V
wait_for "no drive-by:"
keys q
[ "$(wait_exit)" = 0 ] || fail "errors: exit status"
ok "errors of the drive-by and the design shown, FRF without TMD"

# ---- sixel: gnuplot's sixelgd output reaches the terminal ----
if command -v gnuplot >/dev/null 2>&1; then
	T kill-server >/dev/null 2>&1
	start 100 30 TERM=xterm VBIX_GRAPHICS=sixel --
	T pipe-pane -o -t main "cat >> $(printf '%q' "$WORK/raw")"
	wait_for "sixel plots"
	keys n
	limit=$(( $(ms) + 10000 ))
	while ! LC_ALL=C grep -qaP '\x1bP[0-9;]*q' "$WORK/raw" 2>/dev/null; do
		[ "$(ms)" -gt "$limit" ] && fail "no sixel header (ESC P ... q) in the output"
		sleep 0.05
	done
	hdr=$(LC_ALL=C grep -aoP '\x1bP[0-9;]*q' "$WORK/raw" | head -1 | od -c | head -1)
	ok "sixel image sent: $hdr"
	keys q
	[ "$(wait_exit)" = 0 ] || fail "sixel exit status"
fi

T kill-server >/dev/null 2>&1
start 80 24 TERM=vt100 VBIX_GRAPHICS=bogus --
[ "$(wait_exit)" = 1 ] || fail "a bad VBIX_GRAPHICS must exit 1"
grep -q "VBIX_GRAPHICS = 'bogus': allowed sixel, dumb, curses" "$WORK/stderr" || fail "message: $(cat "$WORK/stderr")"
ok "VBIX_GRAPHICS=bogus refused"
