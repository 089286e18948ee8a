#!/bin/sh
# coverage.sh OBJDIR SRC... : line coverage of each SRC from the gcov data
# (.gcno, .gcda) of its object in OBJDIR, as `make coverage` leaves them.
# Prints, per file, the executable lines, how many ran and the percentage,
# then the total, then the line numbers that never ran (as ranges). Uses
# $GCOV (default gcov, which must match the gcc that compiled); POSIX sh and
# awk, no gcovr or lcov. Exits non-zero if a file has no coverage data.
GCOV=${GCOV:-gcov}
objdir=$1
shift
[ -d "$objdir" ] || { echo "coverage.sh: no directory $objdir" >&2; exit 2; }
out=$objdir/coverage.txt
: >"$out" && : >"$objdir/gcov.err" || exit 1
for src in "$@"; do
    # -t: the annotated source on stdout, one "count:line:text" a line, with
    # a "-:0:Source:PATH" line before each file (headers follow the source)
    "$GCOV" -t -o "$objdir" "$src" 2>>"$objdir/gcov.err" |
        awk -v want="$src" '
        /^ *-: *0:Source:/ { sub(/^ *-: *0:Source:/, ""); cur = $0; next }
        cur != want { next }
        {
            split($0, f, ":")
            c = f[1]; gsub(/ /, "", c)
            n = f[2]; gsub(/ /, "", n)
            if (c == "-" || n == 0) next
            total++
            if (c ~ /^(#####|=====)$/) missing = missing " " n
            else hit++
        }
        END { printf "%s %d %d%s\n", want, total, hit, missing }' >>"$out"
done
awk '
function ranges(s,    a, k, n, out, lo, prev) {
    n = split(s, a, " ")
    out = ""
    for (k = 1; k <= n; k++) {
        if (k == 1) { lo = a[k]; prev = a[k]; continue }
        if (a[k] == prev + 1) { prev = a[k]; continue }
        out = out (lo == prev ? lo : lo "-" prev) " "
        lo = a[k]; prev = a[k]
    }
    if (n > 0) out = out (lo == prev ? lo : lo "-" prev)
    return out
}
{
    file[NR] = $1; total[NR] = $2; hit[NR] = $3
    m = ""
    for (k = 4; k <= NF; k++) m = m " " $k
    miss[NR] = m
    T += $2; H += $3
}
END {
    printf "%-22s %6s %6s %7s\n", "file", "lines", "run", "cover"
    for (i = 1; i <= NR; i++)
        if (total[i]) printf "%-22s %6d %6d %6.1f%%\n", file[i], total[i], hit[i], 100 * hit[i] / total[i]
        else printf "%-22s %6d %6d %7s\n", file[i], 0, 0, "-"
    printf "%-22s %6d %6d %6.1f%%\n", "total", T, H, T ? 100 * H / T : 100
    print ""
    print "lines never run:"
    for (i = 1; i <= NR; i++)
        if (miss[i] != "") printf "  %s: %s\n", file[i], ranges(miss[i])
}' "$out"
# gcov says so for an object no test program linked and for a file
# without functions; the table shows both (0% and 0 lines)
grep -v 'assuming not executed\|no functions found' "$objdir/gcov.err" >&2
# without its .gcno a file was not compiled with --coverage at all
status=0
for src in "$@"; do
    base=${src##*/}
    [ -f "$objdir/${base%.c}.gcno" ] || { echo "coverage.sh: no $objdir/${base%.c}.gcno" >&2; status=1; }
done
exit $status
