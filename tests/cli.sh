#!/bin/sh
# SPDX-License-Identifier: ISC
# The command line: options, exit statuses, synth's output and start pose.
. "${TOP_SRCDIR:?}/tests/lib.sh"

"$MAKE_TAKES" follower 30 11 "$TMP/beh.take" || exit 1
"$MAKE_TAKES" follower 20 12 "$TMP/other.take" || exit 1
input_of "$TMP/other.take" "$TMP/in.take"

begin help
run "$PM" --help
[ $rc -eq 0 ] && grep -q 'synth' "$TMP/out" && grep -q 'info' "$TMP/out" \
    && ok || fail "--help: rc $rc"

begin version
run "$PM" --version
[ $rc -eq 0 ] && grep -q '^puppetmaster [0-9]' "$TMP/out" && ok ||
    fail "--version: rc $rc, '$(cat "$TMP/out")'"

# The licence as GNU programs print it, the holder as COPYING names it.
begin version-names-the-licence
run "$PM" --version
holder=$(sed -n 's/^Copyright (c) [0-9]* //p' "$TOP_SRCDIR/COPYING")
if [ $rc -ne 0 ]; then fail "rc $rc"
elif ! sed -n 2p "$TMP/out" | grep -qF "Copyright (c) 2026 $holder."; then
	fail "no copyright line naming '$holder': $(sed -n 2p "$TMP/out")"
elif ! grep -q '^License ISC: ' "$TMP/out" ||
    ! grep -q '^There is NO WARRANTY, to the extent permitted by law\.$' \
    "$TMP/out"; then
	fail "no licence lines: $(cat "$TMP/out")"
else ok; fi

# --help and --version anywhere, for the interface and each command.
begin help-anywhere
bad=
for args in "--ascii --help" "--headless -h" "--version --ascii" \
    "synth --help" "synth a b --help" "info -h" "demo --help" \
    "trim x --help" "bench --help" "synth --version"; do
	# shellcheck disable=SC2086
	run "$PM" $args
	case $args in
	*--version*) want='^puppetmaster [0-9]' ;;
	"--"*) want='^Usage: puppetmaster \[OPTIONS\]' ;;
	*) want="^Usage: puppetmaster ${args%% *} " ;;
	esac
	if [ $rc -ne 0 ] || ! grep -q "$want" "$TMP/out" || [ -s "$TMP/err" ]
	then bad="$bad [$args: rc $rc]"; fi
done
[ -z "$bad" ] && ok || fail "$bad"

# The top-level help lists every command, from the same table as dispatch.
begin help-lists-commands
run "$PM" --help
bad=
for c in synth info demo trim bench; do
	grep -q "^  puppetmaster $c " "$TMP/out" || bad="$bad $c"
done
[ -z "$bad" ] && ok || fail "missing:$bad"

begin unknown-command-exit-2
run "$PM" help
if [ $rc -ne 2 ]; then fail "rc $rc"
elif ! grep -q "'help': no such command or file; the commands are: synth, info" \
    "$TMP/err"; then fail "$(cat "$TMP/err")"
else
	run "$PM" --ascii synth a b
	[ $rc -eq 2 ] && grep -q "'synth': a command goes before" "$TMP/err" &&
	    ok || fail "command after an option: rc $rc $(cat "$TMP/err")"
fi

# Without the bundled behaviours (a build run from its own tree before
# make install, or PUPPETMASTER_DATADIR wrong), the commands that start on
# them say so in one line, before any terminal is touched, and give 1.
begin bundled-behaviours-missing-say-how
bad=
mkdir -p "$TMP/nodata"
for args in "" "demo" "bench --quick"; do
	# shellcheck disable=SC2086
	PUPPETMASTER_DATADIR="$TMP/nodata" run "$PM" $args
	if [ $rc -ne 1 ] || [ "$(wc -l <"$TMP/err")" -ne 1 ] ||
	    ! grep -q "nodata/.*\.take: No such file or directory (PUPPETMASTER_DATADIR is set to a folder without the bundled behaviours)$" "$TMP/err"
	then bad="$bad [${args:-interface}: rc $rc $(cat "$TMP/err")]"; fi
done
# The walk alone missing: demo names it.
cp "$TOP_SRCDIR/data/stalker.take" "$TMP/nodata/"
PUPPETMASTER_DATADIR="$TMP/nodata" run "$PM" demo
grep -q "nodata/walk.take: No such" "$TMP/err" ||
    bad="$bad [walk: rc $rc $(cat "$TMP/err")]"
[ -z "$bad" ] && ok || fail "$bad"

# Before make install, a program with a data folder beside it (the
# source tree's ./puppetmaster) plays the bundled behaviours from there.
begin program-finds-the-data-beside-it
if [ "$(head -c 4 "$PM" | tr -d '\177')" != ELF ]; then
	ok # a libtool wrapper or the like: there is no program to copy
else
	mkdir -p "$TMP/tree/data"
	cp "$TOP_SRCDIR/data/stalker.take" "$TOP_SRCDIR/data/walk.take" \
	    "$TMP/tree/data/"
	cp "$PM" "$TMP/tree/puppetmaster"
	run env -u PUPPETMASTER_DATADIR "$TMP/tree/puppetmaster" demo
	[ $rc -eq 0 ] && grep -q "matches:" "$TMP/out" && ok ||
	    fail "rc $rc $(cat "$TMP/err")"
fi

# A missing take file (a path) is still bad input, not a usage error.
# Said before anything about the takes folder: a buildd has no home.
begin missing-behaviour-file-exit-1
run env -u XDG_DATA_HOME HOME="$TMP/nohome" "$PM" "$TMP/none.take"
[ $rc -eq 1 ] && grep -q 'none.take' "$TMP/err" && ok ||
    fail "rc $rc: $(cat "$TMP/err")"

# GNU style: options after the operands, and -- ends the options.
begin options-after-operands
run "$PM" synth --trace "$TMP/beh.take" "$TMP/in.take"
cp "$TMP/out" "$TMP/trace-first"
run "$PM" synth "$TMP/beh.take" "$TMP/in.take" --trace
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! cmp -s "$TMP/out" "$TMP/trace-first"; then fail "output differs"
elif ! grep -q '^t,.*,source,mode$' "$TMP/out"; then fail "no trace columns"
else ok; fi

begin double-dash-ends-options
cp "$TMP/in.take" "$TMP/-dash.take"
(cd "$TMP" && "$PM" info -- -dash.take) >"$TMP/out" 2>"$TMP/err"
rc=$?
[ $rc -eq 0 ] && grep -q '^file: *-dash.take$' "$TMP/out" && ok ||
    fail "rc $rc: $(cat "$TMP/err")"

begin options-diagnosed
bad=
for args in "synth -o" "synth --trace=1 a b" "trim --idle" "synth -x a b" \
    "bench x y"; do
	# shellcheck disable=SC2086
	run "$PM" $args
	[ $rc -eq 2 ] && grep -q "Try 'puppetmaster ${args%% *} --help'" \
	    "$TMP/err" || bad="$bad [$args: rc $rc $(head -n 1 "$TMP/err")]"
done
[ -z "$bad" ] && ok || fail "$bad"

# Output that cannot be written is a failure: a full device, made here.
begin stdout-write-error-exit-1
if mknod "$TMP/full" c 1 7 2>"$TMP/err"; then
	bad=
	# Every command's --help (the list read off the top-level --help,
	# so a new command is tried too), and each that writes a result.
	helps=$("$PM" --help | sed -n 's/^  puppetmaster \([a-z]*\) .*/\1 --help/p' |
	    tr '\n' ',')
	IFS_was=$IFS
	IFS=,
	# shellcheck disable=SC2086
	set -- $helps
	IFS=$IFS_was
	[ $# -ge 6 ] || bad="$bad [only $# commands in --help]"
	for args in "$@" "--help" "--version" "--list-inputs" \
	    "info $TMP/in.take" "demo" "synth $TMP/beh.take $TMP/in.take" \
	    "trim $TMP/in.take" "plot $TMP/in.take"; do
		# shellcheck disable=SC2086
		"$PM" $args >"$TMP/full" 2>"$TMP/err"
		rc=$?
		[ $rc -eq 1 ] && grep -q 'No space left' "$TMP/err" ||
		    bad="$bad [$args: rc $rc]"
	done
	[ -z "$bad" ] && ok || fail "$bad"
else fail "mknod: $(cat "$TMP/err")"; fi

begin usage-errors-exit-2
bad=
for args in "--frobnicate" "synth" "synth $TMP/beh.take" \
    "synth --bogus $TMP/beh.take $TMP/in.take" \
    "synth --start 1,2 $TMP/beh.take $TMP/in.take" \
    "synth --start 1,2,x $TMP/beh.take $TMP/in.take" \
    "synth -o" "info" "info a b" "info --bogus" "demo a b"; do
	# shellcheck disable=SC2086
	run "$PM" $args
	if [ $rc -ne 2 ] || [ ! -s "$TMP/err" ]; then
		bad="$bad [$args: rc $rc]"
	fi
done
[ -z "$bad" ] && ok || fail "not exit 2 with a message:$bad"

begin synth-writes-every-input-row
run "$PM" synth -o "$TMP/out.take" "$TMP/beh.take" "$TMP/in.take"
rows_in=$(grep -vc '^#' "$TMP/in.take")
rows_out=$(grep -vc '^#' "$TMP/out.take")
header=$(grep -v '^#' "$TMP/out.take" | head -n 1)
t_in=$(grep -v '^#' "$TMP/in.take" | cut -d, -f1-4 | md5sum)
t_out=$(grep -v '^#' "$TMP/out.take" | cut -d, -f1-4 | md5sum)
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ "$rows_in" != "$rows_out" ]; then fail "rows $rows_in in, $rows_out out"
elif [ "$header" != "t,main_x,main_y,main_dir,reactor_x,reactor_y,reactor_dir" ]
then fail "header '$header'"
elif [ "$t_in" != "$t_out" ]; then fail "main columns changed"
elif [ -s "$TMP/out" ]; then fail "wrote to stdout with -o"
else ok; fi

begin synth-stdout-equals-file
run "$PM" synth "$TMP/beh.take" "$TMP/in.take"
cmp -s "$TMP/out" "$TMP/out.take" && ok || fail "stdout differs from -o file"

begin output-reads-back-as-take
run "$PM" info "$TMP/out.take"
[ $rc -eq 0 ] && grep -q 'behaviour' "$TMP/out" && ok ||
    fail "info on output: rc $rc $(cat "$TMP/err")"

begin trace-columns
run "$PM" synth --trace "$TMP/beh.take" "$TMP/in.take"
h=$(grep -v '^#' "$TMP/out" | head -n 1)
modes=$(grep -v '^#' "$TMP/out" | tail -n +2 | awk -F, '{ print $9 }' |
    sort | uniq -c | awk '{ print $2 }' | tr '\n' ' ')
first=$(grep -v '^#' "$TMP/out" | sed -n 2p | cut -d, -f8,9)
srcs_ok=$(grep -v '^#' "$TMP/out" | tail -n +3 | awk -F, -v n=1200 \
    '$8 < 1 || $8 >= n { bad++ } END { print bad + 0 }')
if [ "$h" != "t,main_x,main_y,main_dir,reactor_x,reactor_y,reactor_dir,source,mode" ]
then fail "header '$h'"
elif [ "$first" != "-1,start" ]; then fail "first row '$first'"
elif [ "$modes" != "coherence situation start " ]; then fail "modes '$modes'"
elif [ "$srcs_ok" != 0 ]; then fail "$srcs_ok source rows out of range"
else ok; fi

begin start-option
run "$PM" synth --start 10,20,1.5 "$TMP/beh.take" "$TMP/in.take"
r0=$(grep -v '^#' "$TMP/out" | sed -n 2p | cut -d, -f5-7)
[ "$r0" = "10.0000,20.0000,1.50000" ] && ok || fail "first reactor pose '$r0'"

# A start far from the training's first pose: the reactor eases in,
# never faster than the demonstrator's top speed nor turning faster than
# its top turn, over the first two seconds (it used to cross 3.4 units,
# 137 units/s, on its first step).
begin start-far-eases-in
# top TAKE [SECONDS]: the reactor's top speed (units/s) and top turn
# (rad/s) over the take's rows (its first SECONDS only if given).
top() {
	grep -v '^#' "$1" | awk -F, -v until="${2:-1e9}" '
	$1 == "t" { next }
	$1 > until { exit }
	n++ > 0 {
		v = sqrt(($5 - x) ^ 2 + ($6 - y) ^ 2) / ($1 - t)
		d = $7 - dir
		while (d > 3.14159265) d -= 6.28318531
		while (d < -3.14159265) d += 6.28318531
		w = (d < 0 ? -d : d) / ($1 - t)
		if (v > sv) sv = v
		if (w > sw) sw = w
	}
	{ t = $1; x = $5; y = $6; dir = $7 }
	END { printf "%.2f %.2f\n", sv, sw }'
}
run "$PM" synth --start 5,55,-1.57 "$TOP_SRCDIR/data/stalker.take" \
    "$TOP_SRCDIR/data/walk.take"
demo=$(top "$TOP_SRCDIR/data/stalker.take")
got=$(top "$TMP/out" 2)
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif echo "$got $demo" | awk '{ exit !($1 > $3 || $2 > $4) }'; then
	fail "first 2 s: speed, turn $got; the demonstration's top $demo"
else ok; fi

# Without --start: the training's first relative pose, on the input's
# first main pose (the same pose if both start alike).
begin default-start-relative-to-training
awk -F, 'BEGIN { OFS = "," } /^#/ { print; next }
    NR > 0 && $1 != "t" { $2 += 5; $3 -= 4 } { print }' "$TMP/beh.take" \
    >"$TMP/shifted.take"
input_of "$TMP/shifted.take" "$TMP/shifted-in.take"
run "$PM" synth "$TMP/beh.take" "$TMP/shifted-in.take"
want=$(grep -v '^#' "$TMP/beh.take" | sed -n 2p |
    awk -F, '{ printf "%.4f,%.4f", $5 + 5, $6 - 4 }')
got=$(grep -v '^#' "$TMP/out" | sed -n 2p | cut -d, -f5,6)
[ "$got" = "$want" ] && ok || fail "start '$got', want '$want'"

begin info-summary
run "$PM" info "$TMP/beh.take"
if [ $rc -ne 0 ]; then fail "rc $rc"
elif ! grep -q '^rows: *1200$' "$TMP/out"; then fail "rows: $(cat "$TMP/out")"
elif ! grep -q '^duration: *30.000 s' "$TMP/out"; then fail "duration"
elif ! grep -q '^rate: *40 Hz' "$TMP/out"; then fail "rate"
elif ! grep -q '^stage: *100 x 60' "$TMP/out"; then fail "stage"
elif ! grep -q '^name: *follower' "$TMP/out"; then fail "name"
elif ! grep -q '^main: *speed mean' "$TMP/out"; then fail "speeds"
elif ! grep -q '^look: *relative to the main character' \
    "$TMP/out"; then fail "a follower's look: $(grep '^look' "$TMP/out")"
elif ! grep '^placing:' "$TMP/out" | awk '{ exit !($2 >= 0.8) }'; then
	fail "a follower's targets follow the turns: $(grep '^placing' "$TMP/out")"
elif ! grep '^reaction:' "$TMP/out" | awk '{ exit !($2 >= 0 &&
    $2 <= 0.25 && / s late, learnt: the demonstrator answered in /) }'; then
	fail "a follower's reaction: $(grep '^reaction' "$TMP/out")"
else ok; fi

# info says what the behaviour does in the line the interface's first
# screen shows (puppetmaster(1)'s example), naming a nameless take by
# its file.
begin info-says-what-it-does
run "$PM" info "$TOP_SRCDIR/data/stalker.take"
grep -v '^# name:' "$TOP_SRCDIR/data/stalker.take" >"$TMP/nameless.take"
"$PM" info "$TMP/nameless.take" >"$TMP/nameless.out" 2>&1
want='stalker: 8 units behind you, facing you, stays when you stop'
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -qxF "does:      $want" "$TMP/out"; then
	fail "no 'does:      $want' in: $(head -9 "$TMP/out")"
elif ! grep -qxF "does:      nameless: ${want#stalker: }" "$TMP/nameless.out"
then fail "a nameless take: $(grep '^does' "$TMP/nameless.out")"
elif ! grep -qF "\"$want\"" "$TOP_SRCDIR/man/puppetmaster.1.in"; then
	fail "puppetmaster(1) shows another line"
else ok; fi

# A reaction set in the take is played as set, and info says so.
begin info-reaction-as-set
sed '4a\
# param: reaction 0.2' "$TMP/beh.take" >"$TMP/late.take"
run "$PM" info "$TMP/late.take"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '^reaction: *0.2 s late, as set$' "$TMP/out"; then
	fail "$(grep '^reaction' "$TMP/out")"
else ok; fi

# The same world in units 64 times smaller (centimetres for metres):
# the stalker learns its units from the main character's pace and keeps
# as near as before; with its units as given (units 1) it trails.
begin units-learnt-from-the-pace
scaled() { # FACTOR WITH_REACTOR < TAKE > TAKE
	awk -F, -v f="$1" -v r="$2" 'BEGIN { OFS = "," }
	    /^[0-9]/ { $2 *= f; $3 *= f; if (r) { $5 *= f; $6 *= f } }
	    /^# stage:/ { $0 = "# stage: " 100 * f " " 60 * f } { print }'
}
apart() { # TAKE FACTOR: the mean distance, in units of the factor
	awk -F, -v f="$2" '/^[0-9]/ { dx = $2 - $5; dy = $3 - $6
	    s += sqrt(dx * dx + dy * dy) / f; n++ }
	    END { printf "%.2f\n", s / n }' "$1"
}
D=$TOP_SRCDIR/data
scaled 64 1 <"$D/stalker.take" >"$TMP/s64.take"
scaled 64 0 <"$D/walk.take" >"$TMP/w64.take"
sed '4a\
# param: units 1' "$TMP/s64.take" >"$TMP/s64-given.take"
"$PM" synth -o "$TMP/o1.take" "$D/stalker.take" "$D/walk.take" &&
"$PM" synth -o "$TMP/o64.take" "$TMP/s64.take" "$TMP/w64.take" &&
"$PM" synth -o "$TMP/o64g.take" "$TMP/s64-given.take" "$TMP/w64.take" ||
    fail "synth"
run "$PM" info "$TMP/s64.take"
d1=$(apart "$TMP/o1.take" 1)
d64=$(apart "$TMP/o64.take" 64)
dg=$(apart "$TMP/o64g.take" 64)
if ! grep -q '^units: *4[0-9.]* world units to the engine.s, from the main.s pace$' "$TMP/out"; then
	fail "info: $(grep '^units' "$TMP/out")"
elif ! "$PM" info "$D/stalker.take" | grep -q '^units: *1 world unit to the engine.s, as given'; then
	fail "info of the stalker: $("$PM" info "$D/stalker.take" | grep '^units')"
elif ! awk -v a="$d1" -v b="$d64" -v g="$dg" 'BEGIN {
    exit !(b - a < 0.5 && a - b < 0.5 && g - a > 1) }'; then
	fail "mean distance $d1, in units 64 times smaller $d64, units as given $dg"
else ok; fi

# How the engine takes the look: a circler looks where it goes.
begin info-look-where-it-goes
"$MAKE_TAKES" circler 30 31 "$TMP/circ-info.take" || exit 1
run "$PM" info "$TMP/circ-info.take"
[ $rc -eq 0 ] && grep -q '^look: *relative to its own heading' "$TMP/out" &&
    grep '^placing:' "$TMP/out" | awk '{ exit !($2 <= 0.3) }' &&
    ok || fail "rc $rc: $(grep '^look\|^placing' "$TMP/out")"

# What the reactor does while the user stands, and whether the take
# showed it: a take whose stands are all short says it is a guess; one
# with a 5 s stand (make-takes -s) does not, and a circler shown it
# moves on.
begin info-standing
"$MAKE_TAKES" -s 5 follower 30 31 "$TMP/stand.take" || exit 1
"$MAKE_TAKES" -s 5 circler 30 31 "$TMP/circ-stand.take" || exit 1
# Wide, so the line is not wrapped at 80 columns.
run env COLUMNS=200 "$PM" info "$TMP/beh.take"
cp "$TMP/out" "$TMP/short"
run env COLUMNS=200 "$PM" info "$TMP/stand.take"
cp "$TMP/out" "$TMP/long"
run env COLUMNS=200 "$PM" info "$TMP/circ-stand.take"
if [ $rc -ne 0 ]; then fail "rc $rc"
elif ! grep -q '^standing: *holds its place while the main character stands (its longest stand 5.0 s)$' \
    "$TMP/long"; then fail "follower: $(grep -A1 '^standing' "$TMP/long")"
elif grep -q 'a guess' "$TMP/long"; then fail "a 5 s stand called a guess"
elif ! grep -A1 '^standing:' "$TMP/short" | grep -q '^  *a guess: show a stand of a few seconds'
then fail "short stands: $(grep -A1 '^standing' "$TMP/short")"
elif ! grep -q '^standing: *moves on while' "$TMP/out"; then
	fail "circler: $(grep '^standing' "$TMP/out")"
else ok; fi

begin not-a-behaviour
run "$PM" synth "$TMP/in.take" "$TMP/in.take"
[ $rc -eq 1 ] && grep -q "in.take: not a behaviour" "$TMP/err" && ok ||
    fail "rc $rc: $(cat "$TMP/err")"

begin behaviour-shorter-than-window
head -n 45 "$TMP/beh.take" >"$TMP/short.take"
run "$PM" synth "$TMP/short.take" "$TMP/in.take"
[ $rc -eq 1 ] && grep -q "short.take: behaviour has 40 rows, needs at least 41" \
    "$TMP/err" && ok || fail "rc $rc: $(cat "$TMP/err")"

begin rates-must-agree
sed 's/^# rate: 40$/# rate: 20/' "$TMP/in.take" |
    awk -F, 'BEGIN { OFS = "," } /^#/ || $1 == "t" { print; next }
    { $1 = sprintf("%.3f", $1 * 2); print }' >"$TMP/in20.take"
run "$PM" synth "$TMP/beh.take" "$TMP/in20.take"
[ $rc -eq 1 ] && grep -q "in20.take: rate 20 Hz differs" "$TMP/err" && ok ||
    fail "rc $rc: $(cat "$TMP/err")"

begin demo-runs-headless
run "$PM" demo
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q 'headless' "$TMP/out"; then fail "no headless note"
elif ! grep -q 'mean distance' "$TMP/out"; then fail "no summary"
else ok; fi

begin several-reactors
"$MAKE_TAKES" avoider 30 13 "$TMP/avoid.take" || exit 1
"$MAKE_TAKES" circler 30 14 "$TMP/circle.take" || exit 1
run "$PM" synth --reactor "$TMP/avoid.take" --reactor "$TMP/circle.take" \
    "$TMP/beh.take" "$TMP/in.take"
h=$(grep -v '^#' "$TMP/out" | head -n 1)
closest=$(grep -v '^#' "$TMP/out" | tail -n +2 | awk -F, '
    function d(a, b, c, e) { return sqrt((a - c) ^ 2 + (b - e) ^ 2) }
    { m = d($5, $6, $8, $9); if (d($5, $6, $11, $12) < m) m = d($5, $6, $11, $12)
      if (d($8, $9, $11, $12) < m) m = d($8, $9, $11, $12)
      if (NR == 1 || m < min) min = m }
    END { printf "%.3f", min }')
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ "$h" != "t,main_x,main_y,main_dir,reactor_x,reactor_y,reactor_dir,reactor2_x,reactor2_y,reactor2_dir,reactor3_x,reactor3_y,reactor3_dir" ]
then fail "header '$h'"
elif awk -v c="$closest" 'BEGIN { exit !(c < 2.99) }'; then
	fail "reactors $closest apart"
else ok; fi

# The bundled behaviours, each against the bundled walk: the reactor
# answers and stays on the stage (a demonstration shows it no walls).
begin study-behaviours-stay-on-stage
bad=
for b in stalker lover bully friend afraid; do
	run "$PM" synth "$TOP_SRCDIR/data/$b.take" "$TOP_SRCDIR/data/walk.take"
	off=$(grep -v '^#' "$TMP/out" | tail -n +2 | awk -F, \
	    '$5 < 0 || $5 > 100 || $6 < 0 || $6 > 60 { n++ } END { print n + 0 }')
	[ $rc -eq 0 ] && [ "$off" -eq 0 ] || bad="$bad $b(rc $rc, $off off)"
done
[ -z "$bad" ] && ok || fail "$bad"

begin trim-takes-out-pauses
# Freeze both characters for 3 s in the middle of a 10 s take.
"$MAKE_TAKES" follower 10 15 "$TMP/t10.take" || exit 1
awk -F, 'BEGIN { OFS = "," } /^#/ || $1 == "t" { print; next }
    { n++; if (n == 101) for (i = 2; i <= 7; i++) h[i] = $i
      if (n > 100 && n <= 220) for (i = 2; i <= 7; i++) $i = h[i]; print }' \
    "$TMP/t10.take" >"$TMP/paused.take"
cp "$TMP/paused.take" "$TMP/before.take"
run "$PM" trim -o "$TMP/paused.take" "$TMP/paused.take"
rows=$(grep -vc '^#' "$TMP/paused.take")
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '1 idle stretch shortened, 2.75 s taken out' "$TMP/err"; then
	fail "$(cat "$TMP/err")"
elif [ "$rows" -ne 291 ]; then fail "$rows lines"
else
	run "$PM" trim --keep 2 --idle 1 "$TMP/before.take"
	[ $rc -eq 2 ] && ok || fail "--keep over --idle: rc $rc"
fi

begin bench-quick-prints-its-table
run "$PM" bench --quick
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -Eq '^  80 s +3200 +[0-9.]+ us +[0-9.]+ us +[0-9.]+x$' "$TMP/out"
then fail "no 80 s row: $(cat "$TMP/out")"
elif ! grep -Eq '^ +100 +[0-9.]+ ms' "$TMP/out"; then fail "no reactor rows"
else ok; fi

# A reactor walking away at 1 unit/s from a main standing still: the
# distance line climbs from the lowest level to the top, the reactor's
# speed is flat, and the main's is flat at 0.
{
	printf '# puppetmaster take v1\n# rate: 40\n# stage: 100 60\n'
	printf 't,main_x,main_y,main_dir,reactor_x,reactor_y,reactor_dir\n'
	awk 'BEGIN { for (i = 0; i < 2400; i++)
	    printf "%.3f,10,30,0,%.4f,30,0\n", i / 40, 11 + i / 40 }'
} >"$TMP/away.take"
# spark LABEL: the sparkline between the bars on LABEL's line.
spark() {
	sed -n "s/^  $1 *|\(.*\)| .*/\1/p" "$TMP/out"
}

begin info-sparklines-ascii
# Wide enough for all 60 columns.
run env LC_ALL=C COLUMNS=100 "$PM" info "$TMP/away.take"
d=$(spark distance) r=$(spark reactor) m=$(spark main)
climbs=$(printf '%s' "$d" | fold -w 1 | awk '
    BEGIN { lv = ".:-=+*#%@" } { l = index(lv, $0); if (l < p) bad = 1; p = l }
    END { print bad ? "no" : "yes" }')
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ ${#d} -ne 60 ]; then fail "distance line '$d' is ${#d} columns"
elif printf '%s%s%s' "$d" "$r" "$m" | LC_ALL=C grep -q '[^.:=+*#%@-]'; then
	fail "not ASCII levels: '$d' '$r' '$m'"
elif [ "$climbs" != yes ] || [ "${d#.}" = "$d" ] || [ "${d%@}" = "$d" ]; then
	fail "distance does not climb from . to @: '$d'"
elif [ "$r" != "$(printf '%60s' | tr ' ' .)" ]; then fail "reactor '$r'"
elif ! grep -q '^  distance .*| 1\.[0-9]* to 60\.[0-9]* units apart$' \
    "$TMP/out"; then fail "distance range: $(grep distance "$TMP/out")"
elif ! grep -q '^  main .*| 0\.00 to 0\.00 units/s$' "$TMP/out"; then
	fail "main speed: $(grep '^  main' "$TMP/out")"
else ok; fi

begin info-sparklines-utf8-and-ascii-option
run env LC_ALL=C.UTF-8 "$PM" info "$TMP/away.take"
d=$(spark distance)
run env LC_ALL=C.UTF-8 "$PM" info --ascii "$TMP/away.take"
a=$(spark distance)
first=$(printf '%s' "$d" | cut -c1-3) last=$(printf '%s' "$d" | tail -c 3)
if [ "$first" != "$(printf '\342\226\201')" ] ||
    [ "$last" != "$(printf '\342\226\210')" ]; then
	fail "UTF-8 distance line '$d'"
elif [ "${a#.}" = "$a" ] || [ "${a%@}" = "$a" ]; then fail "--ascii '$a'"
else ok; fi

begin info-sparklines-short-input
# Fewer rows than columns: a column a row; an input has only main's line.
{ grep '^#' "$TMP/in.take"; grep -v '^#' "$TMP/in.take" | head -n 21; } \
    >"$TMP/short.take"
run env LC_ALL=C "$PM" info "$TMP/short.take"
m=$(spark main)
[ $rc -eq 0 ] && [ ${#m} -eq 20 ] && [ -z "$(spark distance)" ] && ok ||
    fail "rc $rc, main '$m'; $(cat "$TMP/out" "$TMP/err")"

begin missing-home-not-created
# The interface with a HOME that is not there: one line naming it, and
# no home made (only the takes folder beneath a home that exists).
run env -u XDG_DATA_HOME HOME="$TMP/nohome" "$PM" </dev/null
if [ $rc -ne 1 ] || [ "$(wc -l <"$TMP/err")" -ne 1 ]; then
	fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q "$TMP/nohome (\$HOME): No such file" "$TMP/err"; then
	fail "message: $(cat "$TMP/err")"
elif [ -e "$TMP/nohome" ]; then fail "made the home"
else ok; fi

# The environment of the cases below, whatever the caller's.
ENV="env HOME=$TMP/home XDG_DATA_HOME=$TMP/xdg LC_ALL=C TZ=UTC COLUMNS=80 TERM=dumb"

# bench times a take named (no bundled file needed), as its message
# without the bundled behaviours says it can.
begin bench-names-a-take
mkdir -p "$TMP/nodata"
PUPPETMASTER_DATADIR="$TMP/nodata" run $ENV "$PM" bench --quick "$TMP/beh.take"
if [ $rc -ne 0 ] || ! grep -q '^Cost of one step' "$TMP/out"; then
	fail "rc $rc: $(cat "$TMP/err")"
else
	run $ENV "$PM" bench --help
	grep -q '^Usage: puppetmaster bench \[OPTIONS\] \[BEHAVIOR\]' \
	    "$TMP/out" && ok || fail "usage: $(head -n 1 "$TMP/out")"
fi

# A headless run without --record says what it played and that it kept
# nothing, rather than only a row count.
begin headless-without-record-says-so
run $ENV "$PM" --headless --fast --input "script:$TMP/in.take" \
    --reactor "$TMP/other.take" "$TMP/beh.take"
[ $rc -eq 0 ] && grep -qx 'puppetmaster: 2 reactors played; nothing recorded (--record FILE keeps it)' \
    "$TMP/err" && ok || fail "rc $rc: $(cat "$TMP/err")"

# With --record it says where the run went.
begin headless-record-says-where
run $ENV "$PM" --headless --fast --input "script:$TMP/in.take" \
    --record "$TMP/where.take" "$TMP/beh.take"
[ $rc -eq 0 ] && [ -s "$TMP/where.take" ] &&
    grep -qx "puppetmaster: 1 reactor played; recorded in $TMP/where.take" \
    "$TMP/err" && ok || fail "rc $rc: $(cat "$TMP/err")"

# A folder (or a closed descriptor) for the lines input is no stream of
# lines: said in one line naming it, at start, and the run fails (it
# used to read it as one bad line and an end, and exit 0).
begin headless-lines-from-a-folder
mkdir "$TMP/folder"
bad=
for how in stdin path closed; do
	case $how in
	stdin) run "$PM" --headless --input lines "$TMP/beh.take" \
	    <"$TMP/folder"; want="stdin: Is a directory" ;;
	path) run "$PM" --headless --input "lines:$TMP/folder" \
	    "$TMP/beh.take"; want="$TMP/folder: Is a directory" ;;
	closed) run "$PM" --headless --input lines "$TMP/beh.take" <&-
	    want="stdin: Bad file descriptor" ;;
	esac
	if [ $rc -eq 0 ] || [ "$(wc -l <"$TMP/err")" -ne 1 ] ||
	    ! grep -qxF "puppetmaster: lines: $want" "$TMP/err"; then
		bad="$bad [$how: rc $rc, $(cat "$TMP/err")]"
	fi
done
[ -z "$bad" ] && ok || fail "$bad"

# An input's path (any option) given empty, or --record '', is refused at
# once on one line naming the option, before any behaviour is trained;
# the file "" was tried ("lines: : No such file or directory").
begin empty-path-refused
bad=
for c in "lines:path=|--input lines: path= is empty" \
    "script:file=|--input script: file= is empty" \
    "lines:keep,path=|--input lines: path= is empty"; do
	for mode in --headless --ascii; do
		run "$PM" $mode --input "${c%%|*}" "$TMP/beh.take" </dev/null
		[ $rc -eq 1 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
		    grep -qxF "puppetmaster: ${c#*|}" "$TMP/err" ||
		    bad="$bad [$mode ${c%%|*}: rc $rc: $(cat "$TMP/err")]"
	done
done
run "$PM" --headless --input "script:$TMP/in.take" --record '' "$TMP/beh.take"
[ $rc -eq 1 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
    grep -qxF "puppetmaster: --record: the file name is empty" "$TMP/err" ||
    bad="$bad [--record '': rc $rc: $(cat "$TMP/err")]"
[ -z "$bad" ] && ok || fail "$bad"

# A command's file given empty says so, not ": No such file or directory".
begin empty-file-name-said
bad=
for c in "synth -o '' $TMP/beh.take $TMP/in.take" "info ''" \
    "trim -o '' $TMP/beh.take" "plot -o '' $TMP/beh.take"; do
	eval run "\"\$PM\"" $c
	[ $rc -ne 0 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
	    grep -q "^puppetmaster: '' (an empty file name): " "$TMP/err" ||
	    bad="$bad [$c: rc $rc: $(cat "$TMP/err")]"
done
[ -z "$bad" ] && ok || fail "$bad"

finish
