#!/bin/sh
# expect.sh RC REGEX [REGEX...] -- CMD [ARGS...]: runs CMD and passes when it
# exits with RC and its output (stdout and stderr) has a line matching each
# extended regex.
want_rc=$1
shift
n=0
while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do
	n=$((n + 1))
	eval "re_$n=\$1"
	shift
done
[ "$1" = "--" ] || { echo "usage: expect.sh RC REGEX... -- CMD..."; exit 2; }
shift
out=$("$@" 2>&1)
rc=$?
if [ "$rc" != "$want_rc" ]; then
	printf 'FAIL: exit code %s, expected %s\n--- output:\n%s\n' "$rc" "$want_rc" "$out"
	exit 1
fi
i=1
while [ "$i" -le "$n" ]; do
	eval "re=\$re_$i"
	if ! printf '%s\n' "$out" | grep -Eq -- "$re"; then
		printf 'FAIL: no line matches /%s/\n--- output:\n%s\n' "$re" "$out"
		exit 1
	fi
	i=$((i + 1))
done
printf 'ok: exit %s\n%s\n' "$rc" "$out" | head -20
