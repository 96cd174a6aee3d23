#!/bin/sh
# test_readme.sh: the README's examples, run as a reader would type them.
#
# An example block is a fenced block of README.md with lines "$ COMMAND".
# Every such line runs, in README order, in one scratch folder (holding a
# copy of examples/), so later examples read what earlier ones wrote; each
# must succeed.  The lines after a command up to the next command are its
# output as the README shows it: compared line by line with what the
# command printed (standard output and error together, trailing blanks
# ignored; a line ending in "..." matches as a prefix), except for a
# command a rule below changed, whose output is not compared (the README
# shows the full size's).
#
# Options (also taken from $README_TEST_FLAGS, which `make check` sets to
# --mpi in a build configured --with-mpi):
#   --mpi      run the mpirun examples (as root, Open MPI is told to allow it)
#   --figures  run `make figures` (about 10 minutes)
#   --install  run the README's first command in a fresh clone (as root,
#              with Debian's package mirror reachable)
# Without them those lines are reported as skipped.
#
# The rules: examples that take minutes run smaller.  One rule a line,
# "sed-substitution<TAB>why"; a rule applies to the first command it
# changes.
RULES='s/^rwycap sweep -o paper\.csv$/rwycap sweep --samples 2000 -o paper.csv/	the paper'"'"'s 20,000 samples take 15 s; its rows only feed the examples after it
s/^\(mpirun .* rwycap sweep .*\)-o paper\.csv$/\1--samples 2000 -o paper.csv/	as the sweep before it, so the two files can be compared
s/^rwycap atc sweep -m model\.csv -o atc\.csv$/rwycap atc sweep -m model.csv --si 4,12 --dw 4,12 --reps 1 -o atc.csv/	36 count pairs of 2 replications take 2.5 minutes on 2 cores'

. "$(dirname "$0")/lib.sh"
srcdir=$(cd "$(dirname "$0")/.." && pwd)
builddir=$(dirname "$RWYCAP")
readme=$srcdir/README.md

mpi=no figures=no install=no
for a in ${README_TEST_FLAGS:-} "$@"; do
    case $a in
        --mpi) mpi=yes ;;
        --figures) figures=yes ;;
        --install) install=yes ;;
        *) echo "test_readme.sh: unknown option $a" >&2; exit 2 ;;
    esac
done

rwycap() { "$RWYCAP" "$@"; }
work=$tmp/work
mkdir -p "$work"
cp -r "$srcdir/examples" "$srcdir/data" "$work/"

# The examples as records: "C<TAB>command" and "O<TAB>output line".
awk '/^```/ { if (inblock) { inblock = 0; next } inblock = 1; next }
     inblock && /^\$ / { sub(/^\$ /, ""); sub(/[ \t][ \t]+#.*$/, ""); print "C\t" $0; cmd = 1; next }
     inblock && cmd { print "O\t" $0 }
     !inblock { cmd = 0 }' "$readme" > "$tmp/examples"
check "the README has examples" test "$(grep -c '^C' "$tmp/examples")" -ge 20

# Applies the first rule that changes cmd: the new command in $new and the
# reason in $why, or $new = cmd.
rewrite() {
    new=$1 why=
    printf '%s\n' "$RULES" > "$tmp/rules"
    while IFS='	' read -r rule reason; do
        out=$(printf '%s\n' "$1" | sed "$rule")
        if [ "$out" != "$1" ]; then new=$out why=$reason; return; fi
    done < "$tmp/rules"
}

# Compares the expected lines in $tmp/want with $tmp/got.
compare() {
    awk 'NR == FNR { sub(/[ \t]+$/, ""); want[++nw] = $0; if ($0 != "") last = nw; next }
         { sub(/[ \t]+$/, ""); got[++ng] = $0 }
         END {
             for (i = 1; i <= last; i++) {
                 w = want[i]
                 if (w ~ /\.\.\.$/) { p = substr(w, 1, length(w) - 3); ok = substr(got[i], 1, length(p)) == p }
                 else ok = got[i] == w
                 if (!ok) { printf "line %d: README \"%s\", got \"%s\"\n", i, w, got[i]; exit 1 }
             }
         }' "$tmp/want" "$tmp/got"
}

# Runs one example and compares its output; $1 the command as written.
run_example() {
    cmd=$1
    rewrite "$cmd"
    case $new in
        mpirun\ *)
            [ "$mpi" = yes ] || { echo "skipped (no --mpi): $cmd"; return; }
            cp "$work/paper.csv" "$tmp/paper-before.csv" 2>/dev/null
            # as root Open MPI wants asking; on a small machine, leave to oversubscribe
            [ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
            export OMPI_MCA_rmaps_base_oversubscribe=1
            new=$(printf '%s\n' "$new" | sed 's/ rwycap / "$RWYCAP" /') ;;
        make\ figures*)
            [ "$figures" = yes ] || { echo "skipped (no --figures): $cmd"; return; }
            new="make -C '$builddir' figures" ;;
    esac
    [ -n "$why" ] && echo "rewritten ($why): $new"
    echo "+ $new"
    (cd "$work" && eval "$new") < /dev/null > "$tmp/got" 2>&1
    st=$?
    if [ "$st" -ne 0 ]; then
        fail "README example failed with $st: $cmd: $(head -3 "$tmp/got")"
        return
    fi
    ok
    if grep -q . "$tmp/want"; then
        if [ -n "$why" ]; then
            echo "output not compared (the README shows the full size's): $cmd"
        elif msg=$(compare); then
            ok
        else
            fail "README output of '$cmd': $msg"
        fi
    fi
    case $new in
        mpirun\ *)
            [ -f "$tmp/paper-before.csv" ] &&
                check "mpirun writes the file the single machine wrote" cmp -s "$tmp/paper-before.csv" "$work/paper.csv" ;;
    esac
}

# Walks the records: a command's output lines come before the next one.
pending=
: > "$tmp/want"
while IFS='	' read -r kind text; do
    if [ "$kind" = C ]; then
        [ -n "$pending" ] && run_example "$pending"
        pending=$text
        : > "$tmp/want"
    else
        printf '%s\n' "$text" >> "$tmp/want"
    fi
done < "$tmp/examples"
[ -n "$pending" ] && run_example "$pending"

# The two commands for a fresh machine: the first runs only with --install
# (it installs packages); the second is the test command that runs this.
main=$(awk '/<!-- main-command -->/ { f = 1; next } f && /^```/ { if (b) exit; b = 1; next } f && b { print }' "$readme")
testcmd=$(awk '/<!-- test-command -->/ { f = 1; next } f && /^```/ { if (b) exit; b = 1; next } f && b { print }' "$readme")
check "the README gives the main command" test -n "$main"
check "the README's test command is make check" sh -c "printf '%s' '$testcmd' | grep -q 'make .*check'"
if [ "$install" = yes ]; then
    git clone -q "$srcdir" "$tmp/fresh" && (cd "$tmp/fresh" && sh -c "$main") > "$tmp/install.log" 2>&1
    st=$?
    check "the README's first command in a fresh clone ($st; $tmp/install.log)" test "$st" -eq 0
else
    echo "skipped (no --install): the README's first command"
fi

finish
