#!/bin/sh
# SPDX-License-Identifier: ISC
# ./configure --disable-interface builds the library, the commands and
# the headless mode without ncurses: a build from the release tarball
# that links no curses, runs a command and the headless mode, and says
# why there is no interface.
#
#   sh tools/no-interface-check.sh puppetmaster-VERSION.tar.gz   (.ci/run)
set -eu
tarball=$(readlink -f "${1:?usage: tools/no-interface-check.sh TARBALL}")
work=$(mktemp -d "${TMPDIR:-/tmp}/pm-nocurses.XXXXXX")
trap 'rm -rf "$work"' EXIT

cd "$work"
tar xzf "$tarball"
cd puppetmaster-*
./configure -q --disable-interface --enable-werror >/dev/null
make -j"$(nproc)" puppetmaster libpuppetmaster.la >/dev/null
fail() { echo "no-interface: $*"; exit 1; }
if readelf -d puppetmaster | grep -q 'ncurses\|tinfo'; then
	fail "the program links curses: $(readelf -d puppetmaster | grep NEEDED)"
fi
export PUPPETMASTER_DATADIR="$PWD/data"
./puppetmaster info data/stalker.take >/dev/null || fail "info failed"
printf 'main 10 10 0\nmain 11 10 0\n' |
    ./puppetmaster --headless --input lines --duration 1 >/dev/null ||
    fail "the headless mode failed"
if ./puppetmaster data/stalker.take </dev/null >out 2>err; then
	fail "the interface started in a build without it"
fi
grep -q 'without the terminal interface' err ||
    fail "no reason given: $(cat err)"
! ./puppetmaster --list-inputs | grep -q '^  curses ' ||
    fail "--list-inputs offers curses"
echo "no-interface: the library, the commands and --headless build and run without ncurses"
