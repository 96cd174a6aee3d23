#!/bin/sh
# test_man.sh: man/rwycap.1 agrees with `rwycap run --help`: the same
# options, and for every model parameter the same default and range.
# With groff present, the page also renders without warnings.
set -u
RWYCAP=${RWYCAP:-./rwycap}
MANPAGE=${MANPAGE:-man/rwycap.1}
fails=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
fail() { fails=$((fails + 1)); echo "FAIL: $*" >&2; }

# the help with wrapped lines joined back (continuations start at column 29)
"$RWYCAP" run --help | awk '/^                            [^ ]/ { sub(/^ +/, ""); cur = cur " " $0; next }
    { if (NR > 1) print cur; cur = $0 } END { print cur }' > "$tmp/help" || fail "run --help"
"$RWYCAP" run --help | awk 'length > 79 { print "help line over 79 columns: " $0; bad = 1 } END { exit bad }' >&2 || fail "help lines too long"
# the page with roff escapes for dashes undone
sed 's/\\-/-/g' "$MANPAGE" > "$tmp/man"

# options the help lists, and options the page describes in a .TP heading
grep -o -- '--[a-z][a-z0-9-]*' "$tmp/help" | sort -u > "$tmp/help.opts"
awk 'prev == ".TP" { while (match($0, /--[a-z][a-z0-9-]*/)) {
         print substr($0, RSTART, RLENGTH); $0 = substr($0, RSTART + RLENGTH) } }
     { prev = $0 }' "$tmp/man" | sort -u > "$tmp/man.opts"
for o in $(comm -23 "$tmp/help.opts" "$tmp/man.opts"); do
    fail "option $o is in --help but has no entry in the man page"
done
for o in $(comm -13 "$tmp/help.opts" "$tmp/man.opts"); do
    fail "the man page describes $o, which --help does not list"
done
[ -s "$tmp/help.opts" ] || fail "no options read from --help"

# model parameters: help says "[DEFAULT UNIT; RANGE]", the page
# "Default: DEFAULT; allowed RANGE" in the option's entry
sed -n '/^Model parameters/,/^$/p' "$tmp/help" | grep -- '^  --' > "$tmp/params"
[ "$(wc -l < "$tmp/params")" -ge 16 ] || fail "fewer than 16 model parameters in --help"
while IFS= read -r line; do
    opt=$(printf '%s\n' "$line" | sed 's/^  \(--[a-z0-9-]*\).*/\1/')
    def=$(printf '%s\n' "$line" | sed 's/^[^[]*\[\([^] ;]*\).*/\1/')
    range=$(printf '%s\n' "$line" | sed -n 's/.*; \(.*\)\]$/\1/p')
    entry=$(awk -v o="$opt" '
        /^\.(TP|SS|SH)/ { inside = 0 }
        prev == ".TP" && index($0, o " ") { inside = 1 }
        inside { print } { prev = $0 }' "$tmp/man" | tr '\n' ' ')
    case "$entry" in
        *"Default: $def;"*|*"Default: $def."*) ;;
        *) fail "$opt: help says default $def, the man page does not" ;;
    esac
    case "$range" in
        voice\|datalink) ;;
        *) case "$entry" in
               *"allowed $range"*) ;;
               *) fail "$opt: help says range $range, the man page does not" ;;
           esac ;;
    esac
done < "$tmp/params"

# scenario keys: help "[DEFAULT]", page "Default: DEFAULT"
sed -n '/^Scenario/,/^$/p' "$tmp/help" | grep -- '^  --' > "$tmp/scen"
while IFS= read -r line; do
    opt=$(printf '%s\n' "$line" | sed 's/^  \(--[a-z0-9-]*\).*/\1/')
    def=$(printf '%s\n' "$line" | sed 's/.*\[\([^]]*\)\]$/\1/')
    entry=$(awk -v o="$opt" '
        /^\.(TP|SS|SH)/ { inside = 0 }
        prev == ".TP" && index($0, o) { inside = 1 }
        inside { print } { prev = $0 }' "$tmp/man" | tr '\n' ' ')
    case "$def" in "(from lambda)") def="none (from lambda)" ;; esac
    case "$entry" in
        *"Default: $def."*) ;;
        *) fail "$opt: help says default '$def', the man page does not" ;;
    esac
done < "$tmp/scen"

if command -v groff >/dev/null 2>&1; then
    groff -man -ww -z "$MANPAGE" 2> "$tmp/groff"
    [ -s "$tmp/groff" ] && fail "groff warns: $(head -3 "$tmp/groff")"
else
    echo "groff not installed: rendering not checked"
fi

[ "$fails" -eq 0 ] && echo "man page agrees with --help"
[ "$fails" -eq 0 ]
