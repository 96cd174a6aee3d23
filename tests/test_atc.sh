#!/bin/sh
# test_atc.sh: the atc subcommands from the command line: demo writes
# tracks that train reads; train writes a model file, the same for the
# same seed, quietly with -q; sweep writes the case study's CSV (its
# columns, a row per count pair, replication and P_A, the same file on
# 1 and 2 threads, another for another seed) that analyze bins at the
# counts and render draws; a bad row is reported with its line and
# skipped, or refused with --strict; every bad option or file exits 2
# with one line naming it and leaves no output file.
. "${srcdir:-.}/tests/lib.sh"

"$RWYCAP" atc demo --flights 6 --seed 3 -o "$tmp/demo.csv" || fail "atc demo"
# the committed set (tests/data) is what the generator writes today
"$RWYCAP" atc demo --flights 8 --seed 5 -o "$tmp/demo8.csv" || fail "atc demo 8"
check "demo: tests/data/atc_demo.csv regenerates byte for byte" cmp -s "$tmp/demo8.csv" "${srcdir:-.}/tests/data/atc_demo.csv"
check "demo: header and 6 flights" test "$(head -2 "$tmp/demo.csv" | tail -1)" = "id,time,lat,lon,alt" -a \
    "$(awk -F, 'NR > 2 { print $1 }' "$tmp/demo.csv" | sort -u | wc -l)" -eq 6

"$RWYCAP" atc train --tracks "$tmp/demo.csv" --epochs 2 --expansions 20000 -o "$tmp/m1.csv" \
    2> "$tmp/err1" > "$tmp/out1" || fail "atc train"
check "train: one progress line an epoch" test "$(grep -c '^rwycap atc train: epoch [12]/2: 6/6 planned' "$tmp/err1")" -eq 2
check "train: nothing on stdout with -o" test ! -s "$tmp/out1"
check "train: the model's preamble" sh -c "head -5 '$tmp/m1.csv' | grep -q '^# rwycap atc model 1$' &&
    grep -q '^# trained $tmp/demo.csv: 6 arrivals' '$tmp/m1.csv' && grep -q '^ix,iy,iz,ipsi,weight$' '$tmp/m1.csv'"
check "train: thousands of cells" test "$(wc -l < "$tmp/m1.csv")" -gt 1000
"$RWYCAP" atc train --tracks "$tmp/demo.csv" --epochs 2 --expansions 20000 -q > "$tmp/m2.csv" 2> "$tmp/err2" ||
    fail "atc train -q to stdout"
check "train -q: silent" test ! -s "$tmp/err2"
check "train: the same seed, the same model" cmp -s "$tmp/m1.csv" "$tmp/m2.csv"
# the same flights from the file atc demo writes and from memory: the same
# model byte for byte, but for the line that says where they came from
"$RWYCAP" atc train --flights 6 --seed 3 --epochs 2 --expansions 20000 -q -o "$tmp/mm.csv" ||
    fail "atc train in memory"
"$RWYCAP" atc train --tracks "$tmp/demo.csv" --seed 3 --epochs 2 --expansions 20000 -q \
    -o "$tmp/mf.csv" || fail "atc train from the file"
check "train: from the file as from memory" sh -c "test \$(grep -c '^# trained' '$tmp/mm.csv') -eq 1 &&
    grep -v '^# trained' '$tmp/mm.csv' > '$tmp/mm.body' && grep -v '^# trained' '$tmp/mf.csv' > '$tmp/mf.body' &&
    cmp -s '$tmp/mm.body' '$tmp/mf.body'"

# eval: the report, its CSV, the flights and the plans
"$RWYCAP" atc eval -m "$tmp/m1.csv" --tracks "$tmp/demo.csv" --expansions 20000 > "$tmp/ev.txt" ||
    fail "atc eval"
check "eval: a table with the all row" sh -c "grep -q '^planner ($tmp/m1.csv) against $tmp/demo.csv: 6 arrivals' '$tmp/ev.txt' &&
    grep -q '^ *all  *6  *6 ' '$tmp/ev.txt'"
"$RWYCAP" atc eval -m "$tmp/m1.csv" --tracks "$tmp/demo.csv" --expansions 20000 --format csv \
    --per-flight "$tmp/pf.csv" --plans "$tmp/plans.csv" -o "$tmp/ev.csv" || fail "atc eval --format csv"
check "eval csv: header and all row" sh -c "head -1 '$tmp/ev.csv' | grep -q '^group,flights,planned,downwind,throughput_demo,throughput_plan,immediate_demo,immediate_plan,holding_demo,holding_plan,gap,closest_demo,closest_plan,n_close_demo,n_close_plan$' &&
    tail -1 '$tmp/ev.csv' | grep -q '^all,6,6,3,'"
check "eval: a row per flight" test "$(tail -n +2 "$tmp/pf.csv" | wc -l)" -eq 6
"$RWYCAP" atc eval -m "$tmp/m1.csv" --tracks "$tmp/demo.csv" --expansions 20000 --format csv \
    --no-cache --per-flight "$tmp/pfn.csv" --plans "$tmp/plansn.csv" -o "$tmp/evn.csv" ||
    fail "atc eval --no-cache"
check "eval --no-cache: the same report, flights and plans" sh -c "cmp -s '$tmp/ev.csv' '$tmp/evn.csv' &&
    cmp -s '$tmp/pf.csv' '$tmp/pfn.csv' && cmp -s '$tmp/plans.csv' '$tmp/plansn.csv'"
# the rule across groups: holds at a wide --sep push a group's landings into
# the next one's time, and those slots count too
"$RWYCAP" atc eval -m "$tmp/m1.csv" --sep 200 --expansions 20000 --per-flight "$tmp/pf200.csv" \
    -o "$tmp/ev200.txt" 2> /dev/null || fail "atc eval --sep 200"
check "eval --sep 200 over 40 flights in 3 groups: no two planned landings under 200 s" sh -c "
    grep -q '; under 200 s: 0 planned, ' '$tmp/ev200.txt' &&
    awk -F, 'NR > 1 && \$4 == 1 { print \$7 }' '$tmp/pf200.csv' | sort -g |
        awk 'NR > 1 && \$1 - last < 200 - 1e-6 { bad = 1 } { last = \$1 } END { exit bad }'"
check "eval: no two planned landings under 64 s, by the report and by the flights" sh -c "
    awk -F, '\$1 == \"all\" { ok = \$13 >= 64 && \$15 == 0 } END { exit !ok }' '$tmp/ev.csv' &&
    awk -F, 'NR > 1 && \$4 == 1 { print \$7 }' '$tmp/pf.csv' | sort -g |
        awk 'NR > 1 && \$1 - last < 64 { bad = 1 } { last = \$1 } END { exit bad }' &&
    grep -q '; under 64 s: 0 planned, ' '$tmp/ev.txt'"
check "eval: the plans read back as tracks" sh -c "'$RWYCAP' atc train --tracks '$tmp/plans.csv' --epochs 1 --expansions 5000 -q > /dev/null"

# sweep: the case study's CSV, read by analyze and render; the same file
# for a seed whatever the threads
"$RWYCAP" atc sweep -m "$tmp/m1.csv" --tracks "$tmp/demo.csv" --si 1,3 --dw 2 --pa 1,0.5 \
    --reps 2 --window 900 --expansions 20000 --threads 1 -o "$tmp/sw1.csv" \
    --per-flight "$tmp/swf.csv" || fail "atc sweep"
check "sweep: header and columns" sh -c "grep -q '^# params: seed=1 window=900 ' '$tmp/sw1.csv' &&
    grep -v '^#' '$tmp/sw1.csv' | head -1 | grep -qx 'sample,rep,count_si,count_dw,beta_si,beta_dw,mode,pa,throughput,immediate_fraction,mean_hold_km,n_straight_in,n_downwind,n_merged,n_unmerged,n_immediate,mean_delivery_s,n_close,min_interval_s,n_los'"
check "sweep: 2 pairs x 2 reps x 2 P_A rows, datalink, every flight landed" test \
    "$(awk -F, '!/^#/ && $1 != "sample" && $7 == "datalink" && $14 == $4 && $12 == $3 { n++ } END { print n }' "$tmp/sw1.csv")" -eq 8
check "sweep: no landings under --sep 64 s in any row" test \
    "$(awk -F, '!/^#/ && $1 != "sample" && ($18 != 0 || $19 < 64) { n++ } END { print n + 0 }' "$tmp/sw1.csv")" -eq 0
check "sweep: effective rates are counts per hour of window" test \
    "$(awk -F, '!/^#/ && $1 != "sample" && ($5 != $3 * 4 || $6 != $4 * 4) { n++ } END { print n + 0 }' "$tmp/sw1.csv")" -eq 0
"$RWYCAP" atc sweep -m "$tmp/m1.csv" --tracks "$tmp/demo.csv" --si 1 --dw 2 --pa 1 --reps 1 \
    --window 900 --expansions 20000 --replan 60 -q -o "$tmp/swr.csv" --per-flight "$tmp/swrf.csv" ||
    fail "atc sweep --replan"
check "sweep --replan 60: params say so, flights get several advisories" sh -c "grep -q ' replan=60 ' '$tmp/swr.csv' &&
    test \$(awk -F, 'NR > 1 && \$12 >= 2 { n++ } END { print n + 0 }' '$tmp/swrf.csv') -eq 3"
check "sweep: a row per flight" test "$(tail -n +2 "$tmp/swf.csv" | wc -l)" -eq $(( (1 + 2) * 4 + (3 + 2) * 4 ))
check "sweep: waits at P_A 1 are the latency and under a tick more" test \
    "$(awk -F, 'NR > 1 && $3 == 1 && ($7 - $6 < 0.5 - 1e-9 || $7 - $6 > 0.6 + 1e-9) { n++ } END { print n + 0 }' "$tmp/swf.csv")" -eq 0
"$RWYCAP" atc sweep -m "$tmp/m1.csv" --tracks "$tmp/demo.csv" --si 1,3 --dw 2 --pa 1,0.5 \
    --reps 2 --window 900 --expansions 20000 --threads 2 -q -o "$tmp/sw2.csv" || fail "atc sweep, 2 threads"
check "sweep: the same file on 2 threads" cmp -s "$tmp/sw1.csv" "$tmp/sw2.csv"
"$RWYCAP" atc eval -m "$tmp/m1.csv" --runway 47.45,-122.3,130,180 --runway 47.45,-122.3,130,0 \
    -o "$tmp/dup.txt" 2> "$tmp/err"; st=$?
check "eval: one threshold twice is refused in a line ($st)" sh -c "test $st -eq 2 &&
    grep -q -- \"--runway: 47.45,-122.3 is runway 1's threshold already; each runway once\" '$tmp/err' &&
    test \$(wc -l < '$tmp/err') -eq 1 && test ! -e '$tmp/dup.txt'"
# the planner's caches are exact: without them, the same bytes (rows and
# flights, closed loop and a poor link among them)
for nc in "" --no-cache; do
    "$RWYCAP" atc sweep -m "$tmp/m1.csv" --tracks "$tmp/demo.csv" --si 1,3 --dw 2,3 --pa 1,0.6 \
        --reps 2 --window 900 --expansions 20000 --replan 120 --threads 2 -q $nc \
        --per-flight "$tmp/swc$nc.f.csv" -o "$tmp/swc$nc.csv" || fail "atc sweep $nc"
done
check "sweep --no-cache: the same rows and flights as with the caches" sh -c "
    cmp -s '$tmp/swc.csv' '$tmp/swc--no-cache.csv' && cmp -s '$tmp/swc.f.csv' '$tmp/swc--no-cache.f.csv'"
"$RWYCAP" atc sweep -m "$tmp/m1.csv" --tracks "$tmp/demo.csv" --si 1,3 --dw 2 --pa 1,0.5 \
    --reps 2 --window 900 --expansions 20000 --seed 2 -q -o "$tmp/sw3.csv" || fail "atc sweep --seed 2"
check "sweep: another seed, other entries" test "$(grep -v '^#' "$tmp/sw1.csv" | md5sum)" != "$(grep -v '^#' "$tmp/sw3.csv" | md5sum)"
"$RWYCAP" analyze "$tmp/sw1.csv" -o "$tmp/swa.csv" || fail "analyze an atc sweep"
check "analyze: counts at bin centres, holding in km" sh -c "grep -q 'axes=counts hold=km' '$tmp/swa.csv' &&
    grep -q '^datalink,1,0.5,1.5,1.5,2.5,1,2,2,' '$tmp/swa.csv' && grep -q '^datalink,0.5,2.5,3.5,1.5,2.5,3,2,2,' '$tmp/swa.csv'"
"$RWYCAP" render contours --input "$tmp/sw1.csv" --pa 1,0.5 --metric holding -o "$tmp/swc.png" ||
    fail "render contours of an atc sweep"
check "render: contours of an atc sweep, and of its table" sh -c "test -s '$tmp/swc.png' &&
    '$RWYCAP' render contours --input '$tmp/swa.csv' --pa 1,0.5 -o '$tmp/swc.pdf'"
"$RWYCAP" analyze "$tmp/sw1.csv" "$tmp/../$(basename "$tmp")/sw3.csv" > /dev/null || fail "analyze two atc sweeps"

# interrupted by SIGINT, SIGTERM or SIGKILL, --resume completes the file
# to exactly the uninterrupted one (rows are written in place, a unit's at
# a time); it refuses other settings and leaves the file
asw="-m $tmp/m1.csv --tracks $tmp/demo.csv --si 1,2,3 --dw 1,2 --pa 1,0.5 --reps 2 --window 900 --expansions 20000"
# the interrupted ones are longer (8 replications, 96 rows, about a second):
# a stream's searches are mostly kept plans now, and a sweep of 24 rows
# could end between its first rows and the signal
aint="$asw --reps 8"
mkdir -p "$tmp/afull" "$tmp/aint"
(cd "$tmp/afull" && "$RWYCAP" atc sweep $asw --threads 2 -q -o s.csv) || fail "atc sweep, whole"
(cd "$tmp/aint" && "$RWYCAP" atc sweep $aint --threads 2 -q -o s.csv) || fail "atc sweep, whole (8 reps)"
# waits until process $1 has written two rows to $2 (or ended): the
# signal then comes mid-sweep (a fixed sleep outlasts the sweep on a fast
# machine, now that a stream's searches are reused)
rows_wait() {
    i=0
    while [ $i -lt 2000 ] && kill -0 "$1" 2>/dev/null &&
        [ "$(grep -vc '^#' "$2" 2>/dev/null || echo 0)" -lt 3 ]; do
        sleep 0.005
        i=$((i + 1))
    done
}
for sig in INT TERM KILL; do
    d=$tmp/a$sig
    mkdir -p "$d"
    (cd "$d" && exec env --default-signal=INT "$RWYCAP" atc sweep $aint --threads 2 -q -o s.csv) 2>/dev/null &
    pid=$!
    rows_wait "$pid" "$d/s.csv"
    kill -$sig "$pid" 2>/dev/null
    wait "$pid"
    st=$?
    if [ "$(grep -vc '^#' "$d/s.csv")" -ge "$(grep -vc '^#' "$tmp/aint/s.csv")" ]; then
        echo "SIG$sig came too late to interrupt (the machine is fast); resume still checked"
    fi
    check "atc sweep SIG$sig: killed by the signal ($st)" test "$st" -gt 128
    (cd "$d" && "$RWYCAP" atc sweep $aint --threads 1 -q -o s.csv --resume) || fail "atc sweep --resume after SIG$sig"
    check "atc sweep SIG$sig then --resume gives the uninterrupted file" cmp -s "$tmp/aint/s.csv" "$d/s.csv"
done
# a second SIGINT stops at once, and the file still resumes whole
d=$tmp/aTWICE
mkdir -p "$d"
(cd "$d" && exec env --default-signal=INT "$RWYCAP" atc sweep $aint --threads 2 -q -o s.csv) 2>/dev/null &
pid=$!
rows_wait "$pid" "$d/s.csv"
kill -INT "$pid" 2>/dev/null
kill -INT "$pid" 2>/dev/null
wait "$pid"
st=$?
check "atc sweep: SIGINT twice, killed by it ($st)" test "$st" -eq 130 -o "$st" -eq 0
(cd "$d" && "$RWYCAP" atc sweep $aint -q -o s.csv --resume) || fail "atc sweep --resume after SIGINT twice"
check "atc sweep: SIGINT twice then --resume gives the uninterrupted file" cmp -s "$tmp/aint/s.csv" "$d/s.csv"
(cd "$tmp/aINT" && "$RWYCAP" atc sweep $aint -o s.csv --resume 2> "$tmp/err")
check "atc sweep: resuming a complete file changes nothing, and says so" sh -c "
    cmp -s '$tmp/aint/s.csv' '$tmp/aINT/s.csv' && grep -q 's.csv is complete (96 rows)' '$tmp/err'"
head -10 "$tmp/afull/s.csv" > "$tmp/aINT/part.csv"
cp "$tmp/aINT/part.csv" "$tmp/aINT/part.orig"
(cd "$tmp/aINT" && "$RWYCAP" atc sweep $asw --pa 1,0.6 -o part.csv --resume 2> "$tmp/err"); st=$?
check "atc sweep: resume with other settings exits 2 ($st) in a line naming the line" sh -c "
    test $st -eq 2 && grep -q 'part.csv:4: written with other settings' '$tmp/err' &&
    test \$(wc -l < '$tmp/err') -eq 1"
check "atc sweep: and leaves the file" cmp -s "$tmp/aINT/part.csv" "$tmp/aINT/part.orig"
awk -F, -v OFS=, 'NR == 8 { $2 = 5 } { print }' "$tmp/aINT/part.csv" > "$tmp/aINT/bad.csv"
(cd "$tmp/aINT" && "$RWYCAP" atc sweep $asw -o bad.csv --resume 2> "$tmp/err"); st=$?
check "atc sweep: a row of another unit is refused on --resume ($st)" sh -c "
    test $st -eq 2 && grep -q 'bad.csv:8: not row 2 of this sweep' '$tmp/err'"
for garble in '$9 = "abc"' '$12 = -1' '$20 = 1.5'; do
    awk -F, -v OFS=, "NR == 8 { $garble } { print }" "$tmp/aINT/part.csv" > "$tmp/aINT/g.csv"
    (cd "$tmp/aINT" && "$RWYCAP" atc sweep $asw -o g.csv --resume 2> "$tmp/err"); st=$?
    check "atc sweep: a garbled measure ($garble) is refused on --resume ($st)" sh -c "
        test $st -eq 2 && grep -q 'g.csv:8: not row 2 of this sweep: column [0-9]*: .* is not a' '$tmp/err'"
done
# edits that keep a row well-formed but are not what was written: a
# count that does not add up, a number as this program never writes it
for garble in '$12 = 99' '$14 = $14 + 1' '$9 = $9 "0"' '$9 = $9 "e0"'; do
    awk -F, -v OFS=, "NR == 8 { $garble } { print }" "$tmp/aINT/part.csv" > "$tmp/aINT/e.csv"
    (cd "$tmp/aINT" && "$RWYCAP" atc sweep $asw -o e.csv --resume 2> "$tmp/err"); st=$?
    check "atc sweep: an edited row ($garble) is refused on --resume ($st)" sh -c "
        test $st -eq 2 && grep -q 'e.csv:8: not row 2 of this sweep: ' '$tmp/err' &&
        test \$(wc -l < '$tmp/err') -eq 1"
done
# a comment line the sweep does not write, another model under the same
# name, another wall-clock bound: each refused, the file left
awk 'NR == 2 { print "# command: rwycap atc sweep" } { print }' "$tmp/aINT/part.csv" > "$tmp/aINT/c.csv"
(cd "$tmp/aINT" && "$RWYCAP" atc sweep $asw -o c.csv --resume 2> "$tmp/err"); st=$?
check "atc sweep: a foreign '# command:' line is refused on --resume ($st)" sh -c "
    test $st -eq 2 && grep -q 'c.csv:2: written with other settings' '$tmp/err'"
cp "$tmp/m1.csv" "$tmp/m1.keep"
"$RWYCAP" atc train --tracks "$tmp/demo.csv" --epochs 1 --expansions 20000 -q -o "$tmp/m1.csv" ||
    fail "atc train, in place"
cp "$tmp/aINT/part.csv" "$tmp/aINT/m.csv"
(cd "$tmp/aINT" && "$RWYCAP" atc sweep $asw -o m.csv --resume 2> "$tmp/err"); st=$?
check "atc sweep: a model retrained under the same name is refused on --resume ($st)" sh -c "
    test $st -eq 2 && grep -q 'm.csv:2: written with other settings' '$tmp/err' &&
    cmp -s '$tmp/aINT/m.csv' '$tmp/aINT/part.csv'"
mv "$tmp/m1.keep" "$tmp/m1.csv"
(cd "$tmp/aINT" && "$RWYCAP" atc sweep $asw --plan-seconds 5 -o m.csv --resume 2> "$tmp/err"); st=$?
check "atc sweep: another --plan-seconds is refused on --resume ($st)" sh -c "
    test $st -eq 2 && grep -q 'm.csv:3: written with other settings' '$tmp/err'"
printf '%s' "$(head -10 "$tmp/afull/s.csv")" | head -c -7 > "$tmp/aINT/torn.csv"
(cd "$tmp/aINT" && "$RWYCAP" atc sweep $asw -q -o torn.csv --resume) || fail "atc sweep resume of a torn file"
check "atc sweep: a torn last row is dropped and the sweep completed" cmp -s "$tmp/afull/s.csv" "$tmp/aINT/torn.csv"
"$RWYCAP" atc sweep $asw --resume > /dev/null 2> "$tmp/err"; st=$?
check "atc sweep --resume to standard output: exit 2 ($st)" sh -c "
    test $st -eq 2 && grep -q 'resume: needs -o FILE' '$tmp/err'"
"$RWYCAP" atc sweep $asw --progress -o "$tmp/aprog.csv" 2> "$tmp/err"
check "atc sweep --progress: a last line of rows, flights/s and time left" \
    grep -q '^rwycap atc sweep: 24/24 rows, [0-9.]* flights/s, 0:00 left$' "$tmp/err"

# a bad row: reported and skipped, or refused
awk 'NR == 10 { print "DW-0001,oops,47.4,-122.3,900" } { print }' "$tmp/demo.csv" > "$tmp/bad.csv"
"$RWYCAP" atc train --tracks "$tmp/bad.csv" --epochs 1 --expansions 20000 -q -o "$tmp/m3.csv" 2> "$tmp/err3"
st=$?
check "bad row skipped ($st)" test "$st" -eq 0 -a -s "$tmp/m3.csv"
check "bad row reported with its line" grep -q "skipped $tmp/bad.csv:10: " "$tmp/err3"

# real tracks: trained on the shared Heathrow 27L hour (data/egll,
# EUROCONTROL PRU, MIT licence), untrimmed, only the runway given, on the
# 12 arrivals landing before 13:41:40 UTC, and evaluated on the 12 after:
# arrivals cut at the threshold, the radius derived (30 km), nearly all
# planned, the downwind ones seen as downwind, no two landings closer than
# 64 s
egll=${srcdir:-.}/data/egll/egll-27L.csv
split=1501681300
lhr="--tracks $egll --runway 51.465,-0.434,23.5,269.7"
"$RWYCAP" atc train $lhr --landed 0,$split --epochs 2 --expansions 20000 -o "$tmp/egll-m.csv" 2> "$tmp/egll-err" ||
    fail "atc train on Heathrow"
check "Heathrow: the cut radius derived from where the arrivals join final" \
    awk '/^rwycap atc train: --cut: radius .* km, derived/ { ok = $6 >= 28 && $6 <= 33 } END { exit !ok }' "$tmp/egll-err"
check "Heathrow: every track is an arrival on 27L, 12 of them before the split" sh -c "
    grep -q '^# trained $egll: 12 arrivals, ' '$tmp/egll-m.csv' &&
    grep -q ': dropped 12 of 24 tracks: 0 not arrivals on the runway, 0 go-arounds, 0 too short within the cut, 12 landing outside --landed' '$tmp/egll-err'"
check "Heathrow: the learned spacing stays above 0.5 km in both directions (it fell to 0 before)" \
    awk '/^# spacing / { ok = $3 > 0.5 && $4 > 0.5 } END { exit !ok }' "$tmp/egll-m.csv"
# eval at its default bound, 50,000 expansions
"$RWYCAP" atc eval -m "$tmp/egll-m.csv" $lhr --landed $split,2e9 --format csv \
    --per-flight "$tmp/egll-f.csv" -o "$tmp/egll-e.csv" 2> /dev/null || fail "atc eval on Heathrow"
check "Heathrow: evaluated on the 12 after, 11 or more of them planned" \
    awk -F, '$1 == "all" { ok = $2 == 12 && $3 >= 11 } END { exit !ok }' "$tmp/egll-e.csv"
check "Heathrow: 10 or more of them downwind (they turn onto final 23 to 31 km out)" \
    awk -F, '$1 == "all" { ok = $4 >= 10 } END { exit !ok }' "$tmp/egll-e.csv"
check "Heathrow: no two planned landings under 64 s (7 pairs of the real hour are)" sh -c "
    awk -F, '\$1 == \"all\" { ok = \$13 >= 64 && \$15 == 0 } END { exit !ok }' '$tmp/egll-e.csv' &&
    awk -F, 'NR > 1 && \$4 == 1 { print \$7 }' '$tmp/egll-f.csv' | sort -g |
        awk 'NR > 1 && \$1 - last < 64 { bad = 1 } { last = \$1 } END { exit bad }'"

# expect_bad PATTERN ARGS...: exit 2, one line on stderr matching PATTERN,
# no model file or temporary left behind.
expect_bad() { pat=$1; shift; bad_input "$tmp/out.csv" "$pat" "$RWYCAP" atc "$@" -o "$tmp/out.csv"; }
expect_bad "train: \-\-strict.*\|train: \-\-tracks $tmp/bad.csv:10: " train --tracks "$tmp/bad.csv" --strict
expect_bad "\-\-tracks $tmp/none.csv: No such file or directory" train --tracks "$tmp/none.csv"
printf 'id,time,lat,lon,alt\nX,0,10,10,100\nX,10,10.01,10,100\n' > "$tmp/far.csv"
expect_bad "\-\-tracks $tmp/far.csv: none of its 1 tracks is an arrival that lands on the runway at 47.4502,-122.3088 (within 25 km and below 3 km) (the default, Seattle-Tacoma: give --runway)" train --tracks "$tmp/far.csv"
expect_bad "\-\-tracks $tmp/far.csv: none of its 1 tracks is an arrival that lands on the runway at 10.0000,10.0000 (within 25 km and below 3 km)$" train --tracks "$tmp/far.csv" --runway 10,10,0,90
expect_bad "\-\-tracks $tmp/far.csv: no track comes within 2 km of the threshold at 10.0000,10.0000 below 300 m, so its course cannot be inferred: give --runway LAT,LON,ELEV,COURSE" train --tracks "$tmp/far.csv" --airport 10,10,0
expect_bad "\-\-tracks .*egll-27L.csv: none of its 24 arrivals lands within \-\-landed 0,1 (24 land outside it)" train --tracks "$egll" --runway 51.465,-0.434,23.5,269.7 --landed 0,1
expect_bad "\-\-runway: '1,2,3' is not LAT,LON,ELEV,COURSE" train --runway 1,2,3
expect_bad "\-\-runway: '1,2,3,360' is not LAT,LON,ELEV,COURSE" train --runway 1,2,3,360
printf 'a,b\n1,2\n' > "$tmp/notracks.csv"
expect_bad "\-\-tracks $tmp/notracks.csv:1: not a track CSV" train --tracks "$tmp/notracks.csv"
expect_bad "\-\-epochs: '0' is not an integer in \[1, 1000\]" train --epochs 0
expect_bad "\-\-seen: '1,2' is not XY,Z,PSI" train --seen 1,2
expect_bad "\-\-seen: '1.5,1,1' is not XY,Z,PSI" train --seen 1.5,1,1
expect_bad "\-\-spacing: '7' is not L_XY,L_Z" train --spacing 7
expect_bad "\-\-jitter: '1,1,5' is not XY,Z,PSI" train --jitter 1,1,5
expect_bad "\-\-alpha: '-1' is out of range" train --alpha -1
expect_bad "\-\-cut: '25,3' is not RADIUS,CEILING,SECONDS" train --cut 25,3
expect_bad "\-\-airport: '100,0,0' is not LAT,LON,ELEV" train --airport 100,0,0
expect_bad "\-\-expansions: '5' is not an integer in \[100," train --expansions 5
expect_bad "\-\-turn: '20' is out of range; allowed \[3, 15\]" demo --turn 20
expect_bad "eval: \-\-model: required" eval
expect_bad "\-\-model $tmp/demo.csv:1: not an rwycap atc model" eval -m "$tmp/demo.csv"
expect_bad "\-\-model $tmp/none.csv: No such file or directory" eval -m "$tmp/none.csv"
expect_bad "\-\-format: 'json' is not a format; allowed text|csv" eval -m "$tmp/m1.csv" --format json
expect_bad "sweep: \-\-model: required" sweep
expect_bad "\-\-si: '4:2:1' is not a grid LO:HI:STEP" sweep -m "$tmp/m1.csv" --si 4:2:1
expect_bad "\-\-dw: '2.5': counts are whole numbers" sweep -m "$tmp/m1.csv" --dw 2.5
expect_bad "\-\-pa: 0 is out of range; allowed (0, 1\]" sweep -m "$tmp/m1.csv" --pa 1,0
expect_bad "\-\-link: 'radio' is not a link; allowed bernoulli|markov" sweep -m "$tmp/m1.csv" --link radio
expect_bad "\-\-tau-msg: needs \-\-link markov" sweep -m "$tmp/m1.csv" --tau-msg 4
expect_bad "\-\-flown: writes the tracks of a sweep of one row" sweep -m "$tmp/m1.csv" --si 1,2 --dw 1 --pa 1 --reps 1 --flown "$tmp/fl.csv"
expect_bad "\-\-sep: '-1' is out of range" sweep -m "$tmp/m1.csv" --sep -1
expect_bad "\-\-resume: not with \-\-per-flight, which is written whole at the end" sweep -m "$tmp/m1.csv" --resume --per-flight "$tmp/pf9.csv"
expect_bad "\-\-replan: '2' is out of range; allowed 0 (one advisory) or 5 to 3600 s" sweep -m "$tmp/m1.csv" --replan 2
expect_bad "\-\-window: 20 aircraft of a stream 64 s apart need more than 600 s" sweep -m "$tmp/m1.csv" --window 600 --si 20 --dw 2
expect_bad "\-\-ref-dw NOPE: no track has that id" sweep -m "$tmp/m1.csv" --tracks "$tmp/demo.csv" --ref-dw NOPE
expect_bad "\-\-model $tmp/demo.csv:1: not an rwycap atc model" sweep -m "$tmp/demo.csv"
"$RWYCAP" sweep --samples 2 --reps 1 -o "$tmp/des.csv" 2>/dev/null
"$RWYCAP" analyze "$tmp/sw1.csv" "$tmp/des.csv" > /dev/null 2> "$tmp/err"; st=$?
check "analyze: counts and rates together exit 2 ($st) with one line" test "$st" -eq 2 -a \
    "$(wc -l < "$tmp/err")" -eq 1 -a -n "$(grep 'analyse them apart' "$tmp/err")"
"$RWYCAP" atc train --flights 2 --epochs 1 -o "$tmp/nodir/m.csv" > /dev/null 2> "$tmp/err"; st=$?
check "train: -o into a missing directory exits 2 ($st), before training" test "$st" -eq 2 -a \
    "$(cat "$tmp/err")" = "rwycap atc train: -o $tmp/nodir/m.csv: No such file or directory"
"$RWYCAP" atc frobnicate > /dev/null 2> "$tmp/err"; st=$?
check "atc: unknown command exits 2 ($st)" test "$st" -eq 2 -a "$(wc -l < "$tmp/err")" -eq 1

finish
