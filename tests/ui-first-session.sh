#!/bin/sh
# SPDX-License-Identifier: ISC
# The README's first session at 80x24, as docs/notes/first-session.md
# walks it: each case is a surprise of that walk-through, and failed on
# the program before the fix.
. "${TOP_SRCDIR:?}/tests/ui-lib.sh"

# message: the panel's last line, where the message of the moment is.
message() { screen | sed -n 24p; }

rm -rf "$TAKES"
mkdir -p "$TAKES"
# A take of the user's that a rename must not overwrite.
cp "$TOP_SRCDIR/data/bully.take" "$TAKES/other.take"
start -- --ascii
wait_for 'stalker \(tuned\)  PLAY' || fail start

# While the reactor is performed the message says so, and the keys for
# it, not the path pass's "Space: perform the reactor while it replays".
begin reactor-pass-says-what-now
keys r
wait_for 'RECORD: ready' || fail "no record mode"
keys Space
wait_for 'recording the path' || fail "not recording"
press Up 20
sleep 1
press Left 20
keys Space
wait_for 'path done, ready for the reactor' || fail "no pass 2"
keys Space
if wait_for 'recording the reactor' &&
    wait_for '^the path replays \([0-9.]+ s\): perform the reactor with arrows/WASD; Space stops *$' 3; then
	ok
else fail "message: $(message)"; fi

# Under review, the header names the recording, not the old behaviour.
begin review-header-names-the-recording
press Down 20
if wait_for 'Enter accept and play' 15; then
	wait_for '^ rec-[0-9]+-[0-9]+  RECORD: review' 3 && ok ||
	    fail "header: $(screen | head -n 1)"
else fail "no review"; fi

# Enter says what the accepted behaviour does, in the words the first
# screen uses (take_describe()), the header naming it.
begin accept-says-what-it-does
keys Enter
if wait_for '^ rec-[0-9-]+  PLAY'; then
	wait_for '^accepted, saved: [0-9]+ units (behind you|in front of you|from you), (facing you|looking where it goes), (stays|moves on) when you stop *$' 3 &&
	    ok || fail "message: $(message)"
else fail "not playing the recording"; fi

# The takes list's hint says what s does: the accepted take is saved
# already, so s renames it (its hint no longer "save active").
begin takes-hint-says-s-renames
keys t
wait_for 'TAKES' || fail "no takes list"
wait_for '^s rename active  Enter use  v replay  n rename' 3 && ok ||
    fail "hint: $(screen | sed -n 23p)"

# s on the accepted take, saved already, renames its one file: never
# onto another take, and no second copy beside it.
begin save-renames-the-saved-take
rec=$(ls "$TAKES" | grep '^rec-.*\.take$')
keys s
if wait_for 'save as: |rename to: ' 3; then
	keys -l other
	keys Enter
	wait_for "take 'other' already exists" 3 ||
	    fail "rename onto other: $(message)"
	cmp -s "$TOP_SRCDIR/data/bully.take" "$TAKES/other.take" ||
	    fail "other.take changed"
	keys s
	wait_for "^saved as ${rec%.take}; rename to: ${rec%.take}" 3 ||
	    fail "prompt: $(message)"
	keys -l my-walk
	keys Enter
	if wait_for '^ my-walk  TAKES' && wait_for '\*my-walk +behaviour'; then
		[ "$(ls "$TAKES" | sort | tr '\n' ' ')" = "my-walk.take other.take " ] &&
		    ok || fail "files: $(ls "$TAKES" | tr '\n' ' ')"
	else fail "not renamed: $(message)"; fi
else fail "no prompt: $(message)"; fi

# The overlay says once that any other key closes it, and X, which it
# lists under "Any time" as quit, quits from it.
# On a bundled behaviour, not saved as a take of the user's, s saves.
begin takes-hint-says-s-saves
start -- --ascii
wait_for 'PLAY' || fail start
keys t
wait_for 'TAKES' || fail "no takes list"
wait_for '^s save active  Enter use  v replay  n rename' 3 && ok ||
    fail "hint: $(screen | sed -n 23p)"

begin help-closes-said-once
keys '?'
if wait_for 'Puppet Master keys'; then
	n=$(screen | sed -n 2,21p | grep -c 'any other key closes')
	[ "$n" -eq 1 ] && ok || fail "said $n times"
else fail "no help"; fi

begin help-x-quits
wait_for '^  Any time +\? F1 help +X F10 quit' || fail "X not listed"
keys X
wait_for '^EXITED 0' 5 && ok || fail "did not quit: $(screen | head -n 1)"

finish
