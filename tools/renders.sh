#!/bin/sh
# Renders the fixed set that refactors and speed-ups must keep byte for byte,
# and compares two such sets.
#   tools/renders.sh render CLI DIR   render with the raytrace-cli at CLI into DIR
#   tools/renders.sh compare A B      cmp every file of set A with set B
# The set: the embedded seed scene, every examples/scenes/*.scene and
# ../shared/bench/spheres_*.scene (when present), each at 320x240 with spp 1
# and 16, as sRGB PPM, linear PPM and PFM. Render once with the old build and
# once with the new (double and REAL=float builds each), then compare:
#   make BUILD=build-old && tools/renders.sh render build-old/raytrace-cli /tmp/old
#   ...change...; make && tools/renders.sh render build/raytrace-cli /tmp/new
#   tools/renders.sh compare /tmp/old /tmp/new
# The last line of compare is "N passed, M failed".
set -u
W=${RENDERS_WIDTH:-320}
H=${RENDERS_HEIGHT:-240}
here=$(cd "$(dirname "$0")/.." && pwd)
# shellcheck source=tools/summary.sh
. "$here/tools/summary.sh"

scenes() {
    echo seed
    for s in "$here"/examples/scenes/*.scene "$here"/../shared/bench/spheres_*.scene; do
        [ -f "$s" ] && echo "$s"
    done
}

render() {
    cli=$1 dir=$2 status=0
    mkdir -p "$dir" || exit 1
    for s in $(scenes); do
        name=$(basename "$s" .scene)
        [ "$s" = seed ] && set -- || set -- "$s"
        for spp in 1 16; do
            for f in srgb.ppm linear.ppm pfm; do
                case $f in
                srgb.ppm) enc=--srgb ;;
                linear.ppm) enc=--linear ;;
                pfm) enc= ;;
                esac
                out=$dir/$name.spp$spp.$f
                # shellcheck disable=SC2086 # enc is one word or none
                "$cli" -q -W "$W" -H "$H" --spp "$spp" $enc -o "$out" "$@" ||
                    { echo "render failed: $out" >&2; status=1; }
            done
        done
    done
    exit $status
}

compare() {
    a=$1 b=$2 passed=0 failed=0
    for fa in "$a"/*; do
        fb=$b/$(basename "$fa")
        if cmp -s "$fa" "$fb"; then
            passed=$((passed + 1))
        else
            echo "differs: $(basename "$fa")"
            failed=$((failed + 1))
        fi
    done
    for fb in "$b"/*; do
        [ -e "$a/$(basename "$fb")" ] || { echo "only in $b: $(basename "$fb")"; failed=$((failed + 1)); }
    done
    summary_print "$passed" "$failed"
    [ "$failed" -eq 0 ]
}

case ${1:-} in
render) [ $# -eq 3 ] || { echo "usage: $0 render CLI DIR" >&2; exit 2; }; render "$2" "$3" ;;
compare) [ $# -eq 3 ] || { echo "usage: $0 compare A B" >&2; exit 2; }; compare "$2" "$3" ;;
*) echo "usage: $0 render CLI DIR | compare A B" >&2; exit 2 ;;
esac
