#!/bin/sh
# check_includes.sh [DIR]: the include graph of the library has no cycle
# (`make check-structure`). DIR is the repository (default: this script's
# parent directory); POSIX sh, sed and awk.
#
# Every `#include "..."` line of src/*.c, src/*.h, include/*.h and
# include/raytrace/*.h is an edge, resolved as the compiler does here: beside
# the including file, else under include/ (-Iinclude). <...> includes and
# names found in neither place (generated headers) are not edges.
#
# Two graphs, each of which must be acyclic:
#   - modules: a module is a concept, so src/foo.c, src/foo_internal.h and
#     include/raytrace/foo.h are all module "foo" (include/raytrace.h is
#     module "raytrace"); a file including its own module's header is not an
#     edge. A cycle here means two concepts each need the other.
#   - files: a header that, through its includes, includes itself.
# Each cycle is printed with the include lines that make it. Exits 0 when
# both graphs are acyclic, 1 when not, 2 on a usage error.
set -u
root=${1:-$(dirname "$0")/..}
cd "$root" || exit 2
if [ ! -d src ] || [ ! -d include ]; then
    echo "check_includes: $root has no src/ and include/" >&2
    exit 2
fi

# "FROM TO LINE" for each include line, TO as written (resolved by awk below)
for f in src/*.c src/*.h include/*.h include/raytrace/*.h; do
    [ -f "$f" ] || continue
    sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f" |
        while IFS= read -r inc; do
            dir=${f%/*}
            if [ -f "$dir/$inc" ]; then
                echo "edge $f $dir/$inc"
            elif [ -f "include/$inc" ]; then
                echo "edge $f include/$inc"
            else
                echo "unresolved $f $inc"
            fi
        done
    echo "file $f"
done | LC_ALL=C sort -u | awk '
# a path without "." and ".." components
function clean(p,    n, a, i, k, out, r) {
    n = split(p, a, "/")
    k = 0
    for (i = 1; i <= n; i++) {
        if (a[i] == "." || a[i] == "") continue
        if (a[i] == ".." && k > 0 && out[k] != "..") { k--; continue }
        out[++k] = a[i]
    }
    r = out[1]
    for (i = 2; i <= k; i++) r = r "/" out[i]
    return r
}
# src/foo.c, src/foo_internal.h, include/raytrace/foo.h: foo
function module(p,    m) {
    m = p
    sub(/^.*\//, "", m)
    sub(/\.[ch]$/, "", m)
    sub(/_internal$/, "", m)
    return m
}
function add(g, from, to, why) {
    if ((g, from, to) in has) return
    has[g, from, to] = 1
    adj[g, from, ++nadj[g, from]] = to
    reason[g, from, to] = why
    node[g, from] = 1
    node[g, to] = 1
}
# depth-first search of graph g from u; a grey successor closes a cycle
function dfs(g, u,    i, v, k, c, key, start) {
    colour[g, u] = 1
    stack[++depth] = u
    for (i = 1; i <= nadj[g, u]; i++) {
        v = adj[g, u, i]
        if (colour[g, v] == 1) {
            for (k = depth; stack[k] != v; k--) ;
            start = k
            c = ""
            for (k = start; k <= depth; k++) c = c stack[k] " -> "
            c = c v
            if (!(c in seen)) {
                seen[c] = 1
                cycles[g]++
                printf "%s cycle: %s\n", (g == "m" ? "module" : "file"), c
                for (k = start; k <= depth; k++)
                    printf "    %s\n", reason[g, stack[k], (k < depth ? stack[k + 1] : v)]
            }
        } else if (colour[g, v] == 0)
            dfs(g, v)
    }
    depth--
    colour[g, u] = 2
}
$1 == "file" { files++; next }
$1 == "unresolved" { printf "check_includes: note: %s includes \"%s\", found neither beside it nor in include/ (not an edge)\n", $2, $3; next }
$1 == "edge" {
    from = $2; to = clean($3)
    lines++
    add("f", from, to, from " includes " to)
    mf = module(from); mt = module(to)
    if (mf != mt) {
        if (("m", mf, mt) in has) reason["m", mf, mt] = reason["m", mf, mt] "; " from " includes " to
        else add("m", mf, mt, mf " -> " mt ": " from " includes " to)
    }
}
END {
    n = 0
    for (key in node) { split(key, part, SUBSEP); names[++n] = part[1] SUBSEP part[2] }
    # a fixed order (insertion sort), so the same tree prints the same cycles
    for (i = 2; i <= n; i++) {
        x = names[i]
        for (j = i - 1; j >= 1 && names[j] > x; j--) names[j + 1] = names[j]
        names[j + 1] = x
    }
    for (i = 1; i <= n; i++) {
        split(names[i], part, SUBSEP)
        if (part[1] == "m") modules++
        if (colour[part[1], part[2]] == 0) dfs(part[1], part[2])
    }
    total = cycles["m"] + cycles["f"]
    if (total) {
        printf "check_includes: FAIL: %d module cycle(s), %d file cycle(s) among %d files (%d include lines, %d modules)\n",
            cycles["m"], cycles["f"], files, lines, modules
        exit 1
    }
    printf "check_includes: ok: %d files, %d include lines, %d modules, no cycle\n", files, lines, modules
}'
