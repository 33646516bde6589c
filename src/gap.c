/* SPDX-License-Identifier: ISC */
/*
 * gap.c - bridging or marking a tracker's dropouts (see gap.h).
 */
#include "gap.h"
#include "take.h"

void
gap_init(struct gap *g)
{
	g->n = 0;
	g->gone_long = 0;
	g->seen = 0;
}

/* The pose a fraction f of the way from p to q (look the short way). */
static struct pm_pose
between(const struct pm_pose *p, const struct pm_pose *q, double f)
{
	struct pm_pose r;

	r.x = p->x + f * (q->x - p->x);
	r.y = p->y + f * (q->y - p->y);
	r.dir = pm_wrap(p->dir + f * pm_wrap(q->dir - p->dir));
	return r;
}

static void
pass_on(struct gap *g, const struct pm_pose *m, const struct pm_pose *r,
    unsigned lost, gap_emit *emit, void *ctx)
{
	emit(ctx, m, r, lost);
	g->last_main = *m;
	if (r != NULL)
		g->last_reactor = *r;
}

/*
 * The held rows: bridged towards (m, r) if to_m is set, else marked.  A
 * character never seen before has no pose to bridge from: its rows stay
 * marked either way.
 */
static void
release(struct gap *g, const struct pm_pose *to_m, const struct pm_pose *to_r,
    int with_reactor, gap_emit *emit, void *ctx)
{
	struct pm_pose from_m = g->last_main, from_r = g->last_reactor;
	unsigned bridged = to_m != NULL ? g->seen : 0;
	int n = g->n;

	g->n = 0;
	for (int i = 0; i < n; i++) {
		struct pm_pose m = g->main[i], r = g->reactor[i];
		double f = (double)(i + 1) / (n + 1);

		if (g->lost[i] & bridged & TAKE_LOST_MAIN)
			m = between(&from_m, to_m, f);
		if (g->lost[i] & bridged & TAKE_LOST_REACTOR)
			r = between(&from_r, to_r, f);
		pass_on(g, &m, with_reactor ? &r : NULL, g->lost[i] & ~bridged,
		    emit, ctx);
	}
}

void
gap_row(struct gap *g, const struct pm_pose *main,
    const struct pm_pose *reactor, unsigned lost, gap_emit *emit, void *ctx)
{
	const struct pm_pose *r = reactor != NULL ? reactor : main;
	/* Lost before it was ever seen: marked as it comes, never held. */
	unsigned gone = lost & g->seen;

	g->with_reactor = reactor != NULL;
	if (gone == 0) {
		if (g->n > 0)
			release(g, main, r, reactor != NULL, emit, ctx);
		g->gone_long = 0;
		pass_on(g, main, reactor, lost, emit, ctx);
		g->seen |= ~lost & (TAKE_LOST_MAIN | TAKE_LOST_REACTOR);
		return;
	}
	if (g->gone_long) {
		pass_on(g, main, reactor, lost, emit, ctx);
		return;
	}
	g->main[g->n] = *main;
	g->reactor[g->n] = *r;
	g->lost[g->n++] = (unsigned char)lost;
	if (g->n == GAP_ROWS) {
		release(g, NULL, NULL, reactor != NULL, emit, ctx);
		g->gone_long = 1;
	}
}

void
gap_finish(struct gap *g, gap_emit *emit, void *ctx)
{
	release(g, NULL, NULL, g->with_reactor, emit, ctx);
	g->gone_long = 0;
}
