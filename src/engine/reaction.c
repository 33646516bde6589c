/* SPDX-License-Identifier: ISC */
/*
 * reaction.c - how late the reactor answers the main character
 * (params.reaction): the demonstrator's response, learnt from the
 * demonstration, and the training's targets taken from the main character
 * as it was that long before them.
 *
 * A target placed on the main character as it is now moves off with the
 * main character's step at once, whichever row it comes from, so the
 * engine answered approaches 45-155 ms sooner than the puppeteers it
 * learnt from (tests/fidelity's response).  Placing it on the main
 * character as it was, with the training's offsets still taken from the
 * main character as it is, counted the demonstrator's reaction time twice
 * and trailed a follower (0.4.2); so both sides move back together.
 */
#include <math.h>
#include <stdlib.h>

#include "internal.h"

#define RESPONSE_SPAN_S		0.25	/* the steps compared, s */
#define RESPONSE_MAX_S		1.0	/* the latest answer looked for */
#define RESPONSE_SHIFTS_S	100	/* shifts tried per second, at most */

/*
 * The main character's step towards the reactor over span rows ending at
 * row i, along the way from it to the reactor at the span's start (a),
 * and the reactor's own step along that way (b); 0 across a skipped row.
 */
static void
approach_steps(const struct pm_pose *m, const struct pm_pose *x,
    const unsigned char *skip, size_t n, size_t span, double *a, double *b)
{
	size_t clean = 0;	/* rows in a row without a skipped one */

	for (size_t i = 0; i < n; i++) {
		size_t k;
		double ux, uy, d;

		clean = skip != NULL && skip[i] ? 0 : clean + 1;
		a[i] = b[i] = 0;
		if (clean <= span)
			continue;
		k = i - span;
		ux = x[k].x - m[k].x;
		uy = x[k].y - m[k].y;
		d = hypot(ux, uy);
		if (d > 1e-6) {
			a[i] = ((m[i].x - m[k].x) * ux +
			    (m[i].y - m[k].y) * uy) / d;
			b[i] = ((x[i].x - x[k].x) * ux +
			    (x[i].y - x[k].y) * uy) / d;
		}
	}
}

double
pm_learn_response(const struct pm_pose *m, const struct pm_pose *x,
    const unsigned char *skip, size_t n, double rate)
{
	size_t span = (size_t)fmax(1, lround(RESPONSE_SPAN_S * rate));
	size_t most = (size_t)fmax(1, lround(RESPONSE_MAX_S * rate));
	/* Every stride-th shift: at 1000 Hz, 100 sums over the take, not 1000. */
	size_t stride = (size_t)fmax(1, lround(rate / RESPONSE_SHIFTS_S));
	size_t shifts = most / stride;
	double *a, *b, *corr, best = 0, shift;
	size_t at = 0;

	if (n < span + 3 * most)
		return -1;
	a = malloc(n * sizeof *a);
	b = malloc(n * sizeof *b);
	corr = malloc((shifts + 1) * sizeof *corr);
	if (a == NULL || b == NULL || corr == NULL) {
		free(a);
		free(b);
		free(corr);
		return -1;
	}
	approach_steps(m, x, skip, n, span, a, b);
	/* Not centred: standing still is no step either way. */
	for (size_t j = 0; j <= shifts; j++) {
		double sum = 0;

		for (size_t i = span + most; i < n; i++)
			sum += b[i] * a[i - j * stride];
		corr[j] = sum;
		if (sum > best) {
			best = sum;
			at = j;
		}
	}
	shift = (double)at;
	/* Between shifts, where the parabola through the peak tops. */
	if (at > 0 && at < shifts) {
		double den = corr[at - 1] - 2 * corr[at] + corr[at + 1];

		if (den < 0)
			shift += 0.5 * (corr[at - 1] - corr[at + 1]) / den;
	}
	shift *= (double)stride;
	free(a);
	free(b);
	free(corr);
	/* A reactor that never answers an approach says nothing. */
	return best > 0 ? shift / rate : -1;
}

long
pm_reaction_rows(const struct pm_params *p, double response_s)
{
	double r = p->reaction;

	if (r < 0) {
		r = response_s < 0 ? 0 : response_s - PM_REACTION_OWN;
		r = r < 0 ? 0 : r > PM_REACTION_MAX ? PM_REACTION_MAX : r;
	}
	return lround(r * p->rate);
}

void
pm_reaction_offsets(struct pm_behavior *b, const struct pm_pose *m,
    const struct pm_pose *x, const unsigned char *skip,
    const double *frame)
{
	size_t d = (size_t)b->react_rows, from = 0;

	for (size_t i = 0; i < b->n; i++) {
		size_t k;
		double c, s, dx, dy;

		/* Not from before a row skipped (lost): from after it. */
		if (skip != NULL && skip[i])
			from = i + 1;
		k = i >= from + d ? i - d : from < i ? from : i;
		c = cos(frame[k]);
		s = sin(frame[k]);
		dx = x[i].x - m[k].x;
		dy = x[i].y - m[k].y;
		b->react_fwd[i] = (float)(c * dx + s * dy);
		b->react_left[i] = (float)(-s * dx + c * dy);
	}
}
