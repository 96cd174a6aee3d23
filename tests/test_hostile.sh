#!/bin/sh
# test_hostile.sh: the inputs an attacker (or an unlucky user) gives, from
# the outside, each a regression test of a defect once found: exit 2 and one
# line of valid UTF-8 for bad input, bounded time and memory for any single
# value, no crash, no partial, leftover or destroyed file.  Numbered as the
# findings of issue 11.
. "$(dirname "$0")/lib.sh"

# one line on stderr, exit 2, valid UTF-8, within 20 s
refused() { # PATTERN CMD...
    pat=$1; shift
    timeout 20 "$@" > /dev/null 2> "$tmp/err"; st=$?
    why=$(cat "$tmp/err")
    if [ "$st" -ne 2 ]; then fail "$* : exit $st, want 2 ($why)"; return; fi
    if [ "$(wc -l < "$tmp/err")" -ne 1 ]; then fail "$* : not one line: $why"; return; fi
    if ! iconv -f UTF-8 -t UTF-8 "$tmp/err" > /dev/null 2>&1; then fail "$* : not UTF-8"; return; fi
    if ! grep -q -- "$pat" "$tmp/err"; then fail "$* : '$why' lacks '$pat'"; return; fi
    ok
}
R=$RWYCAP
"$R" sweep --samples 20 --quiet -o "$tmp/s.csv" || fail "sweep"
mkdir -p "$tmp/t"
"$R" analyze --outdir "$tmp/t" "$tmp/s.csv" || fail "analyze"

# 1. absurd rates in a sweep CSV: refused where read, not an overflow
awk -F, 'BEGIN { OFS = "," } /^[0-9]/ && !done { $5 = "1e20"; done = 1 } { print }' "$tmp/s.csv" > "$tmp/b20.csv"
refused "b20.csv:[0-9]*: column 'beta_si': '1e20' is not a valid value" "$R" analyze "$tmp/b20.csv"
refused "column 'beta_si'" "$R" render contours --input "$tmp/b20.csv" -o "$tmp/x.png"
# 2. an absurd bin in a table
awk -F, 'BEGIN { OFS = "," } /^(voice|datalink)/ && !done { $4 = "1e20"; done = 1 } { print }' "$tmp/t/surfaces.csv" > "$tmp/t20.csv"
refused "column 'beta_si_hi': 1e20 is out of range" "$R" render contours --input "$tmp/t20.csv" -o "$tmp/x.png"
# 3. outputs that cannot be: a folder, a full disk, a folder where a table goes
mkdir -p "$tmp/dir" "$tmp/od/surfaces.csv"
refused "\-o $tmp/dir: is a directory" "$R" analyze "$tmp/s.csv" -o "$tmp/dir"
"$R" analyze "$tmp/s.csv" -o /dev/full 2> "$tmp/err"; st=$?
check "analyze -o /dev/full: exit 1 ($st) naming it" sh -c "test $st -eq 1 && grep -q '/dev/full: No space left' '$tmp/err'"
refused "\-\-outdir $tmp/od/surfaces.csv: is a directory" "$R" analyze --outdir "$tmp/od" "$tmp/s.csv"
check "--outdir refused: no table of it in place" test ! -e "$tmp/od/curves.csv"

# 4. --resume refuses what is not this sweep, and leaves it
printf 'important' > "$tmp/p.txt"
refused "p.txt:1: written with other settings, or not a sweep" "$R" sweep --samples 2 --quiet -o "$tmp/p.txt" --resume
check "--resume leaves a foreign file as it was" test "$(cat "$tmp/p.txt")" = important
head -n 30 "$tmp/s.csv" | awk -F, 'BEGIN { OFS = "," } NR == 30 { $9 = "abc" } { print }' > "$tmp/r1.csv"
cp "$tmp/r1.csv" "$tmp/r1.orig"
refused "r1.csv:30: not row" "$R" sweep --samples 20 --quiet -o "$tmp/r1.csv" --resume
check "a corrupt last row is not dropped, the file not touched" cmp -s "$tmp/r1.csv" "$tmp/r1.orig"
{ head -n 20 "$tmp/s.csv"; printf '10,0,nan,\001\002,x\n'; sed -n 22,30p "$tmp/s.csv"; } > "$tmp/r2.csv"
refused "r2.csv:21: not row" "$R" sweep --samples 20 --quiet -o "$tmp/r2.csv" --resume
{ head -n 20 "$tmp/s.csv"; printf '1,0,\0\0\n'; } > "$tmp/r3.csv"
refused "r3.csv:21: a NUL byte" "$R" sweep --samples 20 --quiet -o "$tmp/r3.csv" --resume
head -c 2000 "$tmp/s.csv" > "$tmp/r4.csv"
"$R" sweep --samples 20 --quiet -o "$tmp/r4.csv" --resume || fail "resume of a torn file"
check "a torn last line is dropped and the sweep completed" cmp -s "$tmp/r4.csv" "$tmp/s.csv"

# 5. one value that would run forever or fill memory: refused at once
refused "\-\-tsep: tbase + 2 tsep" "$R" run --tsep 1e308
refused "\-\-tbase: a replication of 3600 s" "$R" run --tbase 1e15
refused "\-\-horizon: a replication of 1e+308 s" "$R" run --horizon 1e308
refused "\-\-dt: 1e-16 s means more than" "$R" run --dt 1e-16
refused "\-\-tsep: tbase + 2 tsep" "$R" tui --frames 1 --tsep 1e308
refused "\-\-grid-si: '1,56,1e-12' has more than 1000 values" "$R" theory --grid-si 1,56,1e-12
awk -F, 'BEGIN { OFS = "," } /^[0-9]/ && !done { $6 = "1e6"; done = 1 } { print }' "$tmp/s.csv" > "$tmp/bdw.csv"
refused "column 'beta_dw'" "$R" analyze "$tmp/bdw.csv"
awk -F, 'BEGIN { OFS = "," } /^(voice|datalink)/ && !done { $6 = "1e7"; done = 1 } { print }' "$tmp/t/surfaces.csv" > "$tmp/tdw.csv"
refused "column 'beta_dw_hi': 1e7 is out of range" "$R" render contours --input "$tmp/tdw.csv" -o "$tmp/x.png"
awk -F, 'BEGIN { OFS = "," } /^(voice|datalink)/ && !done { $6 = "90000"; done = 1 } { print }' "$tmp/t/surfaces.csv" > "$tmp/tdw2.csv"
refused "\\-\\-input .*tdw2.csv: cells .* a figure takes at most 2000 a side" "$R" render contours --input "$tmp/tdw2.csv" -o "$tmp/x.png"
refused "\-\-bin: 1e-06 gives more than" "$R" analyze --bin 1e-6 "$tmp/s.csv"
refused "\-\-reps: '1000000000' is not an integer in \[1, 1000000\]" "$R" run --reps 1000000000
refused "\-\-reps: 1000000 replications" "$R" run --reps 1000000 --lambda-si 3000 --lambda-dw 3000
refused "\-\-mu-on: 1e+06 /s at P_A 0.5" "$R" run --mu-on 1e6 --pa 0.5
printf 'tbase = 1e308\n' > "$tmp/big.ini"
refused "big.ini:1: tbase: a replication" "$R" run --config "$tmp/big.ini"
refused "rwycap sweep: .* rows to simulate; at most" "$R" sweep --samples 100000000 -o "$tmp/x.csv"
# and what a refusal costs: well under 100 MB (GNU time, outside the
# sanitizer build whose shadow memory would dwarf it)
if [ -x /usr/bin/time ] && ! grep -q __asan_init "$R" 2>/dev/null; then
    most=0
    for args in "run --tsep 1e308" "run --horizon 1e308" "run --dt 1e-16" "analyze --bin 1e-6 $tmp/s.csv" \
                "analyze $tmp/bdw.csv" "render contours --input $tmp/tdw.csv -o $tmp/x.png" \
                "theory --grid-si 1,56,1e-12" "run --reps 1000000000" "run --config /dev/zero"; do
        # capped, so that a binary without the bounds cannot take the machine
        (ulimit -v 4000000; timeout 20 /usr/bin/time -f %M "$R" $args > /dev/null 2> "$tmp/mem") || true
        kb=$(tail -1 "$tmp/mem" | grep -x '[0-9][0-9]*')
        [ -n "$kb" ] || { fail "$args: no peak measured (killed or out of memory)"; kb=0; }
        [ "$kb" -gt "$most" ] && most=$kb
    done
    echo "peak memory of a refused input: $most kB"
    check "a refused input peaks under 100 MB ($most kB)" test "$most" -lt 102400
else
    echo "GNU time missing or a sanitizer build: peak memory not measured"
fi

# 6. outputs whole or not at all
refused "\-o $tmp/dir: is a directory" "$R" run --reps 2 --trace "$tmp/tr.csv" -o "$tmp/dir"
check "no trace left beside a refused report" test ! -e "$tmp/tr.csv"
refused "\-\-output $tmp/t.csv: also given to \-\-trace\|\-\-trace $tmp/t.csv: also given" "$R" run --reps 2 --trace "$tmp/t.csv" --output "$tmp/t.csv"
check "one path, two outputs: neither written" test ! -e "$tmp/t.csv"
"$R" atc demo --flights 6 --seed 3 -o "$tmp/demo.csv" || fail "atc demo"
"$R" atc train --tracks "$tmp/demo.csv" --epochs 1 --expansions 20000 -q -o "$tmp/m.csv" || fail "atc train"
for c in theory "atc demo --flights 2" "atc eval -m $tmp/m.csv --tracks $tmp/demo.csv" \
         "atc train --tracks $tmp/demo.csv --epochs 1"; do
    refused "\-o $tmp/dir: is a directory" "$R" $c -o "$tmp/dir"
done
sweep1="atc sweep -m $tmp/m.csv --si 2 --dw 2 --pa 1 --reps 1 --flown $tmp/f.csv --per-flight $tmp/pf.csv"
refused "\-o $tmp/dir: is a directory" "$R" $sweep1 -o "$tmp/dir"
check "atc sweep refused: neither side file" sh -c "test ! -e '$tmp/f.csv' && test ! -e '$tmp/pf.csv'"
"$R" $sweep1 -o /dev/full 2> "$tmp/err"; st=$?
check "atc sweep -o /dev/full: exit 1 ($st), neither side file" \
    sh -c "test $st -eq 1 && test ! -e '$tmp/f.csv' && test ! -e '$tmp/pf.csv'"

# 7. option values read whole
refused "'.*' is longer than 511 characters" "$R" sweep --pa "0.5$(printf '%0520d' 0)junk" -o "$tmp/x.csv"
refused "\-\-pa: '1,,0.5' has an empty value" "$R" sweep --pa 1,,0.5 -o "$tmp/x.csv"
refused "\-\-size: '120x40junk' is not COLSxROWS" "$R" tui --frames 1 --size 120x40junk
refused "\-\-keys: '{bogus}' names no key" "$R" tui --frames 1 --keys "{bogus}"
refused "\-\-grid-si: '1,56,1e-20' has more than" "$R" sweep --design grid --grid-si 1,56,1e-20 -o "$tmp/x.csv"

# 8. scenario files of long lines, comments after values, NUL bytes
{ printf '# %0300d\n' 0; printf 'pa = 0.7 # a comment\n'; } > "$tmp/long.ini"
"$R" run --reps 2 --config "$tmp/long.ini" --format csv -o "$tmp/long.csv" || fail "a long comment line"
check "a 300-character comment and a comment after a value" sh -c "tail -1 '$tmp/long.csv' | cut -d, -f6 | grep -qx 0.7"
{ printf '# %0300d\n' 0; printf 'pa = 7\n'; } > "$tmp/long2.ini"
refused "long2.ini:2: pa: 7 is out of range" "$R" run --config "$tmp/long2.ini"
printf 'pa = 0.5\0junk\n' > "$tmp/nul.ini"
refused "nul.ini:1: a NUL byte" "$R" run --config "$tmp/nul.ini"

# 9. valid input, no NaN
"$R" run --reps 2 --lambda-si 1e20 --format json -o "$tmp/sat.json" || fail "run at Lambda_SI 1e20"
check "beta_max at saturation is a number, the bound 56.25 /h" sh -c "grep -q '\"beta_max\": 56.25' '$tmp/sat.json' && grep -q '\"throughput_bound\": 56.25' '$tmp/sat.json'"
"$R" sweep --ideal --samples 20 --quiet -o "$tmp/i.csv"
refused "\-\-validation: no cell holds 5 samples" "$R" analyze --validation "$tmp/i.csv"

# 10. messages: one line, UTF-8, naming the option
refused "\-\-ideal: takes no value" "$R" run --ideal=yes
refused "\-\-quiet: takes no value" "$R" sweep --quiet=1 -o "$tmp/x.csv"
check "a tiny rate is a number" "$R" run --reps 1 --lambda-dw 1e-308 -o "$tmp/tiny.txt"
refused "'both' is not a mode; allowed voice and datalink, one or both" "$R" sweep --modes both,voice -o "$tmp/x.csv"
"$R" theory -o /dev/full 2> "$tmp/err"
check "theory -o /dev/full names the file" grep -q "\-o /dev/full: No space left" "$tmp/err"

# 11. documented values do not fail while running
refused "rwycap analyze: [0-9.e+]* cells .* a wider \\-\\-bin" "$R" analyze --bin 1e-3 "$tmp/s.csv"
check "--smooth 1e-300" "$R" render contours --smooth 1e-300 --input "$tmp/s.csv" -o "$tmp/sm.png"

# 12. a refused sweep CSV leaks nothing (the sanitizer build's LeakSanitizer
# would make the status other than 2)
refused "column 'beta_si'" "$R" render contours --input "$tmp/b20.csv" -o "$tmp/x.png"

# 13. meaningless input
refused "\-\-dt: 100 s is not well below tsep 64 s" "$R" run --dt 100
refused "\-\-grid-si: goes with \-\-design grid" "$R" sweep --grid-si 2,10,2 -o "$tmp/x.csv"
# ids up to 127 characters are kept whole (40: a flight id with its date);
# a longer one is refused, not cut (two could become one)
long_id=$(printf 'A%.0s' $(seq 1 126))
printf 'id,time,lat,lon,alt\n%s1,0,47.5,-122.3,900\n%s22,0,47.6,-122.3,900\n' "$long_id" "$long_id" > "$tmp/longid.csv"
refused "longid.csv:3: an aircraft id longer than 127 characters" "$R" atc train --tracks "$tmp/longid.csv" --strict -o "$tmp/m.csv"
"$RWYCAP" atc demo --flights 4 -o "$tmp/d4.csv" 2> /dev/null
awk -F, -v OFS=, 'NR > 2 { $1 = $1 "-2017-08-02T13:30:00Z-with-a-forty-character-tail" } { print }' "$tmp/d4.csv" > "$tmp/d4long.csv"
"$RWYCAP" atc train --tracks "$tmp/d4long.csv" --epochs 1 --expansions 5000 -q -o "$tmp/m4.csv"
"$RWYCAP" atc eval -m "$tmp/m4.csv" --tracks "$tmp/d4long.csv" --expansions 5000 --per-flight "$tmp/d4f.csv" -o /dev/null
check "long ids kept whole in eval's flights" grep -q '^DW-0001-2017-08-02T13:30:00Z-with-a-forty-character-tail,DW,' "$tmp/d4f.csv"

# beyond the thirteen: numbers are plain decimals, as every file writes them
refused "\-\-pa: '0x1p-1' is not a finite decimal number" "$R" run --pa 0x1p-1
refused "\-\-pa: ' 0.5' is not a finite decimal number" "$R" run --pa " 0.5"
printf 'lambda_si = 0x10\n' > "$tmp/hex.ini"
refused "hex.ini:1: lambda_si: '0x10' is not a finite decimal number" "$R" run --config "$tmp/hex.ini"

# endless input, and what is no text: refused at the first line, not read
# into memory (it was: 4.4 GB in 20 s)
refused "/dev/zero:1: a NUL byte; not a text file" "$R" analyze /dev/zero -o "$tmp/x.csv"
refused "\-\-input /dev/zero:1: a NUL byte" "$R" render atc-groups --input /dev/zero -o "$tmp/x.png"
head -c 1100000 /dev/zero | tr '\0' '1' > "$tmp/longline.csv"
refused "longline.csv:1: a line longer than 1048576 bytes" "$R" analyze "$tmp/longline.csv"
refused "longline.csv:1: a line longer than 1048576 bytes" "$R" atc train --tracks "$tmp/longline.csv" -o "$tmp/m.csv"
cp "$tmp/longline.csv" "$tmp/r4.csv"
refused "r4.csv:1: a line longer" "$R" sweep --samples 20 --quiet -o "$tmp/r4.csv" --resume
check "a refused resume file is untouched" cmp -s "$tmp/longline.csv" "$tmp/r4.csv"
# integers read from files: in range before they are cast
"$R" run --reps 1 --trace "$tmp/tr.csv" -o "$tmp/run.txt" || fail "run --trace"
awk -F, 'BEGIN { OFS = "," } NR == 2 { $8 = "3e82" } { print }' "$tmp/tr.csv" > "$tmp/tr82.csv"
refused "tr82.csv:2: attempts '3e82' is not a whole number from 0 to 1e9" "$R" render schematic --trace "$tmp/tr82.csv" -o "$tmp/x.png"

# what a second attack found
# raw bytes of a file or an argument are escaped: one line of UTF-8
refused "\-\-pa: '0.5\\\\x0afoo' is not" "$R" run --pa "$(printf '0.5\nfoo')"
refused "'\\\\xff' is not a command" "$R" "$(printf '\377')"
awk -F, 'BEGIN { OFS = "," } /^[0-9]/ && !done { $7 = "\033[31mX\377"; done = 1 } { print }' "$tmp/s.csv" > "$tmp/esc.csv"
refused "column 'mode': '\\\\x1b\[31mX\\\\xff' is not" "$R" analyze "$tmp/esc.csv"
# a track file of swapped columns, or a column twice: one line, not a list of skips
grep -v '^#' "$tmp/demo.csv" | sed '1s/.*/id,time,lon,lat,alt/' > "$tmp/swap.csv"
refused "swap.csv: none of its [0-9]* rows is usable; the first: .*swap.csv:2: no valid latitude" "$R" atc train --tracks "$tmp/swap.csv" -o "$tmp/m2.csv"
sed '/^id,/s/$/,alt/' "$tmp/demo.csv" > "$tmp/dup.csv"
refused "dup.csv:2: column 'alt' appears twice" "$R" atc train --tracks "$tmp/dup.csv" -o "$tmp/m2.csv"
# a byte-order mark is skipped; a refused value says what is allowed
{ printf '\357\273\277'; cat "$tmp/s.csv"; } > "$tmp/bom.csv"
check "a sweep CSV after a byte-order mark reads as without" sh -c "'$R' analyze '$tmp/bom.csv' > '$tmp/a1.txt' && '$R' analyze '$tmp/s.csv' > '$tmp/a2.txt' && cmp -s '$tmp/a1.txt' '$tmp/a2.txt'"
sed 's/,voice,1,/,voice,7,/' "$tmp/s.csv" > "$tmp/pa7.csv"
refused "column 'pa': '7' is not a valid value; allowed a number in (0, 1\]" "$R" analyze "$tmp/pa7.csv"
# in-range values that ran for ever or filled memory
refused "\-\-latency: 1e+06 s; at most 600 s" "$R" $sweep1 --latency 1e6 -o "$tmp/x.csv"
refused "\-\-mu-on: 1e+06 /s at P_A 0.5 makes" "$R" atc sweep -m "$tmp/m.csv" --si 2 --dw 2 --pa 0.5 --reps 1 --link markov --mu-on 1e6 -o "$tmp/x.csv"
refused "\-\-mu-on: 1e+06 /s at P_A 0.8 makes .* link periods" "$R" render link --mu-on 1e6 -o "$tmp/x.png"
refused "\-\-width/\-\-height: 20000x20000 pixels; a PNG has at most" "$R" render schematic --width 20000 --height 20000 -o "$tmp/x.png"
refused "\-\-horizon: 3e+07 s with mu-on 1 /s at P_A 0.8" "$R" sweep --samples 20 --horizon 3e7 -o "$tmp/x.csv"
# --resume needs a regular file (a FIFO would wait for ever)
refused "\-\-resume /dev/null: not a regular file" "$R" sweep --samples 20 --quiet -o /dev/null --resume
mkfifo "$tmp/fifo"
refused "fifo: not a regular file" "$R" sweep --samples 20 --quiet -o "$tmp/fifo" --resume
rm -f "$tmp/fifo"
# scenario and airport values
printf '= 0.5\n' > "$tmp/nokey.ini"
refused "nokey.ini:1: a value with no key before its '='" "$R" run --config "$tmp/nokey.ini"
refused "\-\-airport: '0,0,1e308' is not LAT,LON,ELEV" "$R" atc demo --flights 2 --airport 0,0,1e308 -o "$tmp/x.csv"
# write errors name the file and the reason
for c in "atc demo --flights 2" "render link --format png"; do
    "$R" $c -o /dev/full 2> "$tmp/err"; st=$?
    check "$c -o /dev/full: exit 1 ($st), '-o /dev/full: No space left on device'" sh -c "test $st -eq 1 && grep -q -- '-o /dev/full: No space left on device' '$tmp/err'"
done
# per-flight times of real tracks keep their seconds
awk -F, 'BEGIN { OFS = "," } /^[^#i]/ { $2 = sprintf("%.1f", $2 + 1501680000) } { print }' "$tmp/demo.csv" > "$tmp/unix.csv"
"$R" atc eval -m "$tmp/m.csv" --tracks "$tmp/unix.csv" --per-flight "$tmp/pf2.csv" -o /dev/null 2> /dev/null
check "atc eval --per-flight: Unix entry times whole ($(sed -n 2p "$tmp/pf2.csv" | cut -d, -f5))" sh -c "sed -n 2p '$tmp/pf2.csv' | cut -d, -f5 | grep -Eq '^1[0-9]{9}'"

check "no temporary left anywhere" sh -c "! find '$tmp' -name '.*.??????' | grep -q ."
finish
