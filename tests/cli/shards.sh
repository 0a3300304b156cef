#!/usr/bin/env bash
# Sweeps in shards (`vbix sweep --shard K/N --jsonl/--resume`) and `vbix
# merge`: the merged shards are byte for byte the single sweep's CSV, JSON
# and statistics (cmp), however the grid is cut, threaded or resumed; a
# missing or duplicated grid index, another sweep's shard, an edited or
# truncated line are refused with their names; --resume after a cut file
# and after a killed run; Slurm's array variables; GNU parallel; every write
# checked; bad --shard values.
. "$(dirname "$0")/lib.sh"
VBIX=$(realpath "$VBIX") # the test works in $tmp
cd "$tmp" || exit 1

# a grid with failing points (crack.x = 50 is off the 45 m span), rows
# without TMD (tmd.mu = 0: control_pct null) and an enum axis
# same_rows A B: the same lines, in any order (rows come in the order they
# finish on several threads)
same_rows() { cmp -s <(sort "$1") <(sort "$2"); }

A=(--set sim.modes=3 --set crack.depth=0.2 --vary crack.x=18,50 --vary vehicle.v0=20:30:5 --vary tmd.mu=0,0.02
	--vary vehicle.model=quarter_car,force)
"$VBIX" sweep "${A[@]}" --json >direct.json 2>/dev/null
ok "the direct sweep has failed points (exit 2)" test $? -eq 2
"$VBIX" sweep "${A[@]}" --csv direct.csv 2>/dev/null
for k in 0 1 2; do # one thread: the lines in grid order
	"$VBIX" sweep "${A[@]}" --jobs 1 --shard $k/3 --jsonl s$k.jsonl 2>"s$k.err"
	ok "shard $k/3 exits 2 (its failed points), says so" grep -q "of the 8 rows of shard $k/3 failed" "s$k.err"
done
ok "a shard file: a header and its 8 rows" test "$(cat s0.jsonl s1.jsonl s2.jsonl | wc -l)" -eq 27
ok "rows K, K+N, ...: shard 1/3 holds 1, 4, ..., 22" \
	test "$(sed 1d s1.jsonl | grep -o '^{"index": [0-9]*' | cut -d' ' -f2 | sort -n | tr '\n' ' ')" = "1 4 7 10 13 16 19 22 "
hash=$(head -1 s0.jsonl | sed 's/.*"spec": "\([0-9a-f]*\)".*/\1/')
ok "the spec hash: 16 hex digits ($hash)" grep -Eq '^[0-9a-f]{16}$' <<<"$hash"
ok "every row carries the spec hash" test "$(grep -c "\"spec\": \"$hash\"" s1.jsonl)" -eq 9
ok "the header: format, rows, shard, definition" grep -q '^{"format": "vbix-sweep-jsonl 1", "spec": "'"$hash"'", "rows": 24, "shard": \[0, 3\], "definition": {"vbix": ' s0.jsonl
ok "a failed row keeps its error" grep -q '"crack.x": 50, .*"status": 1, "error": ".*crack' s0.jsonl
ok "numbers at full precision (17 significant digits)" grep -Eq '": 0\.0*[1-9][0-9]{16}[,}]' s0.jsonl
"$VBIX" merge s0.jsonl s1.jsonl s2.jsonl --json >merged.json 2>merge.err
ok "merge exits 2 as the sweep (failed points)" test $? -eq 2
ok "merge counts the failed points as the sweep" grep -q 'merge: 12 of 24 points failed' merge.err
ok "merge --json = sweep --json, byte for byte" cmp direct.json merged.json
"$VBIX" merge s2.jsonl s0.jsonl s1.jsonl --csv merged.csv 2>/dev/null
ok "merge --csv = sweep --csv (files in any order)" cmp direct.csv merged.csv
"$VBIX" merge s2.jsonl s0.jsonl s1.jsonl >stdout.csv 2>/dev/null
ok "merge without --csv: CSV on standard output" cmp direct.csv stdout.csv

# cut another way, on two threads (rows in the order they finish), and whole
"$VBIX" sweep "${A[@]}" --shard 0/2 --jobs 2 --jsonl t0.jsonl 2>/dev/null
"$VBIX" sweep "${A[@]}" --shard 1/2 --jobs 2 --jsonl t1.jsonl 2>/dev/null
"$VBIX" merge t0.jsonl t1.jsonl --json >t.json 2>/dev/null
ok "2 shards on 2 threads merge to the same JSON" cmp direct.json t.json
"$VBIX" sweep "${A[@]}" --jsonl all.jsonl 2>/dev/null
"$VBIX" merge all.jsonl --csv all.csv 2>/dev/null
ok "no --shard: the whole grid in one file (shard 0/1)" cmp direct.csv all.csv
ok "more shards than rows: shard 30/40 holds none" "$VBIX" sweep "${A[@]}" --shard 30/40 --jsonl empty.jsonl
ok "... a header alone" test "$(wc -l <empty.jsonl)" -eq 1

# Monte Carlo over road seeds: statistics merged = statistics swept
M=(--set sim.modes=3 --set road.class=C --vary road.seed=1:6:1 --vary vehicle.v0=20,25)
"$VBIX" sweep "${M[@]}" --stats --json >mc.json
for k in 0 1 2 3; do "$VBIX" sweep "${M[@]}" --shard $k/4 --jsonl m$k.jsonl; done
"$VBIX" merge m3.jsonl m1.jsonl m0.jsonl m2.jsonl --stats --json >mcm.json
ok "merge --stats --json = sweep --stats --json" cmp mc.json mcm.json
"$VBIX" sweep "${M[@]}" --stats --over vehicle.v0 >mc.csv
"$VBIX" merge m*.jsonl --stats --over vehicle.v0 >mcm.csv
ok "merge --stats --over = sweep --stats --over" cmp mc.csv mcm.csv

# ---- refused merges
expect 2 'merge: 8 of the 24 grid indices missing: 1, 4, 7, 10, 13, 16, 19, 22' merge s0.jsonl s2.jsonl --csv x.csv
ok "a refused merge writes nothing" test ! -e x.csv
cat s0.jsonl >s0dup.jsonl && sed -n 3p s1.jsonl >>s0dup.jsonl
expect 2 's0dup.jsonl:10: a row of another shard: grid index 4 is not in shard 0/3' merge s0dup.jsonl s1.jsonl s2.jsonl
"$VBIX" sweep "${A[@]}" --shard 0/2 --jsonl h0.jsonl 2>/dev/null
expect 2 'grid index 4 twice: h0.jsonl:[0-9]+ and s1.jsonl:3' merge h0.jsonl s1.jsonl s2.jsonl s0.jsonl
expect 2 'not merged: every grid index must be in exactly one file' merge s0.jsonl s1.jsonl s2.jsonl s1.jsonl
"$VBIX" sweep "${A[@]}" --set bridge.zeta=0.02 --shard 1/3 --jsonl other.jsonl 2>/dev/null
expect 2 "other.jsonl is another sweep than s0.jsonl \(spec [0-9a-f]{16}, not $hash\)" merge s0.jsonl other.jsonl s2.jsonl
"$VBIX" sweep "${A[@]}" --vary sim.start=static,rest --shard 1/3 --jsonl other.jsonl 2>/dev/null
expect 2 "other.jsonl is another sweep" merge s0.jsonl other.jsonl s2.jsonl
# a result edited by hand: the line no longer writes back to itself
sed '3s/"bridge_disp": 0\.0/"bridge_disp": 0.1/' s1.jsonl >edited.jsonl
ok "(the edit changed the file)" bash -c '! cmp -s s1.jsonl edited.jsonl'
expect 2 'edited.jsonl:3: the row does not read back' merge s0.jsonl edited.jsonl s2.jsonl
sed '1s/"bridge.zeta": 0.029999999999999999/"bridge.zeta": 0.02/' s1.jsonl >edited.jsonl
expect 2 "edited.jsonl:1: the header's hash does not match its definition" merge s0.jsonl edited.jsonl s2.jsonl
sed '4s/"spec": "[0-9a-f]*"/"spec": "0123456789abcdef"/' s1.jsonl >edited.jsonl
expect 2 'edited.jsonl:4: a row of another sweep' merge s0.jsonl edited.jsonl s2.jsonl
{ cat s1.jsonl; echo 'garbage'; } >garbage.jsonl
expect 2 'garbage.jsonl:10: not a JSON row' merge s0.jsonl garbage.jsonl s2.jsonl
head -c -100 s1.jsonl >cut.jsonl
expect 2 'cut.jsonl:9: a truncated last line.*--resume' merge s0.jsonl cut.jsonl s2.jsonl
expect 2 'direct.csv:1: not a vbix sweep shard' merge direct.csv
: >void.jsonl
expect 2 'void.jsonl: empty' merge void.jsonl
expect 2 'cannot read none.jsonl' merge none.jsonl
expect 1 'give the shard FILEs' merge --csv x.csv
expect 1 "unknown option '--jsonl'" merge s0.jsonl --jsonl x
expect 1 '--over crack.x goes with --stats' merge s0.jsonl --over crack.x

# ---- --resume: a file cut in the middle of a line, as a killed run leaves it
head -c -100 s1.jsonl >r1.jsonl
"$VBIX" sweep "${A[@]}" --shard 1/3 --resume r1.jsonl 2>r1.err
ok "resume: the cut line is dropped and said so" grep -q 'resume r1.jsonl: line 9 was cut short.*runs again' r1.err
ok "resume: no more than the missing row run" test "$(wc -l <r1.jsonl)" -eq 9
"$VBIX" merge s0.jsonl r1.jsonl s2.jsonl --json >r.json 2>/dev/null
ok "resumed shard merges to the same JSON" cmp direct.json r.json
cp s2.jsonl r2.jsonl
"$VBIX" sweep "${A[@]}" --shard 2/3 --resume r2.jsonl 2>/dev/null
ok "resume of a complete shard changes nothing" cmp s2.jsonl r2.jsonl # not even the order
head -c 30 s2.jsonl >r2.jsonl # not even the header is whole
"$VBIX" sweep "${A[@]}" --shard 2/3 --resume r2.jsonl 2>/dev/null
"$VBIX" merge s0.jsonl s1.jsonl r2.jsonl --csv r.csv 2>/dev/null
ok "resume of a cut header starts afresh" cmp direct.csv r.csv
"$VBIX" sweep "${A[@]}" --shard 0/3 --resume new.jsonl 2>/dev/null
ok "resume of a missing file writes it" same_rows s0.jsonl new.jsonl
expect 2 'resume r2.jsonl: the file holds shard 2/3, this is shard 1/3' sweep "${A[@]}" --shard 1/3 --resume r2.jsonl
expect 2 'resume s1.jsonl: the file holds another sweep' sweep "${A[@]}" --set bridge.zeta=0.02 --shard 1/3 --resume s1.jsonl
expect 2 'resume: garbage.jsonl:10: not a JSON row' sweep "${A[@]}" --shard 1/3 --resume garbage.jsonl
{ cat s1.jsonl; sed -n 3p s1.jsonl; } >twice.jsonl
expect 2 'twice.jsonl:10: grid index 4 again \(first on line 3\)' sweep "${A[@]}" --shard 1/3 --resume twice.jsonl
expect 1 'resume -: give a FILE' sweep "${A[@]}" --resume -
expect 2 'resume /dev/null: not a regular file' sweep "${A[@]}" --resume /dev/null

# a run killed (SIGKILL) while it works, once it has written two rows:
# resume completes it
K=(--set sim.dt=5e-5 --vary vehicle.v0=20:31:1)
"$VBIX" sweep "${K[@]}" --jobs 1 --jsonl killed.jsonl 2>/dev/null &
pid=$!
for _ in $(seq 3000); do
	[ "$(wc -l <killed.jsonl 2>/dev/null)" -ge 3 ] 2>/dev/null && break
	sleep 0.01
done
kill -KILL $pid 2>/dev/null
wait $pid 2>/dev/null
done_rows=$(($(wc -l <killed.jsonl) - 1))
ok "killed with rows still to run ($done_rows of 12 written)" test "$done_rows" -ge 2 -a "$done_rows" -lt 12
"$VBIX" sweep "${K[@]}" --jobs 2 --resume killed.jsonl 2>/dev/null
ok "killed and resumed: exit 0" test $? -eq 0
"$VBIX" merge killed.jsonl --csv killed.csv
"$VBIX" sweep "${K[@]}" --csv direct-k.csv
ok "killed, resumed and merged = the direct sweep" cmp direct-k.csv killed.csv

# ---- Slurm's array variables (no --shard): K = (ID - MIN) / STEP of COUNT
for id in 1 2 3; do
	SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_STEP=1 SLURM_ARRAY_TASK_COUNT=3 \
		"$VBIX" sweep "${A[@]}" --jsonl a$id.jsonl 2>/dev/null
done
ok "--array=1-3: task 2 is shard 1/3" same_rows s1.jsonl a2.jsonl
SLURM_ARRAY_TASK_ID=20 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_STEP=10 SLURM_ARRAY_TASK_COUNT=3 \
	"$VBIX" sweep "${A[@]}" --jsonl a.jsonl 2>/dev/null
ok "--array=0-20:10: task 20 is shard 2/3" same_rows s2.jsonl a.jsonl
SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 \
	"$VBIX" sweep "${A[@]}" --shard 0/3 --jsonl a.jsonl 2>/dev/null
ok "--shard wins over Slurm's variables" same_rows s0.jsonl a.jsonl
SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=3 \
	expect 1 'SLURM_ARRAY_TASK_ID=5, SLURM_ARRAY_TASK_MIN=0, .*COUNT=3: not shard K of N' sweep "${A[@]}" --jsonl a.jsonl
SLURM_ARRAY_TASK_ID=5 expect 1 'SLURM_ARRAY_TASK_COUNT=\(unset\)' sweep "${A[@]}" --jsonl a.jsonl
SLURM_ARRAY_TASK_ID=5 "$VBIX" sweep "${A[@]}" --csv a.csv 2>/dev/null
ok "Slurm's variables leave a sweep without --jsonl whole" cmp direct.csv a.csv

# ---- GNU parallel: the README's one-liner (the package is installed by setup.sh)
if command -v parallel >/dev/null; then
	parallel --will-cite -j 2 "$VBIX" sweep "${A[@]}" --jobs 1 --shard {}/4 --resume part{}.jsonl ::: 0 1 2 3 2>/dev/null
	"$VBIX" merge part*.jsonl --csv parallel.csv 2>/dev/null
	ok "GNU parallel, 4 shards, merged = the direct sweep" cmp direct.csv parallel.csv
else
	ok "GNU parallel is installed (./setup.sh installs it)" false
fi

# ---- bad --shard values and combinations
expect 1 'sweep: --shard 5/4: K must be 0..3' sweep "${A[@]}" --shard 5/4 --jsonl x.jsonl
expect 1 'sweep: --shard 4/4: K must be 0..3' sweep "${A[@]}" --shard 4/4 --jsonl x.jsonl
expect 1 'sweep: --shard 0/0: N must be 1..100000' sweep "${A[@]}" --shard 0/0 --jsonl x.jsonl
expect 1 "sweep: --shard 'abc': expected K/N, two integers with 0 <= K < N <= 100000" sweep "${A[@]}" --shard abc --jsonl x.jsonl
for bad in 1/ /4 -1/4 1/-4 1/4x ' 1/4' 1.5/4 99999999999999999999/4; do
	expect 1 "sweep: --shard '$bad': expected K/N" sweep "${A[@]}" --shard "$bad" --jsonl x.jsonl
done
expect 1 '--shard needs K/N' sweep "${A[@]}" --jsonl x.jsonl --shard
expect 1 '--shard 1/4 goes with --jsonl FILE or --resume FILE' sweep "${A[@]}" --shard 1/4 --csv x.csv
expect 1 '--jsonl writes a shard file; --json, --csv and --stats are for vbix merge' sweep "${A[@]}" --jsonl x.jsonl --stats
expect 1 '--jsonl x.jsonl and --resume y.jsonl: give one' sweep "${A[@]}" --jsonl x.jsonl --resume y.jsonl
ok "no file left by refused options" test ! -e x.jsonl

# ---- every write checked
if [ -w /dev/full ]; then
	expect 6 'sweep: cannot write /dev/full: No space left on device' sweep "${A[@]}" --jsonl /dev/full
	"$VBIX" sweep "${A[@]}" --jsonl - >/dev/full 2>err
	ok "--jsonl - to a full stdout: exit 6" test $? -eq 6
	ok "... and says so" grep -q 'sweep: cannot write standard output: No space left on device' err
	expect 6 'merge: cannot write /dev/full' merge s0.jsonl s1.jsonl s2.jsonl --csv /dev/full
	"$VBIX" merge s0.jsonl s1.jsonl s2.jsonl --json >/dev/full 2>err
	ok "merge --json to a full stdout: exit 6" test $? -eq 6
fi
"$VBIX" sweep --set sim.modes=3 --vary vehicle.v0=10:50:0.1 --jsonl - 2>/dev/null | head -c 10 >/dev/null
ok "--jsonl - into a closed pipe: 141, quietly" test "${PIPESTATUS[0]}" -eq 141
expect 6 'cannot write nodir/x.jsonl: No such file' sweep "${A[@]}" --jsonl nodir/x.jsonl
"$VBIX" sweep "${A[@]}" --jsonl - >stdout.jsonl 2>/dev/null
ok "--jsonl - writes standard output" same_rows all.jsonl stdout.jsonl

summary
