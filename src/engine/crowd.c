/* SPDX-License-Identifier: ISC */
/*
 * crowd.c - several reactors on one stage do not walk through each
 * other: after each proposes its step, overlapping pairs are pushed apart.
 *
 * Sort and sweep: the poses are kept ordered by x (insertion sort, cheap
 * since the order hardly changes from step to step), and each is checked
 * only against those within radius along x.
 */
#include <math.h>
#include <stdlib.h>

#include "internal.h"

/*
 * Relaxation passes per step, at most: parting one pair can push another
 * together, so passes repeat until one moves nobody.
 */
#define ROUNDS 64

struct pm_crowd {
	size_t cap;
	size_t *order;	/* indexes sorted by x */
	size_t n;	/* how many the order was last built for */
};

enum pm_error
pm_crowd_new(struct pm_crowd **out, size_t capacity)
{
	struct pm_crowd *c = calloc(1, sizeof *c);

	*out = NULL;
	if (c == NULL || (c->order = malloc((capacity ? capacity : 1) *
	    sizeof *c->order)) == NULL) {
		free(c);
		return PM_ERR_NOMEM;
	}
	c->cap = capacity;
	*out = c;
	return PM_OK;
}

void
pm_crowd_free(struct pm_crowd *c)
{
	if (c == NULL)
		return;
	free(c->order);
	free(c);
}

static void
sort_by_x(size_t *o, size_t n, const struct pm_pose *p)
{
	for (size_t i = 1; i < n; i++) {
		size_t v = o[i], j = i;

		/* Ties by index, so the order never depends on history. */
		while (j > 0 && (p[o[j - 1]].x > p[v].x ||
		    (p[o[j - 1]].x == p[v].x && o[j - 1] > v))) {
			o[j] = o[j - 1];
			j--;
		}
		o[j] = v;
	}
}

/*
 * Push a and b apart to distance radius along the line between them;
 * 1 if they had to be moved.
 */
static int
push_apart(struct pm_pose *a, struct pm_pose *b, size_t ia, size_t ib,
    double radius)
{
	double dx = b->x - a->x, dy = b->y - a->y, d = sqrt(dx * dx + dy * dy);
	double half;

	if (d >= radius)
		return 0;
	if (d < 1e-9) {
		/* On top of each other: part them along a fixed direction. */
		double ang = (double)((ia * 7 + ib * 13) % 16) * (PM_PI / 8);

		dx = cos(ang);
		dy = sin(ang);
		d = 0;
	} else {
		dx /= d;
		dy /= d;
	}
	half = (radius - d) / 2;
	a->x -= dx * half;
	a->y -= dy * half;
	b->x += dx * half;
	b->y += dy * half;
	return 1;
}

/* Relax until no pair is closer than radius; on the stage if bounded. */
static void
separate(struct pm_crowd *c, struct pm_pose *poses, size_t n, double radius,
    int bounded, double w, double h)
{
	if (n > c->cap)
		n = c->cap;
	if (c->n != n) {
		for (size_t i = 0; i < n; i++)
			c->order[i] = i;
		c->n = n;
	}
	for (int round = 0, moved = 1; round < ROUNDS && moved; round++) {
		moved = 0;
		sort_by_x(c->order, n, poses);
		for (size_t i = 0; i < n; i++) {
			size_t a = c->order[i];

			for (size_t j = i + 1; j < n; j++) {
				size_t b = c->order[j];

				if (poses[b].x - poses[a].x >= radius)
					break;
				moved |= push_apart(&poses[a], &poses[b], a, b,
				    radius);
			}
		}
		if (bounded && moved)
			pm_keep_on_stage(poses, n, w, h);
	}
}

void
pm_crowd_separate(struct pm_crowd *c, struct pm_pose *poses, size_t n,
    double radius)
{
	separate(c, poses, n, radius, 0, 0, 0);
}

void
pm_crowd_separate_on_stage(struct pm_crowd *c, struct pm_pose *poses,
    size_t n, double radius, double w, double h)
{
	pm_keep_on_stage(poses, n, w, h);
	separate(c, poses, n, radius, 1, w, h);
}

void
pm_keep_on_stage(struct pm_pose *poses, size_t n, double w, double h)
{
	for (size_t i = 0; i < n; i++) {
		struct pm_pose *p = &poses[i];

		p->x = p->x < 0 ? 0 : p->x > w ? w : p->x;
		p->y = p->y < 0 ? 0 : p->y > h ? h : p->y;
	}
}
