#!/bin/sh
# SPDX-License-Identifier: ISC
# puppetmaster plot: the SVG is parsed (xmllint) and its content checked:
# paths with a point per row inside the stage, ticks and time marks as
# often as asked, the legend, --synth's two panels, and bad input.
. "${TOP_SRCDIR:?}/tests/lib.sh"

if ! command -v xmllint >/dev/null; then
	echo "plot.sh: needs xmllint (package libxml2-utils)" >&2
	exit 1
fi

"$MAKE_TAKES" follower 25 41 "$TMP/beh.take" || exit 1
"$MAKE_TAKES" path 12 42 "$TMP/in.take" || exit 1
rows() { grep -v '^#' "$1" | tail -n +2 | wc -l; }
n_beh=$(rows "$TMP/beh.take")
n_in=$(rows "$TMP/in.take")

# xp FILE XPATH: the XPath's value in FILE (SVG is namespaced: local-name).
xp() {
	xmllint --xpath "$2" "$1" 2>/dev/null
}
# el NAME: an XPath step for SVG element NAME.
el() {
	echo "*[local-name()='$1']"
}
# points FILE N: the points of the N-th polyline, one "x y" a line.
points() {
	xp "$1" "string((//$(el polyline))[$2]/@points)" | tr ' ' '\n' |
	    tr ',' ' '
}
# inside FILE: "ok" if every polyline point of each stage lies in its
# viewBox, else what lies outside.
inside() {
	k=1 bad=
	nst=$(xp "$1" "count(//$(el svg)[@class='stage'])")
	while [ "$k" -le "$nst" ]; do
		stage="(//$(el svg)[@class='stage'])[$k]"
		vb=$(xp "$1" "string($stage/@viewBox)")
		np=$(xp "$1" "count($stage/$(el polyline))")
		j=1
		while [ "$j" -le "$np" ]; do
			bad=$bad$(xp "$1" "string(($stage/$(el polyline))[$j]/@points)" |
			    tr ' ' '\n' | tr ',' ' ' | awk -v vb="$vb" '
			    BEGIN { split(vb, b, " ") }
			    $1 < b[1] || $2 < b[2] || $1 > b[1] + b[3] ||
			    $2 > b[2] + b[4] { print " " $0; exit }')
			j=$((j + 1))
		done
		k=$((k + 1))
	done
	echo "${bad:-ok}"
}

begin plot-writes-well-formed-svg
run "$PM" plot "$TMP/beh.take" -o "$TMP/beh.svg"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ -s "$TMP/out" ] || [ -s "$TMP/err" ]; then fail "wrote beside -o"
elif ! xmllint --noout "$TMP/beh.svg" 2>"$TMP/lint"; then
	fail "not well-formed: $(head -n 2 "$TMP/lint")"
elif [ "$(xp "$TMP/beh.svg" "name(/*)")" != svg ]; then fail "root not svg"
else ok; fi

begin plot-stdout-equals-file
run "$PM" plot "$TMP/beh.take"
cmp -s "$TMP/out" "$TMP/beh.svg" && ok || fail "stdout differs from -o"

begin plot-a-point-per-row-on-the-stage
S=$TMP/beh.svg
np=$(xp "$S" "count(//$(el polyline))")
pm=$(points "$S" 1 | wc -l)
pr=$(points "$S" 2 | wc -l)
vb=$(xp "$S" "string(//$(el svg)[@class='stage']/@viewBox)")
where=$(inside "$S")
# The stage is 100 x 60 units: 800 x 480 pixels.
if [ "$np" != 2 ]; then fail "$np polylines, want 2"
elif [ "$pm" != "$n_beh" ] || [ "$pr" != "$n_beh" ]; then
	fail "points main $pm, reactor $pr; rows $n_beh"
elif [ "$vb" != "0 0 800.00 480.00" ]; then fail "stage viewBox '$vb'"
elif [ "$where" != ok ]; then fail "outside the stage:$where"
else ok; fi

begin plot-points-are-the-take-rows
# Row 1's main pose, flipped to SVG's y down at 8 pixels a unit.
want=$(grep -v '^#' "$TMP/beh.take" | sed -n 2p |
    awk -F, '{ printf "%.2f %.2f\n", $2 * 8, (60 - $3) * 8 }')
last=$(grep -v '^#' "$TMP/beh.take" | tail -n 1 |
    awk -F, '{ printf "%.2f %.2f\n", $5 * 8, (60 - $6) * 8 }')
got=$(points "$S" 1 | head -n 1)
got_last=$(points "$S" 2 | tail -n 1)
[ "$got" = "$want" ] && [ "$got_last" = "$last" ] && ok ||
    fail "first main '$got' want '$want'; last reactor '$got_last' want '$last'"

begin plot-ticks-and-marks-as-often-as-asked
# 25 s at 40 Hz: a tick a second (rows 0, 40, ... 960: 25 each), a mark
# every 10 s (0, 10, 20 s: 3 each); with --ticks 0.5 --marks 5, 50 and 5.
t1=$(xp "$S" "count(//$(el g)[@class='ticks main']/$(el line))")
t2=$(xp "$S" "count(//$(el g)[@class='ticks reactor']/$(el line))")
m1=$(xp "$S" "count(//$(el g)[@class='marks main']/$(el circle))")
labels=$(xp "$S" "//$(el g)[@class='marks main']/$(el text)/text()" |
    tr '\n' '|')
"$PM" plot --ticks 0.5 --marks 5 "$TMP/beh.take" >"$TMP/fine.svg"
t3=$(xp "$TMP/fine.svg" "count(//$(el g)[@class='ticks reactor']/$(el line))")
m3=$(xp "$TMP/fine.svg" "count(//$(el g)[@class='marks reactor']/$(el text))")
if [ "$t1" != 25 ] || [ "$t2" != 25 ]; then fail "ticks $t1, $t2; want 25"
elif [ "$m1" != 3 ] || [ "$labels" != "0 s|10 s|20 s|" ]; then
	fail "marks $m1 '$labels'"
elif [ "$t3" != 50 ] || [ "$m3" != 5 ]; then fail "fine: ticks $t3 marks $m3"
else ok; fi

begin plot-tick-points-the-look-direction
# A take whose main looks straight up the stage (dir pi/2): each tick
# goes from the character 18 pixels up the page, x unchanged.
{
	printf '# puppetmaster take v1\n# rate: 40\n# stage: 100 60\n'
	printf 't,main_x,main_y,main_dir\n'
	awk 'BEGIN { for (i = 0; i < 80; i++)
	    printf "%.3f,%.4f,30,1.5707963\n", i / 40, 10 + i * 0.1 }'
} >"$TMP/up.take"
"$PM" plot "$TMP/up.take" >"$TMP/up.svg"
tick="(//$(el g)[@class='ticks main']/$(el line))[2]"
dx=$(xp "$TMP/up.svg" "number($tick/@x2) - number($tick/@x1)")
dy=$(xp "$TMP/up.svg" "number($tick/@y2) - number($tick/@y1)")
x1=$(xp "$TMP/up.svg" "string($tick/@x1)")
[ "$dx" = 0 ] && [ "$dy" = -18 ] && [ "$x1" = "112.00" ] && ok ||
    fail "tick at $x1 goes $dx, $dy"

# Look ticks that stand out on any path: longer and thicker than the
# paths' 1.5 pixels, over a white halo, one a tick.
begin plot-ticks-legible
w=$(xp "$S" "number(//$(el g)[@class='ticks main']/@stroke-width)")
hw=$(xp "$S" "number(//$(el g)[@class='tick-halos main']/@stroke-width)")
hc=$(xp "$S" "string(//$(el g)[@class='tick-halos main']/@stroke)")
nh=$(xp "$S" "count(//$(el g)[@class='tick-halos main']/$(el line))")
if ! awk -v w="$w" -v h="$hw" 'BEGIN { exit !(w >= 2 && h > w) }'; then
	fail "tick width '$w', halo '$hw'"
elif [ "$hc" != white ] || [ "$nh" != 25 ]; then fail "halo $hc, $nh lines"
else ok; fi

# Each path's start is a ring on its first point, and the legend says so.
begin plot-start-of-each-path-marked
bad=
for f in "$S" "$TMP/syn.svg"; do
	[ -f "$f" ] || "$PM" plot --synth "$TMP/beh.take" -o "$f" "$TMP/in.take"
	nst=$(xp "$f" "count(//$(el svg)[@class='stage'])")
	k=1
	while [ "$k" -le "$nst" ]; do
		stage="(//$(el svg)[@class='stage'])[$k]"
		np=$(xp "$f" "count($stage/$(el polyline))")
		j=1
		while [ "$j" -le "$np" ]; do
			first=$(xp "$f" "string(($stage/$(el polyline))[$j]/@points)" |
			    cut -d' ' -f1)
			ring="($stage/$(el circle)[starts-with(@class,'start')])[$j]"
			at=$(xp "$f" "concat($ring/@cx, ',', $ring/@cy)")
			[ "$at" = "$first" ] || bad="$bad [$f $k/$j: ring '$at', path '$first']"
			j=$((j + 1))
		done
		k=$((k + 1))
	done
	xp "$f" "//$(el g)[@class='legend']/$(el text)/text()" |
	    grep -qx 'start of each path' || bad="$bad [$f: no legend]"
done
[ -z "$bad" ] && ok || fail "$bad"

# labels_clear FILE: "ok" if no path's point lies under a time label (its
# text's box: 6 pixels a character, 8 above the baseline and 2 below),
# else the first label that hides one.
labels_clear() {
	nst=$(xp "$1" "count(//$(el svg)[@class='stage'])")
	k=1 hidden=
	while [ "$k" -le "$nst" ] && [ -z "$hidden" ]; do
		stage="(//$(el svg)[@class='stage'])[$k]"
		np=$(xp "$1" "count($stage/$(el polyline))")
		nl=$(xp "$1" "count($stage//$(el text)[@class='time'])")
		: >"$TMP/ink"
		j=1
		while [ "$j" -le "$np" ]; do
			xp "$1" "string(($stage/$(el polyline))[$j]/@points)" |
			    tr ' ' '\n' | tr ',' ' ' >>"$TMP/ink"
			j=$((j + 1))
		done
		j=1
		while [ "$j" -le "$nl" ]; do
			lab="($stage//$(el text)[@class='time'])[$j]"
			hidden=$(awk -v x="$(xp "$1" "number($lab/@x)")" \
			    -v y="$(xp "$1" "number($lab/@y)")" \
			    -v t="$(xp "$1" "string($lab)")" '
			    $1 >= x && $1 <= x + 6 * length(t) &&
			    $2 >= y - 8 && $2 <= y + 2 {
				printf "stage %s: \"%s\" at %s,%s hides %s,%s",
				    k, t, x, y, $1, $2; exit
			    }' k="$k" "$TMP/ink")
			[ -n "$hidden" ] && break
			j=$((j + 1))
		done
		k=$((k + 1))
	done
	echo "${hidden:-ok}"
}

# The time labels lie where no path is: on the bundled stalker, whose
# paths cross often, and on a synthesised run beside its training.
begin plot-time-labels-clear-of-the-paths
"$PM" plot "$TOP_SRCDIR/data/stalker.take" >"$TMP/stalker.svg"
"$PM" plot --synth "$TOP_SRCDIR/data/stalker.take" \
    "$TOP_SRCDIR/data/walk.take" >"$TMP/walk.svg"
a=$(labels_clear "$TMP/stalker.svg")
b=$(labels_clear "$TMP/walk.svg")
n=$(xp "$TMP/walk.svg" "count(//$(el text)[@class='time'])")
if [ "$a" != ok ] || [ "$b" != ok ]; then fail "stalker: $a; walk: $b"
elif [ "$n" -lt 10 ]; then fail "only $n time labels"
else ok; fi

begin plot-legend-names-the-characters
legend=$(xp "$S" "//$(el g)[@class='legend']/$(el text)/text()")
echo "$legend" | grep -qx 'main character' &&
    echo "$legend" | grep -qx 'reactor' &&
    echo "$legend" | grep -q 'look direction every 1 s' &&
    echo "$legend" | grep -q 'every 10 s' && ok || fail "legend: $legend"

begin plot-input-only-has-one-path
"$PM" plot "$TMP/in.take" >"$TMP/in.svg"
np=$(xp "$TMP/in.svg" "count(//$(el polyline))")
legend=$(xp "$TMP/in.svg" "//$(el g)[@class='legend']/$(el text)/text()")
[ "$np" = 1 ] && ! echo "$legend" | grep -qx reactor && ok ||
    fail "$np polylines; legend $legend"

begin plot-synth-several-reactors
# Each further --synth is one more reactor in the synthesised run.
"$MAKE_TAKES" follower 12 43 "$TMP/b2.take" || exit 1
run "$PM" plot --synth "$TMP/beh.take" --synth "$TMP/b2.take" \
    --synth "$TMP/b2.take" "$TMP/in.take"
cp "$TMP/out" "$TMP/crowd.svg"
stage2="(//$(el svg)[@class='stage'])[2]"
np=$(xp "$TMP/crowd.svg" "count($stage2/$(el polyline)[contains(@class,'extra')])")
pe=$(xp "$TMP/crowd.svg" "string(($stage2/$(el polyline)[contains(@class,'extra')])[2]/@points)" |
    tr ' ' '\n' | wc -l)
legend=$(xp "$TMP/crowd.svg" "//$(el g)[@class='legend']/$(el text)/text()")
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! xmllint --noout "$TMP/crowd.svg"; then fail "not well-formed"
elif [ "$np" != 2 ] || [ "$pe" != "$n_in" ]; then
	fail "$np extra paths, $pe points"
elif ! echo "$legend" | grep -qx 'reactor 2, synthesised' ||
    ! echo "$legend" | grep -qx 'reactor 3, synthesised'; then
	fail "legend: $legend"
elif [ "$(inside "$TMP/crowd.svg")" != ok ]; then fail "outside the stage"
else ok; fi

begin plot-synth-beside-its-training
run "$PM" plot --synth "$TMP/beh.take" -o "$TMP/syn.svg" "$TMP/in.take"
"$PM" synth -o "$TMP/syn.take" "$TMP/beh.take" "$TMP/in.take"
S=$TMP/syn.svg
nst=$(xp "$S" "count(//$(el svg)[@class='stage'])")
p1=$(xp "$S" "count((//$(el svg)[@class='stage'])[1]/$(el polyline))")
syn="(//$(el svg)[@class='stage'])[2]/$(el polyline)[@class='path reactor synthesised']"
ps=$(xp "$S" "string($syn/@points)" | tr ' ' '\n' | wc -l)
first=$(xp "$S" "string($syn/@points)" | cut -d' ' -f1)
want=$(grep -v '^#' "$TMP/syn.take" | sed -n 2p |
    awk -F, '{ printf "%.2f,%.2f\n", $5 * 8, (60 - $6) * 8 }')
x2=$(xp "$S" "number((//$(el svg)[@class='stage'])[2]/@x)")
legend=$(xp "$S" "//$(el g)[@class='legend']/$(el text)/text()")
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! xmllint --noout "$S"; then fail "not well-formed"
elif [ "$nst" != 2 ] || [ "$p1" != 2 ]; then fail "$nst stages, $p1 paths"
elif [ "$ps" != "$n_in" ]; then fail "synthesised $ps points, input $n_in"
elif [ "$first" != "$want" ]; then fail "synthesised '$first' != synth '$want'"
elif [ "$x2" != 840 ]; then fail "second stage at x $x2, not beside"
elif ! echo "$legend" | grep -qx 'reactor, synthesised' ||
    ! echo "$legend" | grep -qx 'reactor, demonstrated'; then
	fail "legend: $legend"
elif [ "$(inside "$S")" != ok ]; then fail "outside: $(inside "$S")"
else ok; fi

begin plot-names-are-escaped
# A name with markup and a byte that is not UTF-8 still makes valid XML.
{
	printf '# puppetmaster take v1\n# name: a<b> & "c" \351\n'
	grep -v '^#' "$TMP/in.take"
} >"$TMP/odd&name.take"
run "$PM" plot "$TMP/odd&name.take"
head=$(xp "$TMP/out" "string(//$(el text)[@class='heading'])")
case $head in
*'a<b> & "c" ?') ok ;;
*) fail "rc $rc, heading '$head'" ;;
esac

begin plot-long-take-thinned
"$MAKE_TAKES" path 560 44 "$TMP/long.take" || exit 1
"$PM" plot "$TMP/long.take" >"$TMP/long.svg"
np=$(points "$TMP/long.svg" 1 | wc -l)
last=$(points "$TMP/long.svg" 1 | tail -n 1)
want=$(tail -n 1 "$TMP/long.take" |
    awk -F, '{ printf "%.2f %.2f\n", $2 * 8, (60 - $3) * 8 }')
[ "$np" -le 20000 ] && [ "$np" -ge 10000 ] && [ "$last" = "$want" ] && ok ||
    fail "$np points, last '$last' want '$want'"

begin plot-bad-input-one-line-exit-1
bad=
printf 'not a take\n' >"$TMP/bad.take"
for args in "$TMP/missing.take" "$TMP/bad.take" \
    "-o $TMP/no/such/dir/x.svg $TMP/beh.take" \
    "--synth $TMP/in.take $TMP/in.take" \
    "--synth $TMP/missing.take $TMP/in.take"; do
	# shellcheck disable=SC2086
	run "$PM" plot $args
	if [ $rc -ne 1 ] || [ "$(wc -l <"$TMP/err")" -ne 1 ] ||
	    [ -s "$TMP/out" ]; then
		bad="$bad [$args: rc $rc, $(wc -l <"$TMP/err") lines]"
	fi
done
[ -z "$bad" ] && ok || fail "$bad"

begin plot-missing-directory-named
run "$PM" plot -o "$TMP/no/such/dir/x.svg" "$TMP/beh.take"
grep -q "no/such/dir/x.svg" "$TMP/err" && [ ! -e "$TMP/no" ] && ok ||
    fail "$(cat "$TMP/err")"

# SVG 1.1 as its DTD has it (Debian: w3c-sgml-lib, which CI installs),
# with a title naming what each panel shows.
begin plot-valid-svg-1.1-with-title
dtd=/usr/share/xml/w3c-sgml-lib/schema/dtd/REC-SVG11-20110816/svg11.dtd
"$PM" plot -o "$TMP/v1.svg" "$TMP/beh.take" 2>"$TMP/err" &&
"$PM" plot --synth "$TMP/beh.take" -o "$TMP/v2.svg" "$TMP/in.take" \
    2>>"$TMP/err"
rc=$?
title=$(xp "$TMP/v2.svg" "string(/$(el svg)/$(el title))")
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ ! -f "$dtd" ]; then
	echo "[  SKIPPED ] $case_name: no $dtd (apt-get install w3c-sgml-lib)"
elif ! xmllint --noout --nonet --dtdvalid "$dtd" "$TMP/v1.svg" \
    "$TMP/v2.svg" 2>"$TMP/valid"; then
	fail "not SVG 1.1: $(head -n 3 "$TMP/valid")"
elif [ "$title" != "demonstrated: $TMP/beh.take; synthesised along $TMP/in.take" ]
then fail "title '$title'"
else ok; fi

begin plot-usage-errors-exit-2
bad=
for args in "" "a b" "--bogus $TMP/beh.take" "--ticks 0 $TMP/beh.take" \
    "--marks x $TMP/beh.take" "-o"; do
	# shellcheck disable=SC2086
	run "$PM" plot $args
	[ $rc -eq 2 ] && [ -s "$TMP/err" ] || bad="$bad [$args: rc $rc]"
done
[ -z "$bad" ] && ok || fail "$bad"

finish
