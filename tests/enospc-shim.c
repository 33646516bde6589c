/* SPDX-License-Identifier: ISC */
/*
 * enospc-shim.c - a disk that fills up, for one file, in the tests.
 * Loaded with LD_PRELOAD: write(2) and writev(2) to a file whose name
 * contains $ENOSPC_NAME stop at $ENOSPC_BYTES bytes in all; the write
 * that reaches the limit is cut short there, as on a full disk, and
 * every one after fails with ENOSPC.  Other files are not touched.
 */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE		/* RTLD_NEXT */
#endif

#include <sys/types.h>
#include <sys/uio.h>

#include <dlfcn.h>
#include <errno.h>
#include <stdlib.h>
#include <unistd.h>

#include "shim.h"

ssize_t write(int, const void *, size_t);
ssize_t writev(int, const struct iovec *, int);

static unsigned long long used;	/* bytes that went to such files */

/* Whether fd is a file the shim fills up. */
static int
is_full_file(int fd)
{
	const char *want = getenv("ENOSPC_NAME");

	if (want == NULL || *want == '\0' || getenv("ENOSPC_BYTES") == NULL)
		return 0;
	return shim_fd_named(fd, want);
}

ssize_t
write(int fd, const void *buf, size_t n)
{
	static ssize_t (*real)(int, const void *, size_t);
	ssize_t w;

	if (real == NULL)
		real = (ssize_t (*)(int, const void *, size_t))dlsym(RTLD_NEXT,
		    "write");
	if (n == 0 || !is_full_file(fd))
		return real(fd, buf, n);
	if ((n = shim_allowed("ENOSPC_BYTES", used, n)) == 0) {
		errno = ENOSPC;
		return -1;
	}
	if ((w = real(fd, buf, n)) > 0)
		used += (unsigned long long)w;
	return w;
}

/* One buffer at a time, through write() above: short is fine. */
ssize_t
writev(int fd, const struct iovec *iov, int cnt)
{
	ssize_t w, done = 0;

	for (int i = 0; i < cnt; i++) {
		w = write(fd, iov[i].iov_base, iov[i].iov_len);
		if (w < 0)
			return done > 0 ? done : -1;
		done += w;
		if ((size_t)w < iov[i].iov_len)
			break;
	}
	return done;
}
