#!/bin/sh
# bench.sh: what `make bench` runs after building both benchmark binaries.
#
#   BUILD=build sh tools/bench.sh          full run (a few minutes; references cached)
#   BUILD=build BENCH_QUICK=1 sh tools/bench.sh   quick run for CI (small images,
#                                          3 repeats, no 1e5/1e6, no Embree/POV-Ray)
#
# Runs $BUILD/tools/bench (double) and $BUILD/float/tools/bench (float) one
# after the other, merges their CSVs into $BUILD/bench/bench.csv, draws
# bench.svg (seed) and bench_glass.svg, times Embree 3 (../shared/bench/embree)
# and POV-Ray 3.7 on the same machine in the same run when they are installed
# (as root it tries `apt-get install -y libembree-dev povray` unless
# BENCH_INSTALL=0), and writes $BUILD/bench/summary.md.
# Environment: BUILD, BENCH_QUICK, BENCH_SHARED (default ../shared/bench),
# BENCH_INSTALL, BENCH_POV_RUNS (seed, default 5), BENCH_POV_RUNS_SPHERES (default 3),
# BENCH_CLOCK (cpu, the default, or wall), BENCH_FLOAT_SECTIONS (what the float
# binary runs; default seed,glass,spheres,growth,cloud,triangles with clouds up
# to 10 000), BENCH_MODEL (the real model of the triangle rows; default
# assimp-testmodels' WusonOBJ.obj, installed as root unless BENCH_INSTALL=0).
set -u
BUILD=${BUILD:-build}
SHARED=${BENCH_SHARED:-../shared/bench}
QUICK=${BENCH_QUICK:-0}
INSTALL=${BENCH_INSTALL:-1}
POV_RUNS=${BENCH_POV_RUNS:-5}
POV_RUNS_SPHERES=${BENCH_POV_RUNS_SPHERES:-3}
OUT=$BUILD/bench
DBL=$BUILD/tools/bench
FLT=$BUILD/float/tools/bench
CLOCK=${BENCH_CLOCK:-cpu}
START=$(date +%s)
LOAD=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)

mkdir -p "$OUT/ref" || exit 1
for b in "$DBL" "$FLT"; do
    if [ ! -x "$b" ]; then
        echo "bench.sh: $b is missing (run make bench)" >&2
        exit 1
    fi
done

if [ "$QUICK" = 1 ]; then
    MODE=--quick
    CMD="make bench BENCH_QUICK=1"
else
    MODE=
    CMD="make bench"
fi
[ "$BUILD" != build ] && CMD="$CMD BUILD=$BUILD"
NOTES=$OUT/notes.txt
: > "$NOTES"
note() {
    echo "$*"
    echo "- $*" >> "$NOTES"
}

# --- the N = 100 000 scene, generated like the N <= 10 000 ones ---
if [ "$QUICK" != 1 ]; then
    if [ -f "$SHARED/spheres_100000.scene" ] || [ -f "$OUT/spheres_100000.scene" ]; then
        :
    elif [ -f "$SHARED/gen_spheres.py" ] && command -v python3 >/dev/null 2>&1; then
        python3 "$SHARED/gen_spheres.py" 100000 --outdir "$OUT" >/dev/null ||
            note "gen_spheres.py 100000 failed: N = 100 000 skipped"
    else
        note "no $SHARED/gen_spheres.py (or python3): N = 100 000 skipped"
    fi
fi
[ -d "$SHARED" ] || note "$SHARED is absent: N-spheres scenes, Embree and POV-Ray skipped"

# --- references: missing ones are rendered two at a time (the timing runs
# below are sequential, one core each) ---
"$DBL" $MODE --out "$OUT" --shared "$SHARED" --refs-only 0/2 &
p0=$!
"$DBL" $MODE --out "$OUT" --shared "$SHARED" --refs-only 1/2 &
p1=$!
wait $p0
wait $p1

# --- a real model for the triangle rows: assimp's test models (as root,
# unless BENCH_INSTALL=0) ---
MODEL=${BENCH_MODEL:-/usr/share/assimp/models/OBJ/WusonOBJ.obj}
if [ "$QUICK" != 1 ] && [ ! -f "$MODEL" ] && [ "$(id -u)" = 0 ] && [ "$INSTALL" != 0 ] &&
    command -v apt-get >/dev/null 2>&1; then
    echo "bench.sh: trying apt-get install -y assimp-testmodels ..."
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq assimp-testmodels >/dev/null 2>&1 ||
        { DEBIAN_FRONTEND=noninteractive apt-get update -qq >/dev/null 2>&1 &&
          DEBIAN_FRONTEND=noninteractive apt-get install -y -qq assimp-testmodels >/dev/null 2>&1; }
fi
[ -f "$MODEL" ] || note "no model file $MODEL (assimp-testmodels): the real model's triangle row is skipped"

# --- our library, both precisions, one after the other ---
"$DBL" $MODE --clock "$CLOCK" --out "$OUT" --shared "$SHARED" --model "$MODEL" || exit 1
echo
"$FLT" $MODE --clock "$CLOCK" --out "$OUT" --shared "$SHARED" --model "$MODEL" \
    --sections "${BENCH_FLOAT_SECTIONS:-seed,glass,spheres,growth,cloud,triangles}" --cloud-max 10000 || exit 1
echo

# --- merged CSV, chart and report ---
{
    cat "$OUT/bench_double.csv"
    tail -n +2 "$OUT/bench_float.csv"
} > "$OUT/bench.csv"
"$DBL" --chart "$OUT/bench.csv" "$OUT/bench.svg" seed || exit 1
"$DBL" --chart "$OUT/bench.csv" "$OUT/bench_glass.svg" glass >/dev/null 2>&1 || rm -f "$OUT/bench_glass.svg"
"$DBL" --report "$OUT/bench.csv" > "$OUT/report.md" || exit 1

# value of key in a key=value file (empty if absent)
val() {
    sed -n "s/^$2=//p" "$1" 2>/dev/null | tail -n 1
}

have_root() {
    [ "$(id -u)" = 0 ] && [ "$INSTALL" != 0 ] && command -v apt-get >/dev/null 2>&1
}

try_install() {
    # $1 package; quietly, and never fatal
    echo "bench.sh: trying apt-get install -y $1 ..."
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$1" >/dev/null 2>&1 ||
        { DEBIAN_FRONTEND=noninteractive apt-get update -qq >/dev/null 2>&1 &&
          DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$1" >/dev/null 2>&1; }
}

# ekey KEY: the value of KEY in $line, an Embree program's key=value line
ekey() {
    echo "$line" | tr ' ' '\n' | sed -n "s/^$1=//p"
}

# rates PREFIX CLOCK: primary and shadow Mrays/s by that clock (cpu or wall)
# of Embree ($line) into ep and es, and of our double and float kernels
# (their kv keys PREFIX_prim_mrays...) into dp, ds, fp and fs
rates() {
    if [ "$2" = cpu ]; then sfx=_cpu; else sfx=; fi
    ep=$(ekey "prim_Mrays$sfx")
    es=$(ekey "shadow_Mrays$sfx")
    dp=$(val "$OUT/bench_double.kv" "$1_prim_mrays$sfx")
    ds=$(val "$OUT/bench_double.kv" "$1_shadow_mrays$sfx")
    fp=$(val "$OUT/bench_float.kv" "$1_prim_mrays$sfx")
    fs=$(val "$OUT/bench_float.kv" "$1_shadow_mrays$sfx")
}

EMB_MD=$OUT/embree.md
POV_MD=$OUT/povray.md
: > "$EMB_MD"
: > "$POV_MD"
rm -f "$OUT/pov_seed.txt" "$OUT/embree_ratios.txt"

# --- Embree 3: its single-ray program beside our kernel ---
embree_ok() {
    printf '#include <embree3/rtcore.h>\nint main(void){return 0;}\n' > "$OUT/embree_probe.c" &&
        ${CC:-cc} -o "$OUT/embree_probe" "$OUT/embree_probe.c" -lembree3 >/dev/null 2>&1
}
if [ "$QUICK" = 1 ]; then
    note "quick mode: Embree and POV-Ray comparisons skipped"
elif [ ! -f "$SHARED/embree/embree_spheres.c" ]; then
    note "no $SHARED/embree/embree_spheres.c: Embree comparison skipped"
else
    if ! embree_ok && have_root; then
        try_install libembree-dev
    fi
    if ! embree_ok; then
        note "Embree 3 (libembree-dev) is not installed: Embree comparison skipped"
    elif ! ${CC:-cc} -std=c99 -O2 -Wall -Wextra -o "$OUT/embree_spheres" "$SHARED/embree/embree_spheres.c" -lembree3 -lm \
            2> "$OUT/embree_build.log"; then
        note "building embree_spheres failed (see $OUT/embree_build.log): Embree comparison skipped"
    else
        {
            echo "### Embree 3 single-ray path against our kernel (same sphere cloud, 640x480, one thread)"
            echo
            echo "Embree: \`embree_spheres -n N -r 5\` (rtcIntersect1 / rtcOccluded1; median of 5 passes; its wall clock"
            echo "and its thread CPU time). Ours: the same kernel through rt_scene_intersect / rt_scene_occluded in"
            echo "tools/bench.c (median of 5 samples; wall clock and process CPU time), both precisions, same run."
            echo "Mrays/s; ratio = ours / Embree (above 1: we are faster). Shadow rays: one per primary hit."
            echo
            echo "| N | clock | Embree primary | Embree shadow | double primary | double shadow | float primary | float shadow | ratio primary (double) | ratio shadow (double) | ratio primary (float) | ratio shadow (float) |"
            echo "|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|"
        } > "$EMB_MD"
        : > "$OUT/embree_counts.md"
        : > "$OUT/embree_ratios.txt"
        for n in 5 100 10000 1000000; do
            dp=$(val "$OUT/bench_double.kv" "cloud_${n}_prim_mrays")
            [ -n "$dp" ] || continue
            b=1
            [ "$n" -lt 1000000 ] && b=5
            line=$("$OUT/embree_spheres" -n "$n" -r 5 -b "$b" 2>&1 | grep '^embree ')
            if [ -z "$line" ]; then
                note "embree_spheres -n $n failed"
                continue
            fi
            echo "$line" > "$OUT/embree_$n.txt"
            for clk in cpu wall; do
                rates "cloud_$n" $clk
                awk -v n="$n" -v clk="$clk" -v ep="$ep" -v es="$es" -v dp="$dp" -v ds="$ds" -v fp="${fp:-0}" \
                    -v fs="${fs:-0}" 'BEGIN {
                    printf "| %d | %s | %.3f | %.3f | %.3f | %.3f | %s | %s | %.2fx | %.2fx | %s | %s |\n",
                        n, clk, ep, es, dp, ds, (fp > 0 ? sprintf("%.3f", fp) : "-"), (fs > 0 ? sprintf("%.3f", fs) : "-"),
                        dp / ep, ds / es, (fp > 0 ? sprintf("%.2fx", fp / ep) : "-"), (fs > 0 ? sprintf("%.2fx", fs / es) : "-") }' \
                    >> "$EMB_MD"
                [ $clk = cpu ] && awk -v n="$n" -v ep="$ep" -v es="$es" -v dp="$dp" -v ds="$ds" 'BEGIN {
                    printf "N=%d %.2f/%.2f; ", n, dp / ep, ds / es }' >> "$OUT/embree_ratios.txt"
            done
            awk -v n="$n" -v eh="$(ekey hits)" -v eo="$(ekey occluded)" -v eb="$(ekey build_ms)" \
                -v oh="$(val "$OUT/bench_double.kv" "cloud_${n}_hits")" -v oo="$(val "$OUT/bench_double.kv" "cloud_${n}_occluded")" \
                -v ob="$(val "$OUT/bench_double.kv" "cloud_${n}_build_ms")" 'BEGIN {
                printf "| %d | %d / %d | %d / %d | %.3f | %.3f | %.2fx |\n", n, eh, eo, oh, oo, eb, ob, (eb > 0 ? ob / eb : 0) }' \
                >> "$OUT/embree_counts.md"
        done
        {
            echo
            echo "Work done (double build; the shadow origin is Embree's hit + 1e-4 normal, so the counts should match)"
            echo "and build time (median commit; Embree: median rtcCommitScene, -b 5, or 1 at N = 10^6):"
            echo
            echo "| N | Embree hits / occluded | our hits / occluded | Embree build ms | our build ms | ours / Embree |"
            echo "|--:|--:|--:|--:|--:|--:|"
            cat "$OUT/embree_counts.md"
        } >> "$EMB_MD"
        echo >> "$EMB_MD"
        cat "$EMB_MD"
    fi
fi

# --- Embree 3 on triangle meshes: tools/embree_triangles.c on the files
# the triangle section traced (triangle_meshes.txt) ---
TRI_MD=$OUT/embree_triangles.md
: > "$TRI_MD"
rm -f "$OUT/embree_tri_ratios.txt"
if [ "$QUICK" = 1 ]; then
    :
elif ! embree_ok; then
    note "Embree 3 (libembree-dev) is not installed: the triangle comparison is skipped"
elif [ ! -s "$OUT/triangle_meshes.txt" ]; then
    note "no triangle meshes were traced: the triangle comparison is skipped"
elif ! ${CC:-cc} -std=c99 -O2 -Wall -Wextra -Iinclude -Itools -o "$OUT/embree_triangles" tools/embree_triangles.c \
        "$BUILD/libraytrace.a" -lembree3 -lm 2> "$OUT/embree_triangles_build.log"; then
    note "building embree_triangles failed (see $OUT/embree_triangles_build.log): the triangle comparison is skipped"
else
    {
        echo "### Embree 3 single-ray path against our kernel on triangle meshes (640x480, one thread)"
        echo
        echo "Embree: \`tools/embree_triangles MESH -r 5 -b B\` (rtcIntersect1 / rtcOccluded1 on RTC_GEOMETRY_TYPE_TRIANGLE,"
        echo "the vertices rounded to float; median of 5 passes). Ours: the triangle section of tools/bench.c (rt_scene_intersect /"
        echo "rt_scene_occluded, flat faces), both precisions, same run, same file read by rt_mesh_load, same view and"
        echo "shadow-ray origins (tools/mesh_view.h). torus_1e4 and torus_1e6 are generated (tools/bench.c); model is"
        echo "$MODEL. Mrays/s; ratio = ours / Embree (above 1: we are faster). Shadow rays: one per primary hit."
        echo
        echo "| mesh | faces | clock | Embree primary | Embree shadow | double primary | double shadow | float primary | float shadow | ratio primary (double) | ratio shadow (double) | ratio primary (float) | ratio shadow (float) |"
        echo "|---|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|"
    } > "$TRI_MD"
    : > "$OUT/embree_tri_counts.md"
    while read -r name path; do
        faces=$(val "$OUT/bench_double.kv" "tri_${name}_faces")
        [ -n "$faces" ] || continue
        b=5
        [ "${faces%.*}" -ge 1000000 ] && b=1
        line=$("$OUT/embree_triangles" "$path" -r 5 -b "$b" 2>&1 | grep '^embree_triangles ')
        if [ -z "$line" ]; then
            note "embree_triangles $path failed"
            continue
        fi
        for clk in cpu wall; do
            rates "tri_$name" $clk
            awk -v name="$name" -v faces="$faces" -v clk="$clk" -v ep="$ep" -v es="$es" -v dp="$dp" -v ds="$ds" \
                -v fp="${fp:-0}" -v fs="${fs:-0}" 'BEGIN {
                printf "| %s | %d | %s | %.3f | %.3f | %.3f | %.3f | %s | %s | %.2fx | %.2fx | %s | %s |\n",
                    name, faces, clk, ep, es, dp, ds, (fp > 0 ? sprintf("%.3f", fp) : "-"), (fs > 0 ? sprintf("%.3f", fs) : "-"),
                    dp / ep, ds / es, (fp > 0 ? sprintf("%.2fx", fp / ep) : "-"), (fs > 0 ? sprintf("%.2fx", fs / es) : "-") }' >> "$TRI_MD"
            [ $clk = cpu ] && awk -v name="$name" -v ep="$ep" -v es="$es" -v dp="$dp" -v ds="$ds" 'BEGIN {
                printf "%s %.2f/%.2f; ", name, dp / ep, ds / es }' >> "$OUT/embree_tri_ratios.txt"
        done
        awk -v name="$name" -v faces="$faces" -v eh="$(ekey hits)" -v eo="$(ekey occluded)" -v eb="$(ekey build_ms)" -v ebytes="$(ekey bytes)" \
            -v oh="$(val "$OUT/bench_double.kv" "tri_${name}_hits")" -v oo="$(val "$OUT/bench_double.kv" "tri_${name}_occluded")" \
            -v ob="$(val "$OUT/bench_double.kv" "tri_${name}_build_ms")" -v os="$(val "$OUT/bench_double.kv" "tri_${name}_scene_bytes")" \
            -v oc="$(val "$OUT/bench_double.kv" "tri_${name}_commit_bytes")" -v fsb="$(val "$OUT/bench_float.kv" "tri_${name}_scene_bytes")" \
            -v fcb="$(val "$OUT/bench_float.kv" "tri_${name}_commit_bytes")" 'BEGIN {
            printf "| %s | %d / %d | %d / %d | %.3f | %.3f | %.2fx | %.1f | %.1f + %.1f | %s |\n", name, eh, eo, oh, oo, eb, ob,
                (eb > 0 ? ob / eb : 0), ebytes / faces, os / faces, oc / faces,
                (fsb > 0 ? sprintf("%.1f + %.1f", fsb / faces, fcb / faces) : "-") }' >> "$OUT/embree_tri_counts.md"
    done < "$OUT/triangle_meshes.txt"
    {
        echo
        echo "Work done (double build), build time (median commit over 5 builds, 1 at 10^6 faces) and memory per face"
        echo "(Embree: what its memory monitor saw the scene allocate, vertex and index buffers included; ours: the scene's"
        echo "triangles, then what the commit adds, the hierarchy and its packed copy of the vertices):"
        echo
        echo "| mesh | Embree hits / occluded | our hits / occluded | Embree build ms | our build ms | ours / Embree | Embree bytes/face | our bytes/face (double) | our bytes/face (float) |"
        echo "|---|--:|--:|--:|--:|--:|--:|--:|--:|"
        cat "$OUT/embree_tri_counts.md"
        echo
    } >> "$TRI_MD"
    cat "$TRI_MD"
fi

# --- POV-Ray 3.7: its own reported trace time against our 1 spp render ---
# "Trace Time: 0 hours 0 minutes 0 seconds (0.300 seconds)" and, on the next
# line, "using 1 thread(s) with 0.264 CPU-seconds total".
pov_times() {
    # $1 scene.pov, $2 runs; prints "wall cpu" medians of the trace time
    i=0
    : > "$OUT/pov_times.txt"
    while [ $i -lt "$2" ]; do
        povray +I"$1" +O"$OUT/pov.png" +FN +W640 +H480 -A +WT1 -D -P -V Declare=MTL=6 > "$OUT/pov.log" 2>&1
        awk '/Trace Time:/ { if (match($0, /\(([0-9.]+) seconds\)/)) { w = substr($0, RSTART + 1, RLENGTH - 10) + 0 }
                             getline; if (match($0, /with [0-9.]+ CPU/)) { c = substr($0, RSTART + 5, RLENGTH - 9) + 0 }
                             print w, c }' "$OUT/pov.log" >> "$OUT/pov_times.txt"
        i=$((i + 1))
    done
    sort -n -k1,1 "$OUT/pov_times.txt" | awk '{ w[NR] = $1 } END { if (NR) printf "%s ", (NR % 2 ? w[(NR + 1) / 2] : (w[NR / 2] + w[NR / 2 + 1]) / 2) ; else printf "- " }'
    sort -n -k2,2 "$OUT/pov_times.txt" | awk '{ c[NR] = $2 } END { if (NR) printf "%s\n", (NR % 2 ? c[(NR + 1) / 2] : (c[NR / 2] + c[NR / 2 + 1]) / 2) ; else print "-" }'
}
if [ "$QUICK" != 1 ] && [ -f "$SHARED/seed.pov" ]; then
    if ! command -v povray >/dev/null 2>&1 && have_root; then
        try_install povray
    fi
    if ! command -v povray >/dev/null 2>&1; then
        note "POV-Ray is not installed: POV-Ray comparison skipped"
    else
        {
            echo "### POV-Ray 3.7 against our 1 spp render (640x480, depth 5, one thread)"
            echo
            echo "POV-Ray: \`povray +ISCENE.pov +W640 +H480 -A +WT1 -D -P -V Declare=MTL=6\` (primary + 5 bounces, like our"
            echo "depth 5), median of $POV_RUNS (seed) or $POV_RUNS_SPHERES runs of its own reported Trace Time (wall) and trace CPU-seconds (parsing and"
            echo "its ~0.6 s of process idling excluded). Ours: median of 5 rt_render calls on SCENE.scene (parsing"
            echo "excluded), same run. Speed-up = POV-Ray time / our time, CPU against CPU and wall against wall"
            echo "(target: at least 10x on the seed scene)."
            echo
            echo "| scene | POV-Ray cpu s | POV-Ray wall s | double cpu s | double wall s | float cpu s | speed-up double (cpu) | speed-up double (wall) | speed-up float (cpu) |"
            echo "|---|--:|--:|--:|--:|--:|--:|--:|--:|"
        } > "$POV_MD"
        for sc in seed spheres_10 spheres_100 spheres_1000 spheres_10000 spheres_100000; do
            key=${sc}_1spp
            dw=$(val "$OUT/bench_double.kv" "${key}_wall")
            [ -n "$dw" ] || continue
            pov=$SHARED/$sc.pov
            [ -f "$pov" ] || pov=$OUT/$sc.pov
            [ -f "$pov" ] || continue
            runs=$POV_RUNS_SPHERES
            [ "$sc" = seed ] && runs=$POV_RUNS
            set -- $(pov_times "$pov" "$runs")
            pw=$1
            pc=$2
            if [ "$pw" = - ]; then
                note "POV-Ray printed no Trace Time for $sc (see $OUT/pov.log)"
                continue
            fi
            dc=$(val "$OUT/bench_double.kv" "${key}_cpu")
            fc=$(val "$OUT/bench_float.kv" "${key}_cpu")
            [ "$sc" = seed ] && awk -v pc="$pc" -v dc="$dc" -v fc="${fc:-0}" 'BEGIN {
                printf "%.1fx (%.3f s against %.3f s cpu); float %s\n", pc / dc, dc, pc, (fc > 0 ? sprintf("%.1fx", pc / fc) : "-") }' \
                > "$OUT/pov_seed.txt"
            awk -v sc="$sc" -v pw="$pw" -v pc="$pc" -v dw="$dw" -v dc="$dc" -v fc="${fc:-0}" 'BEGIN {
                printf "| %s | %.3f | %.3f | %.4f | %.4f | %s | %.1fx | %.1fx | %s |\n", sc, pc, pw, dc, dw,
                    (fc > 0 ? sprintf("%.4f", fc) : "-"), pc / dc, pw / dw, (fc > 0 ? sprintf("%.1fx", pc / fc) : "-") }' >> "$POV_MD"
        done
        echo >> "$POV_MD"
        cat "$POV_MD"
    fi
fi

# --- PNG files: ours (the png section of the double binary) beside netpbm's
# pnmtopng on the same 8-bit sRGB PPM (its file's size, and the median wall
# time of 5 runs of the whole process, reading the PPM included) ---
PNG_MD=$OUT/png.md
: > "$PNG_MD"
if [ ! -s "$OUT/png_seed.ppm" ]; then
    note "no $OUT/png_seed.ppm (the png section did not run): the pnmtopng comparison is skipped"
elif ! command -v pnmtopng >/dev/null 2>&1; then
    note "pnmtopng (netpbm) is not installed: the PNG comparison with it is skipped"
else
    ref_ms=$(for _ in 1 2 3 4 5; do
        t0=$(date +%s.%N)
        pnmtopng "$OUT/png_seed.ppm" > "$OUT/png_seed_pnmtopng.png" 2>/dev/null
        t1=$(date +%s.%N)
        echo "$t0 $t1" | awk '{ printf "%.3f\n", 1000 * ($2 - $1) }'
    done | sort -n | sed -n 3p)
    ref_bytes=$(wc -c < "$OUT/png_seed_pnmtopng.png" | tr -d ' ')
    D=$OUT/bench_double.kv
    {
        echo "### PNG against pnmtopng (the seed, 8-bit sRGB, the png section's size)"
        echo
        echo "Ours: rt_image_write_png_stream in the bench process (median of the png section's writes, $CLOCK clock);"
        echo "pnmtopng: \`pnmtopng seed.ppm\` of the same PPM, the whole process (reading the PPM included), median"
        echo "wall time of 5 runs."
        echo
        echo "| writer | bytes | ours / pnmtopng | ms |"
        echo "|---|--:|--:|--:|"
        awk -v b="$(val "$D" file_png8_bytes)" -v ms="$(val "$D" file_png8_ms)" -v rb="$ref_bytes" 'BEGIN {
            printf "| ours, 8-bit sRGB | %d | %.3f | %.1f |\n", b, b / rb, ms }'
        awk -v b="$(val "$D" file_png16_bytes)" -v ms="$(val "$D" file_png16_ms)" 'BEGIN {
            printf "| ours, 16-bit linear | %d | - | %.1f |\n", b, ms }'
        awk -v b="$(val "$D" file_ppm_bytes)" -v ms="$(val "$D" file_ppm_ms)" 'BEGIN {
            printf "| ours, PPM (for scale) | %d | - | %.1f |\n", b, ms }'
        echo "| pnmtopng, 8-bit sRGB | $ref_bytes | 1.000 | $ref_ms |"
        echo
    } > "$PNG_MD"
    cat "$PNG_MD"
fi

# --- splitting a render over processes: frames and tiles, 1 and 2 at once
# (wall time, medians of 3; the machine's cores: nproc) ---
SPLIT_MD=$OUT/split.md
CLI=$BUILD/raytrace-cli
if [ "$QUICK" = 1 ]; then SP_W=160 SP_H=120 SP_SPP=1; else SP_W=640 SP_H=480 SP_SPP=4; fi
now() { date +%s.%N; }
# median3 CMD...: the median wall time of three runs of CMD, in seconds
median3() {
    for _ in 1 2 3; do
        t0=$(now)
        "$@" || return 1
        t1=$(now)
        echo "$t0 $t1" | awk '{ printf "%.6f\n", $2 - $1 }'
    done | sort -n | sed -n 2p
}
split_frames_1() { "$CLI" -q -W $SP_W -H $SP_H --spp $SP_SPP --frames 8 -o "$OUT/split/one/f%d.ppm"; }
split_frames_2() {
    "$CLI" -q -W $SP_W -H $SP_H --spp $SP_SPP --frames 8 --frame-range 0-3 -o "$OUT/split/two/f%d.ppm" &
    "$CLI" -q -W $SP_W -H $SP_H --spp $SP_SPP --frames 8 --frame-range 4-7 -o "$OUT/split/two/f%d.ppm"
    rc=$?
    wait $! && [ $rc -eq 0 ]
}
SP_TW=$((2 * SP_W)) SP_TH=$((2 * SP_H)) SP_HALF=$SP_H
split_tiles_1() { "$CLI" -q -W $SP_TW -H $SP_TH --spp $SP_SPP -o "$OUT/split/whole.ppm"; }
split_tiles_2() {
    "$CLI" -q -W $SP_TW -H $SP_TH --spp $SP_SPP --crop 0,0,$SP_TW,$SP_HALF -o "$OUT/split/top.ppm" &
    "$CLI" -q -W $SP_TW -H $SP_TH --spp $SP_SPP --crop 0,$SP_HALF,$SP_TW,$((SP_TH - SP_HALF)) \
        -o "$OUT/split/bottom.ppm"
    rc=$?
    wait $! && [ $rc -eq 0 ]
}
split_stitch() { "$CLI" stitch -o "$OUT/split/stitched.ppm" "$OUT/split/top.ppm" "$OUT/split/bottom.ppm"; }
rm -rf "$OUT/split" && mkdir -p "$OUT/split/one" "$OUT/split/two"
if f1=$(median3 split_frames_1) && f2=$(median3 split_frames_2) && t1=$(median3 split_tiles_1) &&
    t2=$(median3 split_tiles_2) && ts=$(median3 split_stitch); then
    same=yes
    for k in 0 1 2 3 4 5 6 7; do cmp -s "$OUT/split/one/f$k.ppm" "$OUT/split/two/f$k.ppm" || same=no; done
    cmp -s "$OUT/split/whole.ppm" "$OUT/split/stitched.ppm" || same=no
    {
        echo "### Splitting a render over processes ($(nproc 2>/dev/null || echo '?') cores)"
        echo
        echo "The seed scene at spp $SP_SPP, wall time, medians of 3: 8 frames of ${SP_W}x${SP_H} in one process"
        echo "and as two frame ranges run at once; one ${SP_TW}x${SP_TH} image whole and as two tiles (halves) run at"
        echo "once, then stitched. The split files equal the single process's byte for byte: $same."
        echo
        echo "| work | 1 process [s] | 2 processes [s] | speed-up | stitch [s] | stitch / 1 process |"
        echo "|---|--:|--:|--:|--:|--:|"
        awk -v a="$f1" -v b="$f2" 'BEGIN { printf "| 8 frames | %.3f | %.3f | %.2f | - | - |\n", a, b, a / b }'
        awk -v a="$t1" -v b="$t2" -v s="$ts" \
            'BEGIN { printf "| 1 image, 2 tiles | %.3f | %.3f | %.2f | %.3f | %.1f%% |\n", a, b, a / (b + s), s, 100 * s / a }'
        echo
        echo "The tiles' speed-up counts the stitch: 1 process / (2 processes + stitch)."
        echo
    } > "$SPLIT_MD"
    cat "$SPLIT_MD"
else
    note "the split-render timings failed"
    : > "$SPLIT_MD"
fi

# --- instructions per ray (callgrind: exact, and the same on every run) ---
# The whole CLI process without --stats (so nothing is counted), over the
# rays a --stats run of the same render reports: parsing and writing the
# PPM included, which a larger image makes negligible.
CG_MD=$OUT/callgrind.md
: > "$CG_MD"
rm -f "$OUT/cg_seed.txt" "$OUT/cg_srgb.txt"
CLI=$BUILD/raytrace-cli
if [ "$QUICK" = 1 ]; then CG_W=160 CG_H=120; else CG_W=320 CG_H=240; fi
cg_row() {
    # $1 label, then the CLI's arguments; prints "instructions rays per_ray"
    label=$1
    shift
    rays=$("$CLI" -q --stats -W $CG_W -H $CG_H -o "$OUT/cg.ppm" "$@" | sed -n 's/^total_rays: //p')
    valgrind --tool=callgrind --callgrind-out-file="$OUT/callgrind.out" "$CLI" -q -W $CG_W -H $CG_H \
        -o "$OUT/cg.ppm" "$@" > "$OUT/callgrind.log" 2>&1 || return 1
    ir=$(sed -n 's/^summary: //p' "$OUT/callgrind.out")
    [ -n "$ir" ] && [ -n "$rays" ] || return 1
    awk -v l="$label" -v ir="$ir" -v rays="$rays" 'BEGIN { printf "| %s | %d | %d | %.0f |\n", l, ir, rays, ir / rays }' >> "$CG_MD"
    awk -v ir="$ir" -v rays="$rays" 'BEGIN { printf "%.0f\n", ir / rays }'
}
if ! command -v valgrind >/dev/null 2>&1 && have_root && [ "$INSTALL" = 1 ]; then
    try_install valgrind
fi
if ! command -v valgrind >/dev/null 2>&1; then
    note "valgrind is not installed: instructions per ray not measured"
else
    {
        echo "### Instructions per ray (callgrind, double, ${CG_W}x${CG_H}, 1 spp)"
        echo
        echo "The whole \`raytrace-cli -q\` process (parsing and writing the PPM included) under"
        echo "\`valgrind --tool=callgrind\`, over the rays its \`--stats\` run counts (primary, shadow, reflected,"
        echo "refracted). Deterministic: the same count on every run. Target: <= 175 on the seed; sRGB within 2% of linear."
        echo
        echo "| render | instructions | rays | per ray |"
        echo "|---|--:|--:|--:|"
    } > "$CG_MD"
    cg_row "seed (linear, the scene's encoding)" --linear > "$OUT/cg_seed.txt" || note "callgrind failed on the seed"
    cg_row "seed, sRGB output" --srgb > "$OUT/cg_srgb.txt" || note "callgrind failed on the seed in sRGB"
    for n in 100 10000; do
        [ -f "$SHARED/spheres_$n.scene" ] && { cg_row "spheres_$n" "$SHARED/spheres_$n.scene" > /dev/null ||
            note "callgrind failed on spheres_$n"; }
    done
    echo >> "$CG_MD"
    cat "$CG_MD"
fi

# --- the issue's targets in one table ---
yesno() {
    case "$1" in 1) echo yes ;; 0) echo no ;; *) echo "-" ;; esac
}
headline() {
    D=$OUT/bench_double.kv
    F=$OUT/bench_float.kv
    echo "| target | measured | met |"
    echo "|---|---|---|"
    if [ -s "$OUT/pov_seed.txt" ]; then
        r=$(cat "$OUT/pov_seed.txt")
        m=$(echo "$r" | awk '{ print ($1 + 0 >= 10) ? "yes" : "no" }')
        echo "| seed 640x480, 1 spp, depth 5: >= 10x faster than POV-Ray 3.7 (trace CPU time) | $r | $m |"
    else
        echo "| seed: >= 10x faster than POV-Ray 3.7 | not measured (no POV-Ray or quick mode) | - |"
    fi
    g=$(val "$D" growth_ratio_both)
    gf=$(val "$F" growth_ratio_both)
    if [ -n "$g" ]; then
        awk -v g="$g" -v gf="${gf:-0}" -v n="$(grep -o 'growth_[0-9]*_ns_both' "$D" | tail -n 1 | tr -dc 0-9)" 'BEGIN {
            printf "| N spheres, primary + shadow: per-ray cost from N = 10 to %d grows <= 4x | %.2fx (float %s) | %s |\n",
                n, g, (gf > 0 ? sprintf("%.2fx", gf) : "-"), (g <= 4 ? "yes" : "no") }'
    fi
    if [ -s "$OUT/cg_seed.txt" ]; then
        awk -v l="$(cat "$OUT/cg_seed.txt")" -v s="$(cat "$OUT/cg_srgb.txt" 2>/dev/null)" 'BEGIN {
            printf "| seed: <= 175 instructions per ray (callgrind, whole process) | %d | %s |\n", l, (l <= 175 ? "yes" : "no")
            if (s > 0)
                printf "| seed: sRGB output within 2%% of linear (instructions) | +%.1f%% | %s |\n", 100 * (s / l - 1), (s <= 1.02 * l ? "yes" : "no") }'
    fi
    embree_target "$OUT/embree_ratios.txt" "sphere cloud"
    embree_target "$OUT/embree_tri_ratios.txt" "triangle meshes"
    a=$(grep '^Adaptive target (double)' "$OUT/report.md" | head -n 1)
    if [ -n "$a" ]; then
        m=$(echo "$a" | grep -q ': met)' && echo yes || echo no)
        a=$(echo "$a" | sed 's/^Adaptive target (double): //; s/ (target <= 50%: [a-z ]*)\.$//; s/\.$//')
        echo "| adaptive AA reaches the error (rmse) of 16 spp stratified in <= half its time (seed, double) | $a | $m |"
    fi
    echo "| default configuration keeps the seed PPM byte-identical to the uncut render (double; float) | $(yesno "$(val "$D" seed_default_ppm_identical)"); $(yesno "$(val "$F" seed_default_ppm_identical)") | $(yesno "$(val "$D" seed_default_ppm_identical)") |"
    echo "| flat loop and BVH give bit-identical images (seed; glass) | $(yesno "$(val "$D" seed_accel_flat_identical)"), $(yesno "$(val "$D" seed_accel_bvh_identical)"); $(yesno "$(val "$D" glass_accel_flat_identical)"), $(yesno "$(val "$D" glass_accel_bvh_identical)") | - |"
    b=$(val "$D" breakeven_n)
    [ -n "$b" ] && awk -v b="$b" -v b5="$(val "$D" breakeven_5pct_n)" -v cur="$(val "$D" accel_bvh_min)" 'BEGIN {
        printf "| flat/BVH break-even, measured (sets RT_ACCEL_BVH_MIN, now %s) | N = %.0f; BVH >= 5%% faster from N = %s | - |\n", cur, b, b5 }'
    echo
}

# embree_target FILE LABEL: the targets row of the ratios in FILE ("WHAT
# p/s; " each), met if every one is at least 1
embree_target() {
    if [ -s "$1" ]; then
        r=$(cat "$1")
        m=$(echo "$r" | tr ';' '\n' | awk 'NF { split($2, a, "/"); if (a[1] < 1 || a[2] < 1) bad = 1 } END { print bad ? "no" : "yes" }')
        echo "| $2: throughput >= Embree 3 single-ray (ours/Embree, primary/shadow, CPU time, double) | $r | $m |"
    else
        echo "| $2: throughput >= Embree 3 single-ray | not measured (no Embree or quick mode) | - |"
    fi
}

# --- summary.md ---
END=$(date +%s)
SUM=$OUT/summary.md
{
    echo "## Benchmark results"
    echo
    echo "Produced by \`$CMD\` on $(date -u '+%Y-%m-%d %H:%M UTC'): $(uname -sm), $(nproc 2>/dev/null || echo '?') cores"
    echo "($(cc --version 2>/dev/null | head -n 1)), one thread, in $((END - START)) s (load average before the run:"
    echo "$LOAD). Medians of 5 runs for the headline numbers (1 spp renders, kernels); slower configurations use 3"
    echo "or 2 (column runs). Rays/s, ns/ray, ratios and the chart use process CPU time (CLOCK_PROCESS_CPUTIME_ID;"
    echo "BENCH_CLOCK=wall for wall time); both clocks are listed. Files: bench.csv (every row, both precisions),"
    echo "bench.svg (seed chart), bench_glass.svg."
    echo
    if [ -s "$NOTES" ]; then
        echo "Notes:"
        echo
        cat "$NOTES"
        echo
    fi
    echo "### Targets"
    echo
    headline
    echo "![seed scene: time against error](bench.svg)"
    echo
    echo "### Time against error, all scenes"
    echo
    cat "$OUT/report.md"
    [ -s "$POV_MD" ] && cat "$POV_MD"
    [ -s "$CG_MD" ] && cat "$CG_MD"
    [ -s "$SPLIT_MD" ] && cat "$SPLIT_MD"
    [ -s "$PNG_MD" ] && cat "$PNG_MD"
    [ -s "$EMB_MD" ] && cat "$EMB_MD"
    [ -s "$TRI_MD" ] && cat "$TRI_MD"
    echo "## Details: double build"
    echo
    cat "$OUT/bench_double.md"
    echo "## Details: float build"
    echo
    cat "$OUT/bench_float.md"
} > "$SUM"

echo
echo "==================== summary ($SUM) ===================="
echo
cat "$OUT/report.md"
headline
echo "bench.sh: wrote $OUT/bench.csv, $OUT/bench.svg, $SUM in $((END - START)) s"
