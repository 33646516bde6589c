/*
 * cmd-info.c - puppetmaster info: a summary of a take file.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cmd.h"

struct speeds {
	double mean, max;	/* world units per second */
};

static struct speeds
path_speeds(const struct pm_pose *p, size_t n, double rate)
{
	struct speeds s = { 0, 0 };

	for (size_t i = 1; i < n; i++) {
		double v = hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y) *
		    rate;

		s.mean += v;
		if (v > s.max)
			s.max = v;
	}
	if (n > 1)
		s.mean /= (double)(n - 1);
	return s;
}

/* How the engine will take the reactor's look, as it decides on training. */
static void
print_look(const struct take *t)
{
	struct pm_behavior *b;

	if (take_train(t, 0, &b) != PM_OK) {
		printf("look:      (too short to train)\n");
		return;
	}
	printf("look:      %s\n", pm_behavior_look_mode(b) == PM_LOOK_BEARING ?
	    "relative to the main character (facing it, or looking away)" :
	    "relative to its own heading (looking where it goes)");
	pm_behavior_free(b);
}

static int
cmd_info(int argc, char **argv)
{
	struct take t;
	struct speeds ms, rs;
	struct cmd_args p;
	const char *path;
	int c;

	cmd_args_start(&p, &cmd_info_entry, argc, argv);
	while ((c = cmd_args_next(&p)) >= 0)
		;
	if (c == CMD_ARGS_EXIT)
		return p.status;
	if (p.nrest != 1)
		return cmd_usage_error("info", "wants one TAKE file, got %d",
		    p.nrest);
	path = p.rest[0];
	if (cmd_load_input(path, &t) != 0)
		return 1;
	ms = path_speeds(t.main, t.n, t.rate);
	printf("file:      %s\n", path);
	printf("name:      %s\n", t.name[0] ? t.name : "(none)");
	printf("rows:      %zu\n", t.n);
	printf("duration:  %.3f s (t %.3f to %.3f)\n", (double)t.n / t.rate,
	    t.t0, t.t0 + (double)(t.n - 1) / t.rate);
	printf("rate:      %g Hz\n", t.rate);
	printf("stage:     %g x %g\n", t.stage_w, t.stage_h);
	printf("kind:      %s\n", t.reactor ? "behaviour (main and reactor)"
	    : "input (main only)");
	printf("main:      speed mean %.2f, max %.2f units/s\n", ms.mean,
	    ms.max);
	if (t.reactor != NULL) {
		double dmean = 0, dmin = INFINITY, dmax = 0;

		rs = path_speeds(t.reactor, t.n, t.rate);
		for (size_t i = 0; i < t.n; i++) {
			double d = hypot(t.reactor[i].x - t.main[i].x,
			    t.reactor[i].y - t.main[i].y);

			dmean += d;
			dmin = d < dmin ? d : dmin;
			dmax = d > dmax ? d : dmax;
		}
		dmean /= (double)t.n;
		printf("reactor:   speed mean %.2f, max %.2f units/s\n",
		    rs.mean, rs.max);
		printf("distance:  mean %.2f, min %.2f, max %.2f units\n",
		    dmean, dmin, dmax);
		print_look(&t);
	}
	take_free(&t);
	return 0;
}

const struct cmd_entry cmd_info_entry = {
	.name = "info",
	.run = cmd_info,
	.usage = "TAKE",
	.summary = "Print a summary of a take file.",
};
