#!/bin/sh
# package.sh pc|cmake|cmake-version: prints what make install writes for a C
# or CMake user to find the library: raytrace.pc, or the CMake package's
# raytraceConfig.cmake and raytraceConfigVersion.cmake. From the
# environment: VERSION (MAJOR.MINOR.PATCH), PREFIX, REAL_CFLAGS (what every
# user of the library must be compiled with: -DRT_REAL_FLOAT for a float
# build), SHARED (1: libraytrace.so is installed too) and SONAME.
#
# raytrace.pc links the shared library where there is one, which brings in
# libm itself, so -lm is then only for --static (Libs.private). The CMake
# package finds everything relative to its own directory (PREFIX/lib/cmake/
# raytrace), so an installed tree may be moved.
set -eu
: "${VERSION:?}" "${PREFIX:?}" "${SHARED:?}" "${SONAME:?}"
real_cflags=${REAL_CFLAGS:-}
major=${VERSION%%.*}

case ${1:-} in
pc)
    printf '%s\n' "prefix=$PREFIX" 'includedir=${prefix}/include' 'libdir=${prefix}/lib' '' \
        'Name: raytrace' 'Description: portable single-threaded Whitted-style ray tracer' \
        "Version: $VERSION" "Cflags: -I\${includedir}${real_cflags:+ $real_cflags}"
    if [ "$SHARED" = 1 ]; then
        printf '%s\n' 'Libs: -L${libdir} -lraytrace' 'Libs.private: -lm'
    else
        printf '%s\n' 'Libs: -L${libdir} -lraytrace -lm'
    fi
    ;;
cmake)
    defs=$(printf '%s\n' "$real_cflags" | sed -n 's/^-D//p')
    cat <<END
# The CMake package of raytrace $VERSION (written by make install).
#   find_package(raytrace $major.0 REQUIRED)
#   target_link_libraries(app PRIVATE raytrace::raytrace)
# raytrace::raytrace is the shared library where one is installed, else the
# static one; raytrace::raytrace_static is always the static library.
# raytrace_REAL says the precision of rt_real (double or float); the targets
# carry the definition a float library needs.
get_filename_component(_raytrace_prefix "\${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
set(raytrace_REAL "$(if [ -n "$defs" ]; then echo float; else echo double; fi)")
set(raytrace_INCLUDE_DIRS "\${_raytrace_prefix}/include")
if(NOT TARGET raytrace::raytrace_static)
  add_library(raytrace::raytrace_static STATIC IMPORTED)
  set_target_properties(raytrace::raytrace_static PROPERTIES
    IMPORTED_LOCATION "\${_raytrace_prefix}/lib/libraytrace.a"
    INTERFACE_INCLUDE_DIRECTORIES "\${_raytrace_prefix}/include"
    INTERFACE_COMPILE_DEFINITIONS "$defs"
    INTERFACE_LINK_LIBRARIES "m")
endif()
if(NOT TARGET raytrace::raytrace)
  if(EXISTS "\${_raytrace_prefix}/lib/$SONAME")
    add_library(raytrace::raytrace SHARED IMPORTED)
    set_target_properties(raytrace::raytrace PROPERTIES
      IMPORTED_LOCATION "\${_raytrace_prefix}/lib/libraytrace.so.$VERSION"
      IMPORTED_SONAME "$SONAME"
      INTERFACE_INCLUDE_DIRECTORIES "\${_raytrace_prefix}/include"
      INTERFACE_COMPILE_DEFINITIONS "$defs")
  else()
    add_library(raytrace::raytrace INTERFACE IMPORTED)
    set_target_properties(raytrace::raytrace PROPERTIES
      INTERFACE_LINK_LIBRARIES raytrace::raytrace_static)
  endif()
endif()
unset(_raytrace_prefix)
END
    ;;
cmake-version)
    cat <<END
# The version of the raytrace package: a request for $major.x at most
# $VERSION is met (a new major version may change the API).
set(PACKAGE_VERSION "$VERSION")
if(NOT PACKAGE_FIND_VERSION)
  set(PACKAGE_VERSION_COMPATIBLE TRUE)
elseif(PACKAGE_FIND_VERSION VERSION_GREATER PACKAGE_VERSION OR
       NOT PACKAGE_FIND_VERSION_MAJOR STREQUAL "$major")
  set(PACKAGE_VERSION_COMPATIBLE FALSE)
else()
  set(PACKAGE_VERSION_COMPATIBLE TRUE)
  if(PACKAGE_FIND_VERSION STREQUAL PACKAGE_VERSION)
    set(PACKAGE_VERSION_EXACT TRUE)
  endif()
endif()
END
    ;;
*)
    echo "usage: package.sh pc|cmake|cmake-version" >&2
    exit 2
    ;;
esac
