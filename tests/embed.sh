#!/bin/sh
# SPDX-License-Identifier: ISC
# Embedding the engine as its manual says: the example of puppetmaster(3)
# is examples/embed.c, and it builds and runs as C and as C++ against a
# copy installed with make install DESTDIR=..., found by pkg-config.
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

# build_and_run LANG COMPILER FLAGS: the example as LANG, against DESTDIR.
build_and_run() {
	lang=$1 compiler=$2 flags=$3
	src=$TMP/embed.$lang
	cp "$EXAMPLE" "$src"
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

VERSION=$(pkg-config --modversion puppetmaster)
begin example-as-c
build_and_run c "${CC:-cc}" "${CFLAGS:-}"
begin example-as-c++
build_and_run cc "${CXX:-c++}" "${CXXFLAGS:-}"

finish
