# rwycap: one non-recursive Makefile.
ACLOCAL_AMFLAGS = -I m4

AM_CPPFLAGS = -I$(top_builddir) -I$(top_srcdir)
# no fused multiply-add unless written: the same bits whatever -march
AM_CFLAGS = -std=gnu11 -pthread -ffp-contract=off $(WARN_CFLAGS) $(SAN_CFLAGS) $(GSL_CFLAGS)
AM_LDFLAGS = -pthread $(SAN_LDFLAGS)

# ---- the model: a private static library (GSL and libc only) --------------
noinst_LIBRARIES = src/librwymodel.a
src_librwymodel_a_SOURCES = \
	src/error.c src/error.h \
	src/grow.c src/grow.h \
	src/parallel.c src/parallel.h \
	src/dvec.c src/dvec.h \
	src/csv.c src/csv.h \
	src/params.c src/params.h \
	src/pairs.c src/pairs.h \
	src/numfmt.c src/numfmt.h \
	src/rng.c src/rng.h \
	src/link.c src/link.h \
	src/sched.c src/sched.h \
	src/engine.c src/engine.h src/engine_impl.h \
	src/engine_step.c src/engine_event.c \
	src/stats.c src/stats.h \
	src/replicate.c src/replicate.h \
	src/theory.c src/theory.h \
	src/capacity.c src/capacity.h \
	src/sweep.c src/sweep.h \
	src/sweep_csv.c src/sweep_csv.h \
	src/analyze.c src/analyze.h \
	src/tables.c src/tables.h \
	src/trace.c src/trace.h \
	src/atc/geo.c src/atc/geo.h \
	src/atc/track.c src/atc/track.h \
	src/atc/runway.c src/atc/runway.h \
	src/atc/demo.c src/atc/demo.h \
	src/atc/dubins.c src/atc/dubins.h \
	src/atc/lattice.c src/atc/lattice.h \
	src/atc/plan.c src/atc/plan.h \
	src/atc/model.c src/atc/model.h \
	src/atc/field.c src/atc/field.h src/atc/hypot.h \
	src/atc/fleet.c src/atc/fleet.h \
	src/atc/irl.c src/atc/irl.h \
	src/atc/eval.c src/atc/eval.h \
	src/atc/augment.c src/atc/augment.h \
	src/atc/study.c src/atc/study.h
MODEL_LIBS = src/librwymodel.a $(GSL_LIBS) -lm

# ---- the renderer: Cairo, Pango and libpng on top of the model ------------
noinst_LIBRARIES += render/librwyrender.a
render_librwyrender_a_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS) $(PANGOCAIRO_CFLAGS) \
	$(PNG_CFLAGS)
render_librwyrender_a_SOURCES = \
	render/canvas.c render/canvas.h \
	render/text.c render/text.h render/layout.c render/layout.h \
	render/colormap.c render/colormap.h render/viridis.inc \
	render/plot.c render/plot.h \
	render/contour.c render/contour.h \
	render/figure.c render/figure.h render/figdata.c \
	render/fig_schematic.c render/fig_link.c render/fig_uncertainty.c \
	render/fig_contours.c render/fig_capdelay.c render/fig_timeline.c \
	render/fig_curves.c render/fig_slope.c \
	render/fig_validation.c render/fig_atc.c
RENDER_LIBS = render/librwyrender.a $(MODEL_LIBS) $(PANGOCAIRO_LIBS) \
	$(CAIRO_LIBS) $(PNG_LIBS)

# ---- the front end: a private library of the commands, and a thin main ------
# ui/cli/ options, scenarios, output files, reports and dispatch; ui/cmd/
# one file per command; ui/tui/ the live view.  Tests link it too.
noinst_LIBRARIES += ui/librwyui.a
ui_librwyui_a_CFLAGS = $(AM_CFLAGS) $(INIH_CFLAGS) $(CAIRO_CFLAGS) \
	$(PANGOCAIRO_CFLAGS) $(NCURSES_CFLAGS)
ui_librwyui_a_SOURCES = \
	ui/commands.c ui/commands.h \
	ui/cli/cli.c ui/cli/cli.h \
	ui/cli/opt.c ui/cli/opt.h \
	ui/cli/setup.c ui/cli/setup.h \
	ui/cli/command.c ui/cli/command.h \
	ui/cli/outfile.c ui/cli/outfile.h \
	ui/cli/resume.c ui/cli/resume.h \
	ui/cli/figfile.c ui/cli/figfile.h \
	ui/cli/report.c ui/cli/report.h \
	ui/cli/mpi.c ui/cli/mpi.h \
	ui/cmd/common.c ui/cmd/common.h \
	ui/cmd/run.c ui/cmd/sweep.c ui/cmd/theory.c ui/cmd/analyze.c \
	ui/cmd/render.c ui/cmd/tui.c ui/cmd/capacity.c \
	ui/cmd/atc.c ui/cmd/atc.h \
	ui/cmd/atc_demo.c ui/cmd/atc_train.c ui/cmd/atc_eval.c ui/cmd/atc_sweep.c \
	ui/tui/tui.h ui/tui/loop.c ui/tui/keys.c ui/tui/knobs.c ui/tui/draw.c \
	ui/tui/estimate.c
if HAVE_MPI
ui_librwyui_a_CFLAGS += $(MPI_CFLAGS)
endif
UI_LIBS = ui/librwyui.a $(RENDER_LIBS) $(INIH_LIBS) $(NCURSES_LIBS)
if HAVE_MPI
UI_LIBS += $(MPI_LIBS)
endif

bin_PROGRAMS = rwycap
rwycap_SOURCES = ui/main.c
rwycap_LDADD = $(UI_LIBS)

dist_man_MANS = man/rwycap.1

# ---- tests ---------------------------------------------------------------------
TEST_LIB = tests/testlib.c tests/testlib.h
check_PROGRAMS = \
	tests/test_rng \
	tests/test_numfmt \
	tests/test_parallel \
	tests/test_link \
	tests/test_sched \
	tests/test_engine \
	tests/test_equiv \
	tests/test_theory \
	tests/test_pairs \
	tests/test_sweep \
	tests/test_render \
	tests/test_atc \
	tests/test_augment \
	tests/test_plan \
	tests/test_irl \
	tests/test_cache \
	tests/test_opt \
	tests/test_fuzz \
	tests/test_layout
tests_test_rng_SOURCES = tests/test_rng.c $(TEST_LIB)
tests_test_rng_LDADD = $(MODEL_LIBS)
tests_test_numfmt_SOURCES = tests/test_numfmt.c $(TEST_LIB)
tests_test_numfmt_LDADD = $(MODEL_LIBS)
tests_test_parallel_SOURCES = tests/test_parallel.c $(TEST_LIB)
tests_test_parallel_LDADD = $(MODEL_LIBS)
tests_test_link_SOURCES = tests/test_link.c $(TEST_LIB)
tests_test_link_LDADD = $(MODEL_LIBS)
tests_test_sched_SOURCES = tests/test_sched.c $(TEST_LIB)
tests_test_sched_LDADD = $(MODEL_LIBS)
tests_test_engine_SOURCES = tests/test_engine.c $(TEST_LIB)
tests_test_engine_LDADD = $(MODEL_LIBS)
tests_test_equiv_SOURCES = tests/test_equiv.c $(TEST_LIB)
tests_test_equiv_LDADD = $(MODEL_LIBS)
tests_test_theory_SOURCES = tests/test_theory.c $(TEST_LIB)
tests_test_theory_LDADD = $(MODEL_LIBS)
tests_test_pairs_SOURCES = tests/test_pairs.c $(TEST_LIB)
tests_test_pairs_LDADD = $(MODEL_LIBS)
tests_test_sweep_SOURCES = tests/test_sweep.c $(TEST_LIB)
tests_test_sweep_LDADD = $(MODEL_LIBS)
tests_test_render_SOURCES = tests/test_render.c $(TEST_LIB)
tests_test_render_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS) $(PNG_CFLAGS)
tests_test_render_LDADD = $(RENDER_LIBS)
tests_test_atc_SOURCES = tests/test_atc.c $(TEST_LIB)
tests_test_atc_LDADD = $(MODEL_LIBS)
tests_test_augment_SOURCES = tests/test_augment.c $(TEST_LIB)
tests_test_augment_LDADD = $(MODEL_LIBS)
tests_test_plan_SOURCES = tests/test_plan.c $(TEST_LIB)
tests_test_plan_LDADD = $(MODEL_LIBS)
tests_test_irl_SOURCES = tests/test_irl.c $(TEST_LIB)
tests_test_irl_LDADD = $(MODEL_LIBS)
tests_test_cache_SOURCES = tests/test_cache.c $(TEST_LIB)
tests_test_cache_LDADD = $(MODEL_LIBS)
tests_test_opt_SOURCES = tests/test_opt.c $(TEST_LIB)
tests_test_opt_LDADD = $(UI_LIBS)
tests_test_layout_SOURCES = tests/test_layout.c $(TEST_LIB)
tests_test_layout_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)
tests_test_layout_LDADD = $(UI_LIBS)
# the fuzz targets on their corpus, and mutations of it (see "fuzzing" below)
tests_test_fuzz_SOURCES = tests/test_fuzz.c tests/fuzz/targets.c tests/fuzz/targets.h \
	$(TEST_LIB)
tests_test_fuzz_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)
tests_test_fuzz_LDADD = $(UI_LIBS)

dist_check_SCRIPTS = tests/test_cli.sh tests/test_sweep.sh tests/test_render.sh \
	tests/test_tui.sh tests/test_man.sh tests/test_atc.sh tests/test_readme.sh \
	tests/test_hostile.sh tests/test_capacity.sh tests/test_golden.sh
TESTS = $(check_PROGRAMS) $(dist_check_SCRIPTS)
AM_TESTS_ENVIRONMENT = \
	RWYCAP='$(abs_top_builddir)/rwycap'; export RWYCAP; \
	MANPAGE='$(abs_top_srcdir)/man/rwycap.1'; export MANPAGE; \
	RWYCAP_MPI='$(with_mpi)'; export RWYCAP_MPI; \
	MPIRUN='$(MPIRUN)'; export MPIRUN; \
	README_TEST_FLAGS='$(README_TEST_FLAGS)'; export README_TEST_FLAGS; \
	LSAN_OPTIONS='suppressions=$(abs_top_srcdir)/tests/lsan.supp:print_suppressions=0'; \
	export LSAN_OPTIONS;
# the README's mpirun examples run in a build with MPI
if HAVE_MPI
README_TEST_FLAGS = --mpi
endif
EXTRA_DIST = README.md doc examples data .ci/run tests/data tests/lsan.supp tests/lib.sh render/figures.sh render/gallery \
	tests/bench_baseline.sh

# ---- benchmark (figures, not a test) -----------------------------------------------
EXTRA_PROGRAMS = tests/bench
tests_bench_SOURCES = tests/bench.c
tests_bench_LDADD = $(MODEL_LIBS)
CLEANFILES = tests/bench

bench: tests/bench$(EXEEXT) rwycap$(EXEEXT)
	./tests/bench$(EXEEXT)
	$(SHELL) $(srcdir)/tests/bench_baseline.sh

# Every figure of the paper into figures/ (see render/figures.sh).
figures: rwycap$(EXEEXT)
	$(SHELL) $(srcdir)/render/figures.sh ./rwycap$(EXEEXT) figures
.PHONY: bench figures

# ---- fuzzing (not part of make check) ---------------------------------------------
# tests/fuzz/README.  The targets (tests/fuzz/targets.c) run in make check
# through tests/test_fuzz, on the corpus and deterministic mutations of it.
# `make fuzz` builds one libFuzzer binary per target with clang into
# $(FUZZ_DIR)/ (tests/fuzz/fuzz.mk: the sources compiled again with
# -fsanitize=fuzzer,address,undefined, MPI left out) and runs each for
# FUZZ_SECONDS on a copy of its corpus; a crash, leak, timeout or
# out-of-memory leaves libFuzzer's crash-* (leak-*, timeout-*, oom-*) file
# in $(FUZZ_DIR)/artifacts/TARGET/ and fails.  Without clang it says so
# and succeeds.
CLANG ?= clang
FUZZ_SECONDS ?= 20
FUZZ_DIR = build-fuzz
FUZZ_TARGETS = ini sweep_csv cells slopes trace tracks model figure_input options resume
AM_TESTS_ENVIRONMENT += \
	FUZZ_CORPUS='$(abs_top_srcdir)/tests/fuzz/corpus'; export FUZZ_CORPUS;
EXTRA_DIST += tests/fuzz/README tests/fuzz/libfuzzer.c tests/fuzz/fuzz.mk \
	tests/fuzz/corpus tests/fuzz/regress tests/fuzz/crashes

fuzz: config.h
	@if ! command -v "$(CLANG)" >/dev/null 2>&1; then \
	  echo "make fuzz: $(CLANG) not found (Debian: clang libclang-rt-14-dev); nothing fuzzed"; \
	  exit 0; \
	fi; \
	$(MAKE) -f $(srcdir)/tests/fuzz/fuzz.mk \
	  srcdir='$(srcdir)' CLANG='$(CLANG)' FUZZ_DIR='$(FUZZ_DIR)' \
	  FUZZ_SECONDS='$(FUZZ_SECONDS)' FUZZ_TARGETS='$(FUZZ_TARGETS)' \
	  FUZZ_SOURCES='$(src_librwymodel_a_SOURCES) $(render_librwyrender_a_SOURCES) $(ui_librwyui_a_SOURCES)' \
	  FUZZ_CFLAGS='$(GSL_CFLAGS) $(INIH_CFLAGS) $(CAIRO_CFLAGS) $(PANGOCAIRO_CFLAGS) $(PNG_CFLAGS) $(NCURSES_CFLAGS)' \
	  FUZZ_LIBS='$(GSL_LIBS) $(PANGOCAIRO_LIBS) $(CAIRO_LIBS) $(PNG_LIBS) $(INIH_LIBS) $(NCURSES_LIBS)' \
	  LSAN_SUPP='$(abs_top_srcdir)/tests/lsan.supp' fuzz

fuzz-clean:
	rm -rf $(FUZZ_DIR)
clean-local: fuzz-clean
.PHONY: fuzz fuzz-clean
