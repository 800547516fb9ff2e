# ttbi — coupled train–track–bridge dynamics.  make deps | make | make test | make baseline | make bench
#        | make paper
#        | make install [PREFIX=/usr/local] [DESTDIR=] | make uninstall
#   make asan | make valgrind | make fuzz FUZZ_SECONDS=N  (sanitizers and fuzzing)
# Settings (override on the command line, e.g. make CC=clang).  CFLAGS and LDFLAGS of the command
# line or the environment are added after the flags the build needs (ALL_CFLAGS), never instead.
CC      ?= cc
OPT     ?= -O2 -g
CFLAGS  ?=
LDFLAGS ?=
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
ARPACK_LIBS     ?= -larpack
MPI_CFLAGS      ?= $(shell mpicc --showme:compile 2>/dev/null)
MPI_LIBS        ?= $(shell mpicc --showme:link 2>/dev/null || echo -lmpi)
CMOCKA_LIBS     ?= $(shell pkg-config --libs cmocka 2>/dev/null || echo -lcmocka)
GSL_CFLAGS      ?= $(shell pkg-config --cflags gsl 2>/dev/null)
GSL_LIBS        ?= $(shell pkg-config --libs gsl 2>/dev/null || echo -lgsl -lgslcblas)
PREFIX  ?= /usr/local
DESTDIR ?=
LIBDIR  ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
# The CLI finds its plot scripts and cases at run time in ../share/ttbi beside its bin/
# (src/cli/cli_data_dir.c), so these two go together.
BINDIR  := $(PREFIX)/bin
DATADIR := $(PREFIX)/share/ttbi

ALL_CFLAGS = $(CSTD) $(OPT) $(WARN) -fPIC -Iinclude -Isrc $(KLU_CFLAGS) $(SUNDIALS_CFLAGS) \
  $(YAML_CFLAGS) $(GSL_CFLAGS) -MMD -MP $(CFLAGS)
LIBS    := $(SUNDIALS_LIBS) $(KLU_LIBS) $(YAML_LIBS) $(FFTW_LIBS) $(ARPACK_LIBS) $(LAPACK_LIBS) $(GSL_LIBS) \
  -lpthread -lm

BUILD   := build
# The version of include/ttbi.h; the shared library's soname carries the major number.
VERSION := $(shell sed -n 's/^\#define TTBI_VERSION_[A-Z]* \([0-9][0-9]*\)$$/\1/p' include/ttbi.h | paste -sd. -)
SONAME  := libttbi.so.$(firstword $(subst ., ,$(VERSION)))
SO_FILE := $(BUILD)/libttbi.so.$(VERSION)
# src/ holds one folder per layer (README, Code map); the library is every layer but cli/.
LAYERS  := base case model assemble output solve fit
LIB_SRC := $(foreach layer,$(LAYERS),$(wildcard src/$(layer)/*.c))
CLI_SRC := $(wildcard src/cli/*.c)
LIB_OBJ := $(LIB_SRC:src/%.c=$(BUILD)/obj/%.o)
CLI_OBJ := $(CLI_SRC:src/%.c=$(BUILD)/obj/%.o)
TEST_SRC := $(wildcard tests/test_*.c)
# Under make asan, not the programs that replace malloc for the whole process (ASan's allocator
# owns it: test_out_of_memory_anywhere, test_gsl_errors); the one that wraps the library's own
# calls (test_alloc_failure) runs.
TEST_BIN := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
ifeq ($(SANITIZE),address)
TEST_BIN := $(filter-out $(BUILD)/tests/test_out_of_memory_anywhere $(BUILD)/tests/test_gsl_errors,\
  $(TEST_BIN))
endif
# The support objects linked into every test program; the failing allocator (it replaces malloc
# for the whole process) only into the two programs that use it, and neither under ASan; the
# made record (it calls ttbi_calibrate, which test_gsl_errors shows is not linked) only into the
# campaign tests that fit it.
FAILING_ALLOCATOR := tests/failing_allocator.c
FAILING_ALLOCATOR_OBJ := $(BUILD)/obj/tests/failing_allocator.o
MODEL_RECORD := tests/model_record.c
MODEL_RECORD_OBJ := $(BUILD)/obj/tests/model_record.o
TEST_SUPPORT := $(filter-out $(TEST_SRC) $(FAILING_ALLOCATOR) $(MODEL_RECORD),$(wildcard tests/*.c))
TEST_SUPPORT_OBJ := $(TEST_SUPPORT:tests/%.c=$(BUILD)/obj/tests/%.o)

.PHONY: all deps test baseline test-prefix check-layers bench paper plots clean install uninstall FORCE asan valgrind \
  fuzz
.SECONDARY: $(TEST_SUPPORT_OBJ) $(FAILING_ALLOCATOR_OBJ) $(MODEL_RECORD_OBJ)

all: $(BUILD)/ttbi $(BUILD)/libttbi.a $(BUILD)/libttbi.so $(BUILD)/$(SONAME)

# The paper's case, its figures and the IDA cross-check (long: minutes), into out/.
paper: all
	$(BUILD)/ttbi run cases/yellow-river.yaml -o out/yellow-river
	$(BUILD)/ttbi plot out/yellow-river
	$(BUILD)/ttbi crosscheck cases/yellow-river.yaml -o out/yellow-river-crosscheck

plots: all
	$(BUILD)/ttbi plot out/yellow-river

# The README's figures into plots/figures/ (generated, not tracked: a fresh clone draws them
# here; minutes, for the Yellow River speed sweep): README "Speed sweeps and resonance",
# "Monitoring: the passage runner".
.PHONY: figures
FIGURES_DIR := plots/figures
figures: all
	@mkdir -p $(FIGURES_DIR)
	$(BUILD)/ttbi sweep cases/short-span-speeds.yaml -o out/short-span-speeds
	$(BUILD)/ttbi plot out/short-span-speeds
	cp out/short-span-speeds/fig_study_resonance.png $(FIGURES_DIR)/short-span-resonance.png
	$(BUILD)/ttbi sweep cases/yellow-river-speeds.yaml -o out/speeds
	$(BUILD)/ttbi plot out/speeds
	cp out/speeds/fig_study_resonance.png $(FIGURES_DIR)/yellow-river-resonance.png
	$(BUILD)/ttbi passages cases/monitoring/campaign.yaml -o out/monitoring
	$(BUILD)/ttbi plot out/monitoring
	cp out/monitoring/fig_passages.png $(FIGURES_DIR)/monitoring-campaign.png

# The 3D CalculiX example (README, "A bridge from your FE program"), into out/calculix/: ccx on
# the twin-girder deck, the converter (rewriting the shipped shapes and modes beside the case,
# which must carry the same modes), the run and its plots.
.PHONY: calculix-example
CALCULIX_DIR := cases/calculix
calculix-example: all
	@mkdir -p out/calculix
	cp $(CALCULIX_DIR)/twin-girder.inp out/calculix/
	cd out/calculix && ccx -i twin-girder >ccx.log
	python3 $(CALCULIX_DIR)/ccx_to_modal.py out/calculix/twin-girder.dat $(CALCULIX_DIR)/twin-girder.inp \
	  --set TRACK1 --vertical=-z --damping-ratio 0.015 --csv $(CALCULIX_DIR)/twin-girder-modes.csv \
	  --yaml $(CALCULIX_DIR)/twin-girder-modes.yaml
	@grep f_Hz $(CALCULIX_DIR)/twin-girder-modes.yaml >out/calculix/modes-converted.txt
	@grep f_Hz $(CALCULIX_DIR)/twin-girder.yaml >out/calculix/modes-in-case.txt
	@cmp -s out/calculix/modes-converted.txt out/calculix/modes-in-case.txt || \
	  { echo "$(CALCULIX_DIR)/twin-girder.yaml: its modes differ from twin-girder-modes.yaml: copy them"; exit 1; }
	$(BUILD)/ttbi run $(CALCULIX_DIR)/twin-girder.yaml -o out/calculix/twin-girder
	$(BUILD)/ttbi plot out/calculix/twin-girder

deps:
	apt-get update
	DEBIAN_FRONTEND=noninteractive apt-get install -y build-essential pkg-config \
	  libsuitesparse-dev libsundials-dev libyaml-dev libcmocka-dev gnuplot-nox \
	  libfftw3-dev liblapack-dev liblapacke-dev libgsl-dev openmpi-bin libopenmpi-dev \
	  valgrind clang libclang-rt-14-dev locales calculix-ccx python3 libarpack2-dev
	$(MAKE) all

# Only the ttbi_* functions of ttbi.h (TTBI_API) are exported from libttbi.so.
$(LIB_OBJ): ALL_CFLAGS += -fvisibility=hidden

# Open MPI for `ttbi sweep --mpi` and `ttbi passages --mpi`: only the command line compiles against it and links it
$(BUILD)/obj/cli/cli_sweep_mpi.o $(BUILD)/obj/cli/cli_passages_mpi.o: ALL_CFLAGS += $(MPI_CFLAGS)

$(BUILD)/obj/%.o: src/%.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/obj/tests/%.o: tests/%.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -Itests -c $< -o $@

$(BUILD)/libttbi.a: $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(SO_FILE): $(LIB_OBJ)
	$(CC) -shared -Wl,-soname,$(SONAME) -Wl,--no-undefined $(LDFLAGS) -o $@ $^ $(LIBS)

$(BUILD)/$(SONAME) $(BUILD)/libttbi.so: $(SO_FILE)
	ln -sf $(notdir $<) $@

$(BUILD)/ttbi: $(CLI_OBJ) $(BUILD)/libttbi.a
	$(CC) $(LDFLAGS) -o $@ $(CLI_OBJ) $(BUILD)/libttbi.a $(LIBS) $(MPI_LIBS)

$(BUILD)/tests/%: tests/%.c $(TEST_SUPPORT_OBJ) $(BUILD)/libttbi.a
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -Itests $(LDFLAGS) -o $@ $< $(TEST_SUPPORT_OBJ) $(TEST_EXTRA_OBJ) $(BUILD)/libttbi.a \
	  $(LIBS) $(CMOCKA_LIBS) $(TEST_LDFLAGS)

# Allocation failures injected into the library's own code (the static library's objects).
$(BUILD)/tests/test_alloc_failure: TEST_LDFLAGS = -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free
# Every allocation of the process failing in turn (tests/failing_allocator.c).
$(BUILD)/tests/test_out_of_memory_anywhere $(BUILD)/tests/test_gsl_errors: $(FAILING_ALLOCATOR_OBJ)
$(BUILD)/tests/test_out_of_memory_anywhere $(BUILD)/tests/test_gsl_errors: \
  TEST_EXTRA_OBJ = $(FAILING_ALLOCATOR_OBJ)
# A noiseless record made by a run and fitted back (tests/model_record.c).
$(BUILD)/tests/test_passage_speed $(BUILD)/tests/test_passage_consist: $(MODEL_RECORD_OBJ)
$(BUILD)/tests/test_passage_speed $(BUILD)/tests/test_passage_consist: \
  TEST_EXTRA_OBJ = $(MODEL_RECORD_OBJ)

# The fuzz targets, built with this compiler and renamed, replay their seeds and regression
# inputs inside make test (tests/test_fuzz_regressions.c).
FUZZ_TARGETS := case_load set_override profile_csv
FUZZ_REPLAY_OBJ := $(FUZZ_TARGETS:%=$(BUILD)/obj/fuzz/fuzz_%.o) $(BUILD)/obj/fuzz/fuzz_input.o
$(BUILD)/obj/fuzz/fuzz_%.o: tests/fuzz/fuzz_%.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -Itests/fuzz -DLLVMFuzzerTestOneInput=fuzz_$*_one -c $< -o $@
$(BUILD)/obj/fuzz/fuzz_input.o: tests/fuzz/fuzz_input.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -Itests/fuzz -c $< -o $@
$(BUILD)/tests/test_fuzz_regressions: $(FUZZ_REPLAY_OBJ)
$(BUILD)/tests/test_fuzz_regressions: TEST_EXTRA_OBJ = $(FUZZ_REPLAY_OBJ)

# Every test program runs from the top directory; the last line counts all cmocka tests.
# tests/test_install.c inspects an installation into TEST_PREFIX, made first, and checks that
# one into TEST_UNINSTALLED was removed by make uninstall.
TEST_PREFIX      := $(CURDIR)/$(BUILD)/test-prefix
TEST_UNINSTALLED := $(CURDIR)/$(BUILD)/test-uninstalled
$(BUILD)/tests/test_install: ALL_CFLAGS += -DTEST_PREFIX='"$(TEST_PREFIX)"' \
  -DTEST_UNINSTALLED='"$(TEST_UNINSTALLED)"'

test-prefix: all
	@rm -rf $(TEST_PREFIX) $(TEST_UNINSTALLED)
	@$(MAKE) --no-print-directory install PREFIX=$(TEST_UNINSTALLED) >/dev/null
	@$(MAKE) --no-print-directory uninstall PREFIX=$(TEST_UNINSTALLED) >/dev/null
	@$(MAKE) --no-print-directory install PREFIX=$(TEST_PREFIX) >/dev/null

# A layering violation fails make test but does not hide the tests' results.
test: all $(TEST_BIN) test-prefix $(LIB_OBJ) $(CLI_OBJ)
	@sh tests/check_layers.sh $(BUILD)/obj; layers=$$?; sh tests/run_tests.sh $(TEST_BIN) && exit $$layers

# The regression baselines of the shipped cases (tests/test_baselines.c), rewritten from fresh
# runs of build/ttbi; the commit that changes tests/baselines/ says why.
baseline: all $(BUILD)/tests/test_baselines
	./$(BUILD)/tests/test_baselines --write

# The layers of src/ include and call one way only (README, Code map).
check-layers: $(LIB_OBJ) $(CLI_OBJ)
	@sh tests/check_layers.sh $(BUILD)/obj

# Benchmarks (tests/bench/README.md): build/bench/ttbi_bench prints the report and writes
# build/bench/report.txt.  Octave, for the A\b comparison only, is used when installed (it is not
# part of make deps: `apt-get install octave`); without it the comparison is reported as not run.
CHOLMOD_LIBS ?= -lcholmod
BENCH_ARGS   ?=
BENCH_STUDY  ?= yes
BENCH_SRC := $(wildcard tests/bench/*.c)
BENCH_OBJ := $(BENCH_SRC:tests/bench/%.c=$(BUILD)/obj/bench/%.o)

$(BUILD)/obj/bench/%.o: tests/bench/%.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -Itests -Itests/bench -c $< -o $@

$(BUILD)/bench/ttbi_bench: $(BENCH_OBJ) $(BUILD)/obj/tests/case_builders.o $(BUILD)/libttbi.a
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) -o $@ $(BENCH_OBJ) $(BUILD)/obj/tests/case_builders.o $(BUILD)/libttbi.a \
	  $(CHOLMOD_LIBS) $(LIBS)

bench: all $(BUILD)/bench/ttbi_bench
	./$(BUILD)/bench/ttbi_bench -o $(BUILD)/bench/report.txt $(BENCH_ARGS)
	@if [ "$(BENCH_STUDY)" != no ]; then sh tests/bench/study_bench.sh $(BUILD)/bench/report.txt \
	  $(if $(findstring --quick,$(BENCH_ARGS)),quick,); fi
	@sh tests/bench/modes_bench.sh $(BUILD)/bench/report.txt
	@sh tests/bench/modal_bench.sh $(BUILD)/bench/report.txt
	@sh tests/bench/passages_bench.sh $(BUILD)/bench/report.txt

-include $(BENCH_OBJ:.o=.d)

# ---- install ----------------------------------------------------------------------------------
# The installed CLI is build/ttbi itself (it finds DATADIR at run time); the pkg-config file is
# rebuilt when the directories change (the recorded ones).
FORCE:

$(BUILD)/install/dirs: FORCE
	@mkdir -p $(dir $@)
	@echo '$(PREFIX) $(LIBDIR) $(INCLUDEDIR)' | cmp -s - $@ || \
	  echo '$(PREFIX) $(LIBDIR) $(INCLUDEDIR)' >$@

$(BUILD)/install/ttbi.pc: src/ttbi.pc.in $(BUILD)/install/dirs
	sed -e 's|@PREFIX@|$(PREFIX)|; s|@LIBDIR@|$(LIBDIR)|; s|@INCLUDEDIR@|$(INCLUDEDIR)|' \
	  -e 's|@VERSION@|$(VERSION)|; s|@LIBS@|$(strip $(LIBS))|' $< >$@

EXAMPLE_FILES := $(wildcard tests/embed/*.c tests/embed/*.cpp tests/embed/README.md)

install: all $(BUILD)/install/ttbi.pc
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(INCLUDEDIR) $(DESTDIR)$(LIBDIR)/pkgconfig \
	  $(DESTDIR)$(DATADIR)/plots $(DESTDIR)$(DATADIR)/cases $(DESTDIR)$(DATADIR)/examples \
	  $(DESTDIR)$(DATADIR)/cases/trains $(DESTDIR)$(DATADIR)/cases/calculix
	install -m 755 $(BUILD)/ttbi $(DESTDIR)$(BINDIR)/ttbi
	install -m 644 include/ttbi.h $(DESTDIR)$(INCLUDEDIR)/ttbi.h
	install -m 644 $(BUILD)/libttbi.a $(DESTDIR)$(LIBDIR)/libttbi.a
	install -m 755 $(SO_FILE) $(DESTDIR)$(LIBDIR)/$(notdir $(SO_FILE))
	ln -sf $(notdir $(SO_FILE)) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libttbi.so
	install -m 644 $(BUILD)/install/ttbi.pc $(DESTDIR)$(LIBDIR)/pkgconfig/ttbi.pc
	install -m 644 plots/*.gp $(DESTDIR)$(DATADIR)/plots
	install -m 644 cases/*.yaml cases/README.md $(DESTDIR)$(DATADIR)/cases
	install -m 644 cases/trains/*.yaml $(DESTDIR)$(DATADIR)/cases/trains
	install -m 644 cases/calculix/*.inp cases/calculix/*.yaml cases/calculix/*.csv \
	  $(DESTDIR)$(DATADIR)/cases/calculix
	install -m 755 cases/calculix/ccx_to_modal.py $(DESTDIR)$(DATADIR)/cases/calculix
	cp -R cases/monitoring $(DESTDIR)$(DATADIR)/cases/
	install -m 644 $(EXAMPLE_FILES) $(DESTDIR)$(DATADIR)/examples

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/ttbi $(DESTDIR)$(INCLUDEDIR)/ttbi.h $(DESTDIR)$(LIBDIR)/libttbi.a \
	  $(DESTDIR)$(LIBDIR)/libttbi.so $(DESTDIR)$(LIBDIR)/libttbi.so.* \
	  $(DESTDIR)$(LIBDIR)/pkgconfig/ttbi.pc
	rm -rf $(DESTDIR)$(DATADIR)

clean:
	rm -rf $(BUILD) build-asan $(FUZZ_BUILD)

# The whole suite under AddressSanitizer and UBSan, in its own build directory; the CLI tests run
# the instrumented CLI (TTBI_CLI).  Any report fails the run (halt_on_error, leaks included), but
# for the C library's own leaks listed in tests/lsan.supp.
SAN_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
asan:
	ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 TTBI_CLI=./build-asan/ttbi \
	  $(MAKE) BUILD=build-asan CC="$(CC) $(SAN_FLAGS)" OPT="-O1 -g" SANITIZE=address test

# The test programs (and the CLI they start) and the CLI on every shipped case (shortened) under
# valgrind memcheck: any error or leak fails.  The long programs (Yellow River, the IDA cross-checks, the Frýba and Yang
# & Yau references) would take hours under valgrind; make asan covers them.
VALGRIND := valgrind --quiet --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect,possible \
  --errors-for-leak-kinds=definite,indirect,possible
VALGRIND_TESTS := test_bad_input test_beam_element test_case_load test_fuzz_regressions \
  test_modes test_newmark test_probes test_statics
VALGRIND_CASES := beam-moving-force beam-sprung-mass small-system yellow-river yellow-river-piers
valgrind: all $(VALGRIND_TESTS:%=$(BUILD)/tests/%)
	@set -e; for t in $(VALGRIND_TESTS); do echo "== valgrind $$t"; \
	  TTBI_CLI="$(VALGRIND) ./$(BUILD)/ttbi" $(VALGRIND) ./$(BUILD)/tests/$$t >$(BUILD)/valgrind-$$t.log 2>&1 || \
	  { cat $(BUILD)/valgrind-$$t.log; exit 1; }; done
	@set -e; for c in $(VALGRIND_CASES); do echo "== valgrind ttbi run cases/$$c.yaml (0.3 s)"; \
	  rm -rf $(BUILD)/valgrind-run; \
	  $(VALGRIND) ./$(BUILD)/ttbi run cases/$$c.yaml -o $(BUILD)/valgrind-run \
	    --set solver.t_end_s=0.3 >$(BUILD)/valgrind-$$c.log 2>&1 || \
	  { cat $(BUILD)/valgrind-$$c.log; exit 1; }; done
	@rm -rf $(BUILD)/valgrind-run
	@echo "valgrind: 0 errors, 0 leaks"

# libFuzzer (clang): each target FUZZ_SECONDS seconds, seeded from cases/, tests/data and
# tests/fuzz/corpus/TARGET (the corpus of the issue-9 runs, merged with -merge=1); new inputs go
# to build-fuzz/corpus/TARGET, crashes to build-fuzz/artifacts/TARGET/ (copy each into
# tests/fuzz/regressions/TARGET/: make test replays it).
FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 60
FUZZ_BUILD   := build-fuzz
FUZZ_CFLAGS  := $(CSTD) -O1 -g $(WARN) -Iinclude -Isrc -Itests/fuzz $(KLU_CFLAGS) $(SUNDIALS_CFLAGS) \
  $(YAML_CFLAGS) -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
FUZZ_LIB_OBJ := $(LIB_SRC:src/%.c=$(FUZZ_BUILD)/obj/%.o)
FUZZ_SEEDS_case_load    := cases tests/data tests/data/bad tests/fuzz/corpus/case_load \
  tests/fuzz/regressions/case_load
FUZZ_SEEDS_set_override := tests/fuzz/corpus/set_override tests/fuzz/regressions/set_override
FUZZ_SEEDS_profile_csv  := tests/data tests/fuzz/corpus/profile_csv tests/fuzz/regressions/profile_csv
.SECONDARY: $(FUZZ_TARGETS:%=$(FUZZ_BUILD)/fuzz_%) $(FUZZ_LIB_OBJ) $(FUZZ_BUILD)/obj/fuzz/fuzz_input.o \
  $(FUZZ_TARGETS:%=$(FUZZ_BUILD)/obj/fuzz/fuzz_%.o)
$(FUZZ_BUILD)/obj/%.o: src/%.c
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -c $< -o $@
$(FUZZ_BUILD)/obj/fuzz/%.o: tests/fuzz/%.c
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -c $< -o $@
$(FUZZ_BUILD)/fuzz_%: $(FUZZ_BUILD)/obj/fuzz/fuzz_%.o $(FUZZ_BUILD)/obj/fuzz/fuzz_input.o $(FUZZ_LIB_OBJ)
	$(FUZZ_CC) -fsanitize=fuzzer,address,undefined $(LDFLAGS) -o $@ $^ $(LIBS)
fuzz-run-%: $(FUZZ_BUILD)/fuzz_%
	@mkdir -p $(FUZZ_BUILD)/corpus/$* $(FUZZ_BUILD)/artifacts/$*
	@echo "== fuzz $* for $(FUZZ_SECONDS) s"
	-./$< -max_total_time=$(FUZZ_SECONDS) -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
	  -print_final_stats=1 -artifact_prefix=$(FUZZ_BUILD)/artifacts/$*/ \
	  $(FUZZ_BUILD)/corpus/$* $(FUZZ_SEEDS_$*) >$(FUZZ_BUILD)/fuzz_$*.log 2>&1
	@grep -E "^#[0-9]+[[:space:]]+(INITED|DONE)|stat::number_of_executed_units|stat::average_exec_per_sec|ERROR|SUMMARY" \
	  $(FUZZ_BUILD)/fuzz_$*.log
	@[ -z "$$(ls -A $(FUZZ_BUILD)/artifacts/$*)" ] || \
	  { echo "fuzz $*: crashes in $(FUZZ_BUILD)/artifacts/$*"; exit 1; }
fuzz:
	@status=0; for t in $(FUZZ_TARGETS); do \
	  $(MAKE) --no-print-directory fuzz-run-$$t || status=1; done; exit $$status

-include $(LIB_OBJ:.o=.d) $(CLI_OBJ:.o=.d) $(TEST_SUPPORT_OBJ:.o=.d) $(FAILING_ALLOCATOR_OBJ:.o=.d) \
  $(MODEL_RECORD_OBJ:.o=.d) \
  $(TEST_BIN:=.d)
