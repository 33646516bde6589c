#!/bin/sh
# SPDX-License-Identifier: ISC
# Build, once, a small x86-64 kernel with gpio-sim from Debian's
# linux-source-6.1: tinyconfig plus what the check's guest needs.
#
#   sh tools/gpio-sim/kernel.sh CACHE     (CACHE/bzImage when done)
#
# The tree is unpacked under CACHE and kept, so a second run only
# checks that bzImage was built with these options (a change of them
# builds again, only what they touch).
set -e
CACHE=$1
[ -n "$CACHE" ] || { echo "usage: kernel.sh CACHE" >&2; exit 2; }
# Each option the guest uses, in the order the guest meets them: a
# 64-bit kernel with a serial console, an initramfs of ELF programs and
# scripts, the file systems it mounts, the GPIO character device (both
# uAPIs: libgpiod 1.6 speaks v1, 2.x v2) with gpio-sim, and what the
# program and its libraries call (futexes, epoll, timerfd).
options="64BIT
PRINTK TTY SERIAL_8250 SERIAL_8250_CONSOLE
BLK_DEV_INITRD BINFMT_ELF BINFMT_SCRIPT
DEVTMPFS PROC_FS SYSFS CONFIGFS_FS
GPIOLIB GPIO_CDEV GPIO_CDEV_V1 GPIO_SIM
FUTEX EPOLL TIMERFD"
[ -f "$CACHE/bzImage" ] && [ "$(cat "$CACHE/kernel.options" 2>/dev/null)" = \
    "$options" ] && exit 0
tarball=$(ls /usr/src/linux-source-6.1.tar.* 2>/dev/null | head -n 1)
[ -n "$tarball" ] || { echo "kernel.sh: no /usr/src/linux-source-6.1.tar.*" \
	"(apt-get install linux-source-6.1)" >&2; exit 1; }
mkdir -p "$CACHE"
src=$CACHE/linux-source-6.1
[ -d "$src" ] || tar -xf "$tarball" -C "$CACHE"
cd "$src"
make ARCH=x86_64 tinyconfig >/dev/null
for o in $options; do
	scripts/config --enable "$o"
done
make ARCH=x86_64 olddefconfig >/dev/null
for o in $options; do
	grep -q "^CONFIG_$o=y" .config || {
		echo "kernel.sh: CONFIG_$o is not set after olddefconfig" >&2
		exit 1
	}
done
make ARCH=x86_64 -j2 bzImage
# The guest's initramfs is packed by the kernel's own tool (device nodes
# without mknod).
[ -x usr/gen_init_cpio ] || cc -O2 -o usr/gen_init_cpio usr/gen_init_cpio.c
cp arch/x86/boot/bzImage "$CACHE/bzImage.new"
mv "$CACHE/bzImage.new" "$CACHE/bzImage"
printf '%s\n' "$options" >"$CACHE/kernel.options"
