# SPDX-License-Identifier: ISC
# One non-recursive Makefile for the engine library, the program, the
# data, the manuals and the tests.

AM_CFLAGS = $(PM_CFLAGS) $(WARN_CFLAGS)
AM_CPPFLAGS = $(PM_CPPFLAGS) -I$(srcdir)/src -DPM_DATADIR='"$(pkgdatadir)"' \
	$(CMOCKA_CFLAGS)

# The engine: no I/O, no curses, no globals.  libpuppetmaster, shared
# and static, with its header and pkg-config file, so games and robots
# can embed it; it exports only what puppetmaster.h declares.  The tests
# link the same objects through libpmengine, internals and all.
ACLOCAL_AMFLAGS = -I m4
# Debian's ar is deterministic already and warns at the u of "cru".
ARFLAGS = cr
noinst_LTLIBRARIES = libpmengine.la
libpmengine_la_CPPFLAGS = $(PM_CPPFLAGS) -I$(srcdir)/src/engine
libpmengine_la_CFLAGS = $(AM_CFLAGS) $(ENGINE_CFLAGS)
libpmengine_la_LIBADD = $(LIBM)
libpmengine_la_SOURCES = \
	src/engine/puppetmaster.h \
	src/engine/internal.h \
	src/engine/params.c \
	src/engine/features.c \
	src/engine/haar.c \
	src/engine/behavior.c \
	src/engine/match.c \
	src/engine/synth.c \
	src/engine/transition.c \
	src/engine/crowd.c \
	src/engine/cast.c \
	src/engine/tune.c \
	src/engine/reaction.c \
	src/engine/policy.c

lib_LTLIBRARIES = libpuppetmaster.la
include_HEADERS = src/engine/puppetmaster.h
pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = puppetmaster.pc
libpuppetmaster_la_SOURCES =
libpuppetmaster_la_LIBADD = libpmengine.la
libpuppetmaster_la_LDFLAGS = -no-undefined \
	-version-info $(LIBPUPPETMASTER_VERSION_INFO) \
	-export-symbols libpuppetmaster.sym
EXTRA_libpuppetmaster_la_DEPENDENCIES = libpuppetmaster.sym
# The public symbols: every function puppetmaster.h declares.
libpuppetmaster.sym: src/engine/puppetmaster.h
	$(AM_V_GEN)sed -n 's/^[a-z].*[ *]\(pm_[a-z0-9_]*\)(.*/\1/p' \
	    $(srcdir)/src/engine/puppetmaster.h >$@
CLEANFILES = libpuppetmaster.sym

# What the program and the tests share: take files and the commands.
noinst_LIBRARIES = libpmcore.a
libpmcore_a_SOURCES = \
	src/errmsg.h src/errmsg.c src/clock.h src/clock.c \
	src/take.h src/take.c src/take-train.h src/take-train.c \
	src/safe-output.h src/safe-output.c \
	src/regular-file.h src/regular-file.c \
	src/cmd.h src/cmd.c src/args.h src/args.c src/cmd-synth.c src/cmd-info.c \
	src/cmd-demo.c \
	src/cmd-bench.c src/cmd-trim.c src/cmd-tune.c src/trim.h src/trim.c \
	src/cmd-plot.c src/svg.h src/svg.c \
	src/datadir.c \
	src/store.h src/store.c src/recorder.h src/recorder.c \
	src/app.h src/app.c src/keys.h src/keys.c src/session.h src/session.c \
	src/line-edit.h src/line-edit.c src/panel-takes.h src/panel-takes.c \
	src/panel-help.h src/panel-help.c \
	src/panel-play.h src/panel-play.c \
	src/panel-prompt.h src/panel-prompt.c \
	src/panel-record.h src/panel-record.c \
	src/panel-replay.h src/panel-replay.c \
	src/panel-review.h src/panel-review.c \
	src/gap.h src/gap.c \
	src/quadrature.h src/quadrature.c \
	src/one-euro.h src/one-euro.c

# The live side: the input backends, the real-time loop, the terminal
# interface (curses only draws and reads keys) and the headless mode.
noinst_LIBRARIES += libpmui.a
libpmui_a_SOURCES = \
	src/ui.h src/ui-layout.c \
	src/input.h src/input.c src/input-options.c src/input-script.c \
	src/input-lines.c \
	src/output.h src/output.c src/output-lines.c \
	src/loop.h src/loop.c src/headless.h src/headless.c \
	src/cmd-ui.c src/commands.c
# Without it (--disable-interface) the headless mode and the commands.
if HAVE_INTERFACE
libpmui_a_SOURCES += src/ui.c src/ui-draw.c src/ui-restore.c \
	src/input-curses.c
endif
if HAVE_LIBLO
libpmui_a_SOURCES += src/input-tuio.h src/input-tuio.c \
	src/output-udp.h src/output-udp.c src/output-tuio.c src/output-osc.c
endif
if HAVE_LIBGPIOD
libpmui_a_SOURCES += src/input-gpio.c
endif
libpmui_a_CFLAGS = $(AM_CFLAGS) $(NCURSES_CFLAGS) $(LIBLO_CFLAGS) \
	$(GPIOD_CFLAGS)

bin_PROGRAMS = puppetmaster
puppetmaster_SOURCES = src/main.c
puppetmaster_CFLAGS = $(AM_CFLAGS) $(NCURSES_CFLAGS)
puppetmaster_LDADD = libpmui.a libpmcore.a libpuppetmaster.la $(LIBM) \
	$(NCURSES_LIBS) $(LIBLO_LIBS) $(GPIOD_LIBS)
# libpuppetmaster linked in (-static: libtool's libraries only), so the
# build tree holds the real program, not a libtool wrapper script, and
# the tests time and signal the program itself.  That it needs nothing
# but the public API is checked by linking the same objects against the
# shared library, whose only symbols are the public ones.  configure
# --enable-shared-program links it to that shared library instead.
if !SHARED_PROGRAM
puppetmaster_LDFLAGS = -static
endif
check_PROGRAMS = tests/puppetmaster-shared
tests_puppetmaster_shared_SOURCES =
tests_puppetmaster_shared_LDADD = src/puppetmaster-main.$(OBJEXT) \
	$(puppetmaster_LDADD)

dist_pkgdata_DATA = data/stalker.take data/walk.take data/lover.take \
	data/bully.take data/friend.take data/afraid.take
# Documentation: the README, what changed and the licence.
dist_doc_DATA = README.md NEWS COPYING docs/design.md docs/fidelity.md \
	docs/releasing.md

# The manuals: configure writes the version, date and data directory in.
man_MANS = man/puppetmaster.1 man/puppetmaster-take.5 man/puppetmaster.3

# A page per function (man pm_synth_step), made from puppetmaster.h's
# own comments by tools/man-functions.sh, installed beside puppetmaster(3);
# a function declared with others is a link to their page.
MAN_FUNCTIONS = sh $(srcdir)/tools/man-functions.sh
PM_HEADER = $(srcdir)/src/engine/puppetmaster.h
man/functions.stamp: $(srcdir)/src/engine/puppetmaster.h \
    $(srcdir)/tools/man-functions.sh
	$(AM_V_GEN)rm -rf man/functions && \
	$(MAN_FUNCTIONS) $(PM_HEADER) man/functions $(VERSION) $(PM_DATE) && \
	touch $@
all-local: man/functions.stamp
install-data-local: man/functions.stamp
	$(MKDIR_P) '$(DESTDIR)$(man3dir)'
	for f in man/functions/*.3; do \
	    if test -h "$$f"; then \
		ln -sf "`readlink "$$f"`" '$(DESTDIR)$(man3dir)'/`basename "$$f"`; \
	    else $(INSTALL_DATA) "$$f" '$(DESTDIR)$(man3dir)'; fi; \
	done
uninstall-local:
	for f in `$(MAN_FUNCTIONS) --list $(PM_HEADER)`; do \
	    rm -f '$(DESTDIR)$(man3dir)'/"$$f"; \
	done

# Tests: cmocka programs and shell scripts, judged by exit code (0 pass,
# 77 skip), each under a timeout.
TEST_EXTENSIONS = .sh
LOG_COMPILER = $(srcdir)/tests/run-test.sh
SH_LOG_COMPILER = $(srcdir)/tests/run-test.sh
AM_TESTS_ENVIRONMENT = \
	PUPPETMASTER='$(abs_top_builddir)/puppetmaster'; \
	TOP_SRCDIR='$(abs_top_srcdir)'; \
	TOP_BUILDDIR='$(abs_top_builddir)'; \
	PUPPETMASTER_DATADIR='$(abs_top_srcdir)/data'; \
	MAKE='$(MAKE)'; CC='$(CC)'; CFLAGS='$(CFLAGS)'; \
	CXX='$(CXX)'; CXXFLAGS='$(CXXFLAGS)'; \
	LIBPUPPETMASTER_SONAME='$(LIBPUPPETMASTER_SONAME)'; \
	PM_SHARED_PROGRAM='$(PM_SHARED_PROGRAM)'; \
	export PUPPETMASTER TOP_SRCDIR TOP_BUILDDIR PUPPETMASTER_DATADIR \
	MAKE CC CFLAGS CXX CXXFLAGS LIBPUPPETMASTER_SONAME PM_SHARED_PROGRAM;

# The longest first (ui.sh and the live ones mostly wait on the
# terminal), so that make -j starts them at once instead of ending on
# them alone.
SHELL_TESTS = \
	tests/ui.sh \
	tests/live.sh \
	tests/output.sh \
	tests/output-ui.sh \
	tests/fidelity-sets.sh \
	tests/fidelity.sh \
	tests/fidelity-panel.sh \
	tests/fidelity-rate.sh \
	tests/fidelity-units.sh \
	tests/tune.sh \
	tests/cli.sh \
	tests/widths.sh \
	tests/nothing-lost.sh \
	tests/nothing-lost-ui.sh \
	tests/read-errors.sh \
	tests/read-errors-ui.sh \
	tests/ui-first-session.sh \
	tests/bad-takes.sh \
	tests/output-paths.sh \
	tests/determinism.sh \
	tests/plot.sh \
	tests/no-cycles.sh \
	tests/library.sh \
	tests/embed.sh \
	tests/manuals.sh \
	tests/release.sh \
	tests/params-one-place.sh \
	tests/readme.sh \
	tests/licence.sh
TESTS =
if HAVE_LIBLO
TESTS += tests/tuio-live.sh
endif
TESTS += $(SHELL_TESTS)
check_PROGRAMS += tests/make-takes

# The tests' helpers, built once: the scripted puppeteer, and what the
# cmocka tests share.
check_LIBRARIES = tests/libpuppeteer.a
tests_libpuppeteer_a_SOURCES = tests/puppeteer.c tests/puppeteer.h
TEST_HELPERS = tests/libpuppeteer.a

if HAVE_CMOCKA
check_LIBRARIES += tests/libtestutil.a
tests_libtestutil_a_SOURCES = tests/testutil.c tests/testutil.h
TEST_HELPERS += tests/libtestutil.a
UNIT_TESTS = \
	tests/test-search \
	tests/test-take \
	tests/test-tune \
	tests/test-features \
	tests/test-params \
	tests/test-haar \
	tests/test-match \
	tests/test-behaviour \
	tests/test-units \
	tests/test-reaction \
	tests/test-policy \
	tests/test-noalloc \
	tests/test-app \
	tests/test-panels \
	tests/test-store \
	tests/test-line-edit \
	tests/test-recorder \
	tests/test-transitions \
	tests/test-frame \
	tests/test-crowd \
	tests/test-cast \
	tests/test-start \
	tests/test-session \
	tests/test-trim \
	tests/test-manual
if HAVE_LIBLO
UNIT_TESTS += tests/test-tuio
TESTS += tests/tuio-oscsend.sh
tests_test_tuio_CPPFLAGS = $(AM_CPPFLAGS) $(LIBLO_CFLAGS)
endif
UNIT_TESTS += tests/test-quadrature tests/test-one-euro tests/test-loop \
	tests/test-input-options tests/test-output
tests_test_output_CPPFLAGS = $(AM_CPPFLAGS) $(LIBLO_CFLAGS)
if HAVE_LIBGPIOD
# Every libgpiod call is wrapped by a fake chip; no -lgpiod, so a call
# without a wrapper fails to link instead of reaching real hardware.
UNIT_TESTS += tests/test-gpio
tests_test_gpio_CPPFLAGS = $(AM_CPPFLAGS) $(GPIOD_CFLAGS)
tests_test_gpio_LDADD = $(TEST_HELPERS) libpmui.a $(TEST_LIBS) $(NCURSES_LIBS) \
	$(LIBLO_LIBS)
tests_test_gpio_LDFLAGS = -Wl,--wrap=clock_gettime \
	-Wl,--wrap=gpiod_chip_open -Wl,--wrap=gpiod_chip_close
if HAVE_LIBGPIOD_V2
tests_test_gpio_LDFLAGS += \
	-Wl,--wrap=gpiod_chip_get_info \
	-Wl,--wrap=gpiod_chip_info_get_num_lines \
	-Wl,--wrap=gpiod_chip_info_get_label \
	-Wl,--wrap=gpiod_chip_info_free \
	-Wl,--wrap=gpiod_chip_get_line_offset_from_name \
	-Wl,--wrap=gpiod_chip_get_line_info \
	-Wl,--wrap=gpiod_line_info_is_used \
	-Wl,--wrap=gpiod_line_info_get_consumer \
	-Wl,--wrap=gpiod_line_info_free \
	-Wl,--wrap=gpiod_line_settings_new \
	-Wl,--wrap=gpiod_line_settings_free \
	-Wl,--wrap=gpiod_line_settings_set_direction \
	-Wl,--wrap=gpiod_line_settings_set_edge_detection \
	-Wl,--wrap=gpiod_line_settings_set_active_low \
	-Wl,--wrap=gpiod_line_settings_set_bias \
	-Wl,--wrap=gpiod_line_settings_set_debounce_period_us \
	-Wl,--wrap=gpiod_line_config_new \
	-Wl,--wrap=gpiod_line_config_free \
	-Wl,--wrap=gpiod_line_config_add_line_settings \
	-Wl,--wrap=gpiod_request_config_new \
	-Wl,--wrap=gpiod_request_config_free \
	-Wl,--wrap=gpiod_request_config_set_consumer \
	-Wl,--wrap=gpiod_chip_request_lines \
	-Wl,--wrap=gpiod_line_request_release \
	-Wl,--wrap=gpiod_line_request_get_fd \
	-Wl,--wrap=gpiod_line_request_get_value \
	-Wl,--wrap=gpiod_line_request_read_edge_events \
	-Wl,--wrap=gpiod_edge_event_buffer_new \
	-Wl,--wrap=gpiod_edge_event_buffer_free \
	-Wl,--wrap=gpiod_edge_event_buffer_get_event \
	-Wl,--wrap=gpiod_edge_event_get_event_type \
	-Wl,--wrap=gpiod_edge_event_get_timestamp_ns \
	-Wl,--wrap=gpiod_edge_event_get_line_offset
else
tests_test_gpio_LDFLAGS += \
	-Wl,--wrap=gpiod_chip_label \
	-Wl,--wrap=gpiod_chip_get_line \
	-Wl,--wrap=gpiod_chip_find_line \
	-Wl,--wrap=gpiod_line_offset \
	-Wl,--wrap=gpiod_line_request \
	-Wl,--wrap=gpiod_line_get_value \
	-Wl,--wrap=gpiod_line_event_get_fd \
	-Wl,--wrap=gpiod_line_event_read
endif
endif
check_PROGRAMS += $(UNIT_TESTS)
TESTS += $(UNIT_TESTS)
TEST_LIBS = libpmcore.a libpmengine.la $(CMOCKA_LIBS)
# Every unit test is tests/NAME.c, linked with the helpers and every
# library (a static library gives only what a test uses); only those
# that wrap a call or need another library's flags say more above.
LDADD = $(TEST_HELPERS) libpmui.a $(TEST_LIBS) $(NCURSES_LIBS) \
	$(LIBLO_LIBS) $(GPIOD_LIBS)

# The password entry is faked, so no test looks for the real home.
tests_test_store_LDFLAGS = -Wl,--wrap=getpwuid
tests_test_noalloc_LDFLAGS = -Wl,--wrap=malloc -Wl,--wrap=calloc \
	-Wl,--wrap=realloc -Wl,--wrap=free
else
# Without cmocka the unit tests cannot run: say so as a failure, not a skip.
TESTS += tests/need-cmocka.sh
endif

# A reacTIVision-like TUIO sender playing scenarios for the tests.
if HAVE_LIBLO
check_PROGRAMS += tests/tuio-send
tests_tuio_send_SOURCES = tests/tuio-send.c
tests_tuio_send_CPPFLAGS = $(AM_CPPFLAGS) $(LIBLO_CFLAGS)
tests_tuio_send_LDADD = $(LIBLO_LIBS)
endif

# A full disk for one file, preloaded by nothing-lost.sh.
check_LTLIBRARIES = tests/enospc-shim.la
tests_enospc_shim_la_SOURCES = tests/enospc-shim.c tests/shim.h
tests_enospc_shim_la_LDFLAGS = -module -avoid-version -shared \
	-rpath $(abs_builddir)/tests

# An input that fails to read, preloaded by read-errors*.sh.
check_LTLIBRARIES += tests/eio-shim.la
tests_eio_shim_la_SOURCES = tests/eio-shim.c tests/shim.h
tests_eio_shim_la_LDFLAGS = -module -avoid-version -shared \
	-rpath $(abs_builddir)/tests

# The scripted puppeteer that writes demonstration takes (tests and data/).
tests_make_takes_LDADD = tests/libpuppeteer.a libpmcore.a libpmengine.la

# How long the takes list takes to open with 500 takes (make takes-bench).
check_PROGRAMS += tests/takes-bench
tests_takes_bench_LDADD = tests/libpuppeteer.a libpmcore.a libpmengine.la

# puppetmaster(3)'s list of parameters, printed from the engine's table
# (make manual-params writes it into the page; tests/manuals.sh checks),
# and puppetmaster-take(5)'s list of the tuned ones.
check_PROGRAMS += tools/params-manual
tools_params_manual_SOURCES = tools/params-manual.c
tools_params_manual_CPPFLAGS = $(AM_CPPFLAGS) -I$(srcdir)/src/engine
tools_params_manual_LDADD = libpmengine.la
manual-params: tools/params-manual
	$(AM_V_GEN)set -e; \
	for list in PARAMETERS:puppetmaster.3.in TUNED:puppetmaster-take.5.in; \
	do \
		mark=$${list%%:*} page=$(srcdir)/man/$${list#*:}; \
		tools/params-manual $$mark >$$page.list; \
		awk -v list=$$page.list -v mark=$$mark \
		    'index($$0, ".\\\" END " mark) == 1 { \
		    while ((getline l <list) > 0) print l; skip = 0 } \
		    !skip { print } \
		    index($$0, ".\\\" BEGIN " mark) == 1 { skip = 1 }' \
		    $$page >$$page.tmp; \
		mv $$page.tmp $$page; rm -f $$page.list; \
	done
.PHONY: manual-params

# The fidelity benchmark: the engine against the scripted puppeteers.
check_PROGRAMS += tests/fidelity
tests_fidelity_LDADD = tests/libpuppeteer.a libpmengine.la

# The take reader's fuzz target (tests/fuzz-take.c).  make check runs it
# as a plain program over seeds and fixed mutations; make fuzz builds it
# for libFuzzer with clang and the sanitizers:
#	make fuzz && tests/fuzz-take-libfuzzer -max_total_time=60 data/
check_PROGRAMS += tests/fuzz-take
TESTS += tests/fuzz-take
tests_fuzz_take_SOURCES = tests/fuzz-take.c
tests_fuzz_take_LDADD = libpmcore.a libpmengine.la
FUZZ_CC = clang
FUZZ_FILES = tests/fuzz-take.c src/take.c src/errmsg.c \
	src/regular-file.c src/safe-output.c src/engine/params.c \
	src/engine/features.c src/engine/haar.c src/engine/behavior.c \
	src/engine/match.c src/engine/synth.c src/engine/transition.c \
	src/engine/crowd.c src/engine/cast.c src/engine/tune.c \
	src/engine/reaction.c
fuzz:
	cd $(srcdir) && $(FUZZ_CC) -std=c11 -g -O1 \
	    -fsanitize=fuzzer,address,undefined -DFUZZ_LIBFUZZER \
	    -DHAVE_CONFIG_H $(PM_CPPFLAGS) -I$(abs_top_builddir) -Isrc \
	    -Isrc/engine $(FUZZ_FILES) $(LIBM) \
	    -o $(abs_top_builddir)/tests/fuzz-take-libfuzzer
.PHONY: fuzz

EXTRA_DIST = $(SHELL_TESTS) tests/run-test.sh tests/need-cmocka.sh \
	tests/lib.sh tests/ui-lib.sh tests/tuio-oscsend.sh tests/tuio-live.sh \
	tools/setup.sh tools/bandwidth.sh tools/gpiod2-check.sh \
	tools/bump-version.sh tools/buildd-check.sh tools/abi-check.sh \
	tools/shared-program-check.sh tools/man-functions.sh \
	tools/reproducible.sh tools/no-interface-check.sh \
	tools/fidelity-panel.sh tools/gpio-sim-check.sh tools/gpio-sim \
	.ci/run \
	data/README.md docs/notes \
	man/puppetmaster.1.in man/puppetmaster-take.5.in man/puppetmaster.3.in \
	examples/embed.c

# The engine's benchmark (figures for the notes; never a timed test).
bench: puppetmaster
	./puppetmaster bench
.PHONY: bench

# The takes list with 500 takes of a minute: open, background, delete.
takes-bench: tests/takes-bench
	tests/takes-bench
.PHONY: takes-bench

# The full fidelity benchmark (make check runs the quick one with floors).
fidelity: tests/fidelity
	tests/fidelity
.PHONY: fidelity

CLEANFILES += tests/*.tmp tests/fuzz-take-libfuzzer
clean-local:
	rm -rf tests/out man/functions man/functions.stamp
