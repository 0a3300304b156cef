#!/usr/bin/env bash
# vbix driveby and vbix frf: bad input gives a clear error and exit code,
# writes that fail are reported, and the outputs have their shape.
. "$(dirname "$0")/lib.sh"

expect 1 "--band 3:1: need LO < HI" driveby --band 3:1
expect 1 "--band '1': expected LO:HI" driveby --band 1
expect 1 "--window 'foo': allowed hann\|rect\|hamming" driveby --window foo
expect 1 "--signal 'x': allowed body_acc\|wheel_acc" driveby --signal x
expect 1 "--pad '0': allowed 1..64" driveby --pad 0
expect 1 "--seeds '0': allowed 1..10000" driveby --seeds 0
expect 2 "needs the quarter car" driveby --set vehicle.model=truck5
expect 2 "frequency range 2 .. 1 Hz: need 0 <= from < to" frf --from 2 --to 1
expect 2 "x_load = 50 m: must be on the span \[0, 45\] m" frf --load 50
expect 1 "--points 1: allowed 2..1000000" frf --points 1
expect 1 "--from 'abc': not a number" frf --from abc


for cmd in driveby frf; do
	"$VBIX" $cmd --json >/dev/full 2>"$tmp/err"
	ok "$cmd --json >/dev/full exits 6" test $? -eq 6
	ok "$cmd --json >/dev/full says why" grep -q "No space left" "$tmp/err"
done
ok "frf --csv has a header with units" sh -c "'$VBIX' frf --points 3 --csv - | grep -q '^f (Hz),intact_receptance (m/N)'"
ok "driveby --csv has a header with units" sh -c "'$VBIX' driveby --csv - | grep -q '^f (Hz),body_acc (m/s^2)'"
ok "driveby --json parses and states the resolution" sh -c "'$VBIX' driveby --json | grep -q '\"resolution\"'"
ok "frf static limit in the text" sh -c "'$VBIX' frf | grep -q 'intact  *static 3.61549e-08'"
summary
