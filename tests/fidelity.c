/* SPDX-License-Identifier: ISC */
/*
 * fidelity.c - how much a synthesised reaction feels like the
 * demonstration, measured the same way every time.
 *
 *	tests/fidelity [--quick] [--floor] [--quantiles] [--open] [--style N]
 *	    [--only tuning|selection|evaluation] [--paper] [engine options]
 *
 * For every scripted puppeteer kind: demonstrate on one wandering path
 * (path A, the puppeteer's reaction is the training), drive the engine
 * along other paths (B) on the puppeteers' stage, and compare what it
 * did with what the puppeteer itself does on B (seed C).  Two
 * references on B frame the numbers: the puppeteer again with other
 * noise (seed D, as good as it gets) and a blind replay of the training
 * reaction, row by row, that ignores the main character.  Three sets of
 * paths: the tuning paths the defaults were first chosen on and make
 * check's floors judge (one demonstration,
 * four paths of 45 s); the selection paths they are chosen on since
 * (four demonstrations, two paths of 45 s each); and evaluation paths
 * that nothing was ever chosen on (three demonstrations, each with a new
 * path of 90 s).  Scores are means over a set's demonstrations.
 *
 * Each measure (distance, bearing, facing, speed, and orbit: how fast the
 * reactor goes round the main character) is a distribution (a histogram
 * with fixed bins, pooled over the paths); two reactions are compared by
 * the 1-D earth mover's distance between their histograms (circular for
 * angles), divided by the puppeteer's own spread of that measure, so 1
 * means "off by a typical variation".  Turning (mean change of look and
 * heading per step), jitter (mean change of that change: tremor and
 * twitches, not deliberate turns) and path jerk (second difference of
 * position) are ratios to the puppeteer's own.  Then come the start,
 * coherence loops, the mean stretch played straight on, the lag behind
 * the puppeteer, the orbit rate and standing still (extras_print()), how
 * soon each reaction answers the main character's approach
 * (response_print()), how often it flees an approach, how well it
 * keeps a demonstrated distance, and how its change of distance
 * correlates with its puppeteer's (flight_print()), and a
 * nearest-centroid classifier, built from
 * puppeteer runs only, says which kind each engine reaction looks like,
 * path by path.
 *
 * --quick runs the tuning paths only (for make check); --only runs one
 * set; --quantiles prints where each measure's distribution lies, engine
 * and puppeteer;
 * --evaluation-seed N moves the evaluation paths to other seeds;
 * --train S makes every demonstration S seconds long, to see how much a
 * longer one would help (tests/fidelity-sets.sh);
 * --open drives the synthesiser alone, off any stage, as an embedder
 * without walls would (and as this benchmark did up to 0.2.0);
 * --delay-engine S plays the engine's reaction S seconds late, a delay
 * the lag and the response must see (tests/fidelity.sh);
 * --style N has other hands play every puppeteer (1 slow and wide, 2
 * quick and close: puppeteer_set_style()), puppeteers no default was
 * chosen on; --tremor F their tremor F times (0 none, 2 doubled), so
 * jerk is judged where the demonstrator is smooth; --units F shows the engine the world in units F times
 * smaller, --engine-rate R sampled R times a second
 * (tests/fidelity-units.sh, tests/fidelity-rate.sh);
 * --floor exits 1 if a floor (FLOOR_* below) is not met; --paper runs the
 * engine with the paper's parameters (pm_params_paper()); --look,
 * --detail, --smooth, --look-lag, --present, --near and --target set one
 * parameter each (look_mode, detail_gain, smooth, look_lag, w_present,
 * near_scale, balance_target); --set NAME=VALUE sets any by its name
 * in the engine's table (src/engine/params.c); --tune N tunes each
 * demonstration with pm_tune() (N trials) before training, and prints
 * what it chose.
 * Everything is a pure function of the fixed seeds below: the output is
 * the same on every run.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/puppetmaster.h"
#include "puppeteer.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define RATE		40.0	/* samples per second, the engine's default */
#define WARMUP		2.0	/* s left out of every measurement */
#define MOVING		2.0	/* units/s: slower has no movement direction */

/* Fixed seeds of the classifier (the sets of paths: set_tuning...). */
#define SEED_PATH_CLS	100	/* classifier paths: + run number */
#define SEED_REACT_CLS	5000	/* + 64 * run + kind */

/* Histograms: fixed bins. */
#define DIST_BINS	100	/* 0 .. 100 units, 1 unit wide */
#define DIST_MAX	100.0
#define ANGLE_BINS	36	/* -pi .. pi, 10 degrees wide */
#define SPEED_BINS	80	/* 0 .. 40 units/s, 0.5 wide */
#define SPEED_MAX	40.0
#define ORBIT_BINS	80	/* -4 .. 4 rad/s, 0.1 wide */
#define ORBIT_MAX	4.0
#define MAX_BINS	100

/* Smallest spreads used as normalisers, so a still puppeteer can't blow up. */
#define MIN_SPREAD_LIN	1.0	/* units, units/s */
#define MIN_SPREAD_ANG	0.1	/* rad, rad/s */
#define MIN_JITTER	1e-6	/* rad per step */

/* The four distribution measures. */
enum measure {
	M_DIST,			/* |R - M| */
	M_BEARING,		/* where R is in M's frame, rad, 0 = ahead */
	M_FACING,		/* R's look minus the direction to M, rad */
	M_SPEED,		/* |v_R|, units/s */
	M_ORBIT,		/* R going round M, rad/s, + counter-clockwise */
	M_COUNT
};

static const char *const measure_names[M_COUNT] = {
	[M_DIST] = "distance",
	[M_BEARING] = "bearing",
	[M_FACING] = "facing",
	[M_SPEED] = "speed",
	[M_ORBIT] = "orbit",
};

/* Feature vector of the classifier: means and spreads of the measures. */
enum feature {
	F_DIST_MEAN, F_DIST_SD,
	F_BEAR_COS, F_BEAR_SIN,		/* mean resultant of the bearing */
	F_FACE_COS, F_FACE_SIN,		/* and of the facing */
	F_SPEED_MEAN, F_SPEED_SD,
	F_COUNT
};

/* One reaction against one main path, measured. */
struct profile {
	double hist[M_COUNT][MAX_BINS];	/* normalised to sum 1 */
	double spread[M_COUNT];		/* sd, or circular sd for angles */
	double look_turn;		/* mean |d look| per step, rad */
	double path_turn;		/* mean |d heading| per step, rad */
	double look_jitter;		/* mean |d2 look| per step, rad */
	double path_jitter;		/* mean |d2 heading| per step, rad */
	double path_jerk;		/* mean |d2 position| per step, units */
	double orbit_rate;		/* mean of the orbit measure, rad/s */
	double feat[F_COUNT];
};

/*
 * The classifier's runs.  --quick keeps the tuning paths (the floors
 * judge the same numbers the full table shows) and the classifier, and
 * leaves out the other sets.  A quick classifier (4 runs of 30 s) took
 * the engine's avoider for the afraid where the full one did not, and
 * saved nothing: the engine's runs are what costs.
 */
struct config {
	int cls_runs;		/* classifier runs per kind */
	double cls_s;		/* length of each, s */
};

static const struct config config_full = { 16, 45 };

/*
 * The floors, set from what the engine measured when they were written
 * (tests/fidelity --quick, 4 paths of 45 s), with room for a change of
 * compiler but not of behaviour:
 *
 * - Distributions: the engine's overall score over the blind replay's,
 *   per kind below FLOOR_KIND_RATIO (measured: 0.07-0.65; the avoider
 *   and the afraid keep far off, where a blind replay is a strong
 *   baseline) and in the median below FLOOR_MEDIAN_RATIO (measured
 *   0.13).  The paper's settings (--paper) score 0.10-1.28, median 0.19.
 * - The start, the first WARMUP seconds before the window has filled:
 *   engine over blind below FLOOR_START_RATIO per kind (measured
 *   0.09-0.57).
 * - Jitter (second differences of look and heading) at most
 *   FLOOR_JITTER times the puppeteer's own (measured 0.03-0.95; the
 *   paper's settings up to 3.6).
 * - Standing still: the engine's speed during a stand at most
 *   FLOOR_STAND_TIMES the puppeteer's or FLOOR_STAND_PLUS above it,
 *   whichever is more (measured: the follower 0.80 against 0.33 units/s;
 *   the paper's settings 4.4), and at least 1 / FLOOR_STAND_TIMES of it
 *   less FLOOR_STAND_PLUS: a circler that froze when the user stood
 *   (1.5 against 12 units/s, with near_jump 1 s before stand_hold) is as
 *   wrong as a follower that walks on.
 * - Going round: a reactor whose puppeteer goes round the main character
 *   at FLOOR_ORBIT_FROM rad/s or more (the circler) goes round at
 *   FLOOR_ORBIT of its rate or more, the same way (measured 0.94 since
 *   frame_follow; 0.71 before it, 0.74 with frame_follow 1, 0.30 with
 *   the paper's settings).
 * - Recognition: all but FLOOR_UNRECOGNISED kinds, and at most one fewer
 *   than the classifier recognises from the puppeteer's own reactions
 *   (measured 6, the puppeteer's own 7: the engine's avoider is taken
 *   for the afraid on 2 of its 4 paths; both keep far off).
 */
#define FLOOR_KIND_RATIO	0.8	/* engine / blind, any kind */
#define FLOOR_MEDIAN_RATIO	0.2	/* engine / blind, median over kinds */
#define FLOOR_START_RATIO	0.8	/* engine / blind in the first seconds */
#define FLOOR_JITTER		1.25	/* engine / puppeteer, look and path */
#define FLOOR_STAND_TIMES	2.0	/* engine / puppeteer standing, or */
#define FLOOR_STAND_PLUS	2.0	/* ... engine - puppeteer, units/s */
#define FLOOR_UNRECOGNISED	1	/* kinds the classifier may miss */
#define FLOOR_ORBIT		0.8	/* engine / puppeteer orbit rate, for */
#define FLOOR_ORBIT_FROM	0.5	/* ... a puppeteer going round this fast,
					   rad/s */

static int
measure_bins(enum measure m)
{
	switch (m) {
	case M_DIST:
		return DIST_BINS;
	case M_SPEED:
		return SPEED_BINS;
	case M_ORBIT:
		return ORBIT_BINS;
	default:
		return ANGLE_BINS;
	}
}

static int
measure_is_angle(enum measure m)
{
	return m == M_BEARING || m == M_FACING;
}

/* Bin width of measure m. */
static double
measure_width(enum measure m)
{
	switch (m) {
	case M_DIST:
		return DIST_MAX / DIST_BINS;
	case M_SPEED:
		return SPEED_MAX / SPEED_BINS;
	case M_ORBIT:
		return 2 * ORBIT_MAX / ORBIT_BINS;
	default:
		return 2 * M_PI / ANGLE_BINS;
	}
}

/* The bin of value v; out-of-range linear values go to the end bins. */
static int
measure_bin(enum measure m, double v)
{
	int nb = measure_bins(m), b;

	if (measure_is_angle(m))
		v = pm_wrap(v) + M_PI;
	else if (m == M_ORBIT)
		v += ORBIT_MAX;
	b = (int)floor(v / measure_width(m));
	return b < 0 ? 0 : b >= nb ? nb - 1 : b;
}

/* Sums of the measures over one or more runs, before profile_finish(). */
struct accum {
	double hist[M_COUNT][MAX_BINS];
	double sum[M_COUNT], sum2[M_COUNT], c[M_COUNT], s[M_COUNT];
	double look, path, look2, path2, jerk;
	size_t count, nlook, npath, npath2;
};

/*
 * Add reactor r against main m, rows from .. to-1 (at least 3), to a.
 * Velocities are backward differences.
 */
static void
accum_add(struct accum *a, const struct pm_pose *m, const struct pm_pose *r,
    size_t from, size_t to)
{
	double v[M_COUNT], dx, dy, vx, vy, pvx, pvy, ppvx, ppvy, sp, psp;
	double dl, dh;
	int k;

	for (size_t i = from < 3 ? 3 : from; i < to; i++) {
		dx = r[i].x - m[i].x;
		dy = r[i].y - m[i].y;
		vx = (r[i].x - r[i - 1].x) * RATE;
		vy = (r[i].y - r[i - 1].y) * RATE;
		pvx = (r[i - 1].x - r[i - 2].x) * RATE;
		pvy = (r[i - 1].y - r[i - 2].y) * RATE;
		sp = hypot(vx, vy);
		psp = hypot(pvx, pvy);

		v[M_DIST] = hypot(dx, dy);
		v[M_BEARING] = atan2(dy, dx) - m[i].dir;
		v[M_FACING] = r[i].dir - atan2(-dy, -dx);
		v[M_SPEED] = sp;
		v[M_ORBIT] = pm_wrap(atan2(dy, dx) - atan2(r[i - 1].y -
		    m[i - 1].y, r[i - 1].x - m[i - 1].x)) * RATE;
		for (k = 0; k < M_COUNT; k++) {
			a->hist[k][measure_bin(k, v[k])] += 1;
			a->sum[k] += v[k];
			a->sum2[k] += v[k] * v[k];
			a->c[k] += cos(v[k]);
			a->s[k] += sin(v[k]);
		}
		a->count++;
		a->jerk += hypot(r[i].x - 2 * r[i - 1].x + r[i - 2].x,
		    r[i].y - 2 * r[i - 1].y + r[i - 2].y);

		/* Turning is the first difference; jitter the second. */
		dl = pm_wrap(r[i].dir - r[i - 1].dir);
		a->look += fabs(dl);
		a->look2 += fabs(dl - pm_wrap(r[i - 1].dir - r[i - 2].dir));
		a->nlook++;
		if (sp > MOVING && psp > MOVING) {
			dh = pm_wrap(atan2(vy, vx) - atan2(pvy, pvx));
			a->path += fabs(dh);
			a->npath++;
			ppvx = r[i - 2].x - r[i - 3].x;
			ppvy = r[i - 2].y - r[i - 3].y;
			if (hypot(ppvx, ppvy) * RATE > MOVING) {
				a->path2 += fabs(dh - pm_wrap(atan2(pvy, pvx) -
				    atan2(ppvy, ppvx)));
				a->npath2++;
			}
		}
	}
}

/* The profile of what a holds. */
static void
profile_finish(const struct accum *a, struct profile *p)
{
	double mean[M_COUNT], R;
	size_t n = a->count;
	int k;

	memset(p, 0, sizeof *p);
	if (n == 0)
		return;
	for (k = 0; k < M_COUNT; k++) {
		for (int i = 0; i < measure_bins(k); i++)
			p->hist[k][i] = a->hist[k][i] / (double)n;
		mean[k] = a->sum[k] / (double)n;
		if (measure_is_angle(k)) {
			R = hypot(a->c[k], a->s[k]) / (double)n;
			p->spread[k] = R > 0 ? sqrt(-2 * log(fmin(R, 1))) :
			    M_PI;
		} else {
			p->spread[k] = sqrt(fmax(0, a->sum2[k] / (double)n -
			    mean[k] * mean[k]));
		}
	}
	p->look_turn = a->nlook > 0 ? a->look / (double)a->nlook : 0;
	p->path_turn = a->npath > 0 ? a->path / (double)a->npath : 0;
	p->look_jitter = a->nlook > 0 ? a->look2 / (double)a->nlook : 0;
	p->path_jitter = a->npath2 > 0 ? a->path2 / (double)a->npath2 : 0;
	p->path_jerk = a->jerk / (double)n;
	p->orbit_rate = mean[M_ORBIT];

	p->feat[F_DIST_MEAN] = mean[M_DIST];
	p->feat[F_DIST_SD] = p->spread[M_DIST];
	p->feat[F_BEAR_COS] = a->c[M_BEARING] / (double)n;
	p->feat[F_BEAR_SIN] = a->s[M_BEARING] / (double)n;
	p->feat[F_FACE_COS] = a->c[M_FACING] / (double)n;
	p->feat[F_FACE_SIN] = a->s[M_FACING] / (double)n;
	p->feat[F_SPEED_MEAN] = mean[M_SPEED];
	p->feat[F_SPEED_SD] = p->spread[M_SPEED];
}

/* Measure one run, leaving out the warm-up. */
static void
profile_measure(const struct pm_pose *m, const struct pm_pose *r, size_t n,
    struct profile *p)
{
	struct accum a;

	memset(&a, 0, sizeof a);
	accum_add(&a, m, r, (size_t)(WARMUP * RATE), n);
	profile_finish(&a, p);
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

/*
 * Earth mover's distance between the histograms of measure m, in the
 * measure's units.  On a line it is the area between the two cumulative
 * distributions; on a circle the cumulative difference may be shifted by
 * any constant, and the best shift is its median.
 */
static double
emd(enum measure m, const double *a, const double *b)
{
	double diff[MAX_BINS], sorted[MAX_BINS], cum = 0, shift = 0, sum = 0;
	int i, nb = measure_bins(m);

	for (i = 0; i < nb; i++) {
		cum += a[i] - b[i];
		diff[i] = cum;
	}
	if (measure_is_angle(m)) {
		memcpy(sorted, diff, (size_t)nb * sizeof *diff);
		qsort(sorted, (size_t)nb, sizeof *sorted, cmp_double);
		shift = sorted[nb / 2];
	}
	for (i = 0; i < nb; i++)
		sum += fabs(diff[i] - shift);
	return sum * measure_width(m);
}

/* Distance of measure m between reaction x and the puppeteer's ref. */
static double
normalised_distance(enum measure m, const struct profile *x,
    const struct profile *ref)
{
	double spread = ref->spread[m];
	double floor_ = measure_is_angle(m) || m == M_ORBIT ? MIN_SPREAD_ANG :
	    MIN_SPREAD_LIN;

	return emd(m, x->hist[m], ref->hist[m]) / fmax(spread, floor_);
}

/* The overall score: mean of the normalised distances. */
static double
overall(const struct profile *x, const struct profile *ref)
{
	double sum = 0;
	int k;

	for (k = 0; k < M_COUNT; k++)
		sum += normalised_distance(k, x, ref);
	return sum / M_COUNT;
}

static double
ratio(double a, double b)
{
	return a / fmax(b, MIN_JITTER);
}

/*
 * The classifier: per kind the centroid of the puppeteer runs' features,
 * each feature scaled by its pooled sd within a kind.
 */
#define CLS_MIN_SCALE	0.05	/* smallest scale of a feature */
struct classifier {
	double centroid[PUP_KIND_COUNT][F_COUNT];
	double scale[F_COUNT];
};

static void *
xcalloc(size_t n, size_t size)
{
	void *p = calloc(n, size);

	if (p == NULL) {
		fprintf(stderr, "fidelity: out of memory\n");
		exit(2);
	}
	return p;
}

static void
classifier_train(struct classifier *cl, const struct config *cf)
{
	size_t n = (size_t)(cf->cls_s * RATE);
	struct pm_pose *m = xcalloc(n, sizeof *m);
	struct pm_pose *r = xcalloc(n, sizeof *r);
	struct profile *p = xcalloc(1, sizeof *p);
	double sum2[PUP_KIND_COUNT][F_COUNT], var;
	int k, j, f;

	memset(cl, 0, sizeof *cl);
	memset(sum2, 0, sizeof sum2);
	for (j = 0; j < cf->cls_runs; j++) {
		path_wander(m, n, RATE, PUP_STAGE_W, PUP_STAGE_H,
		    SEED_PATH_CLS + (uint64_t)j);
		for (k = 0; k < PUP_KIND_COUNT; k++) {
			puppeteer_react(k, m, n, RATE, NULL,
			    SEED_REACT_CLS + 64 * (uint64_t)j + (uint64_t)k, r);
			profile_measure(m, r, n, p);
			for (f = 0; f < F_COUNT; f++) {
				cl->centroid[k][f] += p->feat[f] / cf->cls_runs;
				sum2[k][f] += p->feat[f] * p->feat[f] /
				    cf->cls_runs;
			}
		}
	}
	/* Pooled within-kind variance: how much a feature varies by chance. */
	for (f = 0; f < F_COUNT; f++) {
		var = 0;
		for (k = 0; k < PUP_KIND_COUNT; k++)
			var += fmax(0, sum2[k][f] - cl->centroid[k][f] *
			    cl->centroid[k][f]) / PUP_KIND_COUNT;
		cl->scale[f] = fmax(sqrt(var), CLS_MIN_SCALE);
	}
	free(p);
	free(r);
	free(m);
}

/* The kind whose centroid is nearest to p's features. */
static int
classifier_classify(const struct classifier *cl, const struct profile *p)
{
	double best = HUGE_VAL, d, e;
	int k, f, arg = 0;

	for (k = 0; k < PUP_KIND_COUNT; k++) {
		d = 0;
		for (f = 0; f < F_COUNT; f++) {
			e = (p->feat[f] - cl->centroid[k][f]) / cl->scale[f];
			d += e * e;
		}
		if (d < best) {
			best = d;
			arg = k;
		}
	}
	return arg;
}

/*
 * --units F: the engine sees the world in units F times smaller (every
 * position it is given, the stage too, times F; what it answers divided
 * by F before it is measured), as an embedder counting in centimetres
 * or metres would show it the same puppeteers.  The puppeteers and the
 * measures are as before, so an engine that does not depend on its
 * units scores the same.
 */
static double engine_units = 1;

/* A copy of n poses with positions times f. */
static struct pm_pose *
scaled_copy(const struct pm_pose *p, size_t n, double f)
{
	struct pm_pose *q = xcalloc(n, sizeof *q);

	for (size_t i = 0; i < n; i++)
		q[i] = (struct pm_pose){ f * p[i].x, f * p[i].y, p[i].dir };
	return q;
}

/*
 * --engine-rate R: the engine sees the world sampled R times a second
 * (params.rate R; the puppeteers' 40 Hz poses interpolated, its answer
 * interpolated back to 40 Hz before it is measured), as an embedder
 * whose loop runs at another rate would show it the same puppeteers.
 */
static double engine_rate = RATE;

/* n poses sampled at from Hz, at to Hz instead (*nout of them). */
static struct pm_pose *
resampled(const struct pm_pose *p, size_t n, double from, double to,
    size_t *nout)
{
	size_t m = (size_t)floor((double)(n - 1) * to / from) + 1;
	struct pm_pose *q = xcalloc(m, sizeof *q);

	for (size_t j = 0; j < m; j++) {
		double t = (double)j * from / to;
		size_t i = (size_t)t;
		double a = t - (double)i;

		if (i + 1 >= n) {
			q[j] = p[n - 1];
			continue;
		}
		q[j].x = p[i].x + a * (p[i + 1].x - p[i].x);
		q[j].y = p[i].y + a * (p[i + 1].y - p[i].y);
		q[j].dir = pm_wrap(p[i].dir + a * pm_wrap(p[i + 1].dir -
		    p[i].dir));
	}
	*nout = m;
	return q;
}

/*
 * The engine's target rows su (nu steps at engine_rate) as n steps at
 * RATE for the stretch measure: a row after the last step's where no
 * jump came between the two steps' times, another row where one did, so
 * that stretches keep their length in time.
 */
static void
stretches_back(const long *su, size_t nu, long *src, size_t n)
{
	size_t k = 0;

	for (size_t i = 0; i < n; i++) {
		size_t to = (size_t)((double)i * engine_rate / RATE);
		int jump = i == 0;

		for (to = to < nu ? to : nu - 1; k < to; k++)
			jump |= su[k + 1] < 0 || su[k + 1] != su[k] + 1;
		src[i] = su[to] < 0 ? -1 : i == 0 || src[i - 1] < 0 ? 0 :
		    src[i - 1] + (jump ? 2 : 1);
	}
}

/* The engine's parameters for the run (--paper, --look, --detail...). */
static struct pm_params engine_params;

/* --tune N: pm_tune() each demonstration with N trials first (0: not). */
static int tune_trials;

/* What pm_tune() chose, a line: the parameters it changed, the scores. */
static void
tuned_print(enum puppeteer_kind k, const struct pm_params *p,
    const struct pm_tune_report *rep)
{
	const char *name;

	printf("tuned %-9s held-out %.3f -> %.3f (%d trials):", puppeteer_name(k),
	    rep->base_score, rep->score, rep->trials);
	for (size_t i = 0; (name = pm_tune_param(i)) != NULL; i++) {
		double v, was;

		if (pm_params_get(p, name, &v) == PM_OK &&
		    pm_params_get(&engine_params, name, &was) == PM_OK &&
		    v != was)
			printf(" %s %g", name, v);
	}
	printf("\n");
}

/* A behaviour trained on one demonstration, or exit with a message. */
static struct pm_behavior *
train(enum puppeteer_kind k, const struct pm_pose *ma,
    const struct pm_pose *ra, size_t na)
{
	struct pm_behavior *b;
	struct pm_params p = engine_params;
	enum pm_error e = PM_OK;
	struct pm_pose *ms = scaled_copy(ma, na, engine_units);
	struct pm_pose *rs = scaled_copy(ra, na, engine_units);
	size_t nu;
	struct pm_pose *mu = resampled(ms, na, RATE, engine_rate, &nu);
	struct pm_pose *ru = resampled(rs, na, RATE, engine_rate, &nu);

	free(rs);
	free(ms);
	p.rate = engine_rate;
	/* The puppeteers' stage, as a take's # stage: line gives it. */
	p.stage_w = engine_units * PUP_STAGE_W;
	p.stage_h = engine_units * PUP_STAGE_H;

	if (tune_trials > 0) {
		struct pm_tune_report rep;

		e = pm_tune(mu, ru, NULL, nu, &p, tune_trials, &rep);
		if (e == PM_OK)
			tuned_print(k, &p, &rep);
	}
	if (e == PM_OK)
		e = pm_behavior_new(&b, mu, ru, nu, &p);
	free(ru);
	free(mu);

	if (e != PM_OK) {
		fprintf(stderr, "fidelity: %s: %s\n", puppeteer_name(k),
		    pm_strerror(e));
		exit(1);
	}
	return b;
}

/*
 * --style N: every puppeteer (demonstrations, truth, again, classifier)
 * played by another hand (puppeteer_set_style()): puppeteers no default
 * or tuning step was chosen on.
 */
static int hand_style;

/*
 * --tremor F: every puppeteer's tremor F times its hand's (0: none),
 * so that jerk and jitter are judged against a smooth demonstrator too
 * (puppeteer_set_tremor()).
 */
static double hand_tremor = 1;

/*
 * --delay-engine S: the engine's reaction played S seconds late (its
 * first pose held meanwhile), to check that the lag and the response
 * measure a delay that is there.
 */
static size_t engine_delay;

static void
delay_poses(struct pm_pose *r, size_t n, size_t d)
{
	if (d == 0 || n == 0)
		return;
	for (size_t i = n; i-- > 0;)
		r[i] = r[i >= d ? i - d : 0];
}

/* --open: drive pm_synth alone, with no stage (as this did up to 0.2.0). */
static int open_stage;

/*
 * Drive behaviour b along m (n rows) into r; src gets the target rows.
 * It plays as the program plays it (puppetmaster synth, the live
 * session): a cast of one on the puppeteers' stage, kept on the stage as
 * their walls keep them.  Without it an avoider or an afraid spent half
 * its time off the stage, where no puppeteer can follow.
 */
static void
drive(const struct pm_behavior *b, const struct pm_pose *m, size_t n,
    struct pm_pose *r, long *src)
{
	struct pm_cast *c = NULL;
	struct pm_synth *s = NULL;
	struct pm_step_info info;
	struct pm_pose *ms = scaled_copy(m, n, engine_units);
	size_t nu;
	struct pm_pose *mu = resampled(ms, n, RATE, engine_rate, &nu);
	struct pm_pose *ru = xcalloc(nu, sizeof *ru);
	long *su = xcalloc(nu, sizeof *su);

	free(ms);
	if (open_stage ? pm_synth_new(&s, b, NULL) != PM_OK :
	    pm_cast_new(&c, 1, engine_units * PUP_STAGE_W,
	    engine_units * PUP_STAGE_H, 0) != PM_OK ||
	    pm_cast_add(c, b, NULL) != PM_OK) {
		fprintf(stderr, "fidelity: out of memory\n");
		exit(2);
	}
	for (size_t i = 0; i < nu; i++) {
		if (open_stage)
			pm_synth_step(s, &mu[i], &ru[i], &info);
		else
			pm_cast_step(c, &mu[i], &ru[i], &info);
		ru[i].x /= engine_units;
		ru[i].y /= engine_units;
		su[i] = info.source;
	}
	if (engine_rate == RATE) {
		memcpy(r, ru, n * sizeof *r);
		if (src != NULL)
			memcpy(src, su, n * sizeof *src);
	} else {
		size_t nb;
		struct pm_pose *back = resampled(ru, nu, engine_rate, RATE,
		    &nb);

		for (size_t i = 0; i < n; i++)
			r[i] = back[i < nb ? i : nb - 1];
		free(back);
		if (src != NULL)
			stretches_back(su, nu, src, n);
	}
	free(su);
	free(ru);
	free(mu);
	pm_synth_free(s);
	pm_cast_free(c);
}

/*
 * Lag: how far one reaction trails another on the same main path.  The
 * two distance-to-main series are standardised and their correlation is
 * summed, path by path, for every shift of up to LAG_MAX_STEPS; the best
 * shift (refined between steps by a parabola through its neighbours) is
 * the lag, positive when x follows what ref did that much later.  The
 * series are the change of distance over LAG_SPAN steps, so that a
 * slow drift of distance does not pull the best shift to an end.  Two
 * reactions that hardly move alike (a weak peak correlation, printed
 * beside the lag) have a lag that means little.
 */
#define LAG_MAX_STEPS	40	/* 1 s */
#define LAG_SHIFTS	(2 * LAG_MAX_STEPS + 1)
#define LAG_SPAN	10	/* steps the change of distance is taken over */
struct lag {
	double corr[LAG_SHIFTS];
};

/* The standardised distance of r to m over rows from .. n-1 into d. */
static void
distance_series(const struct pm_pose *m, const struct pm_pose *r,
    size_t from, size_t n, double *d)
{
	double sum = 0, sum2 = 0, mean, sd;

	for (size_t i = from; i < n; i++) {
		d[i] = hypot(r[i].x - m[i].x, r[i].y - m[i].y) -
		    hypot(r[i - LAG_SPAN].x - m[i - LAG_SPAN].x,
		    r[i - LAG_SPAN].y - m[i - LAG_SPAN].y);
		sum += d[i];
		sum2 += d[i] * d[i];
	}
	mean = sum / (double)(n - from);
	sd = sqrt(fmax(sum2 / (double)(n - from) - mean * mean, 1e-12));
	for (size_t i = from; i < n; i++)
		d[i] = (d[i] - mean) / sd;
}

/*
 * Add to l the correlation of series x, at every row from .. n-1, with
 * ref that many shifts before (both of unit mean square): a peak at a
 * positive shift is x following ref.
 */
static void
correlation_add(struct lag *l, const double *x, const double *ref,
    size_t from, size_t n)
{
	int half = LAG_SHIFTS / 2;

	for (int s = -half; s <= half; s++) {
		double sum = 0;
		size_t count = 0;

		for (size_t i = from + (size_t)half; i + (size_t)half < n;
		    i++) {
			sum += x[i] * ref[(size_t)((long)i - s)];
			count++;
		}
		l->corr[s + half] += count > 0 ? sum / (double)count : 0;
	}
}

static void
lag_add(struct lag *l, const struct pm_pose *m, const struct pm_pose *x,
    const struct pm_pose *ref, size_t from, size_t n)
{
	double *dx = xcalloc(n, sizeof *dx), *dr = xcalloc(n, sizeof *dr);

	distance_series(m, x, from, n, dx);
	distance_series(m, ref, from, n, dr);
	correlation_add(l, dx, dr, from, n);
	free(dr);
	free(dx);
}

/*
 * Response: how long after the main character comes on (or draws off)
 * a reaction answers, whoever it is.  The main character's step towards
 * the reactor, over LAG_SPAN steps along the way from it to the reactor
 * at the span's start, is correlated with the reactor's own step along
 * that way (each scaled to unit mean square, not centred: standing
 * still is no step either way), for every shift of up to LAG_MAX_STEPS;
 * the best shift is the response time.  The lag above compares two
 * reactions with each other and means little where they do not move
 * alike; this compares each with what made it react, so the engine's
 * and the puppeteer's can be set side by side for any kind that answers
 * approaches at all (a strong correlation).  A reaction that answers
 * sooner than its puppeteer has a shorter response: it leads, it does
 * not trail.
 */
static void
approach_series(const struct pm_pose *m, const struct pm_pose *x,
    size_t from, size_t n, double *a, double *b)
{
	double sa = 0, sb = 0;

	for (size_t i = from; i < n; i++) {
		size_t k = i - LAG_SPAN;
		double ux = x[k].x - m[k].x, uy = x[k].y - m[k].y;
		double d = hypot(ux, uy);

		a[i] = b[i] = 0;
		if (d > 1e-6) {
			a[i] = ((m[i].x - m[k].x) * ux +
			    (m[i].y - m[k].y) * uy) / d;
			b[i] = ((x[i].x - x[k].x) * ux +
			    (x[i].y - x[k].y) * uy) / d;
		}
		sa += a[i] * a[i];
		sb += b[i] * b[i];
	}
	sa = sqrt(fmax(sa / (double)(n - from), 1e-12));
	sb = sqrt(fmax(sb / (double)(n - from), 1e-12));
	for (size_t i = from; i < n; i++) {
		a[i] /= sa;
		b[i] /= sb;
	}
}

static void
response_add(struct lag *l, const struct pm_pose *m, const struct pm_pose *x,
    size_t from, size_t n)
{
	double *a = xcalloc(n, sizeof *a), *b = xcalloc(n, sizeof *b);

	approach_series(m, x, from, n, a, b);
	correlation_add(l, b, a, from, n);
	free(b);
	free(a);
}

/* The lag in milliseconds; *peak gets the correlation there. */
static double
lag_ms(const struct lag *l, int paths, double *peak)
{
	int best = 0, half = LAG_SHIFTS / 2;
	double shift;

	for (int s = 1; s < LAG_SHIFTS; s++)
		if (l->corr[s] > l->corr[best])
			best = s;
	shift = best - half;
	if (best > 0 && best < LAG_SHIFTS - 1) {
		double a = l->corr[best - 1], b = l->corr[best];
		double c = l->corr[best + 1], den = a - 2 * b + c;

		if (den < 0)
			shift += 0.5 * (a - c) / den;
	}
	*peak = l->corr[best] / paths;
	return 1000 * shift / RATE;
}

/*
 * Stretches: runs of steps whose target row is the one after the last
 * step's, a stretch of the demonstration played straight on.  Counts the
 * steps from .. n-1 with a target, and the stretches they fall in.
 */
static void
stretch_add(const long *src, size_t from, size_t n, size_t *steps,
    size_t *stretches)
{
	for (size_t i = from; i < n; i++) {
		if (src[i] < 0)
			continue;
		(*steps)++;
		if (i == from || src[i] != src[i - 1] + 1)
			(*stretches)++;
	}
}

/* Mean speed (units/s) of poses r over rows from .. n-1. */
static double
mean_speed(const struct pm_pose *r, size_t from, size_t n)
{
	double sum = 0;

	for (size_t i = from + 1; i < n; i++)
		sum += hypot(r[i].x - r[i - 1].x, r[i].y - r[i - 1].y) * RATE;
	return n > from + 1 ? sum / (double)(n - from - 1) : 0;
}

/*
 * Coherence loops, from the training rows a run used as targets (src, n
 * steps, training of na rows): the longest stretch played straight on
 * (consecutive rows), in seconds, and the share of steps whose target is
 * within LOOP_NEAR rows of one used LOOP_MIN_S .. LOOP_MAX_S before: the
 * engine cycling back through a stretch it has just played.
 */
#define LOOP_NEAR	4
#define LOOP_MIN_S	1.0
#define LOOP_MAX_S	10.0
static void
loops_measure(const long *src, size_t n, size_t na, double *longest_s,
    double *reuse)
{
	long *last = xcalloc(na, sizeof *last);
	long run = 0, longest = 0, lo = (long)(LOOP_MIN_S * RATE);
	long hi = (long)(LOOP_MAX_S * RATE);
	size_t reused = 0, counted = 0;

	for (size_t g = 0; g < na; g++)
		last[g] = -hi - 1;
	for (size_t i = 1; i < n; i++) {
		long g = src[i], t = (long)i;
		int hit = 0;

		run = g == src[i - 1] + 1 ? run + 1 : 0;
		if (run > longest)
			longest = run;
		if (g < 0 || g >= (long)na)
			continue;
		for (long d = -LOOP_NEAR; d <= LOOP_NEAR; d++)
			if (g + d >= 0 && g + d < (long)na &&
			    t - last[g + d] >= lo && t - last[g + d] <= hi)
				hit = 1;
		reused += hit;
		counted++;
		last[g] = t;
	}
	*longest_s = (double)longest / RATE;
	*reuse = counted > 0 ? (double)reused / (double)counted : 0;
	free(last);
}

/*
 * Standing still: the main character walks path m for STAND_WALK_S, then
 * stands for STAND_S; the reactor's mean speed over the last
 * STAND_MEASURE_S, for the engine and for the puppeteer (seed C).
 */
#define STAND_WALK_S	20.0
#define STAND_S		10.0
#define STAND_MEASURE_S	8.0
static void
stand_measure(enum puppeteer_kind k, const struct pm_behavior *b,
    const struct pm_pose *m, size_t nm, uint64_t seed, double *engine,
    double *truth)
{
	size_t walk = (size_t)(STAND_WALK_S * RATE);
	size_t n = walk + (size_t)(STAND_S * RATE);
	size_t from = n - (size_t)(STAND_MEASURE_S * RATE);
	struct pm_pose *mc = xcalloc(n, sizeof *mc);
	struct pm_pose *rc = xcalloc(n, sizeof *rc);

	for (size_t i = 0; i < n; i++)
		mc[i] = m[(i < walk ? i : walk - 1) % nm];
	drive(b, mc, n, rc, NULL);
	*engine = mean_speed(rc, from, n);
	puppeteer_react(k, mc, n, RATE, NULL, seed, rc);
	*truth = mean_speed(rc, from, n);
	free(mc);
	free(rc);
}

/*
 * Against the walls: the share of rows from .. n-1 within WALL_NEAR of
 * the stage's edge or beyond it (*wall), and beyond it (*off).  The
 * puppeteers keep room; a reactor driven into a wall by targets behind
 * it stands there.
 */
#define WALL_NEAR	1.5	/* units */
static void
wall_measure(const struct pm_pose *r, size_t from, size_t n, double *wall,
    double *off)
{
	size_t near = 0, out = 0;

	for (size_t i = from; i < n; i++) {
		double room = fmin(fmin(r[i].x, PUP_STAGE_W - r[i].x),
		    fmin(r[i].y, PUP_STAGE_H - r[i].y));

		near += room < WALL_NEAR;
		out += room < 0;
	}
	*wall = n > from ? (double)near / (double)(n - from) : 0;
	*off = n > from ? (double)out / (double)(n - from) : 0;
}

/*
 * Flight: of the steps on which the main character, within FLIGHT_NEAR
 * of the reactor, comes at it faster than FLIGHT_COME (along the way
 * between them, over FLIGHT_SPAN steps), the share on which the reactor
 * steps away along that way faster than FLIGHT_RUN.  An avoider's
 * puppeteer flees on most; a reactor that matched its own past waited
 * to be caught.  Counts are added to *approach and *fled.
 */
#define FLIGHT_NEAR	32.0	/* units */
#define FLIGHT_COME	6.0	/* units/s */
#define FLIGHT_RUN	10.0	/* units/s */
#define FLIGHT_SPAN	4	/* steps, 0.1 s */
static void
flight_add(const struct pm_pose *m, const struct pm_pose *r, size_t from,
    size_t n, double *approach, double *fled)
{
	double per_s = RATE / FLIGHT_SPAN;

	for (size_t i = from < FLIGHT_SPAN ? FLIGHT_SPAN : from; i < n;
	    i++) {
		size_t k = i - FLIGHT_SPAN;
		double ux = r[k].x - m[k].x, uy = r[k].y - m[k].y;
		double d = hypot(ux, uy), come, away;

		if (!(d > 1e-6 && d < FLIGHT_NEAR))
			continue;
		come = per_s * ((m[i].x - m[k].x) * ux +
		    (m[i].y - m[k].y) * uy) / d;
		away = per_s * ((r[i].x - r[k].x) * ux +
		    (r[i].y - r[k].y) * uy) / d;
		if (come > FLIGHT_COME) {
			*approach += 1;
			*fled += away > FLIGHT_RUN;
		}
	}
}

/*
 * Keep-away: a demonstration whose reactor never came closer than D to
 * the main character after the first WARMUP seconds (D at least
 * KEEP_FROM: a reactor that keeps away at all) is played for KEEP_S
 * against a main character standing at the stage's centre and against
 * one that walks at the reactor at KEEP_WALK from there (where it was
 * KEEP_SEE steps before); the share of
 * steps after WARMUP closer than D.  The puppeteer plays the same main
 * characters: the approaching one sees where its reactor is, so it is
 * made KEEP_SEE steps at a time, the puppeteer played again on the
 * path so far (it is causal: step i sees the main character up to i
 * less its reaction time).
 */
#define KEEP_FROM	10.0	/* units */
#define KEEP_S		20.0
#define KEEP_WALK	8.0	/* units/s */
#define KEEP_SEE	4	/* steps: it walks at where the reactor was
				   this long ago, 0.1 s */

/* The main character's pose at step i: standing, or walking at r. */
static struct pm_pose
keep_main(int walk, const struct pm_pose *prev, const struct pm_pose *r)
{
	struct pm_pose m = *prev;
	double dx = r->x - m.x, dy = r->y - m.y, d = hypot(dx, dy);

	if (walk && d > 1) {
		m.x += KEEP_WALK / RATE * dx / d;
		m.y += KEEP_WALK / RATE * dy / d;
		m.dir = atan2(dy, dx);
	}
	return m;
}

static double
keep_share(const struct pm_pose *m, const struct pm_pose *r, size_t n,
    double d)
{
	size_t near = 0, from = (size_t)(WARMUP * RATE);

	for (size_t i = from; i < n; i++)
		near += hypot(r[i].x - m[i].x, r[i].y - m[i].y) < d;
	return n > from ? (double)near / (double)(n - from) : 0;
}

/*
 * Both checks for behaviour b and puppeteer k, walk 0 standing, 1
 * approaching: the engine's share into *engine, the puppeteer's into
 * *truth.  The engine plays as drive() plays it, a cast of one on the
 * stage (at the benchmark's rate and units only).
 */
static void
keep_measure(enum puppeteer_kind k, const struct pm_behavior *b, int walk,
    double d, uint64_t seed, double *engine, double *truth)
{
	size_t n = (size_t)(KEEP_S * RATE);
	struct pm_pose *m = xcalloc(n, sizeof *m), *r = xcalloc(n, sizeof *r);
	struct pm_pose *rp = xcalloc(n, sizeof *rp);
	struct pm_cast *c = NULL;
	struct pm_step_info info;

	if (pm_cast_new(&c, 1, engine_units * PUP_STAGE_W,
	    engine_units * PUP_STAGE_H, 0) != PM_OK ||
	    pm_cast_add(c, b, NULL) != PM_OK) {
		fprintf(stderr, "fidelity: out of memory\n");
		exit(2);
	}
	m[0] = (struct pm_pose){ PUP_STAGE_W / 2, PUP_STAGE_H / 2, 0 };
	for (size_t i = 0; i < n; i++) {
		struct pm_pose mu;

		if (i > 0)
			m[i] = keep_main(walk, &m[i - 1],
			    &r[i > KEEP_SEE ? i - KEEP_SEE : 0]);
		mu = (struct pm_pose){ engine_units * m[i].x,
		    engine_units * m[i].y, m[i].dir };
		pm_cast_step(c, &mu, &r[i], &info);
		r[i].x /= engine_units;
		r[i].y /= engine_units;
	}
	*engine = keep_share(m, r, n, d);
	pm_cast_free(c);

	/* KEEP_SEE steps at a time: none of them sees its own reactor. */
	m[0] = (struct pm_pose){ PUP_STAGE_W / 2, PUP_STAGE_H / 2, 0 };
	for (size_t i = 0; i < n; i += KEEP_SEE) {
		size_t end = i + KEEP_SEE < n ? i + KEEP_SEE : n;

		for (size_t j = i > 0 ? i : 1; j < end; j++)
			m[j] = keep_main(walk, &m[j - 1],
			    &rp[j > KEEP_SEE ? j - KEEP_SEE : 0]);
		puppeteer_react(k, m, end, RATE, NULL, seed, r);
		memcpy(rp + i, r + i, (end - i) * sizeof *rp);
	}
	*truth = keep_share(m, rp, n, d);
	free(rp);
	free(r);
	free(m);
}

/* The nearest the reactor came to the main character after WARMUP. */
static double
nearest_after_warmup(const struct pm_pose *m, const struct pm_pose *r,
    size_t n)
{
	double d = INFINITY;

	for (size_t i = (size_t)(WARMUP * RATE); i < n; i++)
		d = fmin(d, hypot(r[i].x - m[i].x, r[i].y - m[i].y));
	return d;
}

/*
 * One run of a kind: a demonstration on path_a, and the new paths the
 * engine is driven on and the puppeteer plays again (seeds + kind + 64 *
 * path).
 */
#define MAX_PATHS	4
struct run_spec {
	uint64_t path_a;	/* demonstration path */
	uint64_t path_b;	/* + j: the new paths */
	int paths;		/* how many, at most MAX_PATHS */
	double train_s, test_s;	/* their lengths */
	uint64_t react_a;	/* the demonstration's reactor */
	uint64_t react_c;	/* the puppeteer on the new paths */
	uint64_t react_d;	/* the puppeteer again, other noise */
};

/*
 * The tuning paths are the ones the defaults were chosen on; the
 * evaluation paths, three demonstrations with a long new path each,
 * were never looked at while choosing anything, so they say how the
 * engine does on what it has not seen.
 */
#define MAX_RUNS	4
struct set_spec {
	const char *name;
	int runs;
	struct run_spec run[MAX_RUNS];
};

static const struct set_spec set_tuning = { "tuning", 1, {
	{ 11, 12, 4, 60, 45, 1000, 3000, 4000 },
} };
/*
 * More demonstrations to choose on: one demonstration is too few (a
 * change of still_speed by 0.05 moved the tuning sum by 0.1), and the
 * evaluation paths must stay unseen.
 */
static const struct set_spec set_selection = { "selection", 4, {
	{ 400, 401, 2, 60, 45, 20000, 20300, 20600 },
	{ 410, 411, 2, 60, 45, 21000, 21300, 21600 },
	{ 420, 421, 2, 60, 45, 22000, 22300, 22600 },
	{ 430, 431, 2, 60, 45, 23000, 23300, 23600 },
} };
static struct set_spec set_evaluation = { "evaluation", 3, {
	{ 300, 301, 1, 60, 90, 10000, 10300, 10600 },
	{ 310, 311, 1, 60, 90, 11000, 11300, 11600 },
	{ 320, 321, 1, 60, 90, 12000, 12300, 12600 },
} };

/*
 * --train S: every set's demonstrations S seconds long instead of their
 * own length (0: their own).
 */
static double train_seconds;

static double
train_s_of(const struct run_spec *r)
{
	return train_seconds > 0 ? train_seconds : r->train_s;
}

/*
 * --evaluation-seed N: the evaluation paths on other seeds (paths N,
 * N + 10, N + 20; puppeteers 60 N + 1000 i ...), a set nobody has seen,
 * to check that a gain on the evaluation paths is not theirs alone.
 */
static void
evaluation_reseed(unsigned long n)
{
	for (int i = 0; i < set_evaluation.runs; i++) {
		struct run_spec *r = &set_evaluation.run[i];

		r->path_a = n + 10 * (uint64_t)i;
		r->path_b = r->path_a + 1;
		r->react_a = 60 * (uint64_t)n + 1000 * (uint64_t)i;
		r->react_c = r->react_a + 300;
		r->react_d = r->react_a + 600;
	}
}

/* Who reacted on the new paths, beside the puppeteer itself. */
enum who { W_ENGINE, W_AGAIN, W_BLIND, W_COUNT };

/* The ratios to the puppeteer's own, and where they are in a profile. */
enum { R_LOOK_TURN, R_PATH_TURN, R_LOOK_JITTER, R_PATH_JITTER, R_PATH_JERK,
	R_COUNT };
static const struct {
	const char *name;
	size_t off;
} ratio_fields[R_COUNT] = {
	{ "look turning ratio", offsetof(struct profile, look_turn) },
	{ "path turning ratio", offsetof(struct profile, path_turn) },
	{ "look jitter ratio", offsetof(struct profile, look_jitter) },
	{ "path jitter ratio", offsetof(struct profile, path_jitter) },
	{ "path jerk ratio", offsetof(struct profile, path_jerk) },
};

static double
profile_field(const struct profile *p, size_t off)
{
	double v;

	memcpy(&v, (const char *)p + off, sizeof v);
	return v;
}

/* A kind on a set of paths: means over the set's runs. */
struct kind_result {
	double dist[W_COUNT][M_COUNT];	/* normalised distances */
	double score[W_COUNT];		/* their mean */
	double ratio[W_COUNT][R_COUNT];	/* to the puppeteer's own */
	double lag[2];			/* ms, the engine's and the again */
	double lag_r[2];		/* the correlation at that shift */
	double response[3];		/* ms: the engine's, the puppeteer's
					   and the again's response */
	double response_r[3];		/* the correlation there */
	double stretch;			/* mean stretch, steps */
	double orbit_rate[2];		/* rad/s, the engine's, puppeteer's */
	double start[2];		/* the first WARMUP s: engine, blind */
	double longest_s, reuse;	/* see loops_measure(); longest: max */
	double stand[2];		/* see stand_measure(): engine, truth */
	double wall[2];			/* see wall_measure(): engine, truth */
	double off;			/* share of the engine's steps off stage */
	double approach[3], fled[3];	/* see flight_add(): the engine's,
					   the puppeteer's, the again's */
	double keep_d;			/* see keep_measure(): D, the least
					   over the runs; 0 if not checked */
	double keep[2][2];		/* [standing, approaching][engine,
					   puppeteer] shares closer than D */
	int keep_runs;			/* runs checked */
	int paths;			/* paths driven */
	int named, named_again;		/* paths the classifier named right */
	int confusion[PUP_KIND_COUNT];	/* what it named the engine's */
};

/* What kind_run() sums: the whole paths, and their first seconds. */
enum {
	A_ENGINE, A_AGAIN, A_BLIND, A_TRUTH,
	A_START_TRUTH, A_START_ENGINE, A_START_BLIND,
	A_COUNT
};

/* The training reaction replayed row by row, looped to n rows. */
static void
blind_replay(const struct pm_pose *ra, size_t na, struct pm_pose *out,
    size_t n)
{
	for (size_t i = 0; i < n; i++)
		out[i] = ra[i % na];
}

/*
 * --quantiles: the 10th, 25th, 50th, 75th and 90th percentiles of every
 * measure, the engine's and then the puppeteer's, for one path set of a
 * kind: where a score comes from (trailing, a wrong way round...).
 */
static int print_quantiles;

static void
quantiles_print(enum puppeteer_kind k, const struct profile *engine,
    const struct profile *truth)
{
	static const double qs[] = { 0.1, 0.25, 0.5, 0.75, 0.9 };
	const struct profile *who[2] = { engine, truth };

	for (int q = 0; q < M_COUNT; q++) {
		double lo = measure_is_angle(q) ? -M_PI :
		    q == M_ORBIT ? -ORBIT_MAX : 0;

		printf("quantiles %-8s %-8s", puppeteer_name(k),
		    measure_names[q]);
		for (int w = 0; w < 2; w++) {
			double c = 0;
			int bin = 0, nbins = measure_bins(q);

			printf(" |");
			for (int i = 0; i < 5; i++) {
				while (bin < nbins - 1 &&
				    c + who[w]->hist[q][bin] < qs[i])
					c += who[w]->hist[q][bin++];
				printf(" %6.2f", lo + (bin + 0.5) *
				    measure_width(q));
			}
		}
		printf("\n");
	}
}

/*
 * The keep-away check of one run, if its demonstration kept away (and
 * the engine runs at the benchmark's rate): res gets the shares summed
 * over the runs checked, and D the least of their distances.
 */
static void
keep_run(enum puppeteer_kind k, const struct pm_behavior *b,
    const struct pm_pose *ma, const struct pm_pose *ra, size_t na,
    uint64_t seed, struct kind_result *res)
{
	double d = nearest_after_warmup(ma, ra, na);

	if (!(d >= KEEP_FROM) || engine_rate != RATE)
		return;
	for (int walk = 0; walk < 2; walk++) {
		double e, t;

		keep_measure(k, b, walk, d, seed, &e, &t);
		res->keep[walk][0] += e;
		res->keep[walk][1] += t;
	}
	res->keep_d = res->keep_runs == 0 ? d : fmin(res->keep_d, d);
	res->keep_runs++;
}

/* Run kind k on one run of paths; add its results, weighted w, to res. */
static void
kind_run(enum puppeteer_kind k, const struct run_spec *sp,
    const struct classifier *cl, double w, struct kind_result *res)
{
	size_t na = (size_t)(train_s_of(sp) * RATE), nb = (size_t)(sp->test_s *
	    RATE), warm = (size_t)(WARMUP * RATE), steps = 0, stretches = 0;
	struct pm_pose *ma = xcalloc(na, sizeof *ma);
	struct pm_pose *ra = xcalloc(na, sizeof *ra);
	struct pm_pose *m = xcalloc(nb, sizeof *m);
	/* The engine's, the again's, the blind's and the puppeteer's. */
	struct pm_pose *r[A_TRUTH + 1];
	struct accum *acc = xcalloc(A_COUNT, sizeof *acc);
	struct profile *pr = xcalloc(A_COUNT, sizeof *pr), path;
	struct lag lag[2], response[3];
	long *src = xcalloc(nb, sizeof *src);
	struct pm_behavior *b;

	memset(lag, 0, sizeof lag);
	memset(response, 0, sizeof response);
	for (int i = 0; i <= A_TRUTH; i++)
		r[i] = xcalloc(nb, sizeof *r[i]);
	path_wander(ma, na, RATE, PUP_STAGE_W, PUP_STAGE_H, sp->path_a);
	puppeteer_react(k, ma, na, RATE, NULL, sp->react_a + (uint64_t)k, ra);
	blind_replay(ra, na, r[A_BLIND], nb);
	b = train(k, ma, ra, na);
	keep_run(k, b, ma, ra, na, sp->react_c + (uint64_t)k, res);
	for (int j = 0; j < sp->paths; j++) {
		uint64_t seed = (uint64_t)k + 64 * (uint64_t)j;
		double longest, reuse, se, st, wall, off;
		int c;

		path_wander(m, nb, RATE, PUP_STAGE_W, PUP_STAGE_H,
		    sp->path_b + (uint64_t)j);
		drive(b, m, nb, r[A_ENGINE], src);
		delay_poses(r[A_ENGINE], nb, engine_delay);
		puppeteer_react(k, m, nb, RATE, NULL, sp->react_c + seed,
		    r[A_TRUTH]);
		puppeteer_react(k, m, nb, RATE, NULL, sp->react_d + seed,
		    r[A_AGAIN]);
		for (int i = 0; i <= A_TRUTH; i++)
			accum_add(&acc[i], m, r[i], warm, nb);
		accum_add(&acc[A_START_ENGINE], m, r[A_ENGINE], 0, warm);
		accum_add(&acc[A_START_BLIND], m, r[A_BLIND], 0, warm);
		accum_add(&acc[A_START_TRUTH], m, r[A_TRUTH], 0, warm);
		lag_add(&lag[0], m, r[A_ENGINE], r[A_TRUTH], warm, nb);
		lag_add(&lag[1], m, r[A_AGAIN], r[A_TRUTH], warm, nb);
		response_add(&response[0], m, r[A_ENGINE], warm, nb);
		response_add(&response[1], m, r[A_TRUTH], warm, nb);
		response_add(&response[2], m, r[A_AGAIN], warm, nb);
		flight_add(m, r[A_ENGINE], warm, nb, &res->approach[0],
		    &res->fled[0]);
		flight_add(m, r[A_TRUTH], warm, nb, &res->approach[1],
		    &res->fled[1]);
		flight_add(m, r[A_AGAIN], warm, nb, &res->approach[2],
		    &res->fled[2]);

		loops_measure(src, nb, na, &longest, &reuse);
		res->longest_s = fmax(res->longest_s, longest);
		res->reuse += w * reuse / sp->paths;
		stretch_add(src, warm, nb, &steps, &stretches);
		wall_measure(r[A_ENGINE], warm, nb, &wall, &off);
		res->wall[0] += w * wall / sp->paths;
		res->off += w * off / sp->paths;
		wall_measure(r[A_TRUTH], warm, nb, &wall, &off);
		res->wall[1] += w * wall / sp->paths;
		stand_measure(k, b, m, nb, sp->react_c + seed, &se, &st);
		res->stand[0] += w * se / sp->paths;
		res->stand[1] += w * st / sp->paths;

		profile_measure(m, r[A_ENGINE], nb, &path);
		c = classifier_classify(cl, &path);
		res->confusion[c]++;
		res->named += c == (int)k;
		profile_measure(m, r[A_AGAIN], nb, &path);
		res->named_again += classifier_classify(cl, &path) == (int)k;
		res->paths++;
	}
	for (int i = 0; i < A_COUNT; i++)
		profile_finish(&acc[i], &pr[i]);
	for (int i = 0; i < W_COUNT; i++) {
		const struct profile *x = &pr[i], *t = &pr[A_TRUTH];

		for (int q = 0; q < M_COUNT; q++)
			res->dist[i][q] += w * normalised_distance(q, x, t);
		res->score[i] += w * overall(x, t);
		for (int q = 0; q < R_COUNT; q++)
			res->ratio[i][q] += w * ratio(profile_field(x,
			    ratio_fields[q].off), profile_field(t,
			    ratio_fields[q].off));
	}
	if (print_quantiles)
		quantiles_print(k, &pr[A_ENGINE], &pr[A_TRUTH]);
	res->start[0] += w * overall(&pr[A_START_ENGINE], &pr[A_START_TRUTH]);
	res->start[1] += w * overall(&pr[A_START_BLIND], &pr[A_START_TRUTH]);
	for (int i = 0; i < 2; i++) {
		double peak;

		res->lag[i] += w * lag_ms(&lag[i], sp->paths, &peak);
		res->lag_r[i] += w * peak;
	}
	for (int i = 0; i < 3; i++) {
		double peak;

		res->response[i] += w * lag_ms(&response[i], sp->paths,
		    &peak);
		res->response_r[i] += w * peak;
	}
	res->stretch += w * (double)steps / (double)(stretches > 0 ?
	    stretches : 1);
	res->orbit_rate[0] += w * pr[A_ENGINE].orbit_rate;
	res->orbit_rate[1] += w * pr[A_TRUTH].orbit_rate;

	pm_behavior_free(b);
	for (int i = 0; i <= A_TRUTH; i++)
		free(r[i]);
	free(src);
	free(pr);
	free(acc);
	free(m);
	free(ra);
	free(ma);
}

/* Every kind on every run of set sp. */
static void
set_run(const struct set_spec *sp, const struct classifier *cl,
    struct kind_result *res)
{
	memset(res, 0, PUP_KIND_COUNT * sizeof *res);
	for (int k = 0; k < PUP_KIND_COUNT; k++)
		for (int i = 0; i < sp->runs; i++)
			kind_run(k, &sp->run[i], cl, 1.0 / sp->runs, &res[k]);
}

static void
set_header(const struct set_spec *sp)
{
	const struct run_spec *r = &sp->run[0];

	printf("== %s paths: %d demonstration%s of %.0f s (path seed%s", sp->name,
	    sp->runs, sp->runs > 1 ? "s" : "", train_s_of(r),
	    sp->runs > 1 ? "s" : "");
	for (int i = 0; i < sp->runs; i++)
		printf(" %llu", (unsigned long long)sp->run[i].path_a);
	printf("), each with %d new path%s of %.0f s", r->paths,
	    r->paths > 1 ? "s" : "", r->test_s);
	if (hand_style != 0)
		printf(", puppeteers of style %d", hand_style);
	if (hand_tremor != 1)
		printf(", tremor x %g", hand_tremor);
	printf("\n");
}

static void
kind_print(enum puppeteer_kind k, const struct kind_result *res)
{
	printf("%s\n", puppeteer_name(k));
	printf("  %-18s %8s %8s %8s\n", "measure", "engine", "again", "blind");
	for (int m = 0; m < M_COUNT; m++)
		printf("  %-18s %8.3f %8.3f %8.3f\n", measure_names[m],
		    res->dist[W_ENGINE][m], res->dist[W_AGAIN][m],
		    res->dist[W_BLIND][m]);
	printf("  %-18s %8.3f %8.3f %8.3f\n", "overall", res->score[W_ENGINE],
	    res->score[W_AGAIN], res->score[W_BLIND]);
	for (int q = 0; q < R_COUNT; q++)
		printf("  %-18s %8.2f %8.2f %8.2f\n", ratio_fields[q].name,
		    res->ratio[W_ENGINE][q], res->ratio[W_AGAIN][q],
		    res->ratio[W_BLIND][q]);
}

/* The start, loops, stretches, lag, orbit and standing, a line a kind. */
static void
extras_print(const struct kind_result *res)
{
	printf("\nthe start (first %.0f s, overall distance), coherence loops "
	    "(longest stretch played straight on, share of steps going back "
	    "%.0f-%.0f s), mean stretch (steps), lag behind the puppeteer "
	    "(ms, and the correlation there; the puppeteer again's), orbit "
	    "rate (rad/s), standing still (reactor speed, units/s, the last "
	    "%.0f s of a %.0f s stand), and at the wall (share of steps "
	    "within %.1f units of the stage's edge; the engine's beyond "
	    "it):\n", WARMUP, LOOP_MIN_S, LOOP_MAX_S, STAND_MEASURE_S,
	    STAND_S, WALL_NEAR);
	printf("  %-9s %6s %6s %8s %6s %7s %5s %4s %5s %4s %6s %6s %6s %6s "
	    "%5s %5s %5s\n",
	    "kind", "start", "blind", "longest", "back", "stretch", "lag", "r",
	    "again", "r", "orbit", "pupp", "stand", "pupp", "wall", "pupp",
	    "off");
	for (int k = 0; k < PUP_KIND_COUNT; k++) {
		const struct kind_result *r = &res[k];

		printf("  %-9s %6.3f %6.3f %7.2fs %5.1f%% %7.2f %5.0f %4.2f "
		    "%5.0f %4.2f %6.2f %6.2f %6.2f %6.2f %4.0f%% %4.0f%% %4.0f%%\n",
		    puppeteer_name(k),
		    r->start[0], r->start[1], r->longest_s, 100 * r->reuse,
		    r->stretch, r->lag[0], r->lag_r[0], r->lag[1], r->lag_r[1],
		    r->orbit_rate[0], r->orbit_rate[1],
		    r->stand[0], r->stand[1], 100 * r->wall[0],
		    100 * r->wall[1], 100 * r->off);
	}
}

/* The response to the main character's approach, a line a kind. */
static void
response_print(const struct kind_result *res)
{
	printf("\nresponse to the main character's approach (ms after its "
	    "step along the way to the reactor that the reactor's own step "
	    "along it answers best, and the correlation there; \"behind\" "
	    "is the engine's less the puppeteer's, negative when it answers "
	    "sooner):\n");
	printf("  %-9s %6s %4s %6s %4s %6s %4s %6s\n", "kind", "engine",
	    "r", "pupp", "r", "again", "r", "behind");
	for (int k = 0; k < PUP_KIND_COUNT; k++) {
		const struct kind_result *r = &res[k];

		printf("  %-9s %6.0f %4.2f %6.0f %4.2f %6.0f %4.2f %6.0f\n",
		    puppeteer_name(k), r->response[0], r->response_r[0],
		    r->response[1], r->response_r[1], r->response[2],
		    r->response_r[2], r->response[0] - r->response[1]);
	}
}

static double
share_of(double part, double whole)
{
	return whole > 0 ? part / whole : 0;
}

/* Flight, keep-away and the lag's correlation, a line a kind. */
static void
flight_print(const struct kind_result *res)
{
	printf("\nflight (share of the steps the main character, within "
	    "%.0f units, comes at the reactor faster than %.0f units/s on "
	    "which the reactor steps away faster than %.0f units/s; the "
	    "steps counted), keep-away (a demonstration never nearer than D "
	    "after %.0f s, D %.0f units or more, played %.0f s against a "
	    "standing and an approaching main character: the share of steps "
	    "nearer than D) and the correlation of the change of distance "
	    "with the puppeteer's at the lag (the again's):\n", FLIGHT_NEAR,
	    FLIGHT_COME, FLIGHT_RUN, WARMUP, KEEP_FROM, KEEP_S);
	printf("  %-9s %6s %6s %6s %6s %5s %6s %6s %6s %6s %5s %5s\n", "kind",
	    "flight", "pupp", "again", "steps", "D", "stand", "pupp",
	    "come", "pupp", "r", "again");
	for (int k = 0; k < PUP_KIND_COUNT; k++) {
		const struct kind_result *r = &res[k];

		printf("  %-9s %5.0f%% %5.0f%% %5.0f%% %6.0f", puppeteer_name(k),
		    100 * share_of(r->fled[0], r->approach[0]),
		    100 * share_of(r->fled[1], r->approach[1]),
		    100 * share_of(r->fled[2], r->approach[2]),
		    r->approach[1]);
		if (r->keep_runs > 0)
			printf(" %5.1f %5.1f%% %5.1f%% %5.1f%% %5.1f%%",
			    r->keep_d,
			    100 * r->keep[0][0] / r->keep_runs,
			    100 * r->keep[0][1] / r->keep_runs,
			    100 * r->keep[1][0] / r->keep_runs,
			    100 * r->keep[1][1] / r->keep_runs);
		else
			printf(" %5s %6s %6s %6s %6s", "-", "-", "-", "-", "-");
		printf(" %5.2f %5.2f\n", r->lag_r[0], r->lag_r[1]);
	}
}

/* The confusion of the classifier; returns the kinds recognised. */
static int
recognition_print(const struct config *cf, const struct kind_result *res,
    int *ref_out)
{
	int correct = 0, ref = 0;

	printf("\nrecognition of the engine's reactions, %d paths per kind "
	    "(nearest centroid on %d puppeteer runs of %.0f s per kind)\n",
	    res[0].paths, cf->cls_runs, cf->cls_s);
	printf("  %-10s", "true\\got");
	for (int j = 0; j < PUP_KIND_COUNT; j++)
		printf(" %8.8s", puppeteer_name(j));
	printf("\n");
	for (int k = 0; k < PUP_KIND_COUNT; k++) {
		printf("  %-10s", puppeteer_name(k));
		for (int j = 0; j < PUP_KIND_COUNT; j++)
			printf(" %8d", res[k].confusion[j]);
		printf("\n");
		correct += 2 * res[k].named > res[k].paths;
		ref += 2 * res[k].named_again > res[k].paths;
	}
	printf("engine recognised %d of %d kinds (most of their paths); the "
	    "puppeteer again (seed D) %d of %d\n", correct, PUP_KIND_COUNT,
	    ref, PUP_KIND_COUNT);
	*ref_out = ref;
	return correct;
}

/*
 * The set in one table, a line a kind: the scores, the ratios that
 * matter most, lag, stretch, orbit, standing and the paths named right.
 */
static void
summary_print(const struct set_spec *sp, const struct kind_result *res)
{
	printf("\nsummary, %s paths:\n", sp->name);
	printf("  %-9s %6s %6s %6s %6s %6s %6s %5s %6s %11s %11s %5s %6s\n",
	    "kind", "engine", "again", "blind", "jerk", "pjit", "ljit", "lag",
	    "strtch", "orbit(pup)", "stand(pup)", "named", "behind");
	for (int k = 0; k < PUP_KIND_COUNT; k++) {
		const struct kind_result *r = &res[k];

		printf("  %-9s %6.3f %6.3f %6.3f %6.2f %6.2f %6.2f %5.0f %6.2f "
		    "%5.2f(%4.2f) %5.2f(%4.2f) %2d/%d %6.0f\n",
		    puppeteer_name(k),
		    r->score[W_ENGINE], r->score[W_AGAIN], r->score[W_BLIND],
		    r->ratio[W_ENGINE][R_PATH_JERK],
		    r->ratio[W_ENGINE][R_PATH_JITTER],
		    r->ratio[W_ENGINE][R_LOOK_JITTER], r->lag[0], r->stretch,
		    r->orbit_rate[0], r->orbit_rate[1], r->stand[0],
		    r->stand[1], r->named, r->paths,
		    r->response[0] - r->response[1]);
	}
}

/* Run, and print, one set; the kinds recognised, and the puppeteer's. */
static int
set_report(const struct set_spec *sp, const struct config *cf,
    const struct classifier *cl, struct kind_result *res, int *ref)
{
	int correct;

	set_header(sp);
	set_run(sp, cl, res);
	for (int k = 0; k < PUP_KIND_COUNT; k++)
		kind_print(k, &res[k]);
	extras_print(res);
	response_print(res);
	flight_print(res);
	correct = recognition_print(cf, res, ref);
	summary_print(sp, res);
	printf("\n");
	return correct;
}

static void
usage(void)
{
	fprintf(stderr, "usage: fidelity [--quick] [--floor] [--paper] "
	    "[--quantiles] [--open] [--delay-engine S] [--units F] "
	    "[--engine-rate R] [--style N] [--tremor F] "
	    "[--evaluation-seed N] [--train S] "
	    "[--only tuning|selection|evaluation] "
	    "[--look normalised|bearing|auto] [--detail GAIN] [--smooth N] "
	    "[--look-lag S] [--present W] [--near S] [--target SHARE] "
	    "[--set NAME=VALUE] [--tune TRIALS]\n");
	exit(2);
}

/*
 * The number arg of option opt, from lo to hi; anything else exits 2
 * with one line naming the option, saying it is not what (and unit).
 */
static double
number_in(const char *opt, const char *arg, double lo, double hi,
    const char *what, const char *unit)
{
	char *end;
	double v = strtod(arg, &end);

	if (end == arg || *end != '\0' || !(v >= lo && v <= hi)) {
		fprintf(stderr, "fidelity: %s: %s is not %s from %g to %g%s\n",
		    opt, arg, what, lo, hi, unit);
		exit(2);
	}
	return v;
}

/* --set NAME=VALUE: any engine parameter by its name in the table. */
static void
set_param(const char *arg)
{
	const char *eq = strchr(arg, '=');
	char name[64], *end;
	double v;

	if (eq == NULL || (size_t)(eq - arg) >= sizeof name)
		usage();
	memcpy(name, arg, (size_t)(eq - arg));
	name[eq - arg] = '\0';
	v = strtod(eq + 1, &end);
	if (pm_param_find(name) == NULL) {
		fprintf(stderr, "fidelity: --set: no engine parameter %s\n",
		    name);
		exit(2);
	}
	if (end == eq + 1 || *end != '\0' ||
	    pm_params_set(&engine_params, name, v) != PM_OK) {
		fprintf(stderr, "fidelity: --set %s: %s is not a number from "
		    "%g to %g\n", name, eq + 1, pm_param_find(name)->min,
		    pm_param_find(name)->max);
		exit(2);
	}
}

/* The per-kind floors but the distributions; print what failed. */
static int
floor_kind(const struct kind_result *res, int k)
{
	const struct kind_result *r = &res[k];
	const char *name = puppeteer_name(k);
	double lj = r->ratio[W_ENGINE][R_LOOK_JITTER];
	double pj = r->ratio[W_ENGINE][R_PATH_JITTER];
	double stand = fmax(FLOOR_STAND_TIMES * r->stand[1],
	    r->stand[1] + FLOOR_STAND_PLUS);
	double stand_least = r->stand[1] / FLOOR_STAND_TIMES -
	    FLOOR_STAND_PLUS;
	int failed = 0;

	if (!(r->start[0] < FLOOR_START_RATIO * r->start[1])) {
		printf("FLOOR: %s: the start %.3f not below %.1f times the "
		    "blind replay's %.3f\n", name, r->start[0],
		    FLOOR_START_RATIO, r->start[1]);
		failed = 1;
	}
	if (!(lj <= FLOOR_JITTER && pj <= FLOOR_JITTER)) {
		printf("FLOOR: %s: jitter %.2f (look), %.2f (path) times the "
		    "puppeteer's, limit %.2f\n", name, lj, pj, FLOOR_JITTER);
		failed = 1;
	}
	if (fabs(r->orbit_rate[1]) >= FLOOR_ORBIT_FROM &&
	    !(r->orbit_rate[0] / r->orbit_rate[1] >= FLOOR_ORBIT)) {
		printf("FLOOR: %s: goes round the main character at %.2f "
		    "rad/s, the puppeteer at %.2f, less than %.0f%% of it\n",
		    name, r->orbit_rate[0], r->orbit_rate[1],
		    100 * FLOOR_ORBIT);
		failed = 1;
	}
	if (!(r->stand[0] <= stand && r->stand[0] >= stand_least)) {
		printf("FLOOR: %s: moves %.2f units/s while the user stands "
		    "still (the puppeteer %.2f), limits %.2f-%.2f\n", name,
		    r->stand[0], r->stand[1], stand_least, stand);
		failed = 1;
	}
	return failed;
}

/* Check the floors; print what failed.  0 passed, 1 failed. */
static int
check_floors(const struct kind_result *res, int correct, int ref)
{
	double ratios[PUP_KIND_COUNT], median;
	int k, need, failed = 0;

	for (k = 0; k < PUP_KIND_COUNT; k++) {
		const struct kind_result *r = &res[k];

		ratios[k] = r->score[W_ENGINE] / fmax(r->score[W_BLIND], 1e-9);
		if (!(r->score[W_ENGINE] < r->score[W_BLIND]))
			printf("floor: note: %s: engine %.3f not better than "
			    "blind replay %.3f\n", puppeteer_name(k),
			    r->score[W_ENGINE], r->score[W_BLIND]);
		if (!(ratios[k] < FLOOR_KIND_RATIO)) {
			printf("FLOOR: %s: engine %.3f not below %.2f times "
			    "the blind replay %.3f\n", puppeteer_name(k),
			    r->score[W_ENGINE], FLOOR_KIND_RATIO,
			    r->score[W_BLIND]);
			failed = 1;
		}
		failed |= floor_kind(res, k);
	}
	qsort(ratios, PUP_KIND_COUNT, sizeof *ratios, cmp_double);
	median = PUP_KIND_COUNT % 2 ? ratios[PUP_KIND_COUNT / 2] :
	    0.5 * (ratios[PUP_KIND_COUNT / 2 - 1] + ratios[PUP_KIND_COUNT / 2]);
	printf("floor: median engine/blind score ratio %.3f (limit %.2f)\n",
	    median, FLOOR_MEDIAN_RATIO);
	if (!(median < FLOOR_MEDIAN_RATIO)) {
		printf("FLOOR: median engine/blind ratio %.3f not below "
		    "%.2f\n", median, FLOOR_MEDIAN_RATIO);
		failed = 1;
	}

	/*
	 * Kinds the classifier cannot tell apart even from the puppeteer's
	 * own reaction can't be asked of the engine either.
	 */
	need = PUP_KIND_COUNT - FLOOR_UNRECOGNISED;
	if (ref - 1 < need)
		need = ref - 1;
	printf("floor: engine recognised %d of %d kinds, need %d (all but %d, "
	    "and at most one below the puppeteer's own %d)\n", correct,
	    PUP_KIND_COUNT, need, FLOOR_UNRECOGNISED, ref);
	if (correct < need) {
		printf("FLOOR: engine recognised %d of %d, need %d\n", correct,
		    PUP_KIND_COUNT, need);
		failed = 1;
	}
	printf("floor: %s\n", failed ? "FAILED" : "passed");
	return failed;
}

int
main(int argc, char **argv)
{
	const struct config *cf = &config_full;
	struct kind_result *res;
	struct classifier *cl;
	int floor_ = 0, i, correct, ref, failed = 0;
	int tuning = 1, selection = 1, evaluation = 1;
	char msg[256];

	pm_params_default(&engine_params);
	for (i = 1; i < argc; i++) {
		if (strcmp(argv[i], "--quick") == 0) {
			selection = evaluation = 0;
		} else if (strcmp(argv[i], "--paper") == 0)
			pm_params_paper(&engine_params);
		else if (strcmp(argv[i], "--floor") == 0)
			floor_ = 1;
		else if (strcmp(argv[i], "--quantiles") == 0)
			print_quantiles = 1;
		else if (strcmp(argv[i], "--open") == 0)
			open_stage = 1;
		else if (strcmp(argv[i], "--delay-engine") == 0 &&
		    i + 1 < argc) {
			engine_delay = (size_t)lround(RATE * number_in(argv[i],
			    argv[i + 1], 0, 2, "a number of seconds", ""));
			i++;
		} else if (strcmp(argv[i], "--units") == 0 && i + 1 < argc) {
			engine_units = number_in(argv[i], argv[i + 1], 0.001,
			    1000, "a factor", "");
			i++;
		} else if (strcmp(argv[i], "--engine-rate") == 0 &&
		    i + 1 < argc) {
			engine_rate = number_in(argv[i], argv[i + 1], 10, 1000,
			    "a rate", " Hz");
			i++;
		}
		else if (strcmp(argv[i], "--style") == 0 && i + 1 < argc) {
			char *end;

			hand_style = (int)strtol(argv[++i], &end, 10);
			if (end == argv[i] || *end != '\0' ||
			    puppeteer_set_style(hand_style) != 0)
				usage();
		}
		else if (strcmp(argv[i], "--tremor") == 0 && i + 1 < argc) {
			hand_tremor = number_in(argv[i], argv[i + 1], 0, 10,
			    "a factor", "");
			puppeteer_set_tremor(hand_tremor);
			i++;
		}
		else if (strcmp(argv[i], "--evaluation-seed") == 0 &&
		    i + 1 < argc)
			evaluation_reseed(strtoul(argv[++i], NULL, 10));
		else if (strcmp(argv[i], "--train") == 0 && i + 1 < argc) {
			train_seconds = number_in(argv[i], argv[i + 1], 10,
			    3600, "a number of seconds", "");
			i++;
		}
		else if (strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
			i++;
			tuning = strcmp(argv[i], "tuning") == 0;
			selection = strcmp(argv[i], "selection") == 0;
			evaluation = strcmp(argv[i], "evaluation") == 0;
			if (!tuning && !selection && !evaluation)
				usage();
		} else if (strcmp(argv[i], "--look") == 0 && i + 1 < argc) {
			i++;
			if (strcmp(argv[i], "bearing") == 0)
				engine_params.look_mode = PM_LOOK_BEARING;
			else if (strcmp(argv[i], "normalised") == 0)
				engine_params.look_mode = PM_LOOK_NORMALISED;
			else if (strcmp(argv[i], "auto") == 0)
				engine_params.look_mode = PM_LOOK_AUTO;
			else
				usage();
		}
		else if (strcmp(argv[i], "--look-lag") == 0 && i + 1 < argc)
			engine_params.look_lag = atof(argv[++i]);
		else if (strcmp(argv[i], "--smooth") == 0 && i + 1 < argc)
			engine_params.smooth = atoi(argv[++i]);
		else if (strcmp(argv[i], "--target") == 0 && i + 1 < argc)
			engine_params.balance_target = atof(argv[++i]);
		else if (strcmp(argv[i], "--near") == 0 && i + 1 < argc)
			engine_params.near_scale = atof(argv[++i]);
		else if (strcmp(argv[i], "--present") == 0 && i + 1 < argc)
			engine_params.w_present = atof(argv[++i]);
		else if (strcmp(argv[i], "--detail") == 0 && i + 1 < argc)
			engine_params.detail_gain = atof(argv[++i]);
		else if (strcmp(argv[i], "--tune") == 0 && i + 1 < argc)
			tune_trials = atoi(argv[++i]);
		else if (strcmp(argv[i], "--set") == 0 && i + 1 < argc)
			set_param(argv[++i]);
		else
			usage();
	}
	if (pm_params_explain(&engine_params, msg, sizeof msg) != PM_OK) {
		fprintf(stderr, "fidelity: %s\n", msg);
		exit(2);
	}
	if (floor_ && !tuning)
		usage();	/* the floors are set on the tuning paths */

	printf("fidelity: %d kinds; distances: earth mover's between "
	    "histograms / the puppeteer's own spread; lower is closer\n",
	    PUP_KIND_COUNT);
	printf("columns: engine, the puppeteer again (other noise), blind "
	    "replay of the training\n\n");
	res = xcalloc(PUP_KIND_COUNT, sizeof *res);
	cl = xcalloc(1, sizeof *cl);
	classifier_train(cl, cf);
	if (tuning) {
		correct = set_report(&set_tuning, cf, cl, res, &ref);
		if (floor_)
			failed = check_floors(res, correct, ref);
	}
	if (selection)
		set_report(&set_selection, cf, cl, res, &ref);
	if (evaluation)
		set_report(&set_evaluation, cf, cl, res, &ref);
	free(cl);
	free(res);
	return failed;
}
