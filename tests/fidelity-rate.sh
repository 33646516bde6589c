#!/bin/sh
# SPDX-License-Identifier: ISC
# Nor on its rate: the fidelity benchmark shown the puppeteers sampled 60
# times a second (params.rate 60) scores every kind within 1.5 times its
# score at 40 and the sum within a quarter, over the tuning and the
# selection paths together (measured 0.87-1.22 times, the sum 1.04
# times, with jump_ahead; on the tuning paths alone the lover's 3 paths
# went from 1.41 to 1.61 times, 0.069 at 40 and 0.111 at 60, while on the
# selection paths it scores better at 60).  A script of its own, so that
# each stays well within the test timeout under the sanitizers.
. "${TOP_SRCDIR:?}/tests/lib.sh"

F=$TOP_BUILDDIR/tests/fidelity

# The kinds and their scores, from a run's summary.
scores() {
	awk '/^summary/ { t = 1; next } t && NF == 0 { t = 0 }
	    t && NF > 5 && $1 != "kind" { print $1, $2 }' "$1"
}

# Each kind's scores summed over the tuning and the selection paths.
both() {
	cat "$1" "$2" | awk '{ s[$1] += $2; if (!($1 in o)) o[$1] = ++n }
	    END { for (k in o) print o[k], k, s[k] }' | sort -n | cut -d' ' -f2-
}

begin fidelity-engine-rate
"$F" --only tuning >"$TMP/t40" 2>&1 &&
"$F" --only selection >"$TMP/e40" 2>&1 &&
"$F" --only tuning --engine-rate 60 >"$TMP/t60" 2>&1 &&
"$F" --only selection --engine-rate 60 >"$TMP/e60" 2>&1 || fail "a run failed"
for r in 40 60; do
	scores "$TMP/t$r" >"$TMP/ts$r"
	scores "$TMP/e$r" >"$TMP/es$r"
	both "$TMP/ts$r" "$TMP/es$r" >"$TMP/s$r"
done
paste -d' ' "$TMP/s40" "$TMP/s60" | awk '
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
