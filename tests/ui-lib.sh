# SPDX-License-Identifier: ISC
# ui-lib.sh - sourced by the end-to-end tests: the real program in tmux
# on a private server, a fixed size, keys with send-keys, the screen with
# capture-pane, and polling with a deadline rather than sleeping.
. "${TOP_SRCDIR:?}/tests/lib.sh"

command -v tmux >/dev/null 2>&1 || { echo "tmux not installed: skip"; exit 77; }
"$PM" --list-inputs | grep -q '^  curses ' ||
    { echo "built without the terminal interface: skip"; exit 77; }

SOCK="pm-test-$$"
TAKES="$TMP/takes"
mkdir -p "$TMP/home"
T() { tmux -L "$SOCK" "$@"; }
trap 'T kill-server 2>/dev/null; rm -rf "$TMP"' EXIT

# start [ENV=VALUE...] -- ARGS...: run puppetmaster in an 80x24 pane,
# in an environment of its own: a home and data folder in $TMP, UTC, the
# locale from LANG alone, and no COLUMNS or LINES (curses would take them
# over the pane's size).
# No core dumps: where a machine writes or pipes them, a killed program
# can take longer to die than any wait here.  EXITED goes on a line of
# its own: the shell's "Segmentation fault ... COMMAND" before it wraps
# at a point that depends on the length of the build's path.
start() {
	envs=
	while [ "$1" != "--" ]; do envs="$envs $1"; shift; done
	shift
	stop_server
	T -f /dev/null new-session -d -s pm -x 80 -y 24 \
	    "ulimit -c 0; env -u LC_ALL -u LC_CTYPE -u COLUMNS -u LINES HOME=$TMP/home XDG_DATA_HOME=$TMP/xdg-data XDG_CONFIG_HOME=$TMP/xdg-config TZ=UTC LANG=C.UTF-8 TERM=tmux-256color $envs $PM --takes-dir $TAKES $*; rc=\$?; echo; echo EXITED \$rc; sleep 60"
	T set -g remain-on-exit on
}

screen() { T capture-pane -p -t pm 2>/dev/null; }

# stop_server: end the tmux server (and so the program: SIGHUP) and wait
# until it has gone, so the next one can start.
stop_server() {
	T kill-server 2>/dev/null
	i=0
	while T has-session 2>/dev/null && [ "$i" -lt 50 ]; do
		sleep 0.1
		i=$((i + 1))
	done
	sleep 0.2
}

# wait_for REGEX [SECONDS]: until the screen matches (grep -E), or fail.
wait_for() {
	deadline=$(( $(date +%s) + ${2:-10} ))
	while [ "$(date +%s)" -le "$deadline" ]; do
		screen | grep -Eq -- "$1" && return 0
		sleep 0.1
	done
	echo "--- screen, waiting for '$1':"
	screen
	return 1
}

# wait_gone REGEX [SECONDS]: until the screen no longer matches, or fail.
wait_gone() {
	deadline=$(( $(date +%s) + ${2:-10} ))
	while [ "$(date +%s)" -le "$deadline" ]; do
		screen | grep -Eq -- "$1" || return 0
		sleep 0.1
	done
	echo "--- screen, waiting for '$1' to go:"
	screen
	return 1
}

# wait_stage REGEX [SECONDS]: like wait_for, inside the stage rows only.
wait_stage() {
	deadline=$(( $(date +%s) + ${2:-10} ))
	while [ "$(date +%s)" -le "$deadline" ]; do
		screen | sed -n 3,20p | grep -Eq -- "$1" && return 0
		sleep 0.1
	done
	echo "--- stage, waiting for '$1':"
	screen
	return 1
}

keys() { T send-keys -t pm "$@"; }

# record_simultaneous: from PLAY into the record panel, switched to
# recording both characters at once, ready for Space.
record_simultaneous() {
	keys r
	keys Tab
	wait_for 'ready \(simultaneous\)' || fail "not simultaneous"
}

# press KEY N: N presses, as a held key repeats (about 30 a second).
press() {
	i=0
	while [ "$i" -lt "$2" ]; do keys "$1"; sleep 0.03; i=$((i + 1)); done
}

# Positions "col row" of the characters drawn inside the stage (ASCII
# mode: you an arrow, a reactor its number, '?' lost, '*' two in a cell;
# not the reactors' look marks or the trail; on 80x24 the stage is
# columns 10..69, rows 2..19, counted from 0).
glyphs() {
	screen | LC_ALL=C awk 'NR >= 3 && NR <= 20 {
	    for (i = 11; i <= 70; i++) {
		c = substr($0, i, 1)
		if (c ~ /[<>^v0-9?*]/) print i - 1, NR - 1
	    } }'
}

# wait_glyphs N [SECONDS]: until exactly N things are drawn on the stage
# (characters can share a cell for a moment).
wait_glyphs() {
	deadline=$(( $(date +%s) + ${2:-10} ))
	while [ "$(date +%s)" -le "$deadline" ]; do
		[ "$(glyphs | wc -l)" -eq "$1" ] && return 0
		sleep 0.1
	done
	return 1
}
