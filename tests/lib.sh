# lib.sh: what the shell tests share (sourced, not run).  Sets RWYCAP to an
# absolute path, makes $tmp (removed on exit), and counts checks:
#   check DESCRIPTION COMMAND...   passes if COMMAND succeeds
#   ok / fail MESSAGE              count a pass or report a failure
#   bad_input OUT PATTERN CMD...   CMD exits 2 with one line on stderr that
#                                  matches PATTERN, leaving neither OUT
#                                  nor a temporary of it
#   finish                         prints the counts; the script's status
set -u
RWYCAP=${RWYCAP:-./rwycap}
case $RWYCAP in /*) ;; *) RWYCAP=$(pwd)/$RWYCAP ;; esac
fails=0
checks=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
fail() { fails=$((fails + 1)); echo "FAIL: $*" >&2; }
ok() { checks=$((checks + 1)); }
check() { what=$1; shift; if "$@"; then ok; else fail "$what"; fi; }
bad_input() {
    out=$1 pat=$2
    shift 2
    tmpname="$(dirname "$out")/.$(basename "$out")."
    rm -f "$out" "$tmpname"*
    "$@" 2> "$tmp/bad_input.err" > /dev/null
    st=$?
    why=$(cat "$tmp/bad_input.err")
    if [ "$st" -ne 2 ]; then fail "$* : exit $st, want 2 ($why)"; return; fi
    if [ "$(wc -l < "$tmp/bad_input.err")" -ne 1 ]; then fail "$* : not one line on stderr: $why"; return; fi
    if ! grep -q -- "$pat" "$tmp/bad_input.err"; then fail "$* : '$why' lacks '$pat'"; return; fi
    if [ -e "$out" ] || ls "$tmpname"* >/dev/null 2>&1; then fail "$* : output left behind"; return; fi
    ok
}
finish() {
    echo "$checks checks passed, $fails failed"
    [ "$fails" -eq 0 ]
}
