#!/bin/sh
# SPDX-License-Identifier: ISC
# Embedding the engine as its manual says: the example of puppetmaster(3)
# is examples/embed.c, and the page's text builds and runs as C and as
# C++ against a copy installed with make install DESTDIR=..., found by
# pkg-config; that copy's manual has a page per function.
. "${TOP_SRCDIR:?}/tests/lib.sh"

EXAMPLE=$TOP_SRCDIR/examples/embed.c
PAGE=$TOP_SRCDIR/man/puppetmaster.3.in

begin man-page-example-is-examples-embed.c
# The lines between .EX and .EE, with the roff escapes undone.
sed -n '/^\.EX$/,/^\.EE$/p' "$PAGE" | sed '1d;$d' |
    sed 's/\\-/-/g; s/^\\&//; s/\\e/\\/g' >"$TMP/from-page.c"
if [ ! -s "$TMP/from-page.c" ]; then
	fail "no .EX block in $PAGE"
elif ! diff -u "$EXAMPLE" "$TMP/from-page.c" >"$TMP/diff"; then
	fail "the page's example differs from examples/embed.c:" \
	    "$(head -n 20 "$TMP/diff")"
else
	ok
fi

begin destdir-install
ROOT=$TMP/root
run ${MAKE:-make} -C "$TOP_BUILDDIR" install DESTDIR="$ROOT"
pc=$(find "$ROOT" -name puppetmaster.pc)
header=$(find "$ROOT" -name puppetmaster.h)
if [ $rc -ne 0 ]; then
	fail "make install: rc $rc: $(tail -n 5 "$TMP/err")"
elif [ -z "$pc" ] || [ -z "$header" ]; then
	fail "no puppetmaster.pc or puppetmaster.h under DESTDIR"
else
	ok
fi
# pkg-config sees only that copy; the sysroot puts DESTDIR before the
# paths the .pc file names.
PKG_CONFIG_LIBDIR=$(dirname "$pc")
PKG_CONFIG_SYSROOT_DIR=$ROOT
export PKG_CONFIG_LIBDIR PKG_CONFIG_SYSROOT_DIR
unset PKG_CONFIG_PATH
libdir=$(dirname "$(dirname "$pc")")

begin installed-library-exports-only-the-public-functions
sed -n 's/^[a-z].*[ *]\(pm_[a-z0-9_]*\)(.*/\1/p' "$header" | sort -u \
    >"$TMP/public"
nm -D --defined-only "$libdir/libpuppetmaster.so" | awk '{ print $3 }' |
    grep -v '^_' | sort -u >"$TMP/exported"
if [ ! -f "$libdir/libpuppetmaster.so" ]; then
	fail "no libpuppetmaster.so in $libdir"
elif ! diff "$TMP/public" "$TMP/exported" >/dev/null; then
	fail "nm -D differs from the installed header"
elif [ ! -f "$libdir/libpuppetmaster.a" ]; then
	fail "no static libpuppetmaster.a"
else
	ok
fi

# build_and_run LANG COMPILER FLAGS: the page's example as LANG, against
# DESTDIR (in C++ too it names struct pm_param_info beside the function).
build_and_run() {
	lang=$1 compiler=$2 flags=$3
	src=$TMP/embed.$lang
	cp "$TMP/from-page.c" "$src"
	# shellcheck disable=SC2086
	if ! $compiler $flags -Wall -Wextra -Werror -o "$TMP/embed-$lang" \
	    "$src" $(pkg-config --cflags --libs puppetmaster) -lm \
	    >"$TMP/cc-err" 2>&1; then
		fail "$compiler: $(head -n 5 "$TMP/cc-err")"
		return
	fi
	LD_LIBRARY_PATH=$libdir run "$TMP/embed-$lang"
	used=$(LD_LIBRARY_PATH=$libdir ldd "$TMP/embed-$lang" |
	    sed -n 's/.*libpuppetmaster[^ ]* => \([^ ]*\).*/\1/p')
	if [ $rc -ne 0 ]; then
		fail "embed ($lang): rc $rc: $(tail -n 3 "$TMP/out" "$TMP/err")"
	elif ! grep -q "^libpuppetmaster $VERSION: 2400 training rows" \
	    "$TMP/out"; then
		fail "embed ($lang) printed: $(tail -n 1 "$TMP/out")"
	elif [ "$used" != "$libdir/${LIBPUPPETMASTER_SONAME:?}" ]; then
		fail "embed ($lang) ran with '$used', not the DESTDIR copy"
	else
		ok
	fi
}

# man pm_synth_step finds its page in the installed manual, as does
# every function the header declares.
begin man-page-per-function-installed
mandir=$(dirname "$(dirname "$(find "$ROOT" -name puppetmaster.3 | head -n 1)")")
missing=
for f in $(sed -n 's/^[a-z].*[ *]\(pm_[a-z0-9_]*\)(.*/\1/p' "$header"); do
	[ -e "$mandir/man3/$f.3" ] || missing="$missing $f"
done
MANWIDTH=80 man -M "$mandir" pm_synth_step >"$TMP/page" 2>"$TMP/man-err"
if [ -n "$missing" ]; then fail "no page for:$missing"
elif ! grep -Eq '^ *pm_synth_step +.+ +One +time +step' "$TMP/page"; then
	fail "man pm_synth_step: $(head -n 5 "$TMP/page" "$TMP/man-err")"
elif ! grep -Eq 'NaN +or +infinite' "$TMP/page"; then
	fail "pm_synth_step's page says nothing of a pose not finite"
elif ! MANWIDTH=80 man -M "$mandir" pm_synth_commit 2>/dev/null |
    grep -Eq 'pm_synth_propose, +pm_synth_commit'; then
	fail "pm_synth_commit does not lead to its group's page"
else ok; fi

VERSION=$(pkg-config --modversion puppetmaster)
begin example-as-c
build_and_run c "${CC:-cc}" "${CFLAGS:-}"
begin example-as-c++
build_and_run cc "${CXX:-c++}" "${CXXFLAGS:-}"

finish
