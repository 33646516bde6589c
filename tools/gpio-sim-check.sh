#!/bin/sh
# SPDX-License-Identifier: ISC
# The GPIO backend on a real kernel's simulated chip, with libgpiod 1.6
# (Debian 12) and 2.x (bookworm-backports, as tools/gpiod2-check.sh gets
# it): a small kernel with gpio-sim from Debian's linux-source-6.1 boots in
# QEMU with the program in an initramfs, and tools/gpio-sim/guest.sh runs
# the cases there (docs/notes/gpio-sim.md says which, and what a run
# printed).  Not part of CI: it takes minutes.
#
#   sh tools/gpio-sim-check.sh [CACHE [LABEL=PROGRAM]...]   (from the tree)
#
# CACHE (default ./build-gpio-sim) keeps the kernel, built once, and the
# two build trees.  With LABEL=PROGRAM pairs, those programs are booted
# instead of the two builds (an older build, to see a case fail).  Installs
# the Debian packages it needs; writes nothing outside CACHE but /tmp's
# GPIOD2 folder when the 2.x build is made.  Ends with "N passed, N failed".
set -e
[ -f tools/gpio-sim/guest.sh ] || { echo "gpio-sim-check.sh: run it from the source tree" >&2; exit 2; }
src=$(pwd)
mkdir -p "${1:-build-gpio-sim}"
CACHE=$(cd "${1:-build-gpio-sim}" && pwd)
[ $# -gt 0 ] && shift

need="linux-source-6.1 qemu-system-x86 busybox-static cpio flex bison bc
libelf-dev libssl-dev xz-utils make gcc"
missing=
for p in $need; do
	dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ]; then
	apt-get update -qq
	DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    --no-install-recommends $missing >/dev/null
fi

echo "kernel: $CACHE/bzImage (log: $CACHE/kernel.log)"
sh tools/gpio-sim/kernel.sh "$CACHE" >"$CACHE/kernel.log" 2>&1 ||
	{ tail -n 30 "$CACHE/kernel.log"; echo "0 passed, 1 failed"; exit 1; }

# The programs: each libgpiod in a build tree of its own, from a copy of
# the tree's files as they are (the tree itself may be configured in place,
# which a build elsewhere refuses), dated now so that make builds again
# whatever differs from the last copy.
if [ $# -eq 0 ]; then
	echo "programs: $CACHE/gpiod1.6, $CACHE/gpiod2 (log: $CACHE/build.log)"
	if ! {
		rm -rf "$CACHE/src" && mkdir "$CACHE/src" &&
		git ls-files -z | xargs -0 tar -cf - | tar -xmf - -C "$CACHE/src" &&
		cd "$CACHE/src" && autoreconf -fi &&
		mkdir -p "$CACHE/gpiod1.6" && cd "$CACHE/gpiod1.6" &&
		"$CACHE/src/configure" --enable-werror --with-libgpiod=yes &&
		grep -q '^/\* #undef HAVE_LIBGPIOD_V2 \*/' config.h &&
		make -j2 puppetmaster && cd "$CACHE/src" &&
		GPIOD2=$CACHE/gpiod2-debs sh tools/gpiod2-check.sh --program "$CACHE/gpiod2"
	} >"$CACHE/build.log" 2>&1; then
		tail -n 30 "$CACHE/build.log"
		echo "0 passed, 1 failed"
		exit 1
	fi
	cd "$src"
	set -- "libgpiod-1.6=$CACHE/gpiod1.6/puppetmaster" \
	    "libgpiod-2=$CACHE/gpiod2/puppetmaster"
fi

# The initramfs of one program: busybox, the program and the libraries
# ldd names (at the paths it names), the guest script as /init; packed
# by the kernel's own gen_init_cpio, so /dev/console needs no mknod.
initramfs() {
	label=$1 prog=$2 out=$3 list=$CACHE/$label.list
	printf '%s\n' "$label" >"$CACHE/$label.label"
	{
		echo "dir /dev 755 0 0"
		echo "nod /dev/console 600 0 0 c 5 1"
		for d in /bin /proc /sys /usr; do echo "dir $d 755 0 0"; done
		echo "dir /tmp 1777 0 0"
		echo "file /bin/busybox /bin/busybox 755 0 0"
		echo "slink /bin/sh busybox 777 0 0"
		echo "file /bin/puppetmaster $prog 755 0 0"
		echo "file /init $src/tools/gpio-sim/guest.sh 755 0 0"
		echo "file /label $CACHE/$label.label 644 0 0"
		for lib in $(ldd "$prog" | awk '/=> \// { print $3 } /^\t\// { print $1 }'); do
			d=$(dirname "$lib")
			while [ "$d" != / ]; do
				echo "dir $d 755 0 0"
				d=$(dirname "$d")
			done
			echo "file $lib $(readlink -f "$lib") 755 0 0"
		done
	} | awk '!seen[$0]++ { print length($2), $0 }' | sort -n -s -k1,1 |
	    cut -d' ' -f2- >"$list"	# a folder before what is in it
	"$CACHE/linux-source-6.1/usr/gen_init_cpio" "$list" >"$out"
}

accel=
[ -w /dev/kvm ] && accel="-accel kvm"
passed=0 failed=0
for pair in "$@"; do
	label=${pair%%=*} prog=${pair#*=}
	[ -x "$prog" ] || { echo "FAIL $label: no program $prog"; failed=$((failed + 1)); continue; }
	initramfs "$label" "$prog" "$CACHE/$label.cpio"
	echo "boot: $label ($prog; console: $CACHE/$label.log)"
	timeout 600 qemu-system-x86_64 $accel -nographic -no-reboot -m 256M \
	    -kernel "$CACHE/bzImage" -initrd "$CACHE/$label.cpio" \
	    -append "console=ttyS0 panic=-1 quiet" </dev/null \
	    >"$CACHE/$label.log" 2>&1 || true
	tr -d '\r' <"$CACHE/$label.log" | grep -E '^(PASS|FAIL|  )' || true
	p=$(tr -d '\r' <"$CACHE/$label.log" | grep -c '^PASS ' || true)
	f=$(tr -d '\r' <"$CACHE/$label.log" | grep -c '^FAIL ' || true)
	# A guest that did not reach its end failed, whatever it printed.
	if ! tr -d '\r' <"$CACHE/$label.log" | grep -q "^GUEST $label: "; then
		echo "FAIL $label: the guest did not finish (see $CACHE/$label.log)"
		tail -n 20 "$CACHE/$label.log"
		f=$((f + 1))
	fi
	passed=$((passed + p)) failed=$((failed + f))
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
