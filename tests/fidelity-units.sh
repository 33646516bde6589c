#!/bin/sh
# SPDX-License-Identifier: ISC
# The engine does not depend on the world's units (params.units): the
# fidelity benchmark shown the same puppeteers in units 4 or 256 times
# smaller scores the same, byte for byte (64 is a power of two, so the
# world it plays is the same bit for bit; test-units checks that with
# its units as given it would not).  A script of its own, so that each
# stays well within the test timeout under the sanitizers.
. "${TOP_SRCDIR:?}/tests/lib.sh"

F=$TOP_BUILDDIR/tests/fidelity

begin fidelity-units
"$F" --only tuning --units 4 >"$TMP/u4" 2>&1 &&
"$F" --only tuning --units 256 >"$TMP/u256" 2>&1 || fail "a run failed"
if ! grep -q '^summary, tuning paths' "$TMP/u4"; then
	fail "no summary: $(tail -3 "$TMP/u4")"
elif ! cmp -s "$TMP/u4" "$TMP/u256"; then
	fail "4 and 256 differ: $(diff "$TMP/u4" "$TMP/u256" | head -4)"
else ok; fi

begin fidelity-bad-units
run "$F" --units 0
[ $rc -eq 2 ] && grep -q 'fidelity: --units: 0 is not a factor' "$TMP/err" &&
    ok || fail "rc $rc: $(cat "$TMP/err")"

finish
