#!/bin/sh
# sigint.sh VBIX SCRIPT: Ctrl-C (SIGINT) stops a running scenario cleanly:
# exit code 130 and an "interrupted" message with the script's line. The
# script prints "started" before it loops.
vbix=$1
script=$2
out=$(mktemp)
"$vbix" script "$script" --max-instructions 1000000000000 >"$out" 2>&1 &
pid=$!
i=0
while ! grep -q started "$out" && [ "$i" -lt 100 ]; do
	sleep 0.1
	i=$((i + 1))
done
sleep 0.2
kill -INT "$pid"
wait "$pid"
rc=$?
if [ "$rc" != 130 ] || ! grep -Eq 'spin\.lua:[0-9]+: interrupted' "$out"; then
	printf 'FAIL: exit %s\n' "$rc"
	cat "$out"
	rm -f "$out"
	exit 1
fi
printf 'ok: exit 130, '
grep interrupted "$out"
rm -f "$out"
