#!/bin/sh
# test_png.sh: decoders that are not ours read raytrace-cli's PNG files to
# exactly the pixels it writes to PPM, and the files are about as small as
# netpbm's. Run by `make test` through tests/run.sh (BUILD, RUN as for
# test_cli.sh). Works in $BUILD/png-test; ends with "N passed, M failed".
#
# The seed scene (embedded) at 160 x 120 and every example scene at 80 x 60
# (under an emulator, $RUN set, the seed alone), each rendered to PPM and
# PNG in sRGB and in linear codes, to a 16-bit PNG and to PFM. Each 8-bit
# PNG: pngcheck -v finds no error; Pillow, ImageMagick and ffmpeg decode it
# to the PPM's raster byte for byte; Python's zlib inflates its IDATs to
# the filtered rows' size. Each 16-bit PNG: pngcheck, then ImageMagick
# (-depth 16) and ffmpeg (rgb48be) give round(65535 v) of the PFM's values,
# big-endian. ImageMagick takes gAMA 1 as linear RGB and would convert it
# to sRGB on output, so the linear files are read with -set colorspace sRGB
# (the codes as they are), after checking that it saw gamma 1. Each sRGB
# PNG is at most 1.25 times the size of pnmtopng's file of the same PPM.
# A tile's tEXt chunk reads back through Pillow. A missing decoder is a
# skip, or a failure when CI is set.

cd "$(dirname "$0")/.." || exit 1
# shellcheck source=tests/checks.sh
. tests/checks.sh
BUILD=${BUILD:-build}
CLI=$BUILD/raytrace-cli$EXE
T=$BUILD/png-test
rm -rf "$T" && mkdir -p "$T" || exit 1

# missing NAME WHY: a decoder is not installed
missing() {
    if [ -n "${CI:-}" ]; then fail "$1" "$2 (CI is set: every decoder must be there)"; else skip "$1" "$2"; fi
}

# the tools, found once; empty if absent
PY= # a python3 with Pillow (the distribution's, if the first on PATH has none)
PYZ= # any python3 (zlib and struct are in its standard library)
for p in python3 /usr/bin/python3; do
    command -v "$p" >/dev/null 2>&1 && command -v python3 >/dev/null 2>&1 || continue
    [ -n "$PYZ" ] || PYZ=$p
    if "$p" -c 'import PIL' >/dev/null 2>&1; then PY=$p PYZ=$p; break; fi
done
IM=
for p in magick convert; do
    if command -v "$p" >/dev/null 2>&1 && "$p" -version 2>/dev/null | grep -q ImageMagick; then IM=$p; break; fi
done
have() { command -v "$1" >/dev/null 2>&1; }
IDENTIFY=identify
[ "$IM" = magick ] && IDENTIFY="magick identify"

# render NAME ARGS...: raytrace-cli -q ARGS; false (and a failure) if it fails
render() {
    name=$1
    shift
    # shellcheck disable=SC2086
    if ! $RUN "$CLI" -q "$@" 2>"$T/err"; then
        fail "raytrace-cli -q $* renders" "$(head -n 1 "$T/err")"
        return 1
    fi
}

# raster PPM W H OUT: the samples of a PPM of W x H (8-bit: its last 3WH bytes)
raster() { tail -c $(($2 * $3 * 3)) "$1" >"$4"; }

# same NAME A B: pass if files A and B are equal, else fail with where they differ
same() {
    if cmp -s "$2" "$3"; then pass "$1"; else fail "$1" "$(cmp "$2" "$3" 2>&1 | head -n 1)"; fi
}

pngcheck_ok() { # FILE
    if ! have pngcheck; then missing "pngcheck -v $1 says OK" "no pngcheck"; return; fi
    if pngcheck -v "$1" >"$T/pc" 2>&1 && grep -q '^No errors detected' "$T/pc"; then pass "pngcheck -v $1 says OK"
    else fail "pngcheck -v $1 says OK" "$(tail -n 2 "$T/pc" | tr '\n' ' ')"; fi
}

# zlib_ok FILE ROWBYTES H: Python's zlib inflates the joined IDATs to H rows
# of ROWBYTES and a filter byte each
zlib_ok() {
    if [ -z "$PYZ" ]; then missing "zlib.decompress inflates the IDATs of $1" "no python3"; return; fi
    if "$PYZ" - "$1" "$2" "$3" >"$T/z" 2>&1 <<'EOF'
import struct, sys, zlib
d = open(sys.argv[1], "rb").read()
at, idat = 8, b""
while at < len(d):
    n, = struct.unpack(">I", d[at:at + 4])
    if d[at + 4:at + 8] == b"IDAT":
        idat += d[at + 8:at + 8 + n]
    at += 12 + n
raw = zlib.decompress(idat)
want = (int(sys.argv[2]) + 1) * int(sys.argv[3])
if len(raw) != want:
    sys.exit("%d bytes, expected %d" % (len(raw), want))
EOF
    then pass "zlib.decompress inflates the IDATs of $1 to the rows' size"
    else fail "zlib.decompress inflates the IDATs of $1 to the rows' size" "$(tail -n 1 "$T/z")"; fi
}

# decoders8 PNG PPM W H LINEAR(0/1): every decoder reads PNG to PPM's raster
decoders8() {
    png=$1 ppm=$2 w=$3 h=$4 linear=$5
    raster "$ppm" "$w" "$h" "$T/want.raw"
    pngcheck_ok "$png"
    zlib_ok "$png" $((3 * w)) "$h"
    if [ -z "$PY" ]; then
        missing "Pillow reads $png to the PPM's pixels" "no python3 with PIL (python3-pil)"
    else
        decoded "Pillow reads $png to the PPM's pixels" "$T/want.raw" "$PY" -c 'import sys
from PIL import Image
im = Image.open(sys.argv[1])
if im.mode != "RGB" or im.size != (int(sys.argv[3]), int(sys.argv[4])):
    sys.exit("mode %s, size %s" % (im.mode, im.size))
sys.stdout.buffer.write(im.tobytes())' "$png" "$ppm" "$w" "$h"
    fi
    if [ -z "$IM" ]; then
        missing "ImageMagick reads $png to the PPM's pixels" "no ImageMagick (magick or convert)"
    else
        set --
        if [ "$linear" = 1 ]; then
            # it must have seen gamma 1 (gAMA 100000), then read the codes as they are
            if $IDENTIFY -verbose "$png" 2>/dev/null | grep -q '^ *Gamma: 1$'; then
                pass "ImageMagick reads gamma 1 from the linear $png"
            else
                fail "ImageMagick reads gamma 1 from the linear $png"
            fi
            set -- -set colorspace sRGB
        fi
        decoded "ImageMagick reads $png to the PPM's pixels" "$T/want.raw" im_raster "$png" $((w * h * 3)) "$@" -depth 8
    fi
    if ! have ffmpeg; then
        missing "ffmpeg reads $png to the PPM's pixels" "no ffmpeg"
    else
        decoded "ffmpeg reads $png to the PPM's pixels" "$T/want.raw" ff_raster "$png" rgb24
    fi
}

# im_raster PNG BYTES ARGS...: ImageMagick's raster of PNG (the last BYTES
# of its PPM), read with ARGS; ff_raster PNG PIX_FMT: ffmpeg's
im_raster() {
    png_=$1 bytes_=$2
    shift 2
    "$IM" "$png_" "$@" ppm:- | tail -c "$bytes_"
}
ff_raster() { ffmpeg -v error -i "$1" -f rawvideo -pix_fmt "$2" -; }

# decoded NAME WANT COMMAND...: COMMAND prints a raster: NAME passes if it
# is the bytes of the file WANT
decoded() {
    name_=$1 want_=$2
    shift 2
    if "$@" >"$T/decoded.raw" 2>"$T/decoded.err"; then same "$name_" "$want_" "$T/decoded.raw"
    else fail "$name_" "$(tail -n 1 "$T/decoded.err")"; fi
}

# decoders16 PNG PFM W H: ImageMagick and ffmpeg read round(65535 v)
decoders16() {
    png=$1 pfm=$2 w=$3 h=$4
    pngcheck_ok "$png"
    zlib_ok "$png" $((6 * w)) "$h"
    if [ -z "$PYZ" ]; then
        missing "16-bit decoders of $png" "no python3 to compute the codes from the PFM"
        return
    fi
    # the PFM's values (little-endian, bottom row first) as 16-bit codes,
    # big-endian, top row first
    "$PYZ" - "$pfm" "$w" "$h" >"$T/want16.raw" <<'EOF'
import struct, sys
d = open(sys.argv[1], "rb").read()
w, h = int(sys.argv[2]), int(sys.argv[3])
body = d[len(d) - 12 * w * h:]
rows = []
for y in range(h):
    vals = struct.unpack("<%df" % (3 * w), body[12 * w * y:12 * w * (y + 1)])
    rows.append(b"".join(struct.pack(">H", 0 if not v > 0 else 65535 if v >= 1 else int(v * 65535 + 0.5)) for v in vals))
sys.stdout.buffer.write(b"".join(reversed(rows)))
EOF
    if [ -z "$IM" ]; then
        missing "ImageMagick reads $png to round(65535 v) of the PFM" "no ImageMagick"
    else
        decoded "ImageMagick reads $png to round(65535 v) of the PFM" "$T/want16.raw" \
            im_raster "$png" $((w * h * 6)) -set colorspace sRGB -depth 16
    fi
    if ! have ffmpeg; then
        missing "ffmpeg reads $png to round(65535 v) of the PFM" "no ffmpeg"
    else
        decoded "ffmpeg reads $png to round(65535 v) of the PFM" "$T/want16.raw" ff_raster "$png" rgb48be
    fi
}

# size_ok PNG PPM: at most 1.25 times pnmtopng's file of the PPM
size_ok() {
    if ! have pnmtopng; then missing "$1 within 1.25x of pnmtopng's size" "no pnmtopng (netpbm)"; return; fi
    pnmtopng "$2" >"$T/ref.png" 2>/dev/null
    ours=$(wc -c <"$1" | tr -d ' ')
    ref=$(wc -c <"$T/ref.png" | tr -d ' ')
    line=$(awk -v a="$ours" -v b="$ref" 'BEGIN { printf "%d bytes, pnmtopng %d bytes (%.3fx)", a, b, a / b }')
    if [ "$ref" -gt 0 ] && [ $((ours * 100)) -le $((ref * 125)) ]; then pass "$1 within 1.25x of pnmtopng's size: $line"
    else fail "$1 within 1.25x of pnmtopng's size" "$line"; fi
}

if [ -n "$RUN" ]; then
    scenes=seed
else
    scenes="seed $(ls examples/scenes/*.scene)"
fi
for s in $scenes; do
    if [ "$s" = seed ]; then
        n=embedded_seed w=160 h=120
        set --
    else
        n=$(basename "$s" .scene) w=80 h=60
        set -- "$s"
    fi
    o=$T/$n
    render "$n" -W $w -H $h --srgb -o "$o.srgb.ppm" "$@" &&
        render "$n" -W $w -H $h --srgb -o "$o.srgb.png" "$@" &&
        render "$n" -W $w -H $h --linear -o "$o.linear.ppm" "$@" &&
        render "$n" -W $w -H $h --linear -o "$o.linear.png" "$@" &&
        render "$n" -W $w -H $h --bit-depth 16 -o "$o.16.png" "$@" &&
        render "$n" -W $w -H $h -o "$o.pfm" "$@" || continue
    decoders8 "$o.srgb.png" "$o.srgb.ppm" $w $h 0
    size_ok "$o.srgb.png" "$o.srgb.ppm"
    decoders8 "$o.linear.png" "$o.linear.ppm" $w $h 1
    decoders16 "$o.16.png" "$o.pfm" $w $h
done

# a tile's place, as Pillow reads the tEXt chunk
if render tile -W 40 -H 30 --crop 8,4,20,10 -o "$T/tile.png"; then
    if [ -z "$PY" ]; then
        missing "Pillow reads the tile's place from its tEXt chunk" "no python3 with PIL (python3-pil)"
    elif [ "$("$PY" -c 'import sys
from PIL import Image
im = Image.open(sys.argv[1])
print(im.size, im.text.get("raytrace"))' "$T/tile.png" 2>&1)" = "(20, 10) crop 8 4 of 40 30" ]; then
        pass "Pillow reads the tile's place from its tEXt chunk: raytrace = crop 8 4 of 40 30"
    else
        fail "Pillow reads the tile's place from its tEXt chunk"
    fi
fi

summary_print "$passed" "$failed"
[ "$failed" -eq 0 ]
