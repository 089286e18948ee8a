# raytrace: libraytrace.a, raytrace-cli, tests and examples.
#   make                 build/libraytrace.a and build/raytrace-cli
#   make test            build and run every test (output ends "N passed, M failed")
#   make examples        build the example programs
#   make install         PREFIX=/usr/local DESTDIR=
#   make bench           run time against error: tables, CSV and SVG (tests/bench.c)
#   make stress          numerical stability, full size (tests/stress.c)
#   make clean
# Variables: CC, BUILD (output directory, default build), REAL=double|float,
#            OPT (optimisation flags, default -O2), SAN=1 (sanitizers).

CC ?= cc
BUILD ?= build
REAL ?= double
OPT ?= -O2
SAN ?= 0
PREFIX ?= /usr/local
DESTDIR ?=
AR ?= ar
# Prefix for running built programs (an emulator for cross builds).
RUN ?=

ifeq ($(origin CC),default)
CC = cc
endif

REAL_CFLAGS_double =
REAL_CFLAGS_float = -DRT_REAL_FLOAT
REAL_CFLAGS = $(REAL_CFLAGS_$(REAL))
ifeq ($(filter $(REAL),double float),)
$(error REAL must be double or float)
endif

# gcc evaluates float arithmetic in a wider type on some targets unless told
# not to; clang rejects the flag, so it goes to gcc only ("gcc version" in -v).
CC_IS_GCC := $(shell $(CC) -v 2>&1 | grep -c '^gcc version')
ifneq ($(CC_IS_GCC),0)
CC_FLAGS_FAMILY = -fexcess-precision=fast
else
CC_FLAGS_FAMILY =
endif

SAN_FLAGS_1 = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
SAN_FLAGS = $(SAN_FLAGS_$(SAN))

WARN = -Wall -Wextra -Wpedantic -Werror
CFLAGS_ALL = -std=c99 $(WARN) $(OPT) -ffp-contract=off $(CC_FLAGS_FAMILY) $(SAN_FLAGS) \
             $(REAL_CFLAGS) -Iinclude $(CFLAGS)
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

.PHONY: all lib cli test examples install clean bench stress tools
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
$(BUILD)/gen/seed_scene.h: examples/scenes/seed.scene tests/embed.sh
	@mkdir -p $(dir $@)
	sh tests/embed.sh rt_cli_seed_scene < examples/scenes/seed.scene > $@.tmp && mv $@.tmp $@

$(CLI): $(CLI_SRCS) $(wildcard cli/*.h) $(BUILD)/gen/seed_scene.h $(LIB) $(HDRS)
	$(CC) $(CFLAGS_ALL) -I$(BUILD)/gen -o $@ $(CLI_SRCS) $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

$(BUILD)/tests/%: tests/%.c tests/check.h $(LIB) $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -o $@ $< $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

$(BUILD)/examples/%: examples/%.c $(LIB) $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -o $@ $< $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

examples: $(EXAMPLES)

# Programs that are not unit tests: the benchmark and the stress test.
$(BUILD)/tools/%: tests/%.c tests/check.h $(LIB) $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -o $@ $< $(LIB) $(LDFLAGS_ALL) $(LDLIBS_ALL)

tools: $(BUILD)/tools/stress $(BUILD)/tools/bench

# Both precisions: the float library is built beside the double one.
stress: $(BUILD)/tools/stress
	$(MAKE) --no-print-directory REAL=float BUILD=$(BUILD)/float $(BUILD)/float/tools/stress
	$(RUN) $(BUILD)/tools/stress --full
	$(RUN) $(BUILD)/float/tools/stress --full

bench: $(BUILD)/tools/bench $(CLI)
	$(MAKE) --no-print-directory REAL=float BUILD=$(BUILD)/float $(BUILD)/float/tools/bench
	BUILD="$(BUILD)" sh tests/bench.sh

# Each test program (and the end-to-end script tests/test_cli.sh) prints
# "N passed, M failed"; tests/run.sh adds them up and
# fails if any program failed or crashed.
test: $(TESTS) $(EXAMPLES) $(CLI) $(BUILD)/tools/stress
	@BUILD="$(BUILD)" RUN="$(RUN)" sh tests/run.sh $(TESTS) $(BUILD)/tools/stress tests/test_examples.sh \
	    tests/test_cli.sh

REAL_PC_CFLAGS = $(REAL_CFLAGS)
install: all
	mkdir -p $(DESTDIR)$(PREFIX)/lib/pkgconfig $(DESTDIR)$(PREFIX)/include/raytrace $(DESTDIR)$(PREFIX)/bin
	cp $(LIB) $(DESTDIR)$(PREFIX)/lib/
	cp include/raytrace.h $(DESTDIR)$(PREFIX)/include/
	cp include/raytrace/*.h $(DESTDIR)$(PREFIX)/include/raytrace/
	if [ -f $(CLI) ]; then cp $(CLI) $(DESTDIR)$(PREFIX)/bin/; fi
	printf '%s\n' 'prefix=$(PREFIX)' 'includedir=$${prefix}/include' 'libdir=$${prefix}/lib' '' \
	  'Name: raytrace' 'Description: portable single-threaded Whitted-style ray tracer' \
	  'Version: 0.1.0' 'Cflags: -I$${includedir} $(REAL_PC_CFLAGS)' 'Libs: -L$${libdir} -lraytrace -lm' \
	  > $(DESTDIR)$(PREFIX)/lib/pkgconfig/raytrace.pc

clean:
	rm -rf $(BUILD)
