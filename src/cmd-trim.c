/*
 * cmd-trim.c - puppetmaster trim: take the pauses out of a take.
 */
#include "config.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>

#include "cmd.h"
#include "trim.h"

int
cmd_trim(int argc, char **argv)
{
	static const struct option longopts[] = {
		{ "idle", required_argument, NULL, 'i' },
		{ "keep", required_argument, NULL, 'k' },
		{ "output", required_argument, NULL, 'o' },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 }
	};
	double idle = TRIM_IDLE, keep = TRIM_KEEP, *target;
	const char *output = "-";
	struct trim_result res;
	struct safe_output o;
	struct take t;
	char err[512], *end;
	int c;

	opterr = 0;
	optind = 1;
	while ((c = getopt_long(argc, argv, "+:o:h", longopts, NULL)) != -1) {
		switch (c) {
		case 'i':
		case 'k':
			target = c == 'i' ? &idle : &keep;
			*target = strtod(optarg, &end);
			if (end == optarg || *end != '\0' || !(*target >= 0) ||
			    *target > 3600)
				return cmd_usage_error("trim", "--%s wants "
				    "seconds, not '%s'", c == 'i' ? "idle" :
				    "keep", optarg);
			break;
		case 'o':
			output = optarg;
			break;
		case 'h':
			printf("Usage: puppetmaster trim [--idle SECONDS] "
			    "[--keep SECONDS] [-o FILE] TAKE\n");
			return 0;
		case ':':
			return cmd_usage_error("trim", "option '%s' needs an "
			    "argument", argv[optind - 1]);
		default:
			return cmd_usage_error("trim", "unknown option '%s'",
			    argv[optind - 1]);
		}
	}
	if (argc - optind != 1)
		return cmd_usage_error("trim", "wants one TAKE, got %d",
		    argc - optind);
	if (keep > idle)
		return cmd_usage_error("trim", "--keep (%g s) is longer than "
		    "--idle (%g s)", keep, idle);
	/* Before the work, so a path that cannot be written says so now. */
	if (safe_output_open(&o, output, 0, err, sizeof err) != 0) {
		cmd_error("%s", err);
		return 1;
	}
	if (cmd_load_input(argv[optind], &t) != 0) {
		safe_output_discard(&o);
		return 1;
	}
	take_trim_idle(&t, idle, keep, TRIM_STILL_SPEED, TRIM_STILL_TURN,
	    &res);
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
