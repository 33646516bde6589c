/*
 * cmd-synth.c - puppetmaster synth: train on a behaviour, drive the main
 * character along an input path, write the reaction as a take.
 */
#include "config.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"

int
cmd_load_input(const char *path, struct take *t)
{
	char err[512];

	if (take_read(path, t, err, sizeof err) != 0) {
		cmd_error("%s", err);
		return -1;
	}
	return 0;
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

int
cmd_synthesize(const struct take *beh, const char *beh_path,
    const struct take *in, const char *in_path,
    const struct pm_pose *start, int trace, struct take *out)
{
	struct pm_params p;
	struct pm_behavior *b = NULL;
	struct pm_synth *s = NULL;
	enum pm_error e;

	if (fabs(beh->rate - in->rate) > 1e-9) {
		cmd_error("%s: rate %g Hz differs from the behaviour's %g Hz "
		    "(%s)", in_path, in->rate, beh->rate, beh_path);
		return -1;
	}
	pm_params_default(&p);
	p.rate = beh->rate;
	e = pm_behavior_new(&b, beh->main, beh->reactor, beh->n, &p);
	if (e == PM_OK)
		e = pm_synth_new(&s, b, start);
	if (e != PM_OK) {
		cmd_error("%s: %s", beh_path, pm_strerror(e));
		pm_behavior_free(b);
		return -1;
	}

	take_init(out);
	out->rate = in->rate;
	out->stage_w = in->stage_w;
	out->stage_h = in->stage_h;
	out->t0 = in->t0;
	memcpy(out->name, beh->name, sizeof out->name);
	if (take_alloc(out, in->n, 1) != 0 ||
	    (trace && ((out->source = malloc(in->n * sizeof *out->source)) ==
	    NULL || (out->mode = malloc(in->n * sizeof *out->mode)) == NULL))) {
		cmd_error("out of memory for %zu rows", in->n);
		take_free(out);
		pm_synth_free(s);
		pm_behavior_free(b);
		return -1;
	}
	for (size_t i = 0; i < in->n; i++) {
		struct pm_step_info info;

		out->main[i] = in->main[i];
		pm_synth_step(s, &in->main[i], &out->reactor[i], &info);
		if (trace) {
			out->source[i] = info.source;
			out->mode[i] = info.mode;
		}
	}
	pm_synth_free(s);
	pm_behavior_free(b);
	return 0;
}

/* Parse "X,Y,DIR" into a pose; -1 unless exactly three finite numbers. */
static int
parse_pose(const char *arg, struct pm_pose *p)
{
	double v[3];
	const char *c = arg;
	char *end;

	for (int i = 0; i < 3; i++) {
		v[i] = strtod(c, &end);
		if (end == c || !isfinite(v[i]))
			return -1;
		if (i < 2 && *end != ',')
			return -1;
		c = end + (i < 2);
	}
	if (*end != '\0')
		return -1;
	p->x = v[0];
	p->y = v[1];
	p->dir = v[2];
	return 0;
}

int
cmd_synth(int argc, char **argv)
{
	static const struct option longopts[] = {
		{ "start", required_argument, NULL, 's' },
		{ "trace", no_argument, NULL, 't' },
		{ "output", required_argument, NULL, 'o' },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 }
	};
	struct pm_pose start;
	struct take beh, in, out;
	const char *output = "-";
	int has_start = 0, trace = 0, c, rc = 1;
	char err[512];

	opterr = 0;
	optind = 1;
	while ((c = getopt_long(argc, argv, "+:o:h", longopts, NULL)) != -1) {
		switch (c) {
		case 's':
			if (parse_pose(optarg, &start) != 0)
				return cmd_usage_error("synth", "--start wants "
				    "X,Y,DIR (three numbers), not '%s'", optarg);
			has_start = 1;
			break;
		case 't':
			trace = 1;
			break;
		case 'o':
			output = optarg;
			break;
		case 'h':
			printf("Usage: puppetmaster synth [--start X,Y,DIR] "
			    "[--trace] [-o FILE] BEHAVIOR INPUT\n");
			return 0;
		case ':':
			return cmd_usage_error("synth", "option '%s' needs an "
			    "argument", argv[optind - 1]);
		default:
			return cmd_usage_error("synth", "unknown option '%s'",
			    argv[optind - 1]);
		}
	}
	if (argc - optind != 2)
		return cmd_usage_error("synth", "wants BEHAVIOR and INPUT, "
		    "got %d file argument%s", argc - optind,
		    argc - optind == 1 ? "" : "s");

	if (cmd_load_behavior(argv[optind], &beh) != 0)
		return 1;
	if (cmd_load_input(argv[optind + 1], &in) != 0) {
		take_free(&beh);
		return 1;
	}
	if (cmd_synthesize(&beh, argv[optind], &in, argv[optind + 1],
	    has_start ? &start : NULL, trace, &out) == 0) {
		if (take_write(output, &out, err, sizeof err) == 0)
			rc = 0;
		else
			cmd_error("%s", err);
		take_free(&out);
	}
	take_free(&in);
	take_free(&beh);
	return rc;
}
