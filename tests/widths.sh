#!/bin/sh
# SPDX-License-Identifier: ISC
# No command prints a line wider than the terminal: every command and
# its --help, with their typical arguments on the bundled takes, at
# COLUMNS=80 (a UTF-8 character a column), and info at a narrower width.
. "${TOP_SRCDIR:?}/tests/lib.sh"

# The takes under short names in a folder of the test's own: a path is
# one word, which no width can break, and a build's folder (make
# distcheck's is 60 columns deep) is not the program's to fit.
mkdir -p "$TMP/d"
cp "${PUPPETMASTER_DATADIR:-$TOP_SRCDIR/data}"/*.take "$TMP/d/"
cd "$TMP/d" || exit 1
DATA=.
export PUPPETMASTER_DATADIR="$TMP/d"
mkdir -p "$TMP/home" "$TMP/xdg"
export HOME="$TMP/home" XDG_DATA_HOME="$TMP/xdg" XDG_CONFIG_HOME="$TMP/xdg"
export LC_ALL=C.UTF-8 TZ=UTC TERM=dumb COLUMNS=80
# Each command once its tuning is not what is timed.
export PUPPETMASTER_NO_TUNE=1

# wide WIDTH FILE: the lines of FILE wider than WIDTH columns.
wide() {
	LC_ALL=C sed 's/[\x80-\xbf]//g' "$2" | awk -v w="$1" \
	    'length($0) > w { print length($0) ": " $0 }'
}

# within WIDTH CMD...: CMD's standard output and error fit WIDTH.
within() {
	w=$1
	shift
	"$@" >"$TMP/out" 2>"$TMP/err"
	cat "$TMP/out" "$TMP/err" >"$TMP/both"
	over=$(wide "$w" "$TMP/both")
	[ -z "$over" ] || bad="$bad
[$*] $over"
}

begin help-fits-80
bad=
within 80 "$PM" --help
within 80 "$PM" --list-inputs
for c in synth info demo trim bench tune plot; do
	within 80 "$PM" "$c" --help
done
[ -z "$bad" ] && ok || fail "$bad"

begin commands-fit-80
bad=
for f in "$DATA"/*.take; do
	within 80 "$PM" info "$f"
	within 80 "$PM" info --ascii "$f"
done
within 80 "$PM" demo
within 80 "$PM" synth -o "$TMP/s.take" "$DATA/stalker.take" "$DATA/walk.take"
within 80 "$PM" synth --trace -o "$TMP/s2.take" --reactor "$DATA/lover.take" \
    "$DATA/stalker.take" "$DATA/walk.take"
within 80 "$PM" trim -o "$TMP/t.take" "$DATA/stalker.take"
within 80 "$PM" plot -o "$TMP/p.svg" "$DATA/stalker.take"
within 80 "$PM" tune --trials 2 -o "$TMP/u.take" "$DATA/bully.take"
within 80 "$PM" bench --quick
within 80 "$PM" --headless --fast --input "script:$DATA/walk.take" \
    --reactor "$DATA/lover.take" "$DATA/bully.take"
# Errors are lines too.
within 80 "$PM" info "$TMP/none.take"
within 80 "$PM" synth
[ -z "$bad" ] && ok || fail "$bad"

# COLUMNS is honoured: at 60 the sparklines are shorter, and fit.
begin info-honours-columns
COLUMNS=60 "$PM" info "$DATA/stalker.take" >"$TMP/out" 2>&1
grep '^  [a-z]* *|' "$TMP/out" >"$TMP/spark"
n=$(LC_ALL=C sed 's/[\x80-\xbf]//g' "$TMP/spark" | awk -F'|' 'NR == 1 { print length($2) }')
over=$(wide 60 "$TMP/spark")
[ -z "$over" ] && [ "${n:-60}" -lt 60 ] && [ "$n" -ge 10 ] && ok ||
    fail "${n:-no} columns: $over"

finish
