/*
 * datadir.c - where the bundled behaviours are.
 */
#include "config.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"

/* True if the running program sits in the directory it was built in. */
static int
in_build_tree(void)
{
	char exe[PATH_MAX], *slash;
	ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);

	if (n <= 0)
		return 0;
	exe[n] = '\0';
	if ((slash = strrchr(exe, '/')) != NULL)
		*slash = '\0';
	return strcmp(exe, PM_BUILDDIR) == 0;
}

char *
datadir_path(const char *name, char *buf, size_t len)
{
	const char *dir = getenv("PUPPETMASTER_DATADIR");

	if (dir == NULL || *dir == '\0')
		dir = in_build_tree() ? PM_SRCDATADIR : PM_DATADIR;
	snprintf(buf, len, "%s/%s", dir, name);
	return buf;
}
