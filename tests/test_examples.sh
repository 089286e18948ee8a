#!/bin/sh
# test_examples.sh: runs every example program once (through $RUN) and checks
# it wrote a P6 image. Uses $BUILD (default build).
# shellcheck source=tools/summary.sh
. "$(dirname "$0")/../tools/summary.sh"
BUILD=${BUILD:-build}
out="$BUILD/examples-test"
rm -rf "$out" && mkdir -p "$out" || exit 1
passed=0
failed=0
for prog in "$BUILD"/examples/*; do
    [ -x "$prog" ] || continue
    name=$(basename "$prog")
    if $RUN "$prog" "$out/$name.ppm" >"$out/$name.log" 2>&1 &&
       [ "$(head -c 2 "$out/$name.ppm")" = "P6" ]; then
        echo "ok   example $name writes a P6 image"
        passed=$((passed + 1))
    else
        cat "$out/$name.log"
        echo "FAIL example $name"
        failed=$((failed + 1))
    fi
done
[ $((passed + failed)) -gt 0 ] || { echo "FAIL no example programs in $BUILD/examples"; failed=1; }
summary_print "$passed" "$failed"
[ "$failed" -eq 0 ]
