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

# Replacing a file drops setuid and setgid: what is written is not the
# program that was there.
begin output-replacing-a-setuid-file-drops-the-bits
cp "$D/walk.take" "$TMP/s.take" && chmod 6755 "$TMP/s.take"
run "$PM" synth -o "$TMP/s.take" "$D/stalker.take" "$D/walk.take"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ "$(stat -c %a "$TMP/s.take")" != 755 ]; then
	fail "mode $(stat -c %a "$TMP/s.take"), want 755"
else ok; fi

# --- inputs ---

finish
