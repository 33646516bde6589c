#!/bin/sh
# The fidelity benchmark, quick, with its floors: the engine's reactions
# must stay clearly nearer the puppeteers than a blind replay, and be
# recognised as the kinds they were trained on.
. "${TOP_SRCDIR:?}/tests/lib.sh"

begin fidelity-floor
run "$TOP_BUILDDIR/tests/fidelity" --quick --floor
cat "$TMP/out"
if [ $rc -eq 0 ]; then
	ok
else
	fail "rc $rc: $(grep '^FLOOR' "$TMP/out" | tr '\n' ' ')$(cat "$TMP/err")"
fi

# The look taken relative to the way to the main character (an option of
# the engine, params.look_mode) holds the floors too.
begin fidelity-floor-bearing-look
run "$TOP_BUILDDIR/tests/fidelity" --quick --floor --look bearing --detail 0.6
if [ $rc -eq 0 ]; then
	ok
else
	fail "rc $rc: $(grep '^FLOOR' "$TMP/out" | tr '\n' ' ')$(cat "$TMP/err")"
fi

finish
