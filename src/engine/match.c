/*
 * match.c - BestMatch, section 4.3: situation similarity against the
 * whole training, generated-path coherency against the regions recently
 * used.  The balancing between the two lives in synth.c.
 */
#include <float.h>

#include "internal.h"

long
pm_match_situation(const struct pm_behavior *b, const struct pm_history *h,
    int len, float *acc, double *best)
{
	/* Windows end at rows first..last; the row after is the target. */
	long first = len - 1, last = (long)b->n - 2, arg = first;
	float min = FLT_MAX;

	long m = last - first + 1;
	float *a = acc + first;

	for (long i = 0; i < m; i++)
		a[i] = 0;
	for (int k = 0; k < len; k++) {
		const float *live = h->sit[pm_history_slot(h, k)];

		for (int d = 0; d < PM_DIMS; d++) {
			/* col[i] is training row first + i - k, aligned with lag k. */
			const float *col = b->sit[d] + (first - k);
			float w = b->w_sit[d], v = live[d];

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
		if (acc[j] < min) {
			min = acc[j];
			arg = j;
		}
	}
	*best = (double)min / len;
	return arg;
}

/* Distance of the history's last len coherence vectors to rows ..c. */
static double
coherence_distance(const struct pm_behavior *b, const struct pm_history *h,
    int len, long c)
{
	double sum = 0;

	for (int k = 0; k < len; k++) {
		const float *live = h->coh[pm_history_slot(h, k)];

		for (int d = 0; d < PM_DIMS; d++) {
			float e = live[d] - b->coh[d][c - k];

			if (pm_coherence_angle[d])
				e = pm_wrapf(e);
			sum += (double)(b->w_coh[d] * e * e);
		}
	}
	return sum;
}

long
pm_match_coherence(const struct pm_behavior *b, const struct pm_history *h,
    int len, long *cand, double *best)
{
	int ncand = 0;
	long arg = -1;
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
		if (c < len - 1 || c > (long)b->n - 2)
			continue;
		for (int i = 0; i < ncand && !seen; i++)
			seen = cand[i] == c;
		if (!seen)
			cand[ncand++] = c;
	}
	for (int i = 0; i < ncand; i++) {
		double dist = coherence_distance(b, h, len, cand[i]);

		if (dist < min) {
			min = dist;
			arg = cand[i];
		}
	}
	*best = arg < 0 ? -1.0 : min / len;
	return arg;
}
