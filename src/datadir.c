/* SPDX-License-Identifier: ISC */
/*
 * datadir.c - where the bundled behaviours are: PUPPETMASTER_DATADIR if
 * set (the tests and tools/setup.sh point it at the source tree's data/),
 * else the configured data directory.  No build path is compiled in, so
 * two builds of one commit give the same binary.
 */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>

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
