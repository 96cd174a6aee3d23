#!/bin/sh
# test_tui.sh: `rwycap tui`, headless on a virtual terminal (--frames,
# --keys, --dump) and, where tmux is installed, in a real terminal driven
# by tmux: it draws the approach; a key press changes P_A on screen and in
# the model (the link strip shows outages after P_A is lowered); typed
# values, mode switch, pause, help, saving and rendering work; a resize
# redraws; q leaves the terminal as it was; bad options get exit 2.
. "$(dirname "$0")/lib.sh"
export LANG=C.UTF-8 LC_ALL=C.UTF-8

tui() { "$RWYCAP" tui --size 120x40 "$@"; }

tui --frames 100 --seed 3 --speed 60 --dump "$tmp/a.txt" || fail "headless run"
for w in runway merge downwind "link and messages" parameters metrics events "P_A 1"; do
    check "the view shows '$w'" grep -q "$w" "$tmp/a.txt"
done
check "parameters show Lambda and beta" grep -q "Λ_SI *60 /h *(β 29.0 /h)" "$tmp/a.txt"
check "throughput beside beta_max" grep -q "β_max 44.3 /h" "$tmp/a.txt"
check "five simulated minutes at 60x in 100 frames" grep -q " t 00:05:00 " "$tmp/a.txt"

# a key changes P_A on screen and in the model
tui --frames 120 --seed 3 --keys "{down}{down}-" --dump "$tmp/b.txt" || fail "keys"
check "P_A 0.95 in the title (read from the engine)" grep -q "P_A 0.95 ·" "$tmp/b.txt"
check "the change is logged" grep -q "P_A 1 -> 0.95 (from now on)" "$tmp/b.txt"
tui --frames 20 --seed 3 --dump "$tmp/c0.txt" || fail "P_A 1 run"
check "at P_A 1 the link is never down" sh -c "! grep '^ link ' '$tmp/c0.txt' | grep -q '▁'"
tui --frames 300 --seed 3 --keys "{down}{down}{enter}0.5{enter}" --dump "$tmp/c.txt" || fail "typed value"
check "a typed P_A 0.5 applies" grep -q "P_A 0.5 ·" "$tmp/c.txt"
check "and the model's link goes down" sh -c "grep '^ link ' '$tmp/c.txt' | grep -q '▁'"
tui --frames 20 --keys "{down}{down}{enter}7{enter}" --dump "$tmp/r.txt" || fail "refused value"
check "an out-of-range value is refused with the allowed range" grep -q "allowed (0, 1\]" "$tmp/r.txt"
# the knobs beyond the paper: occupancy and the heavy shares (the last four)
tui --frames 60 --seed 3 --keys "{up}{up}{up}{up}{enter}48{enter}" --dump "$tmp/rot.txt" || fail "rot"
check "a typed ROT mean applies and is logged" grep -q "ROT mean 0 -> 48 (from now on)" "$tmp/rot.txt"
check "and shows" grep -q "ROT mean  48 s" "$tmp/rot.txt"
tui --frames 60 --seed 3 --keys "{up}{up}++" --dump "$tmp/fl.txt" || fail "fleet step"
check "SI heavy steps by 0.05 from no fleet (the rest large)" grep -q "SI heavy 0.05 -> 0.1 (from now on)" "$tmp/fl.txt"
check "the closed form takes the pairs (beta_max no longer the one-class 44.3)" sh -c "grep -q 'β_max' '$tmp/fl.txt' && ! grep -q 'β_max 44.3 /h' '$tmp/fl.txt'"
tui --frames 60 --keys "{up}{enter}large=0.5,heavy=0.5{enter}" --dump "$tmp/fl2.txt" || fail "fleet typed"
check "a whole fleet typed into a share knob, logged as the fleet" grep -q "DW fleet none -> large=0.5;heavy=0.5 (from now on)" "$tmp/fl2.txt"
(cd "$tmp" && "$RWYCAP" tui --frames 80 --fleet small=0.6,large=0.4 --keys "{up}{up}{enter}1{enter}{enter}0.2{enter}w" --dump memo.txt) || fail "share memo"
check "a share turned to 1 and back keeps the other classes' proportions" grep -q '^fleet-si = heavy=0.2;small=0.48;large=0.32$' "$tmp/rwycap-scenario.ini"
rm -f "$tmp/rwycap-scenario.ini"
tui --frames 20 --keys "{up}{enter}1.5{enter}" --dump "$tmp/fl3.txt" || fail "share refused"
check "a share beyond 1 is refused" grep -q "DW heavy: '1.5' is out of range; allowed a share in \[0, 1\]" "$tmp/fl3.txt"
# the wind and its rule (above the occupancy knobs)
tui --frames 60 --seed 3 --keys "{up}{up}{up}{up}{up}{up}++" --dump "$tmp/hw.txt" || fail "headwind"
check "headwind steps by 5 kt, logged" grep -q "headwind 5 -> 10 (from now on)" "$tmp/hw.txt"
check "and T_sep stretches: beta_max below the still air's 44.3" sh -c "grep -q 'β_max' '$tmp/hw.txt' && ! grep -q 'β_max 44.3 /h' '$tmp/hw.txt'"
tui --frames 60 --seed 3 --keys "{up}{up}{up}{up}{up}+" --dump "$tmp/sep.txt" || fail "separation"
check "+ switches the separation rule to time" grep -q "separation distance -> time (from now on)" "$tmp/sep.txt"
tui --frames 20 --fleet heavy=1 --vapp small=170,large=170,b757=170 --keys "{up}{up}{up}{up}{up}{up}{enter}140{enter}" --dump "$tmp/hw2.txt" || fail "headwind refused"
check "a headwind leaving a class under 10 kt over the ground is refused, naming it" grep -q "headwind: 140 kt leaves heavy (140 kt, vref) 0 kt over the ground" "$tmp/hw2.txt"
tui --frames 60 --seed 3 --wake icao --keys "{up}{up}+" --dump "$tmp/icao.txt" || fail "icao heavy share"
check "under ICAO's table the heavy-share knob turns H, the rest M" grep -q "SI heavy 0 -> 0.05 (from now on)" "$tmp/icao.txt"
tui --frames 10 --size 80x24 --keys "{up}" --dump "$tmp/scroll.txt" || fail "80x24 scroll"
check "at 80x24 the knob block scrolls to the selected knob" grep -q "▸ DW heavy" "$tmp/scroll.txt"
check "and marks the knobs above it" grep -q "↑" "$tmp/scroll.txt"
# a queue longer than any screen: the racetrack counts all of it, head first
tui --frames 200 --speed 10000 --lambda-dw 1e6 --lambda-si 1e6 --no-estimate --size 120x40 --dump "$tmp/q.txt" || fail "long queue"
check "the racetrack's count is the metrics' holding now ($(grep -o 'holding [0-9]*' "$tmp/q.txt" | head -1))" sh -c \
    "a=\$(grep -o '│ holding [0-9]*' '$tmp/q.txt' | grep -o '[0-9]*\$'); b=\$(grep -o 'holding now *[0-9]*' '$tmp/q.txt' | grep -o '[0-9]*\$'); [ -n \"\$a\" ] && [ \"\$a\" = \"\$b\" ] && [ \"\$a\" -gt 200 ]"
check "and draws its head, D1, nearest the turn" grep -q "D4  D3  D2  D1" "$tmp/q.txt"
tui --frames 20 --keys "v" --dump "$tmp/v.txt" || fail "mode"
check "v switches to datalink" grep -q "rwycap live · datalink" "$tmp/v.txt"
tui --frames 100 --keys " " --dump "$tmp/p.txt" || fail "pause"
check "Space pauses at once" grep -q " t 00:00:0[0-9] .* paused" "$tmp/p.txt"
tui --frames 10 --keys "?" --dump "$tmp/h.txt" || fail "help"
check "? shows the keys" grep -q "rwycap live view: keys" "$tmp/h.txt"
"$RWYCAP" tui --help | sed -n '/^Keys:/,/^$/p' | grep '^  ' | cut -c14- > "$tmp/keys"
missing=0
while IFS= read -r k; do grep -qF "$k" "$tmp/h.txt" || missing=$((missing + 1)); done < "$tmp/keys"
check "the help screen lists every key of the table ($missing missing)" test "$missing" -eq 0 -a -s "$tmp/keys"
(cd "$tmp" && "$RWYCAP" tui --size 120x40 --frames 10 --keys "{down}{down}-w" --dump w.txt) || fail "save"
check "w writes a scenario file" test -s "$tmp/rwycap-scenario.ini"
check "that run --config reads, with the new P_A" sh -c "'$RWYCAP' run --config '$tmp/rwycap-scenario.ini' --reps 2 --format json | grep -q '\"pa\": 0.95'"
(cd "$tmp" && "$RWYCAP" tui --size 120x40 --frames 40 --keys "p" --dump pr.txt) || fail "render"
check "p renders the picture" sh -c "[ \"\$(od -An -tx1 -N4 '$tmp/rwycap-approach.png' | tr -d ' ')\" = 89504e47 ]"
tui --frames 5 --size 60x20 --dump "$tmp/s.txt" 2>/dev/null || "$RWYCAP" tui --frames 5 --size 60x20 --dump "$tmp/s.txt"
check "a small terminal gets a message" grep -q "terminal too small: 60x20, need 80x24" "$tmp/s.txt"
tui --frames 5 --engine event --dump "$tmp/e.txt" || fail "event engine"
check "--engine event runs too" grep -q "event engine" "$tmp/e.txt"

# 80x24, the smallest: every knob, the mode and the key line (ASCII)
LC_ALL=C "$RWYCAP" tui --size 80x24 --frames 40 --dump "$tmp/small.txt" || fail "80x24"
missing=""
for k in Lambda_SI Lambda_DW P_A mu_on eps "tau mean" "tau sd" "tau min" "tau max" "eta mean" \
         "eta shape" "mode      voice" "? help" "q quit"; do
    grep -qF "$k" "$tmp/small.txt" || missing="$missing '$k'"
done
check "80x24: every knob, the mode and the key line are on screen (missing:$missing)" test -z "$missing"
# the turn joins the downwind leg and the merge point, at every size: on
# the leg's row no gap up to the turn's corner, down its side, and on
# final no gap from the corner back to the merge marker
joins() { awk '
    /downwind >/ { dw = prev }
    { rows[NR] = $0; prev = NR }
    END {
        line = rows[dw]; c = index(line, "+")
        if (c == 0) exit 1
        lead = substr(line, 1, c); sub(/^ +/, "", lead)
        if (lead ~ / /) exit 2
        for (r = dw + 1; r <= NR; r++) {
            ch = substr(rows[r], c, 1)
            if (ch == "+") { fin = r; break }
            if (ch != "|" && ch !~ /[<@>]/) exit 3
        }
        if (!fin) exit 4
        # the merge marker, or an aircraft on it: the column of the
        # "merge" caption below, centred on it
        line = rows[fin]; m = index(rows[fin + 1], "merge") + 2
        if (m == 2 || m > c) exit 5
        seg = substr(line, m, c - m + 1)
        if (seg ~ / /) exit 6
    }' "$1"; }
for sz in 80x24 120x40 200x60; do
    LC_ALL=C "$RWYCAP" tui --size $sz --frames 200 --seed 3 --lambda-dw 30 --dump "$tmp/j$sz.txt" || fail "$sz"
    joins "$tmp/j$sz.txt"; st=$?
    check "at $sz the turn's ends touch the downwind leg and the merge marker (awk $st)" test $st -eq 0
done
# the log in time order, outages (known when they end) included
LC_ALL=C "$RWYCAP" tui --size 140x60 --frames 400 --seed 5 --pa 0.5 --dump "$tmp/log.txt" || fail "log run"
awk '/- events -/ { on = 1; next } on && substr($0, 82, 8) ~ /^[0-9][0-9]:[0-9][0-9]:[0-9][0-9]$/ { print substr($0, 82, 8) }' \
    "$tmp/log.txt" > "$tmp/times"
check "the event log is in time order ($(wc -l < "$tmp/times") lines, an outage among them)" sh -c \
    "sort -c '$tmp/times' && [ \$(wc -l < '$tmp/times') -ge 10 ] && grep -q 'link was down' '$tmp/log.txt'"
check "the log says merge times as hh:mm:ss" grep -q "merges at [0-9][0-9]:[0-9][0-9]:[0-9][0-9]" "$tmp/j120x40.txt"
# rates as beta: b, then a typed beta
LC_ALL=C "$RWYCAP" tui --size 120x40 --frames 30 --keys "b{enter}25{enter}" --dump "$tmp/beta.txt" || fail "beta"
check "b: the rate knobs take beta, a typed 25 /h applies" grep -q "beta_SI *25.0 /h *(Lambda 45)" "$tmp/beta.txt"
check "refusals name the knob on screen" sh -c "LC_ALL=C '$RWYCAP' tui --size 120x40 --frames 10 --keys 'b{enter}60{enter}' --dump '$tmp/bref.txt' && grep -q 'beta_SI: .60. is out of range; allowed (0, 56.25)' '$tmp/bref.txt'"
check "a refused P_A names P_A" grep -q "P_A: " "$tmp/r.txt"
check "w saves the event engine" grep -q "^engine *= *event" "$tmp/rwycap-scenario.ini"
# the estimate: what rwycap run gives for the same replications
LC_ALL=C "$RWYCAP" tui --size 120x40 --frames 100 --seed 7 --lambda-dw 30 --dump "$tmp/est.txt" || fail "estimate"
n=$(awk '/one-hour runs since/ { for (i = 1; i <= NF; i++) if ($(i + 1) == "one-hour") print $i }' "$tmp/est.txt" | head -1)
thr=$(awk '/throughput .*\+- .* \/h/ { for (i = 1; i <= NF; i++) if ($i == "+-") { print $(i - 1); exit } }' "$tmp/est.txt")
dec=$(echo "$thr" | awk -F. '{ print length($2) }')
run=$("$RWYCAP" run --seed 7 --lambda-dw 30 --reps "${n:-1}" --format csv | awk -F, -v d="${dec:-1}" '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == "throughput_mean") c = i }
    NR == 2 { printf "%.*f", d, $c }')
check "the estimate ($n replications: $thr /h) is rwycap run --reps $n ($run /h)" test -n "$n" -a "$thr" = "$run"

# bad options
bad() { pat=$1; shift
    "$RWYCAP" tui "$@" > /dev/null 2> "$tmp/err" < /dev/null; st=$?
    if [ "$st" -eq 2 ] && grep -q -- "$pat" "$tmp/err"; then ok; else fail "tui $*: exit $st, '$(cat "$tmp/err")'"; fi
}
bad "needs a terminal" --seed 3
bad "\-\-speed: '0' is out of range" --speed 0 --frames 1
bad "\-\-size: '5x5' is not COLSxROWS" --size 5x5 --frames 1
bad "\-\-keys: '{Up}' names no key" --keys "{Up}" --frames 1
bad "\-\-keys and \-\-dump go with \-\-frames" --keys q
bad "\-\-horizon: unknown option" --horizon 10 --frames 1
bad "\-\-pa: 2 is out of range" --pa 2 --frames 1

# a real terminal, by tmux
if command -v tmux >/dev/null 2>&1; then
    sock=$tmp/tmux.sock
    T() { tmux -S "$sock" "$@"; }
    T new-session -d -s rw -x 120 -y 40 "LANG=C.UTF-8 '$RWYCAP' tui --seed 3 --speed 60; echo TUI-EXITED \$?; sleep 60"
    wait_for() { i=0; while [ $i -lt 50 ]; do T capture-pane -p -t rw | grep -q "$1" && return 0; sleep 0.1; i=$((i + 1)); done; return 1; }
    check "tmux: it starts and draws the approach" wait_for "runway"
    check "tmux: in the alternate screen" test "$(T display -p -t rw '#{alternate_on}')" = 1
    T send-keys -t rw Down Down
    sleep 0.2
    T send-keys -t rw -
    check "tmux: a key press changes P_A on screen" wait_for "P_A 0.95 ·"
    T resize-window -t rw -x 90 -y 30
    check "tmux: a resize redraws at the new size" wait_for "terminal too small: 90x30\|rwycap live"
    check "tmux: 90 columns" test "$(T display -p -t rw '#{pane_width}')" = 90
    T resize-window -t rw -x 80 -y 24
    # (a message shows on the key line for 4 s after a change)
    wait_for "q quit"
    check "tmux: at 80x24 the last knob, the mode and the key line show" sh -c \
        "tmux -S '$sock' capture-pane -p -t rw > '$tmp/t80.txt'; grep -q 'η shape' '$tmp/t80.txt' && grep -q 'mode *voice' '$tmp/t80.txt' && grep -q 'q quit' '$tmp/t80.txt'"
    T resize-window -t rw -x 70 -y 20
    check "tmux: too small a window gets a message" wait_for "terminal too small: 70x20"
    T resize-window -t rw -x 120 -y 40
    check "tmux: and the view comes back" wait_for "parameters"
    # the estimate shows its half-widths soon, and restarts on a change
    check "tmux: the estimate shows ± within 5 s" wait_for "throughput .*±"
    clock() { T capture-pane -p -t rw | sed -n 's/.* t \([0-9][0-9]\):\([0-9][0-9]\):\([0-9][0-9]\) .*/\1 \2 \3/p' | head -1 | awk '{ print $1 * 3600 + $2 * 60 + $3 }'; }
    since() { T capture-pane -p -t rw | sed -n 's/.*one-hour runs since t \([0-9:]*\).*/\1/p' | head -1; }
    s0=$(since)
    T send-keys -t rw -
    i=0; while [ $i -lt 50 ] && [ "$(since)" = "$s0" ]; do sleep 0.1; i=$((i + 1)); done
    check "tmux: a P_A change restarts the estimate within 5 s (since $s0 -> $(since))" test "$(since)" != "$s0"
    # a pause stops the clock: 6 s paused add nothing
    c1=$(clock); T send-keys -t rw Space; sleep 6; T send-keys -t rw Space; sleep 0.5; c2=$(clock)
    check "tmux: 6 s of pause move the clock by at most the running time around it ($c1 -> $c2 s at 60x)" \
        test "$c2" -ge "$c1" -a "$((c2 - c1))" -le 90
    T send-keys -t rw q
    check "tmux: q quits with status 0" wait_for "TUI-EXITED 0"
    check "tmux: the terminal is left as it was" test "$(T display -p -t rw '#{alternate_on}')" = 0
    T kill-server 2>/dev/null
    # rwycap without a command, on a terminal, is the live view
    sock3=$tmp/tmux3.sock
    tmux -S "$sock3" new-session -d -s rw3 -x 100 -y 30 "LANG=C.UTF-8 '$RWYCAP'; sleep 60"
    i=0; until tmux -S "$sock3" capture-pane -p -t rw3 | grep -q "rwycap live" || [ $i -ge 50 ]; do sleep 0.1; i=$((i + 1)); done
    check "tmux: rwycap alone opens the live view" sh -c "tmux -S '$sock3' capture-pane -p -t rw3 | grep -q 'rwycap live'"
    tmux -S "$sock3" kill-server 2>/dev/null
    # a signal restores the terminal too (a server of its own)
    sock2=$tmp/tmux2.sock
    U() { tmux -S "$sock2" "$@"; }
    U new-session -d -s rw2 -x 100 -y 30 "LANG=C.UTF-8 '$RWYCAP' tui; echo TUI-EXITED \$?; sleep 60"
    i=0; until U capture-pane -p -t rw2 | grep -q runway || [ $i -ge 50 ]; do sleep 0.1; i=$((i + 1)); done
    shell=$(U display -p -t rw2 '#{pane_pid}')
    pid=$(pgrep -P "$shell" | head -1)
    [ -n "$pid" ] && kill -TERM "$pid"
    i=0; until U capture-pane -p -t rw2 | grep -q "TUI-EXITED" || [ $i -ge 50 ]; do sleep 0.1; i=$((i + 1)); done
    check "tmux: SIGTERM ends it with 143" sh -c "tmux -S '$sock2' capture-pane -p -t rw2 | grep -q 'TUI-EXITED 143'"
    check "tmux: and restores the terminal" test "$(U display -p -t rw2 '#{alternate_on}')" = 0
    U kill-server 2>/dev/null
else
    echo "tmux is not installed: the real-terminal checks are skipped (apt-get install tmux)"
fi

finish
