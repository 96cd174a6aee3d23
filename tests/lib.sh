# lib.sh: what the shell tests share (sourced, not run).  Sets RWYCAP to an
# absolute path, makes $tmp (removed on exit), and counts checks:
#   check DESCRIPTION COMMAND...   passes if COMMAND succeeds
#   ok / fail MESSAGE              count a pass or report a failure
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
finish() {
    echo "$checks checks passed, $fails failed"
    [ "$fails" -eq 0 ]
}
