#!/bin/sh
# run.sh TEST... : runs each test program (through $RUN, an emulator prefix for
# cross builds; a TEST ending in .sh is a script, run with sh, which uses
# $BUILD, $RUN and $EXE, the programs' suffix, itself), adds up their
# "N passed, M failed" lines (tools/summary.sh) and prints the total last.
# Exits non-zero if any test failed, or a program crashed or printed no
# summary.
# shellcheck source=tools/summary.sh
. "$(dirname "$0")/../tools/summary.sh"
status=0
for t in "$@"; do
    case $t in
    *.sh) out=$(sh "$t" 2>&1) ;;
    *) out=$($RUN "$t" 2>&1) ;;
    esac
    rc=$?
    printf '%s\n' "$out"
    line=$(printf '%s\n' "$out" | summary_last)
    if [ -z "$line" ] || [ $rc -ne 0 ]; then
        echo "$t: exit status $rc${line:+ ($line)}"
        status=1
    fi
    summary_add "$line" || summary_failed=$((summary_failed + 1))
done
if [ "$summary_failed" -ne 0 ]; then status=1; fi
summary_print "$summary_passed" "$summary_failed"
exit $status
