#!/bin/sh
# SPDX-License-Identifier: ISC
# The interface's part of the catalogue of ways a user's work was lost
# (issue 32), in tmux at 80x24 as a person would meet them: each case
# failed on the program before the fix.  See nothing-lost.sh.
. "${TOP_SRCDIR:?}/tests/ui-lib.sh"
export HOME="$TMP/home" XDG_DATA_HOME="$TMP/xdg" LC_ALL=C.UTF-8 TZ=UTC
mkdir -p "$HOME"

# --- review, trim, load and recording names ---

# fresh: an empty takes folder and the program playing in it.
fresh() {
	rm -rf "$TAKES"
	mkdir -p "$TAKES"
	start -- --ascii
	wait_for 'PLAY' || fail "start"
}

# record_both: a simultaneous recording, left under review.
record_both() {
	record_simultaneous
	keys Space
	wait_for 'recording both' || fail "recording"
	press d 40
	keys Space
	wait_for 'Enter accept' || fail "no review"
}

# save_review NAME: s in review, the name typed, Enter.
save_review() {
	keys s
	wait_for 'save as: ' || fail "no save prompt"
	keys -l "$1"
	keys Enter
	wait_for "saved as $1" || fail "not saved as $1"
}

# A take saved from the review is the user's: x and r (retry) in the
# review leave it; before the fix both deleted it, unasked.
for key in x r; do
	begin "review-$key-keeps-saved-take"
	fresh
	record_both
	save_review short1
	keys "$key"
	wait_for 'short1 is kept' 5 || fail "no word that it was kept"
	[ -f "$TAKES/short1.take" ] && ok || fail "short1.take gone: $(ls "$TAKES")"
done

# The unsaved recording is still discarded by x: only it.
begin review-x-discards-unsaved
fresh
record_both
keys x
if wait_for 'discarded rec-' 5; then
	[ -z "$(ls "$TAKES")" ] && ok || fail "left: $(ls "$TAKES")"
else fail "not discarded"; fi

# The delete question in the takes list names the take it deletes.
begin delete-asks-naming-the-take
fresh
record_both
save_review short2
keys t
wait_for 'short2' || fail "not listed"
keys x
if wait_for 'delete short2\? \(y/n\)' 5; then
	keys n
	wait_for 'not deleted' && [ -f "$TAKES/short2.take" ] && ok ||
	    fail "deleted on n"
else fail "the question does not name short2"; fi

# paused.take: 3 s walking, 4 s both standing, 3 s walking, tuned.
awk 'BEGIN {
	print "# puppetmaster take v1"; print "# rate: 40"
	print "# stage: 100 60"; print "# name: paused"
	print "# param: smooth 2"; print "# tuned: 0.1 0.2 5"
	print "t,main_x,main_y,main_dir,reactor_x,reactor_y,reactor_dir"
	x = 10
	for (i = 0; i < 400; i++) {
		if (i < 120 || i >= 280) x += 0.25
		printf "%.3f,%.4f,30,0,%.4f,20,0\n", i / 40, x, x - 5
	}
}' >"$TMP/paused.take"

# i in the takes list asks, saying what it takes out; n leaves all as
# it was; y writes the trimmed take beside the original, untuned.
# Before the fix i rewrote the take at once and kept its # tuned: line.
begin trim-asks-and-writes-beside
fresh
cp "$TMP/paused.take" "$TAKES/paused.take"
keys t
wait_for 'paused' || fail "not listed"
keys i
if ! wait_for 'trim 1 pause \([0-9.]+ s\) out of paused into a copy\? \(y/n\)' 5
then fail "no question"
else
	keys n
	wait_for 'not trimmed' || fail "n"
	[ "$(ls "$TAKES")" = paused.take ] || fail "n wrote: $(ls "$TAKES")"
	keys i
	wait_for '\(y/n\)' && keys y
	wait_for 'trimmed paused into paused-trimmed \(paused kept\)' ||
	    fail "no word of the copy"
	t="$TAKES/paused-trimmed.take"
	if ! cmp -s "$TMP/paused.take" "$TAKES/paused.take"; then
		fail "the original changed"
	elif [ ! -f "$t" ]; then fail "no copy: $(ls "$TAKES")"
	elif grep -q '^# \(tuned\|param\):' "$t"; then
		fail "copy still tuned: $(grep '^#' "$t")"
	elif [ "$(grep -c '^[0-9]' "$t")" -ge 400 ]; then fail "not trimmed"
	else ok; fi
fi

# A FIFO given to l is refused at once; before the fix the interface
# waited on it for a writer until Ctrl-C.
begin load-fifo-refused
fresh
mkfifo "$TMP/pipe.take"
keys t
wait_for 'TAKES' || fail "no list"
keys l
wait_for 'load file: ' || fail "no prompt"
keys -l "$TMP/pipe.take"
keys Enter
if wait_for 'pipe.take: not a regular file' 5; then
	keys p
	wait_for 'PLAY' && ok || fail "not answering"
else fail "no refusal"; fi

# A take whose last row a crash cut short loads with its whole rows, and
# the interface says what was left out (it was refused whole before).
begin load-cut-take-says-so
fresh
head -c -9 "$TOP_SRCDIR/data/stalker.take" >"$TMP/cut.take"
keys t
wait_for 'TAKES' || fail "no list"
keys l
wait_for 'load file: ' || fail "no prompt"
keys -l "$TMP/cut.take"
keys Enter
wait_for 'cut.take:[0-9]+: last row cut short' 5 && ok ||
    fail "no warning: $(screen | tail -n 3)"

# A FIFO in the takes folder does not hang the list.
begin takes-list-with-fifo
fresh
cp "$TMP/paused.take" "$TAKES/paused.take"
mkfifo "$TAKES/pipe.take"
keys t
wait_for 'paused' 5 && ok || fail "the list hangs"

# names_taken: dangling links at the next seconds' recording names, as a
# link left there (or another interface) would take them.
names_taken() {
	now=$(date +%s)
	for s in 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15; do
		n=$(date -u -d "@$((now + s))" +rec-%Y%m%d-%H%M%S)
		ln -s "$TMP/nowhere/$n" "$TAKES/$n.take"
		ln -s "$TMP/nowhere/$n-path" "$TAKES/$n-path.take"
	done
}

# A dangling link at a recording's name does not block recording: the
# name counts as taken (-2), and the link is not followed.
begin recording-name-past-dangling-link
fresh
names_taken
keys r
wait_for 'ready \(sequential\)' || fail "record mode"
keys Space
if wait_for 'recording to rec-[0-9]+-[0-9]+-2-path' 5; then
	press Up 30
	keys Space
	wait_for 'path done' || fail "no pass 2"
	keys Space
	wait_for 'recording the reactor' || fail "reactor pass"
	wait_for 'Enter accept' 15 || fail "no review"
	if [ -e "$TMP/nowhere" ]; then fail "a link was followed"
	elif ls "$TAKES" | grep -q -- '-2-path\.take$'; then
		fail "the path's file left: $(ls "$TAKES" | grep -- -2)"
	elif ! ls "$TAKES" | grep -q -- '-2\.take$'; then
		fail "no take: $(ls "$TAKES" | grep -- -2)"
	else ok; fi
else fail "not recording: $(screen | tail -n 1)"; fi

# Another interface takes the name between the path and the reactor's
# pass: the take goes to the next name, the other's file is left, and
# no -path.take stays behind.  Before the fix every Space said "File
# exists".
begin recording-name-taken-meanwhile
fresh
keys r
wait_for 'ready \(sequential\)' || fail "record mode"
keys Space
wait_for 'recording the path' || fail "not recording"
press Up 30
keys Space
wait_for 'path done' || fail "no pass 2"
p=$(cd "$TAKES" && ls *-path.take 2>/dev/null)
name=${p%-path.take}
echo other >"$TAKES/$name.take"
keys Space
if wait_for 'recording the reactor' 5 && wait_for 'Enter accept' 15; then
	if [ "$(cat "$TAKES/$name.take")" != other ]; then
		fail "the other's take overwritten"
	elif [ -e "$TAKES/$p" ]; then fail "$p left behind"
	elif [ ! -f "$TAKES/$name-2.take" ]; then fail "no $name-2: $(ls "$TAKES")"
	else ok; fi
else fail "the reactor's pass did not start: $(screen | tail -n 1)"; fi

finish
