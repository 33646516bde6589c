#!/bin/sh
# SPDX-License-Identifier: ISC
# TUIO sent by another program, liblo's oscsend, one message at a time:
# the pose it gives, a late frame dropped, a bad message counted with
# nothing printed, and a loss.  The events are read by test-tuio's
# --listen helper (which opens the tuio backend on a 100 x 60 stage);
# tests/tuio-live.sh records whole scenarios through the program itself.
. "${TOP_SRCDIR:?}/tests/lib.sh"

if ! command -v oscsend >/dev/null 2>&1; then
	echo "oscsend not found (Debian: apt-get install liblo-tools): skipped"
	exit 77
fi
HELPER=$TOP_BUILDDIR/tests/test-tuio
if [ ! -x "$HELPER" ]; then
	echo "$HELPER was not built"
	exit 1
fi

pid=
trap 'if [ -n "$pid" ]; then kill "$pid" 2>/dev/null; fi; rm -rf "$TMP"' EXIT

# listen N: start the helper in the background on a free port, to print
# N events to $TMP/events; sets port and pid.  Returns when it listens.
listen() {
	tries=0
	while [ $tries -lt 20 ]; do
		port=$((39000 + ($$ + tries * 13) % 1000))
		# The shell empties the file only once the helper's process
		# runs: without this, the last case's "listening" could be
		# read before the new helper has its port, and the first
		# messages sent to nobody.
		rm -f "$TMP/events"
		"$HELPER" --listen "$port" "$1" >"$TMP/events" \
		    2>"$TMP/listen.err" &
		pid=$!
		i=0
		while [ $i -lt 100 ]; do	# 5 s
			if grep -q '^listening$' "$TMP/events"; then
				return 0
			fi
			kill -0 "$pid" 2>/dev/null || break
			sleep 0.05
			i=$((i + 1))
		done
		kill "$pid" 2>/dev/null
		wait "$pid"
		pid=
		tries=$((tries + 1))
	done
	echo "cannot start $HELPER --listen: $(cat "$TMP/listen.err")" >&2
	return 1
}

# finished: wait for the helper (it stops after its N events or 5 s).
finished() {
	wait "$pid"
	rc=$?
	pid=
}

# send TYPES VALUES...: one /tuio/2Dobj message to the helper.
send() {
	oscsend 127.0.0.1 "$port" /tuio/2Dobj "$@"
}

# set SESSION FIDUCIAL X Y ANGLE: an object's place, velocities 0.
set_obj() {
	send siiffffffff set "$1" "$2" "$3" "$4" "$5" 0 0 0 0 0
}

# pose_is LINE WHO X Y DIR: an event line is that pose (to 1e-3).
pose_is() {
	echo "$1" | awk -v w="$2" -v x="$3" -v y="$4" -v d="$5" '
	    function near(a, b) { return a - b < 1e-3 && b - a < 1e-3 }
	    { ok = $1 == "pose" && $2 == w && near($3, x) && near($4, y) &&
	        near($5, d) }
	    END { exit !ok }'
}

event() {
	sed -n "$(($1 + 1))p" "$TMP/events"
}

begin oscsend-pose
if listen 1; then
	set_obj 5 0 0.25 0.5 1.5708
	send si fseq 1
	finished
	# x 0.25 of 100, y 0.5 down of 60, clockwise 1.5708 rad.
	if [ $rc -ne 0 ]; then fail "helper rc $rc: $(cat "$TMP/events")"
	elif ! pose_is "$(event 1)" main 25 30 -1.5708; then
		fail "got '$(event 1)'"
	else ok; fi
else fail "no listener"; fi

begin oscsend-reactor-and-late-frame
if listen 2; then
	set_obj 8 1 0.5 0 0
	send si fseq 5
	set_obj 8 1 0.1 0 0
	send si fseq 4		# late: dropped
	set_obj 8 1 1 1 -3
	send si fseq 6
	finished
	if [ $rc -ne 0 ]; then fail "helper rc $rc: $(cat "$TMP/events")"
	elif ! pose_is "$(event 1)" reactor 50 60 0; then
		fail "first '$(event 1)'"
	elif ! pose_is "$(event 2)" reactor 100 0 3; then
		fail "second '$(event 2)'"
	else ok; fi
else fail "no listener"; fi

begin oscsend-bad-counted-then-lost
if listen 3; then
	set_obj 5 0 0.5 0.5 0
	send si fseq 1
	send sis set 5 oops	# wrong types for a set
	send s alive		# nothing alive any more
	send si fseq 2
	finished
	# The helper prints a read's events before the bad count it saw in
	# it: a loaded machine that reads the last three packets at once
	# prints the loss first (seen in CI under the sanitizers).
	two="$(event 2)|$(event 3)"
	if [ $rc -ne 0 ]; then fail "helper rc $rc: $(cat "$TMP/events")"
	elif [ "$two" != "bad 1|lost main" ] &&
	    [ "$two" != "lost main|bad 1" ]; then fail "got '$two'"
	elif [ -s "$TMP/listen.err" ]; then
		fail "printed: $(cat "$TMP/listen.err")"
	else ok; fi
else fail "no listener"; fi

finish
