# truckdyn: see README.md.  `make`, `make run`, `make check`.
PREFIX    ?= /usr/local
BINDIR    ?= $(PREFIX)/bin
DATADIR   ?= $(PREFIX)/share
MANPREFIX ?= $(DATADIR)/man
PRESETDIR ?= $(DATADIR)/truckdyn/presets
DESTDIR   ?=
PKG_CONFIG ?= pkg-config
CC        ?= cc
VERSION    = 1.0.0

# BUILD is the object folder; the sanitizer build uses its own.
BUILD     ?= build
BIN       ?= truckdyn

CFLAGS    ?= -O2 -g
WARN       = -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wformat=2
CPPFLAGS_TD = -Iinclude -D_XOPEN_SOURCE=700 -DTD_VERSION='"$(VERSION)"' \
	      -DTD_PRESET_DIR='"$(PRESETDIR)"'
ALL_CFLAGS = -std=c11 $(WARN) $(CPPFLAGS_TD) $(CPPFLAGS) $(CFLAGS)

# ncursesw (the wide-character build); its own _XOPEN_SOURCE is ours already.
CURSES_CFLAGS = $(filter-out -D_XOPEN_SOURCE=% -D_DEFAULT_SOURCE,$(shell $(PKG_CONFIG) --cflags ncursesw 2>/dev/null))
CURSES_LIBS  := $(shell $(PKG_CONFIG) --libs ncursesw 2>/dev/null || echo -lncursesw)
GSL_CFLAGS   := $(shell $(PKG_CONFIG) --cflags gsl 2>/dev/null)
GSL_LIBS     := $(shell $(PKG_CONFIG) --libs gsl 2>/dev/null || echo -lgsl -lgslcblas)
CMOCKA_LIBS   = $(shell $(PKG_CONFIG) --libs cmocka 2>/dev/null || echo -lcmocka)
JANSSON_LIBS  = $(shell $(PKG_CONFIG) --libs jansson 2>/dev/null || echo -ljansson)

# The library: physics, parameters, presets, reports.  No curses here.
LIB_SRC = src/error.c src/params.c src/num.c src/poly.c src/physics.c \
	  src/eigen.c src/preset.c src/report.c src/csv.c src/paths.c src/sens.c
# The editor: every curses call lives in these files.
TUI_SRC = src/tui.c
CLI_SRC = src/main.c src/selftest.c

LIB_OBJ = $(LIB_SRC:src/%.c=$(BUILD)/%.o)
TUI_OBJ = $(TUI_SRC:src/%.c=$(BUILD)/%.o)
CLI_OBJ = $(CLI_SRC:src/%.c=$(BUILD)/%.o)
LIB_A   = $(BUILD)/libtruckdyn.a

UNIT_SRC = tests/unit/test_main.c
UNIT_BIN = $(BUILD)/unit-tests
BENCH_BIN = $(BUILD)/bench

.PHONY: all deps test-deps run check unit e2e sanitize bench install uninstall clean

all: deps $(BIN)

deps:
	@sh .ci/deps build

test-deps:
	@sh .ci/deps check

$(BUILD)/%.o: src/%.c | $(BUILD)
	$(CC) $(ALL_CFLAGS) $(GSL_CFLAGS) -MMD -MP -c $< -o $@

$(TUI_OBJ): $(BUILD)/%.o: src/%.c | $(BUILD)
	$(CC) $(ALL_CFLAGS) $(CURSES_CFLAGS) -MMD -MP -c $< -o $@

$(BUILD):
	mkdir -p $(BUILD)

$(LIB_A): $(LIB_OBJ)
	rm -f $@
	$(AR) rcs $@ $(LIB_OBJ)

$(BIN): $(CLI_OBJ) $(TUI_OBJ) $(LIB_A)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJ) $(TUI_OBJ) $(LIB_A) \
		$(CURSES_LIBS) $(GSL_LIBS) -lm

run: all
	./$(BIN)

$(UNIT_BIN): $(UNIT_SRC) $(LIB_A) | $(BUILD)
	$(CC) $(ALL_CFLAGS) $(GSL_CFLAGS) -o $@ $(UNIT_SRC) $(LIB_A) \
		$(CMOCKA_LIBS) $(JANSSON_LIBS) $(GSL_LIBS) -lm

unit: test-deps $(UNIT_BIN)
	$(UNIT_BIN)

e2e: test-deps all $(JSONCHECK)
	TRUCKDYN=$(CURDIR)/$(BIN) JSONCHECK=$(CURDIR)/$(JSONCHECK) sh tests/e2e.sh

JSONCHECK = $(BUILD)/jsoncheck
$(JSONCHECK): tests/jsoncheck.c | $(BUILD)
	$(CC) $(ALL_CFLAGS) -o $@ tests/jsoncheck.c $(JANSSON_LIBS)

check: test-deps all $(UNIT_BIN) $(JSONCHECK)
	$(UNIT_BIN)
	TRUCKDYN=$(CURDIR)/$(BIN) JSONCHECK=$(CURDIR)/$(JSONCHECK) sh tests/e2e.sh

# The same suite built with AddressSanitizer and UBSan, in its own folder.
SAN_FLAGS = -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
sanitize:
	$(MAKE) check BUILD=build/san BIN=build/san/truckdyn \
		CFLAGS="$(SAN_FLAGS)" LDFLAGS="$(SAN_FLAGS)"

$(BENCH_BIN): tests/bench/bench.c $(LIB_A) | $(BUILD)
	$(CC) $(ALL_CFLAGS) $(GSL_CFLAGS) -O2 -o $@ tests/bench/bench.c $(LIB_A) $(GSL_LIBS) -lm

bench: all $(BENCH_BIN)
	@sh .ci/deps bench
	$(BENCH_BIN)
	TRUCKDYN=$(CURDIR)/$(BIN) sh tests/bench/sweep.sh

install: all
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANPREFIX)/man1 \
		$(DESTDIR)$(MANPREFIX)/man5 $(DESTDIR)$(PRESETDIR)
	install -m 755 $(BIN) $(DESTDIR)$(BINDIR)/truckdyn
	install -m 644 man/truckdyn.1 $(DESTDIR)$(MANPREFIX)/man1/truckdyn.1
	install -m 644 man/truckdyn-preset.5 $(DESTDIR)$(MANPREFIX)/man5/truckdyn-preset.5
	install -m 644 presets/*.truck $(DESTDIR)$(PRESETDIR)/

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/truckdyn \
		$(DESTDIR)$(MANPREFIX)/man1/truckdyn.1 \
		$(DESTDIR)$(MANPREFIX)/man5/truckdyn-preset.5
	rm -f $(DESTDIR)$(PRESETDIR)/*.truck
	-rmdir $(DESTDIR)$(PRESETDIR) $(DESTDIR)$(DATADIR)/truckdyn 2>/dev/null

clean:
	rm -rf build $(BIN)

-include $(LIB_OBJ:.o=.d) $(TUI_OBJ:.o=.d) $(CLI_OBJ:.o=.d)
