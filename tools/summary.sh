# summary.sh: the line "N passed, M failed" that ends the output of every test
# program and test script, for the shell scripts to source (POSIX sh; the C
# programs print it with check_summary in tests/check.h). The last such line
# of an output is its result; a runner adds up the results of what it runs.
#
#   summary_print PASSED FAILED   prints the line
#   summary_last [FILE]           the last line of FILE (or stdin) that is one,
#                                 or nothing
#   summary_add LINE              adds LINE's counts to $summary_passed and
#                                 $summary_failed; status 1 (nothing added) if
#                                 LINE is not a summary line
#   summary_total FILE...         prints the sum of each FILE's last line; a
#                                 FILE without one counts as one failure

summary_passed=0
summary_failed=0

summary_print() {
    echo "$1 passed, $2 failed"
}

summary_last() { # (a Windows program's lines end in CR LF: the CR goes)
    if [ $# -gt 0 ]; then tr -d '\r' <"$1"; else tr -d '\r'; fi |
        grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -n 1
}

summary_add() {
    summary_p=${1%% passed, *}
    summary_f=${1##*passed, }
    summary_f=${summary_f% failed}
    case $summary_p in '' | *[!0-9]*) return 1 ;; esac
    case $summary_f in '' | *[!0-9]*) return 1 ;; esac
    [ "$1" = "$summary_p passed, $summary_f failed" ] || return 1
    summary_passed=$((summary_passed + summary_p))
    summary_failed=$((summary_failed + summary_f))
}

summary_total() {
    for summary_file in "$@"; do
        summary_add "$(summary_last "$summary_file")" || summary_failed=$((summary_failed + 1))
    done
    summary_print "$summary_passed" "$summary_failed"
}
