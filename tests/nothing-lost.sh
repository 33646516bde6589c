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

# --- inputs ---

BEH=$TOP_SRCDIR/data/stalker.take
WALK=$TOP_SRCDIR/data/walk.take

# ms: milliseconds on the clock, for a bound on how long a run took.
ms() {
	echo $(($(date +%s%N) / 1000000))
}

# The lines input reads standard input and ends; whoever reads the same
# pipe next must get the rest of it, not EAGAIN: the program leaves the
# pipe's flags as it found them.  The writer sends the rest only once the
# program has ended, so it is the reader after that must wait for it.
begin lines-leaves-stdin-blocking
{
	printf 'main 10 10 0\n'
	i=0
	while [ ! -e "$TMP/pm-done" ] && [ $i -lt 200 ]; do
		sleep 0.05
		i=$((i + 1))
	done
	sleep 0.2
	printf 'the rest\n'
} | {
	timeout -k 1 10 "$PM" --headless --input lines --duration 0.3 "$BEH" \
	    2>"$TMP/err"
	touch "$TMP/pm-done"
	timeout -k 1 10 cat >"$TMP/after" 2>"$TMP/cat-err"
}
if ! grep -q '^puppetmaster: ' "$TMP/err"; then
	fail "the program: $(cat "$TMP/err")"
elif [ "$(cat "$TMP/after")" != "the rest" ]; then
	fail "the next reader got '$(cat "$TMP/after")': $(cat "$TMP/cat-err")"
else ok; fi

# An input that never gives a newline cannot hold up the loop: /dev/zero
# ends at its --duration of 1 s.  The bound, 1.5 s of wall time, is not a
# benchmark: the old program never ended (it is cut at 10 s), and a run
# that keeps to its duration ends some milliseconds after it; half a
# second is left for a loaded machine.  The endless line is one bad input,
# said with its line number.
begin lines-dev-zero-ends-at-duration
t0=$(ms)
run timeout -k 1 10 "$PM" --headless --input lines --duration 1 "$BEH" </dev/zero
took=$(($(ms) - t0))
if [ $rc -ne 0 ]; then fail "rc $rc (124: cut by timeout): $(cat "$TMP/err")"
elif [ $took -ge 1500 ]; then fail "took $took ms"
elif ! grep -q ', 1 bad input ignored' "$TMP/err"; then
	fail "summary: $(cat "$TMP/err")"
elif ! grep -q 'lines: stdin:1: longer than' "$TMP/err"; then
	fail "no line number: $(cat "$TMP/err")"
else ok; fi

# A line longer than the buffer is bad, the rest of it skipped to its
# newline; the lines after it are read as ever.
begin lines-long-line-skipped-to-newline
{
	printf 'main 10 10 0\n'
	head -c 5000 /dev/zero | tr '\0' 'x'
	printf '\nmain 20 20 0\nplay\n'
} >"$TMP/long.txt"
run timeout -k 1 10 "$PM" --headless --input lines --record "$TMP/long.take" \
    "$BEH" <"$TMP/long.txt"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q ', 1 bad input ignored, 1 command' "$TMP/err"; then
	fail "summary: $(cat "$TMP/err")"
elif ! grep -q 'lines: stdin:2: longer than' "$TMP/err"; then
	fail "no line number: $(cat "$TMP/err")"
elif ! tail -1 "$TMP/long.take" | grep -q '^[0-9.]*,20\.'; then
	fail "the pose after it: $(tail -1 "$TMP/long.take")"
else ok; fi

# The manual's script:TAKE,loop and script:file=TAKE,loop are one input:
# the 30 s walk, looped, for 40 s on the virtual clock.
for form in bare file; do
	begin "script-loop-$form"
	spec=$WALK,loop
	[ $form = file ] && spec=file=$spec
	run timeout -k 1 20 "$PM" --headless --fast --duration 40 \
	    --input "script:$spec" "$BEH"
	if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
	elif ! grep -q '^puppetmaster: 1600 rows' "$TMP/err"; then
		fail "summary: $(cat "$TMP/err")"
	else ok; fi
done

# A named pipe with no writer, and one whose writer holds a line open
# without its newline, never hang the loop: the run ends at its duration.
# lines:FIFO is lines:path=FIFO, as script:TAKE is script:file=TAKE.
mkfifo "$TMP/in.fifo"
for form in path bare; do
	begin "lines-fifo-no-hang-$form"
	spec=$TMP/in.fifo,keep
	[ $form = path ] && spec=path=$spec
	{ printf 'main 10 10 0\nmain 20'; sleep 3; } >"$TMP/in.fifo" &
	writer=$!
	t0=$(ms)
	run timeout -k 1 10 "$PM" --headless --input "lines:$spec" --duration 1 \
	    --record "$TMP/fifo.take" "$BEH"
	took=$(($(ms) - t0))
	kill $writer 2>/dev/null
	wait $writer 2>/dev/null
	if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
	elif [ $took -ge 1500 ]; then fail "took $took ms"
	elif ! grep -q '^puppetmaster: [1-9][0-9]* rows' "$TMP/err"; then
		fail "summary: $(cat "$TMP/err")"
	else ok; fi
done

finish
