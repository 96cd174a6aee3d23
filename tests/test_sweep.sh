#!/bin/sh
# test_sweep.sh: `rwycap sweep`, `theory` and `analyze` from the outside.
#  - the same file, byte for byte, for 1, 2 and 3 threads, and under
#    `mpirun -np 2` when built with MPI;
#  - interrupted by SIGINT, SIGTERM or SIGKILL mid-run, --resume ends with
#    exactly the uninterrupted file; --resume refuses other settings;
#  - an ideal grid sweep (10 h per replication) against the closed form:
#    rms < 0.6 and max < 2.5 aircraft per hour over the cells (measured
#    0.33 and 1.25);
#  - theory's numbers, analyze's tables, and every bad input (exit 2).
. "$(dirname "$0")/lib.sh"

# Runs in its own directory so that the -o name, which the header records,
# is the same for every run compared.
sweep_in() { d=$tmp/$1; shift; mkdir -p "$d" && (cd "$d" && "$RWYCAP" sweep "$@"); }

# ---- determinism ------------------------------------------------------------
sweep_in t1 --samples 400 --threads 1 -o s.csv || fail "sweep 1 thread"
sweep_in t2 --samples 400 --threads 2 -o s.csv || fail "sweep 2 threads"
sweep_in t3 --samples 400 -o s.csv --threads 3 || fail "sweep 3 threads"
check "2 threads write the 1-thread file" cmp -s "$tmp/t1/s.csv" "$tmp/t2/s.csv"
check "3 threads write the 1-thread file" cmp -s "$tmp/t1/s.csv" "$tmp/t3/s.csv"
check "rows: 400 samples x 2 modes x 6 P_A" test "$(grep -vc '^#' "$tmp/t1/s.csv")" -eq 4801
check "header records the command" grep -q '^# command: rwycap sweep --samples 400 -o s.csv$' "$tmp/t1/s.csv"
sweep_in abbr --samples 400 --thr 2 --qui -o s.csv || fail "sweep, options abbreviated"
check "abbreviated --threads and --quiet are not recorded either" cmp -s "$tmp/t1/s.csv" "$tmp/abbr/s.csv"
sweep_in nl --samples 3 --quiet -o "$(printf 'n\nl.csv')" || fail "a newline in the name"
check "a newline in the file name stays in one header line" grep -q "^# command: rwycap sweep --samples 3 -o \$'n\\\\x0al.csv'$" "$tmp/nl/$(printf 'n\nl.csv')"
check "header records the params" grep -q '^# params: tsep=64 .* horizon=3600 .*ideal=false$' "$tmp/t1/s.csv"
check "columns" grep -q '^sample,rep,lambda_si,lambda_dw,beta_si,beta_dw,mode,pa,throughput,immediate_fraction,mean_hold_s,n_straight_in,n_downwind,n_merged,n_unmerged,n_immediate$' "$tmp/t1/s.csv"
check "every row has 16 fields" awk -F, '!/^#/ && NF != 16 { bad = 1 } END { exit bad }' "$tmp/t1/s.csv"
check "common random numbers: one arrival count per sample" awk -F, '
    /^[0-9]/ { k = $1; if (k in si && (si[k] != $12 || dw[k] != $13)) bad = 1; si[k] = $12; dw[k] = $13 }
    END { exit bad }' "$tmp/t1/s.csv"
sweep_in seed2 --samples 400 --seed 2 -o s.csv || fail "seed 2"
check "the seed matters" sh -c "! cmp -s '$tmp/t1/s.csv' '$tmp/seed2/s.csv'"
"$RWYCAP" sweep --samples 50 --quiet > "$tmp/stdout.csv" || fail "sweep to stdout"
check "standard output by default" test "$(grep -vc '^#' "$tmp/stdout.csv")" -eq 601

if [ "${RWYCAP_MPI:-no}" = yes ] && command -v "${MPIRUN:-mpirun}" >/dev/null 2>&1; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    mkdir -p "$tmp/mpi"
    (cd "$tmp/mpi" && "${MPIRUN:-mpirun}" -np 2 --oversubscribe "$RWYCAP" sweep \
        --samples 400 --threads 1 -o s.csv) > "$tmp/mpi.log" 2>&1 || { fail "mpirun"; cat "$tmp/mpi.log" >&2; }
    check "mpirun -np 2 writes the single-machine file" cmp -s "$tmp/t1/s.csv" "$tmp/mpi/s.csv"
    mkdir -p "$tmp/mpi2"
    head -n 2000 "$tmp/t1/s.csv" > "$tmp/mpi2/s.csv"
    (cd "$tmp/mpi2" && "${MPIRUN:-mpirun}" -np 2 --oversubscribe "$RWYCAP" sweep \
        --samples 400 --threads 1 -o s.csv --resume) > "$tmp/mpi.log" 2>&1 || fail "mpirun --resume"
    check "mpirun --resume completes a partial file" cmp -s "$tmp/t1/s.csv" "$tmp/mpi2/s.csv"
else
    echo "MPI not built (configure --with-mpi) or mpirun missing: MPI run not compared"
fi

# ---- interruption and resume ----------------------------------------------------
# ten-hour rows, so that the sweep still runs when the signal comes (about
# 2 s on 2 threads; one-hour rows took 0.3 s)
big="--samples 6000 --horizon 36000"
sweep_in full $big --threads 2 -o s.csv || fail "full sweep"
rows_full=$(grep -vc '^#' "$tmp/full/s.csv")
for sig in INT TERM KILL; do
    d=$tmp/r$sig
    mkdir -p "$d"
    (cd "$d" && exec env --default-signal=INT "$RWYCAP" sweep $big --threads 2 -o s.csv) 2>/dev/null &
    pid=$!
    sleep 0.4
    kill -$sig "$pid" 2>/dev/null
    wait "$pid"
    st=$?
    rows=$(grep -vc '^#' "$d/s.csv")
    if [ "$rows" -ge "$rows_full" ]; then
        echo "SIG$sig came too late to interrupt (the machine is fast); resume still checked"
    fi
    check "SIG$sig: killed by the signal ($st)" test "$st" -gt 128
    if [ "$sig" != KILL ]; then
        check "SIG$sig: only whole rows" awk -F, '!/^#/ && NF != 16 { bad = 1 } END { exit bad }' "$d/s.csv"
    fi
    (cd "$d" && "$RWYCAP" sweep $big --threads 1 -o s.csv --resume) || fail "resume after SIG$sig"
    check "SIG$sig then --resume gives the uninterrupted file" cmp -s "$tmp/full/s.csv" "$d/s.csv"
done
(cd "$tmp/rINT" && "$RWYCAP" sweep $big -o s.csv --resume 2>"$tmp/err")
check "resuming a complete file changes nothing" cmp -s "$tmp/full/s.csv" "$tmp/rINT/s.csv"
(cd "$tmp/rINT" && "$RWYCAP" sweep $big --pa 0.5 -o s.csv --resume 2>"$tmp/err"); st=$?
check "resume with other settings: exit 2 ($st)" test "$st" -eq 2
check "resume with other settings: says which line" grep -q "s.csv:5: written with other settings" "$tmp/err"
check "resume with other settings leaves the file" cmp -s "$tmp/full/s.csv" "$tmp/rINT/s.csv"
# a file of other random streams (an older rwycap wrote no generator line)
grep -v '^# generator:' "$tmp/full/s.csv" > "$tmp/rINT/old.csv"
(cd "$tmp/rINT" && "$RWYCAP" sweep $big -o old.csv --resume 2>"$tmp/err"); st=$?
check "resume of a file without the generator line: exit 2 ($st)" test "$st" -eq 2
check "and says an older rwycap wrote it, with its line" \
    grep -q "old.csv:8: no '# generator:' line: written by an older rwycap, whose random streams (MT19937) differ" "$tmp/err"
check "and is one line" test "$(wc -l < "$tmp/err")" -eq 1
sed 's/^# generator: xoshiro256\*\*/# generator: mt19937/' "$tmp/full/s.csv" > "$tmp/rINT/other.csv"
(cd "$tmp/rINT" && "$RWYCAP" sweep $big -o other.csv --resume 2>"$tmp/err"); st=$?
check "a generator line of other streams: exit 2, both named ($st)" sh -c \
    "test $st -eq 2 && grep -q \"other.csv:8: drawn from other random streams ('mt19937 keyed .*' here, 'xoshiro256\*\* keyed .*' now)\" '$tmp/err'"

# ---- the ideal sweep against the closed form ---------------------------------------
sweep_in ideal --ideal --design grid --grid-si 3,51,4 --grid-dw 3,51,4 --reps 10 \
    --horizon 36000 -o g.csv || fail "ideal sweep"
check "an ideal sweep is datalink at P_A 1 only" awk -F, '/^[0-9]/ && ($7 != "datalink" || $8 != 1) { bad = 1 } END { exit bad }' "$tmp/ideal/g.csv"
"$RWYCAP" analyze --validation --bin 2 "$tmp/ideal/g.csv" -o "$tmp/val.csv" > "$tmp/val.txt" || fail "analyze --validation"
cat "$tmp/val.txt"
check "validation prints rms= and max=" grep -q '^rms=[0-9.]* max=[0-9.]* ' "$tmp/val.txt"
check "validation: rms < 0.6 and max < 2.5 aircraft per hour" awk '{ split($1, a, "="); split($2, b, "="); exit !(a[2] < 0.6 && b[2] < 2.5) }' "$tmp/val.txt"
check "validation table written with its summary" grep -q '^# rms=' "$tmp/val.csv"
check "validation covers the 169 grid nodes" test "$(grep -vc '^#' "$tmp/val.csv")" -eq 170

# ---- steady state: warmup and drain in every row, their columns, analyze ---------------
# (4 replications: the verdict calls growth by half of the first half's
# holding overload whatever the interval says, and at 2 the light cell's
# growth, sd ~40 s against a first half of ~135 s, crosses that in ~5% of
# seeds)
ss="--design grid --grid-si 20,40,20 --grid-dw 10,30,20 --reps 4 --pa 1 --modes voice --horizon 36000 --warmup 3600 --drain --quiet"
sweep_in ss $ss -o s.csv || fail "steady sweep"
f=$tmp/ss/s.csv
check "steady sweep: drain=true in its params" grep -q '^# params: .* warmup=3600 .*ideal=false drain=true$' "$f"
check "and the steady-state columns after the others" grep -q '^sample,.*,n_immediate,ss_n,ss_hold_s,hold_p50_s,hold_p90_s,hold_p95_s,hold_max_s,hold_growth_s,ss_stuck$' "$f"
check "every row has 24 fields" awk -F, '!/^#/ && NF != 24 { bad = 1 } END { exit bad }' "$f"
# a sweep row is the replication run gives: the unit's streams are run's rep 0
one=$(cd "$tmp" && "$RWYCAP" sweep --design grid --grid-si 20,20,1 --grid-dw 10,10,1 --reps 1 --pa 1 --modes voice --horizon 36000 --warmup 3600 --drain --quiet | awk -F, '/^0,0,/ { print $9, $11, $18, $21 }')
want=$("$RWYCAP" run --beta-si 20 --beta-dw 10 --horizon 36000 --warmup 3600 --drain --reps 1 --format json | jq -r '"\(.throughput.mean) \(.mean_hold_s.mean) \(.steady.mean_hold_s.mean) \(.steady.hold_p95_s.mean)"')
check "a steady sweep's row is run's replication: throughput, holding, ss holding, p95 ($one; $want)" \
    awk -v a="$one" -v b="$want" 'BEGIN { n = split(a, x, " "); split(b, y, " "); if (n != 4) exit 1
        for (i = 1; i <= 4; i++) if ((x[i] - y[i])^2 > 1e-12 * y[i]^2) exit 1 }'
check "n_unmerged counts those still holding at the horizon, not entries less merges" \
    awk -F, '/^[0-9]/ && ($15 < 0 || $15 > $13) { bad = 1 } END { exit bad }' "$f"
cp "$f" "$tmp/ss/torn.csv"
head -c -40 "$f" > "$tmp/ss/torn.csv"
(cd "$tmp/ss" && "$RWYCAP" sweep $ss -o torn.csv --resume) || fail "steady resume"
check "a steady sweep resumes to the same file" cmp -s "$f" "$tmp/ss/torn.csv"
# a warm-up without a drain: rows whose merges all entered before the
# warm-up have no holding (its population is the entrants after it)
(cd "$tmp/ss" && "$RWYCAP" sweep --warmup 1800 --samples 300 --quiet -o w.csv) || fail "warmup sweep"
check "some of its rows have merges but no holding (the headline's population)" \
    awk -F, '/^[0-9]/ && $14 > 0 && $11 == "" { found = 1 } END { exit !found }' "$tmp/ss/w.csv"
check "and each row's holding is its ss_hold_s" \
    awk -F, '/^[0-9]/ && $11 != $18 { bad = 1 } END { exit bad }' "$tmp/ss/w.csv"
head -c 20000 "$tmp/ss/w.csv" > "$tmp/ss/w2.csv"
(cd "$tmp/ss" && "$RWYCAP" sweep --warmup 1800 --samples 300 --quiet -o w2.csv --resume) ||
    fail "warmup sweep resumed"
check "and it resumes to the same file" cmp -s "$tmp/ss/w.csv" "$tmp/ss/w2.csv"
sed 's/^\(1,0,.*\),[^,]*$/\1,x/' "$f" > "$tmp/ss/bad.csv"
check "a garbled steady-state field is refused on --resume" sh -c \
    "cd '$tmp/ss' && '$RWYCAP' sweep $ss -o bad.csv --resume 2>&1 | grep -q 'bad.csv:1[0-9]: not row .* steady-state columns'"
cut -d, -f1-16 "$f" > "$tmp/ss/cut.csv"
check "a header that says warmup and drain without the steady-state columns is refused" sh -c \
    "'$RWYCAP' analyze '$tmp/ss/cut.csv' 2>&1 | grep -q 'cut.csv:10: its header says warmup=3600 drain=true, yet the steady-state columns'"
awk -F, 'BEGIN { OFS = "," } /^[0-9]/ && !done { t = $21; $21 = $19; $19 = t; done = 1 } { print }' "$f" > "$tmp/ss/order.csv"
check "quantiles out of order are refused on --resume" sh -c \
    "cd '$tmp/ss' && '$RWYCAP' sweep $ss -o order.csv --resume 2>&1 | grep -q 'quantiles out of order'"
"$RWYCAP" analyze --table curves --bands 0,30,60 "$f" -o "$tmp/ss/curves.csv" || fail "analyze steady"
check "analyze says the holding is the steady state's" grep -q 'hold=steady' "$tmp/ss/curves.csv"
check "and carries p95, growth and the verdict" grep -q ',theory_throughput,p95_n,p95_mean,p95_sd,p95_ci95,growth_n,growth_mean,growth_sd,growth_ci95,stable$' "$tmp/ss/curves.csv"
# the cell at beta_SI 20, beta_DW 10 (band 0-30, bin 10-12): the mean of its rows' ss_hold_s
want=$(awk -F, '/^[0-9]/ && $5 == 20 && $6 == 10 { s += $18; n++ } END { printf "%.10g", s / n }' "$f")
check "a cell's holding is the mean of its rows' ss_hold_s ($want)" awk -F, -v w="$want" '
    NR > 2 && $3 == 0 && $5 == 10 { found = 1; if (($18 - w)^2 > 1e-18 + 1e-18 * w^2) bad = 1 }
    END { exit bad || !found }' "$tmp/ss/curves.csv"
check "the light cell is stable, the overloaded one (beta_SI 40, beta_DW 30) not" awk -F, '
    NR > 2 && $3 == 0 && $5 == 10 { a = $NF } NR > 2 && $3 == 30 && $5 == 30 { b = $NF }
    END { exit !(a == 1 && b == 0) }' "$tmp/ss/curves.csv"
cat "$tmp/t1/s.csv" > "$tmp/ss/mixed1.csv"
check "a steady and a one-hour sweep are not analysed together" sh -c \
    "'$RWYCAP' analyze '$f' '$tmp/t1/s.csv' 2>&1 | grep -q 'a sweep of one horizon, the other files steady-state ones'"

# ---- theory ---------------------------------------------------------------------------
"$RWYCAP" theory --grid-si 28,28,1 --grid-dw 10,20,10 -o "$tmp/th.csv" || fail "theory"
check "theory: beta_max(28) = 44.5257" awk -F, '$1 == 28 && $2 == 10 { exit !(($5 - 44.5257)^2 < 1e-8 && $6 == 38) }' "$tmp/th.csv"
check "theory: min(beta_max, 28 + 20)" awk -F, '$1 == 28 && $2 == 20 { exit !(($6 - 44.5257)^2 < 1e-8) }' "$tmp/th.csv"
check "theory: immediate closed form" awk -F, '$1 == 28 && $2 == 10 { L = 3600 / (3600/28 - 64) / 3600 * 64; exit !(($7 - exp(-L) / (1 + L))^2 < 1e-16) }' "$tmp/th.csv"
check "theory: default grid is 28 x 28" test "$("$RWYCAP" theory | grep -vc '^#')" -eq 785

# ---- analyze's tables ----------------------------------------------------------------------
"$RWYCAP" analyze --outdir "$tmp/tables/new" "$tmp/t1/s.csv" || fail "analyze --outdir"
for t in surfaces curves slope; do
    check "analyze made the folder and wrote $t.csv" test -s "$tmp/tables/new/$t.csv"
done
mv "$tmp/tables/new"/* "$tmp/tables"
check "surfaces: counts add up to the rows" awk -F, '/^(voice|datalink)/ { n += $9 } END { exit !(n == 4800) }' "$tmp/tables/surfaces.csv"
check "slope table has 12 groups x 5 bands of fits at most" awk -F, '/^(voice|datalink)/ { n++ } END { exit !(n > 0 && n <= 60) }' "$tmp/tables/slope.csv"
"$RWYCAP" analyze --table curves "$tmp/t1/s.csv" "$tmp/t2/s.csv" > "$tmp/c2.csv" || fail "two files"
check "two files pool their rows" awk -F, '/^(voice|datalink)/ { n += $9 } END { exit !(n == 9600) }' "$tmp/c2.csv"

# ---- scenario files with sweep ----------------------------------------------------------
printf '[scenario]\npa = 0.7\nlambda_si = 60\nmode = datalink\n' > "$tmp/s.ini"
"$RWYCAP" sweep --samples 5 --config "$tmp/s.ini" > "$tmp/ini.csv" 2> "$tmp/ini.err" || fail "sweep --config"
check "scenario pa and mode make one-element lists" grep -q '^# pa: 0.7$' "$tmp/ini.csv"
check "scenario mode" grep -q '^# modes: datalink$' "$tmp/ini.csv"
check "scenario lambda_si is ignored, with a warning" grep -q "lambda_si: set by the sweep design; ignored" "$tmp/ini.err"

# ---- bad input -------------------------------------------------------------------------------
expect_bad() { pat=$1; shift; bad_input "$tmp/out.csv" "$pat" "$RWYCAP" "$@"; }
expect_bad "\-\-design: 'foo' is not a design" sweep --design foo -o "$tmp/out.csv"
expect_bad "\-\-samples: '0' is not an integer" sweep --samples 0 -o "$tmp/out.csv"
expect_bad "\-\-lambda-range: '5,1' is not a range" sweep --lambda-range 5,1 -o "$tmp/out.csv"
expect_bad "\-\-grid-si: '0,10,1' is not a grid" sweep --design grid --grid-si 0,10,1 -o "$tmp/out.csv"
expect_bad "grid-si: 2,60,2 is not a grid" sweep --design grid --grid-si 2,60,2 -o "$tmp/out.csv"
expect_bad "\-\-pa: 0 is out of range; allowed (0, 1]" sweep --pa 0,1 -o "$tmp/out.csv"
expect_bad "\-\-pa: 'x' is not a number" sweep --pa 1,x -o "$tmp/out.csv"
expect_bad "\-\-modes: 'radio' is not a mode" sweep --modes radio -o "$tmp/out.csv"
expect_bad "\-\-modes: '' is not a mode" sweep --modes ,voice -o "$tmp/out.csv"
expect_bad "\-\-pa: '1,,0.5' has an empty value" sweep --pa 1,,0.5 -o "$tmp/out.csv"
expect_bad "\-\-pa: '0.5,0.5' names 0.5 twice" sweep --pa 0.5,0.5 -o "$tmp/out.csv"
expect_bad "\-\-pa: 1.0000001 is out of range" sweep --pa 1.0000001 -o "$tmp/out.csv"
expect_bad "\-\-modes: 'voice,voice' names a mode twice" sweep --modes voice,voice -o "$tmp/out.csv"
expect_bad "\-\-resume: needs -o FILE" sweep --resume
expect_bad "\-\-lambda-si: unknown option" sweep --lambda-si 5 -o "$tmp/out.csv"
expect_bad "\-\-pa: conflicts with \-\-ideal" sweep --ideal --pa 0.5 -o "$tmp/out.csv"
expect_bad "\-\-horizon: 0 is out of range" sweep --horizon 0 -o "$tmp/out.csv"
expect_bad "\-o $tmp/nodir/x.csv: No such file or directory" sweep --samples 3 -o "$tmp/nodir/x.csv"
expect_bad "no sweep CSV given" analyze
expect_bad "$tmp/missing.csv: No such file or directory" analyze "$tmp/missing.csv"
printf 'beta_si,beta_dw,mode,pa,throughput,mean_hold_s\n' > "$tmp/bad1.csv"
expect_bad "bad1.csv:1: no column 'immediate_fraction'" analyze "$tmp/bad1.csv"
printf '# x\nbeta_si,beta_dw,mode,pa,throughput,immediate_fraction,mean_hold_s\n1,2,voice,1,3,0.5,1\n1,2,voice,1,oops,0.5,1\n' > "$tmp/bad2.csv"
expect_bad "bad2.csv:4: column 'throughput': 'oops'" analyze "$tmp/bad2.csv"
printf 'beta_si,beta_dw,mode,pa,throughput,immediate_fraction,mean_hold_s\n' > "$tmp/empty.csv"
expect_bad "empty.csv: no rows" analyze "$tmp/empty.csv"
expect_bad "\-\-validation: .* is not an \-\-ideal sweep" analyze --validation "$tmp/t1/s.csv"
expect_bad "\-\-bin: '0' is out of range" analyze --bin 0 "$tmp/t1/s.csv"
expect_bad "\-\-bands: '5': need at least two band edges" analyze --bands 5 "$tmp/t1/s.csv"
expect_bad "\-\-table: 'foo' is not a table" analyze --table foo "$tmp/t1/s.csv"
: > "$tmp/afile"
expect_bad "\-\-outdir $tmp/afile: not a directory" analyze --outdir "$tmp/afile" "$tmp/t1/s.csv"
expect_bad "\-o $tmp/t1/s.csv: the same file as the input" analyze -o "$tmp/t1/s.csv" "$tmp/t1/s.csv"
expect_bad "\-\-grid-si: rates must stay below 3600 / tsep" theory --grid-si 2,60,2 -o "$tmp/out.csv"
expect_bad '\-\-tsep: -1 is out of range; allowed (0, inf) s' theory --tsep -1

# ---- the progress bar ---------------------------------------------------------------------------
if command -v script >/dev/null 2>&1; then
    script -qec "'$RWYCAP' sweep --samples 300 -o '$tmp/p.csv'" /dev/null > "$tmp/tty.txt" 2>&1
    check "a progress bar on a terminal" grep -q '100% \[##############################\] 3600/3600 rows' "$tmp/tty.txt"
    script -qec "'$RWYCAP' sweep --samples 300 --quiet -o '$tmp/p.csv'" /dev/null > "$tmp/tty2.txt" 2>&1
    check "--quiet silences it" test ! -s "$tmp/tty2.txt"
fi
"$RWYCAP" sweep --samples 300 -o "$tmp/p.csv" 2> "$tmp/pipe.txt"
check "silent when standard error is not a terminal" test ! -s "$tmp/pipe.txt"

finish
