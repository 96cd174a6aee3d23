#!/bin/sh
# figures.sh: every figure of the paper, main text and appendix, and the
# figures beyond it (delta, capacity-delay, timeline), into a directory,
# from one paper-size sweep (20,000 log-uniform samples x 2
# modes x 6 P_A, seed 1; about 8 s on 2 cores) and one ideal sweep; and
# the second case study's from a planner trained on the synthetic
# demonstrations and its atc sweep, and Heathrow 27L's from its real
# arrivals (3.8 minutes on 2 cores from scratch, 29 s with the sweeps and
# models kept; it says how long before it starts).
#   render/figures.sh RWYCAP OUTDIR
# The sweeps are kept (OUTDIR/paper.csv, ideal.csv, steady.csv) and reused when
# present, as are the planner's model and sweep (OUTDIR/atc-*.csv); the
# analysis tables go to OUTDIR/tables.
set -eu
rwycap=$1
out=$2
mkdir -p "$out/tables"
# how long, before it starts: seconds on 2 quiet cores of what is not kept
# (measured: 133 s from scratch, 27 s with all kept, 92 s of it the case study)
est=27
[ -s "$out/paper.csv" ] || est=$((est + 3))
[ -s "$out/ideal.csv" ] || est=$((est + 1))
[ -s "$out/steady.csv" ] || est=$((est + 5))
[ -s "$out/atc-model.csv" ] || est=$((est + 13))
[ -s "$out/atc-sweep.csv" ] || est=$((est + 90))
[ -s "$out/lhr-model.csv" ] || est=$((est + 5))
[ -s "$out/lhr-sweep.csv" ] || est=$((est + 6))
echo "figures.sh: about $((est / 60)) min $((est % 60)) s on 2 quiet cores (the sweeps and models" \
    "in $out are kept and reused)"
# every sweep with --resume: one an interrupted run left is completed, a
# whole one taken as it is (models are written whole or not at all)
"$rwycap" sweep --samples 20000 --seed 1 --resume --quiet -o "$out/paper.csv"
"$rwycap" sweep --ideal --samples 20000 --seed 1 --resume --quiet -o "$out/ideal.csv"
# the steady state (beyond the paper): ten hours after a one-hour warmup,
# drained, on a grid at P_A 0.8 (about 20 s)
"$rwycap" sweep --design grid --grid-si 2,54,2 --grid-dw 2,54,2 \
    --pa 0.8 --reps 4 --horizon 36000 --warmup 3600 --drain --seed 1 --resume --quiet \
    -o "$out/steady.csv"
"$rwycap" analyze --outdir "$out/tables" "$out/paper.csv"
"$rwycap" analyze --validation "$out/ideal.csv" -o "$out/tables/validation.csv"

fig() { # NAME FIGURE ARGS...: PNG and PDF
    name=$1; shift
    for ext in png pdf; do
        "$rwycap" render "$@" -o "$out/$name.$ext"
    done
    echo "  $out/$name.png, .pdf"
}
fig schematic schematic --lambda-dw 40 --at 2400
fig link link --pa 0.8
fig uncertainty uncertainty
for m in throughput immediate holding; do
    fig "contours-$m" contours --metric $m --input "$out/paper.csv"
    fig "contours-$m-appendix" contours --metric $m --pa 0.9,0.7,0.5 --input "$out/paper.csv"
    fig "curves-$m" curves --metric $m --pa 1,0.6 --input "$out/paper.csv"
done
fig slope slope --pa 0.8 --input "$out/paper.csv"
fig slope-steady slope --pa 0.8 --input "$out/steady.csv"
fig validation validation --input "$out/ideal.csv"

# beyond the paper: what the link costs, capacity against delay, one run
fig delta-throughput delta --metric throughput --ci-mask 0.05 --input "$out/paper.csv"
fig delta-holding delta --metric holding --input "$out/paper.csv"
fig delta-voice delta --against voice --metric holding --pa 0.9,0.7,0.5 --ci-mask 0.2 --input "$out/paper.csv"
fig capacity-delay capacity-delay --pa 1,0.8,0.6 --input "$out/paper.csv"
fig timeline timeline --horizon 14400 --lambda-dw 20 --window 900

# the second case study: the planner against its demonstrations, the
# augmented scenarios of the paper (8 + 7 and 24 + 27) and the sweep
[ -s "$out/atc-model.csv" ] || "$rwycap" atc train -q -o "$out/atc-model.csv"
"$rwycap" atc sweep -m "$out/atc-model.csv" --resume -q -o "$out/atc-sweep.csv"
"$rwycap" atc demo -o "$out/atc-demo.csv"
"$rwycap" atc eval -m "$out/atc-model.csv" --plans "$out/atc-plans.csv" -o "$out/tables/atc-eval.txt"
"$rwycap" atc eval -m "$out/atc-model.csv" --format csv -o "$out/tables/atc-eval.csv"
"$rwycap" analyze "$out/atc-sweep.csv" -o "$out/tables/atc-surfaces.csv"
for n in "8 7" "24 27"; do
    set -- $n
    "$rwycap" atc sweep -m "$out/atc-model.csv" --dw "$1" --si "$2" --pa 1 --reps 1 -q \
        --flown "$out/atc-d$1s$2.csv" -o "$out/tables/atc-d$1s$2.csv"
    fig "atc-entry-d$1s$2" atc-entry --input "$out/atc-d$1s$2.csv" --tracks "$out/atc-demo.csv"
    fig "atc-tracks-d$1s$2" atc-tracks --input "$out/atc-d$1s$2.csv" --instants 900,1800,2700,3600
done
fig atc-groups atc-groups --input "$out/tables/atc-eval.csv"
fig atc-tracks atc-tracks --input "$out/atc-plans.csv" --tracks "$out/atc-demo.csv" --instants 600,1200,1800,2400
for m in throughput immediate holding; do
    fig "contours-atc-$m" contours --metric $m --pa 1,0.8,0.6 --input "$out/atc-sweep.csv"
done

# real tracks: Heathrow 27L (data/egll), trained on the 12 arrivals landing
# before 13:41:40 UTC and evaluated on the 12 after; then the case study
# from two of its arrivals: the downwind medoid and, as the other stream,
# BAW80KA (every arrival of that hour flew a downwind leg, so none is
# straight-in by its path)
egll=$(dirname "$0")/../data/egll/egll-27L.csv
lhr="--tracks $egll --runway 51.465,-0.434,23.5,269.7"
[ -s "$out/lhr-model.csv" ] || "$rwycap" atc train $lhr --landed 0,1501681300 -q -o "$out/lhr-model.csv"
"$rwycap" atc eval -m "$out/lhr-model.csv" $lhr --landed 1501681300,2e9 --plans "$out/lhr-plans.csv" \
    -o "$out/tables/lhr-eval.txt" 2> /dev/null
"$rwycap" atc sweep -m "$out/lhr-model.csv" $lhr --landed 0,1501681300 \
    --ref-si BAW80KA-fdaaa7 --resume -q -o "$out/lhr-sweep.csv"
fig lhr-tracks atc-tracks --input "$out/lhr-plans.csv" $lhr --instants 1501681380,1501681560,1501681740,1501681920
fig lhr-plans atc-tracks --input "$out/lhr-plans.csv" $lhr
fig contours-lhr-holding contours --metric holding --pa 1,0.8,0.6 --input "$out/lhr-sweep.csv"
