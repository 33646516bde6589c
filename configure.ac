dnl SPDX-License-Identifier: ISC
# Puppet Master: behaviour by demonstration, in a terminal.
AC_PREREQ([2.69])
# No bug address or home page here: the project has no host to name, so
# both are configure settings (--with-bug-report, --with-homepage).
AC_INIT([puppetmaster], [0.7.90], [], [puppetmaster], [])
AC_CONFIG_SRCDIR([src/engine/puppetmaster.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_HEADERS([config.h])
AC_CONFIG_MACRO_DIR([m4])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Werror])
AM_SILENT_RULES([yes])

AC_PROG_CC
# C++ only to show that a C++ program can embed the engine (make check).
AC_PROG_CXX
AM_PROG_AR
LT_INIT
PKG_PROG_PKG_CONFIG

# libpuppetmaster's interface version, current:revision:age (libtool's
# rules), moved in the commit that changes the interface: 8:0:0 after
# 0.7.0's 7:0:7, as pm_haar_* were removed (and struct pm_params grew).
# The SONAME's number is current - age; the tests and tools/abi-check.sh
# read both from here.
LIBPUPPETMASTER_VERSION_INFO=8:0:0
AC_SUBST([LIBPUPPETMASTER_VERSION_INFO])
pm_lt_current=`echo "$LIBPUPPETMASTER_VERSION_INFO" | cut -d: -f1`
pm_lt_age=`echo "$LIBPUPPETMASTER_VERSION_INFO" | cut -d: -f3`
AC_SUBST([LIBPUPPETMASTER_SONAME],
	[libpuppetmaster.so.`expr $pm_lt_current - $pm_lt_age`])

# Where users report bugs and the home page: a distribution or a host
# names them; the manuals, puppetmaster.pc and --version carry them.
AC_ARG_WITH([bug-report],
	[AS_HELP_STRING([--with-bug-report=ADDRESS],
		[where users report bugs (default: the distributor of the copy)])],
	[PM_BUG_REPORT=$withval], [PM_BUG_REPORT=])
AS_IF([test "x$PM_BUG_REPORT" = xyes || test "x$PM_BUG_REPORT" = xno],
	[AC_MSG_ERROR([--with-bug-report wants an address])])
AC_ARG_WITH([homepage],
	[AS_HELP_STRING([--with-homepage=URL],
		[the project's home page (default: none named)])],
	[PM_HOMEPAGE=$withval], [PM_HOMEPAGE=])
AS_IF([test "x$PM_HOMEPAGE" = xyes || test "x$PM_HOMEPAGE" = xno],
	[AC_MSG_ERROR([--with-homepage wants a URL])])
AC_SUBST([PM_BUG_REPORT])
AC_SUBST([PM_HOMEPAGE])
# The manuals' lines for them: a roff comment when none is named.
AS_IF([test -n "$PM_BUG_REPORT"],
	[PM_MAN_BUGS="Bugs and patches: $PM_BUG_REPORT."],
	[PM_MAN_BUGS="Bugs and patches: to whoever distributed this copy."])
AS_IF([test -n "$PM_HOMEPAGE"], [PM_MAN_HOMEPAGE="Home page: $PM_HOMEPAGE"],
	[PM_MAN_HOMEPAGE='.\" No home page named (configure --with-homepage).'])
AC_SUBST([PM_MAN_BUGS])
AC_SUBST([PM_MAN_HOMEPAGE])
AC_DEFINE_UNQUOTED([PM_BUG_REPORT], ["$PM_BUG_REPORT"],
	[where users report bugs (empty: not named)])
AC_DEFINE_UNQUOTED([PM_HOMEPAGE], ["$PM_HOMEPAGE"],
	[the home page (empty: not named)])

# C11 with POSIX.1-2008, the same on gcc and clang, for every file: the
# project's own flags, in AM_CFLAGS and AM_CPPFLAGS (Makefile.am), so the
# user's CFLAGS stay the user's.
PM_CFLAGS="-std=c11"
PM_CPPFLAGS="-D_POSIX_C_SOURCE=200809L"

# No build path in the binaries: the debug information names files
# relative to the tree (it is stripped, but the build id is computed
# over it), so two builds of one commit in different folders agree.
AC_MSG_CHECKING([whether $CC takes -ffile-prefix-map])
save_CFLAGS=$CFLAGS
CFLAGS="$CFLAGS -Werror -ffile-prefix-map=/a=."
AC_COMPILE_IFELSE([AC_LANG_PROGRAM([], [])],
	[PM_CFLAGS="$PM_CFLAGS -ffile-prefix-map=\$(abs_top_srcdir)=."
	 PM_CFLAGS="$PM_CFLAGS -ffile-prefix-map=\$(abs_top_builddir)=."
	 AC_MSG_RESULT([yes])], [AC_MSG_RESULT([no])])
CFLAGS=$save_CFLAGS
AC_SUBST([PM_CFLAGS])
AC_SUBST([PM_CPPFLAGS])

# libm by name: with optimisation a test call of sqrt() is folded away and
# a search would wrongly find it needs no library.  The engine links it
# (and puppetmaster.pc names it); nothing else needs more.
LIBM=
AC_CHECK_LIB([m], [cos], [LIBM=-lm])
AC_SUBST([LIBM])

# The engine's search loops are written to vectorise.  gcc's -O2 does so
# only when no scalar remainder is left; ask for its usual cost model.
# (clang vectorises them at -O2 as it is.)
ENGINE_CFLAGS=
AC_MSG_CHECKING([whether $CC takes -fvect-cost-model=dynamic])
save_CFLAGS=$CFLAGS
CFLAGS="$CFLAGS -Werror -ftree-vectorize -fvect-cost-model=dynamic"
AC_COMPILE_IFELSE([AC_LANG_PROGRAM([], [])],
	[ENGINE_CFLAGS="-ftree-vectorize -fvect-cost-model=dynamic"
	 AC_MSG_RESULT([yes])], [AC_MSG_RESULT([no])])
CFLAGS=$save_CFLAGS
AC_SUBST([ENGINE_CFLAGS])

# The warnings every file is clean of; --enable-werror makes them fatal
# (CI builds that way).
WARN_CFLAGS="-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes"
AC_ARG_ENABLE([werror],
	[AS_HELP_STRING([--enable-werror], [treat warnings as errors])],
	[], [enable_werror=no])
AS_IF([test "x$enable_werror" = xyes], [WARN_CFLAGS="$WARN_CFLAGS -Werror"])
AC_SUBST([WARN_CFLAGS])

# The program has libpuppetmaster linked in by default (one file to run
# and time, in the build tree too); --enable-shared-program links it to
# libpuppetmaster.so instead, so a distribution ships the engine once.
AC_ARG_ENABLE([shared-program],
	[AS_HELP_STRING([--enable-shared-program],
		[link the program to the shared libpuppetmaster (default: no)])],
	[], [enable_shared_program=no])
AS_IF([test "x$enable_shared_program" = xyes && test "x$enable_shared" = xno],
	[AC_MSG_ERROR([--enable-shared-program wants the shared library: not with --disable-shared])])
AM_CONDITIONAL([SHARED_PROGRAM], [test "x$enable_shared_program" = xyes])
AC_SUBST([PM_SHARED_PROGRAM], [$enable_shared_program])

# The terminal interface needs ncursesw; the engine, the commands and the
# headless mode do not: --disable-interface builds them alone.
AC_ARG_ENABLE([interface],
	[AS_HELP_STRING([--enable-interface=check|yes|no],
		[the terminal interface, with ncursesw (default: check)])],
	[], [enable_interface=check])
have_interface=no
AS_IF([test "x$enable_interface" != xno], [
	PKG_CHECK_MODULES([NCURSES], [ncursesw], [have_interface=yes], [
		AS_IF([test "x$enable_interface" = xyes],
			[AC_MSG_ERROR([--enable-interface=yes but ncursesw was not found (Debian: apt-get install libncurses-dev)])])
	])
])
AS_IF([test "x$have_interface" = xyes],
	[AC_DEFINE([HAVE_INTERFACE], [1], [the terminal interface is built])])
AM_CONDITIONAL([HAVE_INTERFACE], [test "x$have_interface" = xyes])

# libgpiod: optional, for GPIO pucks and buttons.
AC_ARG_WITH([libgpiod],
	[AS_HELP_STRING([--with-libgpiod=check|yes|no],
		[GPIO input through libgpiod (default: check)])],
	[], [with_libgpiod=check])
have_libgpiod=no
AS_IF([test "x$with_libgpiod" != xno], [
	PKG_CHECK_MODULES([GPIOD], [libgpiod], [have_libgpiod=yes], [
		AS_IF([test "x$with_libgpiod" = xyes],
			[AC_MSG_ERROR([--with-libgpiod=yes but libgpiod was not found (Debian: apt-get install libgpiod-dev)])])
	])
])
# libgpiod 2.x (Debian 13, bookworm-backports) is another API: tell them
# apart by the header that will be compiled, so GPIOD_CFLAGS=... works.
have_libgpiod_v2=no
AS_IF([test "x$have_libgpiod" = xyes], [
	AC_DEFINE([HAVE_LIBGPIOD], [1], [libgpiod is available])
	AC_DEFINE([HAVE_INPUT_GPIO], [1], [the gpio input backend is built])
	AC_MSG_CHECKING([whether libgpiod has the 2.x API])
	save_CPPFLAGS=$CPPFLAGS
	CPPFLAGS="$CPPFLAGS $GPIOD_CFLAGS"
	AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[#include <gpiod.h>]],
		[[enum gpiod_line_value v = GPIOD_LINE_VALUE_ACTIVE; return (int)v;]])],
		[have_libgpiod_v2=yes])
	CPPFLAGS=$save_CPPFLAGS
	AC_MSG_RESULT([$have_libgpiod_v2])
])
AS_IF([test "x$have_libgpiod_v2" = xyes],
	[AC_DEFINE([HAVE_LIBGPIOD_V2], [1], [libgpiod has the 2.x API])])
AM_CONDITIONAL([HAVE_LIBGPIOD], [test "x$have_libgpiod" = xyes])
AM_CONDITIONAL([HAVE_LIBGPIOD_V2], [test "x$have_libgpiod_v2" = xyes])

# liblo: optional, for TUIO trackers (reacTIVision).
AC_ARG_WITH([liblo],
	[AS_HELP_STRING([--with-liblo=check|yes|no],
		[TUIO input through liblo (default: check)])],
	[], [with_liblo=check])
have_liblo=no
AS_IF([test "x$with_liblo" != xno], [
	PKG_CHECK_MODULES([LIBLO], [liblo], [have_liblo=yes], [
		AS_IF([test "x$with_liblo" = xyes],
			[AC_MSG_ERROR([--with-liblo=yes but liblo was not found (Debian: apt-get install liblo-dev)])])
	])
])
AS_IF([test "x$have_liblo" = xyes],
	[AC_DEFINE([HAVE_LIBLO], [1], [liblo is available])
	 AC_DEFINE([HAVE_INPUT_TUIO], [1], [the tuio input backend is built])])
AM_CONDITIONAL([HAVE_LIBLO], [test "x$have_liblo" = xyes])

# cmocka runs the unit tests under make check.
PKG_CHECK_MODULES([CMOCKA], [cmocka], [have_cmocka=yes], [have_cmocka=no])
AM_CONDITIONAL([HAVE_CMOCKA], [test "x$have_cmocka" = xyes])

# The manuals carry the version and the date of this release (not the
# day of the build, so two builds give the same pages), and the data
# directory as installed.
AC_SUBST([PM_DATE], [2026-12-24])
pm_save_prefix=$prefix pm_save_exec_prefix=$exec_prefix
test "x$prefix" = xNONE && prefix=$ac_default_prefix
test "x$exec_prefix" = xNONE && exec_prefix=$prefix
eval pm_datadir="$datadir"
eval pm_datadir="$pm_datadir"
PM_PKGDATADIR=$pm_datadir/$PACKAGE
prefix=$pm_save_prefix exec_prefix=$pm_save_exec_prefix
AC_SUBST([PM_PKGDATADIR])
AC_CONFIG_FILES([Makefile puppetmaster.pc man/puppetmaster.1
	man/puppetmaster-take.5 man/puppetmaster.3])
AC_OUTPUT

AC_MSG_RESULT([
  puppetmaster $VERSION
    compiler:  $CC $CFLAGS
    warnings:  $WARN_CFLAGS
    data:      $PM_PKGDATADIR
    program:   linked to the shared library: $enable_shared_program
    interface: $have_interface (ncursesw)
    libgpiod:  $have_libgpiod (2.x API: $have_libgpiod_v2; gpio input)
    liblo:     $have_liblo (tuio input)
    cmocka:    $have_cmocka (make check)
])
