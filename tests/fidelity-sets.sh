#!/bin/sh
# SPDX-License-Identifier: ISC
# The fidelity benchmark's floors trip on settings that do worse; its
# other path sets, hands and options do what they say (fidelity.sh runs
# the quick set with the floors).
. "${TOP_SRCDIR:?}/tests/lib.sh"

# The floors can fail: with the paper's own parameters the engine jitters
# and keeps walking while the user stands still, and they say so.
begin fidelity-floor-trips-on-paper-settings
run "$TOP_BUILDDIR/tests/fidelity" --quick --floor --paper
if [ $rc -ne 1 ]; then
	fail "rc $rc, wanted 1: $(cat "$TMP/err")"
elif ! grep -q '^FLOOR: follower: moves .* while the user stands still' \
    "$TMP/out"; then
	fail "no standing-still floor: $(grep '^FLOOR' "$TMP/out" | head -3)"
elif ! grep -q '^FLOOR: .*: jitter' "$TMP/out"; then
	fail "no jitter floor"
else
	ok
fi

# The orbit floor can fail: targets placed on the main character's frame
# whatever the demonstration showed (the paper's placing) carry the
# circler round with every turn of the user, and it goes round slower.
begin fidelity-floor-trips-on-frame-placing
run "$TOP_BUILDDIR/tests/fidelity" --quick --floor --set frame_follow=1
if [ $rc -ne 1 ]; then
	fail "rc $rc, wanted 1: $(cat "$TMP/err")"
elif ! grep -q '^FLOOR: circler: goes round the main character' \
    "$TMP/out"; then
	fail "no orbit floor: $(grep '^FLOOR' "$TMP/out" | head -3)"
else
	ok
fi

# The evaluation paths move to other seeds on request, and only they.
begin fidelity-evaluation-seed
run "$TOP_BUILDDIR/tests/fidelity" --only evaluation --evaluation-seed 500
if [ $rc -ne 0 ]; then
	fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '^== evaluation paths: .*path seeds 500 510 520)' "$TMP/out"
then
	fail "seeds: $(grep '^==' "$TMP/out")"
elif grep -q '^== tuning\|^== selection' "$TMP/out"; then
	fail "other sets ran"
else
	ok
fi

# --train S makes the demonstrations S s long: a third as long a
# demonstration shows the engine less, and it does worse (the sum of the
# seven kinds 1.274 against 0.989 on the tuning paths; at least 10%).
# A length out of range is refused in one line.
begin fidelity-train-length
sum() {
	awk '/^summary, /{ s = 1; next } s && /^  [a-z]+ +[0-9]/{ t += $2 }
	    END { print t + 0 }' "$1"
}
run "$TOP_BUILDDIR/tests/fidelity" --only tuning
cp "$TMP/out" "$TMP/train60"
run "$TOP_BUILDDIR/tests/fidelity" --only tuning --train 20
if [ $rc -ne 0 ]; then
	fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '^== tuning paths: 1 demonstration of 20 s' "$TMP/out"; then
	fail "header: $(grep '^==' "$TMP/out")"
elif ! awk -v a="$(sum "$TMP/out")" -v b="$(sum "$TMP/train60")" \
    'BEGIN { exit !(a > 1.1 * b) }'; then
	fail "20 s scored $(sum "$TMP/out"), 60 s $(sum "$TMP/train60")"
else
	run "$TOP_BUILDDIR/tests/fidelity" --train 5
	[ $rc -eq 2 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
	    grep -q -- '--train: 5 is not a number of seconds' "$TMP/err" &&
	    ok || fail "--train 5: rc $rc: $(cat "$TMP/err")"
fi

# Another hand plays the puppeteers (style 1: slower, further off): the
# puppeteers' reactions change, and the engine trained on them is still
# recognised as the kinds they were, but for one at most (as the floor
# allows: FLOOR_UNRECOGNISED; this hand's lover is named on 2 of 4
# paths).  An unknown style is refused.
begin fidelity-other-hand
run "$TOP_BUILDDIR/tests/fidelity" --only tuning
cp "$TMP/out" "$TMP/hand0"
run "$TOP_BUILDDIR/tests/fidelity" --only tuning --style 1
# The follower's distance row: engine, again and blind scores.
d0=$(awk '/^follower$/ { f = 1 } f && /^  distance/ { print; exit }' \
    "$TMP/hand0")
d1=$(awk '/^follower$/ { f = 1 } f && /^  distance/ { print; exit }' \
    "$TMP/out")
if [ $rc -ne 0 ]; then
	fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '^== tuning paths: .*, puppeteers of style 1$' "$TMP/out"
then
	fail "header: $(grep '^==' "$TMP/out")"
elif [ "$d0" = "$d1" ]; then
	fail "the follower's distances are the same with either hand: $d0"
elif ! grep -q '^engine recognised [67] of 7 kinds' "$TMP/out"; then
	fail "$(grep '^engine recognised' "$TMP/out")"
else
	ok
fi
begin fidelity-unknown-hand
run "$TOP_BUILDDIR/tests/fidelity" --style 3
[ $rc -eq 2 ] && grep -q usage "$TMP/err" && ok || fail "rc $rc"

# Bad options are refused.
begin fidelity-bad-option
run "$TOP_BUILDDIR/tests/fidelity" --look sideways
[ $rc -eq 2 ] && grep -q usage "$TMP/err" && ok || fail "rc $rc"
begin fidelity-bad-set
run "$TOP_BUILDDIR/tests/fidelity" --only training
[ $rc -eq 2 ] && grep -q usage "$TMP/err" && ok || fail "rc $rc"

finish
