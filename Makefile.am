# Non-recursive build.  Four folders, four layers (docs/DESIGN.md): each
# library is compiled with the include path of its own folder and of the
# folders below it only, so an upward include does not compile.
#   src/engine   libengine.a   the mechanism: plain C, no I/O, no foreign library
#   src/numeric  libnumeric.a  the optimizer (NLopt) and the column dynamics (GSL)
#   src/cmd      libcmd.a      the command language, settings, reports, files, gnuplot
#   src/ui       hardpoint     main, the readline REPL and the ncurses view
ACLOCAL_AMFLAGS = -I m4
AM_CFLAGS = -std=c11 $(WARN_CFLAGS) $(SANITIZE_CFLAGS)
AM_LDFLAGS = $(SANITIZE_CFLAGS)
ENGINE_INC = -I$(top_srcdir)/src/engine
NUMERIC_INC = -I$(top_srcdir)/src/numeric $(ENGINE_INC)
CMD_INC = -I$(top_srcdir)/src/cmd -I$(top_builddir)/src/cmd $(NUMERIC_INC)
UI_INC = -I$(top_srcdir)/src/ui -I$(top_builddir) $(CMD_INC)
AM_CPPFLAGS = -D_GNU_SOURCE $(UI_INC) -I$(top_srcdir)/tests/unit

noinst_LIBRARIES = libengine.a libnumeric.a libcmd.a

# The engine.  It never reads errno from libm, so sqrt and friends may
# inline; nor does it trap on floating-point exceptions, so comparisons and
# selects may be branch-free.  Neither changes a result (no -ffast-math:
# the order and rounding of every operation stay as written).
libengine_a_CPPFLAGS = -D_GNU_SOURCE $(ENGINE_INC)
libengine_a_CFLAGS = $(AM_CFLAGS) -fno-math-errno -fno-trapping-math
libengine_a_SOURCES = \
	src/engine/arb.c src/engine/arb.h src/engine/arm-solve.c src/engine/arm.c src/engine/arm.h \
	src/engine/axle.c src/engine/axle.h src/engine/charac.c src/engine/charac.h \
	src/engine/column.c src/engine/column.h src/engine/cost.c src/engine/cost.h src/engine/dense.h \
	src/engine/design.c src/engine/design.h src/engine/distance.c src/engine/distance.h src/engine/engine.h src/engine/equiv.c \
	src/engine/equiv.h src/engine/evaluate.c src/engine/evaluate.h src/engine/geom.c \
	src/engine/geom.h src/engine/joint.c src/engine/joint.h src/engine/kind-list.h src/engine/kind-fivelink.c \
	src/engine/kind-macpherson.c src/engine/kind-semitrailing.c src/engine/kind-trailing.c \
	src/engine/kind-wishbone.c src/engine/kind.c src/engine/kind.h src/engine/lin.h src/engine/lookup.c \
	src/engine/loads-axle.c src/engine/loads-case.c src/engine/loads-metric.c src/engine/loads.c src/engine/loads.h \
	src/engine/lookup.h src/engine/metric.c src/engine/metric.h src/engine/mount.c \
	src/engine/mount.h src/engine/patch.h src/engine/problem.c src/engine/problem.h src/engine/rig.h \
	src/engine/ride.c src/engine/ride.h \
	src/engine/rng.c src/engine/rng.h src/engine/roll.c src/engine/roll.h src/engine/sanity.c \
	src/engine/sanity.h src/engine/sketch.c src/engine/sketch.h src/engine/solve.c src/engine/solve.h src/engine/spring.c \
	src/engine/spring.h src/engine/steer.c src/engine/steer.h src/engine/study.c \
	src/engine/study.h src/engine/sweep.c src/engine/sweep.h src/engine/swing.c src/engine/swing.h src/engine/topo.c \
	src/engine/topo.h src/engine/vec3.h src/engine/vehicle.c src/engine/vehicle.h \
	src/engine/velocity.c src/engine/velocity.h src/engine/view.c src/engine/view.h src/engine/xalloc.c src/engine/xalloc.h

# The numeric layer: NLopt in optim.c, GSL in column-gsl.c; no session.
libnumeric_a_CPPFLAGS = -D_GNU_SOURCE $(NUMERIC_INC)
libnumeric_a_CFLAGS = $(AM_CFLAGS) $(NLOPT_CFLAGS) $(GSL_CFLAGS)
libnumeric_a_SOURCES = \
	src/numeric/column-gsl.c src/numeric/column-gsl.h src/numeric/optim-eval.c \
	src/numeric/optim-eval.h src/numeric/optim-gn.c src/numeric/optim-kkt.c \
	src/numeric/optim-nnls.c src/numeric/optim-opts.h src/numeric/optim.c src/numeric/optim.h

# The command layer: the language, reports and files; no terminal code.
libcmd_a_CPPFLAGS = -D_GNU_SOURCE $(CMD_INC)
libcmd_a_CFLAGS = $(AM_CFLAGS)
libcmd_a_SOURCES = \
	src/cmd/append.c src/cmd/append.h src/cmd/cmd-analysis.c src/cmd/cmd-args.c src/cmd/cmd-check.c src/cmd/cmd-check.h \
	src/cmd/cmd-cost.c src/cmd/cmd-design.c src/cmd/cmd-dynamics.c src/cmd/cmd-file.c \
	src/cmd/cmd-loads.c src/cmd/cmd-metric.c src/cmd/cmd-optim.c src/cmd/cmd-plot-geom.c \
	src/cmd/cmd-plot-geom.h src/cmd/cmd-plot-req.c src/cmd/cmd-plot-req.h \
	src/cmd/cmd-import.c src/cmd/cmd-plot.c src/cmd/cmd-report.c src/cmd/plot-build.h src/cmd/cmd-session.c src/cmd/cmd-show.c \
	src/cmd/cmd-steer.c src/cmd/cmd-study.c src/cmd/cmd-study.h src/cmd/cmd-table.c \
	src/cmd/cmd-topo-optim.c src/cmd/cmd-topo.c src/cmd/cmd-topo.h src/cmd/cmd-tui.c \
	src/cmd/cmd.c src/cmd/cmd.h src/cmd/compare.c src/cmd/compare.h src/cmd/cost-cmd.h \
	src/cmd/cost-report.c src/cmd/design-name.c src/cmd/design-name.h src/cmd/dyn-plot.c src/cmd/dyn-plot.h \
	src/cmd/dyn-run.c src/cmd/dyn-run.h src/cmd/dyn-state.c src/cmd/dyn-state.h src/cmd/handlers.h src/cmd/help.c src/cmd/help.h \
	src/cmd/import.h src/cmd/import-adams.c src/cmd/import-lsa.c src/cmd/import-optimumk.c \
	src/cmd/import-table.c src/cmd/import-util.c \
	src/cmd/loop.c src/cmd/loop.h src/cmd/number.c src/cmd/number.h src/cmd/param-accessory.c \
	src/cmd/optim-explain.c src/cmd/optim-explain.h \
	src/cmd/param-ride.c src/cmd/report-ride.c \
	src/cmd/param-base.c src/cmd/param-dynamics.c src/cmd/param-equiv.c src/cmd/param-loads.c src/cmd/param-pack.c \
	src/cmd/param-registry.c src/cmd/param-view.c src/cmd/param.c src/cmd/param.h src/cmd/plot-figure.c \
	src/cmd/plot-figure.h src/cmd/plot-geom-construct.c src/cmd/plot-geom-construct.h \
	src/cmd/plot-geom-req.h src/cmd/plot-geom-util.c src/cmd/plot-geom-util.h src/cmd/plot-geom.c \
	src/cmd/plot-geom.h src/cmd/plot-send.c src/cmd/plot-send.h src/cmd/plot-subject.c \
	src/cmd/plot-subject.h src/cmd/plot-view.c src/cmd/plot-view.h src/cmd/plot.c \
	src/cmd/plot.h src/cmd/points-csv.h src/cmd/preset.c src/cmd/preset.h src/cmd/recover.c src/cmd/recover.h \
	src/cmd/report-loads.c src/cmd/report-roll.c src/cmd/report-steer.c src/cmd/report.c src/cmd/report.h \
	src/cmd/save.c src/cmd/save.h src/cmd/script.c src/cmd/script.h src/cmd/serial.c \
	src/cmd/serial.h src/cmd/session.c src/cmd/session.h src/cmd/statefile.c \
	src/cmd/statefile.h src/cmd/strbuf.c src/cmd/strbuf.h src/cmd/study-plot.c \
	src/cmd/study-plot.h src/cmd/reader.c src/cmd/reader.h src/cmd/view-fig.c src/cmd/view-fig.h
nodist_libcmd_a_SOURCES = src/cmd/presets-data.c src/cmd/paths.h

# What links the layers below the front ends.
LIB_LAYERS = libcmd.a libnumeric.a libengine.a $(NLOPT_LIBS) $(GSL_LIBS)

# The front ends.
bin_PROGRAMS = hardpoint
TUI_SOURCES = src/ui/tui-geom.c src/ui/tui-gnuplot.c src/ui/tui-int.h src/ui/tui-io.c src/ui/tui-keys.c src/ui/tui-model.c src/ui/tui-model.h \
	src/ui/tui-plot.c src/ui/tui-screen.c src/ui/tui-sens.c src/ui/tui-text.c src/ui/tui.c src/ui/tui.h
hardpoint_SOURCES = src/ui/main.c src/ui/repl.h src/ui/repl.c $(TUI_SOURCES)
hardpoint_CPPFLAGS = -D_GNU_SOURCE $(UI_INC)
hardpoint_CFLAGS = $(AM_CFLAGS) $(READLINE_CFLAGS) $(NCURSES_CFLAGS)
hardpoint_LDADD = $(LIB_LAYERS) $(READLINE_LIBS) $(NCURSES_LIBS)
# The frame time of the view on a virtual screen: ./bench/tui-frame
EXTRA_PROGRAMS = bench/tui-frame
bench_tui_frame_SOURCES = bench/tui-frame.c $(TUI_SOURCES)
bench_tui_frame_CPPFLAGS = -D_GNU_SOURCE $(UI_INC)
bench_tui_frame_CFLAGS = $(AM_CFLAGS) -O2 $(NCURSES_CFLAGS)
bench_tui_frame_LDADD = $(LIB_LAYERS) $(NCURSES_LIBS)
CLEANFILES = bench/tui-frame$(EXEEXT)

# Where the program finds its data at run time, as a header that changes
# (and so rebuilds what includes it) exactly when the paths do: re-running
# configure with another --prefix rebuilds help.o.  -D flags would not.
src/cmd/paths.h: Makefile
	$(AM_V_GEN)$(MKDIR_P) src/cmd && { \
	  echo '/* paths.h - generated by make from the configured paths. */'; \
	  echo '#ifndef HP_PKGDATADIR'; echo '#define HP_PKGDATADIR "$(pkgdatadir)"'; echo '#endif'; \
	  echo '#ifndef HP_SRCDIR'; echo '#define HP_SRCDIR "$(abs_top_srcdir)"'; echo '#endif'; \
	  echo '#ifndef HP_BUILDDIR'; echo '#define HP_BUILDDIR "$(abs_top_builddir)"'; echo '#endif'; \
	} >$@.tmp && if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv -f $@.tmp $@; fi
src/cmd/libcmd_a-help.$(OBJEXT): src/cmd/paths.h

# Every presets/*.hp, in name order: a new preset is just a new file.
PRESETS = $(patsubst $(srcdir)/%,%,$(sort $(wildcard $(srcdir)/presets/*.hp)))
presetsdir = $(pkgdatadir)/presets
dist_presets_DATA = $(PRESETS)

# The embedded presets depend on the files and on their list: a removed or
# renamed preset changes no file's time, so the list is a file of its own,
# rewritten (and so newer) only when the set of presets changes.
src/cmd/presets.list: FORCE
	@$(MKDIR_P) src/cmd && echo '$(PRESETS)' >$@.tmp && \
	if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi
FORCE:
.PHONY: FORCE
src/cmd/presets-data.c: $(PRESETS) src/cmd/presets.list $(srcdir)/presets/embed.sh
	$(AM_V_GEN)$(MKDIR_P) src/cmd && sh $(srcdir)/presets/embed.sh $@ $(addprefix $(srcdir)/,$(PRESETS))
BUILT_SOURCES = src/cmd/presets-data.c src/cmd/paths.h
CLEANFILES += src/cmd/presets-data.c src/cmd/presets.list src/cmd/paths.h

helpdir = $(pkgdatadir)/help
dist_help_DATA = $(wildcard $(srcdir)/help/*.txt)

dist_man_MANS = man/hardpoint.1 man/hardpoint.5

# The case-study scripts and the documents, installed where the manual
# says (FILES): $(pkgdatadir)/studies and $(docdir).
studiesdir = $(pkgdatadir)/studies
dist_studies_DATA = $(wildcard $(srcdir)/studies/*.hp) $(wildcard $(srcdir)/studies/*.sh)
dist_doc_DATA = README.md docs/DESIGN.md docs/case-studies.md
docfiguresdir = $(docdir)/figures
dist_docfigures_DATA = $(wildcard $(srcdir)/docs/figures/*)

EXTRA_DIST = bootstrap presets/embed.sh README.md HACKING NEWS LICENSE .ci/run docs/DESIGN.md docs/case-studies.md \
	studies/family.hp studies/sports.hp studies/suv.hp studies/dynamics.hp \
	$(wildcard $(srcdir)/docs/figures/*.png) studies/fan-out.sh

# Tests.  Every tests/unit/test-NAME.c is a TAP program built from that
# one file and linked with the layers (a static library adds only what a
# test calls, so an engine test links the engine alone); the shell suites
# drive the program.  A new unit test is a file and a word in check_PROGRAMS.
check_PROGRAMS = tests/unit/test-arb tests/unit/test-charac tests/unit/test-confine tests/unit/test-cost \
	tests/unit/test-design-data tests/unit/test-distance tests/unit/test-dynamics tests/unit/test-equiv \
	tests/unit/test-fivelink tests/unit/test-help tests/unit/test-joint tests/unit/test-loads \
	tests/unit/test-mask tests/unit/test-metric tests/unit/test-optim tests/unit/test-ratio \
	tests/unit/test-reader tests/unit/test-rear tests/unit/test-roundtrip tests/unit/test-sanity \
	tests/unit/test-ride tests/unit/test-solve tests/unit/test-steer tests/unit/test-study \
	tests/unit/test-trust tests/unit/test-vehicle tests/unit/test-view
# tests/fuzz/words prints the registries' words for the fuzzing dictionary
# (tests/fuzz/dict.sh; tests/fuzz.sh checks it): built with the program, as
# the campaigns and tests/fuzz.sh need it; not a test.
noinst_PROGRAMS = tests/fuzz/words
LDADD = $(LIB_LAYERS)
noinst_HEADERS = tests/unit/tap.h tests/unit/preset-load.h
tests_unit_test_trust_SOURCES = tests/unit/test-trust.c bench/trust-tasks.h bench/trust-tasks.c
tests_unit_test_trust_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/bench
SHELL_TESTS = tests/append.sh tests/check-bad.sh tests/check-golden.sh tests/check.sh tests/compare.sh \
	tests/constrain.sh tests/csv.sh tests/cycles.sh tests/design-data.sh \
	tests/dynamics.sh tests/edges.sh tests/files.sh tests/fuzz.sh tests/geometry.sh tests/import.sh \
	tests/install.sh tests/listing.sh \
	tests/loop.sh tests/man.sh tests/one-reader.sh tests/plot.sh tests/readers.sh tests/readme.sh tests/report.sh tests/reliability.sh \
	tests/repl.sh tests/signals.sh tests/study.sh tests/topology.sh tests/tui.sh \
	tests/verify.sh
TESTS = $(check_PROGRAMS) $(SHELL_TESTS)
EXTRA_DIST += $(SHELL_TESTS) tests/tap.sh tests/numdiff.awk tests/one-reader.awk tests/golden tests/bad tests/import \
	tests/fuzz/build.sh tests/fuzz/campaign.sh tests/fuzz/campaign-afl.sh tests/fuzz/dict.sh \
	tests/fuzz/driver.c tests/fuzz/fuzz-hardpoint.c tests/fuzz/corpus tests/fuzz/crashes .ci/readme-command tests/valgrind.sh docs/fuzzing.md

# --- suites: fast and slow ---
# `make check` runs every suite.  `make check-fast` leaves out the slow
# ones (terminals driven through tmux, gnuplot, the optimizer and the
# studies, the python check of the golden numbers, the fuzzing harness,
# which builds itself with sanitizers), which `make check-slow` runs
# alone.  `make check-valgrind` runs the command-level
# suites with every run of the program under valgrind (CI does).
SLOW_TESTS = tests/repl.sh tests/tui.sh tests/plot.sh tests/geometry.sh tests/unit/test-optim tests/unit/test-trust tests/unit/test-study \
	tests/study.sh tests/verify.sh tests/install.sh tests/signals.sh tests/fuzz.sh tests/report.sh
check-fast: all
	$(MAKE) $(AM_MAKEFLAGS) check TESTS='$(filter-out $(SLOW_TESTS),$(TESTS))'
check-slow: all
	$(MAKE) $(AM_MAKEFLAGS) check TESTS='$(filter $(SLOW_TESTS),$(TESTS))'
check-valgrind: all
	$(MAKE) $(AM_MAKEFLAGS) check TESTS=tests/valgrind.sh
.PHONY: check-fast check-slow check-valgrind
# make distcheck builds the tarball with warnings as errors.
AM_DISTCHECK_CONFIGURE_FLAGS = --enable-debug
# make fuzz: a libFuzzer campaign (docs/fuzzing.md); FUZZ_TIME seconds,
# FUZZ_JOBS processes, FUZZ_DIR for its corpus, crashes and logs.
FUZZ_TIME = 600
FUZZ_JOBS = 1
.PHONY: fuzz
fuzz: $(BUILT_SOURCES) hardpoint$(EXEEXT) tests/fuzz/words$(EXEEXT)
	srcdir=$(abs_top_srcdir) build=$(abs_top_builddir) sh $(srcdir)/tests/fuzz/campaign.sh $(FUZZ_TIME) $(FUZZ_JOBS)
TEST_EXTENSIONS = .sh
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
SH_LOG_DRIVER = $(LOG_DRIVER)
SH_LOG_COMPILER = $(SHELL)
AM_TESTS_ENVIRONMENT = HARDPOINT=$(abs_top_builddir)/hardpoint$(EXEEXT) \
	HARDPOINT_DATADIR=$(abs_top_srcdir) srcdir=$(abs_top_srcdir) \
	GNUPLOT='$(GNUPLOT)' TMUX_BIN='$(TMUX)' PYTHON3='$(PYTHON3)' VALGRIND='$(VALGRIND)'; \
	export HARDPOINT HARDPOINT_DATADIR srcdir GNUPLOT TMUX_BIN PYTHON3 VALGRIND; \
	: "$${ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:exitcode=86}"; \
	: "$${UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=86}"; \
	export ASAN_OPTIONS UBSAN_OPTIONS;

# Benchmark: figures, not pass/fail.
EXTRA_PROGRAMS += bench/bench
bench_bench_SOURCES = bench/bench.c
bench_bench_LDADD = $(LIB_LAYERS)
bench_bench_CFLAGS = $(AM_CFLAGS) -O2
# The trust benchmark (issue 15): ./bench/trust [-n STARTS] [-t TASK] [-a ALGO]
EXTRA_PROGRAMS += bench/trust
bench_trust_SOURCES = bench/trust.c bench/trust-tasks.h bench/trust-tasks.c
bench_trust_LDADD = $(LIB_LAYERS)
bench_trust_CFLAGS = $(AM_CFLAGS) -O2
# The pose rates beside an older tree's, built in the same run:
# bench/compare.sh [REV] (29e0c86 by default), with bench/poses.c.
EXTRA_PROGRAMS += bench/poses
bench_poses_SOURCES = bench/poses.c
bench_poses_LDADD = $(LIB_LAYERS)
bench_poses_CFLAGS = $(AM_CFLAGS) -O2
EXTRA_DIST += bench/compare.sh
BENCH_BASE = 29e0c86
.PHONY: bench
bench: bench/bench$(EXEEXT) bench/tui-frame$(EXEEXT) bench/trust$(EXEEXT) bench/poses$(EXEEXT)
	srcdir='$(abs_top_srcdir)' builddir='$(abs_top_builddir)' CC='$(CC)' \
	  LINK_LIBS='$(NLOPT_LIBS) $(GSL_LIBS) $(LIBS)' $(SHELL) $(srcdir)/bench/compare.sh $(BENCH_BASE)
	./bench/bench$(EXEEXT)
	./bench/tui-frame$(EXEEXT)
	./bench/trust$(EXEEXT)
CLEANFILES += bench/bench$(EXEEXT) bench/trust$(EXEEXT) bench/poses$(EXEEXT)
