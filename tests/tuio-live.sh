#!/bin/sh
# SPDX-License-Identifier: ISC
# TUIO as a lab sends it, through the real program: puppetmaster
# --headless --input tuio records a take while tests/tuio-send plays
# reacTIVision-like trackers (bundles built with liblo: source, alive,
# set, fseq), and the take's rows are checked.  Trackers restart, two
# share a port, one falls silent, fingers drive the characters, a
# recording is replayed by liblo's oscsendfile, and jitter is filtered.
. "${TOP_SRCDIR:?}/tests/lib.sh"

SEND=$TOP_BUILDDIR/tests/tuio-send
if ! "$PM" --list-inputs | grep -q '^  tuio '; then
	echo "built without the tuio input: skipped"
	exit 77
fi
pid= spid=
trap 'for p in $pid $spid; do kill "$p" 2>/dev/null; done; rm -rf "$TMP"' EXIT

# up: the program listens on $port, or has ended.
up() {
	listening "$port" || ! kill -0 "$pid" 2>/dev/null
}

# holding: the sender has played its scenario and holds its last frame,
# or has ended.
holding() {
	grep -q '^holding' "$TMP/send.out" || ! kill -0 "$spid" 2>/dev/null
}

# lines TAKE: its lines but comments (the column names and the rows).
lines() {
	grep -vc '^#' "$1" 2>/dev/null
}

# grown TAKE N: TAKE has more than N such lines, or the program ended.
grown() {
	[ "$(lines "$1")" -gt "$2" ] || ! kill -0 "$pid" 2>/dev/null
}

# record TAKE OPTIONS: the program records TAKE with --input
# tuio:port=P,OPTIONS while tuio-send plays the scenario on stdin to it,
# then holds its last frame (nothing moving) until the program has been
# stopped by SIGTERM (the take is written; rc 0 then).  A tracker that
# went quiet before the stop had its last rows marked lost when a loaded
# machine delayed the stop past the timeout (a stressed make check lost
# 1 to 6 rows so); one still sending loses nothing however late it
# comes.  The stop comes once the take has a second of rows more than
# when the hold began: the program writes a second's rows at a time, so
# the last of them were recorded after every frame that moved was sent.
# Sends only once the program has its port (a loaded machine is slow),
# and tries another port if someone took that one first.  Sets rc;
# messages in $TMP/err.  Sets stalled to what kept the frames apart for
# longer than the receiver waits, if anything did (see again() in
# lib.sh).
record() {
	take=$1 opts=${2:+,$2}
	{ cat; echo hold; } >"$TMP/scenario"
	stalled=
	rc=99
	tries=0
	while [ $tries -lt 5 ]; do
		port=$(free_port)
		"$PM" --headless --input "tuio:port=$port$opts" --duration 600 \
		    --record "$take" 2>"$TMP/err" &
		pid=$!
		within 10 up
		if listening "$port" && kill -0 "$pid" 2>/dev/null; then
			# Emptied first: the sender's own redirection comes
			# after holding() may have looked.
			: >"$TMP/send.out"
			"$SEND" "$port" <"$TMP/scenario" >"$TMP/send.out" \
			    2>"$TMP/send.last" &
			spid=$!
			within 120 holding
			n=$(lines "$take")
			within 60 grown "$take" $((${n:-0} + 40))
			kill -TERM "$pid"
			wait "$pid"
			rc=$?
			pid=
			kill -TERM "$spid" 2>/dev/null
			wait "$spid"
			spid=
			# 128 + SIGTERM's 15: stopped as asked, take written.
			[ $rc -eq 143 ] && rc=0
			cat "$TMP/send.last" >>"$TMP/send.err"
			stalled=$(grep 'stalled' "$TMP/send.last")
			return
		fi
		kill "$pid" 2>/dev/null
		wait "$pid" 2>/dev/null
		pid=
		tries=$((tries + 1))
	done
}

# rows TAKE: its data rows.
rows() {
	grep -v '^#' "$1" | tail -n +2
}

# moves TAKE COL: "ok" if column COL changes at least every 8 rows (0.2 s)
# up to the last change (after it the sender has stopped), else the
# longest stretch it stood still.
moves() {
	rows "$1" | awk -F, -v c="$2" '
	    NR > 1 && $c == prev { run++; next }
	    { if (run > worst) worst = run; run = 0; prev = $c }
	    END { if (worst < 8) print "ok"; else print worst " rows still" }'
}

# last TAKE COL: column COL of the last row.
last() {
	rows "$1" | tail -n 1 | cut -d, -f"$2"
}

# near A B TOL: |A - B| <= TOL.
near() {
	awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b;
	    exit !(d <= t && -d <= t) }'
}

# leading TAKE: how many rows come first with only the reactor marked
# lost (2): it was not seen yet, and is drawn on the main character.
leading() {
	rows "$1" | awk -F, '$8 != 2 || $2 != $5 || $3 != $6 { exit }
	    { n++ } END { print n + 0 }'
}

# marked TAKE: how many rows after those are marked lost.
marked() {
	rows "$1" | awk -F, -v skip="$(leading "$1")" \
	    'NR > skip && $8 != "" && $8 != 0 { n++ } END { print n + 0 }'
}

# tracked TAKE: "ok" if both characters moved to the end, with no row
# marked lost once both were seen, and reached main_x X and reactor_x RX
# (+-1.5).
tracked() {
	if [ $rc -ne 0 ]; then echo "rc $rc: $(cat "$TMP/err")"
	elif [ "$(moves "$1" 2)" != ok ]; then echo "main: $(moves "$1" 2)"
	elif [ "$(moves "$1" 5)" != ok ]; then echo "reactor: $(moves "$1" 5)"
	elif [ "$(marked "$1")" -ne 0 ]; then echo "$(marked "$1") rows lost"
	elif ! near "$(last "$1" 2)" "$2" 1.5; then
		echo "main ended at x $(last "$1" 2), not $2"
	elif ! near "$(last "$1" 5)" "$3" 1.5; then
		echo "reactor ended at x $(last "$1" 5), not $3"
	else echo ok; fi
}

# record_tracked TAKE X RX [OPTIONS]: record() TAKE from the scenario on
# stdin, with OPTIONS, and set r to what tracked() says of it with X and
# RX; a run that stalled is recorded again (again() in lib.sh).
record_tracked() {
	cat >"$TMP/tracked"
	while :; do
		record "$1" "${4:-}" <"$TMP/tracked"
		r=$(tracked "$1" "$2" "$3")
		again "$r" "$stalled" || break
	done
}

# A restarted tracker gives its session ids to other fiducials: each
# character follows its own marker again at once, none freezes.
begin tuio-restart-sessions-on-other-fiducials
record_tracked "$TMP/restart.take" 49.5 49.5 <<EOF
tracker lab
fseq 1000
obj 10 0 0.1 0.5 0 0.005 0
obj 11 1 0.1 0.3 0 0.005 0
frames 40
restart
obj 11 0 0.3 0.5 0 0.005 0
obj 10 1 0.3 0.3 0 0.005 0
frames 40
EOF
[ "$r" = ok ] && ok || fail "$r"

# A restart within a second: its first frames are not dropped as late,
# whether it comes from a new address (a new process) or the same one.
for how in new-address same-address; do
	begin "tuio-quick-restart-$how-drops-no-frames"
	if [ $how = new-address ]; then
		restart="restart
obj 1 0 0.25 0.5 0 0.005 0
obj 2 1 0.25 0.3 0 0.005 0"
	else
		restart="fseq 1"
	fi
	record_tracked "$TMP/quick.take" 39.5 39.5 <<EOF
obj 1 0 0.1 0.5 0 0.005 0
obj 2 1 0.1 0.3 0 0.005 0
frames 30
$restart
frames 30
EOF
	[ "$r" = ok ] && ok || fail "$r"
done

# Two trackers on one port, each with its own source, fseq (one a little
# behind the other) and session ids (one the same as the other's).
begin tuio-two-trackers-one-port
# The trackers' first bundles come apart: a tick between them records
# the reactor not seen yet, marked lost (at most 4 rows, 0.1 s); every
# other row has each on its own marker.
record_tracked "$TMP/two.take" 49.5 49.5 <<EOF
tracker left
fseq 100
obj 7 0 0.1 0.5 0 0.005 0
tracker right
fseq 96
obj 3 1 0.1 0.3 0 0.005 0
obj 7 9 0.9 0.9 0
frames 80
EOF
if [ "$r" != ok ]; then fail "$r"
elif [ "$(leading "$TMP/two.take")" -gt 4 ]; then
	fail "$(leading "$TMP/two.take") rows before the reactor was seen"
elif rows "$TMP/two.take" | awk -F, -v skip="$(leading "$TMP/two.take")" '
    NR > skip && ($3 != 30 || $6 != 42) { bad++ }
    END { exit !bad }'; then
	fail "a character off its marker: $(rows "$TMP/two.take" | head -n 2)"
else ok; fi

# A tracker falls silent: after the timeout (default 0.25 s) the rows
# are marked lost, and where it comes back is not recorded as a jump.
begin tuio-silence-marked-lost
record "$TMP/silent.take" <<EOF
obj 1 0 0.1 0.5 0 0.005 0
obj 2 1 0.1 0.3 0 0.005 0
frames 20
sleep 1.5
obj 1 0 0.9 0.5 0
obj 2 1 0.9 0.3 0
frames 20
EOF
# The way back is a jump of about 70 units.  A step counts as one above
# 30: a loaded machine that stalls the sender has it send the frames it
# owes back to back (absolute deadlines), 0.5 units each, and a row then
# moves some units at once (one such run failed at 2).  The first jump's
# two rows go into the message, to see what moved.
jumps=$(rows "$TMP/silent.take" | awk -F, '
    NR > 1 && $8 + 0 == 0 && plost == 0 &&
    ($2 - px > 30 || px - $2 > 30 || $5 - prx > 30 || prx - $5 > 30) {
	if (n++ == 0) first = " (" prev " then " $0 ")" }
    { px = $2; prx = $5; plost = $8 + 0; prev = $0 }
    END { print n + 0 first }')
n=$(marked "$TMP/silent.take")
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ "$n" -lt 40 ]; then fail "$n rows marked lost in 1.5 s of silence"
elif [ "$(rows "$TMP/silent.take" | awk -F, '$8 == 3 { n++ }
    END { print n + 0 }')" -ne "$n" ]; then fail "not both lost"
elif [ "${jumps%% *}" -ne 0 ]; then fail "$jumps jumps recorded as moves"
elif ! near "$(last "$TMP/silent.take" 2)" 90 0.1; then
	fail "not back: $(last "$TMP/silent.take" 2)"
else ok; fi

# The timeout is an option: longer than the silence, nothing is lost.
begin tuio-timeout-option
record "$TMP/patient.take" timeout=5 <<EOF
obj 1 0 0.1 0.5 0 0.005 0
frames 10
sleep 0.8
frames 10
EOF
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ "$(marked "$TMP/patient.take")" -ne 0 ]; then
	fail "$(marked "$TMP/patient.take") rows lost with timeout=5"
else ok; fi

# Fingers on a touch table (2Dcur): the first down drives the main
# character, the second the reactor, each looking where it goes.
begin tuio-fingers-drive-characters
record_tracked "$TMP/fingers.take" 29.5 63.5 fingers <<EOF
cur 9 0.1 0.5 0.005 0
frames 5
cur 4 0.8 0.2 -0.005 0
frames 35
EOF
if [ "$r" != ok ]; then fail "$r"
elif [ "$(leading "$TMP/fingers.take")" -lt 3 ]; then
	# Before the second finger the reactor is not seen: marked lost.
	fail "$(leading "$TMP/fingers.take") rows before the reactor marked"
elif ! rows "$TMP/fingers.take" | tail -n 1 |
    awk -F, '{ exit !($3 == 30 && $6 == 48 && $4 + 0 == 0 &&
    ($7 > 3.14 || $7 < -3.14)) }'; then
	fail "last row $(rows "$TMP/fingers.take" | tail -n 1)"
else ok; fi

# A finger for one, a marker for the other.
begin tuio-finger-and-marker
record_tracked "$TMP/mixed.take" 29.5 39.5 main=finger <<EOF
cur 9 0.1 0.5 0.005 0
obj 3 1 0.2 0.3 0 0.005 0
frames 40
EOF
[ "$r" = ok ] && ok || fail "$r"

# A recording replayed by liblo's oscsendfile: bundles with no fseq.
begin tuio-oscsendfile-replay
if ! command -v oscsendfile >/dev/null 2>&1; then
	echo "no oscsendfile (Debian: liblo-tools): skipped"
	ok
else
	# oscdump's format: time tag, path, types, arguments; 40 Hz.
	awk 'BEGIN { for (i = 0; i < 40; i++) {
	    tt = sprintf("eecd%04x.%08x", 12345 + int(i / 40),
	        (i % 40) * 107374182)
	    print tt " /tuio/2Dobj ss \"source\" \"replay@127.0.0.1\""
	    print tt " /tuio/2Dobj sii \"alive\" 5 6"
	    printf "%s /tuio/2Dobj siiffffffff \"set\" 5 0 %f 0.5 0 0 0 0 0 0\n",
	        tt, 0.1 + i * 0.005
	    printf "%s /tuio/2Dobj siiffffffff \"set\" 6 1 %f 0.3 0 0 0 0 0 0\n",
	        tt, 0.1 + i * 0.005 } }' >"$TMP/replay.txt"
	# oscsendfile cannot hold its last frame as tuio-send does: the
	# timeout is long enough that a late stop loses nothing.
	cat >"$TMP/tuio-send" <<EOF
#!/bin/sh
oscsendfile 127.0.0.1 "\$1" "$TMP/replay.txt"
echo holding
exec sleep 600
EOF
	chmod +x "$TMP/tuio-send"
	SEND=$TMP/tuio-send record "$TMP/replay.take" timeout=60 </dev/null
	r=$(tracked "$TMP/replay.take" 29.5 29.5)
	[ "$r" = ok ] && ok || fail "$r"
fi

# A still marker that the camera shakes: the 1€ filter (filter, or
# mincutoff=, beta=) takes most of the shaking out; off by default.
begin tuio-filter-smooths-jitter
spread() {
	rows "$1" | awk -F, 'NR > 5 { n++; s += $2; ss += $2 * $2 }
	    END { v = ss / n - (s / n) ^ 2; print sqrt(v > 0 ? v : 0) }'
}
printf 'obj 1 0 0.5 0.5 0\njitter 0.01\nframes 60\n' >"$TMP/shaky"
record "$TMP/raw.take" <"$TMP/shaky"
raw_rc=$rc
record "$TMP/smooth.take" mincutoff=0.5,beta=0 <"$TMP/shaky"
raw=$(spread "$TMP/raw.take") smooth=$(spread "$TMP/smooth.take")
if [ $raw_rc -ne 0 ] || [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! awk -v r="$raw" -v s="$smooth" 'BEGIN { exit !(r > 0.2 && s < r / 3) }'
then
	fail "spread $raw unfiltered, $smooth filtered"
else ok; fi

begin tuio-options-refused
bad=
for c in "timeout=0|timeout '0': not a number above 0" \
    "timeout=soon|timeout 'soon'" "main=hand|main 'hand'" \
    "beta=-1|beta '-1'" "mincutoff=0|mincutoff '0'" \
    "main=3,reactor=3|both fiducial 3"; do
	run "$PM" --headless --input "tuio:port=$(free_port),${c%%|*}"
	[ $rc -eq 1 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
	    grep -q "tuio: .*${c#*|}" "$TMP/err" ||
	    bad="$bad [${c%%|*}: rc $rc: $(cat "$TMP/err")]"
done
[ -z "$bad" ] && ok || fail "$bad"

finish
