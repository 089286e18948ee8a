#!/bin/sh
# One image rendered as TX x TY tiles by GNU parallel, one single-threaded
# raytrace-cli per tile, then stitched into OUT (the whole render's bytes):
#   tiles_parallel.sh SCENE WIDTH HEIGHT TX TY OUT [CLI OPTION...]
# OUT's extension (.ppm, .pfm) sets the format. Environment: JOBS (default
# the cores), RAYTRACE_CLI (default raytrace-cli), TILEDIR (where the tiles
# go; default a new temporary directory). Paths without spaces.
set -eu
[ $# -ge 6 ] || { echo "usage: $0 SCENE WIDTH HEIGHT TX TY OUT [CLI OPTION...]" >&2; exit 2; }
scene=$1 w=$2 h=$3 tx=$4 ty=$5 out=$6
shift 6
cli=${RAYTRACE_CLI:-raytrace-cli}
dir=${TILEDIR:-$(mktemp -d)}
ext=${out##*.}
. "$(dirname "$0")/tiles.sh"
mkdir -p "$dir"
tiles "$w" "$h" "$tx" "$ty" | parallel -j "${JOBS:-$(nproc)}" \
    "$cli" -q -W "$w" -H "$h" --crop {} -o "$dir/tile_{}.$ext" "$@" "$scene"
"$cli" stitch -o "$out" "$dir"/tile_*."$ext"
