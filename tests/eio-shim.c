/* SPDX-License-Identifier: ISC */
/*
 * eio-shim.c - an input that breaks, for the tests.  Loaded with
 * LD_PRELOAD: read(2) of standard input, or of a file whose name
 * contains $EIO_NAME if that is set, gives $EIO_BYTES bytes in all; the
 * read that reaches the limit is cut short there, and every one after
 * fails with EIO, as a disk or a terminal gone bad does.  Other
 * descriptors are not touched.
 */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE		/* RTLD_NEXT */
#endif

#include <sys/types.h>

#include <dlfcn.h>
#include <errno.h>
#include <stdlib.h>
#include <unistd.h>

#include "shim.h"

ssize_t read(int, void *, size_t);

static unsigned long long given;	/* bytes read from such files */

/* Whether fd is the input the shim breaks. */
static int
is_broken_input(int fd)
{
	const char *want = getenv("EIO_NAME");

	if (getenv("EIO_BYTES") == NULL)
		return 0;
	if (want == NULL || *want == '\0')
		return fd == STDIN_FILENO;
	return shim_fd_named(fd, want);
}

ssize_t
read(int fd, void *buf, size_t n)
{
	static ssize_t (*real)(int, void *, size_t);
	ssize_t r;

	if (real == NULL)
		real = (ssize_t (*)(int, void *, size_t))dlsym(RTLD_NEXT,
		    "read");
	if (n == 0 || !is_broken_input(fd))
		return real(fd, buf, n);
	if ((n = shim_allowed("EIO_BYTES", given, n)) == 0) {
		errno = EIO;
		return -1;
	}
	if ((r = real(fd, buf, n)) > 0)
		given += (unsigned long long)r;
	return r;
}
