/* SPDX-License-Identifier: ISC */
/*
 * cmd-tune.c - puppetmaster tune: choose a behaviour's engine parameters
 * by its own demonstration (pm_tune()) and write them into the take.
 */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "take-train.h"

enum { TUNE_OPT_TRIALS, TUNE_OPT_OUTPUT };

static const struct cmd_option tune_options[] = {
	[TUNE_OPT_TRIALS] = { "trials", 0, "N",
	    "try at most N parameter sets (25)" },
	[TUNE_OPT_OUTPUT] = { "output", 'o', "FILE",
	    "write to FILE (may be TAKE), not standard output" },
	{ NULL, 0, NULL, NULL }
};

/*
 * Tuning starts from the defaults and writes only what it chose: say,
 * a line each, which of the take's own parameters (in old) stay and
 * which go, and what takes their place.
 */
static void
tell_kept(const char *path, const struct take *old, const struct take *t)
{
	struct pm_params p;
	double v;

	take_params(t, 0, &p);
	for (size_t i = 0; i < old->nparam; i++) {
		const char *name = old->param[i].name;
		size_t j;

		for (j = 0; j < t->nparam; j++)
			if (strcmp(t->param[j].name, name) == 0)
				break;
		if (pm_params_get(&p, name, &v) != PM_OK)
			continue;
		if (v == old->param[i].value)
			cmd_wrapf(stderr, 14, "puppetmaster: %s: keeps param "
			    "%s %g", path, name, v);
		else
			cmd_wrapf(stderr, 14, "puppetmaster: %s: drops param "
			    "%s %g for %g%s", path, name, old->param[i].value,
			    v, j < t->nparam ? "" : ", the default");
	}
}

static int
cmd_tune(int argc, char **argv)
{
	const char *output = "-";
	struct pm_tune_report rep;
	struct cmd_args a;
	struct take t, old;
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
	/* Only the metadata: take_tune() leaves the rows where they are. */
	old = t;
	e = take_tune(&t, (int)trials, &rep);
	if (e != PM_OK) {
		if (e == PM_ERR_SHORT)
			cmd_error("tune: %s: too short to tune (it needs %g s "
			    "or more)", a.rest[0], PM_TUNE_MIN_S);
		else
			cmd_error("tune: %s: %s", a.rest[0], pm_strerror(e));
		take_free(&t);
		return 1;
	}
	if (take_write(output, &t, err, sizeof err) != 0) {
		cmd_error("%s", err);
		take_free(&t);
		return 1;
	}
	tell_kept(a.rest[0], &old, &t);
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
