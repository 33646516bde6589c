/* SPDX-License-Identifier: ISC */
/*
 * trim.c - shortening idle stretches of a take (see trim.h).
 */
#include <math.h>
#include <string.h>

#include "trim.h"

/* Whether the character stood still between rows i - 1 and i. */
static int
still(const struct pm_pose *p, size_t i, double step, double turn)
{
	double dx = p[i].x - p[i - 1].x, dy = p[i].y - p[i - 1].y;

	return sqrt(dx * dx + dy * dy) <= step &&
	    fabs(pm_wrap(p[i].dir - p[i - 1].dir)) <= turn;
}

static int
idle_at(const struct take *t, size_t i, double step, double turn)
{
	return still(t->main, i, step, turn) &&
	    (t->reactor == NULL || still(t->reactor, i, step, turn));
}

/* Move row `from` to row `to` in every column the take has. */
static void
move_row(struct take *t, size_t to, size_t from)
{
	t->main[to] = t->main[from];
	if (t->reactor != NULL)
		t->reactor[to] = t->reactor[from];
	for (size_t k = 0; k < t->nextra; k++)
		t->extra[k][to] = t->extra[k][from];
	if (t->lost != NULL)
		t->lost[to] = t->lost[from];
	if (t->source != NULL)
		t->source[to] = t->source[from];
	if (t->mode != NULL)
		t->mode[to] = t->mode[from];
}

void
take_trim_idle(struct take *t, double idle, double keep, double still_speed,
    double still_turn, struct trim_result *res)
{
	double step = still_speed / t->rate, turn = still_turn / t->rate;
	size_t longest = (size_t)(idle * t->rate), kept = (size_t)(keep *
	    t->rate), out = 0, i = 0;

	memset(res, 0, sizeof *res);
	if (kept > longest)
		kept = longest;
	while (i < t->n) {
		/* The still run starting at row i: rows i .. j - 1. */
		size_t j = i + 1;

		while (j < t->n && idle_at(t, j, step, turn))
			j++;
		if (j - i > longest) {
			/* Keep the first and last kept/2 rows of the run. */
			size_t head = (kept + 1) / 2, tail = kept / 2;

			for (size_t r = i; r < i + head; r++)
				move_row(t, out++, r);
			for (size_t r = j - tail; r < j; r++)
				move_row(t, out++, r);
			res->stretches++;
			res->rows += (j - i) - head - tail;
		} else {
			for (size_t r = i; r < j; r++)
				move_row(t, out++, r);
		}
		i = j;
	}
	t->n = out;
}
