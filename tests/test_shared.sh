#!/bin/sh
# test_shared.sh: the shared library as a user links it (POSIX sh, nm,
# readelf). Run by `make test` through tests/run.sh (BUILD, RUN, CC from the
# environment); skipped, with a line saying so, when the build has no
# shared library (SHARED=0). Ends with "N passed, M failed".
#
# - its soname is libraytrace.so.MAJOR, and the two links lead to it;
# - it exports exactly the functions the public headers declare RT_API (the
#   API), no internal name, no libc symbol: with a compiler that has symbol
#   visibility (gcc, clang); each public function declaration is RT_API;
# - examples/minimal.c linked against it renders the bytes of the one
#   linked against the static library, and the loader resolves it to the
#   build's libraytrace.so.MAJOR;
# - the static library is position-independent: all of it links into a
#   shared object.

cd "$(dirname "$0")/.." || exit 1
# shellcheck source=tests/checks.sh
. tests/checks.sh
BUILD=${BUILD:-build}
CC=${CC:-cc}
NM=${NM:-nm}
T=$BUILD/shared-test
major=$(sh tools/version.sh | sed 's/\..*//')
so=$BUILD/libraytrace.so.$(sh tools/version.sh)
rm -rf "$T" && mkdir -p "$T" || exit 1

if [ ! -f "$so" ]; then
    skip "shared library" "no $so (SHARED=0 build)"
    summary_print "$passed" "$failed"
    exit 0
fi

# soname and links
soname=$(readelf -d "$so" 2>/dev/null | sed -n 's/.*(SONAME).*\[\(.*\)\].*/\1/p')
if [ "$soname" = "libraytrace.so.$major" ]; then pass "soname is libraytrace.so.$major"
else fail "soname" "readelf -d says '$soname', not libraytrace.so.$major"; fi
for l in "$BUILD/libraytrace.so.$major" "$BUILD/libraytrace.so"; do
    if [ -L "$l" ] && [ "$(cd "$BUILD" && cat "$(basename "$l")" | cksum)" = "$(cksum < "$so")" ]; then
        pass "$(basename "$l") links to $(basename "$so")"
    else fail "link $l" "missing or not to $(basename "$so")"; fi
done

# the API: function declarations of the public headers, RT_API or not
# (comments and static inline functions aside)
api_decls() {
    sed -e 's:/\*.*\*/::g' include/raytrace/*.h |
        grep -E '^(RT_API )?[A-Za-z_][A-Za-z0-9_ ]*[ *]rt_[a-z0-9_]+\(' | grep -v -E '^(static|typedef) '
}
api_decls | grep -v '^RT_API ' > "$T/unmarked"
if [ -s "$T/unmarked" ]; then fail "every public function is RT_API" "$(tr '\n' ' ' < "$T/unmarked")"
else pass "every public function declaration is RT_API ($(api_decls | wc -l | tr -d ' '))"; fi
api_decls | sed 's/^[^(]*[ *]\(rt_[a-z0-9_]*\)(.*/\1/' | LC_ALL=C sort -u > "$T/api"
"$NM" -D --defined-only "$so" | awk 'NF >= 3 { print $3 }' | sed 's/@.*//' | LC_ALL=C sort -u > "$T/exported"
if "$CC" -v 2>&1 | grep -q -E '^gcc version|clang version'; then
    if cmp -s "$T/api" "$T/exported"; then
        pass "nm -D: the $(wc -l < "$T/exported" | tr -d ' ') exported symbols are exactly the API"
    else
        fail "nm -D: exports = API" "$(LC_ALL=C comm -3 "$T/api" "$T/exported" | tr -d '\t' | tr '\n' ' ')(left: API not exported; right: exported, not API)"
    fi
else
    if [ -z "$(LC_ALL=C comm -23 "$T/api" "$T/exported")" ]; then
        pass "nm -D: the API is exported ($CC has no symbol visibility: internal names are too)"
    else fail "nm -D: the API is exported" "$(LC_ALL=C comm -23 "$T/api" "$T/exported" | tr '\n' ' ')"; fi
fi

# a program linked against it
if "$CC" $CFLAGS_ALL -o "$T/minimal" examples/minimal.c -L"$BUILD" -lraytrace \
    $LDFLAGS_ALL >"$T/cc.log" 2>&1; then
    if ! readelf -d "$T/minimal" | grep -q "NEEDED.*\[libraytrace.so.$major\]"; then
        fail "minimal needs libraytrace.so.$major" "readelf -d: $(readelf -d "$T/minimal" | grep NEEDED | tr '\n' ' ')"
    elif LD_LIBRARY_PATH=$BUILD $RUN "$T/minimal" "$T/shared.ppm" >/dev/null 2>&1 &&
        $RUN "$BUILD/examples/minimal" "$T/static.ppm" >/dev/null 2>&1 && cmp -s "$T/shared.ppm" "$T/static.ppm"; then
        pass "minimal.c linked against libraytrace.so.$major renders the static build's bytes"
    else fail "minimal.c against the shared library" "did not run or rendered other bytes"; fi
else fail "minimal.c links against the shared library" "$(head -3 "$T/cc.log")"; fi

# the static library is PIC
if "$CC" -shared -o "$T/whole.so" -Wl,--whole-archive "$BUILD/libraytrace.a" -Wl,--no-whole-archive \
    $LDFLAGS_ALL -lm >"$T/pic.log" 2>&1; then
    pass "libraytrace.a is position-independent: all of it links into a shared object"
else fail "libraytrace.a is PIC" "$(head -3 "$T/pic.log")"; fi

summary_print "$passed" "$failed"
