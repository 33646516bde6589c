#!/bin/sh
# SPDX-License-Identifier: ISC
# Nor on its rate: the fidelity benchmark shown the puppeteers sampled 60
# times a second (params.rate 60) scores every kind within 1.5 times its
# score at 40 (measured 0.90-1.21 times) and the sum within a quarter
# (1.121 against 1.058 on the tuning paths).  A script of its own, so
# that each stays well within the test timeout under the sanitizers.
. "${TOP_SRCDIR:?}/tests/lib.sh"

F=$TOP_BUILDDIR/tests/fidelity

# The kinds and their scores, from a run's summary.
scores() {
	awk '/^summary/ { t = 1; next } t && NF == 0 { t = 0 }
	    t && NF > 5 && $1 != "kind" { print $1, $2 }' "$1"
}

begin fidelity-engine-rate
"$F" --only tuning >"$TMP/r40" 2>&1 &&
"$F" --only tuning --engine-rate 60 >"$TMP/r60" 2>&1 || fail "a run failed"
scores "$TMP/r40" >"$TMP/s40"
scores "$TMP/r60" | paste -d' ' "$TMP/s40" - | awk '
    NF != 4 || $1 != $3 { print "rows differ: " $0; bad = 1; next }
    { a += $2; b += $4 }
    !($4 <= 1.5 * $2) { print $1 " " $4 " at 60 Hz, " $2 " at 40"; bad = 1 }
    END { if (NR != 7 || b > 1.25 * a || b < 0.75 * a) {
	print "sum " b " at 60 Hz, " a " at 40 (" NR " kinds)"; bad = 1 }
	exit bad }' >"$TMP/why" && ok || fail "$(cat "$TMP/why")"

begin fidelity-bad-rate
run "$F" --engine-rate 5
[ $rc -eq 2 ] && grep -q 'fidelity: --engine-rate: 5 is not a rate' "$TMP/err" &&
    ok || fail "rc $rc: $(cat "$TMP/err")"

finish
