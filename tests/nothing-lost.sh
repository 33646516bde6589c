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

# recording
D=${PUPPETMASTER_DATADIR:?}
SHIM=$TOP_BUILDDIR/tests/.libs/enospc-shim.so

# untouched FILE MODE: FILE is still data/walk.take with its MODE, and no
# temporary file is left beside it.
untouched() {
	if ! cmp -s "$D/walk.take" "$1"; then fail "$1 changed or gone"
	elif [ "$(stat -c %a "$1")" != "$2" ]; then
		fail "mode $(stat -c %a "$1"), was $2"
	elif find "$TMP" -name '*.tmp.*' | grep -q .; then
		fail "temporary file left: $(find "$TMP" -name '*.tmp.*')"
	elif [ $rc -eq 0 ]; then fail "exit 0 with nothing recorded"
	else ok; fi
}

for how in no-input garbage sigterm; do
	begin "record-onto-a-take-that-gets-no-rows-keeps-it-$how"
	cp "$D/walk.take" "$TMP/p.take" && chmod 640 "$TMP/p.take"
	case $how in
	no-input)
		run "$PM" --headless --input lines --record "$TMP/p.take" \
		    "$D/stalker.take" </dev/null ;;
	garbage)
		printf 'main x y z\nwho knows\n' >"$TMP/garbage"
		run "$PM" --headless --input lines --record "$TMP/p.take" \
		    "$D/stalker.take" <"$TMP/garbage" ;;
	sigterm)
		# A pipe that stays open and sends nothing, then SIGTERM.
		sleep 5 | "$PM" --headless --input lines --record \
		    "$TMP/p.take" "$D/stalker.take" >"$TMP/out" 2>"$TMP/err" &
		pid=$!
		sleep 1
		kill -TERM $pid
		wait $pid
		rc=$? ;;
	esac
	untouched "$TMP/p.take" 640
done

# A link to nothing is not followed to make a file where it points.
begin record-onto-a-dangling-link-is-refused
ln -s "$TMP/elsewhere.take" "$TMP/link.take"
run "$PM" --headless --fast --input "script:$D/walk.take" \
    --record "$TMP/link.take" "$D/stalker.take"
if [ $rc -eq 0 ]; then fail "exit 0"
elif [ -e "$TMP/elsewhere.take" ]; then fail "the link was followed"
elif ! grep -q "link.take: a symbolic link to nothing" "$TMP/err"; then
	fail "message: $(cat "$TMP/err")"
else ok; fi

# A full disk part-way: one error, a non-zero exit, and a take that reads
# back with every whole row written, as synth would have written them.
begin record-on-a-full-disk-keeps-every-whole-row
if [ ! -f "$SHIM" ]; then
	echo "[  SKIPPED ] $case_name: no $SHIM (shared objects not built)"
else
	rm -f "$TMP/rec.take"
	"$PM" synth "$D/stalker.take" "$D/walk.take" >"$TMP/want" 2>/dev/null
	run env ENOSPC_NAME=rec.take ENOSPC_BYTES=5000 LD_PRELOAD="$SHIM" \
	    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0" \
	    "$PM" --headless --fast --input "script:$D/walk.take" \
	    --record "$TMP/rec.take" "$D/stalker.take"
	said=$(sed -n 's/^puppetmaster: \([0-9]*\) rows .*/\1/p' "$TMP/err")
	errors=$(grep -c 'No space left on device' "$TMP/err")
	n=$("$PM" info "$TMP/rec.take" 2>&1 | sed -n 's/^rows: *//p')
	# The first n rows synth writes, header and all.
	awk -v n="${n:-0}" '/^[#t]/ { print; next } n-- > 0' "$TMP/want" \
	    >"$TMP/want-rows"
	if [ $rc -eq 0 ]; then fail "exit 0 after a write error"
	elif [ "$errors" -ne 1 ]; then fail "$errors error lines: $(head -3 "$TMP/err")"
	elif [ -z "$n" ] || [ "$n" -lt 40 ]; then
		fail "the take does not read back: $("$PM" info "$TMP/rec.take" 2>&1 | head -1)"
	elif ! cmp -s "$TMP/want-rows" "$TMP/rec.take"; then
		fail "the $n rows are not synth's first $n"
	elif [ $((n * 60)) -lt 4000 ]; then fail "only $n rows in 5000 bytes"
	elif [ "$said" != "$n" ]; then fail "summary says $said rows, the take has $n"
	else ok; fi
fi

# Replacing a file drops setuid and setgid: what is written is not the
# program that was there.
begin output-replacing-a-setuid-file-drops-the-bits
cp "$D/walk.take" "$TMP/s.take" && chmod 6755 "$TMP/s.take"
run "$PM" synth -o "$TMP/s.take" "$D/stalker.take" "$D/walk.take"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ "$(stat -c %a "$TMP/s.take")" != 755 ]; then
	fail "mode $(stat -c %a "$TMP/s.take"), want 755"
else ok; fi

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

# The same run on an input that stays open and says nothing: how long a
# run of --duration 1 takes on this machine and build, training and all
# (a sanitizer build on a loaded machine takes seconds).  The cases below
# are bounded by it, plus half a second.
sleep 3 | {
	t0=$(ms)
	timeout -k 1 10 "$PM" --headless --input lines --duration 1 "$BEH" \
	    2>/dev/null
	echo $(($(ms) - t0)) >"$TMP/control"
}
control=$(cat "$TMP/control")
bound=$((control + 500))
echo "a silent input's run of 1 s took $control ms"

# An input that never gives a newline cannot hold up the loop: /dev/zero
# ends at its --duration of 1 s, as a silent input does.  The bound is not
# a benchmark: the old program never ended (it is cut at 10 s), and a run
# that keeps to its duration ends some milliseconds after it.  The
# endless line is one bad input, said with its line number.
begin lines-dev-zero-ends-at-duration
t0=$(ms)
run timeout -k 1 10 "$PM" --headless --input lines --duration 1 "$BEH" </dev/zero
took=$(($(ms) - t0))
if [ $rc -ne 0 ]; then fail "rc $rc (124: cut by timeout): $(cat "$TMP/err")"
elif [ $took -ge $bound ]; then fail "took $took ms, a silent input $control"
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
	elif [ $took -ge $bound ]; then
		fail "took $took ms, a silent input $control"
	elif ! grep -q '^puppetmaster: [1-9][0-9]* rows' "$TMP/err"; then
		fail "summary: $(cat "$TMP/err")"
	else ok; fi
done

finish
