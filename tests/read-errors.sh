#!/bin/sh
# SPDX-License-Identifier: ISC
# An input that fails to read part-way, without a terminal: the run says
# which input and why on one line and ends non-zero, and what it
# recorded until then is kept whole.  The read error comes from
# eio-shim.c (standard input gives EIO_BYTES bytes, then EIO); the
# interface's case is in read-errors-ui.sh.
. "${TOP_SRCDIR:?}/tests/lib.sh"
export HOME="$TMP/home" XDG_DATA_HOME="$TMP/xdg" LC_ALL=C TZ=UTC
unset TERM COLUMNS
mkdir -p "$HOME"
D=${PUPPETMASTER_DATADIR:?}
SHIM=$TOP_BUILDDIR/tests/.libs/eio-shim.so

# feed: a main pose every 50 ms for 2 s, as a live tracker sends them;
# 16 bytes a line.
feed() {
	i=0
	while [ $i -lt 40 ]; do
		echo "main $((5 + i % 10)).5 5.25 0"
		sleep 0.05
		i=$((i + 1))
	done
}

# A read error after 7 lines and a half (120 bytes): line 8 is where it
# failed.
begin lines-read-error-is-said-and-fails
if [ ! -f "$SHIM" ]; then
	echo "[  SKIPPED ] $case_name: no $SHIM (shared objects not built)"
else
	feed | env EIO_BYTES=120 LD_PRELOAD="$SHIM" \
	    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0" \
	    "$PM" --headless --input lines --record "$TMP/rec.take" \
	    "$D/stalker.take" >"$TMP/out" 2>"$TMP/err"
	rc=$?
	said=$(grep -c 'Input/output error' "$TMP/err")
	if [ $rc -eq 0 ]; then fail "exit 0: $(cat "$TMP/err")"
	elif [ "$said" -ne 1 ]; then fail "said $said times: $(cat "$TMP/err")"
	elif ! grep -qx 'puppetmaster: lines: stdin:8: read error: Input/output error' \
	    "$TMP/err"; then fail "message: $(cat "$TMP/err")"
	elif grep -q '[1-9][0-9]* bad input' "$TMP/err"; then
		fail "the error counted as a bad line: $(cat "$TMP/err")"
	else ok; fi
fi

# What came before the error is recorded and the take reads back whole,
# with the rows the summary said.
begin lines-read-error-keeps-the-take
if [ ! -f "$SHIM" ]; then
	echo "[  SKIPPED ] $case_name: no $SHIM (shared objects not built)"
elif ! "$PM" info "$TMP/rec.take" >"$TMP/info" 2>"$TMP/info-err"; then
	fail "unreadable: $(cat "$TMP/info-err")"
else
	rows=$(sed -n 's/^rows: *\([0-9]*\).*/\1/p' "$TMP/info")
	said=$(sed -n 's/^puppetmaster: \([0-9]*\) rows* .*/\1/p' "$TMP/err")
	if [ -z "$rows" ] || [ "$rows" -lt 1 ]; then fail "no rows: $(cat "$TMP/info")"
	elif [ "$rows" != "$said" ]; then fail "$rows rows, the summary said $said"
	elif ! grep -q "recorded in $TMP/rec.take" "$TMP/err"; then
		fail "not said: $(cat "$TMP/err")"
	else ok; fi
fi

# The end of the input is no error: the same feed, whole, exits 0.
begin lines-end-is-no-error
feed | "$PM" --headless --input lines --record "$TMP/whole.take" \
    "$D/stalker.take" >"$TMP/out" 2>"$TMP/err"
rc=$?
if [ $rc -ne 0 ]; then fail "exit $rc: $(cat "$TMP/err")"
elif grep -q 'error' "$TMP/err"; then fail "an error said: $(cat "$TMP/err")"
else ok; fi

# A named pipe kept open for the next writer (keep) that cannot be opened
# again when its writer goes (removed meanwhile) fails too: said on one
# line, exit 1, the take kept; it used to end as if asked to, exit 0.
begin lines-keep-cannot-reopen-fails
mkfifo "$TMP/fifo"
"$PM" --headless --duration 20 --input "lines:$TMP/fifo,keep" \
    --record "$TMP/kept.take" "$D/stalker.take" >"$TMP/out" 2>"$TMP/err" &
pm=$!
{
	for i in 1 2 3 4 5 6 7 8 9 10; do
		echo "main $((5 + i)).5 5.25 0"
		sleep 0.05
	done
	rm "$TMP/fifo"
} >"$TMP/fifo"
wait $pm
rc=$?
if [ $rc -eq 0 ]; then fail "exit 0: $(cat "$TMP/err")"
elif ! grep -qxF "puppetmaster: lines: $TMP/fifo: cannot open it again for the next writer: No such file or directory" \
    "$TMP/err"; then fail "message: $(cat "$TMP/err")"
elif ! "$PM" info "$TMP/kept.take" >/dev/null 2>&1; then
	fail "the take is not kept: $(cat "$TMP/err")"
else ok; fi

# keep waits for a pipe's next writer; on a regular file it replayed the
# file from its start at each end, for good: refused at start instead.
begin lines-keep-on-a-file-refused
feed >"$TMP/feed.lines"
run "$PM" --headless --duration 2 --input "lines:$TMP/feed.lines,keep" \
    "$D/stalker.take"
if [ $rc -ne 1 ] || [ "$(wc -l <"$TMP/err")" -ne 1 ] ||
    ! grep -qF "lines: $TMP/feed.lines: keep waits for a named pipe" \
    "$TMP/err"; then fail "rc $rc: $(cat "$TMP/err")"
else ok; fi

finish
