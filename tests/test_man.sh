#!/bin/sh
# test_man.sh: man/rwycap.1 agrees with the program's help: every command
# is described; every option of each command's own --help has an entry in
# that command's OPTIONS section and every entry there is a real option; for
# every model parameter the default and range agree.  With groff present,
# the page renders without warnings.  Help lines fit 79 columns.
set -u
RWYCAP=${RWYCAP:-./rwycap}
MANPAGE=${MANPAGE:-man/rwycap.1}
fails=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
fail() { fails=$((fails + 1)); echo "FAIL: $*" >&2; }

# the page with roff escapes for dashes undone
sed 's/\\-/-/g' "$MANPAGE" > "$tmp/man"

# help text with wrapped lines joined back (continuations start at column 29)
help_of() {
    "$RWYCAP" "$1" --help | awk 'length > 79 { print "LONG " $0 > "/dev/stderr" }
        /^                            [^ ]/ { sub(/^ +/, ""); cur = cur " " $0; next }
        { if (NR > 1) print cur; cur = $0 } END { print cur }'
}

# options named in .TP headings of one section
tp_options() { # SECTION-TITLE
    awk -v sec="$1" '/^\.SH/ { inside = ($0 ~ sec) } inside && prev == ".TP" {
         while (match($0, /--[a-z][a-z0-9-]*/)) {
             print substr($0, RSTART, RLENGTH); $0 = substr($0, RSTART + RLENGTH) } }
         { prev = $0 }' "$tmp/man" | sort -u
}

"$RWYCAP" --help | awk '/^Commands:/ { on = 1; next } on && /^  [a-z]/ { print $1 } /^$/ { on = 0 }' > "$tmp/commands"
[ -s "$tmp/commands" ] || fail "no commands in rwycap --help"
for cmd in $(cat "$tmp/commands"); do
    grep -q "^\.B $cmd\$" "$tmp/man" || fail "command $cmd has no entry under COMMANDS"
    help_of "$cmd" > "$tmp/help.$cmd" 2> "$tmp/long.$cmd" || fail "$cmd --help"
    [ -s "$tmp/long.$cmd" ] && fail "$cmd --help: lines over 79 columns: $(head -1 "$tmp/long.$cmd")"
    sec=$(echo "$cmd" | tr a-z A-Z)" OPTIONS"
    grep -q "^\.SH $sec\$" "$tmp/man" || { fail "no section $sec"; continue; }
    # a command with commands of its own (atc): theirs count as its
    subs=$(awk '/^Commands:/ { on = 1; next } on && /^  [a-z]/ { print $1 } /^$/ { on = 0 }' "$tmp/help.$cmd")
    for sub in $subs; do
        "$RWYCAP" "$cmd" "$sub" --help | awk 'length > 79 { print "LONG " $0 > "/dev/stderr" }
            /^                            [^ ]/ { sub(/^ +/, ""); cur = cur " " $0; next }
            { if (NR > 1) print cur; cur = $0 } END { print cur }' >> "$tmp/help.$cmd" 2>> "$tmp/long.$cmd"
        grep -q "^\.B rwycap $cmd $sub\$" "$tmp/man" || fail "$cmd $sub is not described in $sec"
    done
    [ -s "$tmp/long.$cmd" ] && fail "$cmd: help lines over 79 columns: $(head -1 "$tmp/long.$cmd")"
    # the command's own options (its Options: blocks), help and config aside
    awk '/^Options:/ { on = 1; next } /^$/ { on = 0 } on' "$tmp/help.$cmd" | cut -c1-28 |
        grep -o -- '--[a-z][a-z0-9-]*' | grep -v -e '^--help$' -e '^--config$' | sort -u > "$tmp/own.$cmd"
    grep -o -- '--[a-z][a-z0-9-]*' "$tmp/help.$cmd" | sort -u > "$tmp/all.$cmd"
    tp_options "^\.SH $sec" > "$tmp/man.$cmd"
    for o in $(comm -23 "$tmp/own.$cmd" "$tmp/man.$cmd"); do
        fail "$cmd $o is in --help but has no entry in $sec"
    done
    for o in $(comm -13 "$tmp/all.$cmd" "$tmp/man.$cmd"); do
        fail "$sec describes $o, which '$cmd --help' does not list"
    done
done

# every figure of render --help has an entry under Figures
"$RWYCAP" render --help | awk '/^Figures:/ { on = 1; next } on && /^  [a-z]/ { print $1 } /^$/ { on = 0 }' > "$tmp/figures"
[ "$(wc -l < "$tmp/figures")" -ge 7 ] || fail "fewer than 7 figures in render --help"
for fg in $(cat "$tmp/figures"); do
    awk -v f="$fg" '/^\.SS Figures/ { on = 1 } /^\.S[HS]/ && !/Figures/ { on = 0 }
        on && prev == ".TP" && $0 == ".B " f { found = 1 } { prev = $0 } END { exit !found }' "$tmp/man" ||
        fail "figure $fg has no entry under Figures"
done

# every key of tui --help has an entry under Keys
"$RWYCAP" tui --help | sed -n '/^Keys:/,/^$/p' | grep '^  ' | cut -c3-12 | sed 's/ *$//' > "$tmp/keys"
[ "$(wc -l < "$tmp/keys")" -ge 15 ] || fail "fewer than 15 keys in tui --help"
awk '/^\.SS Keys/ { on = 1; next } /^\.S[HS]/ { on = 0 } on && prev == ".TP" { print } { prev = $0 }' "$tmp/man" |
    sed 's/^\.BR* //; s/[" ]//g' > "$tmp/man.keys"
while IFS= read -r k; do
    grep -qxF -- "$(printf '%s' "$k" | tr -d ' ')" "$tmp/man.keys" ||
        fail "key '$k' has no entry under Keys"
done < "$tmp/keys"

# model parameters: help says "[DEFAULT UNIT; RANGE]", the page
# "Default: DEFAULT; allowed RANGE" in the option's entry
sed -n '/^Model parameters/,/^$/p' "$tmp/help.run" | grep -- '^  --' > "$tmp/params"
[ "$(wc -l < "$tmp/params")" -ge 16 ] || fail "fewer than 16 model parameters in run --help"
entry_of() { # OPTION
    awk -v o="$1" '/^\.(TP|SS|SH)/ { inside = 0 }
        prev == ".TP" && (index($0, o " ") || substr($0, length($0) - length(o) + 1) == o) { inside = 1 }
        inside { print } { prev = $0 }' "$tmp/man" | tr '\n' ' '
}
while IFS= read -r line; do
    opt=$(printf '%s\n' "$line" | sed 's/^  \(--[a-z0-9-]*\).*/\1/')
    def=$(printf '%s\n' "$line" | sed 's/^[^[]*\[\([^] ;]*\).*/\1/')
    range=$(printf '%s\n' "$line" | sed -n 's/.*; \(.*\)\]$/\1/p')
    entry=$(entry_of "$opt")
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
sed -n '/^Scenario/,/^$/p' "$tmp/help.run" | grep -- '^  --' > "$tmp/scen"
while IFS= read -r line; do
    opt=$(printf '%s\n' "$line" | sed 's/^  \(--[a-z0-9-]*\).*/\1/')
    def=$(printf '%s\n' "$line" | sed 's/.*\[\([^]]*\)\]$/\1/')
    entry=$(entry_of "$opt")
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

[ "$fails" -eq 0 ] && echo "man page agrees with --help of: $(tr '\n' ' ' < "$tmp/commands")"
[ "$fails" -eq 0 ]
