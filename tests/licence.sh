#!/bin/sh
# SPDX-License-Identifier: ISC
# Every source file the project wrote carries an SPDX licence line, and
# the licence it names is the one in COPYING.
. "$TOP_SRCDIR/tests/lib.sh"

cd "$TOP_SRCDIR" || exit 1

begin every-source-file-has-an-spdx-line
missing=
for f in configure.ac Makefile.am puppetmaster.pc.in .ci/run \
    src/*.c src/*.h src/engine/*.c src/engine/*.h tests/*.c tests/*.h \
    tests/*.sh tools/*.sh examples/*.c man/*.in; do
	[ -f "$f" ] || continue
	head -n 3 "$f" | grep -q 'SPDX-License-Identifier: ISC' ||
	    missing="$missing $f"
done
if [ -n "$missing" ]; then fail "no SPDX line in:$missing"; else ok; fi

begin copying-is-the-isc-licence
if ! grep -q 'Permission to use, copy, modify, and distribute this software' COPYING; then
	fail "COPYING is not the ISC licence text"
elif ! grep -q '^Copyright' COPYING; then
	fail "COPYING names no copyright holder"
else ok; fi

finish
