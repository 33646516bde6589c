/* SPDX-License-Identifier: ISC */
/*
 * cmd.c - what the commands share: messages and reading takes (cmd.h).
 * main.c and the cmd-*.c call down into here, so none of them calls
 * another in a circle (tests/no-cycles.sh).
 */
#include "config.h"

#include <stdarg.h>
#include <stdio.h>

#include "cmd.h"
#include "take-train.h"

void
cmd_error(const char *fmt, ...)
{
	va_list ap;

	fputs("puppetmaster: ", stderr);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
}

int
cmd_usage_error(const char *cmd, const char *fmt, ...)
{
	va_list ap;

	fprintf(stderr, "puppetmaster%s%s: ", cmd != NULL ? " " : "",
	    cmd != NULL ? cmd : "");
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, "\nTry 'puppetmaster %s%s--help'.\n",
	    cmd != NULL ? cmd : "", cmd != NULL ? " " : "");
	return EXIT_USAGE;
}

int
cmd_load_input(const char *path, struct take *t)
{
	char err[512];

	if (take_read(path, t, err, sizeof err) != 0) {
		cmd_error("%s", err);
		return -1;
	}
	/* A recovered take: what was left out. */
	if (err[0] != '\0')
		cmd_error("%s", err);
	return 0;
}

enum pm_error
cmd_train(const struct take *t, const char *path, unsigned flags,
    struct pm_behavior **out)
{
	struct take_tuning tu;
	enum pm_error e = take_train_tuned(t, flags, out, &tu);

	if (e == PM_OK && tu.why[0] != '\0')
		fprintf(stderr, "puppetmaster: %s: not tuned: %s\n", path,
		    tu.why);
	return e;
}

int
cmd_load_behavior(const char *path, struct take *t)
{
	struct pm_params p;

	if (cmd_load_input(path, t) != 0)
		return -1;
	pm_params_default(&p);
	if (t->reactor == NULL) {
		cmd_error("%s: not a behaviour: no reactor_x, reactor_y, "
		    "reactor_dir columns", path);
		take_free(t);
		return -1;
	}
	if (t->n < (size_t)p.window + 1) {
		cmd_error("%s: behaviour has %zu rows, needs at least %d "
		    "(window of %d + 1)", path, t->n, p.window + 1, p.window);
		take_free(t);
		return -1;
	}
	return 0;
}
