/* SPDX-License-Identifier: ISC */
/*
 * regular-file.c - open for reading only what is a regular file.
 */
#include "config.h"

#include "regular-file.h"

#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <unistd.h>

FILE *
regular_fopen(const char *path, const char **why)
{
	struct stat st;
	FILE *f;
	int fd, fl, e;

	/* O_NONBLOCK: opening a FIFO with no writer returns at once. */
	if ((fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC)) == -1) {
		*why = strerror(errno);
		return NULL;
	}
	if (fstat(fd, &st) != 0) {
		e = errno;
		close(fd);
		*why = strerror(e);
		return NULL;
	}
	if (!S_ISREG(st.st_mode)) {
		close(fd);
		*why = S_ISDIR(st.st_mode) ? strerror(EISDIR) :
		    "not a regular file";
		return NULL;
	}
	/* A regular file never blocks, but reads stay plain reads. */
	if ((fl = fcntl(fd, F_GETFL)) == -1 ||
	    fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) == -1 ||
	    (f = fdopen(fd, "r")) == NULL) {
		e = errno;
		close(fd);
		*why = strerror(e);
		return NULL;
	}
	return f;
}
