#!/bin/sh
# SPDX-License-Identifier: ISC
# The outputs (issue 36) through real programs: the tuio output read by
# liblo's oscdump and by a second instance's tuio input, the lines output
# read back by the lines input, a stalled reader and a host nobody
# listens on costing the 40 Hz loop no late tick, a reader that goes
# ending that output and not the session.  Loopback addresses only.
. "${TOP_SRCDIR:?}/tests/lib.sh"

export HOME="$TMP/home" XDG_DATA_HOME="$TMP/data" XDG_CONFIG_HOME="$TMP/config"
export LC_ALL=C TERM=dumb COLUMNS=80 TZ=UTC
DATA=${PUPPETMASTER_DATADIR:?}
pid=
trap 'for p in $pid; do kill "$p" 2>/dev/null; done; exec 3>&-;
    rm -rf "$TMP"' EXIT

# A walk of 4 s (160 rows): the first rows of the bundled one.
head -n 165 "$DATA/walk.take" >"$TMP/walk.take"
WALK=$TMP/walk.take
# And one of 8 s (320 rows), for the loop's time.
head -n 325 "$DATA/walk.take" >"$TMP/walk8.take"
BEH=$DATA/stalker.take

# rows TAKE: its data rows.
rows() {
	grep -v '^#' "$1" | tail -n +2
}

# late: the late ticks the summary in $TMP/err counts (0 if none).
late() {
	n=$(grep -o '[0-9]* ticks\{0,1\} late' "$TMP/err" | cut -d' ' -f1)
	echo "${n:-0}"
}

# drops: the output drops the summary in $TMP/err counts, or "none".
drops() {
	n=$(grep -o '[0-9]* output drops\{0,1\}' "$TMP/err" | cut -d' ' -f1)
	echo "${n:-none}"
}

# follows A X TOL: each row of take X not marked lost has main and
# reactor (x, y, dir) within TOL of a row of take A, each at or after the
# one before matched, and the last such row is A's last: "ok", or the
# first row that is not, and how many of A's rows X matched.
follows() {
	rows "$1" >"$TMP/a.rows"
	rows "$2" | awk -F, -v tol="$3" -v arows="$TMP/a.rows" '
	    function off(a, b, d) { d = a - b; return d < 0 ? -d : d }
	    function da(a, b, d) { d = off(a, b); while (d > 3.14159265)
		d = off(d, 6.28318531); return d }
	    function same(i, c) { for (c = 2; c <= 7; c++)
		if ((c == 4 || c == 7 ? da(A[i, c], $c) : off(A[i, c], $c)) > tol)
			return 0
		return 1 }
	    BEGIN { FS = ","; while ((getline line < arows) > 0) {
		split(line, f, ","); n++; for (c = 2; c <= 7; c++) A[n, c] = f[c] }
		j = 1; FS = "," }
	    $8 != "" && $8 != 0 { next }
	    { while (j <= n && !same(j)) j++
	      if (j > n) { print "row " NR " (" $0 ") is none of A from " \
		  last + 1; bad = 1; exit }
	      if (j != last) matched++
	      last = j }
	    END { if (bad) exit; if (n == 0 || last == 0) print "no rows: " \
		n " in A"; else if (last != n) print "ended at A row " last \
		" of " n; else print "ok " matched " of " n }'
}

# A list that names every output.
begin output-list-outputs
run "$PM" --list-outputs
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '^  lines ' "$TMP/out"; then fail "no lines: $(cat "$TMP/out")"
elif "$PM" --list-inputs | grep -q '^  tuio ' &&
    ! { grep -q '^  tuio .*port=3334' "$TMP/out" &&
    grep -q '^  osc ' "$TMP/out"; }; then
	fail "no tuio or osc: $(cat "$TMP/out")"
else ok; fi

# Bad options: one line each, naming the output and what, exit 1; a file
# that is not a named pipe is refused and left as it was.
begin output-options-refused
printf 'kept\n' >"$TMP/kept.txt"
mkfifo "$TMP/unread"
bad=
for c in "nosuch|nosuch: no such output" \
    "lines:colour=red|lines: unknown option 'colour'" \
    "lines:path=$TMP/kept.txt|kept.txt: not a named pipe" \
    "lines:$TMP/unread|unread: nobody reads it"; do
	run "$PM" --headless --input "script:$WALK" --output "${c%%|*}" "$BEH"
	[ $rc -eq 1 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
	    grep -q "${c#*|}" "$TMP/err" ||
	    bad="$bad [${c%%|*}: rc $rc: $(cat "$TMP/err")]"
done
if "$PM" --list-inputs | grep -q '^  tuio '; then
	for c in "tuio:port=0|tuio: port '0': not a port (1 to 65535)" \
	    "tuio:port=http|tuio: port 'http'" \
	    "osc:host=|osc: host= is empty" \
	    "tuio:colour=red|tuio: unknown option 'colour'"; do
		run "$PM" --headless --input "script:$WALK" --output "${c%%|*}"
		[ $rc -eq 1 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
		    grep -q "${c#*|}" "$TMP/err" ||
		    bad="$bad [${c%%|*}: rc $rc: $(cat "$TMP/err")]"
	done
fi
[ "$(cat "$TMP/kept.txt")" = kept ] || bad="$bad [kept.txt changed]"
[ -z "$bad" ] && ok || fail "$bad"

# An empty path (any option given empty) is refused at once on one line
# naming the output, headless or not, before any behaviour is trained;
# the file "" was tried ("lines: : No such file or directory").
begin output-empty-path-refused
bad=
for mode in --headless --ascii; do
	run "$PM" $mode --input "script:$WALK" --output lines:path= "$BEH" \
	    </dev/null
	[ $rc -eq 1 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
	    grep -qxF "puppetmaster: --output lines: path= is empty" \
	    "$TMP/err" || bad="$bad [$mode: rc $rc: $(cat "$TMP/err")]"
done
[ -z "$bad" ] && ok || fail "$bad"

# --output lines into a second instance's --input lines: the second
# records the first's poses, row by row, as the first recorded them.
# Each keeps its own 40 Hz clock, and the reader takes the latest pose of
# its tick: a pose that comes within the clocks' jitter of a tick can
# share a row with the next (a loaded machine merged a fifth of them), so
# half of them are asked for, each exactly.
begin output-lines-round-trip
while :; do
	"$PM" --headless --input "script:$WALK" --output lines \
	    --record "$TMP/first.take" "$BEH" 2>"$TMP/first.err" |
	    "$PM" --headless --input lines --record "$TMP/second.take" \
	    2>"$TMP/err"
	r=$(follows "$TMP/first.take" "$TMP/second.take" 0.0001)
	# A tick more than a period late merges two poses into one row.
	again "${r%% *}" "$(grep -o '[0-9]* ticks\{0,1\} late' \
	    "$TMP/err" "$TMP/first.err")" || break
done
n=$(echo "$r" | awk '$1 == "ok" { print $2 }')
echo "rows matched: $r"
if [ "${r%% *}" != ok ]; then fail "$r"
elif [ "$n" -lt 80 ]; then fail "only $r of the first's rows"
else ok; fi

# A reader that goes ends that output with one message, not the run.
begin output-reader-gone-ends-output-only
"$PM" --headless --input "script:$WALK" --output lines "$BEH" \
    2>"$TMP/err" | head -n 4 >/dev/null
if [ "$(grep -c 'lines: stdout: the reader went' "$TMP/err")" -ne 1 ]; then
	fail "said $(grep -c 'reader went' "$TMP/err") times: $(cat "$TMP/err")"
elif ! grep -q ': 160 rows (4.00 s)' "$TMP/err"; then
	fail "the run did not go on: $(cat "$TMP/err")"
else ok; fi

# on_time OUTPUT...: the walk played with the outputs, in real time; r
# is "ok", or its exit status, or how many of its ticks were late.  An
# output that waits is late on every tick it waits, or holds the run
# for ever; a loaded machine (10 runs on 2 cores) made one run in three
# late by 1 to 4 ticks with or without an output, and one under a CI
# sanitizer build beside a benchmark was late by 1 five times in a row.
# So a run late by 2 ticks of its 320 or fewer is on time; one late by
# a few more (a burst of 8 at most) is run again, up to 5 times.
on_time() {
	tries=0
	while :; do
		# Bounded: an output that waits would hold the run for ever.
		run timeout 30 "$PM" --headless \
		    --input "script:$TMP/walk8.take" "$@" "$BEH"
		tail -n 1 "$TMP/err"
		r=ok
		[ "$(late)" -gt 2 ] && r="$(late) ticks late"
		[ $rc -ne 0 ] && r="rc $rc"
		tries=$((tries + 1))
		[ "$r" = ok ] || [ $rc -ne 0 ] || [ "$(late)" -gt 8 ] ||
		    [ $tries -ge 5 ] && break
		echo "inconclusive ($r): again"
	done
}

# A named pipe its reader does not read: once it is full every tick is
# dropped and counted, and no tick is late.
begin output-stalled-fifo-drops-no-late-tick
rm -f "$TMP/stalled"
mkfifo "$TMP/stalled"
# Held open for reading by this shell, never read; filled at once.
exec 3<>"$TMP/stalled"
dd if=/dev/zero of="$TMP/stalled" bs=4096 count=4096 oflag=nonblock \
    2>/dev/null
on_time --output "lines:$TMP/stalled"
if [ "$r" != ok ]; then fail "$r: $(cat "$TMP/err")"
elif [ "$(drops)" != 320 ]; then fail "drops $(drops): $(cat "$TMP/err")"
else ok; fi

# The same on standard output, which is shared and so never made
# non-blocking (a pipe here; it is polled): the whole walk at once fills
# it, the rest is dropped, and the run ends.
begin output-stalled-stdout-drops
# Emptied first: the case before left it full.
dd if="$TMP/stalled" of=/dev/null bs=4096 iflag=nonblock 2>/dev/null
timeout 30 "$PM" --headless --fast --input "script:$DATA/walk.take" \
    --output lines "$BEH" >&3 2>"$TMP/err"
rc=$?
tail -n 1 "$TMP/err"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ "$(drops)" = none ] || [ "$(drops)" -lt 1 ] ||
    [ "$(drops)" -ge 1200 ]; then
	fail "drops $(drops) of 1200 ticks: $(cat "$TMP/err")"
else ok; fi
exec 3>&-

# Built with liblo, the tuio input's library, or not.
if ! "$PM" --list-inputs | grep -q '^  tuio '; then
	echo "built without liblo: the tuio and osc cases skipped"
	finish
fi
oscdump=$(command -v oscdump)
[ -z "$oscdump" ] && echo "no oscdump (Debian: liblo-tools): its cases pass"

# dump FILE UNTIL OUTPUT [ARGS...]: the walk played with --output
# OUTPUT:port=P and ARGS while liblo's oscdump on a free port P writes
# what it takes, line-buffered, into FILE, until the shell command UNTIL
# holds (10 s at most: it prints as it takes); rc is the run's.  1 with
# why in $r if oscdump never listens.
dump() {
	file=$1 until=$2 spec=$3
	shift 3
	port=$(free_port)
	oscdump -L "$port" >"$file" 2>&1 &
	pid=$!
	if within 10 listening "$port"; then
		run "$PM" --headless --input "script:$WALK" \
		    --output "$spec:port=$port" "$@" "$BEH"
		within 10 sh -c "$until"
		r=
	else
		r="oscdump never listened on $port"
	fi
	kill "$pid"
	wait "$pid" 2>/dev/null
	pid=
	[ -z "$r" ]
}

# bundles FILE: "ok N" if the dump in FILE is TUIO bundles, each source,
# alive 1 2, a set for 1 and 2 (fiducials 0 and 1, positions within the
# stage) and fseq, one time tag each, fseq 1, 2 ... N; else what is not.
bundles() {
	awk '
	    function bad(why) { print "line " NR ": " why ": " $0; err = 1; exit }
	    $1 != tt { if (k != 0 && k != 5) bad("a bundle of " k)
		tt = $1; k = 0 }
	    $2 != "/tuio/2Dobj" { bad("not 2Dobj") }
	    k == 0 && !($3 == "ss" && $4 == "\"source\"") { bad("no source") }
	    k == 1 && !($3 == "sii" && $4 == "\"alive\"" && $5 == 1 && $6 == 2) {
		bad("alive") }
	    (k == 2 || k == 3) && !($3 == "siiffffffff" && $5 == k - 1 &&
		$6 == k - 2 && $7 >= 0 && $7 <= 1 && $8 >= 0 && $8 <= 1) {
		bad("set") }
	    k == 4 && !($3 == "si" && $4 == "\"fseq\"" && $5 == ++n) {
		bad("fseq, not " n) }
	    { k++ }
	    END { if (!err) { if (k != 5) print "a last bundle of " k
		else print "ok " n } }' "$1"
}

begin output-tuio-oscdump-bundle-per-tick
if [ -z "$oscdump" ]; then ok
elif ! dump "$TMP/dump" "grep -q '\"fseq\" 160\$' '$TMP/dump'" tuio; then
	fail "$r"
else
	r=$(bundles "$TMP/dump")
	if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
	elif [ "$r" != "ok 160" ]; then fail "$r"
	elif [ "$(drops)" != 0 ]; then fail "drops $(drops)"
	else ok; fi
fi

# One instance's tuio output is another's tuio input: the second records
# the first's characters within 0.01 units, row by row (half of them at
# least, as with lines).
begin output-tuio-round-trip
port=$(free_port)
"$PM" --headless --input "tuio:port=$port" --duration 600 \
    --record "$TMP/received.take" 2>"$TMP/received.err" &
pid=$!
if ! within 10 listening "$port"; then
	fail "the receiver never listened: $(cat "$TMP/received.err")"
else
	run "$PM" --headless --input "script:$WALK" --output "tuio:port=$port" \
	    --record "$TMP/sent.take" "$BEH"
	# Stopped once the take holds the rows of the last pose sent (it
	# writes a second's rows at a time): the receiver's timeout marks
	# the rows after it lost.
	within 10 sh -c "grep -q ',3\$' '$TMP/received.take'"
	kill -TERM "$pid"
	wait "$pid"
	pid=
	r=$(follows "$TMP/sent.take" "$TMP/received.take" 0.01)
	n=$(echo "$r" | awk '$1 == "ok" { print $2 }')
	echo "rows matched within 0.01: $r"
	if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
	elif [ "${r%% *}" != ok ]; then fail "$r"
	elif [ "$n" -lt 80 ]; then fail "only $r of the sent rows"
	else ok; fi
fi

# Outputs to a port nobody listens on: the sends refused are dropped and
# counted, and the loop keeps its time; why, once for each output, at the
# end (the summary only counted them).
begin output-unreachable-host-no-late-tick
closed=$(free_port)
on_time --output "tuio:port=$closed" --output "osc:port=$closed"
why=
for o in tuio osc; do
	[ "$(grep -c "^puppetmaster: $o: 127\.0\.0\.1 port $closed: Connection refused (the first of [1-9][0-9]* drops)\$" \
	    "$TMP/err")" -eq 1 ] || why="$why $o"
done
if [ "$r" != ok ]; then fail "$r: $(cat "$TMP/err")"
elif [ "$(drops)" = none ] || [ "$(drops)" -lt 1 ]; then
	fail "drops $(drops): $(cat "$TMP/err")"
elif [ -n "$why" ]; then fail "not said once for$why: $(cat "$TMP/err")"
else ok; fi

# The osc output's messages, as oscdump reads them.
begin output-osc-messages
if [ -z "$oscdump" ]; then ok
elif ! dump "$TMP/osc" "[ \$(grep -c reactor/2 '$TMP/osc') -ge 160 ]" osc \
    --reactor "$BEH"; then
	fail "$r"
else
	r=$(awk '$2 == "/puppetmaster/main" && $3 == "fff" { m++ }
	    $2 == "/puppetmaster/reactor/1" && $3 == "fff" { r++ }
	    $2 == "/puppetmaster/reactor/2" && $3 == "fff" { r2++ }
	    END { print m + 0, r + 0, r2 + 0, NR }' "$TMP/osc")
	last=$(rows "$WALK" | tail -n 1 | awk -F, '{ printf "%.4f", $2 }')
	if [ "$r" != "160 160 160 480" ]; then fail "main, reactors, all: $r"
	elif ! grep '/puppetmaster/main' "$TMP/osc" | tail -n 1 |
	    awk -v x="$last" '{ d = $4 - x; exit !(d < 0.001 && -d < 0.001) }'
	then
		fail "the last main is not at x $last: $(tail -n 3 "$TMP/osc")"
	else ok; fi
fi

finish
