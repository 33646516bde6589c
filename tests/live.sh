#!/bin/sh
# SPDX-License-Identifier: ISC
# The input layer's script and lines backends, end to end through the
# headless mode; and the headless mode's options and errors.
. "${TOP_SRCDIR:?}/tests/lib.sh"

"$MAKE_TAKES" follower 30 51 "$TMP/beh.take" || exit 1
"$MAKE_TAKES" circler 30 52 "$TMP/circ.take" || exit 1
"$MAKE_TAKES" path 4 53 "$TMP/path.take" || exit 1
# A third behaviour: the follower demonstrated on another path.
"$MAKE_TAKES" follower 20 55 "$TMP/path-beh.take" || exit 1
awk -F, '/^# rate:/ { print "# rate: 20"; next } /^[#t]/ { print; next }
    { $1 = sprintf("%.3f", (NR - 6) / 20); print }' OFS=, "$TMP/beh.take" \
    >"$TMP/beh20.take"

begin list-inputs
run "$PM" --list-inputs
[ $rc -eq 0 ] && grep -q '^  curses ' "$TMP/out" && grep -q '^  script ' \
    "$TMP/out" && grep -q '^  lines ' "$TMP/out" && ok ||
    fail "rc $rc: $(cat "$TMP/out")"

# A script-driven headless run is exactly what synth makes of the path,
# in real time (the first) and on the virtual clock (--fast).
for b in beh circ; do
	begin "headless-script-equals-synth-$b"
	fast=$([ $b = beh ] || echo --fast)
	run "$PM" --headless $fast --input "script:$TMP/path.take" \
	    --record "$TMP/live-$b.take" "$TMP/$b.take"
	"$PM" synth "$TMP/$b.take" "$TMP/path.take" >"$TMP/synth-$b.take"
	if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
	elif ! cmp -s "$TMP/live-$b.take" "$TMP/synth-$b.take"; then
		fail "differs: $(cmp "$TMP/live-$b.take" "$TMP/synth-$b.take")"
	elif ! grep -q '^puppetmaster: 160 rows' "$TMP/err"; then
		fail "summary: $(cat "$TMP/err")"
	else ok; fi
done

# --fast gives what the real-time run gives, row for row.
begin headless-fast-equals-real-time
run "$PM" --headless --fast --input "script:$TMP/path.take" \
    --record "$TMP/fast-beh.take" "$TMP/beh.take"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! cmp -s "$TMP/fast-beh.take" "$TMP/live-beh.take"; then
	fail "differs: $(cmp "$TMP/fast-beh.take" "$TMP/live-beh.take")"
else ok; fi

# A 60 s walk with two more reactors (--reactor): all three reactors'
# columns, byte for byte what synth writes, in much less than 60 s.
begin headless-fast-60s-reactors-equal-synth
"$MAKE_TAKES" path 60 54 "$TMP/walk60.take" || exit 1
start=$(date +%s)
run "$PM" --headless --fast --input "script:$TMP/walk60.take" \
    --reactor "$TMP/circ.take" --reactor "$TMP/path-beh.take" \
    --record "$TMP/fast60.take" "$TMP/beh.take"
took=$(($(date +%s) - start))
"$PM" synth --reactor "$TMP/circ.take" --reactor "$TMP/path-beh.take" \
    -o "$TMP/synth60.take" "$TMP/beh.take" "$TMP/walk60.take"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '^t,.*,reactor3_dir$' "$TMP/fast60.take"; then
	fail "no reactor2/3 columns: $(grep '^t,' "$TMP/fast60.take")"
elif ! cmp -s "$TMP/fast60.take" "$TMP/synth60.take"; then
	fail "differs: $(cmp "$TMP/fast60.take" "$TMP/synth60.take")"
elif ! grep -q '^puppetmaster: 2400 rows' "$TMP/err"; then
	fail "summary: $(cat "$TMP/err")"
elif [ "$took" -ge 30 ]; then fail "took ${took} s: not on a virtual clock"
else ok; fi

# --paper is for the engine of --headless and synth only.
begin paper-without-headless-refused
run "$PM" --paper "$TMP/beh.take"
[ $rc -eq 2 ] && grep -q -- '--paper go with --headless' "$TMP/err" && ok ||
    fail "rc $rc: $(cat "$TMP/err")"

# ready FILE: wait (10 s at most) until the recording FILE has its
# header, written when the session starts: the program is up, and what is
# sent from now on comes tick by tick, not piled up behind its start.
ready() {
	i=0
	while ! grep -q '^t,' "$1" 2>/dev/null && [ $i -lt 500 ]; do
		sleep 0.02
		i=$((i + 1))
	done
}

# Poses sent a tick or more apart are all recorded; garbage is counted.
# A run where the program's ticks came late (the summary says so: a
# loaded machine kept it off the CPU for longer than 0.06 s) may merge
# two poses into one row, as it must, so a miss then runs again (again()
# in lib.sh; a stressed make check missed pose 4 so).
begin headless-lines-records-what-was-sent
while :; do
rm -f "$TMP/lines.take"
{
	ready "$TMP/lines.take"
	for i in 1 2 3 4 5 6; do
		echo "main $((i * 10)) $((i * 5)) 0.25"
		sleep 0.06
	done
	echo "this is not a command"
	echo "main 500 20 0"
	echo "main 1 2"
	echo "main nan 2 3"
	echo "# a comment"
	echo "reactor 7 8 1.5"
	sleep 0.06
	echo "main lost"
	sleep 0.06
} | "$PM" --headless --input lines --record "$TMP/lines.take" \
    >"$TMP/out" 2>"$TMP/err"
rc=$?
missing=
for i in 1 2 3 4 5 6; do
	grep -q "^[0-9.]*,$((i * 10)).0000,$((i * 5)).0000,0.25000," \
	    "$TMP/lines.take" || missing="$missing $i"
done
r=ok
[ -n "$missing" ] && r="poses not recorded:$missing"
again "$r" "$(grep -o '[0-9]* ticks\{0,1\} late' "$TMP/err")" || break
done
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ -n "$missing" ]; then fail "poses not recorded:$missing"
elif ! grep -Eq ',7.0000,8.0000,1.50000,0$' "$TMP/lines.take"; then
	fail "reactor pose not recorded"
elif [ "$(grep -v '^#' "$TMP/lines.take" | sed -n 2p | cut -d, -f8)" != 2 ]
then
	# Not seen yet: on the main character, and not learned there.
	fail "first row not marked reactor lost: $(grep -v "^#" "$TMP/lines.take" | sed -n 2p)"
elif [ "$(tail -n 1 "$TMP/lines.take" | cut -d, -f8)" != 1 ]; then
	# The main character was lost to the end: marked, not learned.
	fail "last rows not marked lost: $(tail -n 1 "$TMP/lines.take")"
elif ! grep -q ' 4 bad inputs ignored' "$TMP/err"; then
	fail "bad count: $(cat "$TMP/err")"
else ok; fi

# A session kept off the CPU (stopped for 0.3 s) takes its ticks late,
# and the summary says how many: 12 of them, 0.3 s at 40 Hz (at least 8
# here).  The rows are still one a tick: 40 in 1 s, less those before
# the first pose came (1 here; at least 32 on a loaded machine, where 12
# ticks skipped would leave 28).
begin headless-late-ticks-said
{ echo "main 1 2 0"; sleep 1.5; } |
    "$PM" --headless --input lines --duration 1 >"$TMP/out" 2>"$TMP/err" &
pid=$!
sleep 0.3
kill -STOP $pid
sleep 0.3
kill -CONT $pid
wait $pid
rc=$?
n=$(sed -n 's/.*, \([0-9]*\) ticks late.*/\1/p' "$TMP/err")
rows=$(sed -n 's/^puppetmaster: \([0-9]*\) rows .*/\1/p' "$TMP/err")
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ -z "$n" ] || [ "$n" -lt 8 ]; then
	fail "late ticks not said: $(cat "$TMP/err")"
elif [ -z "$rows" ] || [ "$rows" -lt 32 ] || [ "$rows" -gt 40 ]; then
	fail "rows: $(cat "$TMP/err")"
else ok; fi

# A short dropout is bridged, not recorded as standing still.
begin headless-short-dropout-bridged
{
	ready "$TMP/gap.take"
	echo "main 10 10 0"; sleep 0.1
	echo "main lost"; sleep 0.2
	echo "main 30 10 0"; sleep 0.1
} | "$PM" --headless --input lines --record "$TMP/gap.take" 2>"$TMP/err"
rc=$?
xs=$(grep -v '^#' "$TMP/gap.take" | tail -n +2 | cut -d, -f2 | uniq)
steps=$(echo "$xs" | awk 'NR > 1 && $1 > p { up++ } { p = $1 } END { print up + 0 }')
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif grep -v '^#' "$TMP/gap.take" | tail -n +2 | cut -d, -f8 | grep -qv '^2$'
then fail "short gap marked lost (or the reactor, never seen, not)"
elif [ "$steps" -lt 4 ]; then fail "not bridged: x went $(echo $xs)"
else ok; fi

begin headless-lines-survives-garbage
head -c 20000 /dev/urandom >"$TMP/noise"
run sh -c "cat '$TMP/noise' | '$PM' --headless --input lines"
[ $rc -eq 0 ] && grep -q 'bad inputs ignored' "$TMP/err" && ok ||
    fail "rc $rc: $(cat "$TMP/err")"

# A last line without its newline is a line.
begin headless-lines-unterminated-last-line
run sh -c "printf 'main 10 10 0\nmain 20 15 0.5' | '$PM' --headless \
    --input lines --record '$TMP/unterm.take'"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! tail -n 1 "$TMP/unterm.take" | grep -q ',20.0000,15.0000,0.50000,'
then
	fail "last line dropped: $(tail -n 1 "$TMP/unterm.take")"
elif ! grep -q ' 0 bad inputs' "$TMP/err"; then fail "$(cat "$TMP/err")"
else ok; fi

# A line that starts with a NUL byte (or holds one) is bad, not blank.
begin headless-lines-nul-counted-bad
run sh -c "printf 'main 10 10 0\n\000main 5 5 0\nmain 20 10 0\000x\n' |
    '$PM' --headless --input lines"
[ $rc -eq 0 ] && grep -q ' 2 bad inputs ignored' "$TMP/err" && ok ||
    fail "rc $rc: $(cat "$TMP/err")"

# Lines are taken as they come, the latest pose a tick: a whole file
# written at once is one row, its last pose (as the manual says).
begin headless-lines-file-at-once-is-one-row
printf 'main 10 10 0\nmain 20 10 0\nmain 30 10 0\n' >"$TMP/path.txt"
run "$PM" --headless --input lines --record "$TMP/once.take" <"$TMP/path.txt"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ "$(grep -vc '^#' "$TMP/once.take")" -ne 2 ] ||
    ! grep -q ',30.0000,10.0000,' "$TMP/once.take"; then
	fail "$(grep -v '^#' "$TMP/once.take")"
else ok; fi

begin headless-lines-named-pipe-and-duration
mkfifo "$TMP/fifo"
( sleep 0.2; echo "main 33 22 1" >"$TMP/fifo"; sleep 0.2;
  echo "main 44 22 1" >"$TMP/fifo" ) &
run "$PM" --headless --input "lines:path=$TMP/fifo,keep" --duration 1 \
    --record "$TMP/fifo.take"
wait
rows=$(grep -vc '^#' "$TMP/fifo.take")
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q ',33.0000,22.0000,' "$TMP/fifo.take" ||
    ! grep -q ',44.0000,22.0000,' "$TMP/fifo.take"; then
	fail "poses missing"
elif [ "$rows" -gt 42 ]; then fail "$rows rows in a 1 s run"
else ok; fi

# With keep, a writer's unterminated last line is not joined to the next
# writer's first line.
begin headless-lines-keep-unterminated-not-joined
mkfifo "$TMP/fifo3"
( sleep 0.2; printf 'main 33 22 1' >"$TMP/fifo3"; sleep 0.2;
  echo "main 44 22 1" >"$TMP/fifo3" ) &
run "$PM" --headless --input "lines:path=$TMP/fifo3,keep" --duration 1 \
    --record "$TMP/fifo3.take"
wait
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q ',33.0000,22.0000,' "$TMP/fifo3.take" ||
    ! grep -q ',44.0000,22.0000,' "$TMP/fifo3.take"; then
	fail "poses missing: $(cat "$TMP/err")"
elif ! grep -q ' 0 bad inputs' "$TMP/err"; then fail "$(cat "$TMP/err")"
else ok; fi

# A tracker over loopback TUIO (liblo's oscsend plays reacTIVision).
begin headless-tuio-records-what-was-sent
if ! command -v oscsend >/dev/null 2>&1 ||
    ! "$PM" --list-inputs | grep -q '^  tuio '; then
	echo "no oscsend or no tuio input: skipped"
	ok
else
	port=$((40000 + $$ % 2000))
	"$PM" --headless --input "tuio:port=$port" --duration 2 \
	    --record "$TMP/tuio.take" 2>"$TMP/err" &
	pid=$!
	# Send once the program has its port (a loaded machine is slow).
	hex=$(printf '%04X' "$port")
	i=0
	while ! grep -q "^ *[0-9]*: 0100007F:$hex " /proc/net/udp &&
	    [ $i -lt 100 ]; do
		sleep 0.05
		i=$((i + 1))
	done
	oscsend 127.0.0.1 $port /tuio/2Dobj siiffffffff set 7 0 0.25 0.5 \
	    1.5708 0 0 0 0 0
	oscsend 127.0.0.1 $port /tuio/2Dobj siiffffffff set 8 1 0.75 0.25 \
	    0 0 0 0 0 0
	oscsend 127.0.0.1 $port /tuio/2Dobj si fseq 1
	oscsend 127.0.0.1 $port /tuio/2Dobj s bogus
	wait $pid
	rc=$?
	if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
	elif ! grep -Eq ',25.0000,30.0000,-1.57080,75.0000,45.0000,0.00000(,[0-3])?$' \
	    "$TMP/tuio.take"; then
		fail "poses not recorded: $(grep -v '^#' "$TMP/tuio.take" | tail -n 2)"
	elif ! grep -q ' 1 bad input ignored' "$TMP/err"; then
		fail "bad count: $(cat "$TMP/err")"
	else ok; fi
fi

begin headless-errors
bad=
check() {
	want=$1 pattern=$2
	shift 2
	run "$@"
	if [ $rc -ne "$want" ] || ! grep -q -- "$pattern" "$TMP/err"; then
		bad="$bad [$*: rc $rc: $(head -n 1 "$TMP/err")]"
	fi
	if [ "$(wc -l <"$TMP/err")" -gt 2 ]; then bad="$bad [$*: long error]"; fi
}
check 2 'wants at least one --input' "$PM" --headless
check 1 'frob: no such input' "$PM" --headless --input frob
check 1 'script: .*nope.take: No such file' "$PM" --headless \
    --input "script:$TMP/nope.take"
check 1 "lines: unknown option 'colour'" "$PM" --headless --input lines:colour=1
check 1 'lines: .*nofifo: No such file' "$PM" --headless \
    --input "lines:path=$TMP/nofifo"
check 1 'needs the terminal interface' "$PM" --headless --input curses
check 2 'duration' "$PM" --headless --input lines --duration -1
check 2 'go with --headless' "$PM" --duration 2
check 1 'script: .*no reactor columns' "$PM" --headless \
    --input "script:file=$TMP/path.take,reactor"
check 2 '--fast needs every --input to be a script' "$PM" --headless \
    --fast --input "script:$TMP/path.take" --input lines "$TMP/beh.take"
check 2 'go with --headless' "$PM" --fast "$TMP/beh.take"
check 2 '--hold .*not with --headless' "$PM" --headless --hold 1 \
    --input "script:$TMP/path.take" "$TMP/beh.take"
for opt in --ascii --no-color "--takes-dir $TMP"; do
	# shellcheck disable=SC2086
	check 2 'for the interface: not with --headless' "$PM" --headless \
	    $opt --input "script:$TMP/path.take" "$TMP/beh.take"
done
check 2 '--reactor with --headless wants a BEHAVIOR' "$PM" --headless \
    --input "script:$TMP/path.take" --reactor "$TMP/circ.take"
check 1 'rate 20 Hz differs' "$PM" --headless --fast \
    --input "script:$TMP/path.take" --reactor "$TMP/beh20.take" \
    "$TMP/beh.take"
[ -z "$bad" ] && ok || fail "$bad"

# --record writes as it goes: kill -9 after 3 s of a 60 s session
# leaves a take that reads, with at least 2 s in it; a second run
# replaces it.
begin headless-kill-9-keeps-the-recording
"$PM" --headless --input "script:$TMP/walk60.take" \
    --record "$TMP/killed.take" "$TMP/beh.take" 2>"$TMP/err" &
pid=$!
ready "$TMP/killed.take"
sleep 3		# the session's 3 s, in real time
kill -KILL $pid
wait $pid
killed=$?
run "$PM" info "$TMP/killed.take"
rows=$(sed -n 's/^rows: *//p' "$TMP/out")
if [ $killed -ne 137 ]; then fail "exit status $killed after kill -9"
elif [ -z "$rows" ]; then fail "does not read: $(cat "$TMP/err")"
elif [ "$rows" -lt 80 ]; then fail "only $rows rows after 3 s"
else
	echo "$rows rows on disk after kill -9 at 3 s"
	run "$PM" --headless --fast --input "script:$TMP/path.take" \
	    --record "$TMP/killed.take" "$TMP/beh.take"
	if [ $rc -ne 0 ]; then fail "second run: rc $rc: $(cat "$TMP/err")"
	elif ! cmp -s "$TMP/killed.take" "$TMP/live-beh.take"; then
		fail "not replaced by the second run"
	else ok; fi
fi

begin headless-sigterm-writes-the-session
mkfifo "$TMP/fifo2"
"$PM" --headless --input "lines:path=$TMP/fifo2,keep" \
    --record "$TMP/term.take" "$TMP/beh.take" 2>"$TMP/err" &
pid=$!
sleep 0.3
echo "main 50 30 0" >"$TMP/fifo2"
sleep 0.5
kill -TERM $pid
wait $pid
rc=$?
rows=$(grep -vc '^#' "$TMP/term.take" 2>/dev/null)
# 128 + SIGTERM's 15, as the interface.
if [ $rc -ne 143 ]; then fail "rc $rc, not 143: $(cat "$TMP/err")"
elif [ "${rows:-0}" -lt 10 ]; then fail "only ${rows:-0} rows"
elif ! grep -q 'stopped by a signal' "$TMP/err"; then fail "$(cat "$TMP/err")"
else ok; fi

finish
