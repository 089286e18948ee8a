#!/bin/sh
# The frames of an orbit rendered by GNU parallel, one single-threaded
# raytrace-cli per frame, numbered and named as in one whole run (so the
# files are that run's, byte for byte):
#   frames_parallel.sh SCENE FRAMES OUTDIR [CLI OPTION...]
# writes OUTDIR/f0.ppm .. f<FRAMES-1>.ppm. Environment: JOBS (processes at
# once; default the cores), RAYTRACE_CLI (default raytrace-cli), and
# SSHLOGIN: hosts for parallel's --sshlogin ("host1,host2", ":" for this
# one), each with raytrace-cli on its PATH; the scene is sent to them and
# the frames come back (--transferfile, --return). Paths without spaces.
set -eu
[ $# -ge 3 ] || { echo "usage: $0 SCENE FRAMES OUTDIR [CLI OPTION...]" >&2; exit 2; }
scene=$1 frames=$2 out=$3
shift 3
cli=${RAYTRACE_CLI:-raytrace-cli}
mkdir -p "$out"
if [ -n "${SSHLOGIN:-}" ]; then
    seq 0 $((frames - 1)) | parallel -j "${JOBS:-1}" --sshlogin "$SSHLOGIN" --transferfile "$scene" \
        --return "$out/f{}.ppm" --cleanup \
        mkdir -p "$out" "&&" "$cli" -q --frames "$frames" --frame-range {}-{} -o "$out/f%d.ppm" "$@" "$scene"
else
    seq 0 $((frames - 1)) | parallel -j "${JOBS:-$(nproc)}" \
        "$cli" -q --frames "$frames" --frame-range {}-{} -o "$out/f%d.ppm" "$@" "$scene"
fi
