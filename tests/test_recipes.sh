#!/bin/sh
# test_recipes.sh: the split-render recipes of examples/split run as written
# and give a single process's bytes. Needs GNU parallel, make and bash, so
# it is run by .ci/run, not by `make test`. Uses $BUILD (default build);
# works in $BUILD/recipes-test; ends with "N passed, M failed".
#   - frames_parallel.sh: 8 frames, -j 2, on this machine and through
#     parallel --sshlogin ":" (this host as the "remote");
#   - tiles_parallel.sh: 4 tiles (2 x 2), -j 2, PPM and PFM;
#   - tiles_makefile.sh: 4 tiles (3 x 2 with ragged sizes) by make -j2;
#   - the Slurm scripts: bash -n, then run by hand with SLURM_ARRAY_TASK_ID
#     (and SLURM_ARRAY_TASK_COUNT) set as Slurm would: 4 tasks over the 8
#     frames, 4 tiles and the stitch step.

cd "$(dirname "$0")/.." || exit 1
# shellcheck source=tests/checks.sh
. tests/checks.sh
BUILD=${BUILD:-build}
CLI=$(cd "$BUILD" && pwd)/raytrace-cli
T=$BUILD/recipes-test
rm -rf "$T" && mkdir -p "$T" || exit 1
export RAYTRACE_CLI="$CLI"
SIZE="-W 40 -H 30"
SCENE=examples/scenes/seed.scene

# same_files A B NAME...: each NAME in A is cmp-identical to the same in B
same_files() {
    a=$1 b=$2
    shift 2
    for f in "$@"; do cmp -s "$a/$f" "$b/$f" || return 1; done
}

# the references: one process each
mkdir -p "$T/single" || exit 1
# shellcheck disable=SC2086
"$CLI" -q $SIZE --frames 8 -o "$T/single/f%d.ppm" "$SCENE" && "$CLI" -q $SIZE -o "$T/whole.ppm" "$SCENE" &&
    "$CLI" -q $SIZE -o "$T/whole.pfm" "$SCENE" || fail "the single-process references render"
frames="f0.ppm f1.ppm f2.ppm f3.ppm f4.ppm f5.ppm f6.ppm f7.ppm"

# shellcheck disable=SC2086
if JOBS=2 sh examples/split/frames_parallel.sh "$SCENE" 8 "$T/frames" $SIZE >"$T/log" 2>&1 &&
    same_files "$T/frames" "$T/single" $frames; then
    pass "frames_parallel.sh: 8 frames with parallel -j 2 are the single run's bytes"
else
    fail "frames_parallel.sh: 8 frames with parallel -j 2 are the single run's bytes" "$(cat "$T/log")"
fi

# through --sshlogin, with this host (":") as the remote
# shellcheck disable=SC2086
if SSHLOGIN=: JOBS=2 sh examples/split/frames_parallel.sh "$SCENE" 8 "$T/ssh" $SIZE >"$T/log" 2>&1 &&
    same_files "$T/ssh" "$T/single" $frames; then
    pass "frames_parallel.sh with SSHLOGIN=: (--sshlogin, --transferfile, --return) gives the same bytes"
else
    fail "frames_parallel.sh with SSHLOGIN=: (--sshlogin, --transferfile, --return) gives the same bytes" "$(cat "$T/log")"
fi

for ext in ppm pfm; do
    # shellcheck disable=SC2086
    if TILEDIR="$T/tiles-$ext" JOBS=2 sh examples/split/tiles_parallel.sh "$SCENE" 40 30 2 2 "$T/tiled.$ext" $SIZE \
        >"$T/log" 2>&1 && cmp -s "$T/tiled.$ext" "$T/whole.$ext" && [ "$(ls "$T/tiles-$ext" | wc -l)" -eq 4 ]; then
        pass "tiles_parallel.sh: 4 tiles with parallel -j 2 stitch into the single render's $ext bytes"
    else
        fail "tiles_parallel.sh: 4 tiles with parallel -j 2 stitch into the single render's $ext bytes" "$(cat "$T/log")"
    fi
done

# shellcheck disable=SC2086
if sh examples/split/tiles_makefile.sh "$SCENE" 40 30 3 2 "$T/made.ppm" $SIZE >"$T/tiles.mk" 2>"$T/log" &&
    make -s -j2 -f "$T/tiles.mk" CLI="$CLI" >>"$T/log" 2>&1 && cmp -s "$T/made.ppm" "$T/whole.ppm" &&
    [ "$(ls "$T/made.ppm.tiles" | wc -l)" -eq 6 ]; then
    pass "tiles_makefile.sh: 6 ragged tiles by make -j2 stitch into the single render's bytes"
else
    fail "tiles_makefile.sh: 6 ragged tiles by make -j2 stitch into the single render's bytes" "$(cat "$T/log")"
fi

ok=1
for s in examples/split/*.sbatch; do bash -n "$s" 2>>"$T/log" || ok=0; done
[ $ok -eq 1 ] && pass "the Slurm scripts parse (bash -n)" || fail "the Slurm scripts parse (bash -n)" "$(cat "$T/log")"

ok=1
for task in 0 1 2 3; do
    # shellcheck disable=SC2086
    SLURM_ARRAY_TASK_ID=$task SLURM_ARRAY_TASK_COUNT=4 bash examples/split/slurm_frames.sbatch "$SCENE" 8 \
        "$T/slurm" $SIZE >"$T/log" 2>&1 || ok=0
done
slurm_frames="f0000.ppm f0001.ppm f0002.ppm f0003.ppm f0004.ppm f0005.ppm f0006.ppm f0007.ppm"
for f in $slurm_frames; do
    cmp -s "$T/slurm/$f" "$T/single/f$(echo "$f" | sed 's/^f0*\([0-9]\)/\1/; s/\.ppm//').ppm" || ok=0
done
[ "$(ls "$T/slurm" | wc -l)" -eq 8 ] || ok=0
[ $ok -eq 1 ] && pass "slurm_frames.sbatch: 4 array tasks render the 8 frames, the single run's bytes" ||
    fail "slurm_frames.sbatch: 4 array tasks render the 8 frames, the single run's bytes" "$(cat "$T/log")"

ok=1
for task in 0 1 2 3; do
    # shellcheck disable=SC2086
    SLURM_ARRAY_TASK_ID=$task bash examples/split/slurm_tiles.sbatch "$SCENE" 40 30 2 2 "$T/slurm-tiles" $SIZE \
        >"$T/log" 2>&1 || ok=0
done
bash examples/split/slurm_stitch.sbatch "$T/slurm-tiles" "$T/slurm.ppm" >>"$T/log" 2>&1 || ok=0
cmp -s "$T/slurm.ppm" "$T/whole.ppm" || ok=0
[ $ok -eq 1 ] && pass "slurm_tiles.sbatch (4 tasks) then slurm_stitch.sbatch give the single render's bytes" ||
    fail "slurm_tiles.sbatch (4 tasks) then slurm_stitch.sbatch give the single render's bytes" "$(cat "$T/log")"

summary_print "$passed" "$failed"
[ "$failed" -eq 0 ]
