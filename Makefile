# raytrace: libraytrace.a, raytrace-cli, tests and examples.
#   make                 build/libraytrace.a and build/raytrace-cli
#   make test            build and run every test (output ends "N passed, M failed")
#   make examples        build the example programs
#   make install         PREFIX=/usr/local DESTDIR=
#   make bench           run time against error: tables, CSV and SVG (tools/bench.c)
#   make stress          numerical stability, full size (tools/stress.c)
#   make TARGET=s390x test   cross build (s390x, aarch64, i686), run under qemu
#   make cross           make test for every cross target, in $(BUILD)/cross/<target>
#   make portable        the seed scene gives the same bytes everywhere (tests/test_portable.sh)
#   make fuzz            libFuzzer targets, FUZZ_SECONDS each (tests/fuzz/run.sh)
#   make coverage        gcov line coverage of src/ by make test (tests/coverage.sh)
#   make check-structure no include cycles, no undeclared exports, each shape kind in
#                        its own file (tools/check_*.sh)
#   make clean
# Variables: CC, BUILD (output directory, default build), REAL=double|float,
#            ISA=dispatch|portable (AVX2 copies of the lane loops picked at
#            load time on x86-64 glibc, or the portable loops alone),
#            OPT (optimisation flags, default -O2), SAN=1 (sanitizers),
#            TARGET (a cross target; sets CC, AR and RUN), TEST_CC (compiler
#            for the test programs, default CC), FUZZ_SECONDS (default 60).

# Cross targets: the Debian cross gcc for each, and qemu-user to run what it
# builds (binfmt is not assumed, so RUN names qemu). x87 arithmetic would
# round differently from every other target, so i686 uses SSE2.
CROSS_TARGETS = s390x aarch64 i686
CROSS_TRIPLE_s390x = s390x-linux-gnu
CROSS_TRIPLE_aarch64 = aarch64-linux-gnu
CROSS_TRIPLE_i686 = i686-linux-gnu
CROSS_QEMU_s390x = qemu-s390x
CROSS_QEMU_aarch64 = qemu-aarch64
CROSS_QEMU_i686 = qemu-i386
CROSS_CFLAGS_i686 = -msse2 -mfpmath=sse

TARGET ?=
ifneq ($(TARGET),)
CROSS_TRIPLE = $(CROSS_TRIPLE_$(TARGET))
ifeq ($(CROSS_TRIPLE),)
$(error TARGET must be one of $(CROSS_TARGETS))
endif
# override: a CC or RUN inherited from the command line of an outer make
# (make CC=clang cross) must not replace the cross compiler.
override CC := $(CROSS_TRIPLE)-gcc
override AR := $(CROSS_TRIPLE)-ar
override NM := $(CROSS_TRIPLE)-nm
override RUN := $(CROSS_QEMU_$(TARGET)) -L /usr/$(CROSS_TRIPLE)
TARGET_CFLAGS = $(CROSS_CFLAGS_$(TARGET))
BUILD ?= build/cross/$(TARGET)
endif

CC ?= cc
BUILD ?= build
REAL ?= double
OPT ?= -O2
SAN ?= 0
PREFIX ?= /usr/local
DESTDIR ?=
AR ?= ar
NM ?= nm
# Prefix for running built programs (an emulator for cross builds).
RUN ?=

ifeq ($(origin CC),default)
CC = cc
endif

# The version is kept in one place, the numbers of include/raytrace/version.h;
# the CLI prints it and raytrace.pc (below) carries it.
VERSION := $(shell sh tools/version.sh)

REAL_CFLAGS_double =
REAL_CFLAGS_float = -DRT_REAL_FLOAT
REAL_CFLAGS = $(REAL_CFLAGS_$(REAL))
ifeq ($(filter $(REAL),double float),)
$(error REAL must be double or float)
endif

# ISA=dispatch (the default): on x86-64 with glibc the lane loops are also
# built for AVX2 and picked at load time; ISA=portable builds the portable
# loops alone (src/hidden_internal.h, RTI_LANES). Both give the same bytes.
ISA ?= dispatch
ISA_CFLAGS_dispatch =
ISA_CFLAGS_portable = -DRT_ISA_PORTABLE
ISA_CFLAGS = $(ISA_CFLAGS_$(ISA))
ifeq ($(filter $(ISA),dispatch portable),)
$(error ISA must be dispatch or portable)
endif

# gcc evaluates float arithmetic in a wider type on some targets unless told
# not to; clang rejects the flag, so it goes to gcc only ("gcc version" in -v).
# Nothing in the library reads errno or the floating-point exception flags,
# so gcc and clang are told so: they may then vectorise the stream leaves'
# loops, which take square roots and divide, with every value unchanged
# (each operation is still the IEEE one, in the order written; no fast-math,
# no contraction). -fopenmp-simd makes them heed the loops' "omp simd"
# (RTI_SIMD), and links no OpenMP runtime. The pragma is a request: clang
# warns where it cannot honour it (as under the sanitizers), which is no
# error (-Wno-pass-failed).
cc_vector_flags = $(if $(filter 0,$(shell $(1) -v 2>&1 | grep -c -E '^gcc version|clang version')),,-fno-math-errno -fno-trapping-math -fopenmp-simd) \
                  $(if $(filter 0,$(shell $(1) -v 2>&1 | grep -c 'clang version')),,-Wno-pass-failed)
cc_family_flags = $(if $(filter 0,$(shell $(1) -v 2>&1 | grep -c '^gcc version')),,-fexcess-precision=fast)
CC_FLAGS_FAMILY := $(call cc_family_flags,$(CC)) $(call cc_vector_flags,$(CC))

# tcc 0.9.27 (x86-64) miscompiles long double: a double argument passed to a
# long double parameter arrives wrong when there are several, and
# `double - long double expression` subtracts the wrong way round. The library
# uses no long double, but the tests compute their references in it; so with
# tcc the library, the CLI and the examples are built with tcc and the test
# programs are compiled with cc (and linked by tcc against the tcc library).
CC_IS_TCC := $(shell $(CC) -v 2>&1 | grep -c '^tcc version')
ifneq ($(CC_IS_TCC),0)
TEST_CC ?= cc
endif
TEST_CC ?= $(CC)
ifeq ($(TEST_CC),$(CC))
TEST_FLAGS_FAMILY = $(CC_FLAGS_FAMILY)
else
TEST_FLAGS_FAMILY := $(call cc_family_flags,$(TEST_CC))
endif

SAN_FLAGS_1 = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# For the libFuzzer build (make fuzz): the library instrumented for coverage
# feedback; the fuzz programs add -fsanitize=fuzzer when they link.
SAN_FLAGS_fuzz = -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all \
                 -fno-omit-frame-pointer -g
SAN_FLAGS = $(SAN_FLAGS_$(SAN))

WARN = -Wall -Wextra -Wpedantic -Werror
CFLAGS_COMMON = -std=c99 $(WARN) $(OPT) -ffp-contract=off $(TARGET_CFLAGS) $(SAN_FLAGS) \
                $(REAL_CFLAGS) $(ISA_CFLAGS) -Iinclude $(CFLAGS)
CFLAGS_ALL = $(CFLAGS_COMMON) $(CC_FLAGS_FAMILY)
TEST_CFLAGS_ALL = $(CFLAGS_COMMON) $(TEST_FLAGS_FAMILY)
LDFLAGS_ALL = $(SAN_FLAGS) $(LDFLAGS)
LDLIBS_ALL = -lm $(LDLIBS)

LIB = $(BUILD)/libraytrace.a
CLI = $(BUILD)/raytrace-cli
SRCS = $(wildcard src/*.c)
OBJS = $(SRCS:src/%.c=$(BUILD)/obj/%.o)
HDRS = $(wildcard include/*.h include/raytrace/*.h src/*.h)
TEST_SRCS = $(wildcard tests/test_*.c)
TESTS = $(TEST_SRCS:tests/%.c=$(BUILD)/tests/%)
EXAMPLE_SRCS = $(wildcard examples/*.c)
EXAMPLES = $(EXAMPLE_SRCS:examples/%.c=$(BUILD)/examples/%)
CLI_SRCS = $(wildcard cli/*.c)

.PHONY: all lib cli test examples install clean bench stress tools cross portable fuzz fuzz-build check-headers \
        coverage check-structure $(CROSS_RUNS)
all: $(LIB) $(CLI)
lib: $(LIB)
cli: $(CLI)

$(BUILD)/obj/%.o: src/%.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -c -o $@ $<

$(LIB): $(OBJS)
	@mkdir -p $(dir $@)
	rm -f $@
	$(AR) rcs $@ $(OBJS)

# The CLI embeds examples/scenes/seed.scene, byte for byte, as a C string.
$(BUILD)/gen/seed_scene.h: examples/scenes/seed.scene tools/embed.sh
	@mkdir -p $(dir $@)
	sh tools/embed.sh rt_cli_seed_scene < examples/scenes/seed.scene > $@.tmp && mv $@.tmp $@

$(CLI): $(CLI_SRCS) $(wildcard cli/*.h) $(BUILD)/gen/seed_scene.h $(LIB) $(HDRS)
	$(CC) $(CFLAGS_ALL) -I$(BUILD)/gen -o $@ $(CLI_SRCS) $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

# Test programs are compiled with TEST_CC and linked by CC (see tcc above).
$(BUILD)/tests/%: tests/%.c tests/check.h tests/shorthand.h $(LIB) $(HDRS)
	@mkdir -p $(dir $@)
	$(TEST_CC) $(TEST_CFLAGS_ALL) -c -o $@.o $<
	$(CC) $(CFLAGS_ALL) -o $@ $@.o $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

$(BUILD)/examples/%: examples/%.c $(LIB) $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -o $@ $< $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

examples: $(EXAMPLES)

# Programs that are not unit tests: the benchmark and the stress test (which
# reports through tests/check.h).
$(BUILD)/tools/%: tools/%.c tests/check.h $(LIB) $(HDRS)
	@mkdir -p $(dir $@)
	$(TEST_CC) $(TEST_CFLAGS_ALL) -Itests -c -o $@.o $<
	$(CC) $(CFLAGS_ALL) -o $@ $@.o $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

tools: $(BUILD)/tools/stress $(BUILD)/tools/bench

# Both precisions: the float library is built beside the double one.
stress: $(BUILD)/tools/stress
	$(MAKE) --no-print-directory REAL=float BUILD=$(BUILD)/float $(BUILD)/float/tools/stress
	@status=0; $(RUN) $(BUILD)/tools/stress --full || status=1; \
	$(RUN) $(BUILD)/float/tools/stress --full || status=1; exit $$status

bench: $(BUILD)/tools/bench $(CLI)
	$(MAKE) --no-print-directory REAL=float BUILD=$(BUILD)/float $(BUILD)/float/tools/bench
	BUILD="$(BUILD)" sh tools/bench.sh

# Each test program (and the end-to-end script tests/test_cli.sh) prints
# "N passed, M failed" (tests/check.h, tools/summary.sh); tests/run.sh adds
# them up and fails if any program failed or crashed.
test: $(TESTS) $(EXAMPLES) $(CLI) $(BUILD)/tools/stress $(BUILD)/raytrace.pc
	@BUILD="$(BUILD)" RUN="$(RUN)" sh tests/run.sh $(TESTS) $(BUILD)/tools/stress tests/test_examples.sh \
	    tests/test_cli.sh tests/test_split.sh tests/test_docs.sh tests/test_structure.sh

# Every cross target, each in its own build directory; with -j2 two run at
# once. Each target's output is kept in $(BUILD)/cross/<target>.log and shown
# when it is done; the last line adds up their "N passed, M failed"
# (tools/summary.sh).
CROSS_RUNS = $(CROSS_TARGETS:%=cross-%)
cross: $(CROSS_RUNS)
	@sh -c '. tools/summary.sh && summary_total "$$@"' sh $(CROSS_TARGETS:%=$(BUILD)/cross/%.log)

$(CROSS_RUNS): cross-%:
	@mkdir -p $(BUILD)/cross
	+@$(MAKE) --no-print-directory TARGET=$* BUILD=$(BUILD)/cross/$* test >$(BUILD)/cross/$*.log 2>&1; \
	    st=$$?; echo "=== make TARGET=$* test"; cat $(BUILD)/cross/$*.log; exit $$st

# Small renders for tests/test_portable.sh: the embedded seed scene at
# 160x120 and each example scene at 80x60, as PPM or PFM.
$(BUILD)/render/seed.ppm $(BUILD)/render/seed.pfm: $(CLI)
	@mkdir -p $(dir $@)
	$(RUN) $(CLI) -q -W 160 -H 120 -o $@

# (two rules: a pattern rule with two targets would make both in one go)
$(BUILD)/render/%.ppm: examples/scenes/%.scene $(CLI)
	@mkdir -p $(dir $@)
	$(RUN) $(CLI) -q -W 80 -H 60 -o $@ $<

$(BUILD)/render/%.pfm: examples/scenes/%.scene $(CLI)
	@mkdir -p $(dir $@)
	$(RUN) $(CLI) -q -W 80 -H 60 -o $@ $<

# (+: the script's makes share this one's job slots)
portable:
	+@BUILD="$(BUILD)" MAKE="$(MAKE)" sh tests/test_portable.sh

# libFuzzer (clang): the library, the scene parser, the image readers and the
# CLI's option parser, instrumented, in $(BUILD)/fuzz.
FUZZ_SECONDS ?= 60
FUZZ_CC ?= clang
FUZZ_TARGETS = scene image args obj ply
FUZZ_LINK = -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
fuzz:
	@$(MAKE) --no-print-directory CC=$(FUZZ_CC) SAN=fuzz OPT=-O1 BUILD=$(BUILD)/fuzz fuzz-build
	@BUILD="$(BUILD)/fuzz" FUZZ_SECONDS="$(FUZZ_SECONDS)" sh tests/fuzz/run.sh $(FUZZ_TARGETS)

fuzz-build: $(FUZZ_TARGETS:%=$(BUILD)/fuzz_%)

$(BUILD)/fuzz_args: tests/fuzz/fuzz_args.c cli/options.c cli/options.h cli/escape.c cli/escape.h $(LIB) $(HDRS)
	$(CC) $(CFLAGS_ALL) -Icli -o $@ tests/fuzz/fuzz_args.c cli/options.c cli/escape.c $(LIB) $(FUZZ_LINK) $(LDLIBS_ALL)

$(BUILD)/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz_mesh.h $(LIB) $(HDRS)
	$(CC) $(CFLAGS_ALL) -o $@ $< $(LIB) $(FUZZ_LINK) $(LDLIBS_ALL)

# Line coverage of src/ by make test (unit tests, quick stress, examples, CLI).
coverage:
	@mkdir -p $(BUILD)/coverage/obj
	@find $(BUILD)/coverage -name '*.gcda' -exec rm -f {} +
	+@$(MAKE) --no-print-directory CC=gcc OPT=-O0 SAN=0 ISA=portable BUILD=$(BUILD)/coverage \
	    CFLAGS="--coverage $(CFLAGS)" LDFLAGS="--coverage $(LDFLAGS)" test; st=$$?; \
	sh tests/coverage.sh $(BUILD)/coverage/obj $(SRCS) && exit $$st

# The structure of the library: no include cycle between modules (a module
# is src/foo.c, src/foo_internal.h and include/raytrace/foo.h) or files, and
# no global symbol in $(LIB) that include/ does not declare. Not yet part of
# make test.
check-structure: $(LIB)
	@status=0; sh tools/check_includes.sh . || status=1; \
	NM="$(NM)" sh tools/check_exports.sh $(LIB) include || status=1; \
	sh tools/check_kinds.sh . || status=1; exit $$status

# Every public header alone as C99 and as C++11, and examples/minimal.cpp
# built as C++ and run (needs a C++ compiler, $(CXX); CI runs it).
check-headers: $(LIB) $(BUILD)/examples/minimal
	@sh tools/check_headers.sh "$(CC)" "$(CXX)" "$(BUILD)"

# raytrace.pc, for PREFIX: make install writes it (write_pc FILE), and
# $(BUILD)/raytrace.pc is the same for the PREFIX of the build, which
# tests/test_docs.sh checks against raytrace-cli --version.
REAL_PC_CFLAGS = $(REAL_CFLAGS)
write_pc = test -n "$(VERSION)" || { echo "include/raytrace/version.h: no RT_VERSION_MAJOR/MINOR/PATCH" >&2; exit 1; }; \
	printf '%s\n' 'prefix=$(PREFIX)' 'includedir=$${prefix}/include' 'libdir=$${prefix}/lib' '' \
	  'Name: raytrace' 'Description: portable single-threaded Whitted-style ray tracer' \
	  'Version: $(VERSION)' 'Cflags: -I$${includedir} $(REAL_PC_CFLAGS)' 'Libs: -L$${libdir} -lraytrace -lm' \
	  > $(1)

$(BUILD)/raytrace.pc: include/raytrace/version.h tools/version.sh Makefile
	@mkdir -p $(dir $@)
	@$(call write_pc,$@.tmp) && mv $@.tmp $@

install: all
	mkdir -p $(DESTDIR)$(PREFIX)/lib/pkgconfig $(DESTDIR)$(PREFIX)/include/raytrace $(DESTDIR)$(PREFIX)/bin
	cp $(LIB) $(DESTDIR)$(PREFIX)/lib/
	cp include/raytrace.h $(DESTDIR)$(PREFIX)/include/
	cp include/raytrace/*.h $(DESTDIR)$(PREFIX)/include/raytrace/
	if [ -f $(CLI) ]; then cp $(CLI) $(DESTDIR)$(PREFIX)/bin/; fi
	$(call write_pc,$(DESTDIR)$(PREFIX)/lib/pkgconfig/raytrace.pc)

clean:
	rm -rf $(BUILD)
