#!/bin/sh
# test_cli.sh: `rwycap run` from the outside: formats, reproducibility, the
# trace, scenario files, and every kind of bad input (one line on stderr
# naming the option or file:line, exit status 2, no output file left).
# Needs jq (Debian: jq) to read the JSON reports.
. "$(dirname "$0")/lib.sh"

command -v jq >/dev/null 2>&1 || { echo "test_cli.sh needs jq (apt-get install jq)" >&2; exit 1; }

run() { "$RWYCAP" run "$@"; }

# ---- formats --------------------------------------------------------------
check "text report" sh -c "'$RWYCAP' run --reps 5 > '$tmp/t.txt'"
check "text has the metrics" grep -q 'throughput \[ac/h\]' "$tmp/t.txt"
check "text has holding" grep -q 'mean holding \[s\]' "$tmp/t.txt"

run --reps 20 --format json -o "$tmp/a.json" || fail "json run"
check "json parses" jq -e . "$tmp/a.json" >/dev/null
check "json reps" jq -e '.reps == 20' "$tmp/a.json" >/dev/null
check "json params" jq -e '.params.pa == 1 and .params.mode == "voice" and .params.lambda_si == 60 and .params.tsep == 64 and .params.seed == 1 and .params.engine == "event"' "$tmp/a.json" >/dev/null
check "json metric objects" jq -e '[.throughput, .immediate_fraction, .mean_hold_s] | all(has("mean") and has("sd") and has("ci95"))' "$tmp/a.json" >/dev/null
check "json counts add up" jq -e '.n_downwind == .n_merged + .n_unmerged and .n_downwind > 0' "$tmp/a.json" >/dev/null
check "json throughput plausible" jq -e '.throughput.mean > 20 and .throughput.mean < 56.25' "$tmp/a.json" >/dev/null
check "json ci95 below sd" jq -e '.throughput.ci95 < .throughput.sd' "$tmp/a.json" >/dev/null

run --reps 7 --format csv -o "$tmp/a.csv" || fail "csv run"
check "csv has 2 lines" test "$(wc -l < "$tmp/a.csv")" -eq 2
h=$(head -1 "$tmp/a.csv" | awk -F, '{print NF}')
r=$(tail -1 "$tmp/a.csv" | awk -F, '{print NF}')
check "csv header and row have the same fields ($h, $r)" test "$h" -eq "$r"
run --reps 2 --wake 'A=3,4;B=5,3' --fleet A=0.5,B=0.5 --format csv -o "$tmp/w.csv" || fail "csv run, own wake table"
check "an own wake table is one quoted CSV field" grep -q ',"A=3,4;B=5,3",' "$tmp/w.csv"
h=$(head -1 "$tmp/w.csv" | awk -F, '{print NF}')
r=$(tail -1 "$tmp/w.csv" | sed 's/"[^"]*"/x/g' | awk -F, '{print NF}')
check "and its row has the header's fields ($h, $r)" test "$h" -eq "$r"
check "csv reps column" sh -c "awk -F, 'NR==1{for(i=1;i<=NF;i++) if(\$i==\"reps\") c=i} NR==2{exit !(\$c==7)}' '$tmp/a.csv'"

# ---- a fleet changes only what it names; rates from the pairs; the warmup's holding -----
pick() { jq -c '[.throughput.mean, .mean_hold_s.mean, .theory.beta_max]'; }
one=$(run --reps 300 --fleet-dw large=1 --format json | pick)
both=$(run --reps 300 --fleet large=1 --format json | pick)
check "--fleet-dw large=1 alone is --fleet large=1, draw for draw ($one; $both)" test "$one" = "$both"
run --reps 3 --fleet-dw large=0.5,heavy=0.5 --trace "$tmp/ref.csv" > "$tmp/ref.txt" || fail "a downwind fleet alone"
check "its trace gives every straight-in aircraft the reference class, large" sh -c \
    "awk -F, '\$2 == \"SI\" { print \$10 }' '$tmp/ref.csv' | sort -u | tr '\n' ' ' | grep -qx 'large '"
check "and its report names it" sh -c "grep -q '^  fleet SI  large (the table.s reference class)\$' '$tmp/ref.txt' && grep -q '^  fleet DW  large=0.5;heavy=0.5\$' '$tmp/ref.txt'"
run --reps 20 --fleet large=0.7,heavy=0.3 --rot 48,11 --format json -o "$tmp/fr.json" || fail "fleet and rot"
check "with a fleet and occupancy beta_SI is the saturated straight-in rate, 25.44 /h (not T_sep's 29.03)" \
    jq -e '((.params.beta_si - .theory.si_saturated) | fabs) < 1e-9 and ((.params.beta_si - 25.44) | fabs) < 0.005 and .streams.straight_in.beta == .params.beta_si' "$tmp/fr.json"
run --warmup 3600 --horizon 7200 --reps 1 --format json --trace "$tmp/w.csv" -o "$tmp/w.json" || fail "warmup run"
# the reference: the trace's downwind aircraft entering after the warmup that merged
want=$(awk -F, 'NR > 1 && $2 == "DW" && $3 > 3600 && $6 != "" { s += $6; n++ } END { printf "%.10g", s / n }' "$tmp/w.csv")
old=$(awk -F, 'NR > 1 && $2 == "DW" && $5 > 3600 && $5 <= 7200 && $6 != "" { s += $6; n++ } END { printf "%.10g", s / n }' "$tmp/w.csv")
check "under --warmup the headline holding is of the downwind aircraft entering after it ($want s; those merging after it: $old s)" \
    jq -e --argjson w "$want" '((.mean_hold_s.mean - $w) | fabs) < 1e-6 * $w' "$tmp/w.json"
check "and that differs from the merges' after it here" sh -c "test '$want' != '$old'"
# the closed form with six classes of occupancy: bounded (it looped for ever
# when a class's law spanned more than eleven pair times) and quick
mix="--wake recat-eu --fleet A=0.05,B=0.125,C=0.125,D=0.55,E=0.1,F=0.05 --vapp A=155,B=150,C=145,E=130,F=120"
check "six classes, occupancy 80,20: beta_max in bounded time" \
    sh -c "timeout 20 '$RWYCAP' run $mix --rot 80,20 --reps 1 --format json | jq -e '.theory.beta_max > 20' > /dev/null"
check "a class's speed that lands nowhere bounds nothing: --vapp F=166.953,E=125.201 --rot F=92.85:16.44" \
    sh -c "timeout 20 '$RWYCAP' run --wake recat-eu --fleet C=0.5,F=0.5 --vapp F=166.953,E=125.201 --rot F=92.85:16.44 --reps 1 --format json | jq -e '.theory.beta_max > 0' > /dev/null"
check "an occupancy's sd too small to span a double is a point: beta_max, not nan" \
    sh -c "'$RWYCAP' run --rot 48,1e-300 --reps 1 | grep -q 'beta_max 44.27 /h'"

# ---- when a clearance takes effect ---------------------------------------------------
clr() { run --reps 200 --format json "$@" | jq -c '[.throughput.mean, .mean_hold_s.mean]'; }
check "--clearance paper (the default): voice is datalink at P_A 1" \
    test "$(clr --mode voice)" = "$(clr --mode datalink)"
check "--clearance message: voice is no longer datalink at P_A 1" \
    test "$(clr --mode voice --clearance message)" != "$(clr --mode datalink --clearance message)"
check "--clearance message in datalink changes nothing (tau_msg 0)" \
    test "$(clr --mode datalink --clearance message)" = "$(clr --mode datalink)"
check "--tau-delays and --readback name the words" sh -c \
    "'$RWYCAP' run --reps 2 --tau-delays --format json | grep -q '\"clearance\": \"message\"' &&
     '$RWYCAP' run --reps 2 --readback --format json | grep -q '\"clearance\": \"readback\"'"

# ---- steady state ------------------------------------------------------------------
ss() { run --warmup 3600 --horizon 36000 --drain --reps 20 --format json "$@"; }
ss --lambda-si 10 --lambda-dw 5 > "$tmp/light.json" && ss --beta-si 40 --beta-dw 30 > "$tmp/over.json" ||
    fail "steady-state runs"
check "--warmup --drain: stable at a light point" jq -e '.stable == true' "$tmp/light.json"
check "and not stable at an overloaded one (beta_SI 40, beta_DW 30)" jq -e '.stable == false' "$tmp/over.json"
check "drained: the holding quantiles rise p50 <= p90 <= p95 <= max" \
    jq -e '.steady | .hold_p50_s.mean <= .hold_p90_s.mean and .hold_p90_s.mean <= .hold_p95_s.mean and .hold_p95_s.mean <= .hold_max_s.mean' "$tmp/over.json"
run --warmup 3600 --horizon 36000 --drain --reps 40 --beta-si 25 --beta-dw 10 --format json > "$tmp/busy.json" &&
run --reps 200 --beta-si 25 --beta-dw 10 --format json > "$tmp/hour.json" || fail "busy runs"
check "at a busy stable point the steady holding lies above the one-hour figure (which starts empty and censors)" \
    jq -n -e --slurpfile a "$tmp/busy.json" --slurpfile b "$tmp/hour.json" \
    '$a[0].stable and ($a[0].steady.mean_hold_s.mean - $a[0].steady.mean_hold_s.ci95 > $b[0].mean_hold_s.mean + $b[0].mean_hold_s.ci95)'
"$RWYCAP" run --beta-si 55 --beta-dw 30 --horizon 3600 --drain --reps 3 --format json > "$tmp/undrained.json" || fail "undrained"
check "a drain that does not empty the queue is not stable, though no half shows growth" \
    jq -e '.stable == false and .steady.undrained > 0 and .steady.hold_growth_s.mean == 0' "$tmp/undrained.json"
"$RWYCAP" run --beta-si 40 --beta-dw 30 --warmup 3600 --horizon 36000 --reps 10 --format json > "$tmp/nodrain.json" || fail "overload, no drain"
check "overloaded, warmup without drain: not stable, though no half's merges show growth" \
    jq -e '.stable == false and .steady.stuck > 0' "$tmp/nodrain.json"
# one long replication: intervals from its 10 batch means, holding the
# replications' mean (200 ten-hour runs, busy.json's point) within both
"$RWYCAP" run --beta-si 25 --beta-dw 10 --warmup 3600 --horizon 3600000 --drain --reps 1 --format json > "$tmp/long.json" || fail "one long run"
"$RWYCAP" run --beta-si 25 --beta-dw 10 --warmup 3600 --horizon 36000 --drain --reps 200 --format json > "$tmp/many.json" || fail "many runs"
check "one 1000 h replication: a stable verdict and intervals from batch means" \
    jq -e '.stable and .steady.intervals == "batch means" and .steady.mean_hold_s.n == 10 and .steady.mean_hold_s.ci95 > 0' "$tmp/long.json"
check "its interval meets the replications' ($(jq -r '.steady.mean_hold_s | "\(.mean) +- \(.ci95)"' "$tmp/long.json") against $(jq -r '.steady.mean_hold_s | "\(.mean) +- \(.ci95)"' "$tmp/many.json"))" \
    jq -n -e --slurpfile a "$tmp/long.json" --slurpfile b "$tmp/many.json" \
    '($a[0].steady.mean_hold_s.mean - $b[0].steady.mean_hold_s.mean | fabs) < $a[0].steady.mean_hold_s.ci95 + $b[0].steady.mean_hold_s.ci95'
check "without --warmup or --drain no stable key" sh -c "run() { '$RWYCAP' run \"\$@\"; }; ! run --reps 3 --format json | jq -e 'has(\"stable\")' > /dev/null"
bad_input "$tmp/ss.json" "warmup: 7200 s is not below the horizon 3600 s" "$RWYCAP" run --warmup 7200 -o "$tmp/ss.json"

# ---- reproducibility -------------------------------------------------------------
run --reps 30 --pa 0.7 --format json --threads 1 -o "$tmp/r1.json" || fail "r1"
run --reps 30 --pa 0.7 --format json --threads 2 -o "$tmp/r2.json" || fail "r2"
run --reps 30 --pa 0.7 --format json --threads 2 -o "$tmp/r3.json" || fail "r3"
check "same seed, same output" cmp -s "$tmp/r2.json" "$tmp/r3.json"
check "thread count does not matter" cmp -s "$tmp/r1.json" "$tmp/r2.json"
run --reps 30 --pa 0.7 --format json --seed 2 -o "$tmp/r4.json" || fail "r4"
check "the seed matters" sh -c "! cmp -s '$tmp/r1.json' '$tmp/r4.json'"
# the step oracle agrees exactly where nothing random differs: datalink
# with the link always up (below P_A 1 the event engine's link is drawn
# lazily, the oracle's in full: same law, other draws; tests/test_engine
# compares them draw for draw with the full history on both)
# (the columns from reps on: the engine's name comes before them)
repcol=$(run --reps 1 --format csv | head -1 | tr , '\n' | grep -n '^reps$' | cut -d: -f1)
run --reps 10 --mode datalink --pa 1 --lambda-dw 40 --format csv --engine step | tail -1 | cut -d, -f"$repcol"- > "$tmp/s.csv"
run --reps 10 --mode datalink --pa 1 --lambda-dw 40 --format csv --engine event | tail -1 | cut -d, -f"$repcol"- > "$tmp/e.csv"
check "step and event agree draw for draw in datalink mode at P_A 1" cmp -s "$tmp/s.csv" "$tmp/e.csv"

# ---- effective rates, ideal, precedence ---------------------------------------
run --reps 2 --beta-si 30 --beta-dw 10 --format json -o "$tmp/b.json" || fail "beta run"
check "beta-si converts to lambda-si" jq -e '(.params.beta_si - 30 | fabs) < 1e-9 and (.params.lambda_si - 3600/(120 - 64) | fabs) < 1e-9' "$tmp/b.json" >/dev/null
run --reps 2 --ideal --format json -o "$tmp/i.json" || fail "ideal run"
check "ideal settings" jq -e '.params.ideal and .params.pa == 1 and .params.latency == 0 and .params.pilot_mean == 0 and .params.mode == "datalink"' "$tmp/i.json" >/dev/null
cat > "$tmp/s.ini" <<'EOF'
# a scenario
[scenario]
pa = 0.5
lambda_dw = 40   ; inline comment
mode = datalink
EOF
run --reps 2 --pa 0.7 --config "$tmp/s.ini" --format json -o "$tmp/c.json" || fail "config run"
check "config read, options override it wherever they stand" jq -e '.params.pa == 0.7 and .params.lambda_dw == 40 and .params.mode == "datalink"' "$tmp/c.json" >/dev/null

# ---- the trace -----------------------------------------------------------------------
run --reps 3 --pa 0.8 --trace "$tmp/tr.csv" --format json -o "$tmp/tr.json" || fail "trace run"
check "trace header" test "$(head -1 "$tmp/tr.csv")" = "id,stream,entry,turn,merge,hold,immediate,attempts,status"
run --reps 1 --pa 0.8 --format json -o "$tmp/tr1.json" || fail "rep 0 alone"
ndw=$(jq .n_downwind "$tmp/tr1.json")
nm=$(jq .n_merged "$tmp/tr1.json")
check "trace has rep 0's downwind aircraft ($ndw)" test "$(grep -c ',DW,' "$tmp/tr.csv")" -eq "$ndw"
check "trace has rep 0's merges ($nm)" test "$(grep -c ',merged$' "$tmp/tr.csv")" -eq "$nm"
check "trace: hold = turn - entry, merge = turn + 60" awk -F, 'NR > 1 && $2 == "DW" && $9 == "merged" { if (($4 - $3 - $6)^2 > 1e-10 || ($5 - $4 - 60)^2 > 1e-10) bad = 1 } END { exit bad }' "$tmp/tr.csv"
check "trace: entries in order" awk -F, 'NR > 2 && $3 < prev { bad = 1 } NR > 1 { prev = $3 } END { exit bad }' "$tmp/tr.csv"

# ---- bad input ----------------------------------------------------------------------
# expect_bad PATTERN ARGS...: exit 2, one line on stderr matching PATTERN,
# and neither the -o file nor a temporary left behind.
expect_bad() { pat=$1; shift; bad_input "$tmp/out.json" "$pat" "$RWYCAP" run --reps 2 -o "$tmp/out.json" "$@"; }
expect_bad '\-\-pa: 0 is out of range; allowed (0, 1]' --pa 0
expect_bad '\-\-pa: 1.5 is out of range' --pa 1.5
expect_bad "\-\-pa: 'abc' is not a finite decimal number" --pa abc
expect_bad '\-\-pa: needs an argument' --pa
expect_bad '\-\-lambda-si: 0 is out of range; allowed (0, inf) /h' --lambda-si 0
expect_bad '\-\-lambda-dw: -3 is out of range' --lambda-dw -3
expect_bad '\-\-mu-on: 0 is out of range' --mu-on 0
expect_bad '\-\-horizon: 0 is out of range' --horizon 0
expect_bad "\-\-horizon: 'inf' is not a finite decimal number" --horizon inf
expect_bad '\-\-dt: 0 is out of range' --dt 0
expect_bad '\-\-dt: -1 is out of range' --dt -1
expect_bad '\-\-dt: dt 5000 is longer than the horizon 3600' --dt 5000
expect_bad '\-\-tsep: 0 is out of range' --tsep 0
expect_bad '\-\-tau-max: tau-max 3 is below tau-min 5' --tau-min 5 --tau-max 3
expect_bad '\-\-tau-min: tau-max 7 is below tau-min 8' --tau-min 8
expect_bad '\-\-tau-min: \[tau-min, tau-max\] = \[60, 70\] s holds no probability' --tau-min 60 --tau-max 70
expect_bad '\-\-pilot-shape: 0 is out of range' --pilot-shape 0
expect_bad '\-\-beta-si: 60 is out of range; allowed (0, 56.25) /h' --beta-si 60
expect_bad '\-\-beta-si: conflicts with \-\-lambda-si' --lambda-si 10 --beta-si 10
expect_bad "\-\-mode: 'radio' is not a mode; allowed voice|datalink" --mode radio
expect_bad "\-\-engine: 'fast' is not an engine; allowed step|event" --engine fast
expect_bad "\-\-reps: '0' is not an integer in \[1," --reps 0
expect_bad "\-\-seed: '-1' is not an integer" --seed -1
expect_bad "\-\-format: 'xml' is not a format; allowed text|json|csv" --format xml
expect_bad "\-\-threads: '0' is not an integer" --threads 0
expect_bad '\-\-bogus: unknown option' --bogus
expect_bad "'extra': unexpected argument" extra
expect_bad '\-\-pa: conflicts with \-\-ideal' --ideal --pa 0.5
expect_bad '\-\-mode: voice conflicts with \-\-ideal' --ideal --mode voice
# the separation physics: every relation in one line naming the option
expect_bad "\-\-vapp: names classes, which land only with a fleet" --vapp large=150
expect_bad "\-\-rot: names classes, which land only with a fleet" --rot large=48:11
expect_bad "\-\-rot: 'heavy=0:5' is not occupancy by class; allowed CLASS=MEAN:SD" --fleet heavy=1 --rot heavy=0:5
expect_bad "\-\-vapp: 'heavy=0' is not approach speeds" --fleet heavy=1 --vapp heavy=0
expect_bad "\-\-vapp: class 'H' is not in the wake table (small, large, b757, heavy; names are case-sensitive)" --fleet heavy=1 --vapp H=150
expect_bad "\-\-headwind: 200 is out of range; allowed \[-50, 150\] kt" --headwind 200
expect_bad "\-\-headwind: 100 kt leaves heavy (100 kt) 0 kt over the ground; every class of the wake table needs at least 10 kt" --fleet heavy=1 --vapp heavy=100 --headwind 100
expect_bad "\-\-headwind: 135 kt leaves vref (140 kt) 5 kt over the ground" --headwind 135
expect_bad "\-\-headwind: 145 kt leaves large (140 kt, vref) -5 kt over the ground" --fleet small=1 --vapp small=200 --headwind 145
expect_bad "\-\-separation: 'radar' is not one of distance|time" --separation radar
expect_bad "\-\-mrs: 0 is out of range; allowed (0, 50\] nm" --mrs 0
expect_bad "\-\-fleet: class 'large' is not in the wake table (J, H, M, L" --wake icao --fleet large=1
expect_bad "\-\-fleet-si: the wake table names no reference class for the downwind stream, which has no fleet; give \-\-fleet-dw too" --wake "a=3,3;b=3,3" --fleet-si a=1
expect_bad "\-\-beta-si: 45 is out of range; allowed (0, 40) /h (3600 / the stream's mean separation)" --fleet large=0.5,heavy=0.5 --beta-si 45
expect_bad "\-\-beta-si: 40 is out of range; allowed (0, 40) /h" --fleet large=0.5,heavy=0.5 --beta-si 40
expect_bad "\-\-wake: 'a=2.5,,3;b=1,2'" --wake "a=2.5,,3;b=1,2"
expect_bad "\-\-fleet: 'large=0.5,,heavy=0.5' is not a fleet" --fleet large=0.5,,heavy=0.5
expect_bad "\-\-vapp: 'heavy=20' is not approach speeds; allowed CLASS=KT,... each in \[30, 400\]" --fleet heavy=1 --vapp heavy=20
expect_bad "\-\-config $tmp/missing.ini: No such file or directory" --config "$tmp/missing.ini"
printf '[scenario]\npa = 0.5\nfoo = 3\n' > "$tmp/k.ini"
expect_bad "$tmp/k.ini:3: foo: unknown key" --config "$tmp/k.ini"
printf '[scenario]\npa = 0.5\n\nlambda-si = -2\n' > "$tmp/v.ini"
expect_bad "$tmp/v.ini:4: lambda-si: -2 is out of range" --config "$tmp/v.ini"
printf '# ok\npa = 0.5\nthis line has no equals sign\n' > "$tmp/m.ini"
expect_bad "$tmp/m.ini:3: malformed line" --config "$tmp/m.ini"
printf '[traffic]\npa = 0.5\n' > "$tmp/s2.ini"
expect_bad "$tmp/s2.ini:1: \[traffic\]: unknown section; allowed \[scenario\], \[wake\] or none" --config "$tmp/s2.ini"
printf 'tau_min = 6\ntau_max = 5\n' > "$tmp/r.ini"
expect_bad "$tmp/r.ini:2: tau_max: tau-max 5 is below tau-min 6" --config "$tmp/r.ini"

# ---- a wake table of the scenario's own: [wake], --wake, RECAT-style names ----
cat > "$tmp/six.ini" <<'EOF'
[scenario]
# the fleet names classes the table below defines: order does not matter
fleet-si = b=0.5,d=0.5
fleet-dw = a=0.2,c=0.3,f=0.5
[wake]
; leader = its trailers a, b, c, d, e, f in nm
a = 3, 4, 5, 5, 6, 8
b = 3, 3, 4, 4, 5, 7
c = 3, 3, 3, 3, 4, 6
d = 3, 3, 3, 3, 3, 5
e = 3, 3, 3, 3, 3, 4
f = 3, 3, 3, 3, 3, 3
EOF
six="a=3,4,5,5,6,8;b=3,3,4,4,5,7;c=3,3,3,3,4,6;d=3,3,3,3,3,5;e=3,3,3,3,3,4;f=3,3,3,3,3,3"
"$RWYCAP" run --config "$tmp/six.ini" --reps 3 --format json --trace "$tmp/six-trace.csv" -o "$tmp/six.json" || fail "[wake] run"
check "[wake]: the table in the report" jq -e --arg w "$six" '.params.wake == $w and .params.fleet_si == "b=0.5;d=0.5"' "$tmp/six.json"
check "its E[sep] by hand: (3 + 4 + 3 + 3) / 4 nm at 140 kt" jq -e '(.theory.sep_mean_s - 3.25 * 3600 / 140 | fabs) < 1e-9' "$tmp/six.json"
check "the trace names its table and its classes" sh -c "grep -q '^# wake: $six\$' '$tmp/six-trace.csv' && awk -F, '/^[0-9]/ { print \$10 }' '$tmp/six-trace.csv' | sort -u | tr '\n' ' ' | grep -q '^a b c d f \$'"
"$RWYCAP" run --wake "$six" --fleet-si b=0.5,d=0.5 --fleet-dw a=0.2,c=0.3,f=0.5 --reps 3 --format json -o "$tmp/six2.json" || fail "--wake"
check "--wake on the command line: the same numbers as [wake]" sh -c "jq -S 'del(.params)' '$tmp/six.json' > '$tmp/a.j' && jq -S 'del(.params)' '$tmp/six2.json' > '$tmp/b.j' && cmp -s '$tmp/a.j' '$tmp/b.j'"
"$RWYCAP" render timeline --trace "$tmp/six-trace.csv" -o "$tmp/six-tl.png" || fail "timeline of a six-class trace"
"$RWYCAP" render schematic --trace "$tmp/six-trace.csv" --at 1800 -o "$tmp/six-sch.png" --layout "$tmp/six-sch.json" || fail "schematic of a six-class trace"
check "the schematic's key names the trace's classes" jq -e '[.items[] | select(.kind == "legend") | .text] | index("a") != null and index("f") != null' "$tmp/six-sch.json"
expect_bad "\-\-fleet-si: class 'heavy' is not in the wake table (a, b, c, d, e, f; names are case-sensitive)" --config "$tmp/six.ini" --fleet-si heavy=1
printf '[wake]\na = 3, 4\nb = 3\n' > "$tmp/w1.ini"
expect_bad "$tmp/w1.ini:2: \[wake\] (rows from line 2 on): .*row a has 2 separations; 2 classes need 2\|row b has 1 separations" --config "$tmp/w1.ini"
printf '[scenario]\nwake = paper\n[wake]\nx = 3\n' > "$tmp/w2.ini"
expect_bad "$tmp/w2.ini:4: \[wake\]: the table is given twice" --config "$tmp/w2.ini"
printf '[wake]\na = 3, 3\nb = 3, 3\n[scenario]\nreps = 2\n[wake]\nc = 3\n' > "$tmp/w4.ini"
expect_bad "$tmp/w4.ini:6: \[wake\]: a second \[wake\] section" --config "$tmp/w4.ini"
printf '[wake]\na = 3, 3\nbogus\n' > "$tmp/w5.ini"
expect_bad "$tmp/w5.ini:3: \[wake\]: 'bogus' is not a row NAME = NM, NM, ..." --config "$tmp/w5.ini"
printf '[wake]\nX! = 3\n' > "$tmp/w3.ini"
expect_bad "$tmp/w3.ini:2: \[wake\] (rows from line 2 on): .*NAME 1 to 15 of A-Z, a-z" --config "$tmp/w3.ini"
expect_bad "\-\-wake: 'a=3,4;b=3,x'" --wake "a=3,4;b=3,x"
expect_bad "\-\-wake: .*more\|1 to 6 rows" --wake "a=1;b=1;c=1;d=1;e=1;f=1;g=1"
expect_bad "\-o $tmp/nodir/x.json: No such file or directory" -o "$tmp/nodir/x.json"
expect_bad "\-\-trace $tmp/nodir/t.csv: No such file or directory" --trace "$tmp/nodir/t.csv"

expect_bad "\-\-ideal: takes no value" --ideal=yes
expect_bad "\-\-lambda: ambiguous; could be \-\-lambda-si, \-\-lambda-dw" --lambda 3
expect_bad "\-\-seed: ' -1' is not an integer" --seed " -1"
mkdir -p "$tmp/adir"
expect_bad "\-o $tmp/adir: is a directory" -o "$tmp/adir"
expect_bad "\-\-trace $tmp/adir: is a directory" --trace "$tmp/adir"
expect_bad "\-o $tmp/out.json: also given to \-\-trace" --trace "$tmp/out.json"
printf 'pa = 0.5\n' > "$tmp/in.ini"
cp "$tmp/in.ini" "$tmp/in0.ini"
"$RWYCAP" run --reps 2 --config "$tmp/in.ini" -o "$tmp/in.ini" 2> "$tmp/err"; st=$?
check "a scenario file is an input: -o onto it exits 2 ($st)" test "$st" -eq 2
check "and leaves it as it was" cmp -s "$tmp/in.ini" "$tmp/in0.ini"
check "and says so" grep -q "an output must not replace an input" "$tmp/err"

# ---- scenario files, hostile and friendly ------------------------------------------
printf '[scenario]\npa = 0.7 # a comment after the value\n  lambda_dw = 20\n' > "$tmp/c1.ini"
check "comments after a value, indented keys" sh -c "'$RWYCAP' run --reps 2 --config '$tmp/c1.ini' --format json | jq -e '.params.pa == 0.7 and .params.lambda_dw == 20' >/dev/null"
printf 'pa = 0.5\n  0.6\n' > "$tmp/c2.ini"
expect_bad "$tmp/c2.ini:2: malformed line" --config "$tmp/c2.ini"
printf 'pa = 0.5\0junk\n' > "$tmp/c3.ini"
expect_bad "$tmp/c3.ini:1: a NUL byte" --config "$tmp/c3.ini"
expect_bad "/dev/zero:1: a NUL byte" --config /dev/zero
printf '# %0300d\npa = 0.5\nfoo = 1\n' 0 > "$tmp/c4.ini"
expect_bad "$tmp/c4.ini:3: foo: unknown key" --config "$tmp/c4.ini"
printf 'pa = 0.5\n[other]\n' > "$tmp/c5.ini"
expect_bad "$tmp/c5.ini:2: \[other\]: unknown section" --config "$tmp/c5.ini"
expect_bad "\-\-config $tmp/adir: Is a directory" --config "$tmp/adir"
# the command line wins over the file where two keys exclude each other
printf 'beta_si = 30\nideal = false\npa = 0.6\n' > "$tmp/c6.ini"
check "--lambda-si over the file's beta_si" sh -c "'$RWYCAP' run --reps 2 --config '$tmp/c6.ini' --lambda-si 30 --format json | jq -e '.params.lambda_si == 30' >/dev/null"
check "--ideal over the file's pa" sh -c "'$RWYCAP' run --reps 2 --config '$tmp/c6.ini' --ideal --format json | jq -e '.params.pa == 1 and .params.ideal' >/dev/null"
printf 'ideal = true\n' > "$tmp/c7.ini"
expect_bad "\-\-pa: conflicts with $tmp/c7.ini:1: ideal" --config "$tmp/c7.ini" --pa 0.5

# ---- nothing half-written when interrupted ----------------------------------------------
# A background job of a script starts with SIGINT ignored; env gives it
# back its default so the program sees a Ctrl-C as from a terminal.
for sig in INT TERM; do
    env --default-signal=$sig "$RWYCAP" run --engine step --reps 1000000 \
        --threads 1 -o "$tmp/int.json" 2>/dev/null &
    pid=$!
    sleep 0.5
    kill -$sig "$pid"
    wait "$pid"
    st=$?
    check "SIG$sig ends the run by the signal ($st)" test "$st" -gt 128
    check "SIG$sig leaves no output file" test ! -e "$tmp/int.json"
    check "SIG$sig leaves no temporary" sh -c "! ls '$tmp'/.int.json.* >/dev/null 2>&1"
done

# a closed pipe (SIGPIPE) leaves no temporary either
"$RWYCAP" run --reps 2 --trace "$tmp/pipe.csv" | true
check "SIGPIPE leaves no temporary" sh -c "! ls '$tmp'/.pipe.csv.* >/dev/null 2>&1"

# ---- the program ---------------------------------------------------------------------------
check "run --help" sh -c "'$RWYCAP' run --help | grep -q -- '--lambda-si'"
"$RWYCAP" > /dev/null 2> "$tmp/err"; st=$?
check "no command: exit 2 ($st), one line" test "$st" -eq 2 -a "$(wc -l < "$tmp/err")" -eq 1
for args in "help run extra" "--version x" "help frobnicate" "help atc sweep x"; do
    "$RWYCAP" $args > /dev/null 2> "$tmp/err"; st=$?
    check "rwycap $args: exit 2 ($st), one line" test "$st" -eq 2 -a "$(wc -l < "$tmp/err")" -eq 1
done
check "rwycap help atc sweep is atc sweep's help" sh -c "'$RWYCAP' help atc sweep | head -1 | grep -q '^usage: rwycap atc sweep '"
"$RWYCAP" run --help > /dev/full 2> /dev/null; st=$?
check "help to a full disk: exit 1 ($st)" test "$st" -eq 1
"$RWYCAP" frobnicate > /dev/null 2>&1; st=$?
check "unknown command: exit 2 ($st)" test "$st" -eq 2
check "--version" sh -c "'$RWYCAP' --version | grep -q '^rwycap '"

# a FIFO (or /dev/null) is written in place, not replaced by a file
mkfifo "$tmp/fifo"
cat "$tmp/fifo" > "$tmp/fromfifo" &
"$RWYCAP" run --reps 1 --format csv -o "$tmp/fifo" || fail "run -o FIFO"
wait
check "-o FIFO: still a FIFO, the rows came through it" sh -c "test -p '$tmp/fifo' && grep -q '^throughput' '$tmp/fromfifo' || grep -q ',' '$tmp/fromfifo'"
check "-o /dev/null: still a device" sh -c "'$RWYCAP' run --reps 1 -o /dev/null && test -c /dev/null"

finish
