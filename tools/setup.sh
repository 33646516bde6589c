#!/bin/sh
# SPDX-License-Identifier: ISC
# Set up a Debian 12 machine for Puppet Master from a fresh clone, build,
# and then either start the program or run every test:
#
#   sh tools/setup.sh run [ARGS]   install what is missing, build, run
#   sh tools/setup.sh test         install what is missing, build, test
#   sh tools/setup.sh deps         only install what is missing
#
# Needs root or sudo only when packages are missing.  Ends a test run with
# one line "N passed, N failed[, N skipped]" and exits non-zero on failure.
set -eu

cd "$(dirname "$0")/.."

PACKAGES="build-essential autoconf automake pkg-config libncurses-dev
libcmocka-dev libgpiod-dev liblo-dev liblo-tools clang tmux libxml2-utils
libtool mandoc"

install_missing() {
	missing=
	for p in $PACKAGES; do
		dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null |
		    grep -q 'install ok installed' || missing="$missing $p"
	done
	[ -z "$missing" ] && return 0
	if [ "$(id -u)" -eq 0 ]; then sudo=; else sudo=sudo; fi
	echo "setup: installing$missing" >&2
	$sudo apt-get update -qq
	DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq \
	    --no-install-recommends $missing >/dev/null
}

build() {
	if [ ! -x configure ] || [ configure.ac -nt configure ] ||
	    [ Makefile.am -nt configure ]; then
		autoreconf -fi
	fi
	[ -f Makefile ] || ./configure --enable-werror
	make -j"$(nproc)"
}

# Sum the cases of every test log: cmocka's "[ RUN ]" and "[ OK ]" lines
# (the shell tests print the same), and the harness verdict per program
# so a program that dies before its first case still counts as failed.
summary() {
	passed=0 failed=0 skipped=0
	for trs in tests/*.trs; do
		[ -f "$trs" ] || continue
		log=${trs%.trs}.log
		res=$(sed -n 's/^:test-result: //p' "$trs")
		ok=$(grep -c '^\[       OK \]' "$log" || true)
		run=$(grep -c '^\[ RUN      \]' "$log" || true)
		bad=$((run - ok))
		case $res in
		PASS) passed=$((passed + (ok > 0 ? ok : 1))) ;;
		SKIP) skipped=$((skipped + 1)) ;;
		*) passed=$((passed + ok))
		   failed=$((failed + (bad > 0 ? bad : 1))) ;;
		esac
	done
	if [ "$skipped" -gt 0 ]; then
		echo "$passed passed, $failed failed, $skipped skipped"
	else
		echo "$passed passed, $failed failed"
	fi
	[ "$failed" -eq 0 ]
}

case ${1:-} in
deps)
	install_missing
	;;
run)
	shift
	install_missing
	build
	# The bundled behaviours from this tree, not an installed copy.
	PUPPETMASTER_DATADIR=${PUPPETMASTER_DATADIR:-$PWD/data}
	export PUPPETMASTER_DATADIR
	exec ./puppetmaster "$@"
	;;
test)
	install_missing
	build
	rc=0
	# Twice as many jobs as cores: the terminal tests mostly wait.
	make -j"$((2 * $(nproc)))" check || rc=$?
	if [ "$rc" -ne 0 ]; then
		for trs in tests/*.trs; do
			grep -q '^:test-result: \(FAIL\|ERROR\)' "$trs" &&
			    { echo "--- ${trs%.trs}.log"; tail -n 30 "${trs%.trs}.log"; }
		done
	fi
	summary && [ "$rc" -eq 0 ]
	;;
*)
	echo "usage: sh tools/setup.sh run [ARGS] | test | deps" >&2
	exit 2
	;;
esac
