/* SPDX-License-Identifier: ISC */
/*
 * shim.h - what the tests' LD_PRELOAD shims share (enospc-shim.c,
 * eio-shim.c): which descriptor they break, and a budget of bytes that
 * runs out.
 */
#ifndef SHIM_H
#define SHIM_H

#include <sys/types.h>

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Whether the file open on fd has a name that contains want. */
static int
shim_fd_named(int fd, const char *want)
{
	char link[64], name[PATH_MAX];
	ssize_t n;

	snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
	if ((n = readlink(link, name, sizeof name - 1)) < 0)
		return 0;
	name[n] = '\0';
	return strstr(name, want) != NULL;
}

/*
 * How many of n bytes a budget of $limit bytes in all still allows,
 * used of it spent: 0 once it has run out.
 */
static size_t
shim_allowed(const char *limit, unsigned long long used, size_t n)
{
	unsigned long long max = strtoull(getenv(limit), NULL, 10);

	if (used >= max)
		return 0;
	return n > max - used ? (size_t)(max - used) : n;
}

#endif
