/* SPDX-License-Identifier: ISC */
/*
 * tune.c - choosing a behaviour's parameters by its demonstration: hold
 * out blocks of it, synthesise each block from a behaviour trained on the
 * rest (driven by the block's main path), and keep the parameters whose
 * synthesis comes closest to what the demonstrator really did there.
 *
 * Closeness is what the fidelity benchmark measures, on the held-out
 * rows: the 1-D earth mover's distance between the synthesis' and the
 * demonstrator's distance, bearing, facing, speed and orbit, each over the
 * demonstrator's spread of it, plus how far the path's jerk (second
 * difference of position) and the look's jitter (second difference of
 * the look) are above the demonstrator's, as log ratios.  Without the
 * jerk, held-out distances alone pick settings that track better but
 * shake; without the jitter, a look left uneased (the circler's jittered
 * at 1.33 times its puppeteer's on the benchmark's evaluation paths).  A
 * path or look steadier than the demonstrator's costs nothing, as the
 * distributions already say what smoothing loses.
 *
 * The search walks each parameter's grid (tune_axes[]) from the current
 * value, one neighbour at a time, while that helps; a change must gain
 * TUNE_MARGIN of the score and lower it in TUNE_AGREE of the blocks on
 * their own, so that one block's noise does not wander the parameters
 * off (on the fidelity benchmark's evaluation paths, a gain on the
 * pooled score alone carried over weakly).  Everything is deterministic; the cost is bounded by
 * the number of trials and by TUNE_COST held-out steps times training
 * rows per trial, so a long take holds out sampled blocks, not all of it.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

#define TUNE_FOLDS	4	/* blocks per take, each held out in turn */
#define TUNE_PRIME_S	1.0	/* s of a block played from the truth first */
#define TUNE_MIN_BLOCK_S (PM_TUNE_MIN_S / TUNE_FOLDS) /* s: shortest block */
#define TUNE_COST	1.0e8	/* held-out steps x training rows a trial */
#define TUNE_MARGIN	0.01	/* share of the score a change must gain */
#define TUNE_AGREE	3	/* blocks whose own score it must lower */
#define TUNE_JERK_WEIGHT 0.25	/* weight of each log ratio, if above 0 */
/*
 * The most a change of the policy's parameters may raise the held-out
 * path jerk by, over the current choice's, and still be taken: the log
 * ratio above the demonstrator's is weighed in the score, but a choice
 * that cuts the error and shakes the path a fifth more is no gain to a
 * viewer.  (On the matching it would stop every gain test-tune's
 * follower makes: those all shake the path more.)
 */
#define TUNE_JERK_RISE	1.1

/*
 * What is tuned, in this order, and the values tried: the matching's
 * parameters when params.policy is 0, the policy's when it is 1 (each
 * leaves the other's unused).  A name the engine does not have is
 * passed over, so the table can name parameters that come and go.
 */
#define TUNE_GRID_MAX	6
static const struct tune_axis {
	const char *name;
	int policy;			/* the params.policy it is used with */
	int count;
	double grid[TUNE_GRID_MAX];
} tune_axes[] = {
	{ "smooth", 0, 6, { 1, 2, 3, 4, 5, 8 } },
	{ "blend_halflife", 0, 5, { 0, 0.05, 0.1, 0.2, 0.4 } },
	{ "min_stretch", 0, 5, { 0, 0.1, 0.2, 0.4, 0.8 } },
	{ "leave_cost", 0, 5, { 0, 0.1, 0.2, 0.4, 0.8 } },
	{ "look_lag", 0, 5, { 0, 0.05, 0.1, 0.15, 0.3 } },
	{ "near_scale", 0, 5, { 0, 2.5, 5, 10, 20 } },
	{ "w_present", 0, 4, { 0, 0.5, 1, 2 } },
	{ "detail_gain", 0, 6, { 0, 0.1, 0.2, 0.3, 0.6, 1 } },
	{ "balance_target", 0, 5, { 0.2, 0.35, 0.5, 0.65, 0.8 } },
	{ "window", 0, 4, { 20, 30, 40, 50 } },
	{ "w_relpos", 0, 4, { 0.5, 1, 2, 4 } },
	{ "w_speed", 0, 4, { 0.25, 0.5, 1, 2 } },
	{ "w_rellook", 0, 4, { 0.25, 0.5, 1, 2 } },
	{ "w_normlook", 0, 4, { 0.25, 0.5, 1, 2 } },
	{ "w_deltadir", 0, 4, { 0.25, 0.5, 1, 2 } },
	{ "policy_pull", 1, 5, { 1, 2, 4, 6, 8 } },
	{ "policy_keep", 1, 5, { 1, 1.1, 1.2, 1.3, 1.5 } },
	{ "policy_inertia", 1, 4, { 0, 0.01, 0.02, 0.04 } },
	{ "policy_answer", 1, 3, { 0, 0.5, 1 } },
};
#define TUNE_AXES (sizeof tune_axes / sizeof tune_axes[0])

const char *
pm_tune_param(size_t i)
{
	for (size_t a = 0; a < TUNE_AXES; a++)
		if (pm_param_find(tune_axes[a].name) != NULL && i-- == 0)
			return tune_axes[a].name;
	return NULL;
}

/* The measures compared, per held-out step. */
enum { T_DIST, T_BEARING, T_FACING, T_SPEED, T_ORBIT, T_COUNT };

static int
is_angle(int m)
{
	return m == T_BEARING || m == T_FACING;
}

struct tune_block {
	size_t from, len;
};

struct tuner {
	const struct pm_pose *main, *reactor;
	const unsigned char *skip;
	size_t n;
	double rate;
	struct tune_block block[TUNE_FOLDS];
	size_t prime;			/* rows played from the truth */
	unsigned char *mask;		/* skip, and the held-out block */
	struct pm_pose *out;		/* a block's synthesis */
	size_t count;			/* measured steps, all blocks */
	/*
	 * Per measure, the truth's and a trial's values, angles centred:
	 * count of them, sorted block by block, then count sorted pooled.
	 */
	double *truth[T_COUNT];
	double *synth[T_COUNT];
	double centre[T_COUNT];		/* circular mean of the truth */
	double spread[T_COUNT];		/* the truth's */
	double jerk_truth;		/* mean |d2 position| */
	double jerk_fold[TUNE_FOLDS];	/* the same, block by block */
	double jitter_truth;		/* mean |d2 look| */
	double jitter_fold[TUNE_FOLDS];	/* the same, block by block */
	double best_fold[TUNE_FOLDS];	/* the best trial's, by block */
	double best_jerk;		/* and its mean |d2 position| */
	struct pm_tune_report *rep;
};

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

/*
 * The measures of reactor r against main m (a block of len rows) from
 * row prime on, into v[][at ...]; returns the sum of |d2 position|, and
 * in *jitter that of |d2 look|.
 */
static double
measure(const struct tuner *t, const struct pm_pose *m,
    const struct pm_pose *r, size_t len, double *const v[T_COUNT],
    size_t at, double *jitter)
{
	double jerk = 0;

	*jitter = 0;
	for (size_t i = t->prime; i < len; i++, at++) {
		double dx = r[i].x - m[i].x, dy = r[i].y - m[i].y;
		double px = r[i - 1].x - m[i - 1].x, py = r[i - 1].y -
		    m[i - 1].y;

		v[T_DIST][at] = hypot(dx, dy);
		v[T_BEARING][at] = pm_wrap(atan2(dy, dx) - m[i].dir);
		v[T_FACING][at] = pm_wrap(r[i].dir - atan2(-dy, -dx));
		v[T_SPEED][at] = hypot(r[i].x - r[i - 1].x, r[i].y -
		    r[i - 1].y) * t->rate;
		v[T_ORBIT][at] = pm_wrap(atan2(dy, dx) - atan2(py, px)) *
		    t->rate;
		jerk += hypot(r[i].x - 2 * r[i - 1].x + r[i - 2].x,
		    r[i].y - 2 * r[i - 1].y + r[i - 2].y);
		*jitter += fabs(pm_wrap(pm_wrap(r[i].dir - r[i - 1].dir) -
		    pm_wrap(r[i - 1].dir - r[i - 2].dir)));
	}
	return jerk;
}

/*
 * Centre angles on the truth's mean direction and sort, measure by
 * measure: each block's values in place, and all of them, pooled, after.
 */
static void
settle(const struct tuner *t, double *const v[T_COUNT])
{
	size_t seg = t->count / TUNE_FOLDS;

	for (int k = 0; k < T_COUNT; k++) {
		if (is_angle(k))
			for (size_t i = 0; i < t->count; i++)
				v[k][i] = pm_wrap(v[k][i] - t->centre[k]);
		memcpy(v[k] + t->count, v[k], t->count * sizeof *v[k]);
		qsort(v[k] + t->count, t->count, sizeof *v[k], cmp_double);
		for (int f = 0; f < TUNE_FOLDS; f++)
			qsort(v[k] + (size_t)f * seg, seg, sizeof *v[k],
			    cmp_double);
	}
}

/* How far above the truth's x is, as log ratio; 0 at or below it. */
static double
log_above(double x, double truth)
{
	return fmax(0, log(fmax(x, 1e-12) / fmax(truth, 1e-12)));
}

/*
 * The score of len sorted values from `from` (a block's, or the pool's)
 * with the synthesis' mean jerk: the distances over the spreads, and the
 * jerk above the truth's.
 */
static double
score_of(const struct tuner *t, size_t from, size_t len, double jerk,
    double jerk_truth, double jitter, double jitter_truth)
{
	double score = 0;

	for (int k = 0; k < T_COUNT; k++) {
		double w = 0;

		for (size_t i = from; i < from + len; i++)
			w += fabs(t->synth[k][i] - t->truth[k][i]);
		score += w / (double)len / t->spread[k] / T_COUNT;
	}
	return score + TUNE_JERK_WEIGHT * (log_above(jerk, jerk_truth) +
	    log_above(jitter, jitter_truth));
}

/* The truth's measures, centres and spreads, once. */
static void
truth_measure(struct tuner *t)
{
	size_t at = 0, n = t->count, seg = n / TUNE_FOLDS;
	double jerk = 0, jitter = 0;

	for (int f = 0; f < TUNE_FOLDS; f++) {
		const struct tune_block *bl = &t->block[f];

		t->jerk_fold[f] = measure(t, t->main + bl->from, t->reactor +
		    bl->from, bl->len, t->truth, at, &t->jitter_fold[f]);
		jerk += t->jerk_fold[f];
		jitter += t->jitter_fold[f];
		t->jerk_fold[f] /= (double)seg;
		t->jitter_fold[f] /= (double)seg;
		at += seg;
	}
	t->jerk_truth = jerk / (double)n;
	t->jitter_truth = jitter / (double)n;
	for (int k = 0; k < T_COUNT; k++) {
		double c = 0, s = 0;

		if (is_angle(k)) {
			for (size_t i = 0; i < n; i++) {
				c += cos(t->truth[k][i]);
				s += sin(t->truth[k][i]);
			}
			t->centre[k] = atan2(s, c);
			t->spread[k] = sqrt(-2 * log(fmax(fmin(hypot(c, s) /
			    (double)n, 1), 1e-9)));
		} else {
			double sum = 0, sum2 = 0;

			for (size_t i = 0; i < n; i++) {
				sum += t->truth[k][i];
				sum2 += t->truth[k][i] * t->truth[k][i];
			}
			t->spread[k] = sqrt(fmax(sum2 / (double)n - sum / (double)n *
			    sum / (double)n, 0));
		}
		/* The benchmark's floors: a still demonstrator can't blow up. */
		t->spread[k] = fmax(t->spread[k], is_angle(k) || k == T_ORBIT ?
		    0.1 : 1.0);
	}
	settle(t, t->truth);
}

/*
 * Synthesise held-out block f from behaviour b: the first rows played as
 * the demonstrator did (so the history is the demonstration's), the rest
 * the engine's own; measure into the synthesis' columns from at.
 */
static double
block_synth(struct tuner *t, const struct pm_behavior *b, int f, size_t at,
    double *jitter, enum pm_error *err)
{
	const struct tune_block *bl = &t->block[f];
	const struct pm_pose *m = t->main + bl->from;
	struct pm_synth *s;

	*err = pm_synth_new(&s, b, &t->reactor[bl->from]);
	if (*err != PM_OK)
		return 0;
	for (size_t i = 0; i < bl->len; i++) {
		pm_synth_propose(s, &m[i], &t->out[i], NULL);
		if (i < t->prime)
			t->out[i] = t->reactor[bl->from + i];
		pm_synth_commit(s, &t->out[i]);
	}
	pm_synth_free(s);
	t->rep->steps += (long)bl->len;
	return measure(t, m, t->out, bl->len, t->synth, at, jitter);
}

/*
 * The held-out score of parameters p (lower is closer), and in fold[]
 * each block's own; HUGE_VAL if p cannot be trained on what is left; *err
 * for running out of memory.
 */
static double
trial(struct tuner *t, const struct pm_params *p, double fold[TUNE_FOLDS],
    double *jerk_mean, enum pm_error *err)
{
	size_t at = 0, seg = t->count / TUNE_FOLDS;
	double jerk = 0, jf[TUNE_FOLDS], jitter = 0, lf[TUNE_FOLDS];

	*err = PM_OK;
	t->rep->trials++;
	for (int f = 0; f < TUNE_FOLDS; f++) {
		const struct tune_block *bl = &t->block[f];
		struct pm_behavior *b;
		enum pm_error e;

		for (size_t i = 0; i < t->n; i++)
			t->mask[i] = t->skip != NULL && t->skip[i] != 0;
		memset(t->mask + bl->from, 1, bl->len);
		e = pm_behavior_new_masked(&b, t->main, t->reactor, t->mask,
		    t->n, p);
		if (e == PM_OK) {
			jf[f] = block_synth(t, b, f, at, &lf[f], &e);
			jerk += jf[f];
			jitter += lf[f];
			pm_behavior_free(b);
		}
		if (e == PM_ERR_NOMEM)
			*err = e;
		if (e != PM_OK)
			return HUGE_VAL;
		at += seg;
	}
	settle(t, t->synth);
	*jerk_mean = jerk / (double)t->count;
	for (int f = 0; f < TUNE_FOLDS; f++)
		fold[f] = score_of(t, (size_t)f * seg, seg, jf[f] /
		    (double)seg, t->jerk_fold[f], lf[f] / (double)seg,
		    t->jitter_fold[f]);
	return score_of(t, t->count, t->count, jerk / (double)t->count,
	    t->jerk_truth, jitter / (double)t->count, t->jitter_truth);
}

/*
 * The held-out blocks: TUNE_FOLDS of them, spread evenly.  A short take
 * is cut into them whole; a long one holds out as much as TUNE_COST
 * allows, in blocks centred on its quarters.
 */
static int
place_blocks(struct tuner *t)
{
	size_t quarter = t->n / TUNE_FOLDS, len = quarter;
	size_t most = (size_t)(TUNE_COST / (double)t->n) / TUNE_FOLDS;
	size_t least = (size_t)(TUNE_MIN_BLOCK_S * t->rate);

	if (len > most)
		len = most;
	if (len < least)
		len = least;
	if (len > quarter || len <= t->prime + 2)
		return -1;
	for (int f = 0; f < TUNE_FOLDS; f++) {
		t->block[f].from = (size_t)f * quarter + (quarter - len) / 2;
		t->block[f].len = len;
	}
	t->count = TUNE_FOLDS * (len - t->prime);
	return 0;
}

static void
tuner_free(struct tuner *t)
{
	free(t->mask);
	free(t->out);
	for (int k = 0; k < T_COUNT; k++) {
		free(t->truth[k]);
		free(t->synth[k]);
	}
}

static enum pm_error
tuner_init(struct tuner *t, const struct pm_pose *main,
    const struct pm_pose *reactor, const unsigned char *skip, size_t n,
    double rate, struct pm_tune_report *rep)
{
	memset(t, 0, sizeof *t);
	t->main = main;
	t->reactor = reactor;
	t->skip = skip;
	t->n = n;
	t->rate = rate;
	t->rep = rep;
	t->prime = (size_t)(TUNE_PRIME_S * rate);
	if (t->prime < 2)
		t->prime = 2;
	if (place_blocks(t) != 0)
		return PM_ERR_SHORT;
	t->mask = malloc(n);
	t->out = malloc(t->block[0].len * sizeof *t->out);
	if (t->mask == NULL || t->out == NULL)
		return PM_ERR_NOMEM;
	for (int k = 0; k < T_COUNT; k++) {
		t->truth[k] = malloc(2 * t->count * sizeof *t->truth[k]);
		t->synth[k] = malloc(2 * t->count * sizeof *t->synth[k]);
		if (t->truth[k] == NULL || t->synth[k] == NULL)
			return PM_ERR_NOMEM;
	}
	truth_measure(t);
	return PM_OK;
}

/* The grid index nearest to v. */
static int
nearest(const struct tune_axis *a, double v)
{
	int best = 0;

	for (int i = 1; i < a->count; i++)
		if (fabs(a->grid[i] - v) < fabs(a->grid[best] - v))
			best = i;
	return best;
}

/*
 * Walk axis a from the current value of *cur: each way, one grid step
 * at a time while a step gains.  *best is cur's score.
 */
static enum pm_error
walk_axis(struct tuner *t, const struct tune_axis *a, struct pm_params *cur,
    double *best, int max_trials, int *moved)
{
	double v;
	int at;

	pm_params_get(cur, a->name, &v);
	at = nearest(a, v);
	for (int dir = -1; dir <= 1; dir += 2) {
		int j = a->grid[at] == v ? at + dir : at;
		int went = 0;

		for (; j >= 0 && j < a->count; j += dir) {
			struct pm_params cand = *cur;
			enum pm_error e;
			double s, fold[TUNE_FOLDS], jerk;
			int agree = 0;

			if (t->rep->trials >= max_trials)
				return PM_OK;
			if (pm_params_set(&cand, a->name, a->grid[j]) != PM_OK ||
			    pm_params_check(&cand) != PM_OK)
				break;
			s = trial(t, &cand, fold, &jerk, &e);
			if (e != PM_OK)
				return e;
			for (int f = 0; f < TUNE_FOLDS; f++)
				agree += fold[f] < t->best_fold[f];
			if (!(s < *best * (1 - TUNE_MARGIN) &&
			    agree >= TUNE_AGREE &&
			    (a->policy == 0 ||
			    jerk <= t->best_jerk * TUNE_JERK_RISE)))
				break;
			memcpy(t->best_fold, fold, sizeof fold);
			t->best_jerk = jerk;
			*cur = cand;
			*best = s;
			*moved = went = 1;
		}
		/* Gaining one way, the other way is back where it was. */
		if (went)
			break;
	}
	return PM_OK;
}

enum pm_error
pm_tune(const struct pm_pose *main, const struct pm_pose *reactor,
    const unsigned char *skip, size_t n, struct pm_params *p,
    int max_trials, struct pm_tune_report *rep)
{
	struct pm_params cur;
	struct tuner t;
	enum pm_error e;
	double best;
	int moved = 1;

	memset(rep, 0, sizeof *rep);
	if (max_trials < 1 || pm_params_check(p) != PM_OK ||
	    pm_params_import(&cur, p) != 0)
		return PM_ERR_PARAM;
	for (size_t i = 0; i < n; i++)
		if (!(isfinite(main[i].x) && isfinite(main[i].y) &&
		    isfinite(main[i].dir) && isfinite(reactor[i].x) &&
		    isfinite(reactor[i].y) && isfinite(reactor[i].dir)))
			return PM_ERR_VALUE;
	/*
	 * Units learnt from the whole demonstration, not from each fold's
	 * rows, so that every trial plays the world the behaviour will.
	 */
	if (cur.units == -1) {
		double *scratch = malloc(n * sizeof *scratch);

		if (scratch == NULL)
			return PM_ERR_NOMEM;
		cur.units = pm_learn_units(main, skip, n, cur.rate, scratch);
		free(scratch);
	}
	/* The reaction too: a fold's rows would answer a little otherwise. */
	if (cur.reaction == -1)
		cur.reaction = (double)pm_reaction_rows(&cur,
		    pm_learn_response(main, reactor, skip, n, cur.rate)) /
		    cur.rate;
	e = tuner_init(&t, main, reactor, skip, n, cur.rate, rep);
	if (e == PM_OK) {
		best = trial(&t, &cur, t.best_fold, &t.best_jerk, &e);
		if (e == PM_OK && !isfinite(best))
			e = PM_ERR_SHORT;
	}
	if (e != PM_OK) {
		tuner_free(&t);
		return e;
	}
	rep->base_score = best;
	while (moved && rep->trials < max_trials && e == PM_OK) {
		moved = 0;
		for (size_t i = 0; i < TUNE_AXES && e == PM_OK; i++)
			if (tune_axes[i].policy == cur.policy &&
			    pm_param_find(tune_axes[i].name) != NULL)
				e = walk_axis(&t, &tune_axes[i], &cur, &best,
				    max_trials, &moved);
	}
	tuner_free(&t);
	if (e != PM_OK)
		return e;
	rep->score = best;
	for (size_t i = 0; i < TUNE_AXES; i++) {
		double v;

		if (pm_params_get(&cur, tune_axes[i].name, &v) == PM_OK)
			(void)pm_params_set(p, tune_axes[i].name, v);
	}
	return PM_OK;
}
