#!/bin/sh
# SPDX-License-Identifier: ISC
# bump-version.sh VERSION [DATE] - the one command of a release (see
# docs/releasing.md): write VERSION (x.y.z) and DATE (YYYY-MM-DD, today
# by default) into every place that carries them: configure.ac's AC_INIT
# and PM_DATE (the manuals' date), puppetmaster.h's PM_VERSION and
# PM_VERSION_NUMBER, and NEWS' "Since ... (not released)" heading, which
# becomes "VERSION (DATE)".  test-params checks that the copies agree.
#
# bump-version.sh --development VERSION - between releases, a version
# above the last one (0.7.90 after 0.7.0) in configure.ac and
# puppetmaster.h only: the manuals keep the release's date and NEWS its
# "Since ... (not released)" heading.
set -eu
cd "$(dirname "$0")/.."

die() { echo "bump-version: $*" >&2; exit 1; }

development=no
if [ "${1:-}" = --development ]; then
	development=yes
	shift
	[ $# -eq 1 ] || die "usage: tools/bump-version.sh --development VERSION"
fi
[ $# -ge 1 ] && [ $# -le 2 ] || die "usage: tools/bump-version.sh [--development] VERSION [DATE]"
version=$1
date=${2:-$(date -u +%Y-%m-%d)}
echo "$version" | grep -Eq '^[0-9]+\.[0-9]+\.[0-9]+$' ||
    die "$version: not a version x.y.z"
echo "$date" | grep -Eq '^[0-9]{4}-[0-9]{2}-[0-9]{2}$' ||
    die "$date: not a date YYYY-MM-DD"
IFS=. read -r major minor patch <<E
$version
E
[ "$minor" -lt 100 ] && [ "$patch" -lt 100 ] ||
    die "$version: minor and patch must be under 100 (PM_VERSION_NUMBER)"
number=$((major * 10000 + minor * 100 + patch))

# sub FILE SED-EXPRESSION WHAT: edit FILE in place, or fail naming WHAT.
sub() {
	sed "$2" "$1" >"$1.tmp"
	if cmp -s "$1" "$1.tmp"; then
		rm -f "$1.tmp"
		grep -q "$4" "$1" || die "$1: found no $3 to change"
		return 0
	fi
	mv "$1.tmp" "$1"
}
sub configure.ac "s/^AC_INIT(\[puppetmaster\], \[[0-9.]*\],/AC_INIT([puppetmaster], [$version],/" \
    "AC_INIT version" "AC_INIT(\[puppetmaster\], \[$version\],"
sub src/engine/puppetmaster.h \
    "s/^#define PM_VERSION\([	 ]*\)\"[0-9.]*\"/#define PM_VERSION\1\"$version\"/" \
    "PM_VERSION" "PM_VERSION.*\"$version\""
sub src/engine/puppetmaster.h \
    "s/^#define PM_VERSION_NUMBER\([	 ]*\)[0-9]*/#define PM_VERSION_NUMBER\1$number/" \
    "PM_VERSION_NUMBER" "PM_VERSION_NUMBER.*$number"
if [ "$development" = yes ]; then
	echo "bump-version: $version, a development version; commit it with the change of interface that asks for it"
	exit 0
fi
sub configure.ac "s/^AC_SUBST(\[PM_DATE\], \[[0-9-]*\])/AC_SUBST([PM_DATE], [$date])/" \
    "PM_DATE" "PM_DATE\], \[$date\]"
sub NEWS "s/^Since [0-9.]* (not released)\$/$version ($date)/" \
    "'Since ... (not released)' heading" "^$version ($date)\$"
echo "bump-version: $version ($date); now change libtool's version-info in configure.ac if the engine changed, commit, and tag v$version"
