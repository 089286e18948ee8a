#!/bin/sh
# check_exports.sh LIB [INCLUDE_DIR]: every global symbol that LIB (a static
# library, e.g. build/libraytrace.a) defines is one the public headers
# declare (`make check-structure`). POSIX sh, nm -P and awk.
#
# A static library exports every non-static symbol, so what is not declared
# under INCLUDE_DIR (default: include/ beside this script's parent directory,
# that is include/raytrace.h and include/raytrace/*.h) is an internal name
# in the public namespace. A symbol counts as declared when it appears as an
# identifier in those headers outside comments and string literals.
# Symbols starting with $INTERNAL_PREFIX (default rti_, the shared-inside-
# the-library tier of STYLE.md, which private src/ headers declare) are
# counted but allowed if they have hidden visibility (read with $READELF,
# default readelf, where it runs: then a symbol of that tier left with
# default visibility fails too); without readelf (nm only) they are allowed
# as they are. INTERNAL_PREFIX= allows none.
# Prints each undeclared symbol with the object that defines it; exits 0 if
# there is none, 1 if there is, 2 on a usage error. Uses $NM (default nm).
set -u
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
    echo "usage: check_exports.sh LIB [INCLUDE_DIR]" >&2
    exit 2
fi
lib=$1
inc=${2:-$(dirname "$0")/../include}
internal=${INTERNAL_PREFIX-rti_}
[ -f "$lib" ] || { echo "check_exports: no library $lib (build it first)" >&2; exit 2; }
[ -d "$inc" ] || { echo "check_exports: no directory $inc" >&2; exit 2; }

tmp=${TMPDIR:-/tmp}/check_exports.$$
trap 'rm -f "$tmp".*' EXIT
trap 'exit 1' INT TERM HUP

# identifiers of the public headers, comments and literals removed
for h in "$inc"/*.h "$inc"/raytrace/*.h; do [ -f "$h" ] && cat "$h"; done | awk '
{
    line = $0 "\n"
    out = ""
    for (i = 1; i <= length(line); i++) {
        c = substr(line, i, 1)
        d = substr(line, i, 2)
        if (state == "comment") {
            if (d == "*/") { state = ""; i++; out = out " " }
        } else if (state == "string" || state == "char") {
            if (c == "\\") i++
            else if ((state == "string" && c == "\"") || (state == "char" && c == "'\''")) { state = ""; out = out " " }
        } else if (d == "/*") { state = "comment"; i++ }
        else if (d == "//") break
        else if (c == "\"") state = "string"
        else if (c == "'\''") state = "char"
        else out = out c
    }
    if (state == "string" || state == "char") state = ""
    gsub(/[^A-Za-z0-9_]+/, " ", out)
    n = split(out, w, " ")
    for (k = 1; k <= n; k++) if (w[k] ~ /^[A-Za-z_]/) print w[k]
}' | LC_ALL=C sort -u >"$tmp.declared"
[ -s "$tmp.declared" ] || { echo "check_exports: no public headers under $inc" >&2; exit 2; }

# "symbol object visibility" for each global symbol LIB defines
if "${READELF:-readelf}" -sW "$lib" >"$tmp.elf" 2>/dev/null && [ -s "$tmp.elf" ]; then
    awk '
        /^File: / { obj = $2; sub(/^.*\(/, "", obj); sub(/\)$/, "", obj); next }
        ($5 == "GLOBAL" || $5 == "WEAK") && $7 != "UND" && NF >= 8 { print $8, obj, $6 }' "$tmp.elf" |
        LC_ALL=C sort -u >"$tmp.defined"
else
    "${NM:-nm}" -g -P "$lib" >"$tmp.nm" || { echo "check_exports: ${NM:-nm} failed on $lib" >&2; exit 2; }
    awk '
        NF == 1 && /:$/ { obj = $1; sub(/^.*\[/, "", obj); sub(/\]:$/, "", obj); next }
        NF >= 2 && $2 !~ /^[Uwv]$/ { print $1, obj, "HIDDEN" }' "$tmp.nm" | LC_ALL=C sort -u >"$tmp.defined"
fi

awk -v internal="$internal" '
    FILENAME == ARGV[1] { declared[$1] = 1; next }
    { total++ }
    declared[$1] { next }
    internal != "" && index($1, internal) == 1 && $3 != "DEFAULT" { na++; next }
    { bad[++nb] = $0 }
    END {
        if (nb) {
            printf "check_exports: FAIL: %d of the %d global symbols of the library are declared by no public header", nb, total
            if (na) printf " (%d more are of the internal tier, %s*, hidden, allowed)", na, internal
            printf "; an internal one with default visibility counts too:\n"
            for (i = 1; i <= nb; i++) { split(bad[i], p, " "); printf "    %-32s defined in %s\n", p[1], p[2] }
            exit 1
        }
        printf "check_exports: ok: the %d global symbols are declared by the public headers", total
        if (na) printf " or of the hidden internal tier (%d %s*)", na, internal
        printf "\n"
    }' "$tmp.declared" "$tmp.defined"
