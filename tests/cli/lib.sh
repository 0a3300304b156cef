# Shared helpers for the CLI tests: count passes and failures, print the
# "N passed, M failed" line at the end.
VBIX=${1:?usage: $0 path/to/vbix}
pass=0
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# expect CODE REGEX ARGS...: vbix ARGS exits with CODE and stderr matches REGEX
expect() {
	local code=$1 regex=$2
	shift 2
	"$VBIX" "$@" >"$tmp/out" 2>"$tmp/err"
	local rc=$?
	if [ "$rc" -eq "$code" ] && grep -Eq -- "$regex" "$tmp/err"; then
		pass=$((pass + 1))
	else
		fail=$((fail + 1))
		echo "FAIL: vbix $* -> exit $rc (want $code), stderr: $(head -c 400 "$tmp/err")" >&2
		echo "      wanted stderr matching: $regex" >&2
	fi
}

# ok DESCRIPTION COMMAND...: the command succeeds
ok() {
	local what=$1
	shift
	if "$@"; then
		pass=$((pass + 1))
	else
		fail=$((fail + 1))
		echo "FAIL: $what" >&2
	fi
}

summary() {
	echo "$pass passed, $fail failed"
	[ "$fail" -eq 0 ]
}
