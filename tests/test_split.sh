#!/bin/sh
# test_split.sh: a render split by --crop and --frame-range, and joined by
# stitch, gives the bytes of the whole render (POSIX sh, cmp). Run by
# `make test` through tests/run.sh (BUILD, RUN as for test_cli.sh). Works in
# $BUILD/split-test; ends with "N passed, M failed".
#
# For the seed and every example scene, at spp 1 and 4 and adaptive, in PPM
# and PFM: a 2 x 2, a 3 x 1 and a ragged tiling (sizes that do not divide
# the 37 x 23 image) stitch into a file cmp-identical to the whole render.
# Every frame range a-b of a 10-frame orbit (all 55) renders exactly frames
# a..b, each cmp-identical to the whole run's, so every partition of the
# run into ranges gives the whole run's files. Under an emulator ($RUN set,
# the cross builds, where every run is slow) a subset: the seed alone, spp
# 4 and adaptive, the 2 x 2 and the ragged tilings, and the ranges 0-9,
# 0-4, 5-9 and 3-3.

cd "$(dirname "$0")/.." || exit 1
# shellcheck source=tests/checks.sh
. tests/checks.sh
BUILD=${BUILD:-build}
CLI=$BUILD/raytrace-cli$EXE
T=$BUILD/split-test
rm -rf "$T" && mkdir -p "$T" || exit 1

W=37
H=23
# tilings as "x,y,w,h" lists of the 37 x 23 image
TWO_BY_TWO="0,0,18,11 18,0,19,11 0,11,18,12 18,11,19,12"
THREE_BY_ONE="0,0,12,23 12,0,13,23 25,0,12,23"
RAGGED="0,0,1,7 1,0,30,7 31,0,6,7 0,7,37,1 0,8,5,15 5,8,32,15"

if [ -n "$RUN" ]; then
    scenes=examples/scenes/seed.scene
    modes="4 adaptive"
    tilings="2x2 ragged"
    ranges="0-9 0-4 5-9 3-3"
else
    scenes=$(ls examples/scenes/*.scene)
    modes="1 4 adaptive"
    tilings="2x2 3x1 ragged"
    ranges=$(a=0; while [ $a -le 9 ]; do b=$a; while [ $b -le 9 ]; do echo "$a-$b"; b=$((b + 1)); done; a=$((a + 1)); done)
fi
nranges=$(echo $ranges | wc -w | tr -d ' ')

# tiling_ok SCENE EXT SETTINGS TILING: renders each tile and stitches them;
# true if the result is the whole render's bytes
tiling_ok() {
    scene=$1 ext=$2 settings=$3 cells_=$4
    n=0
    tiles=""
    for c in $cells_; do
        n=$((n + 1))
        # shellcheck disable=SC2086
        $RUN "$CLI" -q -W $W -H $H $settings --crop "$c" -o "$T/tile$n.$ext" "$scene" 2>>"$T/err" || return 1
        tiles="$tiles $T/tile$n.$ext"
    done
    rm -f "$T/stitched.$ext"
    # shellcheck disable=SC2086
    $RUN "$CLI" stitch -o "$T/stitched.$ext" $tiles 2>>"$T/err" && cmp -s "$T/whole.$ext" "$T/stitched.$ext"
}

for scene in $scenes; do
    name=$(basename "$scene" .scene)
    for mode in $modes; do
        case $mode in
        adaptive) settings="--aa adaptive --aa-threshold 0.02" ;;
        *) settings="--spp $mode" ;;
        esac
        for ext in ppm pfm; do
            what="$name, $settings, $ext"
            # shellcheck disable=SC2086
            if ! $RUN "$CLI" -q -W $W -H $H $settings -o "$T/whole.$ext" "$scene" 2>>"$T/err"; then
                fail "$what: whole render" "$(cat "$T/err")"
                continue
            fi
            for tiling in $tilings; do
                case $tiling in
                2x2) cells=$TWO_BY_TWO ;;
                3x1) cells=$THREE_BY_ONE ;;
                *) cells=$RAGGED ;;
                esac
                if tiling_ok "$scene" "$ext" "$settings" "$cells"; then
                    pass "$what: a $tiling tiling stitches into the whole render's bytes"
                else
                    fail "$what: a $tiling tiling stitches into the whole render's bytes" "$(cat "$T/err")"
                fi
            done
        done
    done
done

# every frame range of a 10-frame orbit
mkdir -p "$T/all" || exit 1
if ! $RUN "$CLI" -q -W 16 -H 12 --frames 10 -o "$T/all/f%02d.ppm" 2>"$T/err"; then
    fail "the whole 10-frame run" "$(cat "$T/err")"
fi
bad=""
for r in $ranges; do
    a=${r%-*} b=${r#*-}
    rm -rf "$T/range" && mkdir -p "$T/range"
    if ! $RUN "$CLI" -q -W 16 -H 12 --frames 10 --frame-range "$a-$b" -o "$T/range/f%02d.ppm" 2>"$T/err"; then
        bad="$bad $a-$b(failed)"
    else
        want=$(i=$a; while [ $i -le $b ]; do printf 'f%02d.ppm ' $i; i=$((i + 1)); done)
        [ "$(ls "$T/range" | LC_ALL=C sort | tr '\n' ' ')" = "$want" ] || bad="$bad $a-$b(files)"
        for f in $want; do
            cmp -s "$T/range/$f" "$T/all/$f" || bad="$bad $a-$b($f)"
        done
    fi
done
if [ -z "$bad" ]; then
    pass "each of $nranges frame ranges of a 10-frame orbit renders just its frames, the whole run's bytes"
else
    fail "each of $nranges frame ranges of a 10-frame orbit renders just its frames, the whole run's bytes" "$bad"
fi

# refusals: each leaves no output and says why, exit 2
# refused WHAT PATTERN STITCH-ARGS...: stitch into $T/out.ppm fails with
# status 2, PATTERN on stderr, and no output file
refused() {
    what=$1 pattern=$2
    shift 2
    rm -f "$T/out.ppm"
    $RUN "$CLI" stitch -o "$T/out.ppm" "$@" >"$T/stdout" 2>"$T/err"
    rc=$?
    set -- "$T"/.out.ppm.tmp.*
    if [ $rc -eq 2 ] && grep -q "$pattern" "$T/err" && [ ! -e "$T/out.ppm" ] && [ ! -e "$1" ]; then
        pass "stitch refuses $what"
    else
        fail "stitch refuses $what" "status $rc: $(cat "$T/err")"
    fi
}
tile() { $RUN "$CLI" -q -W 8 -H 6 --crop "$1" -o "$T/$2" 2>>"$T/err"; }
tile 0,0,4,6 left.ppm && tile 4,0,4,6 right.ppm && tile 3,0,5,6 wide.ppm && tile 0,0,4,6 left.pfm &&
    $RUN "$CLI" -q -W 9 -H 6 --crop 4,0,5,6 -o "$T/other.ppm" && $RUN "$CLI" -q -W 8 -H 6 -o "$T/whole8.ppm" ||
    fail "the tiles for the refusals render" "$(cat "$T/err")"
printf 'P6\n# raytrace crop 4 0 of 8 6\n' >"$T/short.ppm"
refused "overlapping tiles, naming both and the first shared pixel" "wide.ppm: overlaps .*left.ppm at pixel (3, 0)" \
    "$T/left.ppm" "$T/wide.ppm"
refused "the same tile twice" "overlaps" "$T/left.ppm" "$T/right.ppm" "$T/left.ppm"
refused "a missing tile, naming the first pixel left uncovered" "leave pixel (4, 0) of the 8 x 6 image uncovered (24 pixels" \
    "$T/left.ppm"
refused "tiles of different full sizes" "other.ppm: a tile of a 9 x 6 image, but the first tile's is 8 x 6" \
    "$T/left.ppm" "$T/other.ppm"
refused "tiles of different formats" "left.pfm: a PFM file, but the first tile is PPM" "$T/right.ppm" "$T/left.pfm"
refused "an image that is not a tile" "whole8.ppm: not a tile" "$T/whole8.ppm"
refused "a file that is not an image" "test_split.sh: not a PPM" tests/test_split.sh
refused "a truncated tile" "short.ppm: not a PPM" "$T/short.ppm"
refused "a tile that does not exist" "nothere.ppm: No such file" "$T/nothere.ppm"
rm -f "$T/out.png"
$RUN "$CLI" stitch -o "$T/out.png" "$T/left.ppm" "$T/right.ppm" >/dev/null 2>"$T/err"
[ $? -eq 2 ] && grep -q "stitch writes the tiles' own format, PPM or PFM, not .png" "$T/err" && [ ! -e "$T/out.png" ] &&
    pass "stitch refuses a PNG output (the tiles' codes do not say their curve): exit 2, no file" ||
    fail "stitch refuses a PNG output" "$(cat "$T/err")"
$RUN "$CLI" stitch "$T/left.ppm" >/dev/null 2>"$T/err"
[ $? -eq 2 ] && grep -q "stitch needs the output" "$T/err" && pass "stitch without -o is a usage error" ||
    fail "stitch without -o is a usage error" "$(cat "$T/err")"
$RUN "$CLI" stitch -o "$T/out.ppm" "$T/left.ppm" -q "$T/right.ppm" >/dev/null 2>"$T/err"
[ $? -eq 2 ] && grep -q "give the tiles together" "$T/err" && pass "stitch refuses tiles split by an option" ||
    fail "stitch refuses tiles split by an option" "$(cat "$T/err")"

# option errors: exit 2, the option and value named, no file
# bad_option PATTERN ARGS...
bad_option() {
    pattern=$1
    shift
    rm -f "$T/bad.ppm"
    $RUN "$CLI" -q -W 8 -H 6 -o "$T/bad.ppm" "$@" >/dev/null 2>"$T/err"
    rc=$?
    if [ $rc -eq 2 ] && grep -q -- "$pattern" "$T/err" && [ ! -e "$T/bad.ppm" ]; then
        pass "raytrace-cli $* is refused: $pattern"
    else
        fail "raytrace-cli $* is refused: $pattern" "status $rc: $(cat "$T/err")"
    fi
}
bad_option "--crop 4,0,5,6: not inside the 8 x 6 image" --crop 4,0,5,6
bad_option "--crop: expected X,Y,W,H" --crop 1,2,3
bad_option "--crop: expected X,Y,W,H" --crop 1,2,3,4,5
bad_option "--crop: W must be an integer from 1 to 65536, found '0,0,0,6'" --crop 0,0,0,6
bad_option "--frame-range 2-10: the run has 10 frames (0-9)" --frames 10 --frame-range 2-10 -o "$T/f%d.ppm"
bad_option "--frame-range: the first frame comes after the last" --frames 10 --frame-range 5-4
bad_option "--frame-range: expected FIRST-LAST" --frame-range 3

# --stats of a tile counts that tile: 5 x 4 pixels at spp 2
$RUN "$CLI" -q -W 8 -H 6 --spp 2 --crop 1,1,5,4 --stats -o "$T/stats.ppm" >"$T/out" 2>"$T/err"
if grep -qx "primary_rays: 40" "$T/out" && grep -qx "width: 5" "$T/out" && grep -qx "height: 4" "$T/out"; then
    pass "--stats of a 5 x 4 tile at spp 2 counts its 40 primary rays"
else
    fail "--stats of a 5 x 4 tile at spp 2 counts its 40 primary rays" "$(cat "$T/out" "$T/err")"
fi

summary_print "$passed" "$failed"
[ "$failed" -eq 0 ]
