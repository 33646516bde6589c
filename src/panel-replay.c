/* SPDX-License-Identifier: ISC */
/*
 * panel-replay.c - REPLAY's state and keys (see panel-replay.h).
 */
#include <math.h>
#include <stdio.h>

#include "panel-replay.h"
#include "app.h"

void
replay_panel_init(struct replay_panel *p)
{
	take_init(&p->take);
	p->pos = 0;
	p->speed = 1;
	p->paused = 0;
}

void
replay_panel_free(struct replay_panel *p)
{
	take_free(&p->take);
}

int
replay_panel_start(struct replay_panel *p, struct take *t, const char *name)
{
	if (t->n == 0)
		return -1;
	take_free(&p->take);
	p->take = *t;
	take_init(t);
	/* The header names what is replayed, not the active behaviour. */
	snprintf(p->take.name, sizeof p->take.name, "%s", name);
	p->pos = 0;
	p->paused = 0;
	return 0;
}

void
replay_panel_tick(struct replay_panel *p, struct pm_pose *main,
    struct pm_pose *reactor)
{
	double last = (double)(p->take.n - 1);
	size_t i;

	if (!p->paused) {
		p->pos += p->speed;
		if (p->pos >= last) {
			p->pos = last;
			p->paused = 1;
		}
	}
	i = (size_t)p->pos;
	*main = p->take.main[i];
	if (p->take.reactor != NULL)
		*reactor = p->take.reactor[i];
}

static double
last_row(const struct replay_panel *p)
{
	return p->take.n > 0 ? (double)(p->take.n - 1) : 0;
}

/* Move to row pos, kept within the take. */
static enum panel_result
seek(struct replay_panel *p, double pos)
{
	double last = last_row(p);

	p->pos = pos < 0 ? 0 : pos > last ? last : pos;
	return PANEL_HANDLED;
}

enum panel_result
replay_pause(struct app *a, int key)
{
	struct replay_panel *p = &a->replay;

	(void)key;
	p->paused = !p->paused;
	/* Played to the end, it plays again from the start. */
	return seek(p, !p->paused && p->pos >= last_row(p) ? 0 : p->pos);
}

enum panel_result
replay_step_on(struct app *a, int key)
{
	(void)key;
	a->replay.paused = 1;
	return seek(&a->replay, floor(a->replay.pos) + 1);
}

enum panel_result
replay_step_back(struct app *a, int key)
{
	(void)key;
	a->replay.paused = 1;
	return seek(&a->replay, ceil(a->replay.pos) - 1);
}

enum panel_result
replay_faster(struct app *a, int key)
{
	(void)key;
	a->replay.speed = fmin(4, a->replay.speed * 2);
	return PANEL_HANDLED;
}

enum panel_result
replay_slower(struct app *a, int key)
{
	(void)key;
	a->replay.speed = fmax(0.25, a->replay.speed / 2);
	return PANEL_HANDLED;
}

enum panel_result
replay_second_on(struct app *a, int key)
{
	(void)key;
	return seek(&a->replay, a->replay.pos + a->replay.take.rate);
}

enum panel_result
replay_second_back(struct app *a, int key)
{
	(void)key;
	return seek(&a->replay, a->replay.pos - a->replay.take.rate);
}

enum panel_result
replay_to_start(struct app *a, int key)
{
	(void)key;
	return seek(&a->replay, 0);
}

enum panel_result
replay_to_end(struct app *a, int key)
{
	(void)key;
	return seek(&a->replay, last_row(&a->replay));
}
