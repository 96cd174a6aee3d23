#!/bin/sh
# test_golden.sh: without the options of the extensions beyond the paper's
# one-class model, rwycap's outputs are byte for byte those of the build
# before them.  tests/data/golden was written by rwycap at commit 2b21a29
# (the last before the separation physics, issue 26) with the commands
# below; with a fleet on both streams and the new keys at their defaults
# the simulated metrics are the same too (only the printed betas changed,
# on purpose: so its sweep is compared without its beta columns).  A
# change that moves any of these is a change of the paper's numbers:
# regenerate the files only on purpose, saying why.
. "${srcdir:-.}/tests/lib.sh"
golden=${srcdir:-.}/tests/data/golden
case $golden in /*) ;; *) golden=$(pwd)/$golden ;; esac
cd "$tmp" || exit 1

"$RWYCAP" sweep --samples 20 --reps 1 -o sweep.csv --quiet || fail "sweep"
check "the paper's log-uniform sweep, 240 rows" cmp -s sweep.csv "$golden/sweep.csv"
"$RWYCAP" sweep --design grid --grid-si 10,50,20 --grid-dw 10,50,20 --reps 2 --pa 1,0.6 -o grid.csv --quiet || fail "grid"
check "a grid sweep" cmp -s grid.csv "$golden/grid.csv"
"$RWYCAP" run --reps 50 -o run.txt --trace trace.csv || fail "run"
check "run's text report" cmp -s run.txt "$golden/run.txt"
check "its trace" cmp -s trace.csv "$golden/trace.csv"
"$RWYCAP" run --reps 50 --format csv -o run.csv || fail "run csv"
check "run's CSV report" cmp -s run.csv "$golden/run.csv"
"$RWYCAP" theory --grid-si 10,50,10 --grid-dw 10,50,10 -o theory.csv || fail "theory"
check "theory's closed forms" cmp -s theory.csv "$golden/theory.csv"
"$RWYCAP" analyze --outdir tables sweep.csv || fail "analyze"
check "analyze's slope fits" cmp -s tables/slope.csv "$golden/tables/slope.csv"
"$RWYCAP" sweep --samples 10 --reps 1 --fleet large=0.7,heavy=0.3 --rot 48,11 -o fleet.csv --quiet || fail "fleet sweep"
grep -v '^#' fleet.csv | cut -d, -f1-4,7- > fleet-metrics.csv
check "a fleet and occupancy on both streams: the same metrics at the same Lambdas" \
    cmp -s fleet-metrics.csv "$golden/fleet-metrics.csv"
"$RWYCAP" run --reps 20 --fleet large=0.7,heavy=0.3 --rot 48,11 --trace fleet-trace.csv -o /dev/null || fail "fleet trace"
check "and the same trace, aircraft by aircraft" cmp -s fleet-trace.csv "$golden/fleet-trace.csv"
finish
