#!/bin/sh
# bench_baseline.sh: `make bench`'s side-by-side sweeps against an older build:
# the paper-size sweep and the second case study.
#
# The paper-size sweep (20,000 samples x 2 modes x 6 P_A, 240,000 simulated
# hours) on 2 threads, by this build's rwycap and by one built from commit
# $BENCH_BASE (default dae900b, the main of before the fast streams), each
# the median of 3 runs of the whole command writing its CSV.  The old build
# is made once from git (git archive, autoreconf, configure, make rwycap)
# into bench-baseline/ and kept; without a git checkout holding the commit,
# the comparison is skipped with a note.
set -u
base=${BENCH_BASE:-dae900b}
srcdir=$(cd "$(dirname "$0")/.." && pwd)
dir=$(pwd)/bench-baseline
new=$(pwd)/rwycap
runs=3

if [ ! -x "$dir/rwycap" ]; then
    if ! git -C "$srcdir" rev-parse --verify -q "$base^{commit}" > /dev/null 2>&1; then
        echo "sweep against $base: no git checkout holding $base here; not compared"
        exit 0
    fi
    echo "building $base into $dir (once; about 2 minutes) ..."
    rm -rf "$dir" && mkdir -p "$dir" &&
        git -C "$srcdir" archive "$base" | tar -x -C "$dir" &&
        (cd "$dir" && autoreconf -fi && ./configure && make -j2 rwycap) > "$dir.log" 2>&1 || {
        echo "sweep against $base: the build failed (see $dir.log); not compared"
        exit 0
    }
fi

tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
median() {   # median of $runs wall times of "$@", in seconds
    i=0
    while [ $i -lt $runs ]; do
        s=$(date +%s.%N)
        "$@" > /dev/null 2>&1 || { echo nan; return; }
        e=$(date +%s.%N)
        awk -v s="$s" -v e="$e" 'BEGIN { print e - s }'
        i=$((i + 1))
    done | sort -n | sed -n "$(( (runs + 1) / 2 ))p"
}
echo
echo "paper-size sweep, 2 threads, whole command (median of $runs): this build against $base"
t_old=$(median "$dir/rwycap" sweep --threads 2 -o "$tmp/old.csv")
t_new=$(median "$new" sweep --threads 2 -o "$tmp/new.csv")
printf '  %s: %.2f s\n  this build: %.2f s\n' "$base" "$t_old" "$t_new"
awk -v a="$t_old" -v b="$t_new" 'BEGIN { r = a / b; printf "  speed-up %.2fx (target at least 4)%s\n", r, (r >= 4 ? "" : "  BELOW 4") }'

# the second case study: each build trains its own model on the synthetic
# demonstrations, then runs the case study's grid (every count pair and
# P_A of the default) at one replication, 108 rows, on 2 threads: the
# sparse rows, where kept plans and cells serve, and the dense, where the
# others crowd every search, in the study's own mix.  One run each (the
# old one takes about 5 minutes).  Then the dense corner alone (16 and 24
# aircraft a stream at P_A 1: 4 rows, the 24 + 24 one half the work).
echo
echo "atc case study, the default grid at one replication (--reps 1: 36 count pairs x 3 P_A), 2 threads, whole command: this build against $base"
"$dir/rwycap" atc train -q -o "$tmp/m-old.csv" > /dev/null 2>&1 &&
    "$new" atc train -q -o "$tmp/m-new.csv" > /dev/null 2>&1 || { echo "  training failed; not compared"; exit 0; }
runs=1
grid="--reps 1 --threads 2 -q"
t_old=$(median "$dir/rwycap" atc sweep -m "$tmp/m-old.csv" $grid -o "$tmp/a-old.csv")
t_new=$(median "$new" atc sweep -m "$tmp/m-new.csv" $grid --per-flight "$tmp/f-new.csv" -o "$tmp/a-new.csv")
flights=$(tail -n +2 "$tmp/f-new.csv" | wc -l)
exps=$(awk -F, 'NR > 1 { s += $NF } END { printf "%.0f", s }' "$tmp/f-new.csv")
printf '  %s: %.1f s\n  this build: %.1f s, %s flights (%.1f a second), %s expansions searched or stood for\n' \
    "$base" "$t_old" "$t_new" "$flights" "$(awk -v f="$flights" -v t="$t_new" 'BEGIN { print f / t }')" "$exps"
awk -v a="$t_old" -v b="$t_new" 'BEGIN { r = a / b; printf "  speed-up %.2fx (target at least 5, aim 10)%s\n", r, (r >= 5 ? "" : "  BELOW 5") }'

echo
echo "atc case study, the dense corner (--si 16,24 --dw 16,24 --pa 1 --reps 1), 2 threads: this build against $base"
grid="--si 16,24 --dw 16,24 --pa 1 --reps 1 --threads 2 -q"
t_old=$(median "$dir/rwycap" atc sweep -m "$tmp/m-old.csv" $grid -o "$tmp/d-old.csv")
t_new=$(median "$new" atc sweep -m "$tmp/m-new.csv" $grid -o "$tmp/d-new.csv")
t_sep0=$(median "$new" atc sweep -m "$tmp/m-new.csv" $grid --sep 0 -o "$tmp/d-sep0.csv")
printf '  %s: %.2f s\n  this build: %.2f s (landings sequenced 64 s apart: a held flight is planned twice)\n' \
    "$base" "$t_old" "$t_new"
printf '  this build, --sep 0 (the paper'"'"'s planner, as %s plans): %.2f s\n' "$base" "$t_sep0"
awk -v a="$t_old" -v b="$t_new" -v c="$t_sep0" 'BEGIN { printf "  speed-up %.2fx; the paper'"'"'s planner alone %.2fx (4 rows on 2 threads: the 24 + 24 row bounds the wall)\n", a / b, a / c }'
