#!/usr/bin/env bash
# vbix design: its outputs (JSON parses with the units named, CSV header with
# units, the robust design no worse than the nominal), bad input (exit 2 with
# the option, value and range), and writes that fail (exit 6). Small grids.
. "$(dirname "$0")/lib.sh"

small=(design --set sim.modes=3 --depths 3 --nu 0.6:1.0:3 --zeta 0.05:0.65:3 --tol 0.01)

"$VBIX" "${small[@]}" --json >"$tmp/d.json" 2>"$tmp/err"
ok "design --json exits 0" test $? -eq 0
ok "design --json is JSON" python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$tmp/d.json"
ok "design --json: robust worst <= nominal worst, units named" python3 -c "
import json, sys
d = json.load(open(sys.argv[1]))
assert d['robust']['worst'] <= d['nominal']['worst']
assert d['unit'] == 'm/s^2' and d['units']['design']['worst'] == 'm/s^2' and d['units']['depths']['control_robust'] == '%'
assert len(d['depths']) == 3 and d['depths'][2]['depth'] == 0.35
assert d['base']['tmd.spread'] == 0" "$tmp/d.json"
"$VBIX" "${small[@]}" --csv "$tmp/d.csv" 2>"$tmp/err"
ok "design --csv exits 0" test $? -eq 0
ok "design --csv header" grep -qx "depth (-),no_tmd (m/s^2),nominal (m/s^2),robust (m/s^2),control_nominal (%),control_robust (%)" "$tmp/d.csv"
ok "design --csv: 3 depths" test "$(wc -l <"$tmp/d.csv")" -eq 4
"$VBIX" "${small[@]}" --response bridge_disp --phase passage >"$tmp/out" 2>"$tmp/err"
ok "design text" grep -q "^robust .*" "$tmp/out"
ok "design text: passage bridge_disp in m" grep -q "passage peak of bridge_disp (m)" "$tmp/out"
"$VBIX" "${small[@]}" --set tmd.count=2 --beta 0:0.2:2 --iterations 2 >"$tmp/out" 2>"$tmp/err"
ok "design with two TMDs searches beta" grep -q "beta" "$tmp/out"
ok "design --help" bash -c "\"$VBIX\" design --help | grep -q -- '--delta-max D'"

expect 2 "design: --delta-max 1.2|delta_max = 1.2: allowed \(0, 0.9\]" "${small[@]}" --delta-max 1.2
expect 2 "--depths 1: allowed an integer 2..101" "${small[@]}" --depths 1
expect 2 "--response speed: allowed bridge_disp\|" "${small[@]}" --response speed
expect 2 "--phase always: allowed passage\|free\|overall" "${small[@]}" --phase always
expect 2 "--nu 0.6:1.0: allowed LO:HI:N" "${small[@]}" --nu 0.6:1.0
expect 2 "nu = 0.6..3: allowed \(0, 2\]" "${small[@]}" --nu 0.6:3:4
expect 2 "--speeds fast: .*vehicle.v0" "${small[@]}" --speeds fast
expect 2 "seeds = 4: road seeds need a generated rough road" "${small[@]}" --seeds 4
expect 2 "tmd.tune_to = damaged" "${small[@]}" --set tmd.tune_to=damaged
expect 2 "tmd.k is given" "${small[@]}" --set tmd.k=2e5
expect 2 "tmd.spread = 0.1 with tmd.count = 1" "${small[@]}" --set tmd.spread=0.1
expect 1 "unknown option '--frobnicate'" "${small[@]}" --frobnicate

# writes that fail
"$VBIX" "${small[@]}" --json >/dev/full 2>"$tmp/err"
rc=$?
ok "design --json >/dev/full exits 6" test $rc -eq 6
ok "design --json >/dev/full names standard output" grep -q "cannot write standard output: No space left on device" "$tmp/err"
"$VBIX" "${small[@]}" >/dev/full 2>"$tmp/err"
ok "design (text) >/dev/full exits 6" test $? -eq 6
"$VBIX" "${small[@]}" --csv /dev/full 2>"$tmp/err"
ok "design --csv /dev/full exits 6" test $? -eq 6
"$VBIX" "${small[@]}" --csv "$tmp/no/such/dir.csv" 2>"$tmp/err"
ok "design --csv into a missing directory exits 6" test $? -eq 6
summary
