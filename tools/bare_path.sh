#!/bin/sh
# bare_path.sh DIR: fills DIR with links to the commands a bare machine with
# a C compiler and make has, and nothing else: the shell, the POSIX
# utilities (coreutils, sed, grep, awk, find, diff/cmp, script), make, and
# the C compiler `cc` with its assembler and linker (binutils). CI runs
# `make run` and `make test` of a fresh clone with PATH=DIR, so that they
# are known to need nothing more (no python, pkg-config, image tools,
# other compilers): what a test needs beyond this it must skip. Debian and
# Ubuntu (dpkg lists each package's files); POSIX sh.
set -eu
[ $# -eq 1 ] || { echo "usage: bare_path.sh DIR" >&2; exit 2; }
dir=$1
command -v dpkg >/dev/null 2>&1 || { echo "bare_path.sh: needs dpkg (Debian, Ubuntu)" >&2; exit 2; }
cc_real=$(readlink -f "$(command -v cc)") || { echo "bare_path.sh: no cc" >&2; exit 2; }
cc_pkg=$(dpkg -S "$cc_real" | sed 's/:.*//')
arch_binutils=$(dpkg -S "$(readlink -f "$(command -v as)")" | sed 's/:.*//')
rm -rf "$dir" && mkdir -p "$dir"
for pkg in dash bash coreutils sed grep mawk findutils diffutils bsdutils util-linux make binutils \
    "$arch_binutils" "$cc_pkg"; do
    dpkg -L "$pkg" 2>/dev/null | grep -E '^(/usr)?/s?bin/[^/]+$' || true
done | while read -r f; do
    name=${f##*/}
    [ -e "$f" ] && [ ! -e "$dir/$name" ] && ln -s "$f" "$dir/$name"
    true
done
ln -sf "$cc_real" "$dir/cc"
[ -e "$dir/gcc" ] || ln -s "$cc_real" "$dir/gcc"
[ -e "$dir/sh" ] || ln -s "$(readlink -f /bin/sh)" "$dir/sh"
[ -e "$dir/awk" ] || ln -s "$(readlink -f "$(command -v awk)")" "$dir/awk"
echo "bare_path.sh: $(ls "$dir" | wc -l | tr -d ' ') commands in $dir"
