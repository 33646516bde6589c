#!/bin/sh
# SPDX-License-Identifier: ISC
# puppetmaster tune: a behaviour's parameters chosen by its own
# demonstration, written into the take, shown by info, used by training,
# overridden by --paper; bad input gets one line.
. "${TOP_SRCDIR:?}/tests/lib.sh"

# A take whose held-out score tuning improves (0.114 to 0.104 in 12 trials).
"$MAKE_TAKES" bully 30 9 "$TMP/bully.take" || exit 1
"$MAKE_TAKES" path 20 8 "$TMP/walk.take" || exit 1

# Data rows, without the comments.
rows() { grep -v '^#' "$1"; }

begin tune-writes-params
run "$PM" tune --trials 12 -o "$TMP/tuned.take" "$TMP/bully.take"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '^# param: [a-z_]* [0-9.]*$' "$TMP/tuned.take"; then
	fail "no param line: $(head -8 "$TMP/tuned.take")"
elif ! grep -q '^# tuned: [0-9.]* [0-9.]* [0-9]*$' "$TMP/tuned.take"; then
	fail "no tuned line"
elif ! { rows "$TMP/tuned.take" >"$TMP/rows" &&
    rows "$TMP/bully.take" | cmp -s - "$TMP/rows"; }; then
	fail "the rows changed"
elif ! grep -q '^puppetmaster: tuned in [0-9]* trials: held-out score' \
    "$TMP/err"; then fail "no summary: $(cat "$TMP/err")"
else
	# The trials it reports are within the budget.
	n=$(sed -n 's/^# tuned: [0-9.]* [0-9.]* //p' "$TMP/tuned.take")
	[ "$n" -ge 1 ] && [ "$n" -le 12 ] && ok || fail "trials '$n'"
fi

# Same take, same parameters; and a tuned take tunes to itself.
begin tune-reproducible
"$PM" tune --trials 12 -o "$TMP/again.take" "$TMP/bully.take" 2>/dev/null
"$PM" tune --trials 12 "$TMP/tuned.take" >"$TMP/twice.take" 2>/dev/null
if ! cmp -s "$TMP/tuned.take" "$TMP/again.take"; then
	fail "two runs differ"
elif ! cmp -s "$TMP/tuned.take" "$TMP/twice.take"; then
	fail "tuning the tuned take changed it"
else
	ok
fi

begin info-shows-params
run "$PM" info "$TMP/tuned.take"
first=$(sed -n 's/^# param: \([a-z_]*\) \(.*\)/\1 \2/p' "$TMP/tuned.take" |
    head -1)
if ! grep -q "^params: .*$first" "$TMP/out"; then
	fail "no '$first' in: $(grep params "$TMP/out")"
elif ! grep -q '^tuned: *held-out score [0-9.]*, the defaults. [0-9.]* (' \
    "$TMP/out"; then fail "no tuned line: $(cat "$TMP/out")"
else
	run "$PM" info "$TMP/bully.take"
	grep -q "^params: *the engine's defaults" "$TMP/out" &&
	    ! grep -q '^tuned:' "$TMP/out" && ok ||
	    fail "untuned: $(grep -E 'params|tuned' "$TMP/out")"
fi

# Training uses the take's parameters; --paper sets them aside.
begin synth-uses-tuned-paper-overrides
"$PM" synth -o "$TMP/o1.take" "$TMP/bully.take" "$TMP/walk.take"
"$PM" synth -o "$TMP/o2.take" "$TMP/tuned.take" "$TMP/walk.take"
"$PM" synth --paper -o "$TMP/p1.take" "$TMP/bully.take" "$TMP/walk.take"
"$PM" synth --paper -o "$TMP/p2.take" "$TMP/tuned.take" "$TMP/walk.take"
if cmp -s "$TMP/o1.take" "$TMP/o2.take"; then
	fail "the tuned take synthesises as the untuned one"
elif ! cmp -s "$TMP/p1.take" "$TMP/p2.take"; then
	fail "--paper did not set the take's parameters aside"
else
	ok
fi

# Played, a take with no parameters of its own is tuned first, as
# puppetmaster tune would tune it (25 trials): synth, --headless and info
# play and show the tuned behaviour; --no-tune and --paper do not tune;
# a take that has parameters is not tuned again.  The other tests run
# with PUPPETMASTER_NO_TUNE set (lib.sh); these take it away.
tuning() { env -u PUPPETMASTER_NO_TUNE "$@"; }
"$PM" tune -o "$TMP/tuned25.take" "$TMP/bully.take" 2>/dev/null
"$PM" synth -o "$TMP/t25.take" "$TMP/tuned25.take" "$TMP/walk.take"

begin synth-tunes-untuned-take
run tuning "$PM" synth -o "$TMP/auto.take" "$TMP/bully.take" "$TMP/walk.take"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ -s "$TMP/err" ]; then fail "said: $(cat "$TMP/err")"
elif ! cmp -s "$TMP/auto.take" "$TMP/t25.take"; then
	fail "not what the tuned take plays: $(cmp "$TMP/auto.take" \
	    "$TMP/t25.take")"
elif cmp -s "$TMP/auto.take" "$TMP/o1.take"; then
	fail "plays as the defaults do"
else ok; fi

begin no-tune-and-paper-do-not-tune
bad=
tuning "$PM" synth --no-tune -o "$TMP/nt.take" "$TMP/bully.take" \
    "$TMP/walk.take"
cmp -s "$TMP/nt.take" "$TMP/o1.take" || bad="$bad [--no-tune]"
tuning "$PM" synth --paper -o "$TMP/tp.take" "$TMP/bully.take" \
    "$TMP/walk.take"
cmp -s "$TMP/tp.take" "$TMP/p1.take" || bad="$bad [--paper]"
tuning "$PM" synth -o "$TMP/t12.take" "$TMP/tuned.take" "$TMP/walk.take"
cmp -s "$TMP/t12.take" "$TMP/o2.take" || bad="$bad [tuned again]"
[ -z "$bad" ] && ok || fail "$bad"

begin headless-tunes-untuned-take
run tuning "$PM" --headless --fast --input "script:$TMP/walk.take" \
    --record "$TMP/live.take" "$TMP/bully.take"
"$PM" --headless --fast --input "script:$TMP/walk.take" \
    --record "$TMP/live25.take" "$TMP/tuned25.take" 2>/dev/null
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! cmp -s "$TMP/live.take" "$TMP/live25.take"; then
	fail "not what the tuned take plays"
else
	run tuning "$PM" --headless --fast --no-tune --input \
	    "script:$TMP/walk.take" --record "$TMP/live0.take" \
	    "$TMP/bully.take"
	[ $rc -eq 0 ] && ! cmp -s "$TMP/live0.take" "$TMP/live.take" && ok ||
	    fail "--no-tune: rc $rc, or tuned all the same"
fi

begin info-shows-tuning-at-load
run tuning "$PM" info "$TMP/bully.take"
want=$(sed -n 's/^# param: \([a-z_]*\) \(.*\)/\1 \2/p' "$TMP/tuned25.take" |
    head -1)
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q "^params: .*$want" "$TMP/out" ||
    ! grep -q '^ *chosen now: the take has none of its own' "$TMP/out"; then
	fail "no '$want' chosen now: $(grep -A2 '^params' "$TMP/out")"
else
	run tuning "$PM" info --no-tune "$TMP/bully.take"
	grep -q "^params: *the engine's defaults$" "$TMP/out" &&
	    ! grep -q 'chosen now' "$TMP/out" && ok ||
	    fail "--no-tune: $(grep -A2 '^params' "$TMP/out")"
fi

# Too short or too long to tune at load: it plays the defaults and says
# why in one line; it is not an error.
begin untunable-take-says-why
"$MAKE_TAKES" bully 10 7 "$TMP/ten.take"
"$MAKE_TAKES" bully 121 7 "$TMP/long.take"
bad=
for t in ten long; do
	run tuning "$PM" synth -o "$TMP/$t-auto.take" "$TMP/$t.take" \
	    "$TMP/walk.take"
	"$PM" synth -o "$TMP/$t-def.take" "$TMP/$t.take" "$TMP/walk.take"
	case $t in
	ten) why='too short to tune (under 16 s)' ;;
	long) why='longer than 120 s; puppetmaster tune tunes it' ;;
	esac
	{ [ $rc -eq 0 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
	    grep -q "^puppetmaster: .*$t.take: not tuned: $why$" "$TMP/err" &&
	    cmp -s "$TMP/$t-auto.take" "$TMP/$t-def.take"; } ||
	    bad="$bad [$t: rc $rc $(cat "$TMP/err")]"
done
[ -z "$bad" ] && ok || fail "$bad"

# A take's parameters survive trim, which rewrites the take.
begin trim-keeps-params
"$PM" trim -o "$TMP/trimmed.take" "$TMP/tuned.take" 2>/dev/null
grep '^# \(param\|tuned\):' "$TMP/tuned.take" >"$TMP/want"
grep '^# \(param\|tuned\):' "$TMP/trimmed.take" | cmp -s - "$TMP/want" &&
    ok || fail "$(grep '^#' "$TMP/trimmed.take")"

begin tune-bad-input
bad=
run "$PM" tune "$TMP/none.take"
{ [ $rc -eq 1 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
    grep -q 'none.take' "$TMP/err"; } || bad="$bad [missing: rc $rc]"
run "$PM" tune "$TMP/walk.take"
{ [ $rc -eq 1 ] && grep -q 'walk.take' "$TMP/err"; } ||
    bad="$bad [input only: rc $rc $(cat "$TMP/err")]"
"$MAKE_TAKES" bully 10 7 "$TMP/short.take"
run "$PM" tune "$TMP/short.take"
{ [ $rc -eq 1 ] && grep -q 'short.take: too short to tune' "$TMP/err"; } ||
    bad="$bad [short: rc $rc $(cat "$TMP/err")]"
for t in 0 -3 x 1e9; do
	run "$PM" tune --trials "$t" "$TMP/bully.take"
	{ [ $rc -eq 2 ] && grep -q -- "--trials wants a count" "$TMP/err"; } ||
	    bad="$bad [--trials $t: rc $rc]"
done
run "$PM" tune "$TMP/bully.take" "$TMP/bully.take"
[ $rc -eq 2 ] || bad="$bad [two takes: rc $rc]"
[ -z "$bad" ] && ok || fail "$bad"

# Parameters in a take are checked where they stand.
begin take-bad-params
bad=
for line in 'param: sideways 3' 'param: smooth 99' 'param: smooth 2.5' \
    'param: smooth' 'param: look_lag fast' 'param: units 0' \
    'param: units -0.5' 'param: reaction -0.5' 'param: reaction 2' \
    'tuned: 0.3' 'tuned: a b c' 'tuned: 0.3 0.5 0'; do
	{ echo "# $line"; grep -v '^# \(param\|tuned\):' "$TMP/tuned.take"; } \
	    >"$TMP/badp.take"
	run "$PM" info "$TMP/badp.take"
	case $line in
	*sideways*) want="badp.take:1: unknown engine parameter 'sideways'" ;;
	*units*) want="badp.take:1: param units: .* is not a number from -1 to 1e+09, -1 or at least 1e-09$" ;;
	*smooth*) want="badp.take:1: param smooth: .* is not an integer from 1 to 64$" ;;
	*reaction*) want="badp.take:1: param reaction: .* is not a number from -1 to 1, -1 or from 0 to 1$" ;;
	param*) want='badp.take:1: param [a-z_]*: .* is not a number from' ;;
	*) want="badp.take:1: tuned '.*' is not a score" ;;
	esac
	{ [ $rc -eq 1 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
	    grep -q "$want" "$TMP/err"; } ||
	    bad="$bad [$line: rc $rc $(cat "$TMP/err")]"
done
[ -z "$bad" ] && ok || fail "$bad"

finish
