#!/bin/sh
# SPDX-License-Identifier: ISC
# libpuppetmaster as built: it exports exactly the functions puppetmaster.h
# declares, none of the engine's internals, and the program links it
# through that public interface alone.
. "${TOP_SRCDIR:?}/tests/lib.sh"

SO=$TOP_BUILDDIR/.libs/libpuppetmaster.so
HEADER=$TOP_SRCDIR/src/engine/puppetmaster.h
INTERNAL=$TOP_SRCDIR/src/engine/internal.h
if [ ! -f "$SO" ]; then
	echo "no shared library (configured with --disable-shared?)"
	exit 77
fi

# The functions a header declares: a line that starts with a type and
# names pm_something( (comments and macros start otherwise).
declared() {
	sed -n 's/^[a-z].*[ *]\(pm_[a-z0-9_]*\)(.*/\1/p' "$1" | sort -u
}
declared "$HEADER" >"$TMP/public"
nm -D --defined-only "$SO" | awk '{ print $3 }' | grep -v '^_' |
    sort -u >"$TMP/exported"

begin exports-only-the-public-functions
if [ "$(wc -l <"$TMP/public")" -lt 20 ]; then
	fail "found only $(wc -l <"$TMP/public") functions in $HEADER"
elif ! diff "$TMP/public" "$TMP/exported" >"$TMP/diff"; then
	fail "nm -D differs from puppetmaster.h (< header, > library):" \
	    "$(grep '^[<>]' "$TMP/diff" | tr '\n' ' ')"
else
	ok
fi

begin internals-hidden
# internal.h's own names (every pm_ word it has that the public header
# has not); the tests link them from libpmengine, users cannot.
grep -o 'pm_[a-z0-9_]*' "$INTERNAL" | sort -u >"$TMP/internal-words"
grep -o 'pm_[a-z0-9_]*' "$HEADER" | sort -u >"$TMP/public-words"
comm -23 "$TMP/internal-words" "$TMP/public-words" >"$TMP/internal"
leaked=$(comm -12 "$TMP/internal" "$TMP/exported" | tr '\n' ' ')
if ! grep -qx pm_track_step "$TMP/internal"; then
	fail "internal.h not read: $(wc -l <"$TMP/internal") names"
elif [ -n "$leaked" ]; then
	fail "internal symbols exported: $leaked"
else
	ok
fi

# The SONAME follows configure.ac's -version-info (current - age).
begin versioned-soname
want=${LIBPUPPETMASTER_SONAME:?run through make check}
soname=$(readelf -d "$SO" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
[ "$soname" = "$want" ] && ok || fail "SONAME '$soname', not '$want'"

# A program built against a newer header (a larger struct pm_params)
# on this library is told so, not sent to pm_params_default().
begin explain-a-newer-callers-size
cat >"$TMP/newer.c" <<'EOF'
#include <stdio.h>
#include "puppetmaster.h"

int
main(void)
{
	struct pm_params p;
	char why[256] = "";

	pm_params_default(&p);
	p.size = sizeof p + 16;
	if (pm_params_explain(&p, why, sizeof why) == PM_OK)
		return 2;
	printf("%s\n", why);
	return 0;
}
EOF
# With the build's flags: a sanitizer's library wants its runtime.
# shellcheck disable=SC2086
if ! ${CC:-cc} ${CFLAGS:-} -I"$TOP_SRCDIR/src/engine" -o "$TMP/newer" \
    "$TMP/newer.c" "$SO" >"$TMP/cc-err" 2>&1; then
	fail "cc: $(head -n 3 "$TMP/cc-err")"
else
	LD_LIBRARY_PATH=$(dirname "$SO") run "$TMP/newer"
	if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/out" "$TMP/err")"
	elif ! grep -q "^size is [0-9]*: this library ([0-9.]*) knows [0-9]*\
 bytes of struct pm_params; the program was built against a newer\
 puppetmaster.h\$" "$TMP/out"; then
		fail "said '$(cat "$TMP/out")'"
	else ok; fi
fi

# The program as configure was told: libpuppetmaster linked in, or
# (--enable-shared-program) the shared library, where libtool leaves
# the real program under .libs/ and a wrapper in its place.
begin program-linked-as-configured
real=$TOP_BUILDDIR/.libs/puppetmaster
[ -f "$real" ] || real=$PM
needed=$(readelf -d "$real" 2>/dev/null |
    sed -n 's/.*NEEDED.*\[\(libpuppetmaster[^]]*\)\]/\1/p')
case ${PM_SHARED_PROGRAM:?run through make check} in
yes) [ "$needed" = "$LIBPUPPETMASTER_SONAME" ] && ok ||
    fail "$real needs '$needed', not $LIBPUPPETMASTER_SONAME" ;;
*) [ -z "$needed" ] && ok || fail "$real needs $needed: not linked in" ;;
esac

begin program-links-the-public-interface
# The program's objects linked against the shared library (a libtool
# wrapper runs it with the library from the build tree).
run "$TOP_BUILDDIR/tests/puppetmaster-shared" --version
if [ $rc -ne 0 ]; then
	fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '^puppetmaster [0-9]' "$TMP/out"; then
	fail "--version printed '$(cat "$TMP/out")'"
else
	ok
fi

finish
