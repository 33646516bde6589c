/* SPDX-License-Identifier: ISC */
/*
 * cast.c - several reactors answering one main character on one stage,
 * stepped together: every one proposes, the crowd is kept apart and on
 * the stage, every one commits the pose it really took.
 */
#include <math.h>
#include <stdlib.h>

#include "internal.h"

struct pm_cast {
	size_t n, cap;
	double w, h, spacing;
	const struct pm_behavior **beh;
	struct pm_synth **syn;
	struct pm_pose *start;		/* where each began, if has_start */
	unsigned char *has_start;
	struct pm_crowd *crowd;
};

enum pm_error
pm_cast_new(struct pm_cast **out, size_t capacity, double w, double h,
    double spacing)
{
	struct pm_cast *c;
	size_t cap = capacity ? capacity : 1;

	*out = NULL;
	if (!(w > 0 && h > 0 && isfinite(w) && isfinite(h) && spacing >= 0 &&
	    isfinite(spacing)))
		return PM_ERR_PARAM;
	if ((c = calloc(1, sizeof *c)) == NULL)
		return PM_ERR_NOMEM;
	c->cap = capacity;
	c->w = w;
	c->h = h;
	c->spacing = spacing;
	c->beh = calloc(cap, sizeof *c->beh);
	c->syn = calloc(cap, sizeof *c->syn);
	c->start = calloc(cap, sizeof *c->start);
	c->has_start = calloc(cap, 1);
	if (c->beh == NULL || c->syn == NULL || c->start == NULL ||
	    c->has_start == NULL || pm_crowd_new(&c->crowd, cap) != PM_OK) {
		pm_cast_free(c);
		return PM_ERR_NOMEM;
	}
	*out = c;
	return PM_OK;
}

void
pm_cast_free(struct pm_cast *c)
{
	if (c == NULL)
		return;
	for (size_t i = 0; i < c->n; i++)
		pm_synth_free(c->syn[i]);
	pm_crowd_free(c->crowd);
	free(c->beh);
	free(c->syn);
	free(c->start);
	free(c->has_start);
	free(c);
}

enum pm_error
pm_cast_add(struct pm_cast *c, const struct pm_behavior *b,
    const struct pm_pose *start)
{
	enum pm_error e;

	if (c->n >= c->cap)
		return PM_ERR_PARAM;
	if ((e = pm_synth_new(&c->syn[c->n], b, start)) != PM_OK)
		return e;
	pm_synth_set_stage(c->syn[c->n], c->w, c->h);
	c->beh[c->n] = b;
	c->has_start[c->n] = start != NULL;
	if (start != NULL)
		c->start[c->n] = *start;
	c->n++;
	return PM_OK;
}

size_t
pm_cast_size(const struct pm_cast *c)
{
	return c->n;
}

enum pm_error
pm_cast_restart(struct pm_cast *c)
{
	for (size_t i = 0; i < c->n; i++) {
		struct pm_synth *s;
		enum pm_error e = pm_synth_new(&s, c->beh[i],
		    c->has_start[i] ? &c->start[i] : NULL);

		/* Built before the old is freed: one that fails goes on. */
		if (e != PM_OK)
			return e;
		pm_synth_set_stage(s, c->w, c->h);
		pm_synth_free(c->syn[i]);
		c->syn[i] = s;
	}
	return PM_OK;
}

void
pm_cast_step(struct pm_cast *c, const struct pm_pose *main,
    struct pm_pose *poses, struct pm_step_info *info)
{
	for (size_t i = 0; i < c->n; i++)
		pm_synth_propose(c->syn[i], main, &poses[i],
		    info != NULL ? &info[i] : NULL);
	/* With one reactor this is keeping it on the stage. */
	pm_crowd_separate_on_stage(c->crowd, poses, c->n, c->spacing, c->w,
	    c->h);
	for (size_t i = 0; i < c->n; i++)
		pm_synth_commit(c->syn[i], &poses[i]);
}
