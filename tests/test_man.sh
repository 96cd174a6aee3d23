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
    "$RWYCAP" $1 --help | awk 'length > 79 { print "LONG " $0 > "/dev/stderr" }
        /^                            [^ ]/ { sub(/^ +/, ""); cur = cur " " $0; next }
        { if (NR > 1) print cur; cur = $0 } END { print cur }'
}

# The part of the page that describes a command: its section, or for a
# group's member (atc sweep) the part of the group's section from
# ".B rwycap atc sweep" to the next member.
part_of() { # CMD
    case $1 in
        *\ *) grp=${1%% *}; sec=$(echo "$grp" | tr a-z A-Z)" OPTIONS"
              awk -v sec="^\\.SH $sec\$" -v me=".B rwycap $1" -v grp=".B rwycap $grp " '
                  /^\.SH/ { insec = ($0 ~ sec); on = 0 }
                  insec && index($0, grp) == 1 { on = ($0 == me) }
                  insec && on' "$tmp/man" ;;
        *) sec=$(echo "$1" | tr a-z A-Z)" OPTIONS"
           awk -v sec="^\\.SH $sec\$" '/^\.SH/ { on = ($0 ~ sec) } on' "$tmp/man" ;;
    esac
}

# The options named by .TP headings of a part.
tp_in() { awk 'prev == ".TP" || prev == ".TQ" { while (match($0, /--[a-z][a-z0-9-]*/)) {
                  print substr($0, RSTART, RLENGTH); $0 = substr($0, RSTART + RLENGTH) } }
               { prev = $0 }' | sort -u; }

# An option's entry in a part: its .TP heading up to the next heading.
entry_in() { # OPTION (the part on stdin)
    awk -v o="$1" '/^\.(TP|SS|SH|PP)/ { inside = 0 }
        (prev == ".TP" || prev == ".TQ") && (index($0, o " ") || substr($0, length($0) - length(o) + 1) == o) { inside = 1 }
        inside { sub(/^\.(B|BR|BI|I|IR|RB|RI|IB) /, ""); print } { prev = $0 }' |
        tr '\n' ' ' | sed 's/\\f[BIRP]//g; s/"//g; s/  */ /g'
}

# Whether an entry's text says "Default: X" (or "default: X").
says_default() { # ENTRY X
    case "$1" in
        *"efault: $2"[.,\;\ \)]*|*"efault: $2") return 0 ;;
    esac
    return 1
}

# Every command, a group's members included: "run", ..., "atc sweep".
"$RWYCAP" --help | awk '/^Commands:/ { on = 1; next } on && /^  [a-z]/ { print $1 } /^$/ { on = 0 }' > "$tmp/top"
[ -s "$tmp/top" ] || fail "no commands in rwycap --help"
: > "$tmp/commands"
for cmd in $(cat "$tmp/top"); do
    grep -q "^\.B $cmd\$" "$tmp/man" || fail "command $cmd has no entry under COMMANDS"
    subs=$("$RWYCAP" "$cmd" --help | awk '/^Commands:/ { on = 1; next } on && /^  [a-z]/ { print $1 } /^$/ { on = 0 }')
    if [ -n "$subs" ]; then
        for sub in $subs; do echo "$cmd $sub" >> "$tmp/commands"; done
    else
        echo "$cmd" >> "$tmp/commands"
    fi
done

# Each command's own options (its Options: block) against its part of the
# page: every one has an entry there, the entry says the default that help
# shows ("Default: X" or "default: X"), and every entry is a real option.
while IFS= read -r cmd; do
    name=$(echo "$cmd" | tr ' ' _)
    help_of "$cmd" > "$tmp/help.$name" 2> "$tmp/long.$name" || fail "$cmd --help"
    [ -s "$tmp/long.$name" ] && fail "$cmd --help: lines over 79 columns: $(head -1 "$tmp/long.$name")"
    part_of "$cmd" > "$tmp/part.$name"
    [ -s "$tmp/part.$name" ] || { fail "$cmd: no part of the page describes it"; continue; }
    case $cmd in *\ *) grep -q "^\.B rwycap $cmd\$" "$tmp/man" || fail "$cmd is not described" ;; esac
    awk '/^Options:/ { on = 1; next } /^$/ { on = 0 } on' "$tmp/help.$name" |
        grep -v -e '^  -h, --help' -e '^  --config ' > "$tmp/own.$name"
    grep -o -- '--[a-z][a-z0-9-]*' "$tmp/help.$name" | sort -u > "$tmp/all.$name"
    tp_in < "$tmp/part.$name" > "$tmp/man.$name"
    while IFS= read -r line; do
        opt=$(printf '%s\n' "$line" | cut -c1-28 | grep -o -- '--[a-z][a-z0-9-]*' | head -1)
        [ -n "$opt" ] || continue
        grep -qx -- "$opt" "$tmp/man.$name" || { fail "$cmd $opt is in --help but has no entry in its part of the page"; continue; }
        def=$(printf '%s\n' "$line" | sed -n 's/.*(default: \(.*\))$/\1/p')
        [ -n "$def" ] || continue
        entry=$(entry_in "$opt" < "$tmp/part.$name")
        says_default "$entry" "$def" && continue
        # an entry "as for atc train" may leave the default to that one's
        ref=$(printf '%s\n' "$entry" | sed -n 's/.*[Aa]s for \(atc [a-z]*\).*/\1/p')
        [ -n "$ref" ] && says_default "$(part_of "$ref" | entry_in "$opt")" "$def" && continue
        fail "$cmd $opt: help says default '$def', the page does not"
    done < "$tmp/own.$name"
    for o in $(comm -13 "$tmp/all.$name" "$tmp/man.$name"); do
        fail "the page describes $cmd $o, which '$cmd --help' does not list"
    done
done < "$tmp/commands"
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

[ "$fails" -eq 0 ] && echo "man page agrees with --help of: $(tr '\n' ',' < "$tmp/commands")"
[ "$fails" -eq 0 ]
