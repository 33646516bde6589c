#!/bin/sh
# SPDX-License-Identifier: ISC
# abi-check.sh [BUILD] - libpuppetmaster's interface against the last
# release's, with abidiff (Debian: abigail-tools).  The release is NEWS'
# newest dated heading (0.7.0): its tag (v0.7.0) or, with no tag, the
# commit whose NEWS first says it; its library is built from a copy of
# that commit (git archive: no tag, branch or worktree is made).  BUILD
# is a built tree of this one (by default the current folder).  It fails
# when the change is not what the -version-info of configure.ac
# announces, by libtool's rules:
#
#	no change			anything
#	a compatible change (added)	current up
#	an incompatible change		current up, and a new SONAME
#					(current - age up)
#
# and it checks itself: the same change judged under the release's own
# version-info must fail.
set -eu
build=$(cd "${1:-.}" && pwd)
cd "$(dirname "$0")/.."

RELEASE=$(sed -n 's/^\([0-9][0-9.]*\) ([0-9-]*)$/\1/p' NEWS | head -n 1)
work=${TMPDIR:-/tmp}/pm-abi.$$
trap 'rm -rf "$work"' EXIT

die() { echo "abi-check: $*" >&2; exit 1; }
[ -n "$RELEASE" ] || die "NEWS names no release"
command -v abidiff >/dev/null 2>&1 ||
    die "abidiff not found (Debian: apt-get install abigail-tools)"
new_so=$build/.libs/libpuppetmaster.so
[ -f "$new_so" ] || die "$new_so: not built (make in $build first)"

if git rev-parse -q --verify "refs/tags/v$RELEASE" >/dev/null; then
	base=v$RELEASE
else
	base=$(git log --reverse --format=%H -G"^$RELEASE [(]" -- NEWS |
	    head -n 1)
	[ -n "$base" ] || die "no tag v$RELEASE and no commit of NEWS names $RELEASE"
fi

# The release's library, with debug information for abidiff.
mkdir -p "$work/old"
git archive "$base" | tar -x -C "$work/old"
(cd "$work/old" && autoreconf -fi >/dev/null 2>&1 &&
    ./configure -q --disable-interface --without-libgpiod \
	--without-liblo CFLAGS='-g -O2' >/dev/null &&
    make -j"$(nproc)" libpuppetmaster.la >/dev/null 2>&1) ||
    die "the library of $base did not build (in $work/old)"

# Only the public header's types count: a copy of each alone.
mkdir -p "$work/h-old" "$work/h-new"
cp "$work/old/src/engine/puppetmaster.h" "$work/h-old/"
cp src/engine/puppetmaster.h "$work/h-new/"

vinfo() { sed -n 's/^LIBPUPPETMASTER_VERSION_INFO = //p' "$1/Makefile"; }
old_vi=$(vinfo "$work/old")
new_vi=$(vinfo "$build")

set +e
abidiff --no-added-syms --headers-dir1 "$work/h-old" \
    --headers-dir2 "$work/h-new" "$work/old/.libs/libpuppetmaster.so" \
    "$new_so" >"$work/report"
rc=$?
set -e
[ $((rc & 3)) -eq 0 ] || { cat "$work/report"; die "abidiff failed (rc $rc)"; }
if [ $((rc & 8)) -ne 0 ]; then change=incompatible
elif [ $((rc & 4)) -ne 0 ]; then change=compatible
else change=none; fi

# judge OLD-VI NEW-VI: whether NEW-VI announces $change from OLD-VI.
judge() {
	IFS=: read -r c0 r0 a0 <<E
$1
E
	IFS=: read -r c1 r1 a1 <<E
$2
E
	case $change in
	none) return 0 ;;
	compatible) [ "$c1" -gt "$c0" ] ;;
	incompatible) [ "$c1" -gt "$c0" ] &&
	    [ $((c1 - a1)) -gt $((c0 - a0)) ] ;;
	esac
}

echo "abi-check: $base ($RELEASE, $old_vi) against $build ($new_vi): $change change"
if ! judge "$old_vi" "$new_vi"; then
	sed -n '1,60p' "$work/report"
	die "an $change change that -version-info $new_vi does not announce (from $old_vi, libtool's rules: see docs/releasing.md)"
fi
# The check itself: were the version not moved, it would have failed.
if [ "$change" != none ] && judge "$old_vi" "$old_vi"; then
	die "self-check: an $change change passed under $RELEASE's own version-info $old_vi"
fi
echo "abi-check: -version-info $new_vi announces it"
