#!/bin/sh
# Checks that a shape kind is one file: the name of each kind of
# RT_SHAPE_KINDS may appear in the library's and the CLI's code (comments
# aside) only in the kind's own file src/shape_<name>.c, in the list
# include/raytrace/shape_kinds.h and in the public declarations of
# include/raytrace/shape.h. Docs, tests, examples and tools (clients of the
# API) may name kinds freely.
#   tools/check_kinds.sh [ROOT]    (ROOT defaults to the repository)
# POSIX sh and awk. The last line is "N passed, M failed" (one check per kind).
set -u
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
. "$(dirname "$0")/summary.sh"
list=$root/include/raytrace/shape_kinds.h
kinds=$(sed -n 's/^#define RT_SHAPE_KINDS(X) //p' "$list" | tr ' ' '\n' | sed -n 's/^\([a-z_][a-z_0-9]*\))$/\1/p')
[ -n "$kinds" ] || { echo "check_kinds: no kinds found in $list"; exit 1; }

# every mention, as "kind file:line: code", the code without its comments
# (string and character literals kept: a name in a string is a mention)
set -- "$root"/src/*.c "$root"/src/*.h "$root"/include/raytrace.h "$root"/include/raytrace/*.h \
    "$root"/cli/*.c "$root"/cli/*.h
mentions=$(awk -v kinds="$kinds" -v root="$root/" '
    BEGIN { nk = split(kinds, kind, /[ \n]+/) }
    FNR == 1 { state = ""; file = substr(FILENAME, length(root) + 1) }
    {
        line = $0; out = ""
        for (i = 1; i <= length(line); i++) {
            c = substr(line, i, 1); d = substr(line, i, 2)
            if (state == "comment") {
                if (d == "*/") { state = ""; i++ }
            } else if (state == "string" || state == "char") {
                out = out c
                if (c == "\\") { out = out substr(line, i + 1, 1); i++ }
                else if ((state == "string" && c == "\"") || (state == "char" && c == "'\''")) state = ""
            } else if (d == "/*") { state = "comment"; i++ }
            else if (d == "//") break
            else { out = out c; if (c == "\"") state = "string"; else if (c == "'\''") state = "char" }
        }
        if (state != "comment") state = ""
        low = tolower(out)
        for (k = 1; k <= nk; k++) {
            if (kind[k] == "" || index(low, kind[k]) == 0) continue
            if (file == "src/shape_" kind[k] ".c" || file == "include/raytrace/shape_kinds.h" ||
                file == "include/raytrace/shape.h") continue
            printf "%s %s:%d: %s\n", kind[k], file, FNR, out
        }
    }' "$@")

passed=0 failed=0
for k in $kinds; do
    bad=$(printf '%s\n' "$mentions" | sed -n "s/^$k //p")
    if [ -z "$bad" ]; then
        echo "ok   kind '$k' is named only in its own file, the list and shape.h"
        passed=$((passed + 1))
    else
        echo "FAIL kind '$k' is named outside its own file:"
        printf '%s\n' "$bad" | sed 's/^/       /'
        failed=$((failed + 1))
    fi
done
summary_print "$passed" "$failed"
[ "$failed" -eq 0 ]
