#!/bin/sh
# SPDX-License-Identifier: ISC
# Each parameter's default and range are written in one place, the table
# (src/engine/params.c), and in the text made from it (puppetmaster(3)'s
# list, between its BEGIN and END PARAMETERS marks): no other page,
# header, source or document says "NAME ... default D" with its value,
# where it would go stale when the table moves.
. "${TOP_SRCDIR:?}/tests/lib.sh"
export LC_ALL=C

"$TOP_BUILDDIR/tools/params-manual" |
    sed -n 's/^\.BR \([a-z_0-9]*\) " ([a-z]*, default \([^;]*\);.*/\1 \2/p' |
    sed 's/\\-/-/g' >"$TMP/defaults"

"$TOP_BUILDDIR/tools/params-manual" |
    sed -n 's/^\.BR \([a-z_0-9]*\) " ([a-z]*, default [^;]*; paper [^,]*, range \([^ ]*\) to \([^),]*\).*/\1 \2 \3/p' |
    sed 's/\\-/-/g' >"$TMP/ranges"

begin the-table-is-read
[ "$(wc -l <"$TMP/defaults")" -ge 30 ] && ok ||
    fail "only $(wc -l <"$TMP/defaults") parameters read from the table"

# The places a default could be copied to: the user's and the
# maintainer's documents, the manuals' sources (puppetmaster.3's list
# left out), and the code but for the table.  docs/notes/ is history.
cd "$TOP_SRCDIR" || exit 1
sed '/^\.\\" BEGIN PARAMETERS/,/^\.\\" END PARAMETERS/d' \
    man/puppetmaster.3.in >"$TMP/puppetmaster.3.rest"
files="README.md NEWS data/README.md docs/design.md docs/fidelity.md
docs/releasing.md man/puppetmaster.1.in man/puppetmaster-take.5.in
$TMP/puppetmaster.3.rest $(ls src/*.c src/*.h src/engine/*.h src/engine/*.c |
    grep -v '^src/engine/params\.c$')"

# defaults_in FILE...: the lines that write a parameter's default,
# "NAME ... default D" or "default D ... NAME" on one line (roff's \- for
# a minus), D a whole token.
defaults_in() {
	while read -r name def; do
		d=$(printf '%s' "$def" | sed 's/[.]/\\./g; s/^-/(\\\\)?-/')
		pat="\\b$name\\b.*\\bdefault( is| of)? $d([^0-9.e]|\$)"
		pat="$pat|\\bdefault( is| of)? $d([^0-9.e]|\$).*\\b$name\\b"
		grep -EHn -- "$pat" "$@" 2>/dev/null
	done <"$TMP/defaults"
}

# ranges_in FILE...: the lines that write a parameter's range, "NAME
# ... MIN to MAX" (or MIN-MAX) on one line.
ranges_in() {
	while read -r name lo hi; do
		lo=$(printf '%s' "$lo" | sed 's/[.+]/\\&/g')
		hi=$(printf '%s' "$hi" | sed 's/[.+]/\\&/g')
		grep -EHn -- "\\b$name\\b.*(^|[^0-9.])$lo ?(to|-) ?$hi([^0-9.e]|\$)" \
		    "$@" 2>/dev/null
	done <"$TMP/ranges"
}

begin no-range-written-twice
# shellcheck disable=SC2086
found=$(ranges_in $files)
[ -z "$found" ] && ok || fail "ranges written outside the table: $found"

begin a-copied-range-is-found
printf 'smooth, a whole number from 1 to 64, and window 1-4096\n' >"$TMP/rpage"
printf 'look_lag 0 to 600 is no copy\n' >>"$TMP/rpage"
n=$(ranges_in "$TMP/rpage" | wc -l)
[ "$n" -eq 2 ] && ok || fail "$n of the 2 copies found: $(ranges_in "$TMP/rpage")"

begin no-default-written-twice
# shellcheck disable=SC2086
found=$(defaults_in $files)
[ -z "$found" ] && ok || fail "defaults written outside the table: $found"

# The check finds what it is for: copies of defaults, as a page or a
# comment would write them.
begin a-copied-default-is-found
printf 'look_lag (default 0.1; paper 0)\n' >"$TMP/page"
printf '(balance_kmax, the default 100 if not given)\n' >>"$TMP/page"
printf 'units, default \\-1: learnt\n' >>"$TMP/page"
printf 'balance_k0 (default 1.5) and World units (default 0.5)\n' >>"$TMP/page"
n=$(defaults_in "$TMP/page" | wc -l)
[ "$n" -eq 3 ] && ok || fail "$n of the 3 copies found: $(defaults_in "$TMP/page")"

finish
