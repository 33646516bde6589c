/* SPDX-License-Identifier: ISC */
/*
 * main.c - puppetmaster(1): dispatch to a subcommand.
 */
#include "config.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cmd.h"

/*
 * Whatever the command printed must have reached standard output: a
 * full disk or a closed pipe is a failure, not a silent success.
 */
static int
close_stdout(int rc)
{
	int failed = ferror(stdout);

	errno = 0;
	if (fclose(stdout) != 0)
		failed = 1;
	if (failed && rc == 0) {
		cmd_error("standard output: %s", errno != 0 ? strerror(errno) :
		    "write error");
		return 1;
	}
	return rc;
}

int
main(int argc, char **argv)
{
	const struct cmd_entry *c = argc > 1 ? cmd_find(argv[1]) : NULL;

	/* A command comes first; anything else is the interface's. */
	if (c != NULL)
		return close_stdout(c->run(argc - 1, argv + 1));
	return close_stdout(cmd_ui_entry.run(argc, argv));
}
