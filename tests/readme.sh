#!/bin/sh
# SPDX-License-Identifier: ISC
# Every command the README shows runs, and the README stays short.
#
# Convention: each line of a ```sh block in README.md is one command,
# run by sh in a scratch folder that holds data/, with every word
# "puppetmaster" or "./puppetmaster" replaced by the program under test,
# stdin from /dev/null, and a fixed environment.  A line that ends in
# "# terminal" opens the interface or needs a device or tracker; it is
# only checked to name the program, not run.  Lines run in order, so a
# later one may read what an earlier one wrote.
. "${TOP_SRCDIR:?}/tests/lib.sh"

README=$TOP_SRCDIR/README.md
DATA=${PUPPETMASTER_DATADIR:-$TOP_SRCDIR/data}

begin readme-short
n=$(wc -l <"$README")
[ "$n" -lt 350 ] && ok || fail "README.md has $n lines, 350 or more"

# The ```sh blocks' lines, one a line.
awk '/^```sh$/ { on = 1; next } /^```/ { on = 0 } on && NF' "$README" \
    >"$TMP/commands"

begin readme-has-commands
n=$(wc -l <"$TMP/commands")
[ "$n" -ge 10 ] && ok || fail "only $n commands in README.md's sh blocks"

mkdir "$TMP/run" "$TMP/home" && ln -s "$DATA" "$TMP/run/data" || exit 1
n=0
while IFS= read -r line; do
	n=$((n + 1))
	begin "readme-$n"
	case $line in
	*puppetmaster*) ;;
	*) fail "not a puppetmaster command: $line"; continue ;;
	esac
	case $line in
	*"# terminal") echo "skipped (needs a terminal): $line"; ok; continue ;;
	esac
	cmd=$(printf '%s\n' "$line" |
	    sed -E 's#(^|[ |])(\./)?puppetmaster( |$)#\1"$PM"\3#g')
	case $cmd in
	*'"$PM"'*) ;;
	*) fail "the program not found in: $line"; continue ;;
	esac
	(cd "$TMP/run" && HOME=$TMP/home XDG_DATA_HOME=$TMP/home/.local/share \
	    LC_ALL=C TERM=xterm COLUMNS=80 TZ=UTC PM=$PM \
	    timeout 120 sh -c "$cmd" </dev/null >"$TMP/out" 2>"$TMP/err")
	rc=$?
	[ $rc -eq 0 ] && ok ||
	    fail "rc $rc: $line: $(tail -n 3 "$TMP/err" | tr '\n' ' ')"
done <"$TMP/commands"

finish
