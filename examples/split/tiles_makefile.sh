#!/bin/sh
# Prints a Makefile that renders one image as TX x TY tiles, one
# raytrace-cli per tile target, and stitches them into OUT:
#   tiles_makefile.sh SCENE WIDTH HEIGHT TX TY OUT [CLI OPTION...] > tiles.mk
#   make -j "$(nproc)" -f tiles.mk
# The tiles go beside OUT (OUT.tiles/); make CLI=path/raytrace-cli picks
# the renderer. Paths without spaces.
set -eu
[ $# -ge 6 ] || { echo "usage: $0 SCENE WIDTH HEIGHT TX TY OUT [CLI OPTION...]" >&2; exit 2; }
scene=$1 w=$2 h=$3 tx=$4 ty=$5 out=$6
shift 6
ext=${out##*.}
. "$(dirname "$0")/tiles.sh"
list=$(tiles "$w" "$h" "$tx" "$ty" | sed "s|^\\(.*\\)\$|$out.tiles/tile_\\1.$ext|" | tr '\n' ' ')
printf 'CLI ?= raytrace-cli\n\n%s: %s\n\t$(CLI) stitch -o $@ $^\n' "$out" "$list"
tiles "$w" "$h" "$tx" "$ty" | while read -r c; do
    printf '\n%s.tiles/tile_%s.%s: %s\n\t@mkdir -p %s.tiles\n\t$(CLI) -q -W %s -H %s --crop %s -o $@ %s %s\n' \
        "$out" "$c" "$ext" "$scene" "$out" "$w" "$h" "$c" "$*" "$scene"
done
