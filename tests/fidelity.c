/*
 * fidelity.c - how much a synthesised reaction feels like the
 * demonstration, measured the same way every time.
 *
 *	tests/fidelity [--quick] [--floor] [--paper] [engine options]
 *
 * For every scripted puppeteer kind: demonstrate on one wandering path
 * (path A, the puppeteer's reaction is the training), drive the engine
 * along PATHS_B other paths (B), and compare what it did with what the
 * puppeteer itself does on B (seed C).  Two references on B frame the
 * numbers: the puppeteer again with other noise (seed D, as good as it
 * gets) and a blind replay of the training reaction, row by row, that
 * ignores the main character.
 *
 * Each measure (distance, bearing, facing, speed, and orbit: how fast the
 * reactor goes round the main character) is a distribution (a histogram
 * with fixed bins, pooled over the paths); two reactions are compared by
 * the 1-D earth mover's distance between their histograms (circular for
 * angles), divided by the puppeteer's own spread of that measure, so 1
 * means "off by a typical variation".  Turning (mean change of look and heading per
 * step) and jitter (mean change of that change: tremor and twitches,
 * not deliberate turns) are ratios to the puppeteer's own.  Then come
 * the start, coherence loops and standing still (extras_print()), and a
 * nearest-centroid classifier, built from puppeteer runs only, says
 * which kind each engine reaction looks like, path by path.
 *
 * --quick trains the classifier on fewer, shorter runs (for make check);
 * --floor exits 1 if a floor (FLOOR_* below) is not met; --paper runs the
 * engine with the paper's parameters (pm_params_paper()); --look,
 * --detail, --smooth, --look-lag, --present, --near and --target set one
 * parameter each (look_mode, detail_gain, smooth, look_lag, w_present,
 * near_scale, balance_target); --set NAME=VALUE sets any by its name
 * in the engine's table (src/engine/params.c).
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

/* Fixed seeds: main paths, and the puppeteer's noise per kind. */
#define SEED_PATH_A	11	/* demonstration path */
#define SEED_PATH_B	12	/* + j: the new paths the engine is driven on */
#define PATHS_B		4	/* how many */
#define SEED_PATH_CLS	100	/* classifier paths: + run number */
#define SEED_REACT_A	1000	/* + kind: the demonstration's reactor */
#define SEED_REACT_C	3000	/* + kind: the puppeteer on path B */
#define SEED_REACT_D	4000	/* + kind: the puppeteer again on B */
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
	double feat[F_COUNT];
};

/*
 * The lengths of one run of the benchmark.  The comparison itself costs
 * well under a second, so --quick keeps the demonstration and path B
 * (the floors judge the same numbers the full table shows) and saves on
 * the classifier's runs.
 */
struct config {
	double train_s;		/* demonstration on path A, s */
	double test_s;		/* path B, s */
	int cls_runs;		/* classifier runs per kind */
	double cls_s;		/* length of each, s */
};

static const struct config config_full = { 60, 45, 16, 45 };
static const struct config config_quick = { 60, 45, 4, 30 };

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
 *   the paper's settings 4.4).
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
	double look, path, look2, path2;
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

/* The profiles of one kind on the new paths. */
struct kind_result {
	struct profile truth;	/* the puppeteer, seed C, all paths */
	struct profile engine;
	struct profile again;	/* the puppeteer, seed D */
	struct profile blind;	/* the training reaction replayed */
	double score_engine, score_again, score_blind;
	/* Each path on its own, for the classifier. */
	struct profile engine_path[PATHS_B], again_path[PATHS_B];
	/* The first WARMUP seconds, before the window has filled. */
	double score_start_engine, score_start_blind;
	/* Coherence loops: see loops_measure(). */
	double longest_s, reuse;
	/* Standing still: see stand_measure(). */
	double stand_engine, stand_truth;
};

/* The engine's parameters for the run (--look, --detail). */
static struct pm_params engine_params;

/* A behaviour and one synthesiser on it, or exit with a message. */
static struct pm_behavior *
train(enum puppeteer_kind k, const struct pm_pose *ma,
    const struct pm_pose *ra, size_t na)
{
	struct pm_behavior *b;
	enum pm_error e = pm_behavior_new(&b, ma, ra, na, &engine_params);

	if (e != PM_OK) {
		fprintf(stderr, "fidelity: %s: %s\n", puppeteer_name(k),
		    pm_strerror(e));
		exit(1);
	}
	return b;
}

/* Drive behaviour b along m (n rows) into r; src gets the target rows. */
static void
drive(const struct pm_behavior *b, const struct pm_pose *m, size_t n,
    struct pm_pose *r, long *src)
{
	struct pm_synth *s;
	struct pm_step_info info;

	if (pm_synth_new(&s, b, NULL) != PM_OK) {
		fprintf(stderr, "fidelity: out of memory\n");
		exit(2);
	}
	for (size_t i = 0; i < n; i++) {
		pm_synth_step(s, &m[i], &r[i], &info);
		if (src != NULL)
			src[i] = info.source;
	}
	pm_synth_free(s);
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

/* What kind_run() sums: the whole runs, and their first seconds. */
enum {
	A_ENGINE, A_BLIND, A_TRUTH, A_AGAIN,
	A_START_TRUTH, A_START_ENGINE, A_START_BLIND,
	A_COUNT
};

/* Run kind k on the shared paths. */
static void
kind_run(enum puppeteer_kind k, const struct pm_pose *ma, size_t na,
    struct pm_pose *const mb[PATHS_B], size_t nb, struct kind_result *res)
{
	struct pm_pose *ra = xcalloc(na, sizeof *ra);
	struct pm_pose *rb = xcalloc(nb, sizeof *rb);
	struct pm_pose *rt = xcalloc(nb, sizeof *rt);
	struct accum *acc = xcalloc(A_COUNT, sizeof *acc);
	/* The first seconds: the puppeteer's, the engine's, the blind's. */
	struct profile *start = xcalloc(3, sizeof *start);
	long *src = xcalloc(nb, sizeof *src);
	struct pm_behavior *b;
	size_t warm = (size_t)(WARMUP * RATE);

	puppeteer_react(k, ma, na, RATE, NULL, SEED_REACT_A + (uint64_t)k, ra);
	b = train(k, ma, ra, na);
	for (int j = 0; j < PATHS_B; j++) {
		const struct pm_pose *m = mb[j];
		uint64_t seed = (uint64_t)k + 64 * (uint64_t)j;
		double longest, reuse, se, st;

		drive(b, m, nb, rb, src);
		loops_measure(src, nb, na, &longest, &reuse);
		res->longest_s = fmax(res->longest_s, longest);
		res->reuse += reuse / PATHS_B;
		stand_measure(k, b, m, nb, SEED_REACT_C + seed, &se, &st);
		res->stand_engine += se / PATHS_B;
		res->stand_truth += st / PATHS_B;
		accum_add(&acc[A_ENGINE], m, rb, warm, nb);
		accum_add(&acc[A_START_ENGINE], m, rb, 0, warm);
		profile_measure(m, rb, nb, &res->engine_path[j]);

		/* The blind replay: the training reaction, ignoring m. */
		accum_add(&acc[A_BLIND], m, ra, warm, nb);
		accum_add(&acc[A_START_BLIND], m, ra, 0, warm);

		puppeteer_react(k, m, nb, RATE, NULL, SEED_REACT_C + seed, rt);
		accum_add(&acc[A_TRUTH], m, rt, warm, nb);
		accum_add(&acc[A_START_TRUTH], m, rt, 0, warm);
		puppeteer_react(k, m, nb, RATE, NULL, SEED_REACT_D + seed, rb);
		accum_add(&acc[A_AGAIN], m, rb, warm, nb);
		profile_measure(m, rb, nb, &res->again_path[j]);
	}
	profile_finish(&acc[A_ENGINE], &res->engine);
	profile_finish(&acc[A_BLIND], &res->blind);
	profile_finish(&acc[A_TRUTH], &res->truth);
	profile_finish(&acc[A_AGAIN], &res->again);
	profile_finish(&acc[A_START_TRUTH], &start[0]);
	profile_finish(&acc[A_START_ENGINE], &start[1]);
	profile_finish(&acc[A_START_BLIND], &start[2]);

	res->score_engine = overall(&res->engine, &res->truth);
	res->score_again = overall(&res->again, &res->truth);
	res->score_blind = overall(&res->blind, &res->truth);
	res->score_start_engine = overall(&start[1], &start[0]);
	res->score_start_blind = overall(&start[2], &start[0]);
	pm_behavior_free(b);
	free(src);
	free(start);
	free(acc);
	free(rt);
	free(rb);
	free(ra);
}

/* One line of ratios to the puppeteer's own: the profile field at off. */
static void
ratios_print(const char *label, const struct kind_result *res, size_t off)
{
#define FIELD(p) (*(const double *)(const void *)((const char *)(p) + off))
	printf("  %-18s %8.2f %8.2f %8.2f\n", label,
	    ratio(FIELD(&res->engine), FIELD(&res->truth)),
	    ratio(FIELD(&res->again), FIELD(&res->truth)),
	    ratio(FIELD(&res->blind), FIELD(&res->truth)));
#undef FIELD
}

static void
kind_print(enum puppeteer_kind k, const struct kind_result *res)
{
	const struct profile *t = &res->truth;
	int m;

	printf("%s\n", puppeteer_name(k));
	printf("  %-18s %8s %8s %8s\n", "measure", "engine", "again", "blind");
	for (m = 0; m < M_COUNT; m++)
		printf("  %-18s %8.3f %8.3f %8.3f\n", measure_names[m],
		    normalised_distance(m, &res->engine, t),
		    normalised_distance(m, &res->again, t),
		    normalised_distance(m, &res->blind, t));
	printf("  %-18s %8.3f %8.3f %8.3f\n", "overall", res->score_engine,
	    res->score_again, res->score_blind);
	ratios_print("look turning ratio", res, offsetof(struct profile,
	    look_turn));
	ratios_print("path turning ratio", res, offsetof(struct profile,
	    path_turn));
	ratios_print("look jitter ratio", res, offsetof(struct profile,
	    look_jitter));
	ratios_print("path jitter ratio", res, offsetof(struct profile,
	    path_jitter));
}

static void
usage(void)
{
	fprintf(stderr, "usage: fidelity [--quick] [--floor] [--paper] "
	    "[--look normalised|bearing|auto] [--detail GAIN] [--smooth N] "
	    "[--look-lag S] [--present W] [--near S] [--target SHARE] "
	    "[--set NAME=VALUE]\n");
	exit(2);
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

/*
 * Classify the engine's reaction of every kind on every new path; print
 * the confusion.  A kind is recognised when most of its paths are.
 * Returns the number of kinds recognised; *ref_out is how many the
 * classifier recognises from the puppeteer's own reactions (seed D).
 */
static int
recognition(const struct config *cf, const struct kind_result *res,
    int *ref_out)
{
	struct classifier *cl = xcalloc(1, sizeof *cl);
	int confusion[PUP_KIND_COUNT][PUP_KIND_COUNT];
	int k, j, correct = 0, ref = 0;

	classifier_train(cl, cf);
	memset(confusion, 0, sizeof confusion);
	for (k = 0; k < PUP_KIND_COUNT; k++) {
		int again = 0;

		for (j = 0; j < PATHS_B; j++) {
			confusion[k][classifier_classify(cl,
			    &res[k].engine_path[j])]++;
			again += classifier_classify(cl,
			    &res[k].again_path[j]) == k;
		}
		correct += 2 * confusion[k][k] > PATHS_B;
		ref += 2 * again > PATHS_B;
	}
	printf("\nrecognition of the engine's reactions, %d paths per kind "
	    "(nearest centroid on %d puppeteer runs of %.0f s per kind)\n",
	    PATHS_B, cf->cls_runs, cf->cls_s);
	printf("  %-10s", "true\\got");
	for (j = 0; j < PUP_KIND_COUNT; j++)
		printf(" %8.8s", puppeteer_name(j));
	printf("\n");
	for (k = 0; k < PUP_KIND_COUNT; k++) {
		printf("  %-10s", puppeteer_name(k));
		for (j = 0; j < PUP_KIND_COUNT; j++)
			printf(" %8d", confusion[k][j]);
		printf("\n");
	}
	printf("engine recognised %d of %d kinds (most of their paths); the "
	    "puppeteer again (seed D) %d of %d\n", correct, PUP_KIND_COUNT,
	    ref, PUP_KIND_COUNT);
	free(cl);
	*ref_out = ref;
	return correct;
}

/* The per-kind floors but the distributions; print what failed. */
static int
floor_kind(const struct kind_result *res, int k)
{
	const struct kind_result *r = &res[k];
	const char *name = puppeteer_name(k);
	double lj = ratio(r->engine.look_jitter, r->truth.look_jitter);
	double pj = ratio(r->engine.path_jitter, r->truth.path_jitter);
	double stand = fmax(FLOOR_STAND_TIMES * r->stand_truth,
	    r->stand_truth + FLOOR_STAND_PLUS);
	int failed = 0;

	if (!(r->score_start_engine < FLOOR_START_RATIO *
	    r->score_start_blind)) {
		printf("FLOOR: %s: the start %.3f not below %.1f times the "
		    "blind replay's %.3f\n", name, r->score_start_engine,
		    FLOOR_START_RATIO, r->score_start_blind);
		failed = 1;
	}
	if (!(lj <= FLOOR_JITTER && pj <= FLOOR_JITTER)) {
		printf("FLOOR: %s: jitter %.2f (look), %.2f (path) times the "
		    "puppeteer's, limit %.2f\n", name, lj, pj, FLOOR_JITTER);
		failed = 1;
	}
	if (!(r->stand_engine <= stand)) {
		printf("FLOOR: %s: moves %.2f units/s while the user stands "
		    "still (the puppeteer %.2f), limit %.2f\n", name,
		    r->stand_engine, r->stand_truth, stand);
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
		ratios[k] = res[k].score_engine / fmax(res[k].score_blind,
		    1e-9);
		if (!(res[k].score_engine < res[k].score_blind))
			printf("floor: note: %s: engine %.3f not better than "
			    "blind replay %.3f\n", puppeteer_name(k),
			    res[k].score_engine, res[k].score_blind);
		if (!(ratios[k] < FLOOR_KIND_RATIO)) {
			printf("FLOOR: %s: engine %.3f not below %.2f times "
			    "the blind replay %.3f\n", puppeteer_name(k),
			    res[k].score_engine, FLOOR_KIND_RATIO,
			    res[k].score_blind);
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

/* The start, loops and standing still, a line per kind. */
static void
extras_print(const struct kind_result *res)
{
	printf("\nthe start (first %.0f s, overall distance), coherence loops "
	    "(longest stretch played straight on, share of steps going back "
	    "%.0f-%.0f s), and standing still (reactor speed, units/s, the "
	    "last %.0f s of a %.0f s stand):\n", WARMUP, LOOP_MIN_S,
	    LOOP_MAX_S, STAND_MEASURE_S, STAND_S);
	printf("  %-9s %7s %7s %9s %7s %8s %9s\n", "kind", "start", "blind",
	    "longest", "back", "stand", "puppeteer");
	for (int k = 0; k < PUP_KIND_COUNT; k++)
		printf("  %-9s %7.3f %7.3f %8.2fs %6.1f%% %8.2f %9.2f\n",
		    puppeteer_name(k), res[k].score_start_engine,
		    res[k].score_start_blind, res[k].longest_s,
		    100 * res[k].reuse, res[k].stand_engine,
		    res[k].stand_truth);
}

int
main(int argc, char **argv)
{
	const struct config *cf = &config_full;
	struct kind_result *res;
	struct pm_pose *ma, *mb[PATHS_B];
	size_t na, nb;
	int floor_ = 0, i, k, correct, ref, failed = 0;
	char msg[256];

	pm_params_default(&engine_params);
	for (i = 1; i < argc; i++) {
		if (strcmp(argv[i], "--quick") == 0)
			cf = &config_quick;
		else if (strcmp(argv[i], "--paper") == 0)
			pm_params_paper(&engine_params);
		else if (strcmp(argv[i], "--floor") == 0)
			floor_ = 1;
		else if (strcmp(argv[i], "--look") == 0 && i + 1 < argc) {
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
		else if (strcmp(argv[i], "--set") == 0 && i + 1 < argc)
			set_param(argv[++i]);
		else
			usage();
	}
	if (pm_params_explain(&engine_params, msg, sizeof msg) != PM_OK) {
		fprintf(stderr, "fidelity: %s\n", msg);
		exit(2);
	}

	na = (size_t)(cf->train_s * RATE);
	nb = (size_t)(cf->test_s * RATE);
	ma = xcalloc(na, sizeof *ma);
	for (i = 0; i < PATHS_B; i++)
		mb[i] = xcalloc(nb, sizeof *mb[i]);
	res = xcalloc(PUP_KIND_COUNT, sizeof *res);
	path_wander(ma, na, RATE, PUP_STAGE_W, PUP_STAGE_H, SEED_PATH_A);
	for (i = 0; i < PATHS_B; i++)
		path_wander(mb[i], nb, RATE, PUP_STAGE_W, PUP_STAGE_H,
		    SEED_PATH_B + i);

	printf("fidelity: demonstration %.0f s (path seed %d), %d new paths "
	    "of %.0f s (seeds %d..), %d kinds\n", cf->train_s, SEED_PATH_A,
	    PATHS_B, cf->test_s, SEED_PATH_B, PUP_KIND_COUNT);
	printf("distances: earth mover's between histograms / the "
	    "puppeteer's own spread; lower is closer\n");
	printf("columns: engine, the puppeteer again (other noise), blind "
	    "replay of the training\n\n");
	for (k = 0; k < PUP_KIND_COUNT; k++) {
		kind_run(k, ma, na, mb, nb, &res[k]);
		kind_print(k, &res[k]);
	}
	extras_print(res);
	correct = recognition(cf, res, &ref);
	if (floor_)
		failed = check_floors(res, correct, ref);
	free(res);
	for (i = 0; i < PATHS_B; i++)
		free(mb[i]);
	free(ma);
	return failed;
}
