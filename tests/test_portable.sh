#!/bin/sh
# test_portable.sh: the same scene gives the same 8-bit PPM bytes with every
# compiler, optimisation level and target we build for, and PFMs that agree
# within PFM_TOLERANCE (`make portable`; uses $BUILD, default build, and
# works in $BUILD/portable/<variant>).
#
# Scenes: the embedded seed scene at 160x120 and every other
# examples/scenes/*.scene at 80x60. Variants: native gcc and clang at -O0
# and -O2, tcc, the s390x (big-endian), aarch64 and i686 (SSE2) cross
# builds run under qemu (in $BUILD/cross/<target>, shared with `make cross`),
# and the Windows build (mingw-w64, x86-64) run under Wine.
# The reference is native gcc -O2; every other variant is compared with it.
#
# The tolerance: libm's pow, sin and cos may differ by an ulp between
# platforms (i686 and x86-64 CPUs without FMA take other code paths), and the
# renderer computes in double, so a pixel may differ in the last bits of the
# double. Rounded to the PFM's 32-bit floats that is at most one float ulp
# (2^-24 relative) unless the double sits at a float rounding boundary;
# for values below 2 a float ulp is at most 2^-23. PFM_TOLERANCE (max_abs,
# default 2^-20 = 9.5e-7, eight such ulps) leaves room for a few roundings to
# stack, yet is 2000 times smaller than half an 8-bit step (1/510); the PPMs
# must match byte for byte all the same. Output ends "N passed, M failed";
# exits non-zero on a failure.

cd "$(dirname "$0")/.." || exit 1
# shellcheck source=tests/checks.sh
. tests/checks.sh
BUILD=${BUILD:-build}
MAKE=${MAKE:-make}
PFM_TOLERANCE=${PFM_TOLERANCE:-9.5367431640625e-07}
base=$BUILD/portable
REF=gcc-O2
mkdir -p "$base" || exit 1

# variant NAME: the make arguments that build it
variant() {
    case $1 in
    gcc-O0) echo CC=gcc OPT=-O0 ;;
    gcc-O2) echo CC=gcc OPT=-O2 ;;
    clang-O0) echo CC=clang OPT=-O0 ;;
    clang-O2) echo CC=clang OPT=-O2 ;;
    tcc) echo CC=tcc OPT=-O2 ;;
    s390x | aarch64 | i686 | mingw64) echo TARGET="$1" OPT=-O2 ;;
    esac
}
VARIANTS="gcc-O2 gcc-O0 clang-O0 clang-O2 tcc s390x aarch64 i686 mingw64"

SCENES=seed
for f in examples/scenes/*.scene; do
    n=${f##*/}
    n=${n%.scene}
    [ "$n" = seed ] || SCENES="$SCENES $n"
done

# Build and render each variant (the Makefile's $(BUILD)/render rules run the
# CLI through the target's emulator).
built=
for v in $VARIANTS; do
    # the cross builds are those of `make cross` (same flags), so after it
    # only the renders are left to do
    case $v in
    s390x | aarch64 | i686 | mingw64) dir=$BUILD/cross/$v ;;
    *) dir=$base/$v ;;
    esac
    rm -rf "$dir/render"
    renders=
    for n in $SCENES; do renders="$renders $dir/render/$n.ppm $dir/render/$n.pfm"; done
    # shellcheck disable=SC2046,SC2086 # the arguments are words on purpose
    if $MAKE -s --no-print-directory $(variant "$v") SAN=0 BUILD="$dir" $renders >"$base/$v.log" 2>&1; then
        pass "$v builds and renders $(echo $SCENES | wc -w | tr -d ' ') scenes"
        built="$built $v"
    else
        fail "$v builds and renders the scenes" "$(grep -F '***' "$base/$v.log" || tail -n 5 "$base/$v.log" | tr '\n' ' ')"
    fi
done

ref=$base/$REF/render
cli=$base/$REF/raytrace-cli
case " $built " in
*" $REF "*) ;;
*)
    summary_print "$passed" "$failed"
    exit 1
    ;;
esac

hdr="P6
160 120
255
"
if [ "$(dd if="$ref/seed.ppm" bs=${#hdr} count=1 2>/dev/null)" = "$(printf '%s' "$hdr")" ] &&
    [ "$(wc -c <"$ref/seed.ppm" | tr -d ' ')" -eq $((${#hdr} + 160 * 120 * 3)) ]; then
    pass "the reference ($REF) seed render is a 160x120 P6 image"
else fail "the reference ($REF) seed render is a 160x120 P6 image"; fi

cmpout=$base/cmp.out
for v in $built; do
    [ "$v" = "$REF" ] && continue
    case $v in
    s390x | aarch64 | i686 | mingw64) out=$BUILD/cross/$v/render ;;
    *) out=$base/$v/render ;;
    esac
    for n in $SCENES; do
        if cmp "$ref/$n.ppm" "$out/$n.ppm" >"$cmpout" 2>&1; then
            pass "$v, $n: the 8-bit PPM is byte-identical to $REF"
        else
            fail "$v, $n: the 8-bit PPM is byte-identical to $REF" "$(cat "$cmpout")"
        fi
        what="$v, $n: the PFM agrees with $REF within max_abs $PFM_TOLERANCE"
        if cmp -s "$ref/$n.pfm" "$out/$n.pfm"; then
            pass "$what (byte-identical)"
        elif "$cli" compare "$ref/$n.pfm" "$out/$n.pfm" >"$cmpout" 2>&1; then
            max=$(sed -n 's/^max_abs: //p' "$cmpout")
            d8=$(sed -n 's/^differing_8bit: //p' "$cmpout")
            if awk -v m="$max" -v t="$PFM_TOLERANCE" -v d="$d8" \
                'BEGIN { exit !(m != "" && m + 0 <= t + 0 && d == 0) }'; then
                pass "$what (max_abs $max)"
            else
                fail "$what" "$(tr '\n' ' ' <"$cmpout")"
            fi
        else
            fail "$what" "$(tr '\n' ' ' <"$cmpout")"
        fi
    done
done
rm -f "$cmpout"

summary_print "$passed" "$failed"
[ "$failed" -eq 0 ]
