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
    T resize-window -t rw -x 70 -y 20
    check "tmux: too small a window gets a message" wait_for "terminal too small: 70x20"
    T resize-window -t rw -x 120 -y 40
    check "tmux: and the view comes back" wait_for "parameters"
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
