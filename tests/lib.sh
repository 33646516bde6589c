# SPDX-License-Identifier: ISC
# lib.sh - sourced by the shell tests.  Each case prints cmocka-style
# "[ RUN ]" and "[ OK ]" / "[ FAILED ]" lines, so the summary counts the
# cases of shell tests and cmocka programs alike.
set -u

PM=${PUPPETMASTER:?run through make check}
# The commands tune a take with no parameters of its own before they
# play it, a second or more each time (4 s at 120 s); the tests are not
# about that but for those in tune.sh, which unset this.
export PUPPETMASTER_NO_TUNE=1
MAKE_TAKES=${TOP_BUILDDIR:?}/tests/make-takes
TMP=$(mktemp -d "${TMPDIR:-/tmp}/pm-test.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
# The environment every test starts from, whatever the machine's (a
# buildd has no home, LC_ALL=C.UTF-8 and no terminal): a home and XDG
# folders of its own, one locale, terminal and time zone.  No COLUMNS
# or LINES: curses would take them over the size of a tmux pane.  A
# case that is about one of them sets it again.
export HOME="$TMP/default-home"
export XDG_DATA_HOME="$HOME/.local/share" XDG_CONFIG_HOME="$HOME/.config" \
    XDG_CACHE_HOME="$HOME/.cache" XDG_STATE_HOME="$HOME/.local/state" \
    LC_ALL=C.UTF-8 LANG=C.UTF-8 TERM=xterm TZ=UTC
unset XDG_DATA_DIRS XDG_CONFIG_DIRS XDG_RUNTIME_DIR LANGUAGE COLUMNS LINES \
    NO_COLOR
mkdir -p "$HOME"
failures=0
case_name=
case_failed=0

# begin NAME: start a case.
begin() {
	case_name=$1
	case_failed=0
	echo "[ RUN      ] $case_name"
}

# ok: the case passed (unless it already failed: a case that failed and
# then went on to its ok would be counted as passed).
ok() {
	[ "$case_failed" -eq 0 ] && echo "[       OK ] $case_name"
	return 0
}

# fail MESSAGE: the case failed; say why.
fail() {
	echo "[  FAILED  ] $case_name: $*"
	case_failed=1
	failures=$((failures + 1))
}

# run CMD...: run with stdout in $TMP/out, stderr in $TMP/err, status in rc.
run() {
	"$@" >"$TMP/out" 2>"$TMP/err"
	rc=$?
}

# check COND-CMD... MESSAGE-IF-FALSE: helper for one-line assertions.
expect() {
	msg=$1
	shift
	if "$@"; then :; else fail "$msg"; return 1; fi
}

# again RESULT STALL: whether to run a real-time case again.  A loaded
# machine can keep a sender or the program off the CPU for longer than a
# case's timing allows (a tracker's timeout, the time between two
# poses); the program then loses or merges input, as it must, and the
# case fails though nothing is wrong.  Such a run proves nothing either
# way: a case whose RESULT is not "ok" on a run that shows a STALL (what
# showed it: not empty) runs again, at most twice.  A real loss fails
# every time, and a failure on a run that did not stall fails at once.
retries=2
again() {
	if [ "$1" != ok ] && [ -n "$2" ] && [ $retries -gt 0 ]; then
		retries=$((retries - 1))
		echo "inconclusive ($1: $2): again"
		return 0
	fi
	retries=2
	return 1
}

# input_of TAKE OUT: a copy of a take with only the t and main_* columns.
input_of() {
	awk -F, '/^#/ { print; next } { print $1 "," $2 "," $3 "," $4 }' \
	    "$1" >"$2"
}

# listening PORT: someone has UDP PORT open on this machine.
listening() {
	hex=$(printf '%04X' "$1")
	grep -q "^ *[0-9]*: [0-9A-F]*:$hex " /proc/net/udp /proc/net/udp6 \
	    2>/dev/null
}

# free_port: a UDP port nobody listens on, near 41000 + pid.
free_port() {
	i=0
	while [ $i -lt 100 ]; do
		p=$((41000 + ($$ * 7 + i * 31) % 8000))
		if ! listening "$p"; then
			echo "$p"
			return
		fi
		i=$((i + 1))
	done
	echo 41000
}

# within SECONDS CMD...: poll CMD until it succeeds or SECONDS pass.
within() {
	end=$(($(date +%s) + $1))
	shift
	until "$@"; do
		[ "$(date +%s)" -ge "$end" ] && return 1
		sleep 0.05
	done
}

finish() {
	[ "$failures" -eq 0 ] && exit 0
	echo "$failures case(s) failed"
	exit 1
}
