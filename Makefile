# raytrace: libraytrace.a, raytrace-cli, tests and examples.
#   make                 build/libraytrace.a and build/raytrace-cli
#   make test            build and run every test (output ends "N passed, M failed")
#   make examples        build the example programs
#   make install         PREFIX=/usr/local DESTDIR=
#   make bench           run time against error: tables, CSV and SVG (tools/bench.c)
#   make stress          numerical stability, full size (tools/stress.c)
#   make TARGET=s390x test   cross build (s390x, aarch64, i686), run under qemu
#   make TARGET=mingw64 test Windows build (mingw-w64), run under Wine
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
CROSS_CFLAGS_i686 = -msse2 -mfpmath=sse
# (what to install for each, on Debian and Ubuntu)
CROSS_PACKAGES_s390x = gcc-s390x-linux-gnu qemu-user
CROSS_PACKAGES_aarch64 = gcc-aarch64-linux-gnu qemu-user
CROSS_PACKAGES_i686 = gcc-i686-linux-gnu qemu-user
CROSS_EMULATOR_s390x = qemu-s390x
CROSS_EMULATOR_aarch64 = qemu-aarch64
CROSS_EMULATOR_i686 = qemu-i386
CROSS_EMULATOR_mingw64 = wine
CROSS_RUN_s390x = qemu-s390x -L /usr/s390x-linux-gnu
CROSS_RUN_aarch64 = qemu-aarch64 -L /usr/aarch64-linux-gnu
CROSS_RUN_i686 = qemu-i386 -L /usr/i686-linux-gnu
# Windows (x86-64): the mingw-w64 cross compiler, its programs (.exe) run
# under Wine (its own messages off); make TARGET=mingw64 test is the whole
# suite. Not part of make cross (CI runs it as a suite of its own).
WINDOWS_TARGETS = mingw64
CROSS_TRIPLE_mingw64 = x86_64-w64-mingw32
# (Wine names files in the Unix locale's encoding: under LC_ALL=C, as CI
# sets it, a UTF-8 name could not be made, so the runs use C.UTF-8)
CROSS_RUN_mingw64 = env LC_ALL=C.UTF-8 wine
CROSS_PACKAGES_mingw64 = gcc-mingw-w64-x86-64 wine wine64
EXE_mingw64 = .exe

TARGET ?=
ifneq ($(TARGET),)
CROSS_TRIPLE = $(CROSS_TRIPLE_$(TARGET))
ifeq ($(CROSS_TRIPLE),)
$(error TARGET must be one of $(CROSS_TARGETS) $(WINDOWS_TARGETS))
endif
# override: a CC or RUN inherited from the command line of an outer make
# (make CC=clang cross) must not replace the cross compiler.
override CC := $(CROSS_TRIPLE)-gcc
override AR := $(CROSS_TRIPLE)-ar
override NM := $(CROSS_TRIPLE)-nm
override RUN := $(CROSS_RUN_$(TARGET))
export WINEDEBUG = -all
TARGET_CFLAGS = $(CROSS_CFLAGS_$(TARGET))
BUILD ?= build/cross/$(TARGET)
endif
# The file name suffix of a program ("" but for Windows).
EXE = $(EXE_$(TARGET))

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

# A compiler (or, for a cross target, its emulator) that is not installed
# stops the build at once, naming it, rather than failing in the first
# recipe (make clean needs neither).
ifneq ($(filter-out clean,$(or $(MAKECMDGOALS),all)),)
ifeq ($(shell command -v $(firstword $(CC)) 2>/dev/null),)
$(error CC=$(CC): no such compiler is installed$(if $(TARGET), (TARGET=$(TARGET): apt-get install $(CROSS_PACKAGES_$(TARGET)))))
endif
ifneq ($(TARGET),)
ifeq ($(shell command -v $(CROSS_EMULATOR_$(TARGET)) 2>/dev/null),)
$(error TARGET=$(TARGET) runs its programs under $(CROSS_EMULATOR_$(TARGET)), which is not installed (apt-get install $(CROSS_PACKAGES_$(TARGET))))
endif
endif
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

# The library's objects are position-independent, so that the static library
# too can go into a shared object (a plugin, a Python extension), and with
# gcc and clang only the functions the public headers mark RT_API
# (include/raytrace/api.h) have default visibility.
cc_is_gnu = $(if $(filter 0,$(shell $(1) -v 2>&1 | grep -c -E '^gcc version|clang version')),,yes)
LIB_CFLAGS = -fPIC $(if $(call cc_is_gnu,$(CC)),-fvisibility=hidden)

# SHARED=1 (the default where the target is ELF: Linux and the BSDs) also
# builds libraytrace.so.$(VERSION), whose soname is libraytrace.so.MAJOR, and
# its two links; SHARED=0 builds the static library alone.
VERSION_MAJOR = $(firstword $(subst ., ,$(VERSION)))
CC_MACHINE := $(shell $(CC) -dumpmachine 2>/dev/null)
SHARED ?= $(if $(findstring mingw,$(CC_MACHINE))$(findstring cygwin,$(CC_MACHINE))$(findstring darwin,$(CC_MACHINE)),0,1)
SONAME = libraytrace.so.$(VERSION_MAJOR)
SO = $(BUILD)/libraytrace.so.$(VERSION)
SO_LINKS = $(BUILD)/$(SONAME) $(BUILD)/libraytrace.so
SHARED_TARGETS_1 = $(SO) $(SO_LINKS)
SHARED_TARGETS = $(SHARED_TARGETS_$(SHARED))

# The configuration of the build, recorded in $(BUILD)/config: everything
# compiled depends on it, and it is rewritten only when its text changes, so
# `make REAL=float` after `make` (or another CC, OPT, SAN, ISA, TARGET,
# CFLAGS, ...) rebuilds what the change affects, and nothing else is redone.
CONFIG = $(BUILD)/config
CONFIG_TEXT = CC=$(CC) TEST_CC=$(TEST_CC) AR=$(AR) TARGET=$(TARGET) REAL=$(REAL) ISA=$(ISA) \
              OPT=$(OPT) SAN=$(SAN) SHARED=$(SHARED) CFLAGS=$(CFLAGS) LDFLAGS=$(LDFLAGS) LDLIBS=$(LDLIBS)
shell_quote = '$(subst ','\'',$(1))'

LIB = $(BUILD)/libraytrace.a
CLI = $(BUILD)/raytrace-cli$(EXE)
SRCS = $(wildcard src/*.c)
OBJS = $(SRCS:src/%.c=$(BUILD)/obj/%.o)
HDRS = $(wildcard include/*.h include/raytrace/*.h src/*.h)
TEST_SRCS = $(wildcard tests/test_*.c)
TESTS = $(TEST_SRCS:tests/%.c=$(BUILD)/tests/%$(EXE))
EXAMPLE_SRCS = $(wildcard examples/*.c)
EXAMPLES = $(EXAMPLE_SRCS:examples/%.c=$(BUILD)/examples/%$(EXE))
CLI_SRCS = $(wildcard cli/*.c)

.PHONY: all lib cli test examples install uninstall clean bench stress tools cross portable fuzz fuzz-build \
        check-headers check-package package coverage check-structure run FORCE $(CROSS_RUNS)
all: $(LIB) $(SHARED_TARGETS) $(CLI)
lib: $(LIB) $(SHARED_TARGETS)
cli: $(CLI)

$(CONFIG): FORCE
	@mkdir -p $(dir $@)
	@printf '%s\n' $(call shell_quote,$(CONFIG_TEXT)) > $@.tmp; \
	if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi
FORCE:

$(BUILD)/obj/%.o: src/%.c $(HDRS) $(CONFIG)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) $(LIB_CFLAGS) -c -o $@ $<

$(LIB): $(OBJS)
	@mkdir -p $(dir $@)
	rm -f $@
	$(AR) rcs $@ $(OBJS)

$(SO): $(OBJS)
	$(CC) -shared -Wl,-soname,$(SONAME) -o $@ $(OBJS) $(LDFLAGS_ALL) $(LDLIBS_ALL)

$(SO_LINKS): $(SO)
	ln -sf $(notdir $(SO)) $@

# The CLI embeds examples/scenes/seed.scene, byte for byte, as a C string.
$(BUILD)/gen/seed_scene.h: examples/scenes/seed.scene tools/embed.sh
	@mkdir -p $(dir $@)
	sh tools/embed.sh rt_cli_seed_scene < examples/scenes/seed.scene > $@.tmp && mv $@.tmp $@

$(CLI): $(CLI_SRCS) $(wildcard cli/*.h) $(BUILD)/gen/seed_scene.h $(LIB) $(HDRS) $(CONFIG)
	$(CC) $(CFLAGS_ALL) -I$(BUILD)/gen -o $@ $(CLI_SRCS) $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

# Test programs are compiled with TEST_CC and linked by CC (see tcc above).
$(BUILD)/tests/%$(EXE): tests/%.c $(wildcard tests/*.h) $(LIB) $(HDRS) $(CONFIG)
	@mkdir -p $(dir $@)
	$(TEST_CC) $(TEST_CFLAGS_ALL) -c -o $@.o $<
	$(CC) $(CFLAGS_ALL) -o $@ $@.o $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

$(BUILD)/examples/%$(EXE): examples/%.c $(LIB) $(HDRS) $(CONFIG)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -o $@ $< $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

examples: $(EXAMPLES)

# Programs that are not unit tests: the benchmark and the stress test (which
# reports through tests/check.h).
$(BUILD)/tools/%$(EXE): tools/%.c tests/check.h $(LIB) $(HDRS) $(CONFIG)
	@mkdir -p $(dir $@)
	$(TEST_CC) $(TEST_CFLAGS_ALL) -Itests -c -o $@.o $<
	$(CC) $(CFLAGS_ALL) -o $@ $@.o $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

tools: $(BUILD)/tools/stress$(EXE) $(BUILD)/tools/bench$(EXE)

# Both precisions: the float library is built beside the double one.
stress: $(BUILD)/tools/stress$(EXE)
	$(MAKE) --no-print-directory REAL=float BUILD=$(BUILD)/float $(BUILD)/float/tools/stress$(EXE)
	@status=0; $(RUN) $(BUILD)/tools/stress$(EXE) --full || status=1; \
	$(RUN) $(BUILD)/float/tools/stress$(EXE) --full || status=1; exit $$status

bench: $(BUILD)/tools/bench $(CLI)
	$(MAKE) --no-print-directory REAL=float BUILD=$(BUILD)/float $(BUILD)/float/tools/bench
	BUILD="$(BUILD)" sh tools/bench.sh

# Each test program (and the end-to-end script tests/test_cli.sh) prints
# "N passed, M failed" (tests/check.h, tools/summary.sh); tests/run.sh adds
# them up and fails if any program failed or crashed.
test: $(TESTS) $(EXAMPLES) $(CLI) $(BUILD)/tools/stress$(EXE) $(BUILD)/raytrace.pc $(SHARED_TARGETS)
	@BUILD="$(BUILD)" RUN="$(RUN)" EXE="$(EXE)" CC="$(CC)" NM="$(NM)" CFLAGS_ALL="$(CFLAGS_ALL)" LDFLAGS_ALL="$(LDFLAGS_ALL)" \
	    sh tests/run.sh tests/test_shared.sh $(TESTS) $(BUILD)/tools/stress$(EXE) tests/test_examples.sh \
	    tests/test_cli.sh tests/test_split.sh tests/test_png.sh tests/test_docs.sh tests/test_structure.sh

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
check-headers: $(LIB) $(BUILD)/examples/minimal$(EXE)
	@sh tools/check_headers.sh "$(CC)" "$(CXX)" "$(BUILD)"

# What make install writes: raytrace.pc (tools/package.sh pc) and the CMake
# package (tools/package.sh cmake) for PREFIX, and the man pages, made from
# raytrace-cli --help and from the headers' own comments (tools/man.sh).
# $(BUILD)/raytrace.pc is the same for the PREFIX of the build, which
# tests/test_docs.sh checks against raytrace-cli --version; each is rewritten
# only when its text changes.
PACKAGE_VARS = VERSION="$(VERSION)" PREFIX="$(PREFIX)" REAL_CFLAGS="$(REAL_CFLAGS)" SHARED="$(SHARED)" \
               SONAME="$(SONAME)"
update = if cmp -s $(1).tmp $(1); then rm -f $(1).tmp; else mv $(1).tmp $(1); fi

$(BUILD)/raytrace.pc: FORCE $(CONFIG)
	@$(PACKAGE_VARS) sh tools/package.sh pc > $@.tmp && $(call update,$@)

$(BUILD)/cmake/raytraceConfig.cmake: FORCE $(CONFIG)
	@mkdir -p $(dir $@)
	@$(PACKAGE_VARS) sh tools/package.sh cmake > $@.tmp && $(call update,$@)

$(BUILD)/cmake/raytraceConfigVersion.cmake: FORCE $(CONFIG)
	@mkdir -p $(dir $@)
	@$(PACKAGE_VARS) sh tools/package.sh cmake-version > $@.tmp && $(call update,$@)

# (the date of a page is that of the last commit, where the sources are a
# git clone)
MAN_DATE := $(shell git log -1 --format=%cs 2>/dev/null)
$(BUILD)/man/raytrace-cli.1: $(CLI) tools/man.sh
	@mkdir -p $(dir $@)
	$(RUN) $(CLI) --help > $@.help && VERSION="$(VERSION)" DATE="$(MAN_DATE)" sh tools/man.sh cli $@.help > $@.tmp && mv $@.tmp $@

$(BUILD)/man/raytrace.3: include/raytrace.h $(HDRS) tools/man.sh
	@mkdir -p $(dir $@)
	VERSION="$(VERSION)" DATE="$(MAN_DATE)" sh tools/man.sh api include > $@.tmp && mv $@.tmp $@

PACKAGE_FILES = $(BUILD)/raytrace.pc $(BUILD)/cmake/raytraceConfig.cmake \
                $(BUILD)/cmake/raytraceConfigVersion.cmake $(BUILD)/man/raytrace-cli.1 $(BUILD)/man/raytrace.3
package: all $(PACKAGE_FILES)

# Installed: lib/libraytrace.a, lib/libraytrace.so.VERSION with its links
# .so.MAJOR and .so (SHARED=1), include/raytrace.h and include/raytrace/,
# bin/raytrace-cli, lib/pkgconfig/raytrace.pc, lib/cmake/raytrace/ and
# share/man/man1/raytrace-cli.1, man3/raytrace.3. make uninstall removes
# exactly these (the headers of this version) and the two directories of
# our own, include/raytrace and lib/cmake/raytrace, when it leaves them
# empty (never lib/, bin/ or another shared one). With DESTDIR empty,
# ldconfig refreshes the loader's cache where it can.
DEST = $(DESTDIR)$(PREFIX)
install: package
	mkdir -p $(DEST)/lib/pkgconfig $(DEST)/lib/cmake/raytrace $(DEST)/include/raytrace $(DEST)/bin \
	    $(DEST)/share/man/man1 $(DEST)/share/man/man3
	cp $(LIB) $(DEST)/lib/
	if [ "$(SHARED)" = 1 ]; then cp $(SO) $(DEST)/lib/ && \
	    ln -sf $(notdir $(SO)) $(DEST)/lib/$(SONAME) && ln -sf $(SONAME) $(DEST)/lib/libraytrace.so; fi
	cp include/raytrace.h $(DEST)/include/
	cp include/raytrace/*.h $(DEST)/include/raytrace/
	cp $(CLI) $(DEST)/bin/
	cp $(BUILD)/raytrace.pc $(DEST)/lib/pkgconfig/
	cp $(BUILD)/cmake/raytraceConfig.cmake $(BUILD)/cmake/raytraceConfigVersion.cmake $(DEST)/lib/cmake/raytrace/
	cp $(BUILD)/man/raytrace-cli.1 $(DEST)/share/man/man1/
	cp $(BUILD)/man/raytrace.3 $(DEST)/share/man/man3/
	@if [ -z "$(DESTDIR)" ] && [ "$(SHARED)" = 1 ] && command -v ldconfig >/dev/null 2>&1 && \
	    [ -w /etc/ld.so.cache ]; then ldconfig; fi

uninstall:
	rm -f $(DEST)/lib/libraytrace.a $(DEST)/lib/libraytrace.so $(DEST)/lib/libraytrace.so.$(VERSION_MAJOR) \
	    $(DEST)/lib/libraytrace.so.$(VERSION) $(DEST)/include/raytrace.h \
	    $(patsubst include/%,$(DEST)/include/%,$(wildcard include/raytrace/*.h)) $(DEST)/bin/raytrace-cli \
	    $(DEST)/lib/pkgconfig/raytrace.pc $(DEST)/lib/cmake/raytrace/raytraceConfig.cmake \
	    $(DEST)/lib/cmake/raytrace/raytraceConfigVersion.cmake $(DEST)/share/man/man1/raytrace-cli.1 \
	    $(DEST)/share/man/man3/raytrace.3
	-@rmdir $(DEST)/include/raytrace $(DEST)/lib/cmake/raytrace 2>/dev/null; true

# The package as a user meets it (tests/test_package.sh): make install into
# a fresh prefix, a program built against it with pkg-config (shared and
# --static) and with CMake, man pages linted, make uninstall leaving nothing,
# REAL=float installing a float library, .pc and CLI, and the build stamp
# rebuilding on a change of configuration. CI runs it.
check-package: all
	@BUILD="$(BUILD)" MAKE="$(MAKE)" CC="$(CC)" sh tests/test_package.sh

# Builds the CLI and renders the embedded seed scene (make run OUT=file).
OUT ?= seed.png
run: $(CLI)
	$(RUN) $(CLI) -o $(OUT)
	@echo "make run: the seed scene is rendered in $(abspath $(OUT))"

clean:
	rm -rf $(BUILD)
