#!/bin/sh
# test_cli.sh: end-to-end tests of raytrace-cli (POSIX sh and coreutils).
# Run by `make test` through tests/run.sh, which sets BUILD (the build
# directory), RUN (an emulator prefix for cross builds, may be empty) and
# EXE (the programs' suffix: ".exe" on Windows).
# Works in $BUILD/cli-test; prints one line per check and ends with
# "N passed, M failed"; exits non-zero if any check failed.

cd "$(dirname "$0")/.." || exit 1
# shellcheck source=tests/checks.sh
. tests/checks.sh
BUILD=${BUILD:-build}
CLI=$BUILD/raytrace-cli$EXE
T=$BUILD/cli-test
rm -rf "$T" && mkdir -p "$T" || exit 1
CLI_ABS=$(cd "$BUILD" && pwd)/raytrace-cli$EXE
umask 022
# Windows (EXE=.exe, run under Wine): the checks of what only POSIX has
# (FIFOs, device files, symbolic links, permission bits, users, SIGHUP) are
# skipped, saying so, and the runs SIGTERM stops are stopped by Ctrl-C; a
# signal's default action there exits with status 3, and file names are
# case-insensitive and cannot hold control characters or invalid UTF-8.
windows=
[ "$EXE" = .exe ] && windows=1
# posix_only NAME WHAT: true, after a skip line, on Windows
posix_only() {
    [ -n "$windows" ] || return 1
    skip "$1" "POSIX only: $2"
}

# run ARGS...: runs the CLI with stdout and stderr in $T/out, $T/err; rc = status
run() {
    $RUN "$CLI" "$@" >"$T/out" 2>"$T/err"
    rc=$?
}

# fresh NAME: an empty directory $T/NAME, in $d
fresh() {
    d=$T/$1
    rm -rf "$d" && mkdir -p "$d"
}

is_empty_dir() { [ -z "$(ls -A "$1")" ]; }

# only_files DIR NAME...: DIR holds exactly these names (no temporaries)
only_files() {
    dir=$1
    shift
    [ "$(ls -A "$dir" | LC_ALL=C sort | tr '\n' ' ')" = "$(printf '%s\n' "$@" | LC_ALL=C sort | tr '\n' ' ')" ]
}

# has_line NAME VALUE: $T/out has the line "NAME: VALUE"
has_line() { grep -qx "$1: $2" "$T/out"; }

# header FILE N: the first N bytes of FILE
header() { dd if="$1" bs="$2" count=1 2>/dev/null; }

# is_p6 FILE W H: a binary PPM of W x H with maxval 255 and the right size
is_p6() {
    [ "$(header "$1" 3 | od -An -c | tr -d ' ')" = 'P6\n' ] || return 1
    hdr="P6
$2 $3
255
"
    [ "$(header "$1" ${#hdr})" = "$(printf '%s' "$hdr")" ] || return 1
    [ "$(wc -c <"$1" | tr -d ' ')" -eq $((${#hdr} + $2 * $3 * 3)) ]
}

# distinct_bytes FILE SKIP: number of different byte values after SKIP bytes
distinct_bytes() {
    dd if="$1" bs="$2" skip=1 2>/dev/null | od -An -v -t u1 |
        awk '{ for (i = 1; i <= NF; i++) seen[$i] = 1 } END { n = 0; for (k in seen) n++; print n }'
}

# differ A B: the files are not byte-identical
differ() { ! cmp -s "$1" "$2"; }

# --- the default render -----------------------------------------------------

fresh default
(cd "$d" && $RUN "$CLI_ABS" >"../default.out" 2>"../default.err")
rc=$?
if [ $rc -eq 0 ]; then pass "default render exits 0"; else fail "default render exits 0" "status $rc"; fi
if is_p6 "$d/out.ppm" 640 480; then pass "default render writes out.ppm as a 640x480 P6 image"
else fail "default render writes out.ppm as a 640x480 P6 image"; fi
n=$(distinct_bytes "$d/out.ppm" 15)
if [ "${n:-0}" -ge 32 ]; then pass "default render is not blank ($n distinct byte values)"
else fail "default render is not blank" "${n:-0} distinct byte values"; fi
if only_files "$d" out.ppm; then pass "default render leaves no temporary file"
else fail "default render leaves no temporary file" "$(ls -A "$d" | tr '\n' ' ')"; fi
if [ ! -s "$T/default.out" ] && [ ! -s "$T/default.err" ]; then
    pass "without a terminal and without --stats nothing is printed"
else fail "without a terminal and without --stats nothing is printed"; fi
case $(ls -l "$d/out.ppm" | cut -c1-10) in
-rw-r--r--) pass "the output file gets the usual mode under umask 022" ;;
*) fail "the output file gets the usual mode under umask 022" "$(ls -l "$d/out.ppm")" ;;
esac

# --- frames -----------------------------------------------------------------

fresh frames
run --frames 3 -o "$d/f%02d.ppm"
if [ $rc -eq 0 ] && only_files "$d" f00.ppm f01.ppm f02.ppm; then
    pass "--frames 3 -o f%02d.ppm writes f00.ppm f01.ppm f02.ppm"
else fail "--frames 3 -o f%02d.ppm writes f00.ppm f01.ppm f02.ppm" "status $rc, $(ls -A "$d" | tr '\n' ' ')"; fi
if differ "$d/f00.ppm" "$d/f01.ppm" && differ "$d/f01.ppm" "$d/f02.ppm" && differ "$d/f00.ppm" "$d/f02.ppm"; then
    pass "the three frames all differ"
else fail "the three frames all differ"; fi
if cmp -s "$d/f00.ppm" "$T/default/out.ppm"; then pass "frame 0 equals the single default render"
else fail "frame 0 equals the single default render"; fi

fresh dt
run -W 32 -H 24 --frames 3 --dt 0.3 -o "$d/a%d.ppm" && run -W 32 -H 24 --frames 2 --dt 0.6 -o "$d/b%d.ppm"
if [ $rc -eq 0 ] && cmp -s "$d/a2.ppm" "$d/b1.ppm"; then
    pass "frame k orbits by k*dt from the initial camera (frame 2 at dt 0.3 = frame 1 at dt 0.6)"
else fail "frame k orbits by k*dt from the initial camera"; fi
run -W 32 -H 24 --frames 4 -o "$d/c%d.ppm" && run -W 32 -H 24 --frames 4 --dt 1.5707963267948966 -o "$d/e%d.ppm"
if [ $rc -eq 0 ] && cmp -s "$d/c3.ppm" "$d/e3.ppm" && differ "$d/c3.ppm" "$d/c1.ppm"; then
    pass "the default dt is 2 pi / frames"
else fail "the default dt is 2 pi / frames"; fi

fresh pattern
run -W 8 -H 6 --frames 2 -o "$d/p%%%d.ppm"
if [ $rc -eq 0 ] && only_files "$d" 'p%0.ppm' 'p%1.ppm'; then pass "%% in the output pattern is a percent sign"
else fail "%% in the output pattern is a percent sign" "$(ls -A "$d" | tr '\n' ' ')"; fi
run -W 8 -H 6 --frames 1 -o "$d/q%04d.ppm"
if [ $rc -eq 0 ] && only_files "$d" 'p%0.ppm' 'p%1.ppm' 'q%04d.ppm'; then pass "one frame's path is literal: -o q%04d.ppm writes q%04d.ppm"
else fail "one frame's path is literal: -o q%04d.ppm writes q%04d.ppm" "$(ls -A "$d" | tr '\n' ' ')"; fi
run -W 8 -H 6 -o "$d/100%.ppm"
if [ $rc -eq 0 ] && [ -f "$d/100%.ppm" ]; then pass "one frame's path is literal: -o 100%.ppm writes 100%.ppm"
else fail "one frame's path is literal: -o 100%.ppm writes 100%.ppm" "status $rc"; fi

# --- formats and encodings --------------------------------------------------

fresh formats
run -W 64 -H 48 -o "$d/x.pfm"
if [ $rc -eq 0 ] && [ "$(header "$d/x.pfm" 3 | od -An -c | tr -d ' ')" = 'PF\n' ]; then
    pass "-o x.pfm writes a PFM (from the extension)"
else fail "-o x.pfm writes a PFM (from the extension)"; fi
run compare "$d/x.pfm" "$d/x.pfm"
if [ $rc -eq 0 ] && has_line rmse 0; then pass "the PFM reads back and compares to itself with rmse 0"
else fail "the PFM reads back and compares to itself with rmse 0" "status $rc"; fi
run -W 64 -H 48 --linear -o "$d/x.ppm"
run compare "$d/x.pfm" "$d/x.ppm"
# the PPM holds round(255 v) of each linear value v the PFM keeps (clamped
# to [0, 1]), so their codes agree everywhere though the values do not
if [ $rc -eq 0 ] && has_line differing_8bit 0; then
    pass "PFM and linear PPM of the same render: every 8-bit code agrees"
else fail "PFM and linear PPM of the same render: every 8-bit code agrees" "$(tr '\n' ' ' <"$T/out")"; fi
run -W 64 -H 48 -o "$d/y.pfm"
if cmp -s "$d/x.pfm" "$d/y.pfm"; then pass "rendering the same PFM twice gives the same bytes"
else fail "rendering the same PFM twice gives the same bytes"; fi
run -W 64 -H 48 --format pfm -o "$d/z.img"
run2=$rc
run -W 64 -H 48 --format ppm -o "$d/w.pfm"
if [ $run2 -eq 0 ] && [ $rc -eq 0 ] && [ "$(header "$d/z.img" 3 | od -An -c | tr -d ' ')" = 'PF\n' ] &&
    is_p6 "$d/w.pfm" 64 48; then
    pass "--format overrides the extension"
else fail "--format overrides the extension"; fi
run -W 64 -H 48 --srgb -o "$d/s.ppm"
if [ $rc -eq 0 ] && differ "$d/s.ppm" "$d/x.ppm"; then pass "--srgb changes the codes of the seed scene (linear)"
else fail "--srgb changes the codes of the seed scene (linear)"; fi
run -W 64 -H 48 -o "$d/n.ppm"
if [ $rc -eq 0 ] && cmp -s "$d/n.ppm" "$d/x.ppm"; then pass "the seed scene is encoded linear by default"
else fail "the seed scene is encoded linear by default"; fi
run -W 64 -H 48 --spp 4 --depth 2 --fresnel exact -o "$d/o.ppm"
if [ $rc -eq 0 ] && is_p6 "$d/o.ppm" 64 48 && differ "$d/o.ppm" "$d/x.ppm"; then
    pass "--spp, --depth and --fresnel render a different picture"
else fail "--spp, --depth and --fresnel render a different picture"; fi
run -W 64 -H 48 --cutoff 0 -o "$d/c.ppm"
if [ $rc -eq 0 ] && cmp -s "$d/c.ppm" "$d/x.ppm"; then pass "--cutoff 0 gives the seed scene's default render byte for byte"
else fail "--cutoff 0 gives the seed scene's default render byte for byte"; fi
run -W 64 -H 48 --aa adaptive --aa-depth 3 --aa-threshold 0.05 -o "$d/a.ppm"
if [ $rc -eq 0 ] && is_p6 "$d/a.ppm" 64 48 && differ "$d/a.ppm" "$d/x.ppm"; then
    pass "--aa adaptive renders a different picture"
else fail "--aa adaptive renders a different picture"; fi
# an image extension it cannot write is a usage error (above); with --format
# the file is written as asked under any name
run -W 64 -H 48 --format ppm -o "$d/f.png"
if [ $rc -eq 0 ] && cmp -s "$d/f.png" "$d/x.ppm"; then pass "--format ppm writes a PPM under a .png name when asked to"
else fail "--format ppm writes a PPM under a .png name when asked to" "status $rc, $(cat "$T/err")"; fi
# --seed: 0 is the default; another seed jitters 4 samples a pixel elsewhere,
# and leaves 1 (the pixel's centre) alone
run -W 64 -H 48 --spp 4 -o "$d/j.ppm" && run -W 64 -H 48 --spp 4 --seed 0 -o "$d/j0.ppm" &&
    run -W 64 -H 48 --spp 4 --seed 4294967295 -o "$d/j7.ppm" && run -W 64 -H 48 --seed 7 -o "$d/j1.ppm"
if [ $rc -eq 0 ] && cmp -s "$d/j.ppm" "$d/j0.ppm" && differ "$d/j7.ppm" "$d/j.ppm" && cmp -s "$d/j1.ppm" "$d/x.ppm"; then
    pass "--seed 0 is the default, another seed jitters spp 4 differently, and spp 1 (the centre) not at all"
else fail "--seed 0 is the default, another seed jitters spp 4 differently, and spp 1 (the centre) not at all"; fi
if only_files "$d" x.pfm x.ppm y.pfm z.img w.pfm s.ppm n.ppm o.ppm c.ppm a.ppm f.png j.ppm j0.ppm j7.ppm j1.ppm; then
    pass "no temporary files are left"
else fail "no temporary files are left" "$(ls -A "$d" | tr '\n' ' ')"; fi

# --- PNG ----------------------------------------------------------------------

# is_png FILE W H DEPTH: the PNG signature, then an IHDR of W x H, RGB, DEPTH bits
is_png() {
    [ "$(header "$1" 26 | od -An -v -t u1 | tr -s ' \n' ' ')" = \
      " 137 80 78 71 13 10 26 10 0 0 0 13 73 72 68 82 $(($2 >> 24 & 255)) $(($2 >> 16 & 255)) $(($2 >> 8 & 255)) $(($2 & 255)) $(($3 >> 24 & 255)) $(($3 >> 16 & 255)) $(($3 >> 8 & 255)) $(($3 & 255)) $4 2 " ]
}
fresh png
run -W 64 -H 48 -o "$d/x.png"
if [ $rc -eq 0 ] && is_png "$d/x.png" 64 48 8; then pass "-o x.png writes an 8-bit RGB PNG (from the extension)"
else fail "-o x.png writes an 8-bit RGB PNG (from the extension)" "status $rc, $(head -n 1 "$T/err")"; fi
run -W 64 -H 48 -o "$d/U.PnG" && run -W 64 -H 48 --format png -o "$d/y.img" && run -W 64 -H 48 --format png -o - &&
    cp "$T/out" "$d/o.png"
if [ $rc -eq 0 ] && cmp -s "$d/x.png" "$d/U.PnG" && cmp -s "$d/x.png" "$d/y.img" && cmp -s "$d/x.png" "$d/o.png"; then
    pass ".PnG (any case), --format png and --format png -o - write the same PNG"
else fail ".PnG (any case), --format png and --format png -o - write the same PNG" "status $rc"; fi
# the seed scene is linear: --linear changes nothing, --srgb the codes
run -W 64 -H 48 --linear -o "$d/l.png" && run -W 64 -H 48 --srgb -o "$d/s.png"
if [ $rc -eq 0 ] && cmp -s "$d/x.png" "$d/l.png" && differ "$d/x.png" "$d/s.png" && is_png "$d/s.png" 64 48 8; then
    pass "PNG codes follow the encoding: the scene's (linear for the seed), --linear, --srgb"
else fail "PNG codes follow the encoding: the scene's (linear for the seed), --linear, --srgb"; fi
run -W 64 -H 48 --bit-depth 16 -o "$d/d.png" && run -W 64 -H 48 --bit-depth 8 -o "$d/e.png"
if [ $rc -eq 0 ] && is_png "$d/d.png" 64 48 16 && cmp -s "$d/e.png" "$d/x.png"; then
    pass "--bit-depth 16 writes a 16-bit PNG, --bit-depth 8 the default 8-bit one"
else fail "--bit-depth 16 writes a 16-bit PNG, --bit-depth 8 the default 8-bit one" "status $rc, $(head -n 1 "$T/err")"; fi
run -W 64 -H 48 --bit-depth 16 --linear -o "$d/dl.png" && run -W 64 -H 48 --bit-depth 16 -o "$d/ds.png" examples/scenes/tir.scene
if [ $rc -eq 0 ] && cmp -s "$d/d.png" "$d/dl.png" && is_png "$d/ds.png" 64 48 16; then
    pass "--bit-depth 16 is linear: with --linear the same file, and an sRGB scene is written linear"
else fail "--bit-depth 16 is linear: with --linear the same file, and an sRGB scene is written linear" "status $rc"; fi
run -W 32 -H 24 --frames 3 -o "$d/f%03d.png" && run -W 32 -H 24 --frames 3 -o "$d/f%03d.ppm"
if [ $rc -eq 0 ] && is_png "$d/f000.png" 32 24 8 && is_png "$d/f002.png" 32 24 8 && differ "$d/f000.png" "$d/f001.png"; then
    pass "--frames 3 -o f%03d.png writes f000.png f001.png f002.png as PNG, each its frame"
else fail "--frames 3 -o f%03d.png writes f000.png f001.png f002.png as PNG, each its frame" "status $rc"; fi
run -W 20 -H 10 --crop 3,2,5,4 -o "$d/t.png"
if [ $rc -eq 0 ] && is_png "$d/t.png" 5 4 8 && tr '\000' = <"$d/t.png" | grep -q 'tEXtraytrace=crop 3 2 of 20 10'; then
    pass "a --crop tile's PNG records its place: tEXt raytrace, crop 3 2 of 20 10"
else fail "a --crop tile's PNG records its place: tEXt raytrace, crop 3 2 of 20 10" "status $rc"; fi
if only_files "$d" x.png U.PnG y.img o.png l.png s.png d.png e.png dl.png ds.png f000.png f001.png f002.png \
    f000.ppm f001.ppm f002.ppm t.png; then
    pass "no temporary files are left by the PNG writes"
else fail "no temporary files are left by the PNG writes" "$(ls -A "$d" | tr '\n' ' ')"; fi

# --- stats --------------------------------------------------------------------

fresh stats
run -W 64 -H 48 --stats -o "$d/s.ppm"
if [ $rc -eq 0 ] && has_line primary_rays 3072 && has_line frames 1; then
    pass "--stats counts 64 x 48 primary rays"
else fail "--stats counts 64 x 48 primary rays" "$(tr '\n' ' ' <"$T/out")"; fi
missing=
for k in shadow_rays reflected_rays refracted_rays total_rays sphere_tests sphere_hits plane_tests \
    plane_hits cylinder_tests cylinder_hits nodes_visited shadow_skipped_facing shadow_skipped_dark \
    shadow_skipped_material deepest_recursion cutoff_branches render_seconds rays_per_second; do
    grep -q "^$k: [0-9][0-9.]*\$" "$T/out" || missing="$missing $k"
done
if [ -z "$missing" ]; then pass "--stats prints every counter as name: number"
else fail "--stats prints every counter as name: number" "missing$missing"; fi
if [ ! -s "$T/err" ]; then pass "--stats prints nothing on stderr"; else fail "--stats prints nothing on stderr"; fi
run -W 64 -H 48 --spp 4 --frames 2 --stats -q -o "$d/t%d.ppm"
if [ $rc -eq 0 ] && has_line primary_rays 24576 && has_line frames 2; then
    pass "--stats sums the frames of a run (2 x 64 x 48 x 4 primary rays)"
else fail "--stats sums the frames of a run" "$(tr '\n' ' ' <"$T/out")"; fi

# --- compare ------------------------------------------------------------------

fresh compare
run -W 64 -H 48 --frames 2 -o "$d/c%d.ppm"
run -W 32 -H 48 -o "$d/small.ppm"
run compare "$d/c0.ppm" "$d/c0.ppm"
if [ $rc -eq 0 ] && has_line rmse 0 && has_line psnr inf && has_line max_abs 0 && has_line differing 0 &&
    has_line differing_8bit 0 && has_line pixels 3072; then
    pass "compare of an image with itself gives rmse: 0"
else fail "compare of an image with itself gives rmse: 0" "$(tr '\n' ' ' <"$T/out")"; fi
run compare "$d/c0.ppm" "$d/c1.ppm"
if [ $rc -eq 0 ] && grep -q '^rmse: 0\.[0-9]' "$T/out" && ! has_line differing 0; then
    pass "compare of two different frames exits 0 with rmse > 0"
else fail "compare of two different frames exits 0 with rmse > 0" "status $rc"; fi
run compare "$d/c0.ppm" "$d/small.ppm"
if [ $rc -eq 2 ] && grep -q "small.ppm" "$T/err"; then pass "compare of different sizes exits 2 naming the file"
else fail "compare of different sizes exits 2 naming the file" "status $rc"; fi
run compare "$d/c0.ppm" "$d/missing.ppm"
if [ $rc -eq 2 ] && grep -q "missing.ppm" "$T/err"; then pass "compare of a missing file exits 2 naming it"
else fail "compare of a missing file exits 2 naming it" "status $rc"; fi
run compare examples/scenes/seed.scene "$d/c0.ppm"
if [ $rc -eq 2 ] && grep -q "seed.scene" "$T/err"; then pass "compare of a non-image exits 2 naming it"
else fail "compare of a non-image exits 2 naming it" "status $rc"; fi
run compare "$d/c0.ppm"
if [ $rc -eq 2 ]; then pass "compare with one image is a usage error"; else fail "compare with one image is a usage error"; fi

# --- compare: NaN and infinity ----------------------------------------------------

fresh nonfinite
# 1 x 1 little-endian PFMs: (NaN, 1, 1), (1, 1, 1) and (1, 1, +inf)
printf 'PF\n1 1\n-1.0\n\000\000\300\177\000\000\200\077\000\000\200\077' >"$d/nan.pfm"
printf 'PF\n1 1\n-1.0\n\000\000\200\077\000\000\200\077\000\000\200\077' >"$d/one.pfm"
printf 'PF\n1 1\n-1.0\n\000\000\200\077\000\000\200\077\000\000\200\177' >"$d/inf.pfm"
run compare "$d/nan.pfm" "$d/one.pfm"
if [ $rc -eq 1 ] && has_line nonfinite_a 1 && has_line nonfinite_b 0 && has_line rmse inf &&
    has_line psnr -inf && grep -q "nan.pfm holds 1 NaN or infinite sample" "$T/err"; then
    pass "compare of an image holding NaN exits 1, counts it and gives psnr -inf"
else fail "compare of an image holding NaN exits 1, counts it and gives psnr -inf" "status $rc, $(tr '\n' ' ' <"$T/out")"; fi
run compare "$d/nan.pfm" "$d/nan.pfm"
if [ $rc -eq 1 ] && ! grep -q 'psnr: inf' "$T/out" && ! grep -qi 'nan' "$T/out"; then
    pass "an image holding NaN does not match itself (no psnr: inf, no nan printed)"
else fail "an image holding NaN does not match itself" "status $rc, $(tr '\n' ' ' <"$T/out")"; fi
run compare "$d/one.pfm" "$d/inf.pfm"
if [ $rc -eq 1 ] && has_line nonfinite_b 1 && has_line max_abs inf && grep -q "inf.pfm holds 1" "$T/err"; then
    pass "compare against an image holding +inf exits 1 naming it"
else fail "compare against an image holding +inf exits 1 naming it" "status $rc"; fi
run compare "$d/one.pfm" "$d/one.pfm"
if [ $rc -eq 0 ] && has_line psnr inf && has_line nonfinite_a 0 && has_line nonfinite_b 0; then
    pass "finite images compare as before, with nonfinite_a: 0 and nonfinite_b: 0"
else fail "finite images compare as before" "status $rc"; fi

# --- input limits --------------------------------------------------------------

if command -v timeout >/dev/null 2>&1; then limit() { timeout 20 "$@"; }; else limit() { "$@"; }; fi
if posix_only "compare against /dev/zero and /dev/stdin" "device files"; then :; else
limit $RUN "$CLI" compare "$d/one.pfm" /dev/zero >"$T/out" 2>"$T/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "/dev/zero" "$T/err"; then pass "compare against /dev/zero exits 2 at once"
else fail "compare against /dev/zero exits 2 at once" "status $rc, $(head -n 1 "$T/err")"; fi
# an endless input that starts like a P3 image stops at the limit
{ printf 'P3\n'; yes ''; } 2>/dev/null | limit $RUN "$CLI" compare --max-input 1M /dev/stdin "$d/one.pfm" \
    >"$T/out" 2>"$T/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "/dev/stdin: larger than the input limit of 1048576 bytes (--max-input)" "$T/err"; then
    pass "an endless P3 stream stops at --max-input 1M with exit 2"
else fail "an endless P3 stream stops at --max-input 1M with exit 2" "status $rc, $(head -n 1 "$T/err")"; fi
fi
size=$(wc -c <"$d/one.pfm" | tr -d ' ')
run compare --max-input "$size" "$d/one.pfm" "$d/one.pfm"
run2=$rc
run compare --max-input $((size - 1)) "$d/one.pfm" "$d/one.pfm"
if [ $run2 -eq 0 ] && [ $rc -eq 2 ] && grep -q "limit of $((size - 1)) bytes" "$T/err"; then
    pass "--max-input N reads a file of N bytes and refuses one of N + 1"
else fail "--max-input N reads a file of N bytes and refuses one of N + 1" "status $run2, $rc"; fi
run compare --max-input=1k "$d/one.pfm" "$d/one.pfm"
run2=$rc
run compare --max-input 2G "$d/one.pfm" "$d/one.pfm"
if [ $run2 -eq 0 ] && [ $rc -eq 0 ]; then pass "--max-input takes K and G suffixes"
else fail "--max-input takes K and G suffixes" "status $run2, $rc"; fi

# a scene file without end stops at the limit, leaving no output
rm -f "$T/endless.ppm"
if posix_only "a scene of /dev/zero stops at --max-input 1M" "device files"; then :; else
limit $RUN "$CLI" --max-input 1M -o "$T/endless.ppm" /dev/zero >"$T/out" 2>"$T/err"
rc=$?
if [ $rc -eq 2 ] && grep -q "/dev/zero: larger than the input limit of 1048576 bytes (--max-input)" "$T/err" &&
    [ ! -e "$T/endless.ppm" ]; then
    pass "a scene of /dev/zero stops at --max-input 1M with exit 2 and no output"
else fail "a scene of /dev/zero stops at --max-input 1M with exit 2 and no output" "status $rc, $(head -n 1 "$T/err")"; fi
fi

# --- messages escape what they echo ------------------------------------------------

ESC=$(printf '\033')
# an invalid UTF-8 byte and how it is shown; a Windows command line is
# UTF-16, which cannot hold one (Wine passes U+FFFD)
if [ -n "$windows" ]; then XFF= XFF_SHOWN=; else XFF=$(printf '\377') XFF_SHOWN='\xFF'; fi
run -W "$(printf 'a\033[31mb')${XFF}c"
if [ $rc -eq 2 ] && grep -qF "found 'a\\x1B[31mb${XFF_SHOWN}c'" "$T/err" && ! grep -q "$ESC" "$T/err"; then
    pass "an option value's ESC and invalid UTF-8 byte are shown as \\xHH"
else fail "an option value's ESC and invalid UTF-8 byte are shown as \\xHH" "$(od -c "$T/err" | head -n 3)"; fi
run "$T/$(printf 'x\033]0;y')$XFF"
if [ $rc -eq 2 ] && grep -qF "x\\x1B]0;y${XFF_SHOWN}: " "$T/err" && ! grep -q "$ESC" "$T/err"; then
    pass "a scene path's control and invalid bytes are escaped in its error"
else fail "a scene path's control and invalid bytes are escaped in its error" "$(od -c "$T/err" | head -n 3)"; fi
if posix_only "a scene error names the file with its ESC escaped" "a control character in a file name"; then :; else
bad=$d/$(printf 'bad\033[1mx.scene')
cp tests/scenes/bad/radius_zero.scene "$bad"
run "$bad" -o "$d/out.ppm"
if [ $rc -eq 2 ] && grep -qF "bad\x1B[1mx.scene:5:31: radius must be > 0" "$T/err" && ! grep -q "$ESC" "$T/err"; then
    pass "a scene error names the file with its ESC escaped"
else fail "a scene error names the file with its ESC escaped" "$(od -c "$T/err" | head -n 3)"; fi
rm -f "$bad"
fi
run compare "$d/$(printf '\033[2J\303\251')" "$d/one.pfm"
if [ $rc -eq 2 ] && grep -qF "\\x1B[2J$(printf '\303\251'): " "$T/err" && ! grep -q "$ESC" "$T/err"; then
    pass "compare escapes a path's ESC and keeps its valid UTF-8"
else fail "compare escapes a path's ESC and keeps its valid UTF-8" "$(od -c "$T/err" | head -n 3)"; fi
run --bogus"$(printf '\033')"
if [ $rc -eq 2 ] && grep -qF "unknown option '--bogus\\x1B'" "$T/err"; then pass "an unknown option is escaped"
else fail "an unknown option is escaped" "$(head -n 1 "$T/err")"; fi

# --- a full stdout -----------------------------------------------------------------

if [ -w /dev/full ]; then
    for args in --help --version "compare $d/one.pfm $d/one.pfm"; do
        # shellcheck disable=SC2086 # args is split on purpose
        $RUN "$CLI" $args >/dev/full 2>"$T/err"
        rc=$?
        if [ $rc -eq 1 ] && grep -q "writing to stdout: No space left on device" "$T/err"; then
            pass "$args > /dev/full exits 1 saying why"
        else fail "$args > /dev/full exits 1 saying why" "status $rc, $(head -n 1 "$T/err")"; fi
    done
else
    skip "output to /dev/full" "no /dev/full here"
fi

# --- meshes: faces with no area are dropped, and said so ------------------------
run -W 8 -H 6 -o "$T/dropped.ppm" tests/scenes/mesh_dropped.scene
if [ $rc -eq 0 ] && grep -qx "raytrace-cli: tests/scenes/mesh_dropped.scene: 1 mesh face with no area dropped" "$T/err"; then
    pass "a mesh face with no area is dropped and counted on stderr"
else fail "a mesh face with no area is dropped and counted on stderr" "rc $rc: $(cat "$T/err")"; fi
run -q -W 8 -H 6 -o "$T/dropped.ppm" tests/scenes/mesh_dropped.scene
if [ $rc -eq 0 ] && [ ! -s "$T/err" ]; then pass "-q keeps the dropped-face count quiet"
else fail "-q keeps the dropped-face count quiet" "rc $rc: $(cat "$T/err")"; fi

# --- broken scenes --------------------------------------------------------------

nbad=0
CR=$(printf '\r')
for f in tests/scenes/bad/*.scene; do
    [ -f "$f" ] || continue
    nbad=$((nbad + 1))
    name=${f##*/}
    name=${name%.scene}
    IFS= read -r expect <"$f"
    expect=${expect%"$CR"}
    case $expect in "# expect: "*) expect=${expect#"# expect: "} ;; *) expect= ;; esac
    loc=${expect%%: *}
    msg=${expect#*: }
    line=${loc%%:*}
    col=${loc#*:}
    # rt_error_format leaves out a line or column of 0
    if [ "$line" = 0 ]; then prefix="$f: "
    elif [ "$col" = 0 ]; then prefix="$f:$line: "
    else prefix="$f:$line:$col: "; fi
    d=$T/bad
    mkdir -p "$d"
    run "$f" -o "$d/out.ppm"
    why=
    [ -n "$expect" ] || why="$why no '# expect:' first line;"
    [ $rc -eq 2 ] || why="$why status $rc;"
    P=$prefix S=$msg awk 'index($0, ENVIRON["P"]) == 1 && index($0, ENVIRON["S"]) > 0 { found = 1 }
        END { exit !found }' "$T/err" || why="$why stderr '$(head -n 1 "$T/err")' does not start '$prefix' with '$msg';"
    is_empty_dir "$d" || { why="$why left $(ls -A "$d" | tr '\n' ' ');"; rm -rf "$d"; }
    if [ -z "$why" ]; then pass "broken scene $name: exit 2, $prefix$msg, no output"
    else fail "broken scene $name" "$why"; fi
done
if [ $nbad -gt 0 ]; then pass "found $nbad broken scenes in tests/scenes/bad"
else fail "found broken scenes in tests/scenes/bad" "none"; fi

# --- bad arguments ------------------------------------------------------------

# usage ARGS...: exit 2, a message, and nothing written to $T/args
mkdir -p "$T/args"
usage() {
    is_empty_dir "$T/args" || { rm -rf "$T/args" && mkdir -p "$T/args"; }
    run -W 16 -H 12 -o "$T/args/out.ppm" "$@"
    if [ $rc -eq 2 ] && [ -s "$T/err" ] && is_empty_dir "$T/args"; then pass "usage error, exit 2, no output: $*"
    else fail "usage error, exit 2, no output: $*" "status $rc, $(head -n 1 "$T/err")"; fi
}
usage -W 0
usage -W -5
usage --height 0
usage -H -1
usage --spp 0
usage -o "$T/args/out.gif"
usage -o "$T/args/OUT.Jpg"
usage --frames 2 -o "$T/args/f%d.exr"
usage --seed -1
usage --seed 4294967296
usage --seed 12x
usage --depth -1
usage --depth 65
usage --frames 0
usage --frames -2
usage -W abc
usage -W 12x
usage --spp ''
usage --dt 1x
usage --dt nan
usage --dt inf
usage -W 99999999999999999999
usage -W 65536 -H 65536
usage --fresnel fast
usage --aa best
usage --aa-depth 9
usage --aa-threshold -1
usage --cutoff 2
usage --cutoff -0.1
usage --format gif
usage --bit-depth 16
usage --bit-depth 8 -o "$T/args/out.pfm"
usage --bit-depth 12 -o "$T/args/out.png"
usage --bit-depth 16 --srgb -o "$T/args/out.png"
usage --bit-depth 16 --format ppm -o "$T/args/out.png"
usage --max-input 0
usage --max-input 12X
usage --max-input 1.5M
usage --max-input ''
usage --max-input -1
usage --max-input 99999999999999999999999
usage --bogus
usage -x
usage --stats=yes
usage --frames 2
usage -o "$T/args/a%d%d.ppm" --frames 2
usage -o "$T/args/a%s.ppm" --frames 2
usage -o "$T/args/a%.2d.ppm" --frames 2
usage -o "$T/args/a%-3d.ppm" --frames 2
usage -o "$T/args/a%" --frames 2
usage -o ''
usage -o "$T/args/"
usage -o "$T/args/no/such/dir/x.ppm"
usage -o "$T/missing-dir/x.ppm"
usage -o "$T/args/d%d/x.ppm" --frames 2
usage "$T"
usage "$T/no-such.scene"
usage examples/scenes/seed.scene examples/scenes/seed.scene
usage --width
usage -o

fresh unreadable
cp examples/scenes/seed.scene "$d/u.scene" && chmod 000 "$d/u.scene"
if [ -r "$d/u.scene" ]; then
    skip "an unreadable scene file is a usage error" "running as root, the file stays readable"
else
    usage "$d/u.scene"
fi
chmod 644 "$d/u.scene"

fresh same
cp examples/scenes/seed.scene "$d/s.scene"
outs="$d/s.scene $d/./s.scene"
if ln "$d/s.scene" "$d/link.ppm" 2>/dev/null; then outs="$outs $d/link.ppm"
else skip "refuses to write over the scene file through a hard link" "no hard links here"; fi
for out in $outs; do
    run "$d/s.scene" -W 16 -H 12 -o "$out"
    if [ $rc -eq 2 ] && cmp -s "$d/s.scene" examples/scenes/seed.scene && grep -q "scene" "$T/err" &&
        [ "$(ls -A "$d" | grep -c tmp)" -eq 0 ]; then
        pass "refuses to write over the scene file it reads: -o $out"
    else fail "refuses to write over the scene file it reads: -o $out" "status $rc, $(head -n 1 "$T/err")"; fi
done

# --- help and version -----------------------------------------------------------

run --help
if [ $rc -eq 0 ] && grep -q -- '--output' "$T/out" && grep -q -- '--frames' "$T/out" &&
    grep -q 'Exit status' "$T/out"; then
    pass "--help exits 0 and lists the options"
else fail "--help exits 0 and lists the options" "status $rc"; fi
run -h
if [ $rc -eq 0 ] && grep -q -- '--output' "$T/out"; then pass "-h prints the help"
else fail "-h prints the help" "status $rc"; fi
version=$(sh tools/version.sh)
run --version
if [ $rc -eq 0 ] && grep -q "^raytrace-cli $version (library $version, rt_real = \(double\|float\))$" "$T/out"; then
    pass "--version exits 0 and prints $version, the library's version and the precision"
else fail "--version exits 0 and prints $version, the library's version and the precision" "status $rc, $(cat "$T/out")"; fi

# --- the output path: nothing of the user's is lost ---------------------------

# size_p6 W H: the byte size of a W x H binary PPM with maxval 255
size_p6() { hdr="P6
$1 $2
255
"; echo $((${#hdr} + $1 * $2 * 3)); }

fresh outpath
# a character device is written, never replaced (a private one: never /dev/null);
# on Windows, the null device NUL
if [ -n "$windows" ]; then
    run -W 8 -H 6 --stats -o NUL
    if [ $rc -eq 0 ] && has_line primary_rays 48 && is_empty_dir "$d"; then
        pass "-o NUL writes to the null device, no file made"
    else fail "-o NUL writes to the null device, no file made" "status $rc, $(head -n 1 "$T/err")"; fi
elif mknod "$d/nul" c 1 3 2>/dev/null; then
    run -W 8 -H 6 --stats -o "$d/nul"
    if [ $rc -eq 0 ] && [ -c "$d/nul" ] && only_files "$d" nul; then
        pass "-o a character device writes to it and leaves it a device"
    else fail "-o a character device writes to it and leaves it a device" "status $rc, $(ls -l "$d/nul")"; fi
    rm -f "$d/nul"
else skip "-o a character device writes to it and leaves it a device" "mknod not permitted"; fi

# a FIFO is written, never replaced: its reader gets the whole image
if posix_only "-o a FIFO writes the image to its reader" "FIFOs"; then :
elif mkfifo "$d/f.ppm" 2>/dev/null; then
    cat "$d/f.ppm" >"$T/fifo.got" &
    reader=$!
    run -W 8 -H 6 -o "$d/f.ppm"
    # if the CLI never wrote, the reader still waits for a writer: be one
    [ $rc -eq 0 ] || : >"$d/f.ppm"
    wait $reader
    if [ $rc -eq 0 ] && [ -p "$d/f.ppm" ] && is_p6 "$T/fifo.got" 8 6 && only_files "$d" f.ppm; then
        pass "-o a FIFO writes the image to its reader and leaves the FIFO"
    else fail "-o a FIFO writes the image to its reader and leaves the FIFO" "status $rc"; fi
    rm -f "$d/f.ppm"
else skip "-o a FIFO writes the image to its reader and leaves the FIFO" "mkfifo failed"; fi

# -o - writes to standard output; several frames one after another
$RUN "$CLI" -W 8 -H 6 -o - >"$T/stdout.ppm" 2>"$T/err"
rc=$?
if [ $rc -eq 0 ] && is_p6 "$T/stdout.ppm" 8 6; then pass "-o - writes the image to standard output"
else fail "-o - writes the image to standard output" "status $rc"; fi
$RUN "$CLI" -W 8 -H 6 --frames 3 -o - >"$T/stdout3.ppm" 2>"$T/err"
rc=$?
one=$(size_p6 8 6)
if [ $rc -eq 0 ] && [ "$(wc -c <"$T/stdout3.ppm" | tr -d ' ')" -eq $((3 * one)) ] &&
    [ "$(dd if="$T/stdout3.ppm" bs="$one" skip=2 count=1 2>/dev/null | head -c 3 | od -An -c | tr -d ' ')" = 'P6\n' ]; then
    pass "--frames 3 -o - writes three PPMs one after another to standard output"
else fail "--frames 3 -o - writes three PPMs one after another to standard output" "status $rc"; fi

# -o /dev/stdout into a pipe writes the pipe and leaves the link alone
if posix_only "-o /dev/stdout into a pipe writes the image" "device files"; then :
elif [ -L /dev/stdout ]; then
    { $RUN "$CLI" -W 8 -H 6 -o /dev/stdout 2>"$T/err"; echo $? >"$T/devstdout.rc"; } | cat >"$T/devstdout.ppm"
    if [ "$(cat "$T/devstdout.rc")" -eq 0 ] && is_p6 "$T/devstdout.ppm" 8 6 && [ -L /dev/stdout ]; then
        pass "-o /dev/stdout into a pipe writes the image and leaves /dev/stdout a symlink"
    else fail "-o /dev/stdout into a pipe writes the image and leaves /dev/stdout a symlink" "$(cat "$T/err")"; fi
else skip "-o /dev/stdout into a pipe writes the image" "/dev/stdout is not a symlink here"; fi

# a symlink is followed: the file it names is replaced, the link stays a link
fresh symlink
if posix_only "-o a symlink replaces the file it names and keeps the link" "symbolic links"; then :; else
mkdir "$d/real"
printf 'old\n' >"$d/real/img.ppm"
ln -s real/img.ppm "$d/link.ppm"
run -W 8 -H 6 -o "$d/link.ppm"
if [ $rc -eq 0 ] && [ -L "$d/link.ppm" ] && [ "$(readlink "$d/link.ppm")" = real/img.ppm ] &&
    is_p6 "$d/real/img.ppm" 8 6 && only_files "$d/real" img.ppm; then
    pass "-o a symlink replaces the file it names and keeps the link"
else fail "-o a symlink replaces the file it names and keeps the link" "status $rc, $(ls -lA "$d" "$d/real" | tr '\n' ' ')"; fi
ln -s real/new.ppm "$d/dangling.ppm"
run -W 8 -H 6 -o "$d/dangling.ppm"
if [ $rc -eq 0 ] && [ -L "$d/dangling.ppm" ] && is_p6 "$d/real/new.ppm" 8 6; then
    pass "-o a dangling symlink creates the file it names and keeps the link"
else fail "-o a dangling symlink creates the file it names and keeps the link" "status $rc"; fi
fi

# permission bits are kept; a write-protected file is refused before rendering
fresh perms
if posix_only "an existing output keeps its permission bits" "permission bits"; then :; else
printf 'old\n' >"$d/private.ppm" && chmod 600 "$d/private.ppm"
printf 'old\n' >"$d/shared.ppm" && chmod 640 "$d/shared.ppm"
run -W 8 -H 6 -o "$d/private.ppm" && run -W 8 -H 6 -o "$d/shared.ppm"
if [ $rc -eq 0 ] && [ "$(stat -c %a "$d/private.ppm")" = 600 ] && [ "$(stat -c %a "$d/shared.ppm")" = 640 ] &&
    is_p6 "$d/private.ppm" 8 6; then
    pass "an existing output keeps its permission bits (0600 and 0640)"
else fail "an existing output keeps its permission bits (0600 and 0640)" "$(stat -c %a "$d/private.ppm" "$d/shared.ppm" | tr '\n' ' ')"; fi
rm -f "$d/private.ppm" "$d/shared.ppm"
fi
# (on Windows, a file without write permission is a read-only file)
printf 'keep\n' >"$d/ro.ppm" && chmod 444 "$d/ro.ppm"
run -W 4000 -H 4000 -o "$d/ro.ppm"
if [ $rc -eq 2 ] && [ "$(cat "$d/ro.ppm")" = keep ] && [ "$(stat -c %a "$d/ro.ppm")" = 444 ] &&
    grep -q 'write-protected' "$T/err" && only_files "$d" ro.ppm; then
    pass "a 0444 output is refused (exit 2) before rendering, and left as it was"
else fail "a 0444 output is refused (exit 2) before rendering, and left as it was" "status $rc, $(cat "$T/err")"; fi

# a UTF-8 name from the command line is the file's name, for the scene and
# the output (on Windows, where the C runtime's arguments are in the ANSI
# code page, the CLI reads its command line as UTF-16)
fresh utf8
uname=$(printf '\303\274nic\303\266de \342\234\223')
cp examples/scenes/seed.scene "$d/$uname.scene"
run "$d/$uname.scene" -W 8 -H 6 -o "$d/$uname.ppm"
run2=$rc
run examples/scenes/seed.scene -W 8 -H 6 -o "$d/plain.ppm"
if [ $run2 -eq 0 ] && [ $rc -eq 0 ] && cmp -s "$d/$uname.ppm" "$d/plain.ppm" &&
    only_files "$d" "$uname.scene" "$uname.ppm" plain.ppm; then
    pass "a UTF-8 scene name and output name are the files' names"
else fail "a UTF-8 scene name and output name are the files' names" "status $run2, $(head -n 1 "$T/err"), $(ls -A "$d" | tr '\n' ' ')"; fi

# a name too long for its directory is refused before rendering
long=$(printf '%0256d' 0)
run -W 4000 -H 4000 -o "$d/$long.ppm"
if [ $rc -eq 2 ] && grep -q 'too long' "$T/err"; then pass "a 256-byte file name is refused (exit 2) before rendering"
else fail "a 256-byte file name is refused (exit 2) before rendering" "status $rc, $(cat "$T/err")"; fi

# an output path is shown escaped in its error message (on Windows a control
# character makes it a name that cannot be)
run -W 8 -H 6 -o "$(printf '%s/no-such-\033[31m' "$d")$XFF/x.ppm"
if [ -n "$windows" ]; then why='cannot be examined'; else why='is in a directory that does not exist'; fi
if [ $rc -eq 2 ] && grep -qF "no-such-\\x1B[31m$XFF_SHOWN/x.ppm: $why" "$T/err" &&
    ! grep -q "$(printf '\033')" "$T/err"; then
    pass "an output path with an escape sequence and invalid UTF-8 is shown escaped"
else fail "an output path with an escape sequence and invalid UTF-8 is shown escaped" "$(cat "$T/err")"; fi

# another user's file in a sticky directory cannot be replaced: refused first
if posix_only "another user's file in a sticky directory is refused" "users"; then :
elif [ "$(id -u)" -eq 0 ] && command -v setpriv >/dev/null 2>&1; then
    fresh sticky
    chmod 1777 "$d"
    printf 'root\n' >"$d/theirs.ppm" && chmod 666 "$d/theirs.ppm"
    setpriv --reuid=65534 --regid=65534 --clear-groups $RUN "$CLI_ABS" -W 4000 -H 4000 -o "$d/theirs.ppm" \
        >"$T/out" 2>"$T/err"
    rc=$?
    if [ $rc -eq 2 ] && grep -q 'sticky' "$T/err" && [ "$(cat "$d/theirs.ppm")" = root ] && only_files "$d" theirs.ppm; then
        pass "another user's file in a sticky directory is refused (exit 2) before rendering"
    else fail "another user's file in a sticky directory is refused (exit 2) before rendering" "status $rc, $(cat "$T/err")"; fi
else skip "another user's file in a sticky directory is refused before rendering" "needs root and setpriv"; fi

# two writers of one path always leave one complete image (30 pairs)
fresh race
bad=0
i=0
while [ $i -lt 30 ]; do
    $RUN "$CLI" -W 24 -H 16 -o "$d/same.ppm" 2>/dev/null &
    a=$!
    $RUN "$CLI" -W 24 -H 16 --spp 4 -o "$d/same.ppm" 2>/dev/null &
    b=$!
    wait $a; ra=$?
    wait $b; rb=$?
    if [ $ra -ne 0 ] || [ $rb -ne 0 ] || ! is_p6 "$d/same.ppm" 24 16 || ! only_files "$d" same.ppm; then bad=$((bad + 1)); fi
    rm -f "$d/same.ppm"
    i=$((i + 1))
done
if [ $bad -eq 0 ]; then pass "30 pairs of concurrent writers of one path each leave one complete image"
else fail "30 pairs of concurrent writers of one path each leave one complete image" "$bad of 30 pairs failed"; fi

# --- interrupting: every run ends promptly on a signal -----------------------

# now_ms: milliseconds since the epoch (GNU date)
now_ms() { echo $(($(date +%s%N) / 1000000)); }

# settle: seconds a run is given to start before it is sent a signal (Wine
# takes a while to start a program; a signal before the program's handlers
# are in place would end it with Wine's own status)
if [ -n "$windows" ]; then settle=1.5; else settle=0.5; fi

# stops SIG STATUS MS NAME ARGS...: a run of ARGS (writing into $d), sent SIG
# after $settle s, dies of it (shell status STATUS) within MS milliseconds of the
# signal, and leaves in $d only complete 64x48 frames (none for a single
# frame) and no temporary file; a watchdog kills it after 30 s
stops() {
    sig=$1 want=$2 limit=$3 name=$4
    shift 4
    rm -rf "$d" && mkdir -p "$d"
    $RUN "$CLI" "$@" >/dev/null 2>"$T/stop.err" &
    pid=$!
    sleep $settle
    t0=$(now_ms)
    kill -"$sig" $pid
    (i=0
     while [ $i -lt 30 ] && kill -0 $pid 2>/dev/null; do sleep 1; i=$((i + 1)); done
     if kill -0 $pid 2>/dev/null; then kill -KILL $pid; fi) >/dev/null 2>&1 &
    { wait $pid; } 2>/dev/null
    rc=$?
    ms=$(($(now_ms) - t0))
    partial=0
    for f in "$d"/*; do
        [ -e "$f" ] || continue
        is_p6 "$f" 64 48 || partial=$((partial + 1))
    done
    if [ $rc -eq "$want" ] && [ $ms -le "$limit" ] && [ $partial -eq 0 ]; then
        pass "SIG$sig stops $name within ${limit} ms (status $rc after $ms ms, nothing partial left)"
    else fail "SIG$sig stops $name within ${limit} ms" "status $rc after $ms ms, $partial partial: $(ls -A "$d" | head -c 200)"; fi
}

# Windows: SIGINT is Ctrl-C (Wine turns the signal into it), whose default
# action exits with status 3; another process cannot send a SIGTERM there,
# so those runs are stopped with Ctrl-C instead
fresh stop
if [ -n "$windows" ]; then int_status=3; else int_status=130; fi
# term STATUS ARGS...: stops TERM STATUS ARGS..., on Windows stops INT 3 ARGS...
term() {
    if [ -n "$windows" ]; then
        shift
        stops INT $int_status "$@"
    else stops TERM "$@"; fi
}
stops INT $int_status 1000 "a 2000 x 2000 render at 16 spp" -W 2000 -H 2000 --spp 16 -o "$d/big.ppm"
term 143 1000 "a 2000 x 2000 render at 16 spp" -W 2000 -H 2000 --spp 16 -o "$d/big.ppm"
stops INT $int_status 1000 "a 65536 x 2 image at 65536 spp" -W 65536 -H 2 --spp 65536 -o "$d/wide.ppm"
term 143 1000 "a billion frames" -W 64 -H 48 --frames 1000000000 -o "$d/f%d.ppm"
rm -f "$T/unread.ppm"
if posix_only "SIGINT stops a run waiting for a reader of its FIFO" "FIFOs"; then :
elif mkfifo "$T/unread.ppm" 2>/dev/null; then
    stops INT 130 1000 "a run waiting for a reader of its FIFO" -W 8 -H 6 -o "$T/unread.ppm"
    rm -f "$T/unread.ppm"
fi
nested=$T/nested.scene
{
    echo "camera eye 0 0 100 lookat 0 0 0 up 0 1 0 fov 1"
    echo "light directional direction 0 0 1 radiance 1 1 1"
    echo "material glass refractive n 1.5"
    i=1
    while [ $i -le 40 ]; do echo "sphere center 0 0 0 radius $i material glass"; i=$((i + 1)); done
} >"$nested"
term 143 1000 "40 nested glass spheres at --cutoff 0 --depth 64 (2^64 branches a pixel)" \
    "$nested" -W 1 -H 1 --cutoff 0 --depth 64 -o "$d/nested.ppm"
# (under Wine, which reads more slowly, still loading after $settle s)
big=$T/big.scene
if [ -n "$windows" ]; then nbig=2000000; else nbig=600000; fi
awk -v n=$nbig 'BEGIN { print "camera eye 0 0 -5 lookat 0 0 0 up 0 1 0 fov 60";
             print "material m rough kd 0.5 0.5 0.5 ks 0 0 0 shininess 1";
             for (i = 0; i < n; i++) printf "sphere center %d %d %d radius 0.4 material m\n", i % 100, int(i / 100) % 100, int(i / 10000) }' >"$big"
term 143 1000 "reading and committing $nbig spheres" "$big" -W 8 -H 6 -o "$d/big.ppm"

# a scene read from a pipe that stays open and silent: the read is
# interrupted, not restarted
rm -rf "$d" && mkdir -p "$d" && mkfifo "$d/scene.fifo"
(sleep 20 >"$d/scene.fifo") &
holder=$!
$RUN "$CLI" -q -o "$d/x.ppm" - <"$d/scene.fifo" >/dev/null 2>"$T/stop.err" &
pid=$!
sleep $settle
t0=$(now_ms)
kill -INT $pid
{ wait $pid; } 2>/dev/null
rc=$?
ms=$(($(now_ms) - t0))
kill $holder 2>/dev/null
wait $holder 2>/dev/null
if [ $rc -eq $int_status ] && [ $ms -le 1000 ] && [ ! -e "$d/x.ppm" ]; then
    pass "SIGINT stops a run reading its scene from a silent pipe within 1000 ms (status $rc after $ms ms)"
else fail "SIGINT stops a run reading its scene from a silent pipe within 1000 ms" "status $rc after $ms ms, $(cat "$T/stop.err")"; fi
rm -f "$big"

# nohup: an ignored SIGHUP stays ignored and the run completes. The output is
# a FIFO with no reader yet, so the CLI is surely still running (waiting to
# open it) when the SIGHUP comes; then a reader takes the image.
fresh nohup
if posix_only "an ignored SIGHUP (nohup) stays ignored" "SIGHUP"; then :
elif mkfifo "$d/n.ppm" 2>/dev/null; then
    (trap '' HUP; exec $RUN "$CLI_ABS" -W 8 -H 6 -o "$d/n.ppm" >/dev/null 2>&1) &
    pid=$!
    sleep 0.5
    kill -HUP $pid 2>/dev/null
    limit cat "$d/n.ppm" >"$T/nohup.ppm"
    { wait $pid; } 2>/dev/null
    rc=$?
    if [ $rc -eq 0 ] && is_p6 "$T/nohup.ppm" 8 6; then pass "an ignored SIGHUP (nohup) stays ignored: the run completes"
    else fail "an ignored SIGHUP (nohup) stays ignored: the run completes" "status $rc"; fi
else skip "an ignored SIGHUP (nohup) stays ignored" "mkfifo failed"; fi

# --- example scenes -------------------------------------------------------------

fresh examples
for f in examples/scenes/*.scene; do
    name=$(basename "$f" .scene)
    run "$f" -W 80 -H 60 -o "$d/$name.ppm"
    if [ $rc -eq 0 ] && is_p6 "$d/$name.ppm" 80 60; then pass "example $name renders at 80x60"
    else fail "example $name renders at 80x60" "status $rc, $(head -n 1 "$T/err")"; fi
done

# --- the scene "-": standard input --------------------------------------------

fresh stdin
scene=examples/scenes/point_lights.scene
$RUN "$CLI" -q -W 40 -H 30 -o "$d/file.ppm" "$scene" 2>"$T/err" &&
    $RUN "$CLI" -q -W 40 -H 30 -o "$d/stdin.ppm" - <"$scene" 2>>"$T/err"
if [ $? -eq 0 ] && cmp -s "$d/file.ppm" "$d/stdin.ppm"; then pass "the scene - is read from standard input: the file's bytes"
else fail "the scene - is read from standard input" "$(head -n 2 "$T/err")"; fi
# model files named by a scene on standard input are found from the current
# directory
d_abs=$(cd "$d" && pwd)
(cd examples/scenes && $RUN "$CLI_ABS" -q -W 40 -H 30 -o "$d_abs/mesh_file.ppm" mesh.scene &&
    $RUN "$CLI_ABS" -q -W 40 -H 30 -o "$d_abs/mesh_stdin.ppm" - <mesh.scene) 2>"$T/err"
if [ $? -eq 0 ] && cmp -s "$d/mesh_file.ppm" "$d/mesh_stdin.ppm"; then
    pass "a scene on standard input finds its model files from the current directory"
else fail "a scene on standard input finds its model files from the current directory" "$(head -n 2 "$T/err")"; fi
printf 'material m rough kd 1 1 1 ks 0 0 0 shininess 1\nsphere center 0 0 0 radius -1 material m\n' | $RUN "$CLI" -q -o "$d/bad.ppm" - >"$T/out" 2>"$T/err"
rc=$?
if [ $rc -eq 2 ] && grep -q '^<stdin>:2:' "$T/err" && [ ! -e "$d/bad.ppm" ]; then
    pass "an error in a scene on standard input is <stdin>:LINE:COLUMN, exit 2, no image"
else fail "an error in a scene on standard input is <stdin>:LINE:COLUMN" "status $rc, $(head -n 1 "$T/err")"; fi
head -c 100000 /dev/zero | $RUN "$CLI" -q --max-input 1K -o "$d/big.ppm" - >"$T/out" 2>"$T/err"
rc=$?
if [ $rc -eq 2 ] && grep -q 'input limit' "$T/err"; then pass "--max-input bounds a scene on standard input"
else fail "--max-input bounds a scene on standard input" "status $rc, $(head -n 1 "$T/err")"; fi

summary_print "$passed" "$failed"
[ $failed -eq 0 ]
