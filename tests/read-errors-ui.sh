#!/bin/sh
# SPDX-License-Identifier: ISC
# An input that fails to read, in the interface: the message says which
# input, where and why, and the program goes on (read-errors.sh has the
# headless cases).  eio-shim.c gives the named pipe EIO_BYTES bytes,
# then EIO.
. "${TOP_SRCDIR:?}/tests/ui-lib.sh"

SHIM=$TOP_BUILDDIR/tests/.libs/eio-shim.so

# message: the panel's last line, where the message of the moment is.
message() { screen | sed -n 24p; }

# One whole line (13 bytes), then the error in the line after it.
begin lines-read-error-is-said
if [ ! -f "$SHIM" ]; then
	echo "[  SKIPPED ] $case_name: no $SHIM (shared objects not built)"
else
	mkfifo "$TMP/eio-fifo"
	exec 7<>"$TMP/eio-fifo"
	start EIO_NAME=eio-fifo EIO_BYTES=13 LD_PRELOAD="$SHIM" \
	    ASAN_OPTIONS=verify_asan_link_order=0 -- \
	    --ascii --input "lines:$TMP/eio-fifo"
	wait_for 'PLAY' || fail start
	printf 'main 10 10 0\nmain 20 20 0\n' >&7
	if wait_for "^input lines: $TMP/eio-fifo:2: read error: Input/output error *\$" 5
	then
		# An error, not a bad line; and still answering.
		screen | head -n 1 | grep -q ' bad [0-9]' &&
		    fail "counted as bad: $(screen | head -n 1)"
		keys t
		wait_for 'TAKES' && ok || fail "not answering"
	else fail "message: $(message)"; fi
	exec 7>&-
fi

finish
