#!/bin/sh
# test_package.sh: the library as a user installs and links it (`make
# check-package`; CI runs it). POSIX sh; pkg-config, c++, cmake and a man
# page linter (mandoc, else groff) where present: when $CI is set a missing
# one fails, else it is skipped. Uses $BUILD (a built tree), $MAKE and $CC;
# works in $BUILD/package-test. Ends with "N passed, M failed".
#
# - make install PREFIX=P puts every file where the README says, and
#   DESTDIR stages the same tree without changing what it records;
# - programs built with pkg-config (shared, and --static with -static), as
#   C++, and with CMake's find_package(raytrace) against P run and render
#   examples/minimal.c's bytes; a version the package cannot meet is refused;
# - the man pages are well-formed and list every option of --help;
# - make uninstall removes what install wrote and nothing else;
# - the build records its configuration: a second make does nothing, a
#   change of OPT, CFLAGS or REAL rebuilds, and `make REAL=float install`
#   after a double build installs a float library, .pc and CLI;
# - a compiler or cross toolchain that is not installed stops make at once,
#   naming it and the packages to install.

cd "$(dirname "$0")/.." || exit 1
# shellcheck source=tests/checks.sh
. tests/checks.sh
BUILD=${BUILD:-build}
MAKE=${MAKE:-make}
CC=${CC:-cc}
T=$PWD/$BUILD/package-test
case $BUILD in /*) T=$BUILD/package-test ;; esac
version=$(sh tools/version.sh)
major=${version%%.*}
rm -rf "$T" && mkdir -p "$T" || exit 1

# missing NAME WHAT: a tool is absent: a failure under CI, else a skip
missing() {
    if [ -n "${CI:-}" ]; then fail "$1" "$2 is not installed"; else skip "$1" "$2 is not installed"; fi
}
have() { command -v "$1" >/dev/null 2>&1; }

$BUILD/examples/minimal "$T/reference.ppm" >/dev/null 2>&1 ||
    { "$MAKE" -s BUILD="$BUILD" "$BUILD/examples/minimal" >/dev/null && $BUILD/examples/minimal "$T/reference.ppm" >/dev/null; } ||
    fail "the reference render" "$BUILD/examples/minimal did not run"

# ---- install
P=$T/prefix
if "$MAKE" -s BUILD="$BUILD" PREFIX="$P" install >"$T/install.log" 2>&1; then
    absent=
    for f in lib/libraytrace.a lib/libraytrace.so.$version lib/libraytrace.so.$major lib/libraytrace.so \
        include/raytrace.h bin/raytrace-cli lib/pkgconfig/raytrace.pc lib/cmake/raytrace/raytraceConfig.cmake \
        lib/cmake/raytrace/raytraceConfigVersion.cmake share/man/man1/raytrace-cli.1 share/man/man3/raytrace.3 \
        $(cd include && ls raytrace/*.h | sed 's:^:include/:'); do
        [ -e "$P/$f" ] || absent="$absent $f"
    done
    if [ -z "$absent" ]; then pass "make install PREFIX=P writes the library (static, shared and links), headers, CLI, .pc, CMake package, man pages"
    else fail "make install" "missing:$absent"; fi
    if [ "$(readlink "$P/lib/libraytrace.so")" = "libraytrace.so.$major" ] &&
        [ "$(readlink "$P/lib/libraytrace.so.$major")" = "libraytrace.so.$version" ]; then
        pass "installed links: libraytrace.so -> .so.$major -> .so.$version"
    else fail "installed links" "$(ls -l "$P"/lib/libraytrace.so* | tr '\n' ' ')"; fi
else
    fail "make install PREFIX=P" "$(tail -3 "$T/install.log")"
fi

S=$T/stage
if "$MAKE" -s BUILD="$BUILD" DESTDIR="$S" PREFIX=/opt/rt install >"$T/stage.log" 2>&1 &&
    [ -f "$S/opt/rt/lib/libraytrace.a" ] && grep -q '^prefix=/opt/rt$' "$S/opt/rt/lib/pkgconfig/raytrace.pc"; then
    pass "DESTDIR=S PREFIX=/opt/rt stages the tree in S/opt/rt, its .pc saying prefix=/opt/rt"
else fail "DESTDIR staging" "$(tail -3 "$T/stage.log")"; fi

# ---- pkg-config
# same_render NAME PROGRAM [ENV...]: PROGRAM renders minimal.c's bytes
same_render() {
    name=$1 prog=$2; shift 2
    rm -f "$T/out.ppm"
    if env "$@" "$prog" "$T/out.ppm" >"$T/run.log" 2>&1 && cmp -s "$T/out.ppm" "$T/reference.ppm"; then
        pass "$name"
    else fail "$name" "$(head -2 "$T/run.log") (or other bytes)"; fi
}
if have pkg-config; then
    export PKG_CONFIG_PATH="$P/lib/pkgconfig"
    if "$CC" -std=c99 -o "$T/pc_shared" examples/minimal.c $(pkg-config --cflags --libs raytrace) 2>"$T/cc.log"; then
        if readelf -d "$T/pc_shared" | grep -q "NEEDED.*libraytrace.so.$major"; then
            same_render "pkg-config --cflags --libs: linked to libraytrace.so.$major, renders minimal.c's bytes" \
                "$T/pc_shared" LD_LIBRARY_PATH="$P/lib"
        else fail "pkg-config --libs links the shared library" "$(readelf -d "$T/pc_shared" | grep NEEDED | tr '\n' ' ')"; fi
    else fail "pkg-config --cflags --libs" "$(head -3 "$T/cc.log")"; fi
    if pkg-config --static --libs raytrace | grep -q -- '-lm' &&
        "$CC" -std=c99 -static -o "$T/pc_static" examples/minimal.c $(pkg-config --cflags --static --libs raytrace) \
            2>"$T/cc.log" && ! readelf -d "$T/pc_static" 2>/dev/null | grep -q NEEDED; then
        same_render "pkg-config --static --libs with -static: no shared library needed, renders minimal.c's bytes" "$T/pc_static"
    else fail "pkg-config --static" "$(pkg-config --static --libs raytrace); $(head -3 "$T/cc.log")"; fi
    if have c++; then
        if c++ -std=c++11 -o "$T/pc_cxx" examples/minimal.cpp $(pkg-config --cflags --libs raytrace) 2>"$T/cc.log"; then
            same_render "c++ -std=c++11 examples/minimal.cpp with pkg-config renders minimal.c's bytes" "$T/pc_cxx" \
                LD_LIBRARY_PATH="$P/lib"
        else fail "c++ with pkg-config" "$(head -3 "$T/cc.log")"; fi
    else missing "C++ against the installed copy" c++; fi
    unset PKG_CONFIG_PATH
else
    missing "pkg-config against the installed copy" pkg-config
fi

# ---- CMake
if have cmake; then
    if cmake -S tests/cmake -B "$T/cmake" -DCMAKE_PREFIX_PATH="$P" -DCMAKE_C_COMPILER="$CC" >"$T/cmake.log" 2>&1 &&
        cmake --build "$T/cmake" >>"$T/cmake.log" 2>&1; then
        same_render "CMake find_package(raytrace 0.1): raytrace::raytrace renders minimal.c's bytes" "$T/cmake/minimal"
        same_render "CMake: raytrace::raytrace_static renders minimal.c's bytes" "$T/cmake/minimal_static"
        if readelf -d "$T/cmake/minimal" | grep -q "NEEDED.*libraytrace.so.$major"; then
            pass "CMake: raytrace::raytrace is the shared library"
        else fail "CMake: raytrace::raytrace is the shared library" "$(readelf -d "$T/cmake/minimal" | grep NEEDED | tr '\n' ' ')"; fi
    else fail "CMake find_package(raytrace)" "$(tail -5 "$T/cmake.log")"; fi
    if cmake -S tests/cmake -B "$T/cmake-v" -DCMAKE_PREFIX_PATH="$P" -DRAYTRACE_VERSION=$((major + 1)).0 \
        >"$T/cmake-v.log" 2>&1; then
        fail "CMake refuses raytrace $((major + 1)).0" "find_package accepted $version"
    elif grep -q "$version" "$T/cmake-v.log"; then
        pass "CMake refuses find_package(raytrace $((major + 1)).0), naming the installed $version"
    else fail "CMake refuses another major version" "$(tail -3 "$T/cmake-v.log")"; fi
else
    missing "CMake against the installed copy" cmake
fi

# ---- man pages
man1=$P/share/man/man1/raytrace-cli.1
man3=$P/share/man/man3/raytrace.3
lint() { # lint PAGE: prints the linter's complaints, fails on any
    if have mandoc; then mandoc -T lint -W warning "$1"
    else out=$(groff -man -ww -z "$1" 2>&1); [ -z "$out" ] || { echo "$out"; return 1; }; fi
}
if have mandoc || have groff; then
    for page in "$man1" "$man3"; do
        if out=$(lint "$page" 2>&1); then pass "$(basename "$page") lints clean ($(have mandoc && echo mandoc -T lint || echo groff -ww))"
        else fail "lint $(basename "$page")" "$(echo "$out" | head -3)"; fi
    done
else
    missing "man page lint" "mandoc (or groff)"
fi
opts=$("$BUILD/raytrace-cli" --help | grep -o -E -- '--[a-z][a-z-]*' | LC_ALL=C sort -u)
lost=
for o in $opts; do
    grep -q -F -- "$(echo "$o" | sed 's/-/\\-/g')" "$man1" || lost="$lost $o"
done
if [ -n "$opts" ] && [ -z "$lost" ]; then pass "raytrace-cli.1 has every option of --help ($(echo $opts | wc -w | tr -d ' '))"
else fail "raytrace-cli.1 has every option of --help" "missing:$lost"; fi
lost=
for f in $(sed -n 's/^RT_API [^(]*[ *]\(rt_[a-z0-9_]*\)(.*/\1/p' include/raytrace/*.h); do
    grep -q -F "$f" "$man3" || lost="$lost $f"
done
if [ -z "$lost" ]; then pass "raytrace.3 names every function of the API"
else fail "raytrace.3 names every function of the API" "missing:$lost"; fi

# ---- uninstall
echo mine > "$P/lib/not-ours.txt"
if "$MAKE" -s BUILD="$BUILD" PREFIX="$P" uninstall >"$T/uninstall.log" 2>&1; then
    left=$(cd "$P" && find . ! -type d | LC_ALL=C sort | tr '\n' ' ')
    if [ "$left" = "./lib/not-ours.txt " ] && [ ! -e "$P/include/raytrace" ] && [ ! -e "$P/lib/cmake/raytrace" ] &&
        [ -d "$P/lib" ]; then
        pass "make uninstall removes every installed file and our own directories, and keeps a file of the user's"
    else fail "make uninstall" "left: $left"; fi
else fail "make uninstall" "$(tail -3 "$T/uninstall.log")"; fi

# ---- the configuration stamp
B=$T/build
marker=$T/marker
rebuilt() { # rebuilt: an object of B is newer than the marker
    [ -n "$(find "$B/obj" -name '*.o' -newer "$marker" | head -1)" ]
}
if "$MAKE" -s BUILD="$B" "$B/libraytrace.a" "$B/raytrace-cli" >"$T/b.log" 2>&1; then
    touch "$marker"
    sleep 1
    "$MAKE" -s BUILD="$B" "$B/libraytrace.a" "$B/raytrace-cli" >/dev/null 2>&1
    if rebuilt; then fail "a second make rebuilds nothing" "objects were recompiled"
    else pass "a second make with the same configuration rebuilds nothing"; fi
    for change in OPT=-O1 CFLAGS=-DRT_PACKAGE_TEST; do
        touch "$marker"
        sleep 1
        "$MAKE" -s BUILD="$B" "$change" "$B/libraytrace.a" >/dev/null 2>&1
        if rebuilt; then pass "make $change after make rebuilds the library"
        else fail "make $change rebuilds" "no object was recompiled"; fi
    done
    F=$T/float-prefix
    if "$MAKE" -s BUILD="$B" REAL=float PREFIX="$F" install >"$T/float.log" 2>&1; then
        if "$F/bin/raytrace-cli" --version | grep -q 'rt_real = float'; then pass "make REAL=float install after make: the CLI is float"
        else fail "REAL=float install: CLI" "$("$F/bin/raytrace-cli" --version)"; fi
        if grep -q '^Cflags:.*-DRT_REAL_FLOAT' "$F/lib/pkgconfig/raytrace.pc"; then pass "make REAL=float install: raytrace.pc has -DRT_REAL_FLOAT"
        else fail "REAL=float install: .pc" "$(grep Cflags "$F/lib/pkgconfig/raytrace.pc")"; fi
        # the float library accepts a program compiled with the .pc's flags
        # and refuses one compiled for double (rt_real's size is checked)
        if have pkg-config && "$CC" -std=c99 -o "$T/float_ok" examples/minimal.c \
            $(PKG_CONFIG_PATH="$F/lib/pkgconfig" pkg-config --cflags --libs raytrace) 2>"$T/cc.log"; then
            if LD_LIBRARY_PATH="$F/lib" "$T/float_ok" "$T/float.ppm" >/dev/null 2>&1; then
                pass "make REAL=float install: the library is float (a program built with the .pc's flags runs)"
            else fail "REAL=float install: library" "a program built with the float .pc failed"; fi
        elif have pkg-config; then fail "REAL=float: build with the .pc" "$(head -3 "$T/cc.log")"; fi
        if "$CC" -std=c99 -I"$F/include" -o "$T/float_bad" examples/minimal.c "$F/lib/libraytrace.a" -lm &&
            ! "$T/float_bad" "$T/bad.ppm" >/dev/null 2>&1; then
            pass "the float library refuses a program compiled for double (without the .pc's -DRT_REAL_FLOAT)"
        else fail "the float library refuses a double program" "it ran"; fi
    else fail "make REAL=float install after make" "$(tail -3 "$T/float.log")"; fi
else
    fail "build in $B" "$(tail -3 "$T/b.log")"
fi

# ---- a missing compiler or emulator is named, with what to install
N=$T/narrow-path
mkdir -p "$N"
for c in make sh sed grep cat printf cc; do
    p=$(command -v "$c") && ln -sf "$p" "$N/$c"
done
# refused NAME PATTERN MAKE-ARGS...: make with the narrow PATH fails, and
# says PATTERN
refused() {
    name_=$1 pattern_=$2
    shift 2
    if PATH=$N make -s BUILD="$T/nope" "$@" >/dev/null 2>"$T/refused.err"; then fail "$name_" "it succeeded"
    elif grep -q -F "$pattern_" "$T/refused.err"; then pass "$name_"
    else fail "$name_" "$(head -n 2 "$T/refused.err")"; fi
}
refused "make CC=no-such-cc stops at once, naming the compiler" \
    'CC=no-such-cc: no such compiler is installed' CC=no-such-cc all
refused "make TARGET=aarch64 without its cross compiler names it and the packages to install" \
    'aarch64-linux-gnu-gcc: no such compiler is installed (TARGET=aarch64: apt-get install gcc-aarch64-linux-gnu qemu-user)' \
    TARGET=aarch64 test
if cross=$(command -v aarch64-linux-gnu-gcc); then
    ln -sf "$cross" "$N/aarch64-linux-gnu-gcc"
    refused "make TARGET=aarch64 without qemu-aarch64 names the emulator and the packages to install" \
        'runs its programs under qemu-aarch64, which is not installed (apt-get install gcc-aarch64-linux-gnu qemu-user)' \
        TARGET=aarch64 test
else
    missing "make TARGET=aarch64 without qemu names it" aarch64-linux-gnu-gcc
fi
[ ! -e "$T/nope" ] && pass "nothing was built by the refused makes" || fail "nothing was built by the refused makes" "$T/nope exists"

summary_print "$passed" "$failed"
