/* SPDX-License-Identifier: ISC */
/*
 * datadir.c - where the bundled behaviours are: PUPPETMASTER_DATADIR if
 * set (the tests and tools/setup.sh point it at the source tree's data/),
 * else the configured data directory, else, before make install, the
 * data folder beside the program (./puppetmaster in its source tree).
 * No build path is compiled in, so two builds of one commit give the
 * same binary.
 */
#include "config.h"

#include <sys/stat.h>

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"

/* $PUPPETMASTER_DATADIR, or NULL if it is not set or empty. */
static const char *
datadir_override(void)
{
	const char *dir = getenv("PUPPETMASTER_DATADIR");

	return dir != NULL && *dir != '\0' ? dir : NULL;
}

static int
is_folder(const char *path)
{
	struct stat st;

	return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/*
 * The data folder beside the running program, if there is one: a build
 * run from its own tree finds the bundled behaviours without an install.
 */
static const char *
datadir_beside_program(void)
{
	static char dir[PATH_MAX];
	ssize_t n = readlink("/proc/self/exe", dir, sizeof dir - 6);
	char *slash;

	if (n <= 0)
		return NULL;
	dir[n] = '\0';
	if ((slash = strrchr(dir, '/')) == NULL)
		return NULL;
	strcpy(slash + 1, "data");
	return is_folder(dir) ? dir : NULL;
}

char *
datadir_path(const char *name, char *buf, size_t len)
{
	const char *dir = datadir_override();

	if (dir == NULL && !is_folder(PM_DATADIR))
		dir = datadir_beside_program();
	snprintf(buf, len, "%s/%s", dir != NULL ? dir : PM_DATADIR, name);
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
	int e;

	if (access(path, R_OK) == 0)
		return 0;
	e = errno;
	/* Most often a build run from its own tree before make install. */
	if (datadir_override() != NULL)
		cmd_error("%s: %s (PUPPETMASTER_DATADIR is set to a folder "
		    "without the bundled behaviours)", path, strerror(e));
	else
		cmd_error("%s: %s (the bundled behaviours are not installed: "
		    "run 'make install', set PUPPETMASTER_DATADIR to the "
		    "source's data folder, or name a take)", path,
		    strerror(e));
	return -1;
}
