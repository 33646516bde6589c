#!/bin/sh
# SPDX-License-Identifier: ISC
# The catalogue of ways a user's work was lost or a failure went unsaid
# (issue 32), through the real program without a terminal: each case
# failed on the program before the fix.  The rule it holds: nothing the
# user saved is removed or rewritten without their word, a run that
# writes nothing leaves what was there untouched, and a failure is
# never exit 0.  The interface's cases are in nothing-lost-ui.sh.
. "${TOP_SRCDIR:?}/tests/lib.sh"
export HOME="$TMP/home" XDG_DATA_HOME="$TMP/xdg" LC_ALL=C TZ=UTC
unset TERM COLUMNS
mkdir -p "$HOME"

# --- recording, the take reader, trim, tune and plot ---

# the reader, trim, tune and plot
DATA=${TOP_SRCDIR:?}/data

# lines_of FILE N: FILE holds exactly N lines, or the case fails.
lines_of() {
	[ "$(wc -l <"$1")" -eq "$2" ] && return 0
	fail "$(wc -l <"$1") lines, not $2: $(cat "$1")"
	return 1
}

# A coordinate a float cannot hold would be NaN in the engine: the plot
# of a run synthesised from it wrote -nan into the SVG and exited 0.
begin plot-huge-coordinate-refused
awk -F, 'BEGIN { OFS = "," } NR == 30 { $2 = "3.5e38" } { print }' \
    "$DATA/stalker.take" >"$TMP/huge.take"
run "$PM" plot --synth "$TMP/huge.take" -o "$TMP/huge.svg" "$DATA/walk.take"
if [ $rc -ne 1 ]; then fail "rc $rc"
elif [ -e "$TMP/huge.svg" ]; then fail "an SVG was written"
elif lines_of "$TMP/err" 1; then
	grep -q "huge.take:30:2: main_x: '3.5e38' is beyond the stage's " \
	    "$TMP/err" && ok || fail "message: $(cat "$TMP/err")"
fi

# A parameter out of the range another sets was read without a word and
# refused by training with no file or line.
begin param-bound-named-at-read
sed '1a\
# param: balance_k0 500' "$DATA/stalker.take" >"$TMP/k0.take"
run "$PM" info "$TMP/k0.take"
if [ $rc -ne 1 ]; then fail "info: rc $rc"
elif lines_of "$TMP/err" 1; then
	grep -q "k0.take:2: param balance_k0: '500' is not .* at most " \
	    "$TMP/err" && ok || fail "message: $(cat "$TMP/err")"
fi

# Tuning starts from the defaults: what it does to the take's own
# parameters is said, one line each.
begin tune-says-kept-and-dropped
printf '# param: smooth 2\n' >"$TMP/own.take"
grep -v '^# param:\|^# tuned:' "$DATA/stalker.take" >>"$TMP/own.take"
run "$PM" tune --trials 4 -o "$TMP/tuned.take" "$TMP/own.take"
n=$(grep -c "own.take: \(keeps\|drops\) param smooth 2" "$TMP/err")
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ "$n" -ne 1 ]; then fail "$n lines on smooth: $(cat "$TMP/err")"
elif grep -q '^# param: smooth 2$' "$TMP/tuned.take"; then
	grep -q "keeps param smooth 2" "$TMP/err" && ok ||
	    fail "kept but said dropped"
else
	grep -q "drops param smooth 2 for " "$TMP/err" && ok ||
	    fail "dropped but said kept"
fi

# trim wrote a take of no rows over the original and exited 0.
begin trim-no-rows-refused
{
	echo 't,main_x,main_y,main_dir,reactor_x,reactor_y,reactor_dir'
	awk 'BEGIN { for (i = 0; i < 200; i++)
	    printf "%.3f,50,30,0,60,30,3\n", i / 40 }'
} >"$TMP/still.take"
cp "$TMP/still.take" "$TMP/still.orig"
run "$PM" trim --keep 0 -o "$TMP/still.take" "$TMP/still.take"
if [ $rc -ne 1 ]; then fail "rc $rc"
elif ! cmp -s "$TMP/still.take" "$TMP/still.orig"; then
	fail "the take was rewritten"
elif lines_of "$TMP/err" 1; then
	grep -q "still.take: .*no rows" "$TMP/err" && ok ||
	    fail "message: $(cat "$TMP/err")"
fi

# A recording cut by a full disk or a crash ends in a short line with no
# line end; its whole rows were all refused.
begin cut-last-row-recovered
head -c -30 "$DATA/stalker.take" >"$TMP/cut.take"
whole=$(($(grep -c '^[0-9]' "$TMP/cut.take") - 1))
last=$(($(wc -l <"$TMP/cut.take") + 1))
for cmd in "info $TMP/cut.take" \
    "synth -o $TMP/cut-out.take $TMP/cut.take $DATA/walk.take"; do
	# shellcheck disable=SC2086
	run "$PM" $cmd
	if [ $rc -ne 0 ]; then fail "'$cmd': rc $rc: $(cat "$TMP/err")"
	elif ! lines_of "$TMP/err" 1; then :
	elif ! grep -q "cut.take:$last: last row cut short; read the $whole" \
	    "$TMP/err"; then fail "'$cmd': message: $(cat "$TMP/err")"
	fi
done
"$PM" info "$TMP/cut.take" 2>/dev/null | grep -q "^rows: *$whole\$" ||
    fail "info does not say $whole rows"
ok

# Opening a FIFO to read blocked until a writer came: the interface's
# load froze, a command never ended, a gpio config hung at start.
mkfifo "$TMP/fifo"
begin fifo-take-refused
run timeout 10 "$PM" info "$TMP/fifo"
[ $rc -eq 1 ] && grep -q "fifo: not a regular file" "$TMP/err" && ok ||
    fail "rc $rc: $(cat "$TMP/err")"
begin fifo-script-input-refused
run timeout 10 "$PM" --headless --duration 1 --input "script:$TMP/fifo" \
    "$DATA/stalker.take"
[ $rc -eq 1 ] && grep -q "fifo: not a regular file" "$TMP/err" && ok ||
    fail "rc $rc: $(cat "$TMP/err")"
if "$PM" --list-inputs 2>/dev/null | grep -q '^ *gpio '; then
	begin fifo-gpio-config-refused
	run timeout 10 "$PM" --headless --duration 1 \
	    --input "gpio:config=$TMP/fifo" "$DATA/stalker.take" </dev/null
	[ $rc -eq 1 ] && grep -q "config .*fifo: not a regular file" \
	    "$TMP/err" && ok || fail "rc $rc: $(cat "$TMP/err")"
fi

# --- inputs ---

finish
