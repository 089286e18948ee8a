#!/bin/sh
# run.sh TARGET... : runs the libFuzzer programs $BUILD/fuzz_TARGET (built by
# `make fuzz`, which calls this with BUILD=<build>/fuzz).
#
# For each target, first a regression check: the program runs every file of
# its seed corpus, tests/fuzz/corpus/TARGET, once (libFuzzer given files
# instead of a directory runs them and exits). Then it fuzzes for
# FUZZ_SECONDS (default 60) on a copy of that corpus in
# $BUILD/work/TARGET/corpus, so the repository's corpus is never written to,
# with tests/fuzz/TARGET.dict if there is one. FUZZ_JOBS fuzzers (default 2)
# run at a time.
#
# Any finding fails: a crash or sanitizer report, a leak, an input slower
# than 1 s (-timeout=1), more than 2 GiB of memory (-rss_limit_mb=2048),
# a non-zero exit or a crash-*, leak-*, timeout-* or oom-* file. A finding's
# input is left in $BUILD/work/TARGET/ and the end of the log is printed.
# Prints one line per check with libFuzzer's final numbers and ends with
# "N passed, M failed".
cd "$(dirname "$0")/../.." || exit 1
# shellcheck source=tools/summary.sh
. tools/summary.sh
BUILD=${BUILD:-build/fuzz}
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
FUZZ_JOBS=${FUZZ_JOBS:-2}
LIMITS="-timeout=1 -rss_limit_mb=2048"

passed=0
failed=0
pass() { passed=$((passed + 1)); echo "ok   $1"; }
fail() { failed=$((failed + 1)); echo "FAIL $1${2:+: $2}"; }

# findings DIR: the names of libFuzzer's artifact files in DIR
findings() {
    for f in "$1"/crash-* "$1"/leak-* "$1"/timeout-* "$1"/oom-*; do
        [ -e "$f" ] && printf '%s ' "${f##*/}"
    done
}

# report T WHAT RC: pass or fail one run whose log is $work/WHAT.log
report() {
    t=$1
    what=$2
    rc=$3
    work=$BUILD/work/$t
    found=$(findings "$work")
    if [ "$rc" -eq 0 ] && [ -z "$found" ] && ! grep -q 'ERROR: \(libFuzzer\|AddressSanitizer\|LeakSanitizer\)\|runtime error:' "$work/$what.log"; then
        return 0
    fi
    echo "--- $work/$what.log (last 40 lines)"
    tail -n 40 "$work/$what.log"
    fail "fuzz_$t $what" "exit $rc${found:+, found $found(in $work)}"
    return 1
}

# Regression: every corpus file once.
for t in "$@"; do
    work=$BUILD/work/$t
    rm -rf "$work" && mkdir -p "$work/corpus" || exit 1
    n=0
    for f in tests/fuzz/corpus/"$t"/*; do n=$((n + 1)); done
    # shellcheck disable=SC2086 # LIMITS is several options
    "$BUILD/fuzz_$t" $LIMITS -artifact_prefix="$work/" tests/fuzz/corpus/"$t"/* >"$work/regression.log" 2>&1
    if report "$t" regression $?; then
        pass "fuzz_$t runs its $n corpus files without a finding"
    fi
done

# fuzz T: one timed run, in the background of a batch
fuzz() {
    t=$1
    work=$BUILD/work/$t
    dict=
    [ -f "tests/fuzz/$t.dict" ] && dict=-dict=tests/fuzz/$t.dict
    cp tests/fuzz/corpus/"$t"/* "$work/corpus/" || return 1
    # shellcheck disable=SC2086 # LIMITS is several options, dict may be empty
    "$BUILD/fuzz_$t" $LIMITS -max_total_time="$FUZZ_SECONDS" -print_final_stats=1 \
        -artifact_prefix="$work/" $dict "$work/corpus" >"$work/fuzz.log" 2>&1
    echo $? >"$work/fuzz.rc"
}

# summary T: libFuzzer's final numbers from the log
summary() {
    log=$BUILD/work/$1/fuzz.log
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    last=$(grep -E '^#[0-9]+' "$log" | tail -n 1)
    cov=$(echo "$last" | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
    ft=$(echo "$last" | sed -n 's/.* ft: \([0-9]*\).*/\1/p')
    corp=$(echo "$last" | sed -n 's/.* corp: \([0-9]*\).*/\1/p')
    echo "${execs:-?} execs, cov ${cov:-?}, ft ${ft:-?}, corpus ${corp:-?}"
}

while [ $# -gt 0 ]; do
    batch=
    i=0
    while [ $# -gt 0 ] && [ $i -lt "$FUZZ_JOBS" ]; do
        fuzz "$1" &
        batch="$batch $1"
        shift
        i=$((i + 1))
    done
    wait
    for t in $batch; do
        rc=$(cat "$BUILD/work/$t/fuzz.rc" 2>/dev/null || echo 1)
        if report "$t" fuzz "$rc"; then
            pass "fuzz_$t for $FUZZ_SECONDS s without a finding: $(summary "$t")"
        else
            echo "     ($(summary "$t"))"
        fi
    done
done

summary_print "$passed" "$failed"
[ "$failed" -eq 0 ]
