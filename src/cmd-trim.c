/* SPDX-License-Identifier: ISC */
/*
 * cmd-trim.c - puppetmaster trim: take the pauses out of a take.
 */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>

#include "cmd.h"
#include "trim.h"

enum { TRIM_OPT_IDLE, TRIM_OPT_KEEP, TRIM_OPT_OUTPUT };

static const struct cmd_option trim_options[] = {
	[TRIM_OPT_IDLE] = { "idle", 0, "SECONDS",
	    "shorten stillness longer than this (1)" },
	[TRIM_OPT_KEEP] = { "keep", 0, "SECONDS",
	    "to this long (0.25)" },
	[TRIM_OPT_OUTPUT] = { "output", 'o', "FILE",
	    "write to FILE (may be TAKE), not standard output" },
	{ NULL, 0, NULL, NULL }
};

static int
cmd_trim(int argc, char **argv)
{
	double idle = TRIM_IDLE, keep = TRIM_KEEP, *target;
	const char *output = "-";
	struct trim_result res;
	struct safe_output o;
	struct cmd_args p;
	struct take t;
	char err[512], *end;
	int c;

	cmd_args_start(&p, &cmd_trim_entry, argc, argv);
	while ((c = cmd_args_next(&p)) >= 0) {
		switch (c) {
		case TRIM_OPT_IDLE:
		case TRIM_OPT_KEEP:
			target = c == TRIM_OPT_IDLE ? &idle : &keep;
			*target = strtod(p.arg, &end);
			if (end == p.arg || *end != '\0' || !(*target >= 0) ||
			    *target > 3600)
				return cmd_usage_error("trim", "--%s wants "
				    "seconds, not '%s'", trim_options[c].name,
				    p.arg);
			break;
		case TRIM_OPT_OUTPUT:
			output = p.arg;
			break;
		}
	}
	if (c == CMD_ARGS_EXIT)
		return p.status;
	if (p.nrest != 1)
		return cmd_usage_error("trim", "wants one TAKE, got %d",
		    p.nrest);
	if (keep > idle)
		return cmd_usage_error("trim", "--keep (%g s) is longer than "
		    "--idle (%g s)", keep, idle);
	/* Before the work, so a path that cannot be written says so now. */
	if (safe_output_open(&o, output, 0, err, sizeof err) != 0) {
		cmd_error("%s", err);
		return 1;
	}
	if (cmd_load_input(p.rest[0], &t) != 0) {
		safe_output_discard(&o);
		return 1;
	}
	take_trim_idle(&t, idle, keep, TRIM_STILL_SPEED, TRIM_STILL_TURN,
	    &res);
	/* A take of no rows does not read back: keep what was there. */
	if (t.n == 0) {
		cmd_error("%s: all %.2f s stand still: trimming leaves no "
		    "rows, nothing written", p.rest[0],
		    (double)res.rows / t.rate);
		safe_output_discard(&o);
		take_free(&t);
		return 1;
	}
	if (take_write_output(&o, &t, err, sizeof err) != 0) {
		cmd_error("%s", err);
		take_free(&t);
		return 1;
	}
	fprintf(stderr, "puppetmaster: %zu idle stretch%s shortened, %.2f s "
	    "taken out, %zu rows left\n", res.stretches,
	    res.stretches == 1 ? "" : "es", (double)res.rows / t.rate, t.n);
	take_free(&t);
	return 0;
}

const struct cmd_entry cmd_trim_entry = {
	.name = "trim",
	.run = cmd_trim,
	.usage = "TAKE",
	.summary = "Shorten the stretches of a take where both characters "
	    "stand still.",
	.options = trim_options,
};
