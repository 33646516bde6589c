#!/bin/sh
# SPDX-License-Identifier: ISC
# The manuals as configure wrote them: mandoc -Tlint finds nothing in
# any, each carries this version, and none is left with an @VARIABLE@.
. "${TOP_SRCDIR:?}/tests/lib.sh"

if ! command -v mandoc >/dev/null; then
	echo "mandoc is not installed (Debian: apt-get install mandoc)"
	exit 77
fi
version=$("$PM" --version | sed -n 's/^puppetmaster //p')
for page in puppetmaster.1 puppetmaster-take.5 puppetmaster.3; do
	file=$TOP_BUILDDIR/man/$page
	begin "lint-$page"
	if [ ! -s "$file" ]; then
		fail "$file was not made"
	elif ! mandoc -Tlint -Wall "$file" >"$TMP/lint" 2>&1; then
		fail "mandoc -Tlint: $(head -n 5 "$TMP/lint")"
	elif grep -q '@[A-Za-z_]*@' "$file"; then
		fail "left unsubstituted: $(grep -o '@[A-Za-z_]*@' "$file" |
		    sort -u | tr '\n' ' ')"
	elif ! grep -m 1 "^\.TH" "$file" | grep -q "\"puppetmaster $version\""; then
		fail "not of version $version: $(grep -m 1 "^\.TH" "$file")"
	else
		ok
	fi
done

begin files-names-every-bundled-take
missing=
for take in "$TOP_SRCDIR"/data/*.take; do
	name=$(basename "$take")
	grep -q "^\.B $name\$" "$TOP_BUILDDIR/man/puppetmaster.1" ||
	    missing="$missing $name"
done
[ -z "$missing" ] && ok || fail "FILES of puppetmaster(1) lacks:$missing"

finish
