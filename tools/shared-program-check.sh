#!/bin/sh
# SPDX-License-Identifier: ISC
# ./configure --enable-shared-program links the program to
# libpuppetmaster.so, as a distribution ships it: a build from the
# release tarball, whose program needs the library's SONAME, runs the
# command-line and library tests, and installs a program that runs on
# the installed library.
#
#   sh tools/shared-program-check.sh puppetmaster-VERSION.tar.gz   (.ci/run)
set -eu
tarball=$(readlink -f "${1:?usage: tools/shared-program-check.sh TARBALL}")
work=$(mktemp -d "${TMPDIR:-/tmp}/pm-shared.XXXXXX")
trap 'rm -rf "$work"' EXIT
# output-paths.sh runs the program as nobody, who must reach it.
chmod 0755 "$work"

cd "$work"
tar xzf "$tarball"
cd puppetmaster-*
./configure -q --enable-shared-program --enable-werror >/dev/null
make -j"$(nproc)" >/dev/null
fail() { echo "shared-program: $*"; exit 1; }
soname=$(sed -n 's/^LIBPUPPETMASTER_SONAME = //p' Makefile)
readelf -d .libs/puppetmaster | grep -q "NEEDED.*\[$soname\]" ||
    fail "the program does not need $soname: $(readelf -d .libs/puppetmaster | grep NEEDED)"
make -j"$((2 * $(nproc)))" check \
    TESTS='tests/cli.sh tests/library.sh tests/embed.sh tests/output-paths.sh' \
    >check.log 2>&1 || { grep -h -B2 -A10 FAILED tests/*.log | head -n 60
	fail "its tests failed"; }
make install DESTDIR="$work/root" >install.log 2>&1 ||
    { tail -n 20 install.log; fail "make install failed"; }
bin=$(find "$work/root" -type f -name puppetmaster -perm -u+x | head -n 1)
lib=$(dirname "$(find "$work/root" -name "$soname" | head -n 1)")
LD_LIBRARY_PATH=$lib "$bin" --version >/dev/null ||
    fail "the installed program did not run on the installed library"
LD_LIBRARY_PATH=$lib ldd "$bin" | grep -q "$lib/$soname" ||
    fail "the installed program did not load $lib/$soname"
echo "shared-program: the program links $soname, passes its CLI tests and runs installed"
