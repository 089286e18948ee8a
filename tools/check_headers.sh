#!/bin/sh
# check_headers.sh CC CXX BUILD: every public header compiles alone as C99
# with CC and as C++11 with CXX (-Wall -Wextra -Wpedantic -Werror), and
# examples/minimal.cpp, built as C++ against BUILD/libraytrace.a, runs and
# renders the same bytes as examples/minimal.c (which needs the headers'
# extern "C": without it the C++ program does not link). Run by
# `make check-headers`; ends with "N passed, M failed".
cd "$(dirname "$0")/.." || exit 1
# shellcheck source=tests/checks.sh
. tests/checks.sh
CC=${1:-cc} CXX=${2:-c++} BUILD=${3:-build}
T=$BUILD/headers-test
rm -rf "$T" && mkdir -p "$T" || exit 1
WARN="-Wall -Wextra -Wpedantic -Werror"
# after the header, a declaration of its own: a header of macros alone
# (api.h) is then no empty translation unit, which -Wpedantic refuses
tail='typedef int rt_header_check_;'
for h in include/raytrace.h include/raytrace/*.h; do
    n=${h#include/}
    # shellcheck disable=SC2086
    if printf '#include "%s"\n%s\n' "$n" "$tail" | $CC -std=c99 $WARN -Iinclude -x c -fsyntax-only - 2>"$T/err"; then
        pass "$n compiles alone as C99 ($CC)"
    else
        fail "$n compiles alone as C99 ($CC)" "$(cat "$T/err")"
    fi
    # shellcheck disable=SC2086
    if printf '#include "%s"\n%s\n' "$n" "$tail" | $CXX -std=c++11 $WARN -Iinclude -x c++ -fsyntax-only - 2>"$T/err"; then
        pass "$n compiles alone as C++11 ($CXX)"
    else
        fail "$n compiles alone as C++11 ($CXX)" "$(cat "$T/err")"
    fi
done
# shellcheck disable=SC2086
if $CXX -std=c++11 $WARN -Iinclude -o "$T/minimal_cpp" examples/minimal.cpp "$BUILD/libraytrace.a" -lm 2>"$T/err" &&
    "$T/minimal_cpp" "$T/cpp.ppm" 2>>"$T/err" && "$BUILD/examples/minimal" "$T/c.ppm" 2>>"$T/err" &&
    cmp -s "$T/cpp.ppm" "$T/c.ppm"; then
    pass "examples/minimal.cpp links the library as C++11 and renders minimal.c's bytes"
else
    fail "examples/minimal.cpp links the library as C++11 and renders minimal.c's bytes" "$(cat "$T/err")"
fi
summary_print "$passed" "$failed"
[ "$failed" -eq 0 ]
