#!/bin/sh
# SPDX-License-Identifier: ISC
# The fidelity benchmark, quick, with its floors: the engine's reactions
# must stay clearly nearer the puppeteers than a blind replay, start well,
# keep still when the user does, jitter no more than the puppeteers, go
# round the main character nearly as fast as they do, and be recognised
# as the kinds they were trained on; and its measures measure.  The
# benchmark's other sets and options are fidelity-sets.sh, its units
# fidelity-units.sh and its rates fidelity-rate.sh (scripts of their
# own, each well within the test timeout under the sanitizers).
. "${TOP_SRCDIR:?}/tests/lib.sh"

begin fidelity-floor
run "$TOP_BUILDDIR/tests/fidelity" --quick --floor
cat "$TMP/out"
cp "$TMP/out" "$TMP/quick"
if [ $rc -eq 0 ]; then
	ok
else
	fail "rc $rc: $(grep '^FLOOR' "$TMP/out" | tr '\n' ' ')$(cat "$TMP/err")"
fi

# The new measures measure: the puppeteer again differs from the
# puppeteer only in its noise and reaction time (150-250 ms), so its lag
# is small and well correlated for the follower and its path jerk is its
# own; the engine plays stretches of at least one step.
begin fidelity-measures
awk '/^  kind .*stretch/ { t = 1; next }
    t && NF == 0 { t = 0 }
    t && $1 == "follower" && !($9 > -100 && $9 < 100 && $10 > 0.9) {
	print "follower again lag " $9 " r " $10; bad = 1 }
    t && !($6 >= 1) { print $1 " stretch " $6; bad = 1 }
    /^  path jerk ratio/ && !($5 > 0.8 && $5 < 1.25) {
	print "again jerk " $5; bad = 1 }
    END { exit bad }' "$TMP/out" >"$TMP/why" && ok || fail "$(cat "$TMP/why")"

# Flight and keep-away measure: the puppeteer avoider and afraid run
# from an approach on a good share of the steps they are within reach,
# and, shown a demonstration that kept away, keep away (D shown, hardly
# a step nearer, standing or approached); kinds that do not keep away
# are not checked.  Without tremor (--tremor 0) the puppeteers are
# smooth, and the engine's path jerk, no longer over a shaky hand's,
# is above theirs where with tremor it was below: the follower 0.86
# with tremor, 1.55 without (2.06 with params.live_pace, off since the
# audit in docs/notes/fidelity-parameter-audit.md).
begin fidelity-flight-keep-away
run "$TOP_BUILDDIR/tests/fidelity" --quick --tremor 0
awk '/^flight / { t = 1; next }
    t && /^  kind / { next }
    t && NF == 0 { t = 0 }
    t { seen++; sub(/%/, "", $3); sub(/%/, "", $8); sub(/%/, "", $10) }
    t && ($1 == "avoider" || $1 == "afraid") &&
	!($3 + 0 > 30 && $6 + 0 > 10 && $8 + 0 < 5 && $10 + 0 < 20) {
	print $1 ": flight " $3 "%, D " $6 ", nearer " $8 "% " $10 "%"
	bad = 1 }
    t && $1 == "follower" && $6 != "-" { print "follower checked"; bad = 1 }
    END { if (seen != 7) { print seen " rows"; bad = 1 }; exit bad }' \
    "$TMP/quick" >"$TMP/why"
jerk() {
	awk '$1 == "follower" { t = 1 } t && /^  path jerk ratio/ {
	    print $4; exit }' "$1"
}
if [ $rc -ne 0 ]; then
	fail "--tremor 0: rc $rc: $(cat "$TMP/err")"
elif [ -s "$TMP/why" ]; then
	fail "$(cat "$TMP/why")"
elif ! grep -q '^== tuning paths: .*, tremor x 0$' "$TMP/out"; then
	fail "header: $(grep '^==' "$TMP/out")"
elif ! awk -v a="$(jerk "$TMP/quick")" -v b="$(jerk "$TMP/out")" \
    'BEGIN { exit !(a < 1.1 && b > 1.5) }'; then
	fail "follower jerk $(jerk "$TMP/quick") with tremor, $(jerk "$TMP/out") without"
else
	ok
fi

# On a steady hand the follower's path is not much jerkier than its
# puppeteer's: 1.55 times here, 2.06 with params.live_pace, which was on
# by default until docs/notes/fidelity-parameter-audit.md turned it off.
begin fidelity-steady-follower
j=$(jerk "$TMP/out")
awk -v j="$j" 'BEGIN { exit !(j != "" && j < 1.8) }' && ok ||
    fail "follower jerk $j times its puppeteer's without tremor"

# The response measure measures: the puppeteer again answers the main
# character's approach when the puppeteer does (within 60 ms, strongly
# correlated) for the follower, the circler and the lover.
begin fidelity-response
awk '/^response to the main/ { t = 1; next }
    t && NF == 0 { t = 0 }
    t && ($1 == "follower" || $1 == "circler" || $1 == "lover") {
	seen++
	d = $6 - $4
	if (!(d > -60 && d < 60 && $5 > 0.9 && $7 > 0.9)) {
	    print $1 " again " $6 " r " $7 " puppeteer " $4 " r " $5; bad = 1 }
    }
    END { if (seen != 3) { print seen " rows"; bad = 1 }; exit bad }' \
    "$TMP/out" >"$TMP/why" && ok || fail "$(cat "$TMP/why")"

# The engine answers an approach about when its puppeteer does
# (params.reaction, learnt): within 60 ms for the circler and the lover,
# as the puppeteer again does, and within 100 ms (the issue's bound on
# lag) for the follower, which answers 53 ms sooner here (82 with
# params.live_pace, which goes at the pace its place moves).  Placing
# targets on the main character as it is (reaction 0) answers the
# follower's sooner still (more than 100 ms).
begin fidelity-engine-answers-in-time
run "$TOP_BUILDDIR/tests/fidelity" --quick --set reaction=0
cp "$TMP/out" "$TMP/now"
awk '/^response to the main/ { t = 1; next }
    t && NF == 0 { t = 0 }
    t && ($1 == "follower" || $1 == "circler" || $1 == "lover") {
	seen++
	b = $1 == "follower" ? 100 : 60
	if (!($8 > -b && $8 < b && $3 > 0.85)) {
	    print $1 " engine " $2 " r " $3 " behind " $8; bad = 1 }
    }
    END { if (seen != 3) { print seen " rows"; bad = 1 }; exit bad }' \
    "$TMP/quick" >"$TMP/why"
awk '/^response to the main/ { t = 1; next }
    t && NF == 0 { t = 0 }
    t && $1 == "follower" && !($8 < -100) {
	print "reaction 0: follower behind " $8 }' "$TMP/now" >>"$TMP/why"
[ -s "$TMP/why" ] && fail "$(cat "$TMP/why")" || ok

# A stretch the coherence chose yields to the situation's choice once the
# live situation has left it (params.drift_share): on the quick paths the
# seven kinds sum 0.989, against 1.027 without (the follower 0.080
# against 0.105).  Fails if the veto is gone or reversed.
begin fidelity-drift-share
run "$TOP_BUILDDIR/tests/fidelity" --quick --set drift_share=0
sum7() {
	awk '/^summary, / { s = 1; next }
	    s && /^  [a-z]+ +[0-9]/ { t += $2; n++ }
	    END { if (n == 7) printf "%.4f\n", t }' "$1"
}
with=$(sum7 "$TMP/quick")
without=$(sum7 "$TMP/out")
if [ -z "$with" ] || [ -z "$without" ]; then
	fail "no sums: '$with' '$without'"
elif awk -v a="$with" -v b="$without" 'BEGIN { exit !(a < 0.98 * b) }'
then
	ok
else
	fail "sum $with with drift_share, $without without"
fi

# The engine plays on the puppeteers' stage, as the program does: none
# of its reactors is ever off it.  --open drives the synthesiser alone,
# and the afraid (which flees through the walls there) is off it often.
begin fidelity-on-stage
awk '/^  kind .*off$/ { t = 1; next }
    t && NF == 0 { t = 0 }
    t && $NF != "0%" { print $1 " off stage " $NF; bad = 1 }
    t { rows++ }
    END { if (rows != 7) { print rows " rows"; bad = 1 }; exit bad }' \
    "$TMP/out" >"$TMP/why" && ok || fail "$(cat "$TMP/why")"

# Both delay measures see a delay that is there: the engine's reaction
# played 0.3 s late answers the follower's and the circler's approaches
# 200-400 ms later than it did, and trails their puppeteers in the
# summary's "behind" by more than 100 ms.
begin fidelity-delay-measured
response_of() { awk -v k="$1" '/^response to the main/ { t = 1; next }
    t && NF == 0 { t = 0 }
    t && $1 == k { print $2; exit }' "$2"; }
run "$TOP_BUILDDIR/tests/fidelity" --quick --delay-engine 0.3
why=
for k in follower circler; do
	a=$(response_of $k "$TMP/quick")
	b=$(response_of $k "$TMP/out")
	behind=$(awk -v k=$k '/^summary/ { t = 1 } t && $1 == k { print $NF }' \
	    "$TMP/out")
	awk -v a="$a" -v b="$b" -v c="$behind" \
	    'BEGIN { exit !(b - a >= 200 && b - a <= 400 && c > 100) }' ||
	    why="$why $k: $a -> $b ms, behind $behind;"
done
if [ $rc -ne 0 ]; then
	fail "rc $rc: $(cat "$TMP/err")"
elif [ -n "$why" ]; then
	fail "$why"
else
	ok
fi
begin fidelity-bad-delay
run "$TOP_BUILDDIR/tests/fidelity" --delay-engine 3
[ $rc -eq 2 ] && grep -q 'fidelity: --delay-engine: 3 is not' "$TMP/err" &&
    ok || fail "rc $rc: $(cat "$TMP/err")"

begin fidelity-open-leaves-stage
run "$TOP_BUILDDIR/tests/fidelity" --only tuning --open
awk '/^  kind .*off$/ { t = 1; next }
    t && NF == 0 { t = 0 }
    t && $1 == "afraid" { found = 1; if ($NF + 0 < 10) bad = 1;
	print "afraid off stage " $NF }
    END { exit !found || bad }' "$TMP/out" >"$TMP/why"
seen=$?
[ $rc -eq 0 ] && [ $seen -eq 0 ] && ok || fail "rc $rc: $(cat "$TMP/why")"

finish
