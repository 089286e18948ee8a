#!/bin/sh
# The structure checks (tools/check_includes.sh, tools/check_kinds.sh) pass
# on the tree and fail on a copy of it with one fault put in: an include
# cycle between two modules, a shape kind named outside its own file.
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
. "$here/tools/summary.sh"
tmp=${TMPDIR:-/tmp}/test_structure.$$
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0

check() { # NAME EXPECT(0 = passes, 1 = fails) COMMAND...
    name=$1 want=$2
    shift 2
    if "$@" >"$tmp.out" 2>&1; then got=0; else got=1; fi
    if [ "$got" = "$want" ]; then
        echo "ok   $name"
        passed=$((passed + 1))
    else
        echo "FAIL $name"
        sed 's/^/       /' "$tmp.out"
        failed=$((failed + 1))
    fi
}

copy() { # a fresh copy of the sources in $tmp/tree
    rm -rf "$tmp/tree"
    mkdir -p "$tmp/tree"
    cp -R "$here/src" "$here/include" "$here/cli" "$tmp/tree/"
}

mkdir -p "$tmp"
check "the tree has no include cycle" 0 sh "$here/tools/check_includes.sh" "$here"
check "every shape kind is named only in its own file, the list and shape.h" 0 \
    sh "$here/tools/check_kinds.sh" "$here"

copy
printf '#include "trace_internal.h"\n' >>"$tmp/tree/src/accel_internal.h"
check "an accel -> trace -> scene -> accel include cycle is found" 1 sh "$here/tools/check_includes.sh" "$tmp/tree"

for k in $(sed -n 's/^#define RT_SHAPE_KINDS(X) //p' "$here/include/raytrace/shape_kinds.h" |
           tr ' ' '\n' | sed -n 's/^\([a-z_][a-z_0-9]*\))$/\1/p'); do
    copy
    printf 'static int %s_count;\n' "$k" >>"$tmp/tree/src/trace.c"
    check "a mention of '$k' in trace.c is found" 1 sh "$here/tools/check_kinds.sh" "$tmp/tree"
    copy
    printf '/* every %s is fine in a comment */\n' "$k" >>"$tmp/tree/cli/main.c"
    check "a '$k' in a comment is not a mention" 0 sh "$here/tools/check_kinds.sh" "$tmp/tree"
done

summary_print "$passed" "$failed"
[ "$failed" -eq 0 ]
