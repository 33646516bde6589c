#!/bin/sh
# SPDX-License-Identifier: ISC
# Build and test the libgpiod 2.x path on Debian 12: libgpiod-dev from
# bookworm-backports, unpacked under $GPIOD2 (nothing is installed), the
# backports source derived from the system's own debian.sources.
#
#   sh tools/gpiod2-check.sh     (from the source tree; .ci/run calls it)
#   sh tools/gpiod2-check.sh --program BUILD
#
# Builds the whole program against 2.x in build-gpiod2/ and runs the GPIO
# tests there (the rest of the suite runs against 1.6 in the main build).
# With --program, only the program, in BUILD (tools/gpio-sim-check.sh
# boots it on a kernel's simulated chip).
set -e
build=build-gpiod2
if [ $# -eq 2 ] && [ "$1" = --program ]; then
	build=$2
elif [ $# -ne 0 ]; then
	echo "usage: gpiod2-check.sh [--program BUILD]" >&2
	exit 2
fi
GPIOD2=${GPIOD2:-${TMPDIR:-/tmp}/gpiod2}
mkdir -p "$GPIOD2/apt/parts" "$GPIOD2/apt/lists/partial" \
	"$GPIOD2/apt/cache/archives/partial" "$GPIOD2/root"
awk -v RS= '$0 ~ /(^|\n)Suites:([^\n]* )?bookworm( |\n|$)/ {
	n = split($0, l, "\n")
	for (i = 1; i <= n; i++) {
		if (l[i] ~ /^#/)
			continue
		if (l[i] ~ /^Suites:/)
			l[i] = "Suites: bookworm-backports"
		print l[i]
	}
	exit
}' /etc/apt/sources.list.d/debian.sources >"$GPIOD2/apt/parts/backports.sources"
APT="-o Dir::Etc::sourcelist=/dev/null -o Dir::Etc::sourceparts=$GPIOD2/apt/parts"
APT="$APT -o Dir::State::Lists=$GPIOD2/apt/lists -o Dir::Cache=$GPIOD2/apt/cache"
apt-get $APT update
(cd "$GPIOD2" && apt-get $APT download -t bookworm-backports libgpiod-dev libgpiod3)
for d in "$GPIOD2"/*.deb; do dpkg-deb -x "$d" "$GPIOD2/root"; done
lib=$(dirname "$(find "$GPIOD2/root" -name libgpiod.so | head -n 1)")
src=$(pwd)
autoreconf -fi
mkdir -p "$build"
cd "$build"
"$src/configure" --enable-werror --with-libgpiod=yes \
	GPIOD_CFLAGS="-I$GPIOD2/root/usr/include" \
	GPIOD_LIBS="-L$lib -Wl,-rpath,$lib -lgpiod"
grep -q '^#define HAVE_LIBGPIOD_V2 1' config.h
if [ $# -eq 2 ]; then
	make -j"$(nproc)" puppetmaster
	exit 0
fi
make -j"$(nproc)"
make -j"$(nproc)" check TESTS="tests/test-gpio tests/test-quadrature"
