#!/bin/sh
# SPDX-License-Identifier: ISC
# The release's one command, tools/bump-version.sh, on a copy of the
# files it edits; and the manuals' date is the newest release's in NEWS.
. "${TOP_SRCDIR:?}/tests/lib.sh"
export LC_ALL=C TZ=UTC

tree=$TMP/tree
mkdir -p "$tree/tools" "$tree/src/engine"
cp "$TOP_SRCDIR/tools/bump-version.sh" "$tree/tools/"
cp "$TOP_SRCDIR/configure.ac" "$TOP_SRCDIR/NEWS" "$tree/"
cp "$TOP_SRCDIR/src/engine/puppetmaster.h" "$tree/src/engine/"

begin bump-version-writes-every-copy
run sh "$tree/tools/bump-version.sh" 12.3.4 2027-01-02
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '^AC_INIT(\[puppetmaster\], \[12\.3\.4\],' "$tree/configure.ac"
then fail "AC_INIT not moved"
elif ! grep -q '^AC_SUBST(\[PM_DATE\], \[2027-01-02\])' "$tree/configure.ac"
then fail "PM_DATE not moved"
elif ! grep -q '^#define PM_VERSION[	 ]*"12\.3\.4"' \
    "$tree/src/engine/puppetmaster.h"; then fail "PM_VERSION not moved"
elif ! grep -q '^#define PM_VERSION_NUMBER[	 ]*120304$' \
    "$tree/src/engine/puppetmaster.h"; then fail "PM_VERSION_NUMBER not moved"
elif grep -q 'not released' "$tree/NEWS" ||
    ! grep -q '^12\.3\.4 (2027-01-02)$' "$tree/NEWS"; then
	fail "NEWS heading not moved"
else ok; fi

begin bump-version-again-changes-nothing
cp -r "$tree" "$TMP/before"
run sh "$tree/tools/bump-version.sh" 12.3.4 2027-01-02
[ $rc -eq 0 ] && diff -r "$TMP/before" "$tree" >/dev/null && ok ||
    fail "rc $rc, or a second run changed the files"

begin bump-version-refuses-a-bad-version
cp -r "$tree" "$TMP/before2"
run sh "$tree/tools/bump-version.sh" 1.2 2027-01-02
if [ $rc -eq 0 ]; then fail "took 1.2"
elif ! grep -q '^bump-version: 1\.2: not a version' "$TMP/err"; then
	fail "message '$(cat "$TMP/err")'"
elif ! diff -r "$TMP/before2" "$tree" >/dev/null; then fail "files changed"
else ok; fi

# Between releases: a version above the last, in configure.ac and
# puppetmaster.h only; the manuals' date and NEWS' heading stay.
begin bump-version-development
rm -rf "$tree"
mkdir -p "$tree/tools" "$tree/src/engine"
cp "$TOP_SRCDIR/tools/bump-version.sh" "$tree/tools/"
cp "$TOP_SRCDIR/configure.ac" "$TOP_SRCDIR/NEWS" "$tree/"
cp "$TOP_SRCDIR/src/engine/puppetmaster.h" "$tree/src/engine/"
date=$(sed -n 's/^AC_SUBST(\[PM_DATE\], \[\([0-9-]*\)\])/\1/p' "$tree/configure.ac")
run sh "$tree/tools/bump-version.sh" --development 12.3.90
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif ! grep -q '^AC_INIT(\[puppetmaster\], \[12\.3\.90\],' "$tree/configure.ac"
then fail "AC_INIT not moved"
elif ! grep -q '^#define PM_VERSION_NUMBER[	 ]*120390$' \
    "$tree/src/engine/puppetmaster.h"; then fail "PM_VERSION_NUMBER not moved"
elif ! grep -q "^AC_SUBST(\[PM_DATE\], \[$date\])" "$tree/configure.ac"
then fail "PM_DATE moved"
elif ! cmp -s "$TOP_SRCDIR/NEWS" "$tree/NEWS"; then fail "NEWS changed"
else ok; fi

# The tree between releases is above the newest release in NEWS.
begin version-above-the-last-release
news=$(sed -n 's/^\([0-9][0-9.]*\) ([0-9-]*)$/\1/p' "$TOP_SRCDIR/NEWS" | head -n 1)
tree_version=$(sed -n 's/^AC_INIT(\[puppetmaster\], \[\([0-9.]*\)\],.*/\1/p' \
    "$TOP_SRCDIR/configure.ac")
if [ -z "$news" ] || [ -z "$tree_version" ]; then
	fail "no version: NEWS '$news', configure.ac '$tree_version'"
elif grep -q '^Since [0-9.]* (not released)$' "$TOP_SRCDIR/NEWS" &&
    [ "$(printf '%s\n%s\n' "$news" "$tree_version" | sort -V | tail -n 1)" = "$news" ]
then fail "unreleased changes, and the tree still says $tree_version (released $news)"
else ok; fi

# The manuals carry the date of the release they describe: the newest
# dated heading of NEWS (0.7.0's pages said the release before's).
begin manual-date-is-the-newest-release
news=$(sed -n 's/^[0-9][0-9.]* (\([0-9-]*\))$/\1/p' "$TOP_SRCDIR/NEWS" | head -n 1)
page=$(sed -n 's/^\.TH [^ ]* [0-9] \([0-9-]*\) .*/\1/p' \
    "$TOP_BUILDDIR/man/puppetmaster.1")
[ -n "$news" ] && [ "$news" = "$page" ] && ok ||
    fail "the manual says '$page', NEWS' newest release '$news'"

finish
