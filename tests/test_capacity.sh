#!/bin/sh
# test_capacity.sh: `rwycap capacity`: the saturation capacity in the
# appendix's setting is the closed form beta_max (20 ten-hour
# replications, within 2%, as tests/test_theory holds the sweep); at P_A 0.5
# voice ranks below datalink, with intervals apart; the JSON is one object
# or, over --modes and --sweep-pa, an array of them; the practical
# capacity's demand follows --mix; bad input gets exit 2 and one line.
. "$(dirname "$0")/lib.sh"
command -v jq >/dev/null 2>&1 || { echo "test_capacity.sh needs jq" >&2; exit 1; }

cap() { "$RWYCAP" capacity "$@"; }

for b in 10 20 30; do
    got=$(cap --ideal --beta-si $b --horizon 36000 --reps 20 --batches 2 --format json | jq '.saturation.mean')
    want=$("$RWYCAP" theory --grid-si $b,$b,1 --grid-dw 56,56,1 | awk -F, 'END { print $5 }')
    check "ideal, beta_SI $b: saturation capacity $got /h is the closed form beta_max $want /h (2%)" \
        awk -v g="$got" -v w="$want" 'BEGIN { exit !(g > 0 && (g - w < 0 ? w - g : g - w) <= 0.02 * w) }'
done

got=$(cap --ideal --fleet large=0.5,heavy=0.5 --rot 48,11 --beta-si 20 --horizon 36000 --reps 20 --batches 2 --format json)
check "ideal, large/heavy 50/50 with occupancy: saturation capacity within 2% of its closed form" \
    jq -e '.beta_max_ideal > 0 and ((.saturation.mean - .beta_max_ideal) | fabs) <= 0.02 * .beta_max_ideal' <<EOF
$got
EOF
want=$("$RWYCAP" theory --fleet large=0.5,heavy=0.5 --rot 48,11 --grid-si 20,20,1 --grid-dw 30,30,1 | awk -F, 'END { print $5 }')
check "and that closed form is theory's ($want /h)" jq -e --argjson w "$want" '((.beta_max_ideal - $w) | fabs) < 1e-6' <<EOF
$got
EOF

cap --modes voice,datalink --sweep-pa 1,0.5 --format json -o "$tmp/t.json" || fail "table"
check "a table: an array of four rows, each with mode, pa, saturation and practical" \
    jq -e 'length == 4 and all(.[]; has("mode") and has("pa") and (.saturation | has("mean") and has("ci95")) and (.practical | has("mean") and has("ci95")))' "$tmp/t.json"
check "at P_A 0.5 voice's practical capacity lies below datalink's, intervals apart" \
    jq -e '[.[] | select(.pa == 0.5)] | (map(select(.mode == "voice"))[0].practical) as $v | (map(select(.mode == "datalink"))[0].practical) as $d | $v.mean + $v.ci95 < $d.mean - $d.ci95' "$tmp/t.json"
check "and its saturation capacity too" \
    jq -e '[.[] | select(.pa == 0.5)] | (map(select(.mode == "voice"))[0].saturation) as $v | (map(select(.mode == "datalink"))[0].saturation) as $d | $v.mean + $v.ci95 < $d.mean - $d.ci95' "$tmp/t.json"
check "at P_A 1 voice and datalink are the same by the model" \
    jq -e '[.[] | select(.pa == 1)] | .[0].practical.mean == .[1].practical.mean' "$tmp/t.json"
check "practical at most saturation (within their intervals)" \
    jq -e 'all(.[]; .practical.mean <= .saturation.mean + .saturation.ci95 + .practical.ci95)' "$tmp/t.json"
cap --format json -o "$tmp/one.json" || fail "one row"
check "one mode and P_A: one object" jq -e 'type == "object" and .mode == "voice" and .pa == 1' "$tmp/one.json"
cap --mix 0.5 --format json -o "$tmp/mix.json" || fail "--mix"
check "--mix 0.5: the practical point has beta_DW = 0.5 beta_SI" \
    jq -e '(.at.beta_dw / .at.beta_si - 0.5 | fabs) < 1e-6' "$tmp/mix.json"
cap --delay 60 --format json -o "$tmp/d60.json" || fail "--delay 60"
check "a smaller acceptable delay, a smaller practical capacity" \
    jq -n -e --slurpfile a "$tmp/d60.json" --slurpfile b "$tmp/one.json" '$a[0].practical.mean < $b[0].practical.mean'
cap --format csv | head -1 > "$tmp/h.csv"
check "CSV header" grep -q "^mode,pa,delay_s,saturation_mean,saturation_ci95,practical_mean" "$tmp/h.csv"

# the separation physics: capacity, theory and run take one pair rule
sep="--wake recat-eu --fleet-si A=0.05,B=0.2,D=0.7,F=0.05 --vapp F=120 --headwind 20"
want=$("$RWYCAP" theory $sep --grid-si 20,20,1 --grid-dw 10,10,1 | awk -F, 'END { print $5 }')
"$RWYCAP" run $sep --beta-si 20 --beta-dw 10 --reps 2 --format json -o "$tmp/sep.json" || fail "run, separation physics"
check "theory's beta_max at beta_SI 20 is run's at --beta-si 20 ($want /h), with the pairs' rates" \
    jq -e --argjson w "$want" '((.theory.beta_max - $w) | fabs) < 1e-9 * $w and ((.params.beta_si - 20) | fabs) < 1e-9' "$tmp/sep.json"
cap $sep --beta-si 20 --reps 10 --batches 2 --format json -o "$tmp/sepcap.json" || fail "capacity, separation physics"
check "and capacity's beta_max_ideal and its demand's beta_SI are the same" \
    jq -e --argjson w "$want" '((.beta_max_ideal - $w) | fabs) < 1e-9 * $w and ((.at.beta_si - 20) | fabs) < 1e-6' "$tmp/sepcap.json"
one=$(cap --fleet-dw heavy=1 --reps 10 --batches 2 --format json | jq -c '[.saturation.mean, .practical.mean, .beta_max_ideal]')
both=$(cap --fleet-dw heavy=1 --fleet-si large=1 --reps 10 --batches 2 --format json | jq -c '[.saturation.mean, .practical.mean, .beta_max_ideal]')
check "a downwind fleet alone: the straight-in stream is large, as if named ($one)" test "$one" = "$both"

expect_bad() { pat=$1; shift; bad_input "$tmp/out.txt" "$pat" "$RWYCAP" capacity "$@" -o "$tmp/out.txt"; }
expect_bad "\-\-batches: '1' is not an integer in \[2, 64\]" --batches 1
expect_bad "\-\-reps: 3, fewer than \-\-batches 5" --reps 3
expect_bad "\-\-delay: '0' is out of range" --delay 0
expect_bad "\-\-modes: 'radio' is not a mode" --modes radio
expect_bad "\-\-sweep-pa: 0 is out of range" --sweep-pa 0
finish
