# flexzoo: one non-recursive Makefile for the engine, the plugins and the tests.
ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(top_srcdir)/engine -I$(top_builddir) \
	-DFZ_PLUGINDIR='"$(plugindir)"' -DFZ_SCENARIODIR='"$(scenariodir)"'
AM_CFLAGS = $(FZ_CFLAGS) $(FZ_SAN_CFLAGS) $(GSL_CFLAGS) $(YAML_CFLAGS)
AM_LDFLAGS = $(FZ_SAN_LDFLAGS)

plugindir = $(pkglibdir)/plugins
scenariodir = $(pkgdatadir)/scenarios

EXTRA_DIST = autogen.sh README.md .clang-format build-aux/tap-driver.sh
CLEANFILES =
check_PROGRAMS =
check_LTLIBRARIES =
TESTS =
dist_check_SCRIPTS =
noinst_HEADERS =

# ---------------------------------------------------------------- engine ---
# The engine is built once, as a convenience library: the installed shared
# libflexzoo is made of it, and the flexzoo program links it in directly,
# so that ./flexzoo in the build tree is the program itself rather than
# libtool's wrapper script (which costs 7 ms a run, more than the paper's
# five hinges take to solve). The program also links GSL, libyaml and
# libltdl statically when it can (FZ_CLI_LIBS, m4/fz_static_cli.m4: 0.3 ms
# of dynamic loading a run); the shared library links them dynamically.
noinst_LTLIBRARIES = libflexzoo_core.la
lib_LTLIBRARIES = libflexzoo.la
libflexzoo_core_la_SOURCES = \
	engine/version.c \
	engine/registry.c \
	engine/run.c engine/run_internal.h \
	engine/accuracy.c \
	engine/study.c \
	engine/verify.c \
	engine/quantity.c \
	engine/util/cputime.c engine/util/cputime.h \
	engine/util/error_util.c engine/util/error_util.h \
	engine/numerics/bspline.c engine/numerics/bspline.h \
	engine/numerics/beam.c engine/numerics/beam.h \
	engine/numerics/strip2d.c engine/numerics/strip2d.h \
	engine/numerics/strain_density.h \
	engine/numerics/constraint.c engine/numerics/constraint.h \
	engine/numerics/model.c engine/numerics/model_internal.h \
	engine/numerics/model_check.c \
	engine/numerics/kkt.c engine/numerics/kkt.h engine/numerics/matref.h \
	engine/numerics/path.c engine/numerics/path.h \
	engine/numerics/solver_static.c \
	engine/numerics/solver_dynamic.c \
	engine/numerics/modal.c \
	engine/numerics/invariants.c \
	engine/numerics/stress.c \
	engine/numerics/loads.c \
	engine/numerics/frame.c engine/numerics/frame.h \
	engine/io/scenario.c \
	engine/io/output.c \
	engine/io/numfmt.c engine/io/numfmt.h \
	engine/io/plot.c \
	engine/io/csvtable.c engine/io/csvtable.h \
	engine/io/report.c \
	engine/io/json.c engine/io/json.h \
	engine/io/outdir.c \
	engine/util/sha256.c engine/util/sha256.h
# The report's script and style are files of their own (read and checked
# as JavaScript and CSS), built into report.c as arrays of lines.
BUILT_SOURCES = engine/io/report_js.h engine/io/report_css.h
EXTRA_DIST += engine/io/report.js engine/io/report.css
CLEANFILES += engine/io/report_js.h engine/io/report_css.h
engine/io/report_js.h: $(srcdir)/engine/io/report.js
	$(AM_V_GEN)$(MKDIR_P) engine/io && \
	  sed -e 's/\\/\\\\/g' -e 's/"/\\"/g' -e 's/^/"/' -e 's/$$/\\n",/' \
	    $(srcdir)/engine/io/report.js >$@.tmp && mv $@.tmp $@
engine/io/report_css.h: $(srcdir)/engine/io/report.css
	$(AM_V_GEN)$(MKDIR_P) engine/io && \
	  sed -e 's/\\/\\\\/g' -e 's/"/\\"/g' -e 's/^/"/' -e 's/$$/\\n",/' \
	    $(srcdir)/engine/io/report.css >$@.tmp && mv $@.tmp $@
libflexzoo_la_SOURCES =
libflexzoo_la_LIBADD = libflexzoo_core.la \
	$(GSL_LIBS) $(YAML_LIBS) $(LTDL_LIBS) $(LIBM)
libflexzoo_la_LDFLAGS = $(AM_LDFLAGS) -version-info $(FZ_LT_VERSION) \
	-export-symbols libflexzoo.sym
# libflexzoo exports exactly the functions its public headers declare: the
# list is made from the headers (tests/unit/t-exports.sh checks the result).
EXTRA_libflexzoo_la_DEPENDENCIES = libflexzoo.sym
libflexzoo.sym: $(flexzooinclude_HEADERS)
	$(AM_V_GEN)for h in $(flexzooinclude_HEADERS); do \
	  sed -n 's/^[A-Za-z][A-Za-z0-9_ ]*[ *]\(fz_[A-Za-z0-9_]*\)(.*/\1/p' \
	    $(srcdir)/$$h; \
	done | sort -u >$@.tmp && mv $@.tmp $@
CLEANFILES += libflexzoo.sym

flexzooincludedir = $(includedir)/flexzoo
flexzooinclude_HEADERS = \
	engine/flexzoo/flexzoo.h \
	engine/flexzoo/plugin.h \
	engine/flexzoo/settings.h \
	engine/flexzoo/quantity.h \
	engine/flexzoo/scenario.h \
	engine/flexzoo/registry.h \
	engine/flexzoo/model.h \
	engine/flexzoo/solver.h \
	engine/flexzoo/invariants.h \
	engine/flexzoo/run.h \
	engine/flexzoo/study.h \
	engine/flexzoo/verify.h \
	engine/flexzoo/plot.h \
	engine/flexzoo/report.h \
	engine/flexzoo/outdir.h

pkgconfig_DATA = flexzoo.pc

bin_PROGRAMS = flexzoo
flexzoo_SOURCES = engine/cli/cli.c \
	engine/cli/sweep_run.c engine/cli/sweep_run.h \
	engine/cli/sweep_merge.c \
	engine/cli/sweep_mpi.c engine/cli/sweep_mpi.h
flexzoo_CFLAGS = $(AM_CFLAGS) -pthread $(MPI_CFLAGS)
flexzoo_LDADD = libflexzoo_core.la $(FZ_CLI_LIBS) $(MPI_LIBS) -lpthread $(LIBM)

# The man page says where this build installs things (FILES, EXAMPLES):
# made from flexzoo.1.in with the directories configure and make chose.
# flexzoo-plugin(7) is the guide for hinge authors that template.c cites.
man_MANS = flexzoo.1 flexzoo-plugin.7
EXTRA_DIST += flexzoo.1.in flexzoo-plugin.7.in
CLEANFILES += flexzoo.1 flexzoo-plugin.7
FZ_MAN_SUBST = sed -e 's|@plugindir[@]|$(plugindir)|g' \
	-e 's|@scenariodir[@]|$(scenariodir)|g' \
	-e 's|@pkgdatadir[@]|$(pkgdatadir)|g'
flexzoo.1: $(srcdir)/flexzoo.1.in Makefile
	$(AM_V_GEN)$(FZ_MAN_SUBST) $(srcdir)/flexzoo.1.in >$@.tmp && mv $@.tmp $@
flexzoo-plugin.7: $(srcdir)/flexzoo-plugin.7.in Makefile
	$(AM_V_GEN)$(FZ_MAN_SUBST) $(srcdir)/flexzoo-plugin.7.in >$@.tmp && \
	  mv $@.tmp $@

# --------------------------------------------------------------- plugins ---
# Each module exports only its descriptor (STYLE.md: nothing else leaks).
FZ_PLUGIN_LDFLAGS = -module -avoid-version -shared -rpath $(plugindir) \
	-export-symbols-regex '^fz_hinge_plugin_v1$$' $(AM_LDFLAGS)

plugin_LTLIBRARIES = \
	plugins/circular.la \
	plugins/elliptical.la \
	plugins/leaf.la \
	plugins/solid_cross.la \
	plugins/two_flexure_cross.la \
	plugins/cross_spring.la \
	plugins/three_leaf.la \
	plugins/trapezoid.la \
	plugins/parabolic.la \
	plugins/hyperbolic.la \
	plugins/filleted_leaf.la \
	plugins/arc_leaf.la \
	plugins/butterfly.la
noinst_HEADERS += plugins/single_beam.h plugins/cross.h

plugins_circular_la_SOURCES = plugins/circular.c
plugins_circular_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_elliptical_la_SOURCES = plugins/elliptical.c
plugins_elliptical_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_leaf_la_SOURCES = plugins/leaf.c
plugins_leaf_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_solid_cross_la_SOURCES = plugins/solid_cross.c
plugins_solid_cross_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_two_flexure_cross_la_SOURCES = plugins/two_flexure_cross.c
plugins_two_flexure_cross_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_cross_spring_la_SOURCES = plugins/cross_spring.c
plugins_cross_spring_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_cross_spring_la_LIBADD = $(LIBM)
plugins_three_leaf_la_SOURCES = plugins/three_leaf.c
plugins_three_leaf_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_three_leaf_la_LIBADD = $(LIBM)
plugins_trapezoid_la_SOURCES = plugins/trapezoid.c
plugins_trapezoid_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_trapezoid_la_LIBADD = $(LIBM)
plugins_parabolic_la_SOURCES = plugins/parabolic.c
plugins_parabolic_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_parabolic_la_LIBADD = $(LIBM)
plugins_hyperbolic_la_SOURCES = plugins/hyperbolic.c
plugins_hyperbolic_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_hyperbolic_la_LIBADD = $(LIBM)
plugins_filleted_leaf_la_SOURCES = plugins/filleted_leaf.c
plugins_filleted_leaf_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_filleted_leaf_la_LIBADD = $(LIBM)
plugins_arc_leaf_la_SOURCES = plugins/arc_leaf.c
plugins_arc_leaf_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_arc_leaf_la_LIBADD = $(LIBM)
plugins_butterfly_la_SOURCES = plugins/butterfly.c
plugins_butterfly_la_LDFLAGS = $(FZ_PLUGIN_LDFLAGS)
plugins_butterfly_la_LIBADD = $(LIBM)

# ------------------------------------------------------------------ share ---
dist_scenario_DATA = \
	share/scenarios/paper.yaml \
	share/scenarios/reference.yaml \
	share/scenarios/converged.yaml \
	share/scenarios/converged-fixed.yaml \
	share/scenarios/design-notch.yaml \
	share/scenarios/design-sweep.yaml \
	share/scenarios/loaded-cross.yaml \
	share/scenarios/zoo.yaml
dist_pkgdata_DATA = share/template/template.c share/template/template-compound.c
# The README's pictures: every figure of paper.yaml, converged.yaml,
# design-notch.yaml and zoo.yaml (make doc-figures draws them again), the report's
# animation and a study's figure.
EXTRA_DIST += share/doc/figures share/doc/report-animation.png \
	share/doc/fig-sweep.png

# ------------------------------------------------------------------ tests ---
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
AM_TESTS_ENVIRONMENT = \
	FLEXZOO_PLUGIN_PATH='$(abs_top_builddir)/plugins'; export FLEXZOO_PLUGIN_PATH; \
	FZ_TOP_SRCDIR='$(abs_top_srcdir)'; export FZ_TOP_SRCDIR; \
	FZ_TOP_BUILDDIR='$(abs_top_builddir)'; export FZ_TOP_BUILDDIR; \
	FZ_SANITIZERS='$(FZ_SAN_CFLAGS)'; export FZ_SANITIZERS; \
	CC='$(CC)'; export CC;
noinst_HEADERS += tests/tap.h tests/exact.h tests/caserun.h
EXTRA_DIST += tests/tap.sh
TEST_LDADD = libflexzoo.la $(GSL_LIBS) $(LIBM)
# Tests of internals link the engine's convenience library (libflexzoo
# exports only its public API).
INTERNAL_LDADD = libflexzoo_core.la $(GSL_LIBS) $(YAML_LIBS) $(LTDL_LIBS) \
	$(LIBM)

check_PROGRAMS += tests/unit/t-bspline tests/unit/t-energy-fd \
	tests/unit/t-numfmt tests/unit/t-quantity tests/unit/t-directional \
	tests/unit/t-modal tests/unit/t-sha256 tests/unit/t-strip2d \
	tests/exact/t-single-beam tests/exact/t-cross-convergence
tests_unit_t_numfmt_LDADD = $(INTERNAL_LDADD)
tests_unit_t_strip2d_LDADD = $(INTERNAL_LDADD)
tests_unit_t_quantity_LDADD = $(TEST_LDADD)
tests_unit_t_directional_LDADD = $(INTERNAL_LDADD)
tests_unit_t_modal_LDADD = $(TEST_LDADD)
tests_unit_t_sha256_LDADD = $(INTERNAL_LDADD)
tests_unit_t_bspline_LDADD = $(INTERNAL_LDADD)
tests_unit_t_energy_fd_LDADD = $(TEST_LDADD)
tests_exact_t_single_beam_SOURCES = tests/exact/t-single-beam.c tests/exact.c tests/exact.h
tests_exact_t_single_beam_LDADD = $(TEST_LDADD)
tests_exact_t_cross_convergence_LDADD = $(TEST_LDADD)
TESTS += tests/unit/t-bspline tests/unit/t-energy-fd tests/unit/t-numfmt \
	tests/unit/t-quantity tests/unit/t-directional tests/unit/t-modal \
	tests/unit/t-sha256 tests/unit/t-strip2d \
	tests/exact/t-single-beam tests/exact/t-cross-convergence
check_PROGRAMS += tests/exact/t-invariants tests/dynamic/t-dynamic \
	tests/stress/t-stress
tests_stress_t_stress_SOURCES = tests/stress/t-stress.c tests/exact.c tests/exact.h
tests_stress_t_stress_LDADD = $(TEST_LDADD)
TESTS += tests/stress/t-stress
check_PROGRAMS += tests/stress/t-drives
tests_stress_t_drives_LDADD = $(TEST_LDADD)
TESTS += tests/stress/t-drives
# Units: E and depth from 1e-300 to 1e300, the same solution.
check_PROGRAMS += tests/stress/t-units
tests_stress_t_units_LDADD = $(TEST_LDADD)
TESTS += tests/stress/t-units
# Distinct models in distinct threads, bit-identical to serial.
check_PROGRAMS += tests/stress/t-threads
tests_stress_t_threads_CFLAGS = $(AM_CFLAGS) -pthread
tests_stress_t_threads_LDADD = $(TEST_LDADD) -lpthread
TESTS += tests/stress/t-threads
tests_dynamic_t_dynamic_LDADD = $(TEST_LDADD)
TESTS += tests/dynamic/t-dynamic
tests_exact_t_invariants_SOURCES = tests/exact/t-invariants.c tests/exact.c tests/exact.h
tests_exact_t_invariants_LDADD = $(TEST_LDADD)
TESTS += tests/exact/t-invariants
# Stress, the allowable rotation and the shape against exact solutions.
check_PROGRAMS += tests/exact/t-strength
tests_exact_t_strength_SOURCES = tests/exact/t-strength.c tests/exact.c tests/exact.h
tests_exact_t_strength_LDADD = $(TEST_LDADD)
TESTS += tests/exact/t-strength
# Loads on body 2 against exact solutions.
check_PROGRAMS += tests/exact/t-loads
tests_exact_t_loads_LDADD = $(TEST_LDADD)
TESTS += tests/exact/t-loads
# The support stiffness against exact values and central differences.
check_PROGRAMS += tests/exact/t-support
tests_exact_t_support_LDADD = $(TEST_LDADD)
TESTS += tests/exact/t-support
# The zoo (issue 17): three-leaf, cross-spring and trapezoid against a
# linear frame model, Haringx, Wittrick and the four-bar; the parabolic and
# hyperbolic notches against Lobontiu's closed forms and the exact solution.
check_PROGRAMS += tests/exact/t-zoo
tests_exact_t_zoo_SOURCES = tests/exact/t-zoo.c tests/exact.c tests/exact.h
tests_exact_t_zoo_LDADD = $(TEST_LDADD)
TESTS += tests/exact/t-zoo
# The model against the one-piece hinge (issue 19): elastic junctions and
# plane strain, leaves against a stored table of our 2-D FE.
check_PROGRAMS += tests/exact/t-fidelity
tests_exact_t_fidelity_SOURCES = tests/exact/t-fidelity.c tests/exact.c \
  tests/exact.h
tests_exact_t_fidelity_LDADD = $(TEST_LDADD)
TESTS += tests/exact/t-fidelity
# Load-controlled paths: the end-loaded cantilever, buckling.
check_PROGRAMS += tests/exact/t-loadpath
tests_exact_t_loadpath_LDADD = $(TEST_LDADD)
TESTS += tests/exact/t-loadpath
# Accuracy by request: the chosen discretisation's true error and estimate.
check_PROGRAMS += tests/exact/t-accuracy
tests_exact_t_accuracy_SOURCES = tests/exact/t-accuracy.c tests/exact.c tests/exact.h
tests_exact_t_accuracy_LDADD = $(TEST_LDADD)
TESTS += tests/exact/t-accuracy
# A parameter study's summary against the exact pure-moment solution.
check_PROGRAMS += tests/exact/t-sweep
tests_exact_t_sweep_SOURCES = tests/exact/t-sweep.c tests/exact.c tests/exact.h
tests_exact_t_sweep_CFLAGS = $(AM_CFLAGS) -pthread
tests_exact_t_sweep_LDADD = $(TEST_LDADD) -lpthread
TESTS += tests/exact/t-sweep

# Scenario parser and validator (reads share/scenarios/*.yaml, distributed
# as dist_scenario_DATA).
check_PROGRAMS += tests/scenario/t-scenario
tests_scenario_t_scenario_LDADD = libflexzoo.la $(YAML_LIBS)
TESTS += tests/scenario/t-scenario
# Parameter studies: the variants' values, order and errors.
check_PROGRAMS += tests/scenario/t-sweep
tests_scenario_t_sweep_LDADD = libflexzoo.la $(LIBM)
TESTS += tests/scenario/t-sweep

# Plugin loader: hostile modules (built by make check, never installed), the
# loader tests, the conformance suite over every plugin found, the template.
FZ_BROKEN_LDFLAGS = -module -avoid-version -shared -rpath /nowhere $(AM_LDFLAGS)
check_LTLIBRARIES += \
	tests/plugin/broken/wrong_abi.la \
	tests/plugin/broken/newer_minor.la \
	tests/plugin/broken/tiny.la \
	tests/plugin/broken/no_symbol.la \
	tests/plugin/broken/null_build.la \
	tests/plugin/broken/bad_params.la \
	tests/plugin/broken/dup_leaf.la
noinst_HEADERS += tests/plugin/broken/common.h
tests_plugin_broken_wrong_abi_la_SOURCES = tests/plugin/broken/wrong_abi.c
tests_plugin_broken_wrong_abi_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
tests_plugin_broken_newer_minor_la_SOURCES = tests/plugin/broken/newer_minor.c
tests_plugin_broken_newer_minor_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
tests_plugin_broken_tiny_la_SOURCES = tests/plugin/broken/tiny.c
tests_plugin_broken_tiny_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
tests_plugin_broken_no_symbol_la_SOURCES = tests/plugin/broken/no_symbol.c
tests_plugin_broken_no_symbol_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
tests_plugin_broken_null_build_la_SOURCES = tests/plugin/broken/null_build.c
tests_plugin_broken_null_build_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
tests_plugin_broken_bad_params_la_SOURCES = tests/plugin/broken/bad_params.c
tests_plugin_broken_bad_params_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
tests_plugin_broken_dup_leaf_la_SOURCES = tests/plugin/broken/dup_leaf.c
tests_plugin_broken_dup_leaf_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)

check_PROGRAMS += tests/plugin/t-loader tests/plugin/t-conformance
tests_plugin_t_loader_LDADD = $(TEST_LDADD)
tests_plugin_t_conformance_LDADD = $(TEST_LDADD)
TESTS += tests/plugin/t-loader tests/plugin/t-conformance \
	tests/plugin/t-template.sh
dist_check_SCRIPTS += tests/plugin/t-template.sh

# The layer rule: the numerics include nothing of scenarios, output, plots.
# The exports: libflexzoo's dynamic symbols are its public headers'.
TESTS += tests/unit/t-layers.sh tests/unit/t-exports.sh
dist_check_SCRIPTS += tests/unit/t-layers.sh tests/unit/t-exports.sh

# Golden tests of the real flexzoo binary (tests/cli/t-cli.sh, TAP).
TESTS += tests/cli/t-cli.sh
dist_check_SCRIPTS += tests/cli/t-cli.sh

# Output nobody can corrupt (issue 12): links, interrupts, reuse, limits.
TESTS += tests/cli/t-integrity.sh
dist_check_SCRIPTS += tests/cli/t-integrity.sh

# The paper's figures: gnuplot scripts beside the data, and their pictures.
TESTS += tests/cli/t-plots.sh
dist_check_SCRIPTS += tests/cli/t-plots.sh
# Parameter studies: threads, shards, resume, MPI, memory.
check_PROGRAMS += tests/cli/maxrss
TESTS += tests/cli/t-sweep.sh
dist_check_SCRIPTS += tests/cli/t-sweep.sh
# The report, DIR/index.html, in a real browser (headless Chromium; skipped
# where it is absent), its screenshot read by pngprobe (zlib).
if FZ_HAVE_ZLIB
check_PROGRAMS += tests/cli/pngprobe
tests_cli_pngprobe_LDADD = -lz
endif
EXTRA_DIST += tests/cli/pngprobe.c
TESTS += tests/cli/t-report.sh
dist_check_SCRIPTS += tests/cli/t-report.sh

# ----------------------------------------------------- the docs' figures ---
# Draw the figures of the three scenarios the README shows, as PNG, into
# share/doc/figures/SCENARIO/ of the source tree.
DOC_FIGURE_SCENARIOS = paper converged design-notch zoo
doc-figures: flexzoo$(EXEEXT) $(plugin_LTLIBRARIES)
	@for sc in $(DOC_FIGURE_SCENARIOS); do \
	  sed -e 's/plots: \[svg\]/plots: [svg, png]/' \
	      -e 's/plots: true/plots: [svg, png]/' \
	      $(srcdir)/share/scenarios/$$sc.yaml >out-doc-$$sc.yaml && \
	  FLEXZOO_PLUGIN_PATH='$(abs_top_builddir)/plugins' ./flexzoo$(EXEEXT) \
	    run -q --clean out-doc-$$sc.yaml -o out/doc/$$sc && \
	  rm -f out-doc-$$sc.yaml && \
	  $(MKDIR_P) $(srcdir)/share/doc/figures/$$sc && \
	  rm -f $(srcdir)/share/doc/figures/$$sc/*.png && \
	  cp out/doc/$$sc/plots/*.png $(srcdir)/share/doc/figures/$$sc/ && \
	  echo "share/doc/figures/$$sc/: $$(ls out/doc/$$sc/plots/*.png | wc -l) figures" \
	  || exit 1; \
	done
.PHONY: doc-figures

# ------------------------------------------------------------ the paper ---
# The README's main job: the paper's five hinges with the build-tree plugins.
paper: flexzoo$(EXEEXT) $(plugin_LTLIBRARIES)
	FLEXZOO_PLUGIN_PATH='$(abs_top_builddir)/plugins' ./flexzoo$(EXEEXT) \
	  run $(srcdir)/share/scenarios/paper.yaml -o out/paper
	@echo "results: out/paper/*.csv and out/paper/*.json"
.PHONY: paper
clean-local:
	-rm -rf out

# ------------------------------------------------------------ hardening ---

# Misbehaving plugins (tests/plugin/hostile, built by make check, never
# installed) and the test that drives them.
check_LTLIBRARIES += \
	tests/plugin/hostile/build_error.la \
	tests/plugin/hostile/free_dof.la \
	tests/plugin/hostile/redundant.la \
	tests/plugin/hostile/bad_thickness.la \
	tests/plugin/hostile/bad_builder.la
noinst_HEADERS += tests/plugin/hostile/hostile.h
tests_plugin_hostile_build_error_la_SOURCES = tests/plugin/hostile/build_error.c
tests_plugin_hostile_build_error_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
tests_plugin_hostile_free_dof_la_SOURCES = tests/plugin/hostile/free_dof.c
tests_plugin_hostile_free_dof_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
tests_plugin_hostile_redundant_la_SOURCES = tests/plugin/hostile/redundant.c
tests_plugin_hostile_redundant_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
tests_plugin_hostile_bad_thickness_la_SOURCES = \
	tests/plugin/hostile/bad_thickness.c
tests_plugin_hostile_bad_thickness_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
tests_plugin_hostile_bad_builder_la_SOURCES = tests/plugin/hostile/bad_builder.c
tests_plugin_hostile_bad_builder_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
# A probe module: parallel leaves, whose straight path turns unstable.
check_LTLIBRARIES += tests/plugin/probe/parallel_leaves.la
tests_plugin_probe_parallel_leaves_la_SOURCES = \
	tests/plugin/probe/parallel_leaves.c
tests_plugin_probe_parallel_leaves_la_LDFLAGS = $(FZ_BROKEN_LDFLAGS)
check_PROGRAMS += tests/plugin/t-hostile
tests_plugin_t_hostile_LDADD = $(TEST_LDADD)
TESTS += tests/plugin/t-hostile

# Sanitizer builds (--enable-sanitizers): leaks count, and a sanitizer
# report exits 86, which no test expects (CLI tests check for 1 on errors,
# so a leak on an error path would otherwise pass). The template plugin
# that t-template.sh compiles gets the sanitizer flags too.
AM_TESTS_ENVIRONMENT += \
	ASAN_OPTIONS="$${ASAN_OPTIONS-detect_leaks=1:exitcode=86}"; \
	export ASAN_OPTIONS; \
	UBSAN_OPTIONS="$${UBSAN_OPTIONS-print_stacktrace=1:exitcode=86}"; \
	export UBSAN_OPTIONS; \
	CC='$(CC) $(FZ_SAN_CFLAGS)'; export CC;

# make check-valgrind: every C test program under valgrind memcheck,
# through the libtool wrappers; any error or definite/possible leak fails
# the test. The shell tests drive the CLI and are left out, but the fuzz
# corpus replay they would run is run under valgrind after the suite.
# Summary in test-suite-valgrind.log.
VALGRIND = valgrind
VALGRIND_FLAGS = -q --error-exitcode=1 --leak-check=full \
	--errors-for-leak-kinds=definite,possible \
	--show-leak-kinds=definite,possible
check-valgrind: $(check_PROGRAMS) $(check_LTLIBRARIES)
	@tests=''; for t in $(TESTS); do \
	  case $$t in *.sh) ;; *) tests="$$tests $$t" ;; esac; \
	done; \
	$(MAKE) $(AM_MAKEFLAGS) check TESTS="$$tests" \
	  TEST_SUITE_LOG=test-suite-valgrind.log \
	  LOG_COMPILER='$(LIBTOOL) --mode=execute $(VALGRIND) $(VALGRIND_FLAGS)'
	@log=tests/fuzz/fuzz-replay.valgrind.log; \
	if $(LIBTOOL) --mode=execute $(VALGRIND) $(VALGRIND_FLAGS) \
	    tests/fuzz/fuzz-replay $(srcdir)/tests/fuzz/corpus >$$log 2>&1; then \
	  echo "PASS: tests/fuzz/fuzz-replay under valgrind ($$log)"; \
	else \
	  grep -v '^ok' $$log; echo "FAIL: tests/fuzz/fuzz-replay under valgrind"; \
	  exit 1; \
	fi
.PHONY: check-valgrind
CLEANFILES += test-suite-valgrind.log tests/fuzz/fuzz-replay.valgrind.log

# ------------------------------------------------------------------ fuzz ---
# The scenario parser under fuzzing (issue 7). make check replays the
# regression corpus tests/fuzz/corpus with the normal compiler; make fuzz
# (not part of make check) builds the libFuzzer target with clang and runs
# it for FUZZ_SECONDS, seeded with share/scenarios and the corpus; the
# inputs it grows stay in tests/fuzz/work, crashes go to
# tests/fuzz/artifacts. Minimise a finding (fuzz-scenario-libfuzzer
# -minimize_crash=1 FILE) and add it to tests/fuzz/corpus.
check_PROGRAMS += tests/fuzz/fuzz-replay
tests_fuzz_fuzz_replay_SOURCES = tests/fuzz/fuzz_scenario.c
tests_fuzz_fuzz_replay_LDADD = libflexzoo.la $(YAML_LIBS)
TESTS += tests/fuzz/t-fuzz-replay.sh
dist_check_SCRIPTS += tests/fuzz/t-fuzz-replay.sh
EXTRA_DIST += tests/fuzz/corpus tests/fuzz/scenario.dict

FUZZ_CC = clang
FUZZ_SECONDS = 120
FUZZ_FLAGS =
FUZZ_SANITIZE = -fsanitize=fuzzer,address,undefined \
	-fno-sanitize-recover=undefined -fno-omit-frame-pointer
FUZZ_TARGET = tests/fuzz/fuzz-scenario-libfuzzer
$(FUZZ_TARGET): $(srcdir)/tests/fuzz/fuzz_scenario.c \
		$(srcdir)/engine/io/scenario.c $(srcdir)/engine/flexzoo/scenario.h \
		$(srcdir)/engine/quantity.c $(srcdir)/engine/numerics/invariants.c \
		$(srcdir)/engine/flexzoo/plugin.h
	@$(MKDIR_P) tests/fuzz
	$(FUZZ_CC) -g -O1 $(FUZZ_SANITIZE) -DFZ_LIBFUZZER -I. -I$(srcdir)/engine \
	  $(YAML_CFLAGS) $(srcdir)/tests/fuzz/fuzz_scenario.c \
	  $(srcdir)/engine/io/scenario.c $(srcdir)/engine/quantity.c \
	  $(srcdir)/engine/numerics/invariants.c $(YAML_LIBS) -lm -o $@
fuzz: $(FUZZ_TARGET)
	rm -rf tests/fuzz/seeds
	$(MKDIR_P) tests/fuzz/seeds tests/fuzz/work tests/fuzz/artifacts
	cp $(srcdir)/share/scenarios/*.yaml $(srcdir)/tests/fuzz/corpus/* \
	  tests/fuzz/seeds/
	./$(FUZZ_TARGET) -max_total_time=$(FUZZ_SECONDS) -timeout=10 \
	  -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
	  -dict=$(srcdir)/tests/fuzz/scenario.dict \
	  -artifact_prefix=tests/fuzz/artifacts/ $(FUZZ_FLAGS) \
	  tests/fuzz/work tests/fuzz/seeds
.PHONY: fuzz fuzz-clean
fuzz-clean:
	-rm -rf $(FUZZ_TARGET) tests/fuzz/seeds tests/fuzz/work \
	  tests/fuzz/artifacts
clean-local: fuzz-clean

# -------------------------------------------------------------- benchmark ---
# Run time against error (tests/bench/README.md): built and run by
# `make bench` only; `make check` neither builds nor runs it.
EXTRA_PROGRAMS = tests/bench/bench tests/bench/bench-accuracy \
	tests/bench/fe/hinge2d
tests_bench_bench_SOURCES = tests/bench/bench.c tests/exact.c tests/exact.h
tests_bench_bench_LDADD = $(TEST_LDADD)
tests_bench_bench_accuracy_SOURCES = tests/bench/accuracy.c tests/exact.c \
	tests/exact.h
tests_bench_bench_accuracy_LDADD = $(TEST_LDADD)
tests_bench_fe_hinge2d_SOURCES = tests/bench/fe/hinge2d.c
tests_bench_fe_hinge2d_LDADD = $(LIBM)
CLEANFILES += tests/bench/bench$(EXEEXT) tests/bench/bench-accuracy$(EXEEXT) \
	tests/bench/fe/hinge2d$(EXEEXT)
EXTRA_DIST += tests/bench/run-bench.sh tests/bench/ccx/run-ccx.sh \
	tests/bench/process-time.sh tests/bench/size-scaling.sh \
	tests/bench/quantity-cost.sh tests/bench/study-rate.sh \
	tests/bench/README.md tests/bench/RESULTS.md tests/bench/fe/run-fe.sh \
	tests/bench/fe/run-fe-zoo.sh tests/bench/fe/fe-lib.sh
bench: tests/bench/bench$(EXEEXT) flexzoo$(EXEEXT) $(plugin_LTLIBRARIES)
	FLEXZOO_PLUGIN_PATH='$(abs_top_builddir)/plugins' \
	BENCH='$(abs_top_builddir)/tests/bench/bench$(EXEEXT)' \
	FLEXZOO='$(abs_top_builddir)/flexzoo$(EXEEXT)' GNUPLOT='$(GNUPLOT)' \
	  $(SHELL) $(srcdir)/tests/bench/run-bench.sh \
	  $(abs_top_builddir)/tests/bench/results
.PHONY: bench
# The beam model against 2-D plane-stress FE of the one-piece hinge
# (issue 19; needs ccx, Debian calculix-ccx), about 40 minutes; the zoo's
# other hinges and the welded crossings alone (bench-fe-zoo), about 8.
FE_ENV = FLEXZOO_PLUGIN_PATH='$(abs_top_builddir)/plugins' \
	FLEXZOO='$(abs_top_builddir)/flexzoo$(EXEEXT)' \
	HINGE2D='$(abs_top_builddir)/tests/bench/fe/hinge2d$(EXEEXT)' SHELL='$(SHELL)'
bench-fe: tests/bench/fe/hinge2d$(EXEEXT) flexzoo$(EXEEXT) $(plugin_LTLIBRARIES)
	$(FE_ENV) $(SHELL) $(srcdir)/tests/bench/fe/run-fe.sh \
	  $(abs_top_builddir)/tests/bench/results
bench-fe-zoo: tests/bench/fe/hinge2d$(EXEEXT) flexzoo$(EXEEXT) $(plugin_LTLIBRARIES)
	$(FE_ENV) $(SHELL) $(srcdir)/tests/bench/fe/run-fe-zoo.sh \
	  $(abs_top_builddir)/tests/bench/results
.PHONY: bench-fe bench-fe-zoo
# Whole-process cost of `flexzoo run` on the paper's five hinges (paper and
# converged settings), about 20 s; also part of `make bench`.
bench-process: tests/bench/bench$(EXEEXT) flexzoo$(EXEEXT) $(plugin_LTLIBRARIES)
	FLEXZOO_PLUGIN_PATH='$(abs_top_builddir)/plugins' \
	BENCH='$(abs_top_builddir)/tests/bench/bench$(EXEEXT)' \
	FLEXZOO='$(abs_top_builddir)/flexzoo$(EXEEXT)' \
	  $(SHELL) $(srcdir)/tests/bench/process-time.sh \
	  $(abs_top_builddir)/tests/bench/results
.PHONY: bench-process
# Memory and time against the number of control points (250 to 10 000),
# about a minute; also part of `make bench`.
bench-size: tests/bench/bench$(EXEEXT) flexzoo$(EXEEXT) $(plugin_LTLIBRARIES)
	FLEXZOO_PLUGIN_PATH='$(abs_top_builddir)/plugins' \
	BENCH='$(abs_top_builddir)/tests/bench/bench$(EXEEXT)' \
	FLEXZOO='$(abs_top_builddir)/flexzoo$(EXEEXT)' \
	  $(SHELL) $(srcdir)/tests/bench/size-scaling.sh \
	  $(abs_top_builddir)/tests/bench/results
.PHONY: bench-size
# What stress and shape add to a torque-only converged.yaml, about a minute.
bench-quantities: tests/bench/bench$(EXEEXT) $(plugin_LTLIBRARIES)
	FLEXZOO_PLUGIN_PATH='$(abs_top_builddir)/plugins' \
	BENCH='$(abs_top_builddir)/tests/bench/bench$(EXEEXT)' \
	  $(SHELL) $(srcdir)/tests/bench/quantity-cost.sh \
	  $(abs_top_builddir)/tests/bench/results
.PHONY: bench-quantities
# Parameter studies: variants per hour with threads, MPI ranks and one
# process per variant; about 2 minutes; also part of `make bench`.
bench-study: flexzoo$(EXEEXT) $(plugin_LTLIBRARIES)
	FLEXZOO_PLUGIN_PATH='$(abs_top_builddir)/plugins' \
	FLEXZOO='$(abs_top_builddir)/flexzoo$(EXEEXT)' \
	  $(SHELL) $(srcdir)/tests/bench/study-rate.sh \
	  $(abs_top_builddir)/tests/bench/results
.PHONY: bench-study
# Accuracy by request: the estimate against the true error, and the cost of
# accuracy: 1e-6 against the best fixed settings; a few minutes.
bench-accuracy: tests/bench/bench-accuracy$(EXEEXT) $(plugin_LTLIBRARIES)
	@mkdir -p $(abs_top_builddir)/tests/bench/results
	FLEXZOO_PLUGIN_PATH='$(abs_top_builddir)/plugins' \
	  tests/bench/bench-accuracy$(EXEEXT) \
	  > $(abs_top_builddir)/tests/bench/results/accuracy.md
	@echo "bench-accuracy: tests/bench/results/accuracy.md"
.PHONY: bench-accuracy
