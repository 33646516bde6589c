#!/bin/sh
# SPDX-License-Identifier: ISC
# tools/fidelity-panel.sh plays the fidelity benchmark on a panel of
# sets and pairs two panels set by set; bad input is refused in a line.
. "${TOP_SRCDIR:?}/tests/lib.sh"

PANEL=$TOP_SRCDIR/tools/fidelity-panel.sh
FIDELITY=$TOP_BUILDDIR/tests/fidelity

# A panel of 2 sets has 2 of this hand and 1 of each other: 4 sets of 7
# kinds, named by hand and seed, each score, count of paths named right,
# the puppeteer again's score and both lags the benchmark's own, then
# jerk, flight and keep-away (the afraid keeps away, so all are there).
begin fidelity-panel-run
run sh "$PANEL" run -n 2 -b 2000 "$TMP/a" "$FIDELITY"
if [ $rc -ne 0 ]; then
	fail "rc $rc: $(cat "$TMP/err")"
elif [ "$(wc -l <"$TMP/a")" -ne 28 ]; then
	fail "$(wc -l <"$TMP/a") lines, wanted 28"
elif [ "$(cut -d' ' -f1 "$TMP/a" | sort -u | tr '\n' ' ')" != \
    "s0-2000 s0-2100 s1-2000 s2-2000 " ]; then
	fail "sets: $(cut -d' ' -f1 "$TMP/a" | sort -u | tr '\n' ' ')"
else
	"$FIDELITY" --style 1 --only evaluation --evaluation-seed 2000 \
	    >"$TMP/one" 2>/dev/null
	want=$(awk '/^the start /{ t = 1 }
	    t && $1 == "afraid" { lag = $7 " " $8 " " $9 " " $10; t = 0 }
	    /^summary, /{ s = 1; next }
	    s && $1 == "afraid" { print $2, $(NF - 1), $3, lag }' "$TMP/one")
	want="$want $(awk '/^flight /{ f = 1 } f && $1 == "afraid" {
	    sub(/%/, "", $2); sub(/%/, "", $3); sub(/%/, "", $9)
	    print $2, $3, $9; exit }' "$TMP/one")"
	want=$(echo "$want" | awk '{ $8 = $8; print }')
	got=$(awk '$1 == "s1-2000" && $2 == "afraid" {
	    print $3, $4, $5, $6, $7, $8, $9, $11, $12, $13 }' "$TMP/a")
	if [ -z "$want" ] || [ "$got" != "$want" ]; then
		fail "s1-2000 afraid $got, the benchmark says $want"
	else
		ok
	fi
fi

# A panel against itself changes nothing; against the paper's settings,
# which do far worse, every set is higher, and the sign test says how
# sure that is for 4 sets (two-sided: 2/16).
begin fidelity-panel-compare
# The afraid's paths named right in panel $1.
named() {
	awk '$2 == "afraid" { split($4, p, "/"); n += p[1] } END { print n }' "$1"
}
run sh "$PANEL" run -n 2 -b 2000 "$TMP/p" "$FIDELITY" --paper
sh "$PANEL" compare "$TMP/a" "$TMP/a" >"$TMP/same" 2>&1
if [ $rc -ne 0 ]; then
	fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '^all  *4 sets .* +0\.0%  B lower on 0, higher on 0 ' \
    "$TMP/same"; then
	fail "against itself: $(head -n 1 "$TMP/same")"
else
	run sh "$PANEL" compare "$TMP/a" "$TMP/p"
	if [ $rc -ne 0 ]; then
		fail "compare rc $rc: $(cat "$TMP/err")"
	elif ! grep -q '^all  *4 sets .*B lower on 0, higher on 4  sign p 0\.125 ' \
	    "$TMP/out"; then
		fail "against the paper's: $(head -n 1 "$TMP/out")"
	elif ! grep -q '^hand 1  *1 sets .* paired t -$' "$TMP/out"; then
		fail "one set's t: $(grep '^hand 1' "$TMP/out")"
	elif [ "$(grep -c '^  [a-z]* .* [0-9]/4  named [0-9]*/12 [0-9]*/12$' \
	    "$TMP/out")" -ne 7 ]; then
		fail "per kind: $(sed -n '/^per kind/,$p' "$TMP/out")"
	elif ! grep -q "^  afraid .* named $(named "$TMP/a")/12 $(named "$TMP/p")/12\$" \
	    "$TMP/out"; then
		fail "the afraid named $(named "$TMP/a") and $(named "$TMP/p"):" \
		    "$(grep '^  afraid' "$TMP/out")"
	else
		ok
	fi
fi

# The engine beside the puppeteer again: per kind, the means of the
# panel's own scores, their ratio, and the sets at or below the again;
# then the lags under 100 ms, the engine's and the again's.
# A panel from before the again was kept (4 fields) still compares, but
# has no floor.
begin fidelity-panel-floor
run sh "$PANEL" floor "$TMP/a"
want=$(awk '$2 == "afraid" { n++; e += $3; a += $5; b += $3 <= $5 }
    END { printf "afraid 4 %.3f %.3f %.2f %d", e / n, a / n, e / a, b }' \
    "$TMP/a")
got=$(awk '$1 == "afraid" { print $1, $2, $3, $4, $5, $6; exit }' "$TMP/out")
if [ $rc -ne 0 ]; then
	fail "rc $rc: $(cat "$TMP/err")"
elif [ "$(grep -c '^[a-z]*  *4  *[0-9.]*  *[0-9.]*  *[0-9.]*  *[0-4]$' \
    "$TMP/out")" -ne 7 ]; then
	fail "not 7 kinds of 4 sets: $(cat "$TMP/out")"
elif [ "$got" != "$want" ]; then
	fail "afraid: $got, the panel says $want"
elif ! awk '$1 == "sum" { exit !($2 > $3 && $3 > 0) }' "$TMP/out"; then
	# The engine is not yet a second take, on any panel of these sets.
	fail "sum: $(grep '^sum' "$TMP/out")"
elif [ "$(awk '/^lag / { t = 1 } t && $1 == "afraid" { print $5, $6; exit }' \
    "$TMP/out")" != "$(awk '$2 == "afraid" { n++; e += $6 < 100 &&
    $6 > -100; a += $8 < 100 && $8 > -100 } END { print e "/" n, a "/" n }' \
    "$TMP/a")" ]; then
	fail "the afraid's lags under 100 ms: $(grep -A 8 '^lag ' "$TMP/out")"
elif [ "$(awk '/ jerk  *worst / { t = 1 } t && $1 == "afraid" {
    print $3, $4, $5, $6, $7 }' "$TMP/out")" != "$(awk '$2 == "afraid" {
    n++; j += $10; w = $10 > w ? $10 : w; f += $11; p += $12; k += $13 }
    END { printf "%.2f %.2f %.0f%% %.0f%% %.1f%%", j / n, w, f / n, p / n,
    k / n }' "$TMP/a")" ]; then
	# Jerk, flight and keep-away, as the panel's lines have them.
	fail "the afraid's jerk and flight: $(grep -A 8 ' jerk ' "$TMP/out")"
else
	cut -d' ' -f1-4 "$TMP/a" >"$TMP/old"
	run sh "$PANEL" compare "$TMP/old" "$TMP/a"
	if [ $rc -ne 0 ] || ! grep -q '^all  *4 sets .* +0\.0%' "$TMP/out"; then
		fail "a 4-field panel against its own: rc $rc: $(cat "$TMP/err")"
	else
		run sh "$PANEL" floor "$TMP/old"
		if [ $rc -eq 0 ] || [ "$(wc -l <"$TMP/err")" -ne 1 ] ||
		    ! grep -q "$TMP/old: no puppeteer again" "$TMP/err"; then
			fail "floor of a 4-field panel: rc $rc: $(cat "$TMP/err")"
		else
			ok
		fi
	fi
fi

# A set the benchmark fails is named, and what was already saved stays.
begin fidelity-panel-bad-run
cp "$TMP/a" "$TMP/kept"
run sh "$PANEL" run -n 2 "$TMP/kept" "$FIDELITY" --set no_such=1
if [ $rc -ne 1 ]; then
	fail "rc $rc, wanted 1"
elif [ "$(wc -l <"$TMP/err")" -ne 1 ] ||
    ! grep -q '^fidelity-panel: set s[0-2]-[0-9]*: .* failed (status [1-9]' \
    "$TMP/err"; then
	fail "error: $(cat "$TMP/err")"
elif ! cmp -s "$TMP/a" "$TMP/kept"; then
	fail "the panel already saved was overwritten"
else
	ok
fi

# Bad options and bad panels: one line each, naming what and where.
begin fidelity-panel-bad-input
printf 's0-1 follower 0.1 1/3\ns0-1 follower 0.2 1/3\n' >"$TMP/twice"
printf 's0-1 follower 0.1\n' >"$TMP/short"
printf 's0-1 follower 0.1 one\n' >"$TMP/word"
printf 's0-1 follower 0.1 1/3 x 1 0.5 2 0.9\n' >"$TMP/again"
printf 's0-1 follower 0.1 1/3 0.05\n' >"$TMP/five"
printf 's0-1 follower 0.1 1/3 0.05 1 0.5 2 0.9 1.1 5%% 7 -\n' >"$TMP/pct"
: >"$TMP/empty"
for c in "run -n 1 $TMP/x $FIDELITY|-n 1: want a whole number" \
    "run -b x $TMP/x $FIDELITY|-b x: want a seed" \
    "run $TMP/x $TMP/nothing|$TMP/nothing: not an executable" \
    "run -n 2 $TMP/no/x $FIDELITY|$TMP/no/x: cannot write" \
    "compare $TMP/a $TMP/twice|$TMP/twice:2: set s0-1 kind follower twice" \
    "compare $TMP/short $TMP/a|$TMP/short:1: not \"SET KIND SCORE NAMED/PATHS [AGAIN LAG R AGAIN_LAG AGAIN_R [JERK FLIGHT PUPP_FLIGHT KEEP]]\"" \
    "compare $TMP/a $TMP/word|$TMP/word:1: not \"SET KIND SCORE NAMED/PATHS [AGAIN LAG R AGAIN_LAG AGAIN_R [JERK FLIGHT PUPP_FLIGHT KEEP]]\"" \
    "floor $TMP/again|$TMP/again:1: not \"SET KIND SCORE NAMED/PATHS [AGAIN LAG R AGAIN_LAG AGAIN_R [JERK FLIGHT PUPP_FLIGHT KEEP]]\"" \
    "compare $TMP/pct $TMP/a|$TMP/pct:1: not \"SET KIND SCORE NAMED/PATHS [AGAIN LAG R AGAIN_LAG AGAIN_R [JERK FLIGHT PUPP_FLIGHT KEEP]]\"" \
    "compare $TMP/five $TMP/a|$TMP/five:1: not \"SET KIND SCORE NAMED/PATHS [AGAIN LAG R AGAIN_LAG AGAIN_R [JERK FLIGHT PUPP_FLIGHT KEEP]]\"" \
    "floor $TMP/none|$TMP/none: cannot read" "floor $TMP/a $TMP/a|usage:" \
    "compare $TMP/a $TMP/empty|$TMP/empty: empty" \
    "compare $TMP/a $TMP/none|$TMP/none: cannot read" \
    "compare $TMP/a|usage:" "frobnicate|usage:"; do
	# Word splitting of the arguments is wanted here.
	# shellcheck disable=SC2086
	run sh "$PANEL" ${c%%|*}
	if [ $rc -eq 0 ] || [ "$(wc -l <"$TMP/err")" -ne 1 ] ||
	    ! grep -qF -e "${c#*|}" "$TMP/err"; then
		fail "${c%%|*}: rc $rc: $(cat "$TMP/err")"
	fi
done
printf 's9-1 follower 0.1 1/3\n' >"$TMP/other"
run sh "$PANEL" compare "$TMP/a" "$TMP/other"
if [ $rc -eq 0 ] || ! grep -q 'no set in common' "$TMP/err"; then
	fail "no common set: rc $rc: $(cat "$TMP/err")"
fi
[ -e "$TMP/x" ] && fail "a refused run wrote its panel"
ok

finish
