/* SPDX-License-Identifier: ISC */
/*
 * cmd-tune.c - puppetmaster tune: choose a behaviour's engine parameters
 * by its own demonstration (pm_tune()) and write them into the take.
 */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>

#include "cmd.h"

enum { TUNE_OPT_TRIALS, TUNE_OPT_OUTPUT };

static const struct cmd_option tune_options[] = {
	[TUNE_OPT_TRIALS] = { "trials", 0, "N",
	    "try at most N parameter sets (25)" },
	[TUNE_OPT_OUTPUT] = { "output", 'o', "FILE",
	    "write to FILE (may be TAKE), not standard output" },
	{ NULL, 0, NULL, NULL }
};

static int
cmd_tune(int argc, char **argv)
{
	const char *output = "-";
	struct pm_tune_report rep;
	struct cmd_args a;
	struct take t;
	enum pm_error e;
	char err[512], *end;
	long trials = PM_TUNE_TRIALS;
	int c;

	cmd_args_start(&a, &cmd_tune_entry, argc, argv);
	while ((c = cmd_args_next(&a)) >= 0) {
		switch (c) {
		case TUNE_OPT_TRIALS:
			trials = strtol(a.arg, &end, 10);
			if (end == a.arg || *end != '\0' || trials < 1 ||
			    trials > 100000)
				return cmd_usage_error("tune", "--trials wants "
				    "a count from 1 to 100000, not '%s'",
				    a.arg);
			break;
		case TUNE_OPT_OUTPUT:
			output = a.arg;
			break;
		}
	}
	if (c == CMD_ARGS_EXIT)
		return a.status;
	if (a.nrest != 1)
		return cmd_usage_error("tune", "wants one TAKE, got %d",
		    a.nrest);
	if (cmd_load_behavior(a.rest[0], &t) != 0)
		return 1;
	e = take_tune(&t, (int)trials, &rep);
	if (e != PM_OK) {
		cmd_error("tune: %s: %s", a.rest[0], e == PM_ERR_SHORT ?
		    "too short to tune (it needs 16 s or more)" :
		    pm_strerror(e));
		take_free(&t);
		return 1;
	}
	if (take_write(output, &t, err, sizeof err) != 0) {
		cmd_error("%s", err);
		take_free(&t);
		return 1;
	}
	cmd_wrapf(stderr, 14, "puppetmaster: tuned in %d trials: held-out "
	    "score %.3f, the defaults' %.3f; %zu parameter%s changed",
	    rep.trials, rep.score, rep.base_score, t.nparam,
	    t.nparam == 1 ? "" : "s");
	take_free(&t);
	return 0;
}

const struct cmd_entry cmd_tune_entry = {
	.name = "tune",
	.run = cmd_tune,
	.usage = "TAKE",
	.summary = "Choose a behaviour's engine parameters by its own "
	    "demonstration: synthesise\nheld-out stretches of it from the "
	    "rest, keep the settings that come\nclosest, and write them into "
	    "the take (# param: lines).",
	.options = tune_options,
};
