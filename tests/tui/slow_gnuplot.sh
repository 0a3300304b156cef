#!/bin/bash
# A gnuplot that never answers: the explorer gives up on it after a short
# timeout, draws the built-in plot, says so, and keeps answering keys.
VBIX=$1
source "$(dirname "$0")/lib.sh"
mkdir -p "$WORK/fake"
printf '#!/bin/sh\nexec /bin/sleep 600\n' >"$WORK/fake/gnuplot"
chmod +x "$WORK/fake/gnuplot"

t0=$(ms)
start 100 30 TERM=xterm PATH="$WORK/fake" --
wait_for "Peaks"
wait_for "did not answer" 10
wait_for "time (s)" 10
echo "   built-in plot after $(( $(ms) - t0 )) ms"
t0=$(ms)
keys "+"
wait_for "crack depth (CDR)  0.01"
wait_for "recomputed"
dt=$(( $(ms) - t0 ))
# gnuplot is not waited for a second time: no new timeout message
screen | grep -q "did not answer" && fail "the key waited for the hung gnuplot again"
[ "$dt" -lt 3000 ] || fail "key took $dt ms with a hung gnuplot"
ok "hung gnuplot: built-in plot, key answered in $dt ms"
keys g
wait_for "did not answer"
keys n
wait_for "Plot 2/15" 5
keys q
st=$(wait_exit 10)
[ "$st" = 0 ] || fail "exit $st"
pgrep -f "$WORK/fake/gnuplot" >/dev/null && fail "fake gnuplot left running"
ok "quit with a hung gnuplot: exit 0, child stopped"
echo "slow_gnuplot: all passed"
