#!/bin/sh
# run.sh TEST... : runs each test program (through $RUN, an emulator prefix for
# cross builds; a TEST ending in .sh is a script, run with sh, which uses
# $BUILD and $RUN itself), adds up their "N passed, M failed" lines and prints the total
# last. Exits non-zero if any test failed, or a program crashed or printed no
# summary.
passed=0
failed=0
status=0
for t in "$@"; do
    case $t in
    *.sh) out=$(sh "$t" 2>&1) ;;
    *) out=$($RUN "$t" 2>&1) ;;
    esac
    rc=$?
    printf '%s\n' "$out"
    line=$(printf '%s\n' "$out" | grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -n 1)
    if [ -z "$line" ] || [ $rc -ne 0 ]; then
        echo "$t: exit status $rc${line:+ ($line)}"
        status=1
    fi
    if [ -n "$line" ]; then
        p=$(echo "$line" | cut -d' ' -f1)
        f=$(echo "$line" | cut -d' ' -f3)
        passed=$((passed + p))
        failed=$((failed + f))
    else
        failed=$((failed + 1))
    fi
done
if [ $failed -ne 0 ]; then status=1; fi
echo "$passed passed, $failed failed"
exit $status
