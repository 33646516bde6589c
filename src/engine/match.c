/* SPDX-License-Identifier: ISC */
/*
 * match.c - BestMatch, section 4.3: situation similarity against the
 * whole training, generated-path coherency against the regions recently
 * used.  The balancing between the two lives in synth.c.
 *
 * Both metrics sum, over a window of the last len steps, the scaled
 * squared distance D(a, r) between live step a and training row r.  A
 * window ending at row j is the diagonal D(t, j) + D(t-1, j-1) + ...; the
 * same diagonal one step later gains D(t+1, j+1) and loses its oldest
 * pair.  That is what the incremental versions carry from step to step;
 * the oldest pair, D(t-n, j-n), is the one the step t-n added, so the
 * situation's search keeps each step's pairs until they leave rather
 * than compute them twice (three quarters of tuning's instructions went
 * to those two distances).
 */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* The situation feature columns and weights, ready for the row loops. */
struct sit_cols {
	const float *restrict c[PM_DIMS];
	float w[PM_DIMS];
};

static void
sit_cols_of(const struct pm_behavior *b, struct sit_cols *sc)
{
	for (int d = 0; d < PM_DIMS; d++) {
		sc->c[d] = b->sit[d];
		sc->w[d] = b->w_sit[d];
	}
}

/*
 * Situation distance of live vector v to training row r.  Dimension 2,
 * the relative look, is an angle: it is wrapped without a branch, so the
 * row loops stay straight lines the compiler can vectorise.
 */
static inline float
sit_dist(const struct sit_cols *sc, const float *v, size_t r)
{
	float e0 = v[0] - sc->c[0][r], e1 = v[1] - sc->c[1][r];
	float e2 = v[2] - sc->c[2][r], e3 = v[3] - sc->c[3][r];
	float e4 = v[4] - sc->c[4][r];

	e2 -= (float)PM_TWO_PI * (float)((e2 >= (float)PM_PI) -
	    (e2 < -(float)PM_PI));
	return sc->w[0] * e0 * e0 + sc->w[1] * e1 * e1 + sc->w[2] * e2 * e2 +
	    sc->w[3] * e3 * e3 + sc->w[4] * e4 * e4;
}

long
pm_match_situation_plain(const struct pm_behavior *b,
    const struct pm_history *h, int len, float *acc, double *best)
{
	/* Windows end at rows first..last; the row after is the target. */
	long first = len - 1, last = (long)b->n - 2, arg = first;
	float min = FLT_MAX;
	long m = last - first + 1;
	float *a = acc + first;
	/* The newest step counts w_present windows more (see puppetmaster.h). */
	float present = (float)(1 + b->p.w_present * len);

	for (long i = 0; i < m; i++)
		a[i] = 0;
	for (int k = 0; k < len; k++) {
		const float *live = h->sit[pm_history_slot(h, k)];

		for (int d = 0; d < PM_DIMS; d++) {
			/* col[i] is training row first + i - k, aligned with lag k. */
			const float *col = b->sit[d] + (first - k);
			float w = b->w_sit[d] * (k == 0 ? present : 1.0f);
			float v = live[d];

			if (pm_situation_angle[d]) {
				for (long i = 0; i < m; i++) {
					float e = pm_wrapf(v - col[i]);
					a[i] += w * e * e;
				}
			} else {
				for (long i = 0; i < m; i++) {
					float e = v - col[i];
					a[i] += w * e * e;
				}
			}
		}
	}
	/* Strictly smaller wins, so ties go to the earliest row. */
	for (long j = first; j <= last; j++) {
		if (acc[j] < min && pm_window_ok(b, j, len)) {
			min = acc[j];
			arg = j;
		}
	}
	if (b->p.w_present > 0) {
		/*
		 * The window's own sum, for balancing: taking the extra back
		 * out of a float sum would lose the digits that matter.
		 */
		struct sit_cols sc;
		double sum = 0;

		sit_cols_of(b, &sc);
		for (int k = 0; k < len; k++)
			sum += sit_dist(&sc, h->sit[pm_history_slot(h, k)],
			    (size_t)(arg - k));
		*best = sum / len;
		return arg;
	}
	*best = (double)min / len;
	return arg;
}

int
pm_situation_init(struct pm_situation *st, size_t rows, int window,
    int keep_pairs)
{
	memset(st, 0, sizeof *st);
	st->sum[0] = malloc(rows * sizeof *st->sum[0]);
	st->sum[1] = malloc(rows * sizeof *st->sum[1]);
	if (keep_pairs)
		st->pairs = malloc((size_t)(window + 1) * rows *
		    sizeof *st->pairs);
	else
		st->now = malloc(rows * sizeof *st->now);
	if (st->sum[0] == NULL || st->sum[1] == NULL ||
	    (keep_pairs ? st->pairs == NULL : st->now == NULL)) {
		pm_situation_free(st);
		return -1;
	}
	return 0;
}

void
pm_situation_free(struct pm_situation *st)
{
	free(st->sum[0]);
	free(st->sum[1]);
	if (st->pairs != NULL)
		free(st->pairs);
	else
		free(st->now);
	memset(st, 0, sizeof *st);
}

/*
 * Take in the newest history frame: sum[j] becomes the window ending at
 * row j and the newest step, as long as the history and row j allow (up
 * to n pairs): last step's sum of the diagonal, plus the newest pair,
 * less the pair that left the window.  Full windows are then exact;
 * shorter ones near row 0 are never candidates.  Sums are doubles so
 * that carrying them for hours adds no drift worth a different choice.
 */
static void
situation_advance(const struct pm_behavior *b, const struct pm_history *h,
    struct pm_situation *st)
{
	size_t rows = b->n, n = (size_t)b->p.window, j;
	const double *restrict prev = st->sum[st->steps & 1];
	double *restrict next = st->sum[(st->steps + 1) & 1];
	const float *vn = h->sit[pm_history_slot(h, 0)], *vo;
	float *restrict now;
	const float *restrict old = NULL;
	struct sit_cols sc;

	if (st->pairs != NULL) {
		size_t keep = n + 1;

		st->now = st->pairs + (size_t)st->steps % keep * rows;
		/* The step n back: what leaves the window, by row. */
		old = st->pairs + ((size_t)st->steps + 1) % keep * rows;
	}
	now = st->now;

	/*
	 * The newest pair's distances first, kept for w_present: a loop of
	 * their own vectorises where one with two widths of store did not.
	 */
	sit_cols_of(b, &sc);
	for (j = 0; j < rows; j++)
		now[j] = sit_dist(&sc, vn, j);
	if (st->steps == 0) {
		for (j = 0; j < rows; j++)
			next[j] = now[j];
		st->steps++;
		return;
	}
	next[0] = now[0];
	for (j = 1; j < n && j < rows; j++)
		next[j] = prev[j - 1] + now[j];
	if ((size_t)st->steps < n) {
		for (; j < rows; j++)
			next[j] = prev[j - 1] + now[j];
	} else {
		/* The pair n steps back leaves: live t - n with row j - n. */
		if (old != NULL) {
			for (; j < rows; j++)
				next[j] = prev[j - 1] + now[j] - old[j - n];
		} else {
			vo = h->sit[pm_history_slot(h, (int)n)];
			for (; j < rows; j++)
				next[j] = prev[j - 1] + now[j] -
				    sit_dist(&sc, vo, j - n);
		}
	}
	st->steps++;
}

long
pm_match_situation(const struct pm_behavior *b, const struct pm_history *h,
    int len, struct pm_situation *st, double *best)
{
	long first = len - 1, last = (long)b->n - 2, arg = first;
	const double *sum;
	double min = DBL_MAX;

	situation_advance(b, h, st);
	sum = st->sum[st->steps & 1];
	if (b->p.w_present > 0) {
		/* The newest step counts w_present windows more. */
		const float *now = st->now;
		double c = b->p.w_present * len, score = DBL_MAX;

		for (long j = first; j <= last; j++) {
			double x;

			/* The extra is never negative: most rows lose here. */
			if (sum[j] >= score)
				continue;
			x = sum[j] + c * now[j];
			if (x < score && pm_window_ok(b, j, len)) {
				score = x;
				min = sum[j];
				arg = j;
			}
		}
	} else {
		for (long j = first; j <= last; j++) {
			if (sum[j] < min && pm_window_ok(b, j, len)) {
				min = sum[j];
				arg = j;
			}
		}
	}
	/* The window's own mean, without the extra: what balancing weighs. */
	*best = min / len;
	return arg;
}

/* Coherence distance of the history's lag-k step to training row c. */
static double
coherence_pair(const struct pm_behavior *b, const struct pm_history *h,
    int lag, long c)
{
	const float *live = h->coh[pm_history_slot(h, lag)];
	double sum = 0;

	for (int d = 0; d < PM_DIMS; d++) {
		float e = live[d] - b->coh[d][c];

		if (pm_coherence_angle[d])
			e = pm_wrapf(e);
		sum += (double)(b->w_coh[d] * e * e);
	}
	return sum;
}

/* Distance of the history's last len coherence vectors to rows ..c. */
static double
coherence_window(const struct pm_behavior *b, const struct pm_history *h,
    int len, long c)
{
	double sum = 0;

	for (int k = 0; k < len; k++)
		sum += coherence_pair(b, h, k, c - k);
	return sum;
}

int
pm_coherence_init(struct pm_coherence *co, int window)
{
	memset(co, 0, sizeof *co);
	co->e = malloc((size_t)window * sizeof *co->e);
	co->next = malloc((size_t)window * sizeof *co->next);
	co->cand = malloc((size_t)window * sizeof *co->cand);
	if (co->e == NULL || co->next == NULL || co->cand == NULL) {
		pm_coherence_free(co);
		return -1;
	}
	return 0;
}

void
pm_coherence_free(struct pm_coherence *co)
{
	free(co->e);
	free(co->next);
	free(co->cand);
	memset(co, 0, sizeof *co);
}

/*
 * The window sum for candidate c now: carried on from last step's sum of
 * the same diagonal when there is one, else summed afresh.
 */
static double
coherence_sum(const struct pm_behavior *b, const struct pm_history *h,
    int len, long c, const struct pm_coherence *co)
{
	long t = h->count - 1, diag = c - t;

	for (int i = 0; i < co->n; i++) {
		const struct pm_coherence_entry *e = &co->e[i];

		if (e->diag != diag || e->step != t - 1)
			continue;
		/* While the history grows the window does; then it slides. */
		if (e->len == len - 1)
			return e->sum + coherence_pair(b, h, 0, c);
		if (e->len == len)
			return e->sum + coherence_pair(b, h, 0, c) -
			    coherence_pair(b, h, len, c - len);
	}
	return coherence_window(b, h, len, c);
}

long
pm_match_coherence(const struct pm_behavior *b, const struct pm_history *h,
    int len, struct pm_coherence *co, int plain, double *best)
{
	long *cand = co->cand, arg = -1, t = h->count - 1;
	int ncand = 0;
	double min = DBL_MAX;

	/*
	 * The step `lag` back was generated from row src; the same region,
	 * carried on to now, is row src + lag.
	 */
	for (int lag = 0; lag < len; lag++) {
		long src = h->src[pm_history_slot(h, lag)], c;
		int seen = 0;

		if (src < 0)
			continue;
		c = src + lag;
		if (c < len - 1 || c > (long)b->n - 2 || !pm_window_ok(b, c, len))
			continue;
		for (int i = 0; i < ncand && !seen; i++)
			seen = cand[i] == c;
		if (!seen)
			cand[ncand++] = c;
	}
	for (int i = 0; i < ncand; i++) {
		double dist = plain ? coherence_window(b, h, len, cand[i]) :
		    coherence_sum(b, h, len, cand[i], co);

		co->next[i] = (struct pm_coherence_entry){ cand[i] - t, t,
		    len, dist };
		if (dist < min) {
			min = dist;
			arg = cand[i];
		}
	}
	/* This step's sums are what the next step carries on. */
	{
		struct pm_coherence_entry *swap = co->e;

		co->e = co->next;
		co->next = swap;
		co->n = ncand;
	}
	*best = arg < 0 ? -1.0 : min / len;
	return arg;
}

/* Situation distances of the history's steps from..len-1 to the rows. */
static double
situation_sum(const struct pm_behavior *b, const struct pm_history *h,
    int from, int len, long row)
{
	struct sit_cols sc;
	double sum = 0;

	sit_cols_of(b, &sc);
	for (int k = from; k < len; k++)
		sum += sit_dist(&sc, h->sit[pm_history_slot(h, k)],
		    (size_t)(row - k));
	return sum;
}

double
pm_situation_score(const struct pm_behavior *b, const struct pm_history *h,
    int len, long row)
{
	return (situation_sum(b, h, 1, len, row) +
	    (1 + b->p.w_present * len) * situation_sum(b, h, 0, 1, row)) / len;
}

double
pm_situation_recent(const struct pm_behavior *b, const struct pm_history *h,
    int span, long row)
{
	return situation_sum(b, h, 0, span, row) / span;
}

double
pm_coherence_score(const struct pm_behavior *b, const struct pm_history *h,
    int len, long row)
{
	return coherence_window(b, h, len, row) / len;
}
