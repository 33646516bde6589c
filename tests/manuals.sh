#!/bin/sh
# SPDX-License-Identifier: ISC
# The manuals as configure wrote them: mandoc -Tlint finds nothing in
# any, each carries this version, and none is left with an @VARIABLE@;
# their sources keep theirs.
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

# A page per function, made from puppetmaster.h's comments: one for
# each function it declares, each clean, each with what every page
# carries (threads, the language standard, lifetimes).
begin pages-per-function
header=$TOP_SRCDIR/src/engine/puppetmaster.h
bad=
n=0
for f in $(sed -n 's/^[a-z].*[ *]\(pm_[a-z0-9_]*\)(.*/\1/p' "$header"); do
	n=$((n + 1))
	page=$TOP_BUILDDIR/man/functions/$f.3
	if [ ! -s "$page" ]; then bad="$bad $f:none"
	elif ! mandoc -Tlint -Wall "$page" >"$TMP/lint" 2>&1; then
		bad="$bad $f:$(head -n 1 "$TMP/lint")"
	elif ! grep -q '^\.SS Threads$' "$page" ||
	    ! grep -q '^\.SS Language$' "$page" ||
	    ! grep -q '^\.SS Lifetimes$' "$page"; then bad="$bad $f:sections"
	elif ! grep -m 1 "^\.TH" "$page" | grep -q "\"puppetmaster $version\""
	then bad="$bad $f:version"
	fi
done
if [ "$n" -lt 30 ]; then fail "only $n functions found in $header"
elif [ -n "$bad" ]; then fail "$bad"
else ok; fi

# pm_behavior_params()'s page says how long its pointer lives.
begin lifetime-of-behavior-params
grep -q 'until pm_behavior_free(b)' \
    "$TOP_BUILDDIR/man/functions/pm_behavior_params.3" && ok ||
    fail "pm_behavior_params(3) says nothing of the pointer's lifetime"

# The sources are not built pages: a page copied back over its source
# (as a change to the built page can be) would fix the folder, the date
# and the address of one build in the repository.
begin sources-keep-their-variables
bad=
for src in "$TOP_SRCDIR"/man/*.in; do
	grep -m 1 '^\.TH' "$src" | grep -q '@PM_DATE@ "puppetmaster @VERSION@"' ||
	    bad="$bad $(basename "$src"):TH"
done
for v in @PM_PKGDATADIR@ @PM_MAN_BUGS@ @PM_MAN_HOMEPAGE@; do
	grep -q "$v" "$TOP_SRCDIR/man/puppetmaster.1.in" ||
	    bad="$bad puppetmaster.1.in:$v"
done
[ -z "$bad" ] && ok || fail "filled in:$bad"

begin files-names-every-bundled-take
missing=
for take in "$TOP_SRCDIR"/data/*.take; do
	name=$(basename "$take")
	grep -q "^\.B $name\$" "$TOP_BUILDDIR/man/puppetmaster.1" ||
	    missing="$missing $name"
done
[ -z "$missing" ] && ok || fail "FILES of puppetmaster(1) lacks:$missing"

# marked PAGE MARK TOOL-ARGS...: the case passes if the lines between
# PAGE's BEGIN MARK and END MARK comments are what tools/params-manual
# prints with TOOL-ARGS (make manual-params writes them in).
marked() {
	page=$1 mark=$2
	shift 2
	sed -n "/^\\.\\\\\" BEGIN $mark/,/^\\.\\\\\" END $mark/p" \
	    "$TOP_SRCDIR/man/$page" | sed '1d;$d' >"$TMP/page-list"
	if ! "$TOP_BUILDDIR/tools/params-manual" "$@" >"$TMP/table-list"; then
		fail "tools/params-manual $* failed"
	elif [ ! -s "$TMP/page-list" ]; then
		fail "$page has no BEGIN/END $mark list"
	elif ! diff "$TMP/table-list" "$TMP/page-list" >"$TMP/diff"; then
		fail "$page's list differs from the table (make manual-params): $(head -n 4 "$TMP/diff" | tr '\n' ' ')"
	else
		ok
	fi
}

# The parameters' list in puppetmaster(3) is the engine's table.
begin parameters-from-the-table
marked puppetmaster.3.in PARAMETERS

# The parameters puppetmaster-take(5) says the tuner chooses among are
# its table's (src/engine/tune.c), in its order.
begin tuned-parameters-from-the-tuner
marked puppetmaster-take.5.in TUNED TUNED

finish
