/* SPDX-License-Identifier: ISC */
/*
 * transition.c - moving from one stretch of the training to another
 * without trailing or jerking: a stretch plays on unless the situation
 * really changed, and where it does jump, the offset from the old motion
 * is blended out over a half-life (inertialization, as motion matching
 * does) instead of averaging every step.
 */
#include <math.h>
#include <stdlib.h>

#include "internal.h"

double
pm_blend(struct pm_blend *bl, double v, int jump, double keep, int angle)
{
	double out;

	if (jump && keep > 0)
		bl->off += angle ? pm_wrap(bl->last - v) : bl->last - v;
	if (angle)
		bl->off = pm_wrap(bl->off);
	bl->last = v;
	out = angle ? pm_wrap(v + bl->off) : v + bl->off;
	bl->off *= keep;
	return out;
}

double
pm_blend_speed(struct pm_blend *bl, double v, int jump, double keep)
{
	double out = pm_blend(bl, v, jump, keep, 0);

	return out > 0 ? out : 0;
}

long
pm_play_on(const struct pm_behavior *b, const struct pm_history *h,
    int len, long j, long c, long run, int coherent)
{
	double dj, dc;
	/* Only a reactor whose demonstrator stood through stands holds. */
	int holds = b->stand_hold &&
	    h->sit[pm_history_slot(h, 0)][PM_SIT_SPEED_M] <= b->still_step;

	/* No stretch to play on: the start, the training's end, a gap. */
	if (c < 0 || c == j || c < len - 1 || c > (long)b->n - 2 ||
	    !pm_window_ok(b, c, len))
		return j;
	/*
	 * While the main character stands, a reactor whose demonstrator
	 * stood through its stands holds the last target (the window
	 * before c), whatever the metrics chose: it stays where it is
	 * relative to the main character, as it must when the training has
	 * no such stand to play.  A choice far off used to break the hold
	 * and walk a follower about (up to 1.1 units/s where its puppeteer
	 * trembles at 0.3).  Moving, close by is no real change either: the
	 * stretch plays on.
	 */
	if (holds)
		return c - 1;
	if (labs(j - c) <= b->near_rows || run < b->min_rows)
		return c;
	if (b->p.leave_cost <= 0)
		return j;
	if (coherent) {
		dj = pm_coherence_score(b, h, len, j);
		dc = pm_coherence_score(b, h, len, c);
	} else {
		dj = pm_situation_score(b, h, len, j);
		dc = pm_situation_score(b, h, len, c);
	}
	return dc - dj <= b->p.leave_cost * dc ? c : j;
}

/*
 * The situation matches the window of where the reactor has been, and a
 * reactor trails its target, so the row it matches is behind where the
 * target had got to; blended out, each jump took that lead back.  A
 * circler lost a fifth of its orbit so, round a walking main character:
 * its rows went round at 0.92 rad/s, its targets at 0.73, 0.13 rad
 * behind at each jump.  Entering the new stretch where its target goes
 * on from the last one (the least offset to blend out) keeps the lead.
 */
long
pm_jump_ahead(const struct pm_behavior *b, long g, long next, double fwd,
    double left)
{
	long best = g;
	double d = hypot(b->react_fwd[g], b->react_left[g]), least;

	if (b->ahead_rows <= 0 || b->frame_follow >= PM_AHEAD_FOLLOW ||
	    d >= PM_AHEAD_NEAR)
		return g;
	least = hypot(b->react_fwd[g] - fwd, b->react_left[g] - left);
	for (long k = g + 1; k <= g + b->ahead_rows && k < (long)b->n; k++) {
		double e = hypot(b->react_fwd[k] - fwd, b->react_left[k] - left);

		/* A stretch does not run on over a cut of the take. */
		if (b->skipped != NULL && b->skipped[k] != b->skipped[g])
			break;
		/* Nor does a jump land next door (params.near_jump). */
		if (labs(k - next) <= b->near_rows)
			break;
		if (e < least) {
			least = e;
			best = k;
		}
	}
	return best;
}
