/* SPDX-License-Identifier: ISC */
/*
 * cmd-synth.c - puppetmaster synth: train on a behaviour, drive the main
 * character along an input path, write the reaction as a take.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "take-train.h"

/* The behaviours of a run and the cast that plays them. */
struct cast {
	size_t n;
	struct pm_behavior *beh[TAKE_EXTRA_MAX + 1];
	struct pm_cast *cast;
};

static void
cast_free(struct cast *c)
{
	pm_cast_free(c->cast);
	for (size_t i = 0; i < c->n; i++)
		pm_behavior_free(c->beh[i]);
}

static int
cast_new(struct cast *c, const struct take *beh, const char *const *path,
    size_t nbeh, const struct take *in, const char *in_path,
    const struct pm_pose *start, unsigned train_flags, double spacing)
{
	enum pm_error e;

	memset(c, 0, sizeof *c);
	if ((e = pm_cast_new(&c->cast, nbeh, in->stage_w, in->stage_h,
	    spacing)) != PM_OK) {
		cmd_error("%s", pm_strerror(e));
		return -1;
	}
	for (size_t i = 0; i < nbeh; i++) {
		if (fabs(beh[i].rate - in->rate) > 1e-9) {
			cmd_error("%s: rate %g Hz differs from the behaviour's "
			    "%g Hz (%s)", in_path, in->rate, beh[i].rate,
			    path[i]);
			cast_free(c);
			return -1;
		}
		c->n = i + 1;
		e = cmd_train(&beh[i], path[i], train_flags, &c->beh[i]);
		if (e == PM_OK)
			e = pm_cast_add(c->cast, c->beh[i],
			    i == 0 ? start : NULL);
		if (e != PM_OK) {
			cmd_error("%s: %s", path[i], pm_strerror(e));
			cast_free(c);
			return -1;
		}
	}
	return 0;
}

int
cmd_synthesize(const struct take *beh, const char *const *beh_path,
    size_t nbeh, const struct take *in, const char *in_path,
    const struct pm_pose *start, int trace, double spacing,
    unsigned train_flags,
    struct take *out)
{
	struct cast c;
	int bad = 0;

	if (nbeh < 1 || nbeh > TAKE_EXTRA_MAX + 1) {
		cmd_error("%zu reactors: between 1 and %d", nbeh,
		    TAKE_EXTRA_MAX + 1);
		return -1;
	}
	if (cast_new(&c, beh, beh_path, nbeh, in, in_path, start,
	    train_flags, spacing) != 0)
		return -1;
	take_init(out);
	out->rate = in->rate;
	out->stage_w = in->stage_w;
	out->stage_h = in->stage_h;
	out->t0 = in->t0;
	memcpy(out->name, beh[0].name, sizeof out->name);
	if (take_alloc(out, in->n, 1) != 0)
		bad = 1;
	for (size_t k = 1; k < nbeh && !bad; k++) {
		if ((out->extra[k - 1] = malloc(in->n * sizeof(struct pm_pose))) ==
		    NULL)
			bad = 1;
		else
			out->nextra = k;
	}
	if (!bad && trace && ((out->source = malloc(in->n *
	    sizeof *out->source)) == NULL || (out->mode = malloc(in->n *
	    sizeof *out->mode)) == NULL))
		bad = 1;
	if (bad) {
		cmd_error("out of memory for %zu rows", in->n);
		take_free(out);
		cast_free(&c);
		return -1;
	}
	for (size_t i = 0; i < in->n; i++) {
		struct pm_pose pose[TAKE_EXTRA_MAX + 1];
		struct pm_step_info info[TAKE_EXTRA_MAX + 1];

		out->main[i] = in->main[i];
		pm_cast_step(c.cast, &in->main[i], pose, info);
		out->reactor[i] = pose[0];
		for (size_t k = 1; k < nbeh; k++)
			out->extra[k - 1][i] = pose[k];
		if (trace) {
			out->source[i] = info[0].source;
			out->mode[i] = info[0].mode;
		}
	}
	cast_free(&c);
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

enum {
	SYNTH_START, SYNTH_TRACE, SYNTH_OUTPUT, SYNTH_REACTOR, SYNTH_PLAIN,
	SYNTH_PAPER, SYNTH_NO_TUNE,
};

static const struct cmd_option synth_options[] = {
	[SYNTH_START] = { "start", 0, "X,Y,DIR",
	    "start the reactor at this pose (units, radians)" },
	[SYNTH_TRACE] = { "trace", 0, NULL,
	    "add the source and mode columns" },
	[SYNTH_OUTPUT] = { "output", 'o', "FILE",
	    "write to FILE, not standard output" },
	[SYNTH_REACTOR] = { "reactor", 0, "BEHAVIOR",
	    "one more reactor (up to 31 more)" },
	[SYNTH_PLAIN] = { "plain-search", 0, NULL,
	    "sum every window afresh, as the paper does" },
	[SYNTH_PAPER] = { "paper", 0, NULL,
	    "train with the paper's own parameters" },
	[SYNTH_NO_TUNE] = { "no-tune", 0, NULL,
	    "train an untuned take on the defaults, untuned" },
	{ NULL, 0, NULL, NULL }
};

static int
cmd_synth(int argc, char **argv)
{
	struct pm_pose start;
	struct take beh[TAKE_EXTRA_MAX + 1], in, out;
	struct safe_output o;
	const char *output = "-", *path[TAKE_EXTRA_MAX + 1];
	int has_start = 0, trace = 0, c, rc = 1, written = 0;
	unsigned flags = take_train_flags();
	size_t nbeh = 1, loaded = 0;
	char err[512];
	struct cmd_args p;

	cmd_args_start(&p, &cmd_synth_entry, argc, argv);
	while ((c = cmd_args_next(&p)) >= 0) {
		switch (c) {
		case SYNTH_START:
			if (parse_pose(p.arg, &start) != 0)
				return cmd_usage_error("synth", "--start wants "
				    "X,Y,DIR (three numbers), not '%s'", p.arg);
			has_start = 1;
			break;
		case SYNTH_TRACE:
			trace = 1;
			break;
		case SYNTH_OUTPUT:
			output = p.arg;
			break;
		case SYNTH_PLAIN:
			flags |= TAKE_TRAIN_PLAIN;
			break;
		case SYNTH_PAPER:
			flags |= TAKE_TRAIN_PAPER;
			break;
		case SYNTH_NO_TUNE:
			flags &= ~(unsigned)TAKE_TRAIN_TUNE;
			break;
		case SYNTH_REACTOR:
			if (nbeh > TAKE_EXTRA_MAX)
				return cmd_usage_error("synth", "at most %d "
				    "reactors", TAKE_EXTRA_MAX + 1);
			path[nbeh++] = p.arg;
			break;
		}
	}
	if (c == CMD_ARGS_EXIT)
		return p.status;
	if (p.nrest != 2)
		return cmd_usage_error("synth", "wants BEHAVIOR and INPUT, "
		    "got %d file argument%s", p.nrest, p.nrest == 1 ? "" : "s");

	/* Before the work, so a path that cannot be written says so now. */
	if (safe_output_open(&o, output, 0, err, sizeof err) != 0) {
		cmd_error("%s", err);
		return 1;
	}
	path[0] = p.rest[0];
	for (; loaded < nbeh; loaded++)
		if (cmd_load_behavior(path[loaded], &beh[loaded]) != 0)
			goto done;
	if (cmd_load_input(p.rest[1], &in) != 0)
		goto done;
	if (cmd_synthesize(beh, path, nbeh, &in, p.rest[1],
	    has_start ? &start : NULL, trace, DEFAULT_SPACING, flags,
	    &out) == 0) {
		written = 1;
		if (take_write_output(&o, &out, err, sizeof err) == 0)
			rc = 0;
		else
			cmd_error("%s", err);
		take_free(&out);
	}
	take_free(&in);
done:
	if (!written)
		safe_output_discard(&o);
	for (size_t i = 0; i < loaded; i++)
		take_free(&beh[i]);
	return rc;
}

const struct cmd_entry cmd_synth_entry = {
	.name = "synth",
	.run = cmd_synth,
	.usage = "BEHAVIOR INPUT",
	.summary = "Train on BEHAVIOR and write the reaction to INPUT's path "
	    "as a take.",
	.options = synth_options,
};
