# checks.sh: what every test script sources (POSIX sh, from the repository
# root): tools/summary.sh, and the lines of its checks, counted in $passed
# and $failed for its closing `summary_print "$passed" "$failed"`.
#   pass NAME          "ok   NAME"
#   fail NAME [WHY]    "FAIL NAME: WHY"
#   skip NAME [WHY]    "skip NAME: WHY" (counted in neither)
# shellcheck source=tools/summary.sh
. tools/summary.sh
passed=0
failed=0
pass() { passed=$((passed + 1)); echo "ok   $1"; }
fail() { failed=$((failed + 1)); echo "FAIL $1${2:+: $2}"; }
skip() { echo "skip $1${2:+: $2}"; }
