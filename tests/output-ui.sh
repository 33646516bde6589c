#!/bin/sh
# SPDX-License-Identifier: ISC
# The outputs in the terminal interface (issue 36): poses go out while
# the user plays, what the reader does not take is counted on the status
# line, a reader that goes is said once and the interface goes on, and
# standard output, the terminal's, is refused.
. "${TOP_SRCDIR:?}/tests/ui-lib.sh"

export HOME="$TMP/home" XDG_DATA_HOME="$TMP/data" XDG_CONFIG_HOME="$TMP/config"
export LC_ALL=C COLUMNS=80 TZ=UTC
reader=
trap 'for p in $reader; do kill "$p" 2>/dev/null; done;
    T kill-server 2>/dev/null; rm -rf "$TMP"' EXIT

# Every spelling that leaves out the path writes standard output (the
# output says so, not its name spelt one way): "lines:," too.
for spec in lines lines: lines:,; do
	begin "output-ui-stdout-refused-$spec"
	run env TERM=xterm "$PM" --takes-dir "$TMP/takes" --output "$spec"
	if [ $rc -ne 1 ] || [ "$(wc -l <"$TMP/err")" -ne 1 ] ||
	    ! grep -qx "puppetmaster: --output lines: standard output is the terminal's; give lines:path=FIFO, or use --headless" \
	    "$TMP/err"; then
		fail "rc $rc: $(cat "$TMP/err")"
	else ok; fi
done

# A reader that reads a while, then goes: the poses came as lines while
# it read; then one message, and the interface plays on.
begin output-ui-reader-goes
mkfifo "$TMP/poses"
cat "$TMP/poses" >"$TMP/got" &
reader=$!
start -- --output "lines:$TMP/poses"
if ! wait_for 'PLAY'; then fail "no PLAY"
else
	T send-keys -t pm Right Right Right
	deadline=$(($(date +%s) + 10))
	until [ "$(grep -c '^main ' "$TMP/got")" -ge 40 ] ||
	    [ "$(date +%s)" -gt "$deadline" ]; do
		sleep 0.1
	done
	kill "$reader"
	reader=
	if [ "$(grep -c '^main ' "$TMP/got")" -lt 40 ]; then
		fail "$(grep -c '^main ' "$TMP/got") main lines in 10 s"
	elif ! grep -q '^reactor [0-9.]* [0-9.]* [-0-9.]*$' "$TMP/got"; then
		fail "no reactor line: $(head -n 2 "$TMP/got")"
	elif ! wait_for 'lines: .*poses: the reader went'; then
		fail "not said"
	else
		# Still playing: the clock on the status line goes on.
		t1=$(screen | head -n 1 | grep -o '[0-9.]*s ')
		sleep 1
		t2=$(screen | head -n 1 | grep -o '[0-9.]*s ')
		[ "$t1" != "$t2" ] && ok || fail "stopped at $t1"
	fi
fi

# A port nobody listens on: the drops are counted on the status line.
begin output-ui-drops-on-status-line
if ! "$PM" --list-inputs | grep -q "^  tuio "; then
	echo "built without liblo: skipped"
	ok
else
	start -- --output "tuio:port=$(free_port)"
	if wait_for 'drops [0-9]+'; then ok
	else fail "no drops on the status line"; fi
fi

finish
