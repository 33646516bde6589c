/* SPDX-License-Identifier: ISC */
/*
 * policy.c - the reaction as a policy learnt from the demonstration
 * (params.policy 1), beside the paper's matching of windows.
 *
 * The state is what sets a reaction off, seen from the reactor: its
 * distance to the main character (log-scaled), the main character's
 * velocity and facing in the frame from the reactor to it, and the
 * reactor's own velocity in that frame, now and a moment before, and,
 * when the stage is known, the room it has to the stage's edge straight
 * away from the main character and to either side.  The
 * action is the reactor's next step in that frame, and its look.  Each
 * step plays the action of the training state nearest the live one
 * (features scaled by the take's spread, as Motion Fields and motion
 * matching do), or goes on with the source it played last while that
 * stays within params.policy_keep of the nearest: one source played on
 * keeps what a single state cannot show (a bully's wait before its
 * charge, a zigzag's phase) and the demonstrator's spread of speeds,
 * where a blend of neighbours averages them away.
 *
 * Training row i pairs the main character at i + 1 with the reactor at
 * i, so that live, the main character's pose of this step and the
 * reactor's of the last make the state the step answers.
 */
#include <math.h>
#include <stdlib.h>

#include "internal.h"

/* What a state is made of, in the frame from the reactor to the main. */
enum {
	F_DIST,			/* log(1 + distance) */
	F_MAIN_ALONG,		/* the main's velocity away from the reactor */
	F_MAIN_LEFT,		/* and across */
	F_FACE_COS,		/* the main's look: 1 = at the reactor */
	F_FACE_SIN,
	F_OWN_ALONG,		/* the reactor's velocity towards the main */
	F_OWN_LEFT,
	F_PAST_ALONG,		/* the same, a span before */
	F_PAST_LEFT,
	F_ROOM_AWAY,		/* log(1 + room to the edge), away from the main */
	F_ROOM_LEFT,		/* ... to the left of the way to the main */
	F_ROOM_RIGHT,		/* ... to its right */
	F_COUNT
};
_Static_assert(F_COUNT == PM_POLICY_FEATS, "the state's size");

/* Least spreads, so that a feature that hardly varies is not all. */
#define MIN_SPREAD_LOG		0.05	/* log units */
#define MIN_SPREAD_SPEED	0.25	/* units/s */
#define MIN_SPREAD_FACE		0.05

/*
 * units: room to a wall beyond this is this; the walls weigh this
 * times the distance's spread (their own spread, with most rows at the
 * cap, left the few near a wall far from every other state).  Panel
 * 2000: at 30 units and weight 1 over their own spread the sum 1.247
 * -> 1.435; this, 1.244 (docs/notes/fidelity-iii-policy.md, round 4).
 */
#define PM_POLICY_ROOM_CAP	5.0
#define PM_POLICY_ROOM_WEIGHT	0.3

/* s: the span velocities are taken over, and the past one before it. */
#define PM_POLICY_SPAN		0.1

/*
 * A source plays on while its distance is at most params.policy_keep
 * times the best.  A step goes towards the main character by
 * params.policy_pull a second of how much farther it is than its row
 * was, drawn in by PM_POLICY_NEAR / (PM_POLICY_NEAR + distance): the
 * row's step alone let a follower drift off the distance it kept (on
 * panel 2000's first 8 sets the sum 1.42 without, 1.20 with 4/s; 8/s or
 * no drawing in gave the avoider and the afraid jerk).
 */
#define PM_POLICY_NEAR		8.0	/* units */

/*
 * s: the time constant the wanted look eases with; a look along the
 * walk takes the step's heading, which shakes with the demonstrator's
 * tremor, and eases longer (at 0.05 s the circler's look jittered 1.58
 * times its puppeteer's on the tuning paths, 0.91 at 0.08 s; the
 * selection paths' sum the same, 1.486 and 1.487).  A look towards the
 * main character gets its shake from the rows' texture, not through
 * the ease, and eases over 0.1 s: at 0.05 s with the texture, a bully's
 * look jittered 1.28 times its puppeteer's on the evaluation paths,
 * 1.09 at 0.1 s (docs/notes/policy-look-texture.md).
 */
#define PM_POLICY_LOOK_EASE	0.1
#define PM_POLICY_WALK_EASE	0.08

/*
 * The bearing to the main character a look towards it is put on, in a
 * filter that follows a steady turn without lag (alpha-beta): a share
 * of each step's surprise goes into the bearing, and of that a share
 * into its turn a step.  Unfiltered, the reactor's own tremor shook the
 * bully's look (look jitter 1.44 times its puppeteer's on the selection
 * paths, 0.91 filtered, the scores the same).
 */
#define PM_POLICY_BEAR_GAIN	0.3
#define PM_POLICY_TURN_GAIN	0.05

/*
 * s: a look towards the main character is eased with its rows' look
 * texture taken out and put back beside it unmixed: the texture is a
 * row's look less the mean of the looks over this span about it.  Live,
 * the texture played fades with this time constant at a change of
 * source.  Eased whole, the looks jittered 0.4-0.9 times their
 * puppeteers' on panel 2000, too still; with the texture, 0.9-1.1.
 */
#define PM_POLICY_TEX_SPAN	0.25

/*
 * How much the demonstrator's step answers the main character's
 * velocity, learnt around each state: over the row's PM_POLICY_GAIN_K
 * nearest states in where the two are (the distance, the main's look,
 * the walls; not the velocities, which carry the answer), none within
 * PM_POLICY_GAIN_APART s of it, a ridge regression of the step
 * PM_POLICY_GAIN_LAG s on (the demonstrator answers a reaction time
 * late) on the main's velocity, both in the frame to it, shrunk by
 * PM_POLICY_GAIN_RIDGE times the velocity's spread squared, each gain
 * within PM_POLICY_GAIN_MAX.  Live, the step adds the gains times the
 * live main's velocity less the row's, eased over PM_POLICY_GAIN_EASE
 * s.  Fitted at most at PM_POLICY_GAIN_ANCHORS rows (each holds to the
 * next) over at most PM_POLICY_GAIN_POOL, so that an hour of training
 * costs what ten minutes do.  Panel 2000 (docs/notes/
 * policy-answers-the-approach.md): the whole difference added (a gain
 * of 1, round two) +67%; fitted with the reactor's own velocity in the
 * neighbourhood, its step is already told by it (gains near 0: -1.0%,
 * noise); at once, -1.4%, tremor 0 -2.4% with the tremor-free jerk
 * 1.35 -> 1.60 (avoider); eased over 0.1 s, -3.0%, tremor 0 -2.8%, but
 * the avoider named on 82 paths of 120, not 89; over 0.2 s, -2.9%,
 * tremor 0 -2.5%, jerk 1.41, named 90.
 */
#define PM_POLICY_GAIN_K	48
#define PM_POLICY_GAIN_APART	0.5	/* s */
#define PM_POLICY_GAIN_LAG	0.3	/* s */
#define PM_POLICY_GAIN_RIDGE	0.25
#define PM_POLICY_GAIN_MAX	1.0
#define PM_POLICY_GAIN_EASE	0.2	/* s */
#define PM_POLICY_GAIN_ANCHORS	2400
#define PM_POLICY_GAIN_POOL	24000

/* Rows of the span, at least 1. */
static int
span_rows(double rate)
{
	long h = lround(PM_POLICY_SPAN * rate);

	return h < 1 ? 1 : (int)h;
}

/* (x, y) turned into the frame at angle a: along it, and to its left. */
static void
into_frame(double a, double x, double y, double *along, double *left)
{
	double c = cos(a), s = sin(a);

	*along = c * x + s * y;
	*left = -s * x + c * y;
}

/*
 * The state of main poses m (now, and span rows before) and reactor
 * poses r (now, a span and two before), h rows a span, into f.
 */
static void
state_of(const struct pm_pose *m_now, const struct pm_pose *m_then,
    const struct pm_pose *r_now, const struct pm_pose *r_then,
    const struct pm_pose *r_before, int h, double f[F_COUNT])
{
	double dx = m_now->x - r_now->x, dy = m_now->y - r_now->y;
	double a = atan2(dy, dx), face;

	f[F_DIST] = log1p(sqrt(dx * dx + dy * dy));
	into_frame(a, (m_now->x - m_then->x) / h, (m_now->y - m_then->y) / h,
	    &f[F_MAIN_ALONG], &f[F_MAIN_LEFT]);
	face = m_now->dir - (a + PM_PI);
	f[F_FACE_COS] = cos(face);
	f[F_FACE_SIN] = sin(face);
	into_frame(a, (r_now->x - r_then->x) / h, (r_now->y - r_then->y) / h,
	    &f[F_OWN_ALONG], &f[F_OWN_LEFT]);
	into_frame(a, (r_then->x - r_before->x) / h,
	    (r_then->y - r_before->y) / h, &f[F_PAST_ALONG], &f[F_PAST_LEFT]);
}

/*
 * How far from (x, y) along the unit (ux, uy) the edge of the w x h
 * stage (from 0,0) is, at most PM_POLICY_ROOM_CAP; 0 off the stage.
 */
static double
room_along(double x, double y, double ux, double uy, double w, double h)
{
	double t = PM_POLICY_ROOM_CAP;

	if (x < 0 || y < 0 || x > w || y > h)
		return 0;
	if (ux > 1e-9)
		t = fmin(t, (w - x) / ux);
	else if (ux < -1e-9)
		t = fmin(t, -x / ux);
	if (uy > 1e-9)
		t = fmin(t, (h - y) / uy);
	else if (uy < -1e-9)
		t = fmin(t, -y / uy);
	return t;
}

/*
 * The room features of reactor r with main m on a w x h stage into f;
 * with the training's stage unknown (known 0), the cap, so that they
 * never tell states apart.
 */
static void
room_of(const struct pm_pose *m, const struct pm_pose *r, int known,
    double w, double h, double f[F_COUNT])
{
	double a = atan2(m->y - r->y, m->x - r->x), c = cos(a), s = sin(a);

	if (!known || !(w > 0 && h > 0)) {
		f[F_ROOM_AWAY] = f[F_ROOM_LEFT] = f[F_ROOM_RIGHT] =
		    log1p(PM_POLICY_ROOM_CAP);
		return;
	}
	f[F_ROOM_AWAY] = log1p(room_along(r->x, r->y, -c, -s, w, h));
	f[F_ROOM_LEFT] = log1p(room_along(r->x, r->y, -s, c, w, h));
	f[F_ROOM_RIGHT] = log1p(room_along(r->x, r->y, s, -c, w, h));
}

/* Whether b was trained knowing its stage. */
static int
stage_known(const struct pm_behavior *b)
{
	return b->p.stage_w > 0 && b->p.stage_h > 0;
}

void
pm_policy_free(struct pm_policy *t)
{
	free(t->feat);
	free(t->act);
	t->feat = NULL;
	t->act = NULL;
}

/*
 * The look texture of row i of the n rows of reactor r: how far its look
 * is from the mean of the looks half rows either side (rows skipped
 * left out), so that a look eased across changes of source keeps the
 * demonstrator's own small turns.
 */
static double
look_texture(const struct pm_pose *r, const unsigned char *skip, size_t n,
    size_t i, int half)
{
	size_t from = i > (size_t)half ? i - (size_t)half : 0;
	size_t to = i + (size_t)half < n ? i + (size_t)half : n - 1;
	double sum = 0;
	int count = 0;

	for (size_t k = from; k <= to; k++) {
		if (skip != NULL && skip[k])
			continue;
		sum += pm_wrap(r[k].dir - r[i].dir);
		count++;
	}
	return count > 0 ? -sum / count : 0;
}

/* Whether rows from .. to of the demonstration hold no skipped row. */
static int
rows_whole(const unsigned char *skip, size_t from, size_t to)
{
	if (skip == NULL)
		return 1;
	for (size_t i = from; i <= to; i++)
		if (skip[i])
			return 0;
	return 1;
}

/* Squared distance of state f to q in where the two are, or more. */
static float
context_distance(const float *f, const float *q, float bound)
{
	float d = 0;

	for (int k = 0; k < F_COUNT; k++) {
		float e = f[k] - q[k];

		if ((k >= F_MAIN_ALONG && k <= F_MAIN_LEFT) ||
		    (k >= F_OWN_ALONG && k <= F_PAST_LEFT))
			continue;
		d += e * e;
		if (d > bound)
			break;
	}
	return d;
}

/* Whether row i of t can be chosen. */
static int
row_ok(const struct pm_policy *t, size_t i)
{
	return t->act[i * PM_POLICY_ACTS + PM_POLICY_OK] != 0;
}

/*
 * The gains of the step on the main's velocity around row i, into g
 * (along from along, along from left, left from along, left from
 * left), from the rows of every pool-th one, none nearer than apart.
 */
static void
fit_gain(const struct pm_policy *t, size_t i, size_t pool, size_t apart,
    size_t lag, double g[4])
{
	const float *q = &t->feat[i * F_COUNT];
	float nd[PM_POLICY_GAIN_K];
	size_t ni[PM_POLICY_GAIN_K];
	int k = 0;
	double mx[2] = { 0 }, my[2] = { 0 }, cxx[3] = { 0 }, cyx[2][2] = {
	    { 0 } }, det, inv[3];

	g[0] = g[1] = g[2] = g[3] = 0;
	for (size_t j = 0; j < t->rows; j += pool) {
		float d;
		int at;

		if (!row_ok(t, j) || j + lag >= t->rows || !row_ok(t, j +
		    lag) || (j != i && (j > i ? j - i : i - j) < apart))
			continue;
		d = context_distance(&t->feat[j * F_COUNT], q,
		    k == PM_POLICY_GAIN_K ? nd[k - 1] : INFINITY);
		if (k == PM_POLICY_GAIN_K && d >= nd[k - 1])
			continue;
		/* Into the sorted list of the nearest. */
		at = k < PM_POLICY_GAIN_K ? k++ : k - 1;
		for (; at > 0 && nd[at - 1] > d; at--) {
			nd[at] = nd[at - 1];
			ni[at] = ni[at - 1];
		}
		nd[at] = d;
		ni[at] = j;
	}
	if (k < 4)
		return;
	for (int n = 0; n < k; n++) {
		const float *f = &t->feat[ni[n] * F_COUNT];
		const float *a = &t->act[(ni[n] + lag) * PM_POLICY_ACTS];

		mx[0] += f[F_MAIN_ALONG] / k;
		mx[1] += f[F_MAIN_LEFT] / k;
		my[0] += a[PM_POLICY_ALONG] / k;
		my[1] += a[PM_POLICY_LEFT] / k;
	}
	for (int n = 0; n < k; n++) {
		const float *f = &t->feat[ni[n] * F_COUNT];
		const float *a = &t->act[(ni[n] + lag) * PM_POLICY_ACTS];
		double x[2] = { f[F_MAIN_ALONG] - mx[0], f[F_MAIN_LEFT] -
		    mx[1] }, y[2] = { a[PM_POLICY_ALONG] - my[0],
		    a[PM_POLICY_LEFT] - my[1] };

		cxx[0] += x[0] * x[0] / k;
		cxx[1] += x[0] * x[1] / k;
		cxx[2] += x[1] * x[1] / k;
		for (int r = 0; r < 2; r++)
			for (int c = 0; c < 2; c++)
				cyx[r][c] += y[r] * x[c] / k;
	}
	/* (cxx + ridge)^-1; the features are over their spread already. */
	cxx[0] += PM_POLICY_GAIN_RIDGE;
	cxx[2] += PM_POLICY_GAIN_RIDGE;
	det = cxx[0] * cxx[2] - cxx[1] * cxx[1];
	inv[0] = cxx[2] / det;
	inv[1] = -cxx[1] / det;
	inv[2] = cxx[0] / det;
	for (int r = 0; r < 2; r++) {
		double ga = cyx[r][0] * inv[0] + cyx[r][1] * inv[1];
		double gl = cyx[r][0] * inv[1] + cyx[r][1] * inv[2];

		/* Per unit of the velocity itself, not of its spread. */
		g[2 * r] = fmax(-PM_POLICY_GAIN_MAX, fmin(PM_POLICY_GAIN_MAX,
		    ga * t->scale[F_MAIN_ALONG]));
		g[2 * r + 1] = fmax(-PM_POLICY_GAIN_MAX,
		    fmin(PM_POLICY_GAIN_MAX, gl * t->scale[F_MAIN_LEFT]));
	}
}

/* Every row's gains (fit_gain()), fitted at anchors, held to the next. */
static void
policy_gains(struct pm_policy *t, double rate, size_t valid)
{
	size_t every = (valid + PM_POLICY_GAIN_ANCHORS - 1) /
	    PM_POLICY_GAIN_ANCHORS, pool = (t->rows + PM_POLICY_GAIN_POOL -
	    1) / PM_POLICY_GAIN_POOL, apart = (size_t)lround(
	    PM_POLICY_GAIN_APART * rate), m = 0, lag = (size_t)lround(
	    PM_POLICY_GAIN_LAG * rate);
	double g[4] = { 0 };

	if (every < 1)
		every = 1;
	if (pool < 1)
		pool = 1;
	for (size_t i = 0; i < t->rows; i++) {
		float *a = &t->act[i * PM_POLICY_ACTS];

		if (!row_ok(t, i))
			continue;
		if (m++ % every == 0)
			fit_gain(t, i, pool, apart, lag, g);
		a[PM_POLICY_GAIN_AA] = (float)g[0];
		a[PM_POLICY_GAIN_AL] = (float)g[1];
		a[PM_POLICY_GAIN_LA] = (float)g[2];
		a[PM_POLICY_GAIN_LL] = (float)g[3];
	}
}

int
pm_policy_build(struct pm_behavior *b, const struct pm_pose *main,
    const struct pm_pose *reactor, const unsigned char *skip)
{
	struct pm_policy *t = &b->pol;
	int h = span_rows(b->p.rate);
	int half = (int)lround(PM_POLICY_TEX_SPAN * b->p.rate / 2);
	size_t n = b->n, rows = 0;
	double sum[F_COUNT] = { 0 }, sum2[F_COUNT] = { 0 };
	const double least[F_ROOM_AWAY] = { MIN_SPREAD_LOG,
	    MIN_SPREAD_SPEED / b->p.rate, MIN_SPREAD_SPEED / b->p.rate,
	    MIN_SPREAD_FACE, MIN_SPREAD_FACE,
	    MIN_SPREAD_SPEED / b->p.rate, MIN_SPREAD_SPEED / b->p.rate,
	    MIN_SPREAD_SPEED / b->p.rate, MIN_SPREAD_SPEED / b->p.rate };
	double sw = b->p.stage_w / b->units, sh = b->p.stage_h / b->units;

	t->span = h;
	t->rows = n;
	t->feat = malloc(n * F_COUNT * sizeof *t->feat);
	t->act = malloc(n * PM_POLICY_ACTS * sizeof *t->act);
	if (t->feat == NULL || t->act == NULL)
		return -1;
	for (size_t i = 0; i < n; i++) {
		float *f = &t->feat[i * F_COUNT], *a = &t->act[i *
		    PM_POLICY_ACTS];
		double s[F_COUNT], ux, uy;

		/* A row with no whole state or next step is never chosen. */
		a[PM_POLICY_OK] = 0;
		a[PM_POLICY_GAIN_AA] = a[PM_POLICY_GAIN_AL] =
		    a[PM_POLICY_GAIN_LA] = a[PM_POLICY_GAIN_LL] = 0;
		for (int d = 0; d < F_COUNT; d++)
			f[d] = 0;
		if (i < (size_t)(2 * h) || i + 1 >= n ||
		    !rows_whole(skip, i - (size_t)(2 * h), i + 1))
			continue;
		state_of(&main[i + 1], &main[i + 1 - (size_t)h], &reactor[i],
		    &reactor[i - (size_t)h], &reactor[i - (size_t)(2 * h)], h,
		    s);
		room_of(&main[i + 1], &reactor[i], stage_known(b), sw, sh, s);
		for (int d = 0; d < F_COUNT; d++) {
			f[d] = (float)s[d];
			sum[d] += s[d];
			sum2[d] += s[d] * s[d];
		}
		ux = main[i + 1].x - reactor[i].x;
		uy = main[i + 1].y - reactor[i].y;
		{
			double along, left;

			into_frame(atan2(uy, ux), reactor[i + 1].x -
			    reactor[i].x, reactor[i + 1].y - reactor[i].y,
			    &along, &left);
			a[PM_POLICY_ALONG] = (float)along;
			a[PM_POLICY_LEFT] = (float)left;
		}
		a[PM_POLICY_BEAR] = b->bear_look[i + 1];
		a[PM_POLICY_NLOOK] = b->coh[PM_COH_NLOOK][i + 1];
		a[PM_POLICY_RLOOK] = b->sit[PM_SIT_LOOK][i + 1];
		a[PM_POLICY_DIST] = (float)sqrt(ux * ux + uy * uy);
		a[PM_POLICY_TEX] = (float)look_texture(reactor, skip, n, i + 1,
		    half);
		a[PM_POLICY_OK] = 1;
		rows++;
	}
	/*
	 * Each feature over its spread: a unit is a typical variation; the
	 * walls' room, a log distance too, over the distance's.
	 */
	for (int d = 0; d < F_ROOM_AWAY; d++) {
		double mean = rows > 0 ? sum[d] / (double)rows : 0;
		double var = rows > 0 ? sum2[d] / (double)rows - mean * mean : 0;
		double sd = sqrt(var > 0 ? var : 0);

		t->scale[d] = (float)(1 / (sd > least[d] ? sd : least[d]));
	}
	for (int d = F_ROOM_AWAY; d < F_COUNT; d++)
		t->scale[d] = (float)PM_POLICY_ROOM_WEIGHT * t->scale[F_DIST];
	for (size_t i = 0; i < n; i++)
		for (int d = 0; d < F_COUNT; d++)
			t->feat[i * F_COUNT + d] *= t->scale[d];
	/* Weighed 0 they are never played (a tuner's trial trains anew). */
	if (b->p.policy_answer > 0)
		policy_gains(t, b->p.rate, rows);
	return 0;
}

int
pm_policy_live_init(struct pm_policy_live *l, const struct pm_behavior *b)
{
	l->cap = 2 * span_rows(b->p.rate) + 1;
	l->count = 0;
	l->src = -1;
	l->lx = l->ly = 0;
	l->ox = l->oy = l->next_ox = l->next_oy = 0;
	l->cx = l->cy = l->next_cx = l->next_cy = 0;
	l->be = l->bv = 0;
	l->tex = 0;
	l->tex_keep = exp(-1 / (PM_POLICY_TEX_SPAN * b->p.rate));
	l->sw = b->p.stage_w / b->units;
	l->sh = b->p.stage_h / b->units;
	l->m = malloc((size_t)l->cap * sizeof *l->m);
	l->r = malloc((size_t)l->cap * sizeof *l->r);
	return l->m == NULL || l->r == NULL ? -1 : 0;
}

void
pm_policy_live_free(struct pm_policy_live *l)
{
	free(l->m);
	free(l->r);
}

/* The pose `back` steps before the newest of ring p (or the oldest). */
static const struct pm_pose *
ring_back(const struct pm_policy_live *l, const struct pm_pose *p, long back)
{
	if (back > l->count - 1)
		back = l->count - 1;
	return &p[(l->count - 1 - back) % l->cap];
}

/* Squared distance of row j's state to q, or more than bound. */
static float
row_distance(const float *f, const float *q, float bound)
{
	float d = 0;

	for (int k = 0; k < F_COUNT; k++) {
		float e = f[k] - q[k];

		d += e * e;
		if (d > bound)
			break;
	}
	return d;
}

/*
 * The row to play: the one whose state is nearest q, or the row after
 * the last one played while its state stays within keep times that
 * nearest distance.
 */
static long
choose(const struct pm_policy *t, long last, const float *q, double keep)
{
	const float keep2 = (float)(keep * keep);
	float best = INFINITY, dc = INFINITY;
	long j = -1, c = last >= 0 ? last + 1 : -1;

	if (c >= 0 && (size_t)c < t->rows &&
	    t->act[(size_t)c * PM_POLICY_ACTS + PM_POLICY_OK] != 0) {
		dc = row_distance(&t->feat[(size_t)c * F_COUNT], q, INFINITY);
		best = dc;
		j = c;
	} else
		c = -1;
	for (size_t i = 0; i < t->rows; i++) {
		float d;

		if (t->act[i * PM_POLICY_ACTS + PM_POLICY_OK] == 0)
			continue;
		d = row_distance(&t->feat[i * F_COUNT], q, best);
		if (d < best) {
			best = d;
			j = (long)i;
		}
	}
	if (c >= 0 && dc <= keep2 * best)
		return c;
	return j;
}

/*
 * Inertialization of the step (d_x, d_y) row j gives, r the reactor's
 * last pose, into l->next_ox, next_oy: the offset to add to it.  At a
 * change of source the offset from the last step to this one is kept,
 * then fades with half-life params.policy_inertia,
 * so the new source's motion comes in without a kick in acceleration
 * and without the lag of a blend (a blend of a tenth of a second made
 * every kind sluggish).  A row taken again at once (the take's last,
 * with no row after it) is no change: taken for one at every step, the
 * offset kept the last step for good, and a follower walked off the main
 * character into a corner (panel 4000's set 5500: 0.143 -> 1.472).
 */
static void
inertia(struct pm_policy_live *l, const struct pm_behavior *b, long j,
    const struct pm_pose *r, double d_x, double d_y)
{
	const struct pm_pose *p = ring_back(l, l->r, 1);
	double hl = b->p.policy_inertia, fade;

	l->next_ox = l->next_oy = 0;
	if (hl <= 0 || l->count < 2)
		return;
	if (j != l->src + 1 && j != l->src) {
		l->next_ox = (r->x - p->x) - d_x;
		l->next_oy = (r->y - p->y) - d_y;
	} else {
		fade = exp(-log(2) / (hl * b->p.rate));
		l->next_ox = l->ox * fade;
		l->next_oy = l->oy * fade;
	}
}

/*
 * The look texture to add to the eased look, into l->tex: along one
 * source, the change of its rows' texture, so that the look shakes and
 * turns as its demonstrator's did; at a change of source, none, and
 * what was played fades, so that the new row's texture comes in without
 * a flick.
 */
static void
texture(struct pm_policy_live *l, const struct pm_policy *t, long j)
{
	const float *act = &t->act[(size_t)j * PM_POLICY_ACTS];

	l->tex *= l->tex_keep;
	if (j > 0 && j == l->src + 1)
		l->tex += act[PM_POLICY_TEX] - act[PM_POLICY_TEX -
		    PM_POLICY_ACTS];
}

struct pm_pose
pm_policy_propose(struct pm_policy_live *l, const struct pm_behavior *b,
    const struct pm_pose *m, const struct pm_pose *r, long *src)
{
	const struct pm_policy *t = &b->pol;
	int h = t->span;
	double s[F_COUNT], dx, dy, a, want, turn, step, along, dist, ease;
	double base, off, dva, dvl, left, ca, cl;
	float q[F_COUNT];
	const float *act;
	struct pm_pose out = *r;
	long j;

	/* m is this step's, not in the ring yet; r is the ring's newest. */
	state_of(m, ring_back(l, l->m, h - 1), r, ring_back(l, l->r, h),
	    ring_back(l, l->r, 2 * h), h, s);
	room_of(m, r, stage_known(b), l->sw, l->sh, s);
	for (int d = 0; d < F_COUNT; d++)
		q[d] = (float)(s[d] * t->scale[d]);
	j = choose(t, l->src, q, b->p.policy_keep);
	*src = j;
	if (j < 0)
		return out;
	act = &t->act[(size_t)j * PM_POLICY_ACTS];
	/*
	 * The row's step, turned from its frame into the live one, and
	 * drawn to the distance the row kept.  Nothing is blended at a
	 * change of source: blending a tenth of a second made every kind
	 * sluggish (panel 2000's first 8 sets: 1.77 against 1.45).
	 */
	a = atan2(m->y - r->y, m->x - r->x);
	dist = hypot(m->y - r->y, m->x - r->x);
	/*
	 * The step answers how much faster the live main character comes
	 * than the row's did, as the demonstration answered it around the
	 * row (policy_gains()).
	 */
	dva = s[F_MAIN_ALONG] - t->feat[(size_t)j * F_COUNT + F_MAIN_ALONG] /
	    t->scale[F_MAIN_ALONG];
	dvl = s[F_MAIN_LEFT] - t->feat[(size_t)j * F_COUNT + F_MAIN_LEFT] /
	    t->scale[F_MAIN_LEFT];
	ca = b->p.policy_answer * (act[PM_POLICY_GAIN_AA] * dva +
	    act[PM_POLICY_GAIN_AL] * dvl);
	cl = b->p.policy_answer * (act[PM_POLICY_GAIN_LA] * dva +
	    act[PM_POLICY_GAIN_LL] * dvl);
	{
		double e = 1 - exp(-1 / (PM_POLICY_GAIN_EASE * b->p.rate));

		/* Eased in the world: the frame turns with the bearing. */
		l->next_cx = l->cx + e * (cos(a) * ca - sin(a) * cl - l->cx);
		l->next_cy = l->cy + e * (sin(a) * ca + cos(a) * cl - l->cy);
		into_frame(a, l->next_cx, l->next_cy, &ca, &cl);
	}
	along = act[PM_POLICY_ALONG] + ca + b->p.policy_pull / b->p.rate *
	    (dist - act[PM_POLICY_DIST]) * PM_POLICY_NEAR / (PM_POLICY_NEAR +
	    dist);
	left = act[PM_POLICY_LEFT] + cl;
	dx = cos(a) * along - sin(a) * left;
	dy = sin(a) * along + cos(a) * left;
	/* The look below goes by the row's own step, not the eased one. */
	inertia(l, b, j, r, dx, dy);
	out.x = r->x + dx + l->next_ox;
	out.y = r->y + dy + l->next_oy;
	step = sqrt(dx * dx + dy * dy);

	/*
	 * The look as the demonstration held it, turning no faster.  Held
	 * towards the main character, the row's offset from that bearing
	 * is eased and put on the live bearing, filtered: easing the whole look made
	 * it lag a bearing that turns (a close follower's; panel 2000's
	 * first 12 sets 1.271 eased whole, 1.221 the offset alone, follower
	 * 0.138, 0.115).  Along the walk or the main's look, the whole look
	 * is eased: the step's heading shakes with the demonstrator's
	 * tremor (the circler's look jitter 10 times its puppeteer's with
	 * the offset alone eased).
	 */
	if (b->look_mode == PM_LOOK_BEARING) {
		base = atan2(m->y - out.y, m->x - out.x);
		if (l->lx == 0 && l->ly == 0) {
			l->be = base;
			l->bv = 0;
		} else {
			double pred = l->be + l->bv, e = pm_wrap(base - pred);

			l->be = pm_wrap(pred + PM_POLICY_BEAR_GAIN * e);
			l->bv += PM_POLICY_TURN_GAIN * e;
		}
		base = l->be;
		/* The texture is played beside the ease, not through it. */
		off = act[PM_POLICY_BEAR] - act[PM_POLICY_TEX];
		texture(l, t, j);
	} else {
		base = 0;
		off = step > b->still_step ? atan2(dy, dx) +
		    act[PM_POLICY_NLOOK] : m->dir + act[PM_POLICY_RLOOK];
	}
	/*
	 * Eased: each source's look is its own, and a change of source
	 * turned the look by a flick (look jitter 1.2-3.1 times the
	 * puppeteers' on the selection paths; 0.3-1.2 eased).
	 */
	ease = l->lx == 0 && l->ly == 0 ? 1 :
	    1 - exp(-1 / ((b->look_mode == PM_LOOK_BEARING ?
	    PM_POLICY_LOOK_EASE : PM_POLICY_WALK_EASE) * b->p.rate));
	l->lx += ease * (cos(off) - l->lx);
	l->ly += ease * (sin(off) - l->ly);
	if (l->lx * l->lx + l->ly * l->ly > 1e-12)
		off = atan2(l->ly, l->lx);
	want = base + off + l->tex;
	turn = pm_wrap(want - r->dir);
	if (turn > b->turn_step)
		turn = b->turn_step;
	else if (turn < -b->turn_step)
		turn = -b->turn_step;
	out.dir = pm_wrap(r->dir + turn);
	return out;
}

void
pm_policy_commit(struct pm_policy_live *l, const struct pm_pose *m,
    const struct pm_pose *r, long src)
{
	long slot = l->count % l->cap;

	l->m[slot] = *m;
	l->r[slot] = *r;
	l->count++;
	l->src = src;
	l->ox = l->next_ox;
	l->oy = l->next_oy;
	l->cx = l->next_cx;
	l->cy = l->next_cy;
}
