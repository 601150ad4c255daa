# truckdyn: see README.md.  `make`, `make run`, `make check`.
PREFIX    ?= /usr/local
BINDIR    ?= $(PREFIX)/bin
DATADIR   ?= $(PREFIX)/share
MANPREFIX ?= $(DATADIR)/man
PRESETDIR ?= $(DATADIR)/truckdyn/presets
# Where each shell looks for completions: bash-completion, zsh (Debian's
# zsh reads /usr/share/zsh/vendor-completions and
# /usr/local/share/zsh/site-functions) and fish.
BASHCOMPDIR ?= $(DATADIR)/bash-completion/completions
ZSHCOMPDIR  ?= $(if $(filter /usr,$(PREFIX)),$(DATADIR)/zsh/vendor-completions,$(DATADIR)/zsh/site-functions)
FISHCOMPDIR ?= $(DATADIR)/fish/vendor_completions.d
DESTDIR   ?=
PKG_CONFIG ?= pkg-config
CC        ?= cc
VERSION    = 1.0.0

# BUILD is the object folder; the sanitizer build uses its own.
BUILD     ?= build
BIN       ?= truckdyn

CFLAGS    ?= -O2 -g
# Build lines are quiet ("  CC      src/lib/physics.c"); V=1 shows each full
# command, and the whole output of each test suite.
V         ?= 0
ifeq ($(V),1)
say =
else
say = @printf '  %-7s %s\n' '$(1)' '$(2)';
endif
WARN       = -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wformat=2
# The configured paths and the version live in $(BUILD)/config.h, which
# is rewritten only when one of them changes: what uses them rebuilds.
CPPFLAGS_TD = -Iinclude -I$(BUILD) -D_XOPEN_SOURCE=700
# --table and --sweep compute on threads.
PTHREAD    = -pthread
ALL_CFLAGS = -std=c11 $(WARN) $(CPPFLAGS_TD) $(CPPFLAGS) $(CFLAGS) $(PTHREAD)

# ncursesw (the wide-character build); its own _XOPEN_SOURCE is ours already.
CURSES_CFLAGS = $(filter-out -D_XOPEN_SOURCE=% -D_DEFAULT_SOURCE,$(shell $(PKG_CONFIG) --cflags ncursesw 2>/dev/null))
CURSES_LIBS  := $(shell $(PKG_CONFIG) --libs ncursesw 2>/dev/null || echo -lncursesw)
GSL_CFLAGS   := $(shell $(PKG_CONFIG) --cflags gsl 2>/dev/null)
GSL_LIBS     := $(shell $(PKG_CONFIG) --libs gsl 2>/dev/null || echo -lgsl -lgslcblas)
NLOPT_CFLAGS := $(shell $(PKG_CONFIG) --cflags nlopt 2>/dev/null)
NLOPT_LIBS   := $(shell $(PKG_CONFIG) --libs nlopt 2>/dev/null || echo -lnlopt)
# The tolerance study evaluates its samples on every core: every link of
# the library takes GSL_LIBS, so the threads go there too.
THREAD_LIBS   = -pthread
GSL_LIBS     += $(THREAD_LIBS)
CMOCKA_LIBS   = $(shell $(PKG_CONFIG) --libs cmocka 2>/dev/null || echo -lcmocka)
JANSSON_LIBS  = $(shell $(PKG_CONFIG) --libs jansson 2>/dev/null || echo -ljansson)
# UDUNITS-2 parses typed units; Debian's package names it "udunits" to
# pkg-config, and its header is in the default include path.
UDUNITS_CFLAGS := $(shell $(PKG_CONFIG) --cflags udunits2 2>/dev/null || $(PKG_CONFIG) --cflags udunits 2>/dev/null)
UDUNITS_LIBS  := $(shell $(PKG_CONFIG) --libs udunits2 2>/dev/null || $(PKG_CONFIG) --libs udunits 2>/dev/null || echo -ludunits2)
GMP_LIBS      = $(shell $(PKG_CONFIG) --libs gmp 2>/dev/null || echo -lgmp)
# What every program linked with the library needs.
LIB_LIBS = $(UDUNITS_LIBS) $(NLOPT_LIBS) $(GSL_LIBS) -lm

# The sources are found by folder, one folder a layer, lowest first:
#  src/lib/     the library: physics, parameters, presets, reports, the
#               optimiser and the design map.  No curses here.
#  src/editor/  the editor's state, keys, line editor and undo, without a
#               terminal (no curses either).  A panel is its own files.
#  src/tui/     the editor's screen: every curses call lives here.
#  src/cli/     the command line: the table of modes (cmd.c), one cmd_*.c
#               a mode, the helpers they share (cli.c).
#  src/main.c   the program's entry, alone at the top.
# Each folder keeps its private headers; include/ holds what the layers
# share.  A new file is built by being in its folder.
LIB_CORE_SRC = $(sort $(wildcard src/lib/*.c))
EDITOR_SRC   = $(sort $(wildcard src/editor/*.c))
TUI_SRC      = $(sort $(wildcard src/tui/*.c))
CLI_SRC      = src/main.c $(sort $(wildcard src/cli/*.c))
# The library archive holds the editor's state too: the editor's tests and
# fuzzers drive it without a screen.
LIB_SRC = $(LIB_CORE_SRC) $(EDITOR_SRC)

# Every header, shared and private: each must compile alone (make check).
HEADERS = $(sort $(wildcard include/*.h src/*/*.h))

LIB_OBJ = $(LIB_SRC:src/%.c=$(BUILD)/%.o) $(BUILD)/presets.o
TUI_OBJ = $(TUI_SRC:src/%.c=$(BUILD)/%.o)
CLI_OBJ = $(CLI_SRC:src/%.c=$(BUILD)/%.o)
LIB_A   = $(BUILD)/libtruckdyn.a

# The unit tests: one program for the library, one for the editor, each
# the topic files of its folder (any *.c there) and the runner.
UNIT_SRC = tests/unit/run.c $(sort $(wildcard tests/unit/lib/*.c))
UNIT_BIN = $(BUILD)/unit-tests
EDITOR_TEST_SRC = tests/unit/run.c $(sort $(wildcard tests/unit/editor/*.c))
BENCH_BIN = $(BUILD)/bench

.PHONY: all deps test-deps run check test unit e2e sanitize bench install uninstall clean lint
.PHONY: fuzz fuzz-lib fuzz-regress

all: deps $(BIN)

# The Debian packages are checked, and the missing ones installed, before
# anything is compiled, even with -j: every object and program waits for
# $(BUILD), which waits for deps.  make, make run and make install need
# the build's packages; any other target (make check, a test program)
# the tests' too.  DEPS is the command (the tests give a stand-in).
DEPS      ?= sh .ci/deps
DEPS_WANT  = $(if $(filter-out all run install deps,$(or $(MAKECMDGOALS),all)),check,build)
deps:
	@$(DEPS) $(DEPS_WANT)

test-deps: deps

$(BUILD)/%.o: src/%.c | $(BUILD)/config.h
	@mkdir -p $(@D)
	$(call say,CC,$<)$(CC) $(ALL_CFLAGS) $(GSL_CFLAGS) $(NLOPT_CFLAGS) -MMD -MP -c $< -o $@

.PHONY: FORCE
$(BUILD)/config.h: FORCE | $(BUILD)
	@{ printf '#define TD_VERSION "%s"\n' '$(VERSION)'; \
	   printf '#define TD_PRESET_DIR "%s"\n' '$(PRESETDIR)'; } >$@.new
	@if cmp -s $@.new $@; then rm -f $@.new; else mv $@.new $@; fi

# The shipped presets, built into the binary.
PRESETS = $(wildcard presets/*.truck)
$(BUILD)/presets.c: $(PRESETS) src/lib/embed.sh | $(BUILD)
	$(call say,GEN,$@)sh src/lib/embed.sh $(PRESETS) >$@.new && mv $@.new $@
$(BUILD)/presets.o: $(BUILD)/presets.c
	$(call say,CC,$<)$(CC) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/lib/unitparse.o: src/lib/unitparse.c | $(BUILD)/config.h
	@mkdir -p $(@D)
	$(call say,CC,$<)$(CC) $(ALL_CFLAGS) $(UDUNITS_CFLAGS) -MMD -MP -c $< -o $@

$(TUI_OBJ): $(BUILD)/%.o: src/%.c | $(BUILD)/config.h
	@mkdir -p $(@D)
	$(call say,CC,$<)$(CC) $(ALL_CFLAGS) $(CURSES_CFLAGS) -MMD -MP -c $< -o $@

$(BUILD): deps
	@mkdir -p $(BUILD)

$(LIB_A): $(LIB_OBJ)
	@rm -f $@
	$(call say,AR,$@)$(AR) rcs $@ $(LIB_OBJ)

$(BIN): $(CLI_OBJ) $(TUI_OBJ) $(LIB_A)
	$(call say,LD,$@)$(CC) $(CFLAGS) $(PTHREAD) $(LDFLAGS) -o $@ $(CLI_OBJ) $(TUI_OBJ) $(LIB_A) \
		$(CURSES_LIBS) $(LIB_LIBS)

run: all
	./$(BIN)

$(UNIT_BIN): $(UNIT_SRC) tests/unit/unit.h tests/unit/opt_problem.h $(wildcard tests/unit/lib/*.h) $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(GSL_CFLAGS) -Itests/unit -DUNIT_NAME='"truckdyn library"' \
		-DSRCDIR='"$(CURDIR)"' -o $@ $(UNIT_SRC) $(LIB_A) \
		$(CMOCKA_LIBS) $(JANSSON_LIBS) $(LIB_LIBS)

EDITOR_TESTS = $(BUILD)/editor-tests
$(EDITOR_TESTS): $(EDITOR_TEST_SRC) tests/unit/unit.h $(wildcard tests/unit/editor/*.h) $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(LDFLAGS) -Itests/unit -DUNIT_NAME='"truckdyn editor"' -o $@ \
		$(EDITOR_TEST_SRC) $(LIB_A) $(CMOCKA_LIBS) $(LIB_LIBS)

# Units, numbers for people and plausibility, checked against exact
# rational arithmetic (GMP).
UNITS_TESTS = $(BUILD)/units-tests
$(UNITS_TESTS): tests/unit/test_units.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ tests/unit/test_units.c $(LIB_A) \
		$(CMOCKA_LIBS) $(GMP_LIBS) $(LIB_LIBS)
# The double-double arithmetic of the conversions, against GMP and strtod.
XREAL_TESTS = $(BUILD)/xreal-tests
$(XREAL_TESTS): tests/unit/test_xreal.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ tests/unit/test_xreal.c $(LIB_A) \
		$(CMOCKA_LIBS) $(GMP_LIBS) $(LIB_LIBS)

MANTYPICAL = $(BUILD)/mantypical
$(MANTYPICAL): tests/mantypical.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ tests/mantypical.c $(LIB_A) $(LIB_LIBS)

# Every result finite over the whole allowed range of the inputs.
FINITE_TESTS = $(BUILD)/finite-tests
$(FINITE_TESTS): tests/unit/test_finite.c tests/unit/finite_check.h $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ tests/unit/test_finite.c $(LIB_A) \
		$(CMOCKA_LIBS) $(LIB_LIBS)

OPT_TESTS = $(BUILD)/optimize-tests
$(OPT_TESTS): tests/unit/test_optimize.c tests/unit/opt_problem.h $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ tests/unit/test_optimize.c $(LIB_A) \
		$(CMOCKA_LIBS) $(LIB_LIBS)

MAP_TESTS = $(BUILD)/map-tests
$(MAP_TESTS): tests/unit/test_map.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ tests/unit/test_map.c $(LIB_A) \
		$(CMOCKA_LIBS) $(LIB_LIBS)

# The number reader and writer in bulk, and the table of powers of ten
# the writer uses, made again and compared with the committed one.
NUM_TESTS = $(BUILD)/num-tests
$(NUM_TESTS): tests/unit/test_num.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ tests/unit/test_num.c $(LIB_A) \
		$(CMOCKA_LIBS) $(LIB_LIBS)
# The streamed --table and --sweep: threads, records, columns.
STREAM_TESTS = $(BUILD)/stream-tests
$(STREAM_TESTS): tests/unit/test_stream.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) -DSRCDIR='"$(CURDIR)"' $(LDFLAGS) -o $@ \
		tests/unit/test_stream.c $(LIB_A) $(CMOCKA_LIBS) $(LIB_LIBS)
GEN_POW10 = $(BUILD)/gen-pow10
$(GEN_POW10): tests/unit/gen_pow10.c | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ tests/unit/gen_pow10.c
# The robustness suites: unstable bands and optional inputs, load cases,
# tolerances (one binary each).
ROBUST_NAMES = bands cases tolerance primary
ROBUST_TESTS = $(ROBUST_NAMES:%=$(BUILD)/test-%)
$(ROBUST_TESTS): $(BUILD)/test-%: tests/unit/test_%.c tests/unit/robust_test.h $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(GSL_CFLAGS) -DSRCDIR='"$(CURDIR)"' $(LDFLAGS) -o $@ $< \
		$(LIB_A) $(CMOCKA_LIBS) $(JANSSON_LIBS) $(LIB_LIBS)

# The headless screen tests: the topic files of tests/screen/ and the
# runner, as the unit tests.
SCREEN_TESTS = $(BUILD)/screen-tests
SCREEN_TEST_SRC = tests/unit/run.c $(sort $(wildcard tests/screen/*.c))
$(SCREEN_TESTS): $(SCREEN_TEST_SRC) tests/screen/helpers.h $(TUI_OBJ) $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(CURSES_CFLAGS) $(LDFLAGS) -Itests/unit \
		-DUNIT_NAME='"truckdyn screen"' -o $@ \
		$(SCREEN_TEST_SRC) $(TUI_OBJ) $(LIB_A) \
		$(CMOCKA_LIBS) $(CURSES_LIBS) $(LIB_LIBS)

BENCH_KEYS = $(BUILD)/bench-keys
$(BENCH_KEYS): tests/bench/keystroke.c $(TUI_OBJ) $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(CURSES_CFLAGS) $(LDFLAGS) -o $@ \
		tests/bench/keystroke.c $(TUI_OBJ) $(LIB_A) \
		$(CURSES_LIBS) $(LIB_LIBS)

unit: test-deps $(UNIT_BIN)
	$(UNIT_BIN)

MANKEYS = $(BUILD)/mankeys
$(MANKEYS): tests/mankeys.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ tests/mankeys.c $(LIB_A) $(LIB_LIBS)

# The table of modes and options, printed for the tests: the README's
# table of which mode takes which option, and the options truckdyn(1)
# must list.  Linked with the command line's own objects but main.o.
CLITABLE = $(BUILD)/clitable
$(CLITABLE): tests/clitable.c $(filter-out $(BUILD)/main.o,$(CLI_OBJ)) $(TUI_OBJ) $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) -Isrc/cli $(LDFLAGS) -o $@ tests/clitable.c \
		$(filter-out $(BUILD)/main.o,$(CLI_OBJ)) $(TUI_OBJ) $(LIB_A) \
		$(CURSES_LIBS) $(LIB_LIBS)

JSONCHECK = $(BUILD)/jsoncheck
$(JSONCHECK): tests/jsoncheck.c | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) -o $@ tests/jsoncheck.c $(JANSSON_LIBS)

e2e: test-deps all $(JSONCHECK) $(MANKEYS) $(CLITABLE)
	TRUCKDYN=$(CURDIR)/$(BIN) JSONCHECK=$(CURDIR)/$(JSONCHECK) \
		MANKEYS=$(CURDIR)/$(MANKEYS) CLITABLE=$(CURDIR)/$(CLITABLE) sh tests/e2e.sh

# Every suite runs, each summed up on one line (its output in
# $(BUILD)/check/NAME.log; all of it on screen with V=1), then the total.
SUITE = @V=$(V) sh tests/suite.sh $(BUILD)/check
check: test-deps all $(UNIT_BIN) $(UNITS_TESTS) $(JSONCHECK) $(MANKEYS) $(MANTYPICAL) $(CLITABLE)
	@rm -rf $(BUILD)/check
	@sh tests/suite.sh --before $(BUILD)/check
	$(SUITE) unit-lib $(UNIT_BIN)
	$(SUITE) units $(UNITS_TESTS)
	$(SUITE) headers env CC="$(CC)" CFLAGS_ALL="$(ALL_CFLAGS) $(CURSES_CFLAGS) $(GSL_CFLAGS) $(NLOPT_CFLAGS) $(UDUNITS_CFLAGS)" \
		sh tests/headers.sh $(HEADERS)
	$(SUITE) xreal $(XREAL_TESTS)
	$(SUITE) pow10-table sh -c '$(GEN_POW10) | cmp - src/lib/num_pow10.h && echo "1 passed, 0 failed"'
	$(SUITE) numbers $(NUM_TESTS)
	$(SUITE) stream $(STREAM_TESTS)
	$(SUITE) e2e-units env TRUCKDYN=$(CURDIR)/$(BIN) MANTYPICAL=$(CURDIR)/$(MANTYPICAL) sh tests/e2e_units.sh
	$(SUITE) portable env BUILD=$(BUILD) CROSS_CFLAGS="$(GSL_CFLAGS) $(NLOPT_CFLAGS) $(UDUNITS_CFLAGS) $(CURSES_CFLAGS)" sh tests/portable.sh
	$(SUITE) e2e env TRUCKDYN=$(CURDIR)/$(BIN) JSONCHECK=$(CURDIR)/$(JSONCHECK) \
		MANKEYS=$(CURDIR)/$(MANKEYS) CLITABLE=$(CURDIR)/$(CLITABLE) sh tests/e2e.sh
	$(SUITE) thesis env TRUCKDYN=$(CURDIR)/$(BIN) sh tests/thesis.sh
	$(SUITE) unit-editor $(EDITOR_TESTS)
	@for t in $(ROBUST_NAMES); do \
		V=$(V) sh tests/suite.sh $(BUILD)/check $$t $(BUILD)/test-$$t; done
	$(SUITE) finite $(FINITE_TESTS)
	$(SUITE) optimize $(OPT_TESTS)
	$(SUITE) map $(MAP_TESTS)
	$(SUITE) screen $(SCREEN_TESTS)
	$(SUITE) tmux env TRUCKDYN=$(CURDIR)/$(BIN) CLITABLE=$(CURDIR)/$(CLITABLE) sh tests/tmux.sh
	$(SUITE) fuzz-replay $(MAKE) --no-print-directory fuzz-regress
	$(SUITE) faults env TRUCKDYN=$(CURDIR)/$(BIN) sh tests/faults.sh
	$(SUITE) install env MAKE="$(MAKE) --no-print-directory" BUILD=$(BUILD) BIN=$(BIN) \
		CC="$(CC)" CFLAGS="$(CFLAGS)" LDFLAGS="$(LDFLAGS)" sh tests/install.sh
	@sh tests/suite.sh --total $(BUILD)/check
test: check
# The editor's tests, built before the recipe above runs.
check: $(EDITOR_TESTS) $(FINITE_TESTS) $(SCREEN_TESTS) $(OPT_TESTS) $(MAP_TESTS) $(ROBUST_TESTS)
check: $(NUM_TESTS) $(STREAM_TESTS) $(GEN_POW10)
check: $(XREAL_TESTS)

# The same suite built with AddressSanitizer and UBSan, in its own folder.
SAN_FLAGS = -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
sanitize:
	$(MAKE) check BUILD=build/san BIN=build/san/truckdyn \
		CFLAGS="$(SAN_FLAGS)" LDFLAGS="$(SAN_FLAGS)"

$(BENCH_BIN): tests/bench/bench.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(GSL_CFLAGS) -O2 -o $@ tests/bench/bench.c $(LIB_A) $(LIB_LIBS)

BENCH_UNITS = $(BUILD)/bench-units
$(BENCH_UNITS): tests/bench/units.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) -O2 -o $@ tests/bench/units.c $(LIB_A) $(LIB_LIBS)

BENCH_OPT = $(BUILD)/bench-optimize
$(BENCH_OPT): tests/bench/optimize.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) -O2 -o $@ tests/bench/optimize.c $(LIB_A) $(LIB_LIBS)

BENCH_PRIMARY = $(BUILD)/bench-primary
$(BENCH_PRIMARY): tests/bench/primary.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) -O2 -o $@ tests/bench/primary.c $(LIB_A) $(LIB_LIBS)

BENCH_ROBUST = $(BUILD)/bench-robust
$(BENCH_ROBUST): tests/bench/robust.c $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(GSL_CFLAGS) -O2 -g -o $@ tests/bench/robust.c $(LIB_A) $(LIB_LIBS)

# Figures of the issues' targets: each line says the target and whether
# it is met (ok or MISSED).  Needs gfortran (the thesis's program) and
# valgrind.
# Every benchmark runs (tests/bench/run.sh); then any target missed fails.
BENCH_RUN = @sh tests/bench/run.sh $(BUILD)/bench-run
bench: all $(BENCH_BIN) $(BENCH_KEYS) $(BENCH_UNITS) $(BENCH_OPT) $(BENCH_ROBUST) $(BENCH_PRIMARY)
	@sh .ci/deps bench
	@rm -rf $(BUILD)/bench-run
	$(BENCH_RUN) $(BENCH_BIN)
	$(BENCH_RUN) $(BENCH_PRIMARY)
	$(BENCH_RUN) $(BENCH_UNITS)
	$(BENCH_RUN) $(BENCH_OPT)
	$(BENCH_RUN) env BENCH_ROBUST=$(CURDIR)/$(BENCH_ROBUST) TRUCKDYN=$(CURDIR)/$(BIN) sh tests/bench/robust.sh
	$(BENCH_RUN) env TRUCKDYN=$(CURDIR)/$(BIN) sh tests/bench/throughput.sh
	$(BENCH_RUN) env TRUCKDYN=$(CURDIR)/$(BIN) sh tests/bench/instructions.sh
	$(BENCH_RUN) env TRUCKDYN=$(CURDIR)/$(BIN) sh tests/bench/load.sh
	$(BENCH_RUN) env BENCH_KEYS=$(CURDIR)/$(BENCH_KEYS) sh tests/bench/editor.sh
	$(BENCH_RUN) $(BENCH_KEYS) 40 optimize
	$(BENCH_RUN) $(BENCH_KEYS) 40 map
	@sh tests/bench/run.sh --total $(BUILD)/bench-run

# Fuzzing with libFuzzer (clang): each target of tests/fuzz/ runs for
# FUZZ_SECONDS; a crash, leak or sanitizer report fails.  The library is
# built apart with the fuzzer's coverage; its preset folder is relative,
# so that the editor target stays in its temporary folder.
FUZZ_TARGETS = preset csv_row args roundtrip lineedit editor design num
FUZZ_SECONDS ?= 60
FUZZ_CC   ?= clang
FUZZ_SAN   = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_LIB   = build/fuzz/lib/libtruckdyn.a
FUZZ_BINS  = $(FUZZ_TARGETS:%=build/fuzz/fuzz_%)
fuzz-lib:
	@$(MAKE) --no-print-directory BUILD=build/fuzz/lib CC=$(FUZZ_CC) \
		PRESETDIR=fuzz-system-presets \
		CFLAGS="-O1 -g $(FUZZ_SAN) -fsanitize=fuzzer-no-link" $(FUZZ_LIB)
$(FUZZ_BINS): build/fuzz/fuzz_%: tests/fuzz/fuzz_%.c fuzz-lib
	$(call say,LD,$@)$(FUZZ_CC) $(ALL_CFLAGS) -O1 -g $(FUZZ_SAN) -fsanitize=fuzzer -o $@ $< \
		$(FUZZ_LIB) $(LIB_LIBS)
fuzz: $(FUZZ_BINS)
	sh tests/fuzz/run.sh $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# The regression inputs and the seeds, replayed through each target by
# a plain driver built with $(CC): no clang needed.
REPLAY_BINS = $(FUZZ_TARGETS:%=$(BUILD)/replay_%)
$(REPLAY_BINS): $(BUILD)/replay_%: tests/fuzz/fuzz_%.c tests/fuzz/replay.c tests/unit/finite_check.h $(LIB_A) | $(BUILD)
	$(call say,LD,$@)$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $< tests/fuzz/replay.c $(LIB_A) $(LIB_LIBS)
check: $(REPLAY_BINS)
fuzz-regress: $(REPLAY_BINS)
	@for t in $(FUZZ_TARGETS); do \
		set -- tests/fuzz/corpus/$$t; \
		[ -d tests/fuzz/regress/$$t ] && set -- "$$@" tests/fuzz/regress/$$t; \
		$(BUILD)/replay_$$t "$$@" || exit 1; \
	done

# Faults while saving: an LD_PRELOAD shim for tests/faults.sh.
# Built without the sanitizers even in the sanitizer build.
FAULT_SHIM = build/faults/shim.so
# after the definition: prerequisites are expanded where they are read
check: $(FAULT_SHIM)
$(FAULT_SHIM): tests/faults/shim.c
	@mkdir -p build/faults
	$(call say,LD,$@)$(CC) -std=c11 $(WARN) -O2 -g -fPIC -shared -o $@ tests/faults/shim.c -ldl

# Static checks: cppcheck and clang-tidy (.clang-tidy) on src/ and
# include/; any finding fails.  Then .ci/cycles: no cycle between files
# (their #include graph and their uses of each other's functions and
# variables), and no use of a layer above: the library, the editor
# without a terminal, the screen, the command line.  And .ci/callers:
# every function that is not static is called from another file, or is
# declared in include/ and used by a test.
LINT_SRC = $(LIB_SRC) $(TUI_SRC) $(CLI_SRC)
CALLER_TESTS = $(wildcard tests/*.c tests/*/*.[ch] tests/*/*/*.[ch])
lint: $(BUILD)/config.h
	$(call say,CYCLES,src include)sh .ci/cycles -Iinclude -L src/lib -L src/editor -L src/tui \
		-L "src/cli src/main.c" $(LINT_SRC)
	$(call say,CALLERS,src include)sh .ci/callers -T "$(CALLER_TESTS)" $(LINT_SRC)
	$(call say,CPPCHECK,src include)cppcheck --std=c11 --enable=warning,style,performance,portability \
		--inline-suppr --quiet --error-exitcode=1 -Iinclude -I$(BUILD) \
		-D_XOPEN_SOURCE=700 $(LINT_SRC)
	$(call say,TIDY,src include)V=$(V) sh .ci/tidy $(LINT_SRC) -- -std=c11 -Iinclude -I$(BUILD) \
		-D_XOPEN_SOURCE=700 $(CURSES_CFLAGS) $(GSL_CFLAGS) $(UDUNITS_CFLAGS) $(NLOPT_CFLAGS)

# The man pages name the configured preset folder.
MAN_SUBST = sed -e 's|/usr/local/share/truckdyn/presets|$(PRESETDIR)|g'
install: all
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANPREFIX)/man1 \
		$(DESTDIR)$(MANPREFIX)/man5 $(DESTDIR)$(PRESETDIR)
	install -m 755 $(BIN) $(DESTDIR)$(BINDIR)/truckdyn
	$(MAN_SUBST) man/truckdyn.1 >$(BUILD)/truckdyn.1
	$(MAN_SUBST) man/truckdyn-preset.5 >$(BUILD)/truckdyn-preset.5
	install -m 644 $(BUILD)/truckdyn.1 $(DESTDIR)$(MANPREFIX)/man1/truckdyn.1
	install -m 644 $(BUILD)/truckdyn-preset.5 $(DESTDIR)$(MANPREFIX)/man5/truckdyn-preset.5
	install -m 644 presets/*.truck $(DESTDIR)$(PRESETDIR)/
	install -d $(DESTDIR)$(BASHCOMPDIR) $(DESTDIR)$(ZSHCOMPDIR) $(DESTDIR)$(FISHCOMPDIR)
	./$(BIN) --completion bash >$(BUILD)/truckdyn.bash
	./$(BIN) --completion zsh >$(BUILD)/_truckdyn
	./$(BIN) --completion fish >$(BUILD)/truckdyn.fish
	install -m 644 $(BUILD)/truckdyn.bash $(DESTDIR)$(BASHCOMPDIR)/truckdyn
	install -m 644 $(BUILD)/_truckdyn $(DESTDIR)$(ZSHCOMPDIR)/_truckdyn
	install -m 644 $(BUILD)/truckdyn.fish $(DESTDIR)$(FISHCOMPDIR)/truckdyn.fish

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/truckdyn \
		$(DESTDIR)$(MANPREFIX)/man1/truckdyn.1 \
		$(DESTDIR)$(MANPREFIX)/man5/truckdyn-preset.5 \
		$(DESTDIR)$(BASHCOMPDIR)/truckdyn $(DESTDIR)$(ZSHCOMPDIR)/_truckdyn \
		$(DESTDIR)$(FISHCOMPDIR)/truckdyn.fish
	rm -f $(DESTDIR)$(PRESETDIR)/*.truck
	-rmdir $(DESTDIR)$(PRESETDIR) $(DESTDIR)$(DATADIR)/truckdyn 2>/dev/null

clean:
	rm -rf build $(BIN)

-include $(LIB_OBJ:.o=.d) $(TUI_OBJ:.o=.d) $(CLI_OBJ:.o=.d)
