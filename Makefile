# ttbi — coupled train–track–bridge dynamics.  make deps | make | make test | make bench | make paper
#        | make install [PREFIX=/usr/local] [DESTDIR=] | make uninstall
# Settings (override on the command line, e.g. make CC=clang)
CC      ?= cc
OPT     ?= -O2 -g
WARN    := -Wall -Wextra -Wconversion -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef
CSTD    := -std=c11 -D_XOPEN_SOURCE=700
KLU_CFLAGS      ?= -I/usr/include/suitesparse
KLU_LIBS        ?= -lklu -lamd -lcolamd -lbtf -lsuitesparseconfig
SUNDIALS_CFLAGS ?=
SUNDIALS_LIBS   ?= -lsundials_ida -lsundials_sunlinsolklu -lsundials_sunmatrixsparse -lsundials_nvecserial
YAML_CFLAGS     ?= $(shell pkg-config --cflags yaml-0.1 2>/dev/null)
YAML_LIBS       ?= $(shell pkg-config --libs yaml-0.1 2>/dev/null || echo -lyaml)
FFTW_LIBS       ?= -lfftw3_threads -lfftw3 -lpthread
LAPACK_LIBS     ?= -llapacke -llapack
MPI_CFLAGS      ?= $(shell mpicc --showme:compile 2>/dev/null)
MPI_LIBS        ?= $(shell mpicc --showme:link 2>/dev/null || echo -lmpi)
CMOCKA_LIBS     ?= $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka)
PREFIX  ?= /usr/local
DESTDIR ?=
BINDIR  ?= $(PREFIX)/bin
LIBDIR  ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
DATADIR ?= $(PREFIX)/share/ttbi

CFLAGS  += $(CSTD) $(OPT) $(WARN) -fPIC -Iinclude -Isrc $(KLU_CFLAGS) $(SUNDIALS_CFLAGS) $(YAML_CFLAGS) -MMD -MP
LIBS    := $(SUNDIALS_LIBS) $(KLU_LIBS) $(YAML_LIBS) $(FFTW_LIBS) $(LAPACK_LIBS) -lm

BUILD   := build
# The version of include/ttbi.h; the shared library's soname carries the major number.
VERSION := $(shell sed -n 's/^\#define TTBI_VERSION_[A-Z]* \([0-9][0-9]*\)$$/\1/p' include/ttbi.h | paste -sd. -)
SONAME  := libttbi.so.$(firstword $(subst ., ,$(VERSION)))
SO_FILE := $(BUILD)/libttbi.so.$(VERSION)
LIB_SRC := $(filter-out src/main.c src/cli_%.c,$(wildcard src/*.c))
CLI_SRC := src/main.c $(wildcard src/cli_*.c)
LIB_OBJ := $(LIB_SRC:src/%.c=$(BUILD)/obj/%.o)
CLI_OBJ := $(CLI_SRC:src/%.c=$(BUILD)/obj/%.o)
TEST_SRC := $(wildcard tests/test_*.c)
TEST_BIN := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
TEST_SUPPORT := $(filter-out $(TEST_SRC),$(wildcard tests/*.c))
TEST_SUPPORT_OBJ := $(TEST_SUPPORT:tests/%.c=$(BUILD)/obj/tests/%.o)

.PHONY: all deps test test-prefix bench paper plots clean install uninstall FORCE
.SECONDARY: $(TEST_SUPPORT_OBJ)

all: $(BUILD)/ttbi $(BUILD)/libttbi.a $(BUILD)/libttbi.so $(BUILD)/$(SONAME)

# The paper's case, its figures and the IDA cross-check (long: minutes), into out/.
paper: all
	$(BUILD)/ttbi run cases/yellow-river.yaml -o out/yellow-river
	$(BUILD)/ttbi plot out/yellow-river
	$(BUILD)/ttbi crosscheck cases/yellow-river.yaml -o out/yellow-river-crosscheck

plots: all
	$(BUILD)/ttbi plot out/yellow-river

deps:
	apt-get update
	DEBIAN_FRONTEND=noninteractive apt-get install -y build-essential pkg-config \
	  libsuitesparse-dev libsundials-dev libyaml-dev libcmocka-dev gnuplot-nox \
	  libfftw3-dev liblapack-dev liblapacke-dev openmpi-bin libopenmpi-dev
	$(MAKE) all

# Only the ttbi_* functions of ttbi.h (TTBI_API) are exported from libttbi.so.
$(LIB_OBJ): CFLAGS += -fvisibility=hidden

# build/ttbi finds the plot scripts and cases of this checkout (TTBI_PLOTS_DIR overrides at run
# time); the installed CLI, built apart, those of DATADIR.
$(CLI_OBJ): CFLAGS += -DTTBI_PLOTS_DIR='"$(CURDIR)/plots"' -DTTBI_CASES_DIR='"$(CURDIR)/cases"'

# Open MPI for `ttbi sweep --mpi`: only the command line compiles against it and links it
$(BUILD)/obj/cli_sweep_mpi.o: CFLAGS += $(MPI_CFLAGS)

$(BUILD)/obj/%.o: src/%.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -c $< -o $@

$(BUILD)/obj/tests/%.o: tests/%.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Itests -c $< -o $@

$(BUILD)/libttbi.a: $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(SO_FILE): $(LIB_OBJ)
	$(CC) -shared -Wl,-soname,$(SONAME) -Wl,--no-undefined -o $@ $^ $(LIBS)

$(BUILD)/$(SONAME) $(BUILD)/libttbi.so: $(SO_FILE)
	ln -sf $(notdir $<) $@

$(BUILD)/ttbi: $(CLI_OBJ) $(BUILD)/libttbi.a
	$(CC) -o $@ $(CLI_OBJ) $(BUILD)/libttbi.a $(LIBS) $(MPI_LIBS)

$(BUILD)/tests/%: tests/%.c $(TEST_SUPPORT_OBJ) $(BUILD)/libttbi.a
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Itests -o $@ $< $(TEST_SUPPORT_OBJ) $(BUILD)/libttbi.a $(LIBS) $(CMOCKA_LIBS) \
	  $(TEST_LDFLAGS)

# Allocation failures injected into the library's own code (the static library's objects).
$(BUILD)/tests/test_alloc_failure: TEST_LDFLAGS = -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free

# Every test program runs from the top directory; the last line counts all cmocka tests.
# tests/test_install.c inspects an installation into TEST_PREFIX, made first, and checks that
# one into TEST_UNINSTALLED was removed by make uninstall.
TEST_PREFIX      := $(CURDIR)/$(BUILD)/test-prefix
TEST_UNINSTALLED := $(CURDIR)/$(BUILD)/test-uninstalled
$(BUILD)/tests/test_install: CFLAGS += -DTEST_PREFIX='"$(TEST_PREFIX)"' \
  -DTEST_UNINSTALLED='"$(TEST_UNINSTALLED)"'

test-prefix: all
	@rm -rf $(TEST_PREFIX) $(TEST_UNINSTALLED)
	@$(MAKE) --no-print-directory install PREFIX=$(TEST_UNINSTALLED) >/dev/null
	@$(MAKE) --no-print-directory uninstall PREFIX=$(TEST_UNINSTALLED) >/dev/null
	@$(MAKE) --no-print-directory install PREFIX=$(TEST_PREFIX) >/dev/null

test: all $(TEST_BIN) test-prefix
	@sh tests/run_tests.sh $(TEST_BIN)

# Benchmarks (issue 4; tests/bench/README.md): build/bench/ttbi_bench prints the report and writes
# build/bench/report.txt.  Octave, for the A\b comparison only, is installed when missing
# (BENCH_OCTAVE=no skips that; the comparison is then reported as not run).
CHOLMOD_LIBS ?= -lcholmod
BENCH_OCTAVE ?= yes
BENCH_ARGS   ?=
BENCH_STUDY  ?= yes
BENCH_SRC := $(wildcard tests/bench/*.c)
BENCH_OBJ := $(BENCH_SRC:tests/bench/%.c=$(BUILD)/obj/bench/%.o)

$(BUILD)/obj/bench/%.o: tests/bench/%.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Itests -Itests/bench -c $< -o $@

$(BUILD)/bench/ttbi_bench: $(BENCH_OBJ) $(BUILD)/obj/tests/case_builders.o $(BUILD)/libttbi.a
	@mkdir -p $(dir $@)
	$(CC) -o $@ $(BENCH_OBJ) $(BUILD)/obj/tests/case_builders.o $(BUILD)/libttbi.a \
	  $(CHOLMOD_LIBS) $(LIBS)

bench: all $(BUILD)/bench/ttbi_bench
	@if [ "$(BENCH_OCTAVE)" = yes ] && ! command -v octave-cli >/dev/null 2>&1 && \
	    ! command -v octave >/dev/null 2>&1; then \
	  echo "bench: installing Octave for the A\\b comparison (BENCH_OCTAVE=no skips it)"; \
	  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends octave \
	    >$(BUILD)/bench/octave-install.log 2>&1 || \
	  { apt-get update >>$(BUILD)/bench/octave-install.log 2>&1 && \
	    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends octave \
	    >>$(BUILD)/bench/octave-install.log 2>&1; } || \
	  echo "bench: Octave could not be installed (see $(BUILD)/bench/octave-install.log)"; \
	fi
	./$(BUILD)/bench/ttbi_bench -o $(BUILD)/bench/report.txt $(BENCH_ARGS)
	@if [ "$(BENCH_STUDY)" != no ]; then sh tests/bench/study_bench.sh $(BUILD)/bench/report.txt \
	  $(if $(findstring --quick,$(BENCH_ARGS)),quick,); fi

-include $(BENCH_OBJ:.o=.d)

# ---- install ----------------------------------------------------------------------------------
# The installed CLI: the same objects compiled with DATADIR's plots/ and cases/; rebuilt when the
# directories change (the recorded prefix).
INSTALL_CLI_OBJ := $(CLI_SRC:src/%.c=$(BUILD)/install/obj/%.o)

FORCE:

$(BUILD)/install/dirs: FORCE
	@mkdir -p $(dir $@)
	@echo '$(DATADIR)' | cmp -s - $@ || echo '$(DATADIR)' >$@

$(BUILD)/install/obj/%.o: src/%.c $(BUILD)/install/dirs
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -DTTBI_PLOTS_DIR='"$(DATADIR)/plots"' -DTTBI_CASES_DIR='"$(DATADIR)/cases"' \
	  -c $< -o $@

$(BUILD)/install/obj/cli_sweep_mpi.o: CFLAGS += $(MPI_CFLAGS)

$(BUILD)/install/ttbi: $(INSTALL_CLI_OBJ) $(BUILD)/libttbi.a
	$(CC) -o $@ $(INSTALL_CLI_OBJ) $(BUILD)/libttbi.a $(LIBS) $(MPI_LIBS)

$(BUILD)/install/ttbi.pc: src/ttbi.pc.in $(BUILD)/install/dirs
	sed -e 's|@PREFIX@|$(PREFIX)|; s|@LIBDIR@|$(LIBDIR)|; s|@INCLUDEDIR@|$(INCLUDEDIR)|' \
	  -e 's|@VERSION@|$(VERSION)|; s|@LIBS@|$(strip $(LIBS))|' $< >$@

EXAMPLE_FILES := $(wildcard tests/embed/*.c tests/embed/*.cpp tests/embed/README.md)

install: all $(BUILD)/install/ttbi $(BUILD)/install/ttbi.pc
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(INCLUDEDIR) $(DESTDIR)$(LIBDIR)/pkgconfig \
	  $(DESTDIR)$(DATADIR)/plots $(DESTDIR)$(DATADIR)/cases $(DESTDIR)$(DATADIR)/examples
	install -m 755 $(BUILD)/install/ttbi $(DESTDIR)$(BINDIR)/ttbi
	install -m 644 include/ttbi.h $(DESTDIR)$(INCLUDEDIR)/ttbi.h
	install -m 644 $(BUILD)/libttbi.a $(DESTDIR)$(LIBDIR)/libttbi.a
	install -m 755 $(SO_FILE) $(DESTDIR)$(LIBDIR)/$(notdir $(SO_FILE))
	ln -sf $(notdir $(SO_FILE)) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libttbi.so
	install -m 644 $(BUILD)/install/ttbi.pc $(DESTDIR)$(LIBDIR)/pkgconfig/ttbi.pc
	install -m 644 plots/*.gp $(DESTDIR)$(DATADIR)/plots
	install -m 644 cases/*.yaml cases/README.md $(DESTDIR)$(DATADIR)/cases
	install -m 644 $(EXAMPLE_FILES) $(DESTDIR)$(DATADIR)/examples

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/ttbi $(DESTDIR)$(INCLUDEDIR)/ttbi.h $(DESTDIR)$(LIBDIR)/libttbi.a \
	  $(DESTDIR)$(LIBDIR)/libttbi.so $(DESTDIR)$(LIBDIR)/libttbi.so.* \
	  $(DESTDIR)$(LIBDIR)/pkgconfig/ttbi.pc
	rm -rf $(DESTDIR)$(DATADIR)

clean:
	rm -rf $(BUILD)

-include $(LIB_OBJ:.o=.d) $(CLI_OBJ:.o=.d) $(INSTALL_CLI_OBJ:.o=.d) $(TEST_SUPPORT_OBJ:.o=.d) \
  $(TEST_BIN:=.d)
