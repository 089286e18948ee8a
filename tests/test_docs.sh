#!/bin/sh
# test_docs.sh: what README.md copies from elsewhere is still a copy. Run by
# `make test` through tests/run.sh (BUILD, the build directory; RUN, an
# emulator prefix for cross builds). Checks that
#   - the block under "## raytrace-cli" is `raytrace-cli --help`, exactly;
#   - the block under "## Scene files" is the statement list of the comment
#     that opens src/scene_file.c, exactly (without the comment's " * " and
#     the list's own indentation);
#   - the version of include/raytrace/version.h, `raytrace-cli --version`, the Version
#     of $BUILD/raytrace.pc (what make install writes) and every version
#     number the README gives are one and the same.
# Prints one line per check and ends with "N passed, M failed".

cd "$(dirname "$0")/.." || exit 1
# shellcheck source=tests/checks.sh
. tests/checks.sh
BUILD=${BUILD:-build}
CLI=$BUILD/raytrace-cli$EXE
T=$BUILD/docs-test
rm -rf "$T" && mkdir -p "$T" || exit 1

# readme_block HEADING: the first fenced block of README.md after the line
# HEADING, without its fences
readme_block() {
    awk -v h="$1" '
        $0 == h { found = 1; next }
        found && /^```/ { if (inside) exit; inside = 1; next }
        inside' README.md
}

# same WHAT A B: passes if files A and B are equal, else fails with a diff
same() {
    if [ ! -s "$2" ] || [ ! -s "$3" ]; then
        fail "$1" "$([ -s "$2" ] || echo "$2 is empty ")$([ -s "$3" ] || echo "$3 is empty")"
    elif diff -u "$2" "$3" >"$T/diff"; then
        pass "$1"
    else
        cat "$T/diff"
        fail "$1" "$2 and $3 differ (above)"
    fi
}

# --- raytrace-cli --help ----------------------------------------------------------

readme_block '## raytrace-cli' >"$T/readme-help.txt"
if $RUN "$CLI" --help >"$T/help.txt" 2>"$T/help.err"; then
    same "the README's usage block is raytrace-cli --help" "$T/readme-help.txt" "$T/help.txt"
else
    fail "the README's usage block is raytrace-cli --help" "raytrace-cli --help failed: $(cat "$T/help.err")"
fi

# --- the scene-file statements ----------------------------------------------------

# The opening comment of src/scene_file.c, without " * ": its first run of
# lines indented deeper than the bullets after the line "Statements", with
# that run's common indentation removed.
awk '
    done { exit }
    /\*\// { done = 1 }
    { sub(/^\/\* ?/, ""); sub(/^ \*( |$)/, ""); sub(/ *\*\/.*$/, "") }
    $0 == "Statements" { stmts = 1; next }
    stmts && /^      / { run[++n] = $0; next }
    n > 0 { exit }
    END {
        min = -1
        for (i = 1; i <= n; i++) {
            match(run[i], /^ */)
            if (min < 0 || RLENGTH < min) min = RLENGTH
        }
        for (i = 1; i <= n; i++) print substr(run[i], min + 1)
    }' src/scene_file.c >"$T/grammar-source.txt"
readme_block '## Scene files' >"$T/grammar-readme.txt"
same "the README's scene-file statements are those of src/scene_file.c's comment" \
    "$T/grammar-readme.txt" "$T/grammar-source.txt"

# --- the version --------------------------------------------------------------------

version=$(sh tools/version.sh)
if [ -n "$version" ]; then
    pass "include/raytrace/version.h gives the version ($version)"
else
    fail "include/raytrace/version.h gives the version" "no #define RT_VERSION_MAJOR, _MINOR, _PATCH N"
fi

cli_version=$($RUN "$CLI" --version 2>&1 | sed -n 's/^raytrace-cli \([^ ]*\).*/\1/p')
if [ -n "$version" ] && [ "$cli_version" = "$version" ]; then
    pass "raytrace-cli --version prints $version"
else
    fail "raytrace-cli --version prints the version ($version)" "it prints '$cli_version'"
fi

pc_version=$(sed -n 's/^Version: *//p' "$BUILD/raytrace.pc" 2>/dev/null)
if [ -n "$version" ] && [ "$pc_version" = "$version" ]; then
    pass "raytrace.pc gives Version: $version"
else
    fail "raytrace.pc gives the version ($version)" "$BUILD/raytrace.pc has '$pc_version'"
fi

# every N.N.N on a README line that speaks of the version
grep -i 'version' README.md | grep -o '[0-9][0-9]*\.[0-9][0-9]*\.[0-9][0-9]*' >"$T/readme-versions.txt"
n=$(wc -l <"$T/readme-versions.txt" | tr -d ' ')
other=$(grep -vxF "$version" "$T/readme-versions.txt" | sort -u | tr '\n' ' ')
if [ -n "$version" ] && [ "$n" -gt 0 ] && [ -z "$other" ]; then
    pass "the README gives the version as $version, wherever it gives one ($n)"
else
    fail "the README gives the version as RT_VERSION ($version)" \
        "found ${n} version numbers${other:+, other than $version: $other}"
fi

summary_print "$passed" "$failed"
[ "$failed" -eq 0 ]
