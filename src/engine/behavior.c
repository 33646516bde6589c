/* SPDX-License-Identifier: ISC */
/*
 * behavior.c - training: the demonstration's features, their spreads and
 * the high-frequency detail of the reactor's path.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/*
 * Smallest spread a feature is scaled by.  A feature that hardly varies in
 * training would otherwise get a huge weight and drown the others in
 * rounding; these floors are far below what a demonstration shows.
 */
#define SPREAD_MIN_LENGTH	0.5	/* world units */
#define SPREAD_MIN_SPEED	0.25	/* world units per second */
#define SPREAD_MIN_ANGLE	0.05	/* radians */

/* A learned turn limit is never below this, radians per step. */
#define TURN_MIN_STEP		0.005

static int
pose_finite(const struct pm_pose *p)
{
	return isfinite(p->x) && isfinite(p->y) && isfinite(p->dir);
}

void
pm_behavior_free(struct pm_behavior *b)
{
	if (b == NULL)
		return;
	for (int d = 0; d < PM_DIMS; d++) {
		free(b->sit[d]);
		free(b->coh[d]);
	}
	free(b->detail);
	free(b->bear_look);
	free(b->orbit);
	free(b->turn);
	free(b->skipped);
	free(b->react_fwd);
	free(b->react_left);
	pm_policy_free(&b->pol);
	free(b);
}

size_t
pm_behavior_length(const struct pm_behavior *b)
{
	return b->n;
}

const struct pm_params *
pm_behavior_params(const struct pm_behavior *b)
{
	return &b->p;
}

/* Weights of one feature set: group weight over the squared spread. */
static void
set_weights(float w[PM_DIMS], float *const col[PM_DIMS], size_t n,
    const int angle[PM_DIMS], const double group[PM_DIMS],
    const double floor_[PM_DIMS], double *scratch)
{
	for (int d = 0; d < PM_DIMS; d++) {
		double s;

		for (size_t i = 0; i < n; i++)
			scratch[i] = col[d][i];
		s = pm_spread(scratch, n, angle[d]);
		if (s < floor_[d])
			s = floor_[d];
		w[d] = (float)(group[d] / (s * s));
	}
}

/* The reactor's movement direction, unwrapped, minus its smooth part. */
static int
make_detail(struct pm_behavior *b, const double *mdir)
{
	size_t n = b->n, block = (size_t)1 << b->p.haar_levels;
	size_t padded = (n + block - 1) / block * block;
	double *u = malloc(2 * n * sizeof *u);
	double *tmp = malloc(2 * padded * sizeof *tmp);

	if (u == NULL || tmp == NULL) {
		free(u);
		free(tmp);
		return -1;
	}
	/* Unwrap so a turn through +-pi is not a jump of 2 pi. */
	u[0] = mdir[0];
	for (size_t i = 1; i < n; i++)
		u[i] = u[i - 1] + pm_wrap(mdir[i] - mdir[i - 1]);
	pm_haar_highpass(u, n, b->p.haar_levels, u + n, tmp);
	for (size_t i = 0; i < n; i++)
		b->detail[i] = (float)u[n + i];
	free(u);
	free(tmp);
	return 0;
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

/*
 * How fast the look may turn per step: as set, or as fast as the
 * demonstrator turned it but for the fastest 1% of steps (tracker noise
 * and flicks), so the output turns no more sharply than the training.
 * The fastest 5% held back a look that had to swing round with a main
 * character walking past (0.3.0's four choosing sets 1.380, 1.348 at
 * 1%; see README).
 */
static double
turn_limit(const struct pm_behavior *b, const struct pm_pose *reactor,
    double *scratch)
{
	size_t n = b->n - 1;

	if (b->p.turn_rate > 0)
		return b->p.turn_rate / b->p.rate;
	for (size_t i = 0; i < n; i++)
		scratch[i] = fabs(pm_wrap(reactor[i + 1].dir -
		    reactor[i].dir));
	qsort(scratch, n, sizeof *scratch, cmp_double);
	return fmax(scratch[n * 99 / 100], TURN_MIN_STEP);
}

/*
 * Whether the reactor holds while the main character stands
 * (params.stand_hold): as the demonstrator did, going by its median
 * speed on the rows where the main character had stood for
 * STAND_SETTLE_S (a circler goes on round a standing main character, a
 * follower stands).  A demonstration with hardly such a stand says
 * nothing, and the reactor holds.
 */
#define STAND_SETTLE_S	0.5
#define STAND_MIN_ROWS	20
static int
stand_holds(struct pm_behavior *b, double *scratch)
{
	long settle = lround(STAND_SETTLE_S * b->p.rate), still = 0;
	size_t n = 0;

	b->longest_stand = 0;
	for (size_t i = 0; i < b->n; i++) {
		still = b->sit[PM_SIT_SPEED_M][i] <= b->still_step ?
		    still + 1 : 0;
		if (still > b->longest_stand)
			b->longest_stand = still;
		if (still > settle)
			scratch[n++] = b->sit[PM_SIT_SPEED_R][i];
	}
	if (b->p.stand_hold <= 0)
		return 0;
	if (n < STAND_MIN_ROWS)
		return 1;
	qsort(scratch, n, sizeof *scratch, cmp_double);
	return scratch[n / 2] * b->p.rate < b->p.stand_hold;
}

/*
 * How much the reactor's bearing from the main character turns with the
 * main character's frame (params.frame_follow; -1 learns it): the slope
 * of the one on the other, second by second.  A follower's bearing turns
 * with the frame (1); a circler goes round at its own pace whichever way
 * the main character turns (0).
 */
static double
frame_follow(const struct pm_behavior *b)
{
	long w = lround(b->p.rate);
	double sx = 0, sy = 0, sxx = 0, sxy = 0, cnt = 0, var, beta;

	if (b->p.frame_follow >= 0)
		return b->p.frame_follow;
	if (w < 1)
		w = 1;
	for (size_t i = 0; i + (size_t)w <= b->n; i += (size_t)w) {
		double x = 0, y = 0;

		for (long j = 0; j < w; j++) {
			x += b->turn[i + (size_t)j];
			y += b->orbit[i + (size_t)j];
		}
		sx += x;
		sy += y;
		sxx += x * x;
		sxy += x * y;
		cnt++;
	}
	if (cnt < 2)
		return 1;
	var = sxx / cnt - (sx / cnt) * (sx / cnt);
	if (var < 1e-6)
		return 1;
	beta = (sxy / cnt - (sx / cnt) * (sy / cnt)) / var;
	return beta < 0 ? 0 : beta > 1 ? 1 : beta;
}

/*
 * PM_LOOK_AUTO: the frame the demonstrator's look was steadiest in, the
 * way to the main character or its own heading (rows where it stood
 * still have no heading of their own and are left out of both).
 */
static int
resolve_look(const struct pm_behavior *b, double *scratch)
{
	size_t n = 0;
	double bearing, heading;

	if (b->p.look_mode != PM_LOOK_AUTO)
		return b->p.look_mode;
	for (size_t i = 1; i < b->n; i++)
		if (b->sit[PM_SIT_SPEED_R][i] > b->still_step)
			scratch[n++] = b->bear_look[i];
	if (n < 2)
		return PM_LOOK_BEARING;
	bearing = pm_spread(scratch, n, 1);
	n = 0;
	for (size_t i = 1; i < b->n; i++)
		if (b->sit[PM_SIT_SPEED_R][i] > b->still_step)
			scratch[n++] = b->coh[PM_COH_NLOOK][i];
	heading = pm_spread(scratch, n, 1);
	return heading < bearing ? PM_LOOK_NORMALISED : PM_LOOK_BEARING;
}

int
pm_behavior_look_mode(const struct pm_behavior *b)
{
	return b->look_mode;
}

double
pm_behavior_frame_follow(const struct pm_behavior *b)
{
	return b->frame_follow;
}

double
pm_behavior_units(const struct pm_behavior *b)
{
	return b->units;
}

double
pm_behavior_reaction(const struct pm_behavior *b, double *response_s)
{
	if (response_s != NULL)
		*response_s = b->response;
	return (double)b->react_rows / b->p.rate;
}

int
pm_behavior_stand_hold(const struct pm_behavior *b, double *longest_s)
{
	if (longest_s != NULL)
		*longest_s = (double)b->longest_stand / b->p.rate;
	return b->stand_hold;
}

/*
 * The demonstrator's top step, top change of step between rows and
 * farthest place from the main character: a reactor easing in from a
 * start (pm_synth_new()) goes no faster and speeds up no faster than it
 * ever did while it is farther off than it ever was.
 */
static void
ease_limits(struct pm_behavior *b)
{
	const float *v = b->sit[PM_SIT_SPEED_R];

	b->ease_top = b->ease_acc = b->ease_far = 0;
	for (size_t i = 0; i < b->n; i++) {
		if (v[i] > b->ease_top)
			b->ease_top = v[i];
		if (i > 0 && fabs(v[i] - v[i - 1]) > b->ease_acc)
			b->ease_acc = fabs(v[i] - v[i - 1]);
		b->ease_far = fmax(b->ease_far, hypot(b->react_fwd[i],
		    b->react_left[i]));
	}
}

enum pm_error
pm_behavior_new(struct pm_behavior **out, const struct pm_pose *main,
    const struct pm_pose *reactor, size_t n, const struct pm_params *p)
{
	return pm_behavior_new_masked(out, main, reactor, NULL, n, p);
}

/* The bearing of r from m, in the world. */
static double
bearing(const struct pm_pose *m, const struct pm_pose *r)
{
	return atan2(r->y - m->y, r->x - m->x);
}

/* Prefix counts of skipped rows, or NULL (and 0) if none is skipped. */
static int
count_skipped(struct pm_behavior *b, const unsigned char *skip)
{
	size_t n = b->n, any = 0;

	for (size_t i = 0; skip != NULL && i < n; i++)
		any += skip[i] != 0;
	if (any == 0)
		return 0;
	if ((b->skipped = malloc((n + 1) * sizeof *b->skipped)) == NULL)
		return -1;
	b->skipped[0] = 0;
	for (size_t i = 0; i < n; i++)
		b->skipped[i + 1] = b->skipped[i] + (skip[i] != 0);
	return 0;
}

static int
by_value(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

/*
 * World units per unit of the parameters (params.units, -1): the main
 * character's pace, its 90th-percentile speed, over PM_UNITS_SPEED, and
 * only as far as it lies beyond PM_UNITS_BAND of it.  The pace is the
 * user's, not the behaviour's, so every kind of demonstration in one
 * world reads about the same; the 90th percentile still reads a walk in
 * a demonstration that stands half the time.  Within the band, the
 * user's own pace from take to take (up to 1.4 times apart in the
 * benchmark's demonstrations), the units are as given, so that one
 * world's takes keep one meaning of their parameters; a world in other
 * units (centimetres for metres) is brought to the band's edge.  A main
 * character that never moves leaves the units as given.
 */
double
pm_learn_units(const struct pm_pose *main, const unsigned char *skip,
    size_t n, double rate, double *scratch)
{
	size_t m = 0;
	double v;

	for (size_t i = 1; i < n; i++)
		if (skip == NULL || (!skip[i] && !skip[i - 1]))
			scratch[m++] = rate * hypot(main[i].x - main[i - 1].x,
			    main[i].y - main[i - 1].y);
	if (m == 0)
		return 1;
	qsort(scratch, m, sizeof *scratch, by_value);
	v = scratch[(size_t)(0.9 * (double)(m - 1))] / PM_UNITS_SPEED;
	if (!(v > 1e-9 && v < 1e9))
		return 1;
	return v > PM_UNITS_BAND ? v / PM_UNITS_BAND :
	    v < 1 / PM_UNITS_BAND ? v * PM_UNITS_BAND : 1;
}

/* The n poses of world in the behaviour's units, or NULL. */
static struct pm_pose *
in_units(const struct pm_pose *world, size_t n, double units)
{
	struct pm_pose *q = malloc(n * sizeof *q);

	for (size_t i = 0; q != NULL && i < n; i++)
		q[i] = pm_pose_scaled(&world[i], 1 / units);
	return q;
}

enum pm_error
pm_behavior_new_masked(struct pm_behavior **out, const struct pm_pose *main,
    const struct pm_pose *reactor, const unsigned char *skip, size_t n,
    const struct pm_params *p)
{
	struct pm_behavior *b;
	struct pm_params full;
	struct pm_track tm = { 0 }, tr = { 0 };
	double *mdir = NULL, *scratch = NULL;
	struct pm_pose *um = NULL, *ur = NULL;
	enum pm_error err = PM_ERR_NOMEM;

	*out = NULL;
	/* From here on p is the library's own struct, in full. */
	if (p == NULL)
		pm_params_default(&full);
	else if (pm_params_check(p) != PM_OK ||
	    pm_params_import(&full, p) != 0)
		return PM_ERR_PARAM;
	p = &full;
	if (n < (size_t)p->window + 1)
		return PM_ERR_SHORT;
	for (size_t i = 0; i < n; i++)
		if (!pose_finite(&main[i]) || !pose_finite(&reactor[i]))
			return PM_ERR_VALUE;

	if ((b = calloc(1, sizeof *b)) == NULL)
		return PM_ERR_NOMEM;
	b->p = *p;
	b->n = n;
	b->still_step = p->still_speed / p->rate;
	b->detail = malloc(n * sizeof *b->detail);
	b->bear_look = malloc(n * sizeof *b->bear_look);
	b->orbit = malloc(n * sizeof *b->orbit);
	b->turn = malloc(n * sizeof *b->turn);
	b->react_fwd = malloc(n * sizeof *b->react_fwd);
	b->react_left = malloc(n * sizeof *b->react_left);
	mdir = malloc(n * sizeof *mdir);
	scratch = malloc(n * sizeof *scratch);
	if (b->detail == NULL || b->bear_look == NULL || b->orbit == NULL ||
	    b->turn == NULL || b->react_fwd == NULL || b->react_left == NULL ||
	    mdir == NULL || scratch == NULL)
		goto fail;
	/* From here on the demonstration is in the behaviour's units. */
	b->units = p->units > 0 ? p->units :
	    pm_learn_units(main, skip, n, p->rate, scratch);
	if (b->units != 1) {
		if ((um = in_units(main, n, b->units)) == NULL ||
		    (ur = in_units(reactor, n, b->units)) == NULL)
			goto fail;
		main = um;
		reactor = ur;
	}
	b->main0 = main[0];
	b->reactor0 = reactor[0];
	for (int d = 0; d < PM_DIMS; d++) {
		b->sit[d] = malloc(n * sizeof(float));
		b->coh[d] = malloc(n * sizeof(float));
		if (b->sit[d] == NULL || b->coh[d] == NULL)
			goto fail;
	}

	b->frame_keep = p->body_frame > 0 ?
	    exp(-1 / (p->body_frame * p->rate)) : 0;
	tm.frame_keep = b->frame_keep;
	for (size_t i = 0; i < n; i++) {
		struct pm_frame f;
		double last_frame = i > 0 ? pm_track_frame(&tm, &main[i - 1]) :
		    0;
		float vs[PM_DIMS], vc[PM_DIMS];

		pm_frame_compute(&f, &main[i], &reactor[i], &tm, &tr,
		    b->still_step);
		pm_situation_vector(&f, p->near_scale, vs);
		pm_coherence_vector(&f, vc);
		for (int d = 0; d < PM_DIMS; d++) {
			b->sit[d][i] = vs[d];
			b->coh[d][i] = vc[d];
		}
		mdir[i] = f.mdir_reactor;
		scratch[i] = f.frame_main;	/* for the targets, below */
		b->bear_look[i] = (float)pm_wrap(reactor[i].dir -
		    atan2(main[i].y - reactor[i].y, main[i].x - reactor[i].x));
		/* Across a row skipped (lost) there is no step to take. */
		if (i == 0 || (skip != NULL && (skip[i] || skip[i - 1]))) {
			b->orbit[i] = 0;
			b->turn[i] = 0;
			continue;
		}
		b->orbit[i] = (float)pm_wrap(bearing(&main[i], &reactor[i]) -
		    bearing(&main[i - 1], &reactor[i - 1]));
		b->turn[i] = (float)pm_wrap(f.frame_main - last_frame);
	}

	/* Only learnt if asked for: the tuner's folds are given it. */
	b->response = p->reaction < 0 ?
	    pm_learn_response(main, reactor, skip, n, p->rate) : -1;
	b->react_rows = pm_reaction_rows(p, b->response);
	pm_reaction_offsets(b, main, reactor, skip, scratch);

	{
		double ms = SPREAD_MIN_SPEED / p->rate;
		const double gs[PM_DIMS] = { p->w_relpos, p->w_relpos,
		    p->w_rellook, p->w_speed, p->w_speed };
		const double fs[PM_DIMS] = { SPREAD_MIN_LENGTH,
		    SPREAD_MIN_LENGTH, SPREAD_MIN_ANGLE, ms, ms };
		const double gc[PM_DIMS] = { p->w_normlook, p->w_deltadir,
		    p->w_relpos, p->w_relpos, p->w_speed };
		const double fc[PM_DIMS] = { SPREAD_MIN_ANGLE, SPREAD_MIN_ANGLE,
		    SPREAD_MIN_LENGTH, SPREAD_MIN_LENGTH, ms };

		set_weights(b->w_sit, b->sit, n, pm_situation_angle, gs, fs,
		    scratch);
		set_weights(b->w_coh, b->coh, n, pm_coherence_angle, gc, fc,
		    scratch);
	}
	b->turn_step = turn_limit(b, reactor, scratch);
	ease_limits(b);
	b->look_mode = resolve_look(b, scratch);
	b->stand_hold = stand_holds(b, scratch);
	b->frame_follow = frame_follow(b);
	b->drift_rows = (int)lround(PM_DRIFT_SPAN * p->rate);
	if (b->drift_rows < 1)
		b->drift_rows = 1;
	/*
	 * A look on the reactor's own heading eases as a body turns; the
	 * way to the main character needs no easing, which only made the
	 * reactor look behind a main character walking past.
	 */
	b->look_ease = p->look_lag > 0 && b->look_mode != PM_LOOK_BEARING ?
	    1 - exp(-1 / (p->look_lag * p->rate)) : 1;
	/* Halved every blend_halflife; with none, a jump leaves no offset. */
	b->blend_keep = p->blend_halflife > 0 ?
	    exp(-log(2) / (p->blend_halflife * p->rate)) : 0;
	b->min_rows = lround(p->min_stretch * p->rate);
	b->near_rows = lround(p->near_jump * p->rate);
	b->ahead_rows = lround(p->jump_ahead * p->rate);
	b->catch_step = p->catch_up / p->rate;
	if (count_skipped(b, skip) != 0)
		goto fail;
	if (make_detail(b, mdir) != 0)
		goto fail;
	if (p->policy == 1 && pm_policy_build(b, main, reactor, skip) != 0)
		goto fail;

	free(um);
	free(ur);
	free(mdir);
	free(scratch);
	*out = b;
	return PM_OK;
fail:
	free(um);
	free(ur);
	free(mdir);
	free(scratch);
	pm_behavior_free(b);
	return err;
}
