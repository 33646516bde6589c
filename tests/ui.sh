#!/bin/sh
# SPDX-License-Identifier: ISC
# End to end: the real interface in tmux, read off the screen.
. "${TOP_SRCDIR:?}/tests/ui-lib.sh"

begin startup-screen
start -- --ascii
# The frame rate is measured over a second: before that it says "--",
# not a rate of 0 that reads as a frozen screen.
wait_for 'stalker \(tuned\)  PLAY' && ! screen | grep -q ' 0 fps' ||
    fail "frame rate before a second: $(screen | head -n 1)"
if wait_for 'stalker \(tuned\)  PLAY' && wait_for 'p play  r record  v replay  t takes' &&
    wait_for 'arrows/WASD move' &&
    wait_for '^stalker: 8 units behind you, facing you, stays when you stop$' &&
    screen | grep -q '^         +-----'; then
	[ "$(glyphs | wc -l)" -eq 2 ] && ok || fail "want 2 glyphs: $(glyphs)"
else fail "start-up screen"; fi

begin keys-move-main-reactor-answers
before=$(glyphs)
press Right 40
sleep 0.5
after=$(glyphs)
# The rightmost glyph is the main character walking east; the reactor
# came along behind it (both moved, and they stay close).
bx=$(echo "$before" | sort -n | tail -n 1 | cut -d' ' -f1)
ax=$(echo "$after" | sort -n | tail -n 1 | cut -d' ' -f1)
rx0=$(echo "$before" | sort -n | head -n 1 | cut -d' ' -f1)
rx1=$(echo "$after" | sort -n | head -n 1 | cut -d' ' -f1)
if [ "$(echo "$after" | wc -l)" -ne 2 ]; then fail "glyphs: $after"
elif [ "$ax" -le $((bx + 10)) ]; then fail "main did not move: $bx -> $ax"
elif [ "$rx1" -le $((rx0 + 5)) ]; then fail "reactor did not follow: $rx0 -> $rx1"
elif [ $((ax - rx1)) -gt 15 ]; then fail "reactor left behind: $ax vs $rx1"
else ok; fi

# The pointer, as xterm's any-motion tracking reports it (X10 encoding:
# ESC [ M, 32 + 35 for "moved, no button", 33 + column, 33 + row).
begin mouse-pointer-leads
mouse=$(printf '\033[M%b%b%b' '\0103' "\\0$(printf %o $((33 + 65)))" \
    "\\0$(printf %o $((33 + 4)))")
keys -l "$mouse"
deadline=$(( $(date +%s) + 10 ))
hit=
while [ "$(date +%s)" -le "$deadline" ] && [ -z "$hit" ]; do
	hit=$(glyphs | awk '$1 >= 64 && $1 <= 66 && $2 >= 3 && $2 <= 5')
	sleep 0.1
done
[ -n "$hit" ] && ok || fail "nothing reached the pointer: $(glyphs)"

# The ? overlay, from the key table: at 80x24 all of it, first heading
# to last, with nothing to scroll; any other key closes it.
begin help-overlay
keys '?'
if wait_for 'Puppet Master keys' && wait_for 'any other key closes the help' &&
    wait_for '^  Any time +\? F1 help' && wait_for '  y yes  n/Esc no *$' &&
    wait_for 'Up/Down scroll  PgUp/PgDn a page'; then
	keys z
	wait_gone 'Puppet Master keys' && wait_for 'arrows/WASD move' && ok ||
	    fail "help did not close"
else fail "no help"; fi

begin record-accept-play
keys r
wait_for 'RECORD: ready \(sequential\)' || fail "no record mode"
# Its hints are wider than 80 columns: the line ends with the last whole
# one, not with a label cut from its help ("Q/E turn  mouse").
wait_for 'arrows/WASD move  Q/E turn *$' ||
    fail "record hints: $(screen | grep 'Space start/stop')"
keys Space
wait_for 'recording the path' || fail "not recording"
press Up 30
press Left 30
keys Space
wait_for 'path done, ready for the reactor' || fail "no pass 2"
keys Space
wait_for 'recording the reactor' || fail "reactor pass"
press Down 40
if wait_for 'Enter accept and play' 15; then
	keys Enter
	if wait_for 'rec-[0-9-]*  PLAY' && wait_for 'accepted'; then
		n=$(ls "$TAKES" | grep -c '^rec-.*\.take$')
		press Right 20
		[ "$n" -eq 1 ] && wait_glyphs 2 && ok ||
		    fail "takes: $(ls "$TAKES"), glyphs: $(glyphs)"
	else fail "not playing the new take"; fi
else fail "no review"; fi

begin takes-list-save-and-load
keys t
if wait_for 'TAKES' && wait_for 'rec-[0-9-]* +behaviour'; then
	keys s
	# The accepted take is saved already: s renames it.
	wait_for 'rename to: ' || fail "no prompt"
	keys C-u
	for i in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22; do
		keys BSpace
	done
	keys -l 'shy-one'
	keys Enter
	if wait_for 'shy-one +behaviour' && [ -f "$TAKES/shy-one.take" ]; then
		keys Down
		keys Up
		keys Enter
		wait_for 'PLAY' && ok || fail "could not use the saved take"
	else fail "not saved: $(ls "$TAKES")"; fi
else fail "takes list"; fi

begin quit-restores
keys X
wait_for 'EXITED 0' && ok || fail "did not exit cleanly"

# A dropped connection during a recording: the take stays on disk.
begin sighup-keeps-recording
rm -rf "$TAKES"
start -- --ascii
wait_for 'PLAY' || fail "start"
record_simultaneous
keys Space
wait_for 'recording both' || fail "recording"
press d 40
press Left 40
sleep 1.2
stop_server		# the terminal goes away: SIGHUP
sleep 1
f=$(ls "$TAKES"/rec-*.take 2>/dev/null | head -n 1)
if [ -z "$f" ]; then fail "no take on disk: $(ls "$TAKES")"
else
	run "$PM" info "$f"
	rows=$(sed -n 's/^rows: *//p' "$TMP/out")
	if [ $rc -ne 0 ]; then fail "take does not read: $(cat "$TMP/err")"
	elif ! grep -q 'behaviour' "$TMP/out"; then fail "no reactor in it"
	elif [ "${rows:-0}" -lt 80 ]; then fail "only ${rows:-0} rows"
	# The program itself is gone (a zombie has no command line to match).
	elif pgrep -f -- "^$PM --takes-dir $TAKES" >/dev/null; then
		fail "still running"
	else ok; fi
fi

# SIGTERM and Ctrl-C end cleanly with 128 + the signal; a crash
# (SIGSEGV) loses at most the last second.
for sig in TERM INT SEGV; do
	begin "sig$sig-keeps-recording"
	rm -rf "$TAKES"
	start -- --ascii
	wait_for 'PLAY' || fail start
	keys r
	keys Tab
	keys Space
	wait_for 'recording both' || fail "recording"
	press d 50
	sleep 0.5
	case $sig in
	INT) keys C-c; want=130 ;;
	TERM) pkill -TERM -f -- "^$PM --takes-dir $TAKES"; want=143 ;;
	SEGV) pkill -SEGV -f -- "^$PM --takes-dir $TAKES"; want=139 ;;
	esac
	# At the start of its line: the terminal's line modes are back too.
	if wait_for "^EXITED $want" 30; then
		f=$(ls "$TAKES"/rec-*.take 2>/dev/null | head -n 1)
		run "$PM" info "${f:-none}"
		rows=$(sed -n 's/^rows: *//p' "$TMP/out")
		# The terminal is back to its main screen: no stage left.
		if screen | grep -q '^ *+------'; then fail "screen not restored"
		elif [ $rc -eq 0 ] && [ "${rows:-0}" -ge 40 ]; then ok
		else fail "take: rc $rc rows ${rows:-0} $(cat "$TMP/err")"; fi
	else fail "exit status"; fi
done

begin resize-relayout
start -- --ascii
wait_for 'PLAY' || fail start
T resize-window -t pm -x 100 -y 30
if wait_for '^ {5,}\+-{80}\+$'; then
	T resize-window -t pm -x 30 -y 10
	if wait_for 'Terminal too small:' && wait_for '30x10, need 40x12'; then
		# Narrower than the line: it breaks, and still says what it needs.
		T resize-window -t pm -x 20 -y 6
		if wait_for '^ *20x6, need 40x12'; then
			T resize-window -t pm -x 80 -y 24
			wait_for '^         \+-{60}\+$' && wait_for 'p play' &&
			    ok || fail "not back"
		else fail "the size it needs cut off at 20x6"; fi
	else fail "no too-small message"; fi
else fail "no wider stage"; fi

# On a small terminal the overlay scrolls: Down a line, PgDn a page, no
# further than its last line; Up back to the first.
begin help-overlay-scrolls
start -- --ascii
wait_for 'PLAY' || fail start
T resize-window -t pm -x 60 -y 14
keys '?'
if ! wait_for 'lines 1-8 of [0-9]+: Up/Down scroll'; then fail "no scroll bar"
else
	total=$(screen | sed -n 's/.*lines 1-8 of \([0-9]*\):.*/\1/p')
	keys Down
	if ! wait_for 'lines 2-9 of'; then fail "Down did not scroll"
	elif ! screen | grep -q '^ *T trail'; then fail "not one line down"
	else
		for i in 1 2 3 4 5; do keys NPage; done
		if ! wait_for "lines $((total - 7))-$total of $total"; then
			fail "PgDn not to the end"
		elif ! screen | grep -q 'any other key closes the help'; then
			fail "last line not shown"
		else
			for i in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24; do
				keys Up
			done
			wait_for 'lines 1-8 of' && screen | grep -q '^  Any time' &&
			    ok || fail "Up not back to the top"
		fi
	fi
fi

begin ascii-under-lang-c
start LANG=C LC_ALL=C --
if wait_for 'PLAY'; then
	if screen | grep -q '+------' && ! screen | LC_ALL=C grep -aq "$(printf '\342')"; then
		ok
	else fail "not ASCII: $(screen | head -n 3)"; fi
else fail start; fi

begin unicode-arrows
start -- 
if wait_for 'PLAY' && screen | LC_ALL=C grep -aq "$(printf '\342\206')"; then ok
else fail "no arrows"; fi

begin further-reactors
"$MAKE_TAKES" circler 20 5 "$TMP/circle.take" || exit 1
start -- --ascii --reactor "$TMP/circle.take"
if wait_for 'stalker.*  PLAY .*you >  1 stalker  2 circler$'; then
	press Right 20
	wait_glyphs 3 && ok || fail "glyphs: $(glyphs)"
else fail "no second reactor"; fi

# The README's example: the behaviour first, an option after it.
begin readme-reactor-example
start -- "$TOP_SRCDIR/data/bully.take" --ascii --reactor "$TOP_SRCDIR/data/lover.take"
wait_for '^ bully \(tuned\)  PLAY .*1 bully  2 lover$' && ok || fail "did not start on bully with lover"

# Another program drives the main character through a named pipe while
# the interface runs: poses move it, "lost" shows it as lost, garbage is
# counted on the status line.
begin lines-input-in-the-interface
mkfifo "$TMP/ui-fifo"
start -- --ascii --input "lines:path=$TMP/ui-fifo,keep"
wait_for 'PLAY' || fail start
exec 7<>"$TMP/ui-fifo"
echo "main 90 55 0" >&7
if ! wait_for '^ +\| .{45,}> *\| *$'; then fail "main not moved to the top right"
else
	echo "main lost" >&7
	echo "nonsense" >&7
	if wait_stage '\?' && wait_for 'bad 1'; then ok
	else fail "lost not shown or bad not counted"; fi
fi
exec 7>&-

begin lines-on-stdin-refused
start -- --input lines
wait_for 'EXITED 1' && wait_for "standard input is the terminal's" ||
    fail "not refused"
start -- --input lines:keep
wait_for 'EXITED 1' && wait_for "^puppetmaster: lines: standard input is the terminal's" &&
    ok || fail "lines:keep not refused"

# The input table says which backend reads standard input, and when:
# lines:FIFO is lines:path=FIFO, so it leaves the terminal's alone.
begin lines-bare-path-in-the-interface
mkfifo "$TMP/bare-fifo"
start -- --ascii --input "lines:$TMP/bare-fifo"
exec 7<>"$TMP/bare-fifo"
if wait_for 'PLAY' 5; then
	echo "main 10 10 0" >&7
	wait_stage '>' && ok || fail "no main from the pipe: $(glyphs)"
else fail "refused: $(screen | grep -a puppetmaster)"; fi
exec 7>&-

begin colour-unless-no-color
start -- 
wait_for 'PLAY' || fail start
with=$(T capture-pane -p -e -t pm | grep -c "$(printf '\033')\[[0-9;]*3[36]m")
start NO_COLOR=1 -- 
wait_for 'PLAY' || fail start
without=$(T capture-pane -p -e -t pm | grep -c "$(printf '\033')\[[0-9;]*3[36]m")
[ "$with" -gt 0 ] && [ "$without" -eq 0 ] && ok ||
    fail "coloured lines: $with by default, $without with NO_COLOR"

begin vt100-is-ascii
start TERM=vt100 -- 
wait_for 'PLAY' && ! screen | LC_ALL=C grep -aq "$(printf '\342\206')" && ok ||
    fail "arrows on a vt100"

# pane_flags: the pane's screen and mouse modes, as tmux sees them.
pane_flags() {
	T display -p -t pm 'alt #{alternate_on} cursor #{cursor_flag} any #{mouse_any_flag} all #{mouse_all_flag} sgr #{mouse_sgr_flag}'
}

# Where terminfo has no mouse (vt100), no mouse mode is asked for, and
# mouse reports typed at it anyway (X10 with an 'X' and a 'q' in it, and
# SGR) are dropped whole: no mode change, no quit.
begin vt100-no-mouse-and-mouse-bytes-harmless
start TERM=vt100 -- --ascii
wait_for 'PLAY' || fail start
flags=$(pane_flags)
keys r
wait_for 'RECORD: ready' || fail "no record mode"
T send-keys -t pm -H 1b 5b 4d 43 58 58 1b 5b 4d 43 71 70 \
    $(printf '\033[<35;88;5M' | od -An -tx1)
sleep 0.5
if [ "$flags" != "alt 0 cursor 1 any 0 all 0 sgr 0" ]; then
	fail "modes on a vt100: $flags"
elif screen | grep -q EXITED; then fail "mouse bytes quit"
elif ! screen | grep -q 'RECORD: ready'; then
	fail "mouse bytes changed the mode: $(screen | head -n 1)"
else ok; fi

# SGR reports (1006) where the terminal takes them, so a pointer beyond
# column 223, where X10 cannot count, still leads.
begin sgr-mouse-beyond-column-223
start -- --ascii
wait_for 'PLAY' || fail start
T resize-window -t pm -x 300 -y 100
wait_for '^\+-{298}\+$' || fail "no wide stage"
flags=$(pane_flags)
T send-keys -t pm -H $(printf '\033[<35;260;20M' | od -An -tx1)
deadline=$(( $(date +%s) + 10 ))
hit=
while [ "$(date +%s)" -le "$deadline" ] && [ -z "$hit" ]; do
	hit=$(screen | LC_ALL=C awk 'NR == 20 && substr($0, 259, 3) ~ /[^ ]/')
	sleep 0.1
done
case $flags in
*"all 1 sgr 1") [ -n "$hit" ] && ok ||
    fail "main did not reach column 260: $(screen | sed -n 20p | cut -c 230-)" ;;
*) fail "modes: $flags" ;;
esac

begin dumb-terminal-refused
start TERM=dumb -- --ascii
wait_for 'EXITED 1' && screen | grep -q "^puppetmaster: terminal 'dumb' cannot move the cursor" &&
    ok || fail "not refused"

# Ctrl-\ (SIGQUIT) kills, but puts the terminal back first: main screen,
# cursor shown, mouse off.
begin sigquit-restores-terminal
start -- --ascii
wait_for 'PLAY' || fail start
keys 'C-\'
if wait_for '^EXITED 131'; then
	flags=$(pane_flags)
	[ "$flags" = "alt 0 cursor 1 any 0 all 0 sgr 0" ] && ok ||
	    fail "left as $flags"
else fail "no SIGQUIT exit"; fi

# Without colour the characters differ in shape: you an arrow, the
# reactor its number with a mark where it looks; the status line's
# legend names the behaviour each plays.
begin characters-told-apart-without-colour
start NO_COLOR=1 -- --ascii --reactor "$TOP_SRCDIR/data/lover.take"
if wait_for '^ stalker.*you > +1 stalker +2 lover$' && wait_stage '1' &&
    wait_stage '2' && wait_stage '[-|/\\]' && ! screen | grep -q 'R'; then
	start NO_COLOR=1 --
	wait_for "you $(printf '\342\206\222') +1 stalker\$" &&
	    wait_stage "$(printf '\342\226')" && ok || fail "no Unicode legend or triangle"
else fail "no ASCII legend, number or look mark"; fi

# Two characters in one cell show as one '*', and the legend says so:
# ready to record both at once, a pipe puts them in one place.
begin two-in-a-cell-shown
mkfifo "$TMP/cell-fifo"
start -- --ascii --input "lines:path=$TMP/cell-fifo,keep"
wait_for 'PLAY' || fail start
record_simultaneous
exec 7<>"$TMP/cell-fifo"
echo "main 30 20 0" >&7
echo "reactor 30 20 3" >&7
if wait_for '\* shared$' && wait_stage '[*]' && [ "$(glyphs | wc -l)" -eq 1 ]
then
	echo "reactor 60 40 3" >&7
	wait_gone '\* shared$' && ok || fail "still shared"
else fail "no shared cell shown: $(glyphs)"; fi
exec 7>&-

# Esc back to play clears the last mode's message.
begin esc-clears-last-message
start -- --ascii
wait_for 'PLAY' || fail start
keys t
wait_for 'TAKES' || fail "no takes list"
keys l
wait_for 'load file: ' || fail "no prompt"
keys -l "nothere.take"
keys Enter
if wait_for '^nothere\.take: No such file or directory'; then
	keys Escape
	wait_for 'PLAY' && wait_gone 'No such file' && ok ||
	    fail "message stays after Esc"
else fail "no message"; fi

# A message too long for 80 columns is shortened in its middle: the
# path's start and its file's name, the reason's start and end, all kept.
begin long-message-keeps-subject
long=$TMP/a-folder-with-a-name-long-enough-to-push-the-reason-of-an-error-off
mkdir -p "$long"
{ head -n 3 "$TOP_SRCDIR/data/bully.take"; echo "garbage,line"; } \
    >"$long/bad.take"
keys t
wait_for 'TAKES' || fail "no takes list"
keys l
wait_for 'load file: ' || fail "no prompt"
keys -l "$long/missing.take"
keys Enter
wait_for '^/.*\.\.\..*/missing\.take: No such file or directory$' ||
    fail "reason or subject lost"
keys l
wait_for 'load file: ' || fail "no prompt"
keys -l "$long/bad.take"
keys Enter
wait_for "^/.*\\.\\.\\..*/bad\\.take:4: missing col.*\\.\\.\\..*header row\\)\$" &&
    ok || fail "file:line lost"

# A long list: Home, End, PgUp, PgDn and where the selection is; a file
# whose name is no take name renamed to one; a long name whole when the
# terminal is wide enough.
begin takes-list-keys-position-bad-name
rm -rf "$TAKES"
mkdir -p "$TAKES"
"$MAKE_TAKES" follower 2 51 "$TMP/two.take" || exit 1
for i in 01 02 03 04 05 06 07 08 09 10 11 12 13 14 15 16 17 18 19 20 \
    21 22 23 24 25 26 27 28 29 30; do
	cp "$TMP/two.take" "$TAKES/take-$i.take"
done
cp "$TMP/two.take" "$TAKES/bad name.take"
long=a-very-long-take-name-that-goes-on-and-on
cp "$TMP/two.take" "$TAKES/$long.take"
start -- --ascii
wait_for 'PLAY' || fail start
keys t
# 80x24: 17 rows shown, so a page moves 16.  The six bundled takes
# come after the user's 32.
if ! wait_for ' 1/38 '; then fail "no position"
elif ! { keys End; wait_for ' 38/38 '; } ||
    ! screen | grep -q 'walk .*bundled'; then fail "End"
elif ! { keys Home; wait_for ' 1/38 '; }; then fail "Home"
elif ! { keys NPage; wait_for ' 17/38 '; }; then fail "PgDn"
elif ! { keys NPage; keys NPage; wait_for ' 38/38 '; }; then fail "PgDn end"
elif ! { keys PPage; wait_for ' 22/38 '; }; then fail "PgUp"
elif ! { keys Home; wait_for 'a-very-long-take-na~ '; }; then fail "cut name"
else
	keys Down
	keys n
	wait_for 'rename to: bad name' || fail "no rename prompt"
	press BSpace 8
	keys -l fixed
	keys Enter
	if wait_for 'renamed bad name to fixed' && [ -f "$TAKES/fixed.take" ] &&
	    [ ! -e "$TAKES/bad name.take" ]; then
		T resize-window -t pm -x 160 -y 40
		wait_for " $long +behaviour +2\.0s  [0-9-]+ [0-9:]{8}" && ok ||
		    fail "long name not whole at 160 columns"
	else fail "not renamed: $(ls "$TAKES" | head -n 3)"; fi
fi

# The interface tunes a behaviour that has no parameters of its own
# before it plays it, and says so (the other tests here run with
# PUPPETMASTER_NO_TUNE set, lib.sh; empty, it is unset).
begin interface-tunes-untuned-take
"$MAKE_TAKES" -n bully bully 30 9 "$TMP/bully30.take" || exit 1
start PUPPETMASTER_NO_TUNE= -- --ascii "$TMP/bully30.take" "2>$TMP/ui-err"
if ! wait_for '^ bully \(tuned\)  PLAY' 20
then fail "not tuned"
elif ! grep -qx "puppetmaster: $TMP/bully30.take: tuning by its demonstration\.\.\." \
    "$TMP/ui-err"; then fail "before the screen: '$(cat "$TMP/ui-err")'"
else
	start -- --ascii "$TMP/bully30.take" "2>$TMP/ui-err"
	wait_for '^ bully  PLAY' &&
	    [ ! -s "$TMP/ui-err" ] && ok ||
	    fail "PUPPETMASTER_NO_TUNE: not untuned, or '$(cat "$TMP/ui-err")'"
fi

# Loading one says "tuning" while it tunes (the loop stalls meanwhile),
# then plays it tuned.
begin interface-says-tuning
"$MAKE_TAKES" -n bully bully 100 9 "$TMP/bully100.take" || exit 1
start PUPPETMASTER_NO_TUNE= -- --ascii
wait_for 'PLAY' || fail start
keys t
wait_for 'TAKES' || fail "no takes list"
keys l
wait_for 'load file: ' || fail "no prompt"
keys -l "$TMP/bully100.take"
keys Enter
if wait_for "tuning 'bully' by its demonstration\.\.\." 20; then
	wait_for "behaviour 'bully' is active \(4000 rows, 100.0 s, tuned\)" 120 &&
	    ok || fail "not tuned after 'tuning'"
else fail "no 'tuning' message"; fi

# Q/E turn the look from the walk while they repeat, the panel says by
# how much, and it comes back: walking east after four e looks east.
begin look-offset-shown-and-decays
start -- --ascii
wait_for 'PLAY' || fail start
press e 4
if wait_for 'look 90 right *$' 3; then
	sleep 1.5
	press Right 20
	wait_gone 'look [0-9]+ ' 3 && wait_stage '>' &&
	    ! screen | sed -n 3,20p | grep -q 'v' && ok ||
	    fail "look still turned: $(glyphs)"
else fail "no look offset on the panel"; fi

# Without a mouse (vt100's terminfo has none) nothing offers one.
begin vt100-no-mouse-hint
start TERM=vt100 -- --ascii
if wait_for 'arrows/WASD move  Q/E turn'; then
	keys '?'
	wait_for 'Puppet Master keys' || fail "no help"
	! screen | grep -q 'mouse' && ok ||
	    fail "mouse offered: $(screen | grep mouse)"
else fail start; fi

# x once the path is recorded throws the path away, file and all.
begin path-done-x-discards-path
start -- --ascii
wait_for 'PLAY' || fail start
keys r
wait_for 'RECORD: ready' || fail "no record mode"
keys Space
wait_for 'recording the path' || fail "not recording"
press Up 20
keys Space
if wait_for 'path done, ready for the reactor' &&
    wait_for 'x discard path'; then
	ls "$TAKES" | grep -q -- '-path\.take$' || fail "no path file"
	keys x
	wait_for 'discarded the path rec-[0-9-]*-path' &&
	    wait_for 'RECORD: ready' &&
	    ! ls "$TAKES" | grep -q -- '-path\.take$' && ok ||
	    fail "path kept: $(ls "$TAKES")"
else fail "no path done, or no x"; fi

# In REPLAY the header names the take replayed, not the active one.
begin replay-header-names-replayed
rm -rf "$TAKES"
mkdir -p "$TAKES"
cp "$TOP_SRCDIR/data/bully.take" "$TAKES/aaa.take"
start -- --ascii
wait_for 'stalker \(tuned\)  PLAY' || fail start
keys t
wait_for 'aaa' || fail "no aaa in the list"
keys Home v
wait_for '^ aaa  REPLAY' && ok || fail "header: $(screen | head -n 1)"
rm -f "$TAKES/aaa.take"

# With no takes of one's own the list shows the bundled behaviours,
# marked; they are neither deleted nor renamed, and a message says why.
begin bundled-in-takes-list
rm -rf "$TAKES"
start -- --ascii
wait_for 'PLAY' || fail start
keys t
if wait_for 'bully +behaviour +60\.0s  bundled' &&
    wait_for 'walk +input .*bundled'; then
	keys Home Down x
	wait_for 'bully is bundled, read-only, not deleted' ||
	    fail "delete not refused"
	keys n
	wait_for 'bully is bundled, read-only, not renamed' ||
	    fail "rename not refused"
	keys Enter
	wait_for '^ bully \(tuned\)  PLAY' && ok || fail "not usable"
else fail "no bundled takes listed"; fi

# The prompts edit: a name typed with .take is the name, the selection
# follows the renamed take; Ctrl-U clears, ~ is the home and Tab
# completes a path.
begin prompt-line-editor
rm -rf "$TAKES"
mkdir -p "$TAKES" "$TMP/home/tk"
cp "$TOP_SRCDIR/data/bully.take" "$TAKES/aaa.take"
cp "$TOP_SRCDIR/data/bully.take" "$TAKES/rec-20261224-230428.take"
cp "$TOP_SRCDIR/data/lover.take" "$TMP/home/tk/lover-1.take"
start -- --ascii
wait_for 'PLAY' || fail start
keys t
wait_for ' 1/8 ' || fail "no list"
keys Home n
if ! wait_for 'rename to: aaa'; then fail "no rename prompt"
else
	keys -l zz.take
	keys Enter
	if ! wait_for 'renamed aaa to zz$' || [ ! -f "$TAKES/zz.take" ]; then
		fail "not zz: $(ls "$TAKES")"
	elif ! wait_for ' 2/8 '; then fail "selection stayed behind"
	else
		keys l
		wait_for 'load file: ' || fail "no load prompt"
		keys -l 'junk'
		keys C-u
		keys -l '~/tk/lo'
		keys Tab
		if wait_for 'load file: ~/tk/lover-1\.take'; then
			keys Enter
			wait_for "behaviour 'lover' is active" && ok ||
			    fail "~ not the home"
		else fail "no completion"; fi
	fi
fi

# The first screen speaks the user's words: the engine's figures (the
# situation's share and the coherence's, the distance k) only with
# --verbose, and then the two shares sum to 100.
begin engine-figures-only-verbose
start -- --ascii
if wait_for 'stalker \(tuned\)  PLAY .* fps' && sleep 2 &&
    ! screen | head -n 1 | grep -Eq 'S:C| k [0-9]'; then
	start -- --ascii --verbose
	press Right 20
	if wait_for 'PLAY .*S:C [0-9]+:[0-9]+  k [0-9.]+' 5; then
		sum=$(screen | head -n 1 |
		    sed -n 's/.*S:C \([0-9]*\):\([0-9]*\).*/\1 \2/p' |
		    awk '{ print $1 + $2 }')
		[ "$sum" = 100 ] && ok || fail "shares sum to $sum"
	else fail "no figures with --verbose"; fi
else fail "figures without --verbose: $(screen | head -n 1)"; fi

# At 40x12 the overlay wraps a long hint at its words, cutting none.
begin help-overlay-wraps-words-at-40
start -- --ascii
wait_for 'PLAY' || fail start
T resize-window -t pm -x 40 -y 12
keys '?'
if wait_for 'lines 1-6 of' && { keys NPage; wait_for 'lines 6-11 of'; }; then
	wait_for '^ +mouse walk to the *$' && wait_for '^ +pointer *$' && ok ||
	    fail "cut: $(screen | grep -a mouse)"
else fail "no scrolling overlay"; fi

finish
