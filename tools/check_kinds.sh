#!/bin/sh
# Checks that a shape kind is one file: the name of each kind of
# RT_SHAPE_KINDS may appear in the library's and the CLI's code (comments
# aside) only in the kind's own file src/shape_<name>.c, in the list
# include/raytrace/shape_kinds.h and in the public declarations of
# include/raytrace/shape.h. Docs, tests, examples and tools (clients of the
# API) may name kinds freely.
#   tools/check_kinds.sh [ROOT]    (ROOT defaults to the repository)
# The last line is "N passed, M failed" (one check per kind).
set -u
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
. "$(dirname "$0")/summary.sh"
cc=${CHECK_CC:-cc} # strips comments: cc -fpreprocessed (gcc or clang)
list=$root/include/raytrace/shape_kinds.h
kinds=$(sed -n 's/^#define RT_SHAPE_KINDS(X) //p' "$list" | tr ' ' '\n' | sed -n 's/^[A-Z_]*,\{0,1\}$//;s/^\([a-z_][a-z_0-9]*\))$/\1/p')
[ -n "$kinds" ] || { echo "check_kinds: no kinds found in $list"; exit 1; }
passed=0 failed=0
for k in $kinds; do
    bad=
    for f in "$root"/src/*.c "$root"/src/*.h "$root"/include/raytrace.h "$root"/include/raytrace/*.h \
             "$root"/cli/*.c "$root"/cli/*.h; do
        case $f in
        "$root/src/shape_$k.c" | "$list" | "$root/include/raytrace/shape.h") continue ;;
        esac
        # the code without its comments, line numbers kept
        code=$("$cc" -fpreprocessed -dD -E "$f" 2>/dev/null) ||
            { echo "check_kinds: $cc -fpreprocessed cannot read $f (set CHECK_CC to gcc or clang)"; exit 1; }
        hits=$(printf '%s\n' "$code" | awk -v f="${f#"$root"/}" -v k="$k" '
            /^# [0-9]+ / { line = $2 - 1; next }
            { line++; if (tolower($0) ~ k) printf "%s:%d: %s\n", f, line, $0 }')
        [ -n "$hits" ] && bad="$bad$hits
"
    done
    if [ -z "$bad" ]; then
        echo "ok   kind '$k' is named only in its own file, the list and shape.h"
        passed=$((passed + 1))
    else
        echo "FAIL kind '$k' is named outside its own file:"
        printf '%s' "$bad" | sed 's/^/       /'
        failed=$((failed + 1))
    fi
done
summary_print "$passed" "$failed"
[ "$failed" -eq 0 ]
