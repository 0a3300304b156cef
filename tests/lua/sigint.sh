#!/bin/sh
# sigint.sh VBIX SCRIPT: Ctrl-C (SIGINT) stops a running scenario cleanly:
# exit code 130 and an "interrupted" message with the script's line.
vbix=$1
script=$2
out=$(mktemp)
"$vbix" script "$script" >"$out" 2>&1 &
pid=$!
sleep 1
kill -INT "$pid"
wait "$pid"
rc=$?
if [ "$rc" != 130 ] || ! grep -Eq 'loop\.lua:[0-9]+: interrupted' "$out"; then
	printf 'FAIL: exit %s\n' "$rc"
	cat "$out"
	rm -f "$out"
	exit 1
fi
printf 'ok: exit 130, '
grep interrupted "$out"
rm -f "$out"
