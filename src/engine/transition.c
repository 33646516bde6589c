/*
 * transition.c - moving from one stretch of the training to another
 * without trailing or jerking: a stretch plays on unless the situation
 * really changed, and where it does jump, the offset from the old motion
 * is blended out over a half-life (inertialization, as motion matching
 * does) instead of averaging every step.
 */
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

long
pm_play_on(const struct pm_behavior *b, const struct pm_history *h,
    int len, long j, long c, long run, int coherent)
{
	double dj, dc;

	/*
	 * No stretch to play on: the start, the training's end, a gap.  Nor
	 * when the choice holds the last target (the window before c): that
	 * keeps the reactor where it is relative to the main character, as
	 * it stands when the training has no stand like this one.
	 */
	if (c < 0 || c == j || j == c - 1 || c < len - 1 ||
	    c > (long)b->n - 2 || !pm_window_ok(b, c, len))
		return j;
	/* Close by is no real change: on if it is ahead, else hold. */
	if (labs(j - c) <= b->near_rows)
		return j > c ? c : c - 1;
	if (run < b->min_rows)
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
