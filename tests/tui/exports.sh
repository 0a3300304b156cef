#!/bin/bash
# Exports that cannot be completed say so and leave no file: the explorer
# runs in a directory on a tiny tmpfs with 32 KB left, and P, S, D and C
# each report the failure (not "wrote"), leave no file and no temporary,
# and the explorer keeps running. A large CSV (2 km/h: about 440 MB) is
# only written after a confirmation, shows its progress, and Esc cancels
# it without leaving a file.
VBIX=$1
source "$(dirname "$0")/lib.sh"
need gnuplot

FULL="$WORK/full"
mkdir -p "$FULL"
# a full disk needs a mount: root (or CI) must be able to make one
if ! mount -t tmpfs -o size=256k tmpfs "$FULL" 2>"$WORK/mount.err"; then
	[ -n "${CI:-}" ] && fail "cannot mount a tmpfs for the full-disk test: $(cat "$WORK/mount.err")"
	echo "SKIP: cannot mount a tmpfs (not root?): $(cat "$WORK/mount.err")"
	exit 77
fi
trap 'T kill-server >/dev/null 2>&1; umount -l "$FULL" 2>/dev/null; rm -rf "$WORK"' EXIT
dd if=/dev/zero of="$FULL/filler" bs=1k count=250 status=none
free_kb=$(df -k --output=avail "$FULL" | tail -1 | tr -d ' ')
echo "   tmpfs: ${free_kb} KB left"

# leftovers DIR: files other than the filler
leftovers() { find "$1" -mindepth 1 ! -name filler | sed "s|$1/||"; }

CWD="$FULL" start 100 30 TERM=xterm --
wait_for "Peaks"
wait_for "time (s)"
for k in P S D C; do
	keys "$k"
	limit=$(( $(ms) + 30000 ))
	until screen | grep -qE "export failed|CSV export failed|wrote "; do
		[ "$(ms)" -gt "$limit" ] && fail "$k: no result on the status line"
		sleep 0.05
	done
	screen | grep -q "wrote " && fail "$k on a full disk said: $(row 'wrote ')"
	msg=$(screen | grep -E "export failed" | head -1 | sed 's/^ *//')
	echo "$msg" | grep -qiE "no space left|incomplete|truncated|empty" || fail "$k: no reason: $msg"
	[ -z "$(leftovers "$FULL")" ] || fail "$k left files behind: $(leftovers "$FULL")"
	ok "$k on a full disk: $msg"
	keys n
	wait_gone "export failed"
done
keys N
wait_for "Plot 4/15"
ok "the explorer keeps running after the failed exports, no file left"
T kill-server
umount -l "$FULL"

# a large CSV: the estimate asks first; any other key declines
SLOW="$WORK/slow"
mkdir -p "$SLOW"
CWD="$SLOW" start 100 30 TERM=xterm -- --set vehicle.v0=1km/h
wait_for "Peaks" 150
wait_for "f1 " 150
keys C
wait_for "MB (" 10
row "MB (" | grep -qE "vbix-run-001.csv would be about [0-9]+ MB" || fail "warning: $(row 'MB (')"
ok "large CSV warning: $(row 'MB (' | sed 's/^ *//')"
keys n
wait_for "nothing written"
[ -z "$(leftovers "$SLOW")" ] || fail "a declined CSV left files: $(leftovers "$SLOW")"
ok "declined: no file"

# accepted: progress on the status line, then Esc cancels and leaves nothing
keys C
wait_for "MB (" 10
keys y
wait_for "writing vbix-run-001.csv" 10
limit=$(( $(ms) + 20000 ))
until screen | grep -qE "writing vbix-run-001.csv ... +[1-9][0-9]?% \(Esc cancels\)"; do
	[ "$(ms)" -gt "$limit" ] && fail "no progress shown"
	sleep 0.05
done
prog=$(screen | grep -oE "writing vbix-run-001.csv ... +[0-9]+%" | head -1)
keys Escape
wait_for "cancelled" 10
[ -z "$(leftovers "$SLOW")" ] || fail "a cancelled CSV left files: $(leftovers "$SLOW")"
ok "progress shown ($prog), Esc cancelled, no file: $(row cancelled | sed 's/^ *//')"
keys q
st=$(wait_exit 10)
[ "$st" = 0 ] || fail "quit: exit $st"
echo "exports: all passed"
