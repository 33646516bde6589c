/* SPDX-License-Identifier: ISC */
/*
 * cmd-demo.c - puppetmaster demo: the bundled (or a given) behaviour
 * driven along the bundled walk, headless, with a report of what the
 * reactor did: a look at the engine where there is no terminal.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "take-train.h"

#define DEMO_INPUT "walk.take"
#define RAD2DEG (180.0 / 3.14159265358979323846)

/* Where the reactor stands as seen by the main character, in degrees. */
static double
bearing(const struct pm_pose *m, const struct pm_pose *r)
{
	return pm_wrap(atan2(r->y - m->y, r->x - m->x) - m->dir) * RAD2DEG;
}

static void
report(const struct take *out)
{
	size_t every = (size_t)(out->rate + 0.5), behind = 0, nsit = 0;
	double dist = 0;
	long sit;

	printf("%7s  %-20s  %-20s  %6s  %7s  %s\n", "t (s)", "main x y dir",
	    "reactor x y dir", "dist", "bearing", "mode");
	for (size_t i = 0; i < out->n; i++) {
		const struct pm_pose *m = &out->main[i], *r = &out->reactor[i];
		double d = hypot(r->x - m->x, r->y - m->y);
		double b = bearing(m, r);

		dist += d;
		behind += fabs(b) > 90;
		nsit += out->mode[i] == PM_MODE_SITUATION;
		if (i % every != 0)
			continue;
		printf("%7.2f  %6.1f %5.1f %6.0f  %6.1f %5.1f %6.0f  %6.1f  "
		    "%7.0f  %s\n", out->t0 + (double)i / out->rate, m->x, m->y,
		    pm_wrap(m->dir) * RAD2DEG, r->x, r->y,
		    pm_wrap(r->dir) * RAD2DEG, d, b, take_mode_name(out->mode[i]));
	}
	/* The two shares of the matches sum to 100 as printed. */
	sit = lround(100.0 * (double)nsit / (double)(out->n - 1));
	printf("\n");
	cmd_wrapf(stdout, 0, "%zu steps: mean distance %.1f units, reactor "
	    "behind the main character %.0f%% of the time;\nmatches: %ld%% "
	    "situation, %ld%% coherence.", out->n, dist / (double)out->n,
	    100.0 * (double)behind / (double)out->n, sit, 100 - sit);
}

static int
cmd_demo(int argc, char **argv)
{
	char behpath[4096], inpath[4096];
	struct take beh, in, out;
	struct cmd_args p;
	int c, rc = 1;

	cmd_args_start(&p, &cmd_demo_entry, argc, argv);
	while ((c = cmd_args_next(&p)) >= 0)
		;
	if (c == CMD_ARGS_EXIT)
		return p.status;
	if (p.nrest > 1)
		return cmd_usage_error("demo", "wants at most one BEHAVIOR, "
		    "got %d", p.nrest);
	if (p.nrest == 1)
		snprintf(behpath, sizeof behpath, "%s", p.rest[0]);
	else if (datadir_find(DEFAULT_BEHAVIOR, behpath, sizeof behpath) != 0)
		return 1;
	if (datadir_find(DEMO_INPUT, inpath, sizeof inpath) != 0)
		return 1;

	if (cmd_load_behavior(behpath, &beh) != 0)
		return 1;
	if (cmd_load_input(inpath, &in) != 0) {
		take_free(&beh);
		return 1;
	}
	cmd_wrapf(stdout, 0, "Puppet Master demo, headless (run puppetmaster "
	    "with no command for the terminal interface).");
	/* A path is a word: on a line of its own if it does not fit. */
	cmd_wrapf(stdout, 11, "behaviour: %s (%s, %zu rows, %.1f s)",
	    beh.name[0] ? beh.name : "unnamed", behpath, beh.n,
	    (double)beh.n / beh.rate);
	cmd_wrapf(stdout, 11, "input:     %s (%s, %zu rows, %.1f s)",
	    in.name[0] ? in.name : "unnamed", inpath, in.n,
	    (double)in.n / in.rate);
	putchar('\n');
	if (cmd_synthesize(&beh, (const char *const[]){ behpath }, 1, &in,
	    inpath, NULL, 1, DEFAULT_SPACING, take_train_flags(), &out) == 0) {
		report(&out);
		take_free(&out);
		rc = 0;
	}
	take_free(&in);
	take_free(&beh);
	return rc;
}

const struct cmd_entry cmd_demo_entry = {
	.name = "demo",
	.run = cmd_demo,
	.usage = "[BEHAVIOR]",
	.summary = "Drive the bundled (or given) behaviour along a bundled "
	    "path, headless,\nand print what the reactor did.",
};
