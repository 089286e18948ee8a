#!/bin/sh
# version.sh: prints the version, MAJOR.MINOR.PATCH, from the one place it is
# given, include/raytrace/version.h (for the Makefile and the test scripts).
# Run from the repository root; prints nothing if the header lacks a number.
h=include/raytrace/version.h
major=$(sed -n 's/^#define RT_VERSION_MAJOR \([0-9][0-9]*\)$/\1/p' "$h")
minor=$(sed -n 's/^#define RT_VERSION_MINOR \([0-9][0-9]*\)$/\1/p' "$h")
patch=$(sed -n 's/^#define RT_VERSION_PATCH \([0-9][0-9]*\)$/\1/p' "$h")
[ -n "$major" ] && [ -n "$minor" ] && [ -n "$patch" ] && echo "$major.$minor.$patch"
