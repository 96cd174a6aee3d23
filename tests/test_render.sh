#!/bin/sh
# test_render.sh: `rwycap render` from the outside: every figure in every
# format decodes (PNG signature and asked size, PDF header, trailer and one
# page, SVG well-formed by xmllint when present), a data figure redraws
# from a table of rwycap analyze, the planner's figures draw from the
# committed demonstrations (tests/data/atc_demo.csv) and their plans, and
# bad input gets exit 2 with one line and no output file.
. "$(dirname "$0")/lib.sh"

# PNG width and height from the IHDR chunk
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{ printf "%dx%d", $1*16777216 + $2*65536 + $3*256 + $4, $5*16777216 + $6*65536 + $7*256 + $8 }'; }
is_png() { [ "$(od -An -tx1 -N8 "$1" | tr -d ' ')" = "89504e470d0a1a0a" ]; }
is_pdf() { head -c 7 "$1" | grep -q '^%PDF-1\.' && tail -c 8 "$1" | grep -q '%%EOF' &&
           [ "$(grep -a -c '/Type /Page$\|/Type /Page ' "$1")" -eq 1 ]; }
is_svg() {
    head -c 5 "$1" | grep -q '<?xml' || return 1
    if command -v xmllint >/dev/null 2>&1; then xmllint --noout "$1" 2>/dev/null; else grep -q '</svg>' "$1"; fi
}

"$RWYCAP" sweep --samples 1500 --quiet -o "$tmp/s.csv" || fail "sweep"
"$RWYCAP" sweep --ideal --samples 1500 --quiet -o "$tmp/i.csv" || fail "ideal sweep"
"$RWYCAP" run --reps 1 --lambda-dw 40 --trace "$tmp/tr.csv" > /dev/null || fail "trace"

for fig in schematic link uncertainty contours curves slope validation; do
    case $fig in
        contours|curves|slope) in="--input $tmp/s.csv" ;;
        validation) in="--input $tmp/i.csv" ;;
        *) in="" ;;
    esac
    for fmt in png pdf svg; do
        out=$tmp/$fig.$fmt
        "$RWYCAP" render $fig $in --width 600 -o "$out" 2> "$tmp/err" || { fail "$fig $fmt: $(cat "$tmp/err")"; continue; }
        case $fmt in
            png) check "$fig.png decodes" is_png "$out"
                 s=$(png_size "$out")
                 case $s in 600x*) ok ;; *) fail "$fig.png is $s, want 600 wide" ;; esac ;;
            pdf) check "$fig.pdf decodes" is_pdf "$out" ;;
            svg) check "$fig.svg is well-formed" is_svg "$out" ;;
        esac
    done
done
s=$(png_size "$tmp/uncertainty.png")
check "height follows the width (1600x650 -> 600x244): $s" test "$s" = "600x244"
"$RWYCAP" render link --width 333 --height 222 -o "$tmp/wh.png" || fail "width and height"
check "--width --height give the size" test "$(png_size "$tmp/wh.png")" = "333x222"
"$RWYCAP" render link --format svg -o - > "$tmp/stdout.svg" || fail "to stdout"
check "-o - writes to standard output" is_svg "$tmp/stdout.svg"
(cd "$tmp" && "$RWYCAP" render uncertainty --format pdf) || fail "default name"
check "default file name FIGURE.FORMAT" is_pdf "$tmp/uncertainty.pdf"
"$RWYCAP" render schematic --trace "$tmp/tr.csv" --at 2000 -o "$tmp/st.png" || fail "schematic --trace"
check "schematic from a trace" is_png "$tmp/st.png"
# a data figure redrawn from analyze's tables, without the sweep
"$RWYCAP" analyze --outdir "$tmp" "$tmp/s.csv" || fail "analyze"
"$RWYCAP" render contours --input "$tmp/surfaces.csv" --metric holding -o "$tmp/t1.png" || fail "contours from a table"
check "contours from a surfaces table" is_png "$tmp/t1.png"
"$RWYCAP" render curves --input "$tmp/curves.csv" --pa 1 -o "$tmp/t2.pdf" || fail "curves from a table"
check "curves from a curves table" is_pdf "$tmp/t2.pdf"
"$RWYCAP" render slope --input "$tmp/slope.csv" -o "$tmp/t3.svg" || fail "slope from a slope table"
check "slope from a slope table" is_svg "$tmp/t3.svg"
"$RWYCAP" render link -o "$tmp/r1.pdf" && "$RWYCAP" render link -o "$tmp/r2.pdf"
check "the same figure twice: the same PDF" cmp -s "$tmp/r1.pdf" "$tmp/r2.pdf"

# ---- bad input ----------------------------------------------------------------------
expect_bad() { pat=$1; shift; bad_input "$tmp/out.png" "$pat" "$RWYCAP" render "$@" -o "$tmp/out.png"; }
printf 'beta_si,beta_dw,mode,pa\n1,2,voice,1\n' > "$tmp/nocols.csv"
printf '# nothing\nmode,pa,beta_si_lo,beta_si_hi,beta_dw_lo,beta_dw_hi,beta_si_mean,beta_dw_mean,throughput_n,throughput_mean,throughput_sd,throughput_ci95,immediate_n,immediate_mean,immediate_sd,immediate_ci95,hold_n,hold_mean,hold_sd,hold_ci95,theory_throughput\n' > "$tmp/empty.csv"
expect_bad "'frobnicate' is not a figure" frobnicate
expect_bad "no figure given" --width 300
expect_bad "contours: needs \-\-input FILE" contours
expect_bad "nocols.csv:1: not a sweep CSV, a table of rwycap analyze nor of rwycap theory" contours --input "$tmp/nocols.csv"
expect_bad "empty.csv: no data" contours --input "$tmp/empty.csv"
expect_bad "missing.csv: No such file or directory" curves --input "$tmp/missing.csv"
expect_bad "no cells at the P_A asked for" contours --input "$tmp/s.csv" --pa 0.55
expect_bad "\-\-metric: 'speed' is not a metric" contours --input "$tmp/s.csv" --metric speed
expect_bad "\-\-format: 'gif' is not a format" link --format gif
expect_bad "\-\-format pdf: \-o .*out.png says png" link --format pdf
expect_bad "\-\-width: '5' is not an integer" link --width 5
expect_bad "\-\-levels: '5,1,1' is not LO,HI,STEP" contours --input "$tmp/s.csv" --levels 5,1,1
expect_bad "\-\-pa: 1.5 is out of range" contours --input "$tmp/s.csv" --pa 1.5
expect_bad "slope.csv: a slope table has no cells" contours --input "$tmp/slope.csv"
expect_bad "surfaces.csv: not an \-\-ideal sweep nor a table of analyze \-\-validation" validation --input "$tmp/surfaces.csv"
expect_bad "s.csv: not an \-\-ideal sweep" validation --input "$tmp/s.csv"
# the planner's figures, from the committed demonstrations
demo=$(dirname "$0")/data/atc_demo.csv
"$RWYCAP" atc train --tracks "$demo" --epochs 1 --expansions 20000 -q -o "$tmp/am.csv" &&
"$RWYCAP" atc eval -m "$tmp/am.csv" --tracks "$demo" --expansions 20000 --plans "$tmp/ap.csv" > /dev/null &&
"$RWYCAP" atc sweep -m "$tmp/am.csv" --tracks "$demo" --si 3 --dw 4 --pa 1 --reps 1 --window 900 \
    --expansions 20000 -q --flown "$tmp/af.csv" -o "$tmp/as.csv" || fail "atc train, eval, sweep"
check "atc sweep --flown: 7 tracks" test "$(awk -F, 'NR > 2 { print $1 }' "$tmp/af.csv" | sort -u | wc -l)" -eq 7
for fmt in png pdf svg; do
    "$RWYCAP" render atc-tracks --input "$tmp/ap.csv" --tracks "$demo" --instants 300,600,900,1200 \
        --width 600 -o "$tmp/at.$fmt" 2> "$tmp/err" || fail "atc-tracks $fmt: $(cat "$tmp/err")"
    "$RWYCAP" render atc-entry --input "$tmp/af.csv" --tracks "$demo" --width 600 -o "$tmp/ae.$fmt" \
        2> "$tmp/err" || fail "atc-entry $fmt: $(cat "$tmp/err")"
done
check "atc-tracks.png 600x600, atc-entry.png 600x440" test "$(png_size "$tmp/at.png") $(png_size "$tmp/ae.png")" = "600x600 600x440"
check "atc figures as PDF and SVG" sh -c "
    head -c 7 '$tmp/at.pdf' | grep -q '^%PDF-1' && head -c 5 '$tmp/ae.svg' | grep -q '<?xml'"
"$RWYCAP" render atc-tracks --input "$tmp/af.csv" -o "$tmp/at1.png" || fail "atc-tracks, one panel"
"$RWYCAP" atc eval -m "$tmp/am.csv" --tracks "$demo" --expansions 20000 --format csv -o "$tmp/ae.csv" &&
"$RWYCAP" render atc-groups --input "$tmp/ae.csv" --width 600 -o "$tmp/ag.png" || fail "atc-groups"
check "atc-groups from atc eval's CSV, 600x600" test "$(png_size "$tmp/ag.png")" = "600x600"
check "atc-tracks of whole tracks" is_png "$tmp/at1.png"
expect_bad "atc-tracks: needs \-\-input FILE (planned tracks" atc-tracks
expect_bad "\-\-airport: one runway only" atc-tracks --input "$tmp/af.csv" \
    --runway 47.45,-122.3,130,180 --airport 47.46,-122.3,130
expect_bad "atc-entry: needs \-\-input FILE (augmented tracks" atc-entry
expect_bad "\-\-instants: -5 is out of range" atc-tracks --input "$tmp/ap.csv" --instants 100,-5
expect_bad "\-\-tracks $tmp/missing.csv: No such file or directory" atc-entry --input "$tmp/af.csv" --tracks "$tmp/missing.csv"
expect_bad "\-\-input $tmp/s.csv:[0-9]*: not a track CSV" atc-tracks --input "$tmp/s.csv"
expect_bad "s.csv:[0-9]*: no column 'group'; give the CSV of atc eval" atc-groups --input "$tmp/s.csv"
# smoothing never makes a value its cells do not have (a holding time
# below 0), and a level at a panel's extreme (immediate turns 1.0, a
# plateau) gets no line
"$RWYCAP" render contours --metric holding --input "$tmp/s.csv" -o "$tmp/ho.png" --layout "$tmp/ho.json" &&
"$RWYCAP" render contours --metric immediate --input "$tmp/s.csv" -o "$tmp/im.png" --layout "$tmp/im.json" ||
    fail "contours of holding and immediate turns"
check "holding contours: the colour bar starts at 0" sh -c \
    "jq -e '[.items[] | select(.kind == \"colorbar\") | .text | gsub(\"−\"; \"-\") | tonumber?] | min == 0' '$tmp/ho.json' > /dev/null"
check "immediate contours: no line at the plateau level 1.0" sh -c \
    "jq -e '[.items[] | select(.kind == \"contour-label\" and .text == \"1.0\")] | length == 0' '$tmp/im.json' > /dev/null"

# a mixed fleet: aircraft coloured by wake class, the key says the classes
"$RWYCAP" render schematic --fleet small=0.3,large=0.4,heavy=0.3 --lambda-dw 40 --at 2400 \
    -o "$tmp/sfl.png" --layout "$tmp/sfl.json" || fail "schematic with a fleet"
check "schematic with a fleet: a key of the classes and the pairs' separation range" sh -c \
    "jq -e '[.items[] | select(.kind == \"legend\") | .text] == [\"small\", \"large\", \"heavy\"]' '$tmp/sfl.json' > /dev/null &&
     jq -e 'any(.items[]; .text | test(\"64–154 s by wake pair\"))' '$tmp/sfl.json' > /dev/null"

# beyond the paper: delta, capacity-delay, timeline, theory maps, --ci-mask
for fig in delta capacity-delay timeline; do
    case $fig in timeline) in="--trace $tmp/tr.csv" ;; *) in="--input $tmp/s.csv" ;; esac
    for fmt in png pdf svg; do
        "$RWYCAP" render $fig $in --width 600 -o "$tmp/$fig.$fmt" 2> "$tmp/err" ||
            fail "$fig $fmt: $(cat "$tmp/err")"
    done
    check "$fig as PNG, PDF and SVG" sh -c "test \"\$(od -An -tx1 -N4 '$tmp/$fig.png' | tr -d ' ')\" = 89504e47 &&
        head -c 7 '$tmp/$fig.pdf' | grep -q '^%PDF-1' && head -c 5 '$tmp/$fig.svg' | grep -q '<?xml'"
done
titles() { jq -r '[.items[] | select(.kind == "title") | .text] | join(" | ")' "$1"; }
"$RWYCAP" render delta --input "$tmp/s.csv" -o "$tmp/d.png" --layout "$tmp/d.json" || fail "delta"
check "delta: rows at P_A 0.9, 0.7, 0.5 against P_A 1 by default" sh -c \
    "titles() { jq -r '[.items[] | select(.kind == \"title\") | .text] | join(\" | \")' \"\$1\"; }
     t=\$(titles '$tmp/d.json'); case \$t in *'PA = 0.9 vs 1'*'PA = 0.7 vs 1'*'PA = 0.5 vs 1'*) exit 0 ;; *) exit 1 ;; esac"
check "delta: the colour bar is symmetric about 0 (a level each side, no 0 level)" sh -c \
    "jq -e '[.items[] | select(.kind == \"colorbar\") | .text | gsub(\"−\"; \"-\") | tonumber? ] as \$v | (\$v | min) == -(\$v | max) and (\$v | index(0)) == null' '$tmp/d.json' > /dev/null"
"$RWYCAP" render delta --against voice --pa 1 --input "$tmp/s.csv" -o "$tmp/dv.png" --layout "$tmp/dv.json" ||
    fail "delta --against voice"
check "delta --against voice at P_A 1: the same by the model ($(titles "$tmp/dv.json"))" sh -c \
    "jq -e 'any(.items[]; .kind == \"title\" and (.text | test(\"same by the model\")))' '$tmp/dv.json' > /dev/null"
"$RWYCAP" render contours --input "$tmp/s.csv" --ci-mask 0.05 -o "$tmp/ci.png" --layout "$tmp/ci.json" ||
    fail "contours --ci-mask"
check "--ci-mask: the key names the share and its value" sh -c \
    "jq -e 'any(.items[]; .kind == \"annotation\" and (.text | test(\"exceeds 5% of the colour scale \\\\(3 aircraft\")))' '$tmp/ci.json' > /dev/null"
"$RWYCAP" render contours --input "$tmp/s.csv" -o "$tmp/noci.png" || fail "contours"
check "--ci-mask: the hatching changes the picture" sh -c "! cmp -s '$tmp/ci.png' '$tmp/noci.png'"
"$RWYCAP" render capacity-delay --input "$tmp/s.csv" -o "$tmp/cd.png" --layout "$tmp/cd.json" || fail "capacity-delay"
check "capacity-delay: a key entry per mode and P_A, P_A 1 datalink the same as voice" sh -c \
    "jq -e '[.items[] | select(.kind == \"legend\") | .text] | length == 6 and any(test(\"Datalink, PA = 1 \\\\(the same as voice\\\\)\"))' '$tmp/cd.json' > /dev/null"
"$RWYCAP" theory --grid-si 2,56,2 --grid-dw 2,56,2 -o "$tmp/th.csv" &&
"$RWYCAP" render contours --input "$tmp/th.csv" -o "$tmp/th.png" --layout "$tmp/th.json" || fail "contours of theory"
check "contours of a theory table: one closed-form panel" sh -c \
    "jq -e '[.items[] | select(.kind == \"title\")] | length == 1 and (.[0].text | test(\"Closed form\"))' '$tmp/th.json' > /dev/null"
"$RWYCAP" render contours --metric immediate --input "$tmp/th.csv" -o "$tmp/th2.png" || fail "immediate of theory"
"$RWYCAP" run --reps 1 --horizon 7200 --format csv --trace "$tmp/tr2.csv" > "$tmp/run2.csv" &&
"$RWYCAP" render timeline --trace "$tmp/tr2.csv" -o "$tmp/tl.png" --layout "$tmp/tl.json" || fail "timeline of a 2 h trace"
want=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "throughput_mean") c = i }
                NR == 2 { printf "%.1f aircraft/h over 2 h", $c }' "$tmp/run2.csv")
check "timeline: the run's throughput over its horizon, read off the trace ($want)" sh -c \
    "jq -e --arg w '$want' 'any(.items[]; .kind == \"title\" and (.text | contains(\$w)))' '$tmp/tl.json' > /dev/null"
awk -F, -v OFS=, 'NR == 3 { $9 = "lost" } { print }' "$tmp/tr.csv" > "$tmp/badst.csv"
expect_bad "badst.csv:3: status 'lost' is not" timeline --trace "$tmp/badst.csv"
awk -F, -v OFS=, 'NR == 2 { $3 = "-50" } { print }' "$tmp/tr.csv" > "$tmp/negent.csv"
expect_bad "negent.csv:2: entry -50, merge .*: an entry at or after 0 and a merge not before it" timeline --trace "$tmp/negent.csv"
expect_bad "th.csv: a table of rwycap theory; the capacity-delay curve bins a sweep" capacity-delay --input "$tmp/th.csv"
expect_bad "\-\-horizon: 3600 s, but .*tr2.csv's statuses put" timeline --trace "$tmp/tr2.csv" --horizon 3600
expect_bad "theory, which only contours draws" curves --input "$tmp/th.csv"
expect_bad "\-\-metric holding: a table of rwycap theory has throughput and immediate" contours --input "$tmp/th.csv" --metric holding
head -5 "$tmp/th.csv" > "$tmp/th-cut.csv"
expect_bad "th-cut.csv: 3 points are not a grid" contours --input "$tmp/th-cut.csv"
expect_bad "surfaces.csv: a table of rwycap analyze; the capacity-delay curve bins a sweep" capacity-delay --input "$tmp/surfaces.csv"
expect_bad "as.csv: an atc sweep's axes are aircraft counts" capacity-delay --input "$tmp/as.csv"
expect_bad "as.csv: \-\-against voice needs both modes" delta --against voice --input "$tmp/as.csv"
expect_bad "\-\-ci-mask: '2' is out of range; allowed \[0, 1\]" contours --input "$tmp/s.csv" --ci-mask 2
expect_bad "\-\-against: 'radio' is not" delta --input "$tmp/s.csv" --against radio
expect_bad "no bin of 5 samples or more within 0.99" capacity-delay --input "$tmp/s.csv" --mix 0.99 --mix-width 0.001

rm -f "$tmp/nodir"
"$RWYCAP" render link -o "$tmp/nodir/x.png" 2> "$tmp/err"; st=$?
check "unwritable path: exit 2 ($st)" test "$st" -eq 2
check "unwritable path: says why" grep -q "nodir/x.png: No such file or directory" "$tmp/err"

# the layout report: JSON of the figure's size and its text boxes, in PNG
# pixels whatever the format, with the figure or not at all
"$RWYCAP" render contours --input "$tmp/s.csv" --width 700 -o "$tmp/lay.png" \
    --layout "$tmp/lay.json" || fail "render --layout"
check "--layout: the page's size" sh -c "jq -e '.width == 700 and .height > 700' '$tmp/lay.json' > /dev/null"
check "--layout: titles, labels, ticks, contour and colour-bar labels" sh -c \
    "jq -e '[.items[].kind] | (index(\"title\") and index(\"label\") and index(\"tick\") and index(\"contour-label\") and index(\"colorbar\")) != null' '$tmp/lay.json' > /dev/null"
check "--layout: every box inside the page, x0 < x1, y0 < y1" sh -c \
    "jq -e '.width as \$w | .height as \$h | all(.items[]; .box[0] >= -0.5 and .box[1] >= -0.5 and .box[2] <= \$w + 0.5 and .box[3] <= \$h + 0.5 and .box[0] < .box[2] and .box[1] < .box[3])' '$tmp/lay.json' > /dev/null"
check "--layout: a title's text without markup" sh -c "jq -e 'any(.items[]; .kind == \"title\" and (.text | test(\"PA = 1\")) and (.text | test(\"<\") | not))' '$tmp/lay.json' > /dev/null"
"$RWYCAP" render contours --input "$tmp/s.csv" --width 700 -o "$tmp/lay.pdf" \
    --layout "$tmp/lay2.json" || fail "render pdf --layout"
# (contour labels aside: a tenth of a pixel between the backends' text
# extents can move one to the next free place along its line)
check "--layout: the same boxes for PDF as for PNG (to 0.5 px)" sh -c "jq -n -e --slurpfile a '$tmp/lay.json' --slurpfile b '$tmp/lay2.json' '[\$a[0].items[] | select(.kind != \"contour-label\")] as \$p | [\$b[0].items[] | select(.kind != \"contour-label\")] as \$q | (\$p | length) == (\$q | length) and ([\$p, \$q] | transpose | all(.[0].text == .[1].text and ([.[0].box, .[1].box] | transpose | all((.[0] - .[1]) | fabs < 0.5))))' > /dev/null"
# panels the same by the model say so: voice is datalink at P_A = 1 alone
check "contours: the datalink panel at P_A = 1 says it is the voice one, no other does" sh -c \
    "test \"\$(jq -r '[.items[] | select(.kind == \"title\") | .text] | join(\" \") | [scan(\"[^ ]+ = [0-9.]+ \\\\(the same as voice\\\\)\")] | join(\";\")' '$tmp/lay.json')\" = 'PA = 1 (the same as voice)'"
# the paper's orientation: beta_SI across, unless --swap-axes
"$RWYCAP" render contours --input "$tmp/s.csv" --swap-axes -o "$tmp/sw.png" \
    --layout "$tmp/sw.json" || fail "render --swap-axes"
xlab() { jq -r '[.items[] | select(.kind == "label")] | max_by(.box[1]) | .text' "$1"; }
check "contours: beta_SI across by default ($(xlab "$tmp/lay.json"))" test "$(xlab "$tmp/lay.json")" = "βSI [aircraft/h]"
check "contours --swap-axes: beta_DW across ($(xlab "$tmp/sw.json"))" test "$(xlab "$tmp/sw.json")" = "βDW [aircraft/h]"
rm -f "$tmp/x.png"
"$RWYCAP" render link -o "$tmp/x.png" --layout "$tmp/nodir/l.json" 2> "$tmp/err"; st=$?
check "--layout unwritable: exit 2 ($st), no figure either" sh -c "test $st -eq 2 && ! test -e '$tmp/x.png' && grep -q -- '--layout .*nodir/l.json' '$tmp/err'"

finish
