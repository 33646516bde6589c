/* SPDX-License-Identifier: ISC */
/*
 * params.c - the engine's parameters in one table: for each its name,
 * type, default (tuned with the fidelity benchmark, tests/fidelity.c),
 * the paper's value, its range and one line of documentation.  The
 * defaults, the paper's set, the checks, their messages and the access
 * by name all come from it.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "internal.h"

#define D(field, def, paper, min, max, doc) \
	{ #field, PM_PARAM_DOUBLE, def, paper, min, max, doc, \
	  offsetof(struct pm_params, field), NULL }
/* A double whose range has more to it than min and max (param_valid()). */
#define DX(field, def, paper, min, max, also, doc) \
	{ #field, PM_PARAM_DOUBLE, def, paper, min, max, doc, \
	  offsetof(struct pm_params, field), also }
#define I(field, def, paper, min, max, doc) \
	{ #field, PM_PARAM_INT, def, paper, min, max, doc, \
	  offsetof(struct pm_params, field), NULL }

/* In the order of struct pm_params; new fields go at the end of both. */
static const struct pm_param_info params[] = {
	D(rate, 40, 40, 1, 10000, "samples per second"),
	I(window, 40, 40, 1, 4096,
	    "movement-history neighbourhood n, in samples"),
	D(w_relpos, 1, 1, 0, 1e6, "weight of the relative position"),
	D(w_rellook, 1, 1, 0, 1e6, "weight of the relative look direction"),
	D(w_speed, 1, 1, 0, 1e6, "weight of the speeds"),
	D(near_scale, 8, 0, 0, 1e6,
	    "units: relative offsets d are matched as d * s / (s + d)"),
	D(w_present, 1, 0, 0, 1e6,
	    "extra windows of weight on the newest step of a situation"),
	D(w_normlook, 1, 1, 0, 1e6, "weight of the normalised look"),
	D(w_deltadir, 1, 1, 0, 1e6,
	    "weight of the change of movement direction"),
	D(balance_target, 0.5, 0.5, 0.001, 0.999,
	    "wanted share of steps chosen by situation"),
	DX(balance_k0, 1, 1, 0, 1e9, "at most balance_kmax",
	    "initial balancing weight k, at most balance_kmax"),
	D(balance_step, 0.02, 0.02, 1e-9, 1e9,
	    "step of k per decision"),
	D(balance_kmax, 100, 100, 1e-9, 1e9, "upper clamp of k"),
	D(still_speed, 0.5, 0.5, 0, 1e6,
	    "units/s below which an entity stands still"),
	I(smooth, 1, 3, 1, 64,
	    "moving-average length of the trajectory, samples; 1 is none"),
	D(look_lag, 0.1, 0, 0, 60,
	    "s: time constant of a look on the heading easing to the wanted one"),
	D(turn_rate, 0, 0, 0, 1e6,
	    "radians/s limit on turning the look; 0 learns it"),
	I(look_mode, PM_LOOK_AUTO, PM_LOOK_NORMALISED, 0, 2,
	    "0 normalised (paper), 1 bearing, 2 auto: see enum pm_look"),
	D(look_heading_speed, 5, 5, 1e-6, 1e6,
	    "units/s from which a normalised look follows the heading alone"),
	I(haar_levels, 4, 4, 0, 10,
	    "Haar levels removed from the detail: cut at rate / 2^levels"),
	I(detail_patch, 16, 16, 1, 4096, "samples per detail patch"),
	D(detail_gain, 0.1, 1, 0, 100, "scale of the added detail; 0 is off"),
	I(plain_search, 0, 0, 0, 1,
	    "1 sums every window afresh each step (checks, benchmarks)"),
	D(blend_halflife, 0.1, 0, 0, 60,
	    "s: a jump's offset from the old stretch halves this often"),
	D(min_stretch, 0.2, 0, 0, 60,
	    "s: a stretch of the training plays at least this long"),
	D(near_jump, 1, 0, 0, 3600,
	    "s: a jump to within this much of the stretch's next row is none"),
	D(leave_cost, 0.2, 0, 0, 1,
	    "a stretch is left only for a choice this share better"),
	D(catch_up, 6, 0, 0, 1000,
	    "1/s: extra speed towards a target per unit the reactor is behind"),
	I(look_smooth, 3, 3, 1, 64,
	    "moving-average length of the wanted look, samples"),
	D(body_frame, 0.25, 0, 0, 60,
	    "s: the main's frame is its walk, smoothed this long; 0 is its look"),
	D(side_scale, 5, 0, 0, 1e6,
	    "units: a target d off keeps the side and row's orbit by d / (d + s); 0 is off"),
	D(stand_hold, 3, 0, 0, 1e6,
	    "units/s: hold the last target in stands if the demonstrator was slower; 0 never"),
	D(frame_follow, -1, 1, -1, 1,
	    "share of the main's frame turn a target's bearing follows; -1 learns it"),
	DX(units, -1, 1, -1, 1e9, "-1 or at least 1e-09",
	    "world units per unit of the parameters with units; -1 learns it"),
	DX(reaction, -1, 0, -1, 1, "-1 or from 0 to 1",
	    "s: targets are placed on the main as it was this long ago; -1 learns it"),
	D(drift_share, 0.67, 0, 0, 1,
	    "a coherent stretch yields to a situation match this share as far off; 0 never"),
	D(live_pace, 0, 0, 0, 1e6,
	    "units: a target on the main's frame takes its place's live pace; default 0, off"),
	D(jump_ahead, 0.1, 0, 0, 1,
	    "s: a jump to a near world-kept target enters where it goes on; 0 off"),
	I(policy, 0, 0, 0, 1,
	    "0 matches windows (the paper); 1 plays the learnt policy's nearest state"),
	D(policy_inertia, 0.02, 0, 0, 1,
	    "s: half-life the policy's change of step fades in at a change of source; 0 off"),
	D(policy_keep, 1.2, 1.2, 1, 4,
	    "the policy's source plays on within this times the nearest's distance"),
	D(policy_pull, 4, 4, 0, 100,
	    "1/s: share a second of the gap to its row's distance a policy step closes"),
	D(stage_w, 0, 0, 0, 1e6,
	    "world units: the training's stage width; 0 unknown: the policy sees no walls"),
	D(stage_h, 0, 0, 0, 1e6,
	    "world units: the training's stage height; 0 unknown"),
	D(policy_answer, 0, 0, 0, 1,
	    "share of its demonstrator's answer to the main's velocity a policy step adds"),
};

#undef D
#undef DX
#undef I

#define NPARAMS (sizeof params / sizeof params[0])

/* Does the field fit in a caller's struct of the given size? */
static int
param_fits(const struct pm_param_info *q, size_t size)
{
	size_t width = q->type == PM_PARAM_INT ? sizeof(int) :
	    sizeof(double);

	return q->offset + width <= size;
}

static double
param_read(const struct pm_param_info *q, const struct pm_params *p)
{
	const char *at = (const char *)p + q->offset;
	int i;
	double d;

	if (q->type == PM_PARAM_INT) {
		memcpy(&i, at, sizeof i);
		return i;
	}
	memcpy(&d, at, sizeof d);
	return d;
}

static void
param_write(const struct pm_param_info *q, struct pm_params *p, double v)
{
	char *at = (char *)p + q->offset;
	int i;

	if (q->type == PM_PARAM_INT) {
		i = (int)v;
		memcpy(at, &i, sizeof i);
	} else
		memcpy(at, &v, sizeof v);
}

static int
param_valid(const struct pm_param_info *q, double v)
{
	if (!isfinite(v) || v < q->min || v > q->max)
		return 0;
	/*
	 * The holes in ranges (their also says so): -1 learns, and units
	 * go on from 1e-9, a reaction from 0.
	 */
	if (q->offset == offsetof(struct pm_params, units) && v != -1 &&
	    v < 1e-9)
		return 0;
	if (q->offset == offsetof(struct pm_params, reaction) && v != -1 &&
	    v < 0)
		return 0;
	return q->type != PM_PARAM_INT || v == floor(v);
}

static void
params_fill(struct pm_params *p, size_t size, int paper)
{
	memset(p, 0, size);
	p->size = size;
	for (size_t i = 0; i < NPARAMS; i++)
		if (param_fits(&params[i], size))
			param_write(&params[i], p,
			    paper ? params[i].paper : params[i].def);
}

void
pm_params_init_default(struct pm_params *p, size_t size)
{
	params_fill(p, size, 0);
}

void
pm_params_init_paper(struct pm_params *p, size_t size)
{
	params_fill(p, size, 1);
}

static int
size_valid(const struct pm_params *p)
{
	return p->size >= offsetof(struct pm_params, rate) + sizeof p->rate &&
	    p->size <= sizeof *p;
}

int
pm_params_import(struct pm_params *out, const struct pm_params *p)
{
	if (!size_valid(p))
		return -1;
	pm_params_default(out);
	memcpy((char *)out + sizeof out->size, (const char *)p +
	    sizeof p->size, p->size - sizeof p->size);
	return 0;
}

const struct pm_param_info *
pm_param_find(const char *name)
{
	for (size_t i = 0; i < NPARAMS; i++)
		if (strcmp(params[i].name, name) == 0)
			return &params[i];
	return NULL;
}

/*
 * The first field of p out of range, NPARAMS if p->size is wrong, or -1 if
 * none is; *full is p with defaults beyond its size.
 */
static long
params_first_bad(const struct pm_params *p, struct pm_params *full)
{
	if (pm_params_import(full, p) != 0)
		return NPARAMS;
	for (size_t i = 0; i < NPARAMS; i++)
		if (!param_valid(&params[i], param_read(&params[i], full)))
			return (long)i;
	/* The one range that depends on another field. */
	if (full->balance_k0 > full->balance_kmax)
		return pm_param_find("balance_k0") - params;
	return -1;
}

enum pm_error
pm_params_check(const struct pm_params *p)
{
	struct pm_params full;

	return params_first_bad(p, &full) < 0 ? PM_OK : PM_ERR_PARAM;
}

const char *
pm_params_check_field(const struct pm_params *p)
{
	struct pm_params full;
	long bad = params_first_bad(p, &full);

	if (bad < 0)
		return NULL;
	return bad == (long)NPARAMS ? "size" : params[bad].name;
}

enum pm_error
pm_params_explain(const struct pm_params *p, char *buf, size_t size)
{
	struct pm_params full;
	long bad = params_first_bad(p, &full);
	const struct pm_param_info *q;
	char range[128];

	if (size == 0)
		return bad < 0 ? PM_OK : PM_ERR_PARAM;
	buf[0] = '\0';
	if (bad < 0)
		return PM_OK;
	/* Larger: a caller built against a newer header; smaller: a bad one. */
	if (bad == (long)NPARAMS && p->size > sizeof *p) {
		snprintf(buf, size, "size is %zu: this library (%s) knows %zu "
		    "bytes of struct pm_params; the program was built against "
		    "a newer puppetmaster.h", p->size, PM_VERSION, sizeof *p);
		return PM_ERR_PARAM;
	}
	if (bad == (long)NPARAMS) {
		snprintf(buf, size, "size is %zu: fill the parameters with "
		    "pm_params_default() (at least %zu)", p->size,
		    offsetof(struct pm_params, rate) + sizeof p->rate);
		return PM_ERR_PARAM;
	}
	q = &params[bad];
	pm_param_range(q, range, sizeof range);
	snprintf(buf, size, "%s is %g: %s (%s)", q->name,
	    param_read(q, &full), range, q->doc);
	return PM_ERR_PARAM;
}

int
pm_param_range(const struct pm_param_info *q, char *buf, size_t size)
{
	return snprintf(buf, size, "%s from %g to %g%s%s",
	    q->type == PM_PARAM_INT ? "an integer" : "a number", q->min,
	    q->max, q->also != NULL ? ", " : "",
	    q->also != NULL ? q->also : "");
}

const struct pm_param_info *
pm_param_info(size_t i)
{
	return i < NPARAMS ? &params[i] : NULL;
}

enum pm_error
pm_params_set(struct pm_params *p, const char *name, double value)
{
	const struct pm_param_info *q = pm_param_find(name);

	if (q == NULL || !size_valid(p) || !param_fits(q, p->size) ||
	    !param_valid(q, value))
		return PM_ERR_PARAM;
	param_write(q, p, value);
	return PM_OK;
}

enum pm_error
pm_params_get(const struct pm_params *p, const char *name, double *value)
{
	const struct pm_param_info *q = pm_param_find(name);

	if (q == NULL || !size_valid(p) || !param_fits(q, p->size))
		return PM_ERR_PARAM;
	*value = param_read(q, p);
	return PM_OK;
}

const char *
pm_version(void)
{
	return PM_VERSION;
}

const char *
pm_strerror(enum pm_error e)
{
	switch (e) {
	case PM_OK:
		return "no error";
	case PM_ERR_NOMEM:
		return "out of memory";
	case PM_ERR_PARAM:
		return "engine parameter out of range";
	case PM_ERR_SHORT:
		return "training is shorter than the window";
	case PM_ERR_VALUE:
		return "a pose is not a finite number";
	}
	return "unknown error";
}
