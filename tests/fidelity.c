/*
 * fidelity.c - how much a synthesised reaction feels like the
 * demonstration, measured the same way every time.
 *
 *	tests/fidelity [--quick] [--floor]
 *
 * For every scripted puppeteer kind: demonstrate on one wandering path
 * (path A, the puppeteer's reaction is the training), drive the engine
 * along another path (B), and compare what it did with what the
 * puppeteer itself does on B (seed C).  Two references on B frame the
 * numbers: the puppeteer again with other noise (seed D, as good as it
 * gets) and a blind replay of the training reaction, row by row, that
 * ignores the main character.
 *
 * Each measure is a distribution (a histogram with fixed bins); two
 * reactions are compared by the 1-D earth mover's distance between their
 * histograms (circular for angles), divided by the puppeteer's own spread
 * of that measure, so 1 means "off by a typical variation".  Jitter is a
 * ratio to the puppeteer's own.  Then a nearest-centroid classifier,
 * built from puppeteer runs only, says which kind each engine reaction
 * looks like.
 *
 * --quick trains the classifier on fewer, shorter runs (for make check);
 * --floor exits 1 if the engine is not clearly closer than the blind
 * replay, or if too few kinds are recognised (FLOOR_* below).
 * Everything is a pure function of the fixed seeds below: the output is
 * the same on every run.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/puppet.h"
#include "puppeteer.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define RATE		40.0	/* samples per second, the engine's default */
#define WARMUP		2.0	/* s left out of every measurement */
#define MOVING		2.0	/* units/s: slower has no movement direction */

/* Fixed seeds: main paths, and the puppeteer's noise per kind. */
#define SEED_PATH_A	11	/* demonstration path */
#define SEED_PATH_B	12	/* the new path the engine is driven on */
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
#define MAX_BINS	100

/* Smallest spreads used as normalisers, so a still puppeteer can't blow up. */
#define MIN_SPREAD_LIN	1.0	/* units, units/s */
#define MIN_SPREAD_ANG	0.1	/* rad */
#define MIN_JITTER	1e-6	/* rad per step */

/* The four distribution measures. */
enum measure {
	M_DIST,			/* |R - M| */
	M_BEARING,		/* where R is in M's frame, rad, 0 = ahead */
	M_FACING,		/* R's look minus the direction to M, rad */
	M_SPEED,		/* |v_R|, units/s */
	M_COUNT
};

static const char *const measure_names[M_COUNT] = {
	[M_DIST] = "distance",
	[M_BEARING] = "bearing",
	[M_FACING] = "facing",
	[M_SPEED] = "speed",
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
	double look_jitter;		/* mean |d look| per step, rad */
	double path_jitter;		/* mean |d heading| per step, rad */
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
 * (see the commit message).  A reaction is compared with the blind
 * replay by the ratio of their overall scores.  Where the puppeteer
 * keeps far off (avoider, afraid) its distributions hardly depend on the
 * path, a blind replay is a strong baseline and the engine loses to it
 * today (ratios up to 1.6), so no kind may do worse than
 * FLOOR_KIND_RATIO times the blind replay, and the median over kinds must
 * stay below FLOOR_MEDIAN_RATIO (0.23 today).  An engine that ignores
 * the main character still beats a blind replay a little (staying put is
 * nearer than wandering off on another path): median 0.76.
 *
 * Recognition: the engine's reactions are recognised in 5 of 7 kinds
 * today (its bully keeps off and does not face the main character, its
 * avoider is taken for the afraid one), one that ignores the main
 * character in 2 or 3; so all but FLOOR_UNRECOGNISED kinds must be, and
 * at most all but one of those the classifier recognises from the
 * puppeteer's own reaction on path B (seed D).
 */
#define FLOOR_KIND_RATIO	2.0	/* engine / blind, any kind */
#define FLOOR_MEDIAN_RATIO	0.5	/* engine / blind, median over kinds */
#define FLOOR_UNRECOGNISED	2	/* kinds the classifier may miss */

static int
measure_bins(enum measure m)
{
	switch (m) {
	case M_DIST:
		return DIST_BINS;
	case M_SPEED:
		return SPEED_BINS;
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
	b = (int)floor(v / measure_width(m));
	return b < 0 ? 0 : b >= nb ? nb - 1 : b;
}

/*
 * Measure reactor r against main m, n samples at RATE, leaving out the
 * warm-up.  Velocities are backward differences.
 */
static void
profile_measure(const struct pm_pose *m, const struct pm_pose *r, size_t n,
    struct profile *p)
{
	double sum[M_COUNT], sum2[M_COUNT], c[M_COUNT], s[M_COUNT];
	double v[M_COUNT], dx, dy, d, vx, vy, pvx, pvy, sp, psp, R;
	double look = 0, path = 0;
	size_t i, from, count = 0, nlook = 0, npath = 0;
	int k;

	memset(p, 0, sizeof *p);
	memset(sum, 0, sizeof sum);
	memset(sum2, 0, sizeof sum2);
	memset(c, 0, sizeof c);
	memset(s, 0, sizeof s);
	from = (size_t)(WARMUP * RATE);
	if (from < 2)
		from = 2;
	for (i = from; i < n; i++) {
		dx = r[i].x - m[i].x;
		dy = r[i].y - m[i].y;
		d = hypot(dx, dy);
		vx = (r[i].x - r[i - 1].x) * RATE;
		vy = (r[i].y - r[i - 1].y) * RATE;
		pvx = (r[i - 1].x - r[i - 2].x) * RATE;
		pvy = (r[i - 1].y - r[i - 2].y) * RATE;
		sp = hypot(vx, vy);
		psp = hypot(pvx, pvy);

		v[M_DIST] = d;
		v[M_BEARING] = atan2(dy, dx) - m[i].dir;
		v[M_FACING] = r[i].dir - atan2(-dy, -dx);
		v[M_SPEED] = sp;
		for (k = 0; k < M_COUNT; k++) {
			p->hist[k][measure_bin(k, v[k])] += 1;
			sum[k] += v[k];
			sum2[k] += v[k] * v[k];
			c[k] += cos(v[k]);
			s[k] += sin(v[k]);
		}
		count++;

		look += fabs(pm_wrap(r[i].dir - r[i - 1].dir));
		nlook++;
		if (sp > MOVING && psp > MOVING) {
			path += fabs(pm_wrap(atan2(vy, vx) -
			    atan2(pvy, pvx)));
			npath++;
		}
	}
	if (count == 0)
		return;
	for (k = 0; k < M_COUNT; k++) {
		for (i = 0; i < (size_t)measure_bins(k); i++)
			p->hist[k][i] /= (double)count;
		if (measure_is_angle(k)) {
			R = hypot(c[k], s[k]) / (double)count;
			p->spread[k] = R > 0 ? sqrt(-2 * log(fmin(R, 1))) :
			    M_PI;
		} else {
			sum[k] /= (double)count;
			p->spread[k] = sqrt(fmax(0, sum2[k] / (double)count -
			    sum[k] * sum[k]));
		}
	}
	p->look_jitter = look / (double)nlook;
	p->path_jitter = npath > 0 ? path / (double)npath : 0;

	p->feat[F_DIST_MEAN] = sum[M_DIST];
	p->feat[F_DIST_SD] = p->spread[M_DIST];
	p->feat[F_BEAR_COS] = c[M_BEARING] / (double)count;
	p->feat[F_BEAR_SIN] = s[M_BEARING] / (double)count;
	p->feat[F_FACE_COS] = c[M_FACING] / (double)count;
	p->feat[F_FACE_SIN] = s[M_FACING] / (double)count;
	p->feat[F_SPEED_MEAN] = sum[M_SPEED];
	p->feat[F_SPEED_SD] = p->spread[M_SPEED];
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
	double floor_ = measure_is_angle(m) ? MIN_SPREAD_ANG : MIN_SPREAD_LIN;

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

/* The profiles of one kind on path B. */
struct kind_result {
	struct profile truth;	/* the puppeteer, seed C */
	struct profile engine;
	struct profile again;	/* the puppeteer, seed D */
	struct profile blind;	/* the training reaction replayed */
	double score_engine, score_again, score_blind;
};

/* The engine's parameters for the run (--look, --detail). */
static struct pm_params engine_params;

/* Run kind k on the shared paths; 0, or -1 if the engine refused. */
static int
kind_run(enum puppeteer_kind k, const struct pm_pose *ma, size_t na,
    const struct pm_pose *mb, size_t nb, struct kind_result *res)
{
	struct pm_pose *ra = xcalloc(na, sizeof *ra);
	struct pm_pose *rb = xcalloc(nb, sizeof *rb);
	struct pm_behavior *b;
	struct pm_synth *s;
	enum pm_error e;
	size_t i;

	puppeteer_react(k, ma, na, RATE, NULL, SEED_REACT_A + (uint64_t)k, ra);
	e = pm_behavior_new(&b, ma, ra, na, &engine_params);
	if (e == PM_OK) {
		e = pm_synth_new(&s, b, NULL);
		if (e != PM_OK)
			pm_behavior_free(b);
	}
	if (e != PM_OK) {
		fprintf(stderr, "fidelity: %s: %s\n", puppeteer_name(k),
		    pm_strerror(e));
		free(rb);
		free(ra);
		return -1;
	}
	for (i = 0; i < nb; i++)
		pm_synth_step(s, &mb[i], &rb[i], NULL);
	pm_synth_free(s);
	pm_behavior_free(b);
	profile_measure(mb, rb, nb, &res->engine);

	/* The blind replay: the training reaction, ignoring path B. */
	profile_measure(mb, ra, nb, &res->blind);

	puppeteer_react(k, mb, nb, RATE, NULL, SEED_REACT_C + (uint64_t)k, rb);
	profile_measure(mb, rb, nb, &res->truth);
	puppeteer_react(k, mb, nb, RATE, NULL, SEED_REACT_D + (uint64_t)k, rb);
	profile_measure(mb, rb, nb, &res->again);

	res->score_engine = overall(&res->engine, &res->truth);
	res->score_again = overall(&res->again, &res->truth);
	res->score_blind = overall(&res->blind, &res->truth);
	free(rb);
	free(ra);
	return 0;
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
	printf("  %-18s %8.2f %8.2f %8.2f\n", "look jitter ratio",
	    ratio(res->engine.look_jitter, t->look_jitter),
	    ratio(res->again.look_jitter, t->look_jitter),
	    ratio(res->blind.look_jitter, t->look_jitter));
	printf("  %-18s %8.2f %8.2f %8.2f\n", "path jitter ratio",
	    ratio(res->engine.path_jitter, t->path_jitter),
	    ratio(res->again.path_jitter, t->path_jitter),
	    ratio(res->blind.path_jitter, t->path_jitter));
}

static void
usage(void)
{
	fprintf(stderr, "usage: fidelity [--quick] [--floor] "
	    "[--look normalised|bearing] [--detail GAIN]\n");
	exit(2);
}

/*
 * Classify the engine's reaction of every kind; print the confusion.
 * Returns the number recognised; *ref_out is how many of the puppeteer's
 * own reactions on path B (seed D) the classifier recognises.
 */
static int
recognition(const struct config *cf, const struct kind_result *res,
    int *ref_out)
{
	struct classifier *cl = xcalloc(1, sizeof *cl);
	int confusion[PUP_KIND_COUNT][PUP_KIND_COUNT];
	int got[PUP_KIND_COUNT];
	int k, j, correct = 0, ref = 0;

	classifier_train(cl, cf);
	memset(confusion, 0, sizeof confusion);
	for (k = 0; k < PUP_KIND_COUNT; k++) {
		got[k] = classifier_classify(cl, &res[k].engine);
		confusion[k][got[k]]++;
		correct += got[k] == k;
		ref += classifier_classify(cl, &res[k].again) == k;
	}
	printf("\nrecognition of the engine's reactions (nearest centroid "
	    "on %d puppeteer runs of %.0f s per kind)\n", cf->cls_runs,
	    cf->cls_s);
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
	printf("engine recognised %d of %d; the puppeteer again (seed D) "
	    "%d of %d\n", correct, PUP_KIND_COUNT, ref, PUP_KIND_COUNT);
	free(cl);
	*ref_out = ref;
	return correct;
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
			printf("FLOOR: %s: engine %.3f not below %.1f times "
			    "the blind replay %.3f\n", puppeteer_name(k),
			    res[k].score_engine, FLOOR_KIND_RATIO,
			    res[k].score_blind);
			failed = 1;
		}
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
 * Two things the main table does not show, printed for the record (no
 * floor yet): how much the reactor moves while the user stands still
 * (the main character walks path B for 20 s, then stands 10 s; measured
 * over the last 8 s), beside the puppeteer; and the longest stretch the
 * engine plays straight from the training (consecutive target rows), a
 * sign of coherence loops.
 */
static void
extras_print(const struct pm_pose *ma, size_t na, const struct pm_pose *mb,
    size_t nb)
{
	size_t nc = (size_t)(30 * RATE), walk = (size_t)(20 * RATE);
	struct pm_pose *mc = xcalloc(nc, sizeof *mc);
	struct pm_pose *ra = xcalloc(na, sizeof *ra);
	struct pm_pose *rc = xcalloc(nc, sizeof *rc);

	for (size_t i = 0; i < nc; i++)
		mc[i] = mb[i < walk ? i % nb : (walk - 1) % nb];
	printf("\nwhile the user stands still (reactor speed, units/s, last "
	    "8 s of a 10 s stand), and the longest stretch replayed straight "
	    "from the training:\n");
	printf("  %-9s %8s %10s %14s\n", "kind", "engine", "puppeteer",
	    "longest (s)");
	for (int k = 0; k < PUP_KIND_COUNT; k++) {
		struct pm_behavior *b;
		struct pm_synth *s;
		long prev = -2, run = 0, longest = 0;

		puppeteer_react(k, ma, na, RATE, NULL,
		    SEED_REACT_A + (uint64_t)k, ra);
		if (pm_behavior_new(&b, ma, ra, na, &engine_params) != PM_OK)
			continue;
		if (pm_synth_new(&s, b, NULL) != PM_OK) {
			pm_behavior_free(b);
			continue;
		}
		for (size_t i = 0; i < nc; i++) {
			struct pm_step_info info;

			pm_synth_step(s, &mc[i], &rc[i], &info);
			run = info.source == prev + 1 ? run + 1 : 0;
			if (run > longest)
				longest = run;
			prev = info.source;
		}
		printf("  %-9s %8.2f", puppeteer_name(k),
		    mean_speed(rc, nc - (size_t)(8 * RATE), nc));
		puppeteer_react(k, mc, nc, RATE, NULL,
		    SEED_REACT_C + (uint64_t)k, rc);
		printf(" %10.2f %14.2f\n", mean_speed(rc, nc - (size_t)(8 *
		    RATE), nc), (double)longest / RATE);
		pm_synth_free(s);
		pm_behavior_free(b);
	}
	free(mc);
	free(ra);
	free(rc);
}

int
main(int argc, char **argv)
{
	const struct config *cf = &config_full;
	struct kind_result *res;
	struct pm_pose *ma, *mb;
	size_t na, nb;
	int floor_ = 0, i, k, correct, ref, failed = 0;

	pm_params_default(&engine_params);
	for (i = 1; i < argc; i++) {
		if (strcmp(argv[i], "--quick") == 0)
			cf = &config_quick;
		else if (strcmp(argv[i], "--floor") == 0)
			floor_ = 1;
		else if (strcmp(argv[i], "--look") == 0 && i + 1 < argc &&
		    (strcmp(argv[i + 1], "bearing") == 0 ||
		    strcmp(argv[i + 1], "normalised") == 0))
			engine_params.look_mode = strcmp(argv[++i],
			    "bearing") == 0 ? PM_LOOK_BEARING :
			    PM_LOOK_NORMALISED;
		else if (strcmp(argv[i], "--detail") == 0 && i + 1 < argc)
			engine_params.detail_gain = atof(argv[++i]);
		else
			usage();
	}
	if (pm_params_check(&engine_params) != PM_OK)
		usage();

	na = (size_t)(cf->train_s * RATE);
	nb = (size_t)(cf->test_s * RATE);
	ma = xcalloc(na, sizeof *ma);
	mb = xcalloc(nb, sizeof *mb);
	res = xcalloc(PUP_KIND_COUNT, sizeof *res);
	path_wander(ma, na, RATE, PUP_STAGE_W, PUP_STAGE_H, SEED_PATH_A);
	path_wander(mb, nb, RATE, PUP_STAGE_W, PUP_STAGE_H, SEED_PATH_B);

	printf("fidelity: demonstration %.0f s (path seed %d), new path "
	    "%.0f s (seed %d), %d kinds\n", cf->train_s, SEED_PATH_A,
	    cf->test_s, SEED_PATH_B, PUP_KIND_COUNT);
	printf("distances: earth mover's between histograms / the "
	    "puppeteer's own spread; lower is closer\n");
	printf("columns: engine, the puppeteer again (other noise), blind "
	    "replay of the training\n\n");
	for (k = 0; k < PUP_KIND_COUNT; k++) {
		if (kind_run(k, ma, na, mb, nb, &res[k]) != 0)
			return 1;
		kind_print(k, &res[k]);
	}
	if (cf == &config_full)
		extras_print(ma, na, mb, nb);
	correct = recognition(cf, res, &ref);
	if (floor_)
		failed = check_floors(res, correct, ref);
	free(res);
	free(mb);
	free(ma);
	return failed;
}
