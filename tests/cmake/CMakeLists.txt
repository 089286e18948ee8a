# A program built with CMake against an installed raytrace (tests/test_package.sh):
#   cmake -S tests/cmake -B DIR -DCMAKE_PREFIX_PATH=PREFIX [-DRAYTRACE_VERSION=V]
# builds examples/minimal.c twice, against raytrace::raytrace (the shared
# library where installed) and raytrace::raytrace_static.
cmake_minimum_required(VERSION 3.10)
project(raytrace_package_test C)
set(RAYTRACE_VERSION "0.1" CACHE STRING "the version asked of find_package")
find_package(raytrace ${RAYTRACE_VERSION} REQUIRED)
message(STATUS "raytrace ${raytrace_VERSION}, rt_real = ${raytrace_REAL}")
add_executable(minimal ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/minimal.c)
target_link_libraries(minimal PRIVATE raytrace::raytrace)
add_executable(minimal_static ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/minimal.c)
target_link_libraries(minimal_static PRIVATE raytrace::raytrace_static)
