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
