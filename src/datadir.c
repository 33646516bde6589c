/* SPDX-License-Identifier: ISC */
/*
 * datadir.c - where the bundled behaviours are: PUPPETMASTER_DATADIR if
 * set (the tests and tools/setup.sh point it at the source tree's data/),
 * else the configured data directory.  No build path is compiled in, so
 * two builds of one commit give the same binary.
 */
#include "config.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"

char *
datadir_path(const char *name, char *buf, size_t len)
{
	const char *dir = getenv("PUPPETMASTER_DATADIR");

	if (dir == NULL || *dir == '\0')
		dir = PM_DATADIR;
	snprintf(buf, len, "%s/%s", dir, name);
	return buf;
}

int
datadir_find(const char *name, char *buf, size_t len)
{
	return datadir_check(datadir_path(name, buf, len));
}

int
datadir_check(const char *path)
{
	const char *dir = getenv("PUPPETMASTER_DATADIR");

	if (access(path, R_OK) == 0)
		return 0;
	/* Most often a build run from its own tree before make install. */
	if (dir != NULL && *dir != '\0')
		cmd_error("%s: %s (PUPPETMASTER_DATADIR is set to a folder "
		    "without the bundled behaviours)", path, strerror(errno));
	else
		cmd_error("%s: %s (the bundled behaviours are not installed: "
		    "run 'make install', set PUPPETMASTER_DATADIR to the "
		    "source's data folder, or name a take)", path,
		    strerror(errno));
	return -1;
}
