#!/bin/sh
# figures.sh: every figure of the paper, main text and appendix, into a
# directory, from one paper-size sweep (20,000 log-uniform samples x 2
# modes x 6 P_A, seed 1; about 8 s on 2 cores) and one ideal sweep.
#   render/figures.sh RWYCAP OUTDIR
# The sweeps are kept (OUTDIR/paper.csv, OUTDIR/ideal.csv) and reused when
# present; the analysis tables go to OUTDIR/tables.
set -eu
rwycap=$1
out=$2
mkdir -p "$out/tables"
[ -s "$out/paper.csv" ] || "$rwycap" sweep --samples 20000 --seed 1 -o "$out/paper.csv"
[ -s "$out/ideal.csv" ] || "$rwycap" sweep --ideal --samples 20000 --seed 1 --quiet -o "$out/ideal.csv"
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
fig validation validation --input "$out/ideal.csv"
