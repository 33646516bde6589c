#!/bin/sh
# SPDX-License-Identifier: ISC
# Two builds of one release tarball, unpacked in folders of different
# names and depths, must give byte-identical stripped binaries: the
# program and the shared library.  No build or source path may be in
# them.
#
#   sh tools/reproducible.sh puppetmaster-VERSION.tar.gz   (.ci/run calls it)
set -eu
tarball=$(readlink -f "${1:?usage: tools/reproducible.sh TARBALL}")
work=$(mktemp -d "${TMPDIR:-/tmp}/pm-repro.XXXXXX")
trap 'rm -rf "$work"' EXIT

for dir in one somewhere/much/deeper/two; do
	mkdir -p "$work/$dir"
	(cd "$work/$dir" && tar xzf "$tarball" && cd puppetmaster-* &&
	    ./configure -q >/dev/null &&
	    make -j"$(nproc)" puppetmaster libpuppetmaster.la >/dev/null &&
	    strip -o "$work/$(basename "$dir").program" puppetmaster &&
	    strip -o "$work/$(basename "$dir").so" \
		.libs/libpuppetmaster.so.*.*.*)
done
status=0
for f in program so; do
	if cmp -s "$work/one.$f" "$work/two.$f"; then
		echo "reproducible: the stripped $f is the same from both folders"
	else
		echo "reproducible: the stripped $f differs between two folders:"
		cmp -l "$work/one.$f" "$work/two.$f" | head -n 5
		status=1
	fi
	if grep -q "$work" "$work/one.$f"; then
		echo "reproducible: the $f holds its build path"
		status=1
	fi
done
exit $status
