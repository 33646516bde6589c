/* SPDX-License-Identifier: ISC */
/*
 * test-transitions.c - how the reactor moves from one stretch of the
 * training to another: a jump's offset blended out over a half-life
 * (inertialization), a minimum stretch, no jumps to a row next to the
 * current one, a cost for leaving a stretch; and, so the reactor does not
 * trail, catching up with a target it is behind, and the look averaged
 * apart from the trajectory.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "engine/internal.h"
#include "puppeteer.h"

#define RATE 40.0

static struct pup_demo *
run_new(enum puppeteer_kind kind, size_t nt, size_t ni)
{
	static const uint64_t seeds[3] = { 71, 72, 73 };
	struct pup_demo *d = pup_demo_new(kind, nt, ni, RATE, seeds);

	assert_non_null(d);
	return d;
}

/* Parameters with every transition mechanism off but the one tested. */
static void
params_plain_transitions(struct pm_params *p)
{
	pm_params_default(p);
	p->blend_halflife = 0;
	p->min_stretch = 0;
	p->near_jump = 0;
	p->leave_cost = 0;
	p->stand_hold = 0;
	p->jump_ahead = 0;
}

/* Drive behaviour-to-be p along r's new path: sources and poses out. */
static void
drive(const struct pup_demo *r, const struct pm_params *p, long *src,
    struct pm_pose *out)
{
	struct pm_behavior *b;
	struct pm_synth *s;

	assert_int_equal(pm_behavior_new(&b, r->tm, r->tr, r->nt, p), PM_OK);
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	for (size_t i = 0; i < r->ni; i++) {
		struct pm_step_info info;

		pm_synth_step(s, &r->im[i], &out[i], &info);
		src[i] = info.source;
	}
	pm_synth_free(s);
	pm_behavior_free(b);
}

/* The same on the puppeteers' stage, as the program plays it. */
static void
drive_on_stage(const struct pup_demo *r, const struct pm_params *p,
    struct pm_pose *out)
{
	struct pm_behavior *b;
	struct pm_cast *c;

	assert_int_equal(pm_behavior_new(&b, r->tm, r->tr, r->nt, p), PM_OK);
	assert_int_equal(pm_cast_new(&c, 1, PUP_STAGE_W, PUP_STAGE_H, 0),
	    PM_OK);
	assert_int_equal(pm_cast_add(c, b, NULL), PM_OK);
	for (size_t i = 0; i < r->ni; i++)
		pm_cast_step(c, &r->im[i], &out[i], NULL);
	pm_cast_free(c);
	pm_behavior_free(b);
}

/* Behaviours-to-be a and b react to r's new path the same, bit for bit. */
static void
assert_same_reaction(const struct pup_demo *r, const struct pm_params *a,
    const struct pm_params *b)
{
	struct pm_pose *out[2];
	long *src = malloc(r->ni * sizeof *src);

	for (int q = 0; q < 2; q++) {
		out[q] = malloc(r->ni * sizeof *out[q]);
		drive(r, q ? b : a, src, out[q]);
	}
	assert_memory_equal(out[0], out[1], r->ni * sizeof *out[0]);
	free(out[0]);
	free(out[1]);
	free(src);
}

/* Steps over stretches: how long a stretch plays on average. */
static double
mean_stretch(const long *src, size_t n)
{
	size_t stretches = 1;

	for (size_t i = 2; i < n; i++)
		stretches += src[i] != src[i - 1] + 1;
	return (double)(n - 1) / (double)stretches;
}

/*
 * Inertialization on one value: a jump from 10 to 0 goes on at 10, then
 * the offset halves every half-life; without a half-life the value jumps.
 */
static void
test_blend_halves_every_halflife(void **state)
{
	double keep = exp(-log(2) / (0.1 * RATE));	/* 4 steps */
	struct pm_blend bl = { 0 }, none = { 0 };
	double out;

	(void)state;
	for (int i = 0; i < 5; i++)
		assert_true(pm_blend(&bl, 10, 0, keep, 0) == 10);
	out = pm_blend(&bl, 0, 1, keep, 0);
	assert_true(fabs(out - 10) < 1e-12);
	for (int i = 1; i <= 8; i++) {
		out = pm_blend(&bl, 0, 0, keep, 0);
		if (i == 4)
			assert_true(fabs(out - 5) < 1e-9);
	}
	assert_true(fabs(out - 2.5) < 1e-9);

	/* A second jump before the first has faded adds to what is left. */
	out = pm_blend(&bl, 4, 1, keep, 0);
	assert_true(fabs(out - 2.5 * keep) < 1e-9);

	/* Off: the value is taken as it comes. */
	pm_blend(&none, 10, 0, 0, 0);
	assert_true(pm_blend(&none, 0, 1, 0, 0) == 0);
}

/*
 * A speed blended out of a jump from a slow stretch into a fast one that
 * then slows stays at 0 or above: the plain blend goes below 0 there.
 */
static void
test_blend_speed_not_below_zero(void **state)
{
	double keep = exp(-log(2) / (0.1 * RATE));
	struct pm_blend plain = { 0 }, speed = { 0 };
	int below = 0;

	(void)state;
	pm_blend(&plain, 0.1, 0, keep, 0);
	pm_blend_speed(&speed, 0.1, 0, keep);
	assert_true(fabs(pm_blend(&plain, 2, 1, keep, 0) - 0.1) < 1e-12);
	assert_true(fabs(pm_blend_speed(&speed, 2, 1, keep) - 0.1) < 1e-12);
	for (int i = 0; i < 20; i++) {
		double p = pm_blend(&plain, 0.2, 0, keep, 0);
		double v = pm_blend_speed(&speed, 0.2, 0, keep);

		below += p < 0;
		assert_true(v >= 0);
		assert_true(fabs(v - (p > 0 ? p : 0)) < 1e-12);
	}
	assert_true(below > 0);
}

/* An angle blends the short way round, through pi, not through 0. */
static void
test_blend_angle_wraps(void **state)
{
	double keep = exp(-log(2) / (0.1 * RATE));
	struct pm_blend bl = { 0 };
	double out;

	(void)state;
	pm_blend(&bl, 3.1, 0, keep, 1);
	out = pm_blend(&bl, -3.1, 1, keep, 1);
	assert_true(fabs(pm_wrap(out - 3.1)) < 1e-9);
	for (int i = 0; i < 20; i++) {
		out = pm_blend(&bl, -3.1, 0, keep, 1);
		/* Always within the short arc between 3.1 and -3.1. */
		assert_true(fabs(out) > 3.09);
	}
	assert_true(fabs(pm_wrap(out + 3.1)) < 0.01);
}

/*
 * A whole run, no averaging: with the blend, the path does not kink where
 * the source jumps.  The position changes by a step at a time either way;
 * what the blend removes is the sudden change of the step.
 */
static void
test_jumps_do_not_kink_the_path(void **state)
{
	struct pup_demo *r = run_new(PUP_LOVER, 60 * 40, 60 * 40);
	struct pm_pose *out = malloc(r->ni * sizeof *out);
	long *src = malloc(r->ni * sizeof *src);
	struct pm_params p;
	double kink[2];

	(void)state;
	for (int q = 0; q < 2; q++) {
		double sum = 0;
		long jumps = 0;

		params_plain_transitions(&p);
		p.smooth = 1;
		p.detail_gain = 0;
		p.blend_halflife = q ? 0.1 : 0;
		drive(r, &p, src, out);
		for (size_t i = 3; i < r->ni; i++) {
			if (src[i] == src[i - 1] + 1)
				continue;
			sum += hypot(out[i].x - 2 * out[i - 1].x + out[i - 2].x,
			    out[i].y - 2 * out[i - 1].y + out[i - 2].y);
			jumps++;
		}
		assert_true(jumps > 100);
		kink[q] = sum / (double)jumps;
	}
	print_message("change of step at a jump: %.4f units unblended, %.4f "
	    "blended\n", kink[0], kink[1]);
	assert_true(kink[1] < 0.5 * kink[0]);
	free(out);
	free(src);
	pup_demo_free(r);
}

/* A jump: neither the next row nor the last one held. */
static int
is_jump(const long *src, size_t i)
{
	return src[i] != src[i - 1] + 1 && src[i] != src[i - 1];
}

/*
 * Minimum stretch: every stretch plays at least min_stretch (holding its
 * row now and then), but one that runs into the end of the training;
 * without it, many are shorter.
 */
static void
test_min_stretch(void **state)
{
	struct pup_demo *r = run_new(PUP_BULLY, 60 * 40, 60 * 40);
	struct pm_pose *out = malloc(r->ni * sizeof *out);
	long *src = malloc(r->ni * sizeof *src);
	struct pm_params p;
	long min_rows = 10, shorter[2] = { 0, 0 };

	(void)state;
	for (int q = 0; q < 2; q++) {
		long run = 1;

		params_plain_transitions(&p);
		p.min_stretch = q ? (double)min_rows / RATE : 0;
		drive(r, &p, src, out);
		for (size_t i = 2; i < r->ni; i++) {
			if (!is_jump(src, i)) {
				run++;
				continue;
			}
			if (run < min_rows && src[i - 1] != (long)r->nt - 1)
				shorter[q]++;
			run = 1;
		}
	}
	print_message("stretches shorter than %ld steps: %ld without, %ld "
	    "with min_stretch\n", min_rows, shorter[0], shorter[1]);
	assert_true(shorter[0] > 100);
	assert_int_equal(shorter[1], 0);
	free(out);
	free(src);
	pup_demo_free(r);
}

/*
 * near_jump: no jump lands within near_jump of where the stretch would
 * have gone next (a choice that close plays on, or while the main
 * character stands holds the last row); without it, many do.
 */
static void
test_no_jump_next_door(void **state)
{
	struct pup_demo *r = run_new(PUP_CIRCLER, 60 * 40, 60 * 40);
	struct pm_pose *out = malloc(r->ni * sizeof *out);
	long *src = malloc(r->ni * sizeof *src);
	struct pm_params p;
	long near = 20, close[2] = { 0, 0 };

	(void)state;
	for (int q = 0; q < 2; q++) {
		params_plain_transitions(&p);
		p.near_jump = q ? (double)near / RATE : 0;
		drive(r, &p, src, out);
		for (size_t i = 2; i < r->ni; i++) {
			long next = src[i - 1] + 1;

			/* At the training's end there is no next row. */
			if (is_jump(src, i) && labs(src[i] - next) <= near &&
			    next < (long)r->nt)
				close[q]++;
		}
	}
	print_message("jumps to within %ld rows: %ld without, %ld with "
	    "near_jump\n", near, close[0], close[1]);
	assert_true(close[0] > 100);
	assert_int_equal(close[1], 0);
	free(out);
	free(src);
	pup_demo_free(r);
}

/*
 * A history that replays training rows from .. from + len - 1 exactly, as
 * if the reactor had been the demonstrator there.
 */
static void
history_of_rows(const struct pup_demo *r, const struct pm_behavior *b,
    struct pm_history *h, long from, int len)
{
	struct pm_track tm = { .frame_keep = b->frame_keep }, tr = { 0 };

	h->count = 0;
	/* From row 0, so speeds, turns and the main's frame are the
	   training's. */
	for (long i = 0; i < from + len; i++) {
		struct pm_frame f;
		int slot = (int)(h->count % h->cap);
		/* In the behaviour's units, as the synthesiser sees them. */
		struct pm_pose m = pm_pose_scaled(&r->tm[i], 1 / b->units);
		struct pm_pose q = pm_pose_scaled(&r->tr[i], 1 / b->units);

		pm_frame_compute(&f, &m, &q, &tm, &tr, b->still_step);
		pm_situation_vector(&f, b->p.near_scale, h->sit[slot]);
		pm_coherence_vector(&f, h->coh[slot]);
		h->src[slot] = i;
		h->count++;
	}
}

/*
 * The cost of leaving: a stretch whose continuation matches as well as
 * the search's choice plays on; one the situation has left behind is
 * left whatever the cost (below 1), but not before min_stretch, and a
 * stretch at the end of the training is always left.
 */
static void
test_leave_cost(void **state)
{
	struct pup_demo *r = run_new(PUP_FOLLOWER, 60 * 40, 10);
	struct pm_behavior *b;
	struct pm_params p;
	struct pm_history h;
	int len = 40;
	long here = 1000 + len - 1, far = 2000;
	double dc, dj;

	(void)state;
	params_plain_transitions(&p);
	p.leave_cost = 0.5;
	assert_int_equal(pm_behavior_new(&b, r->tm, r->tr, r->nt, &p), PM_OK);
	h.cap = len + 1;
	h.sit = malloc((size_t)h.cap * sizeof *h.sit);
	h.coh = malloc((size_t)h.cap * sizeof *h.coh);
	h.src = malloc((size_t)h.cap * sizeof *h.src);

	/* Live is rows 1000..1039: the stretch there matches exactly. */
	history_of_rows(r, b, &h, 1000, len);
	dc = pm_situation_score(b, &h, len, here);
	dj = pm_situation_score(b, &h, len, far);
	print_message("situation: continuation %.4f, elsewhere %.4f\n", dc, dj);
	assert_true(dc < 1e-6 && dj > 0.1);
	assert_int_equal(pm_play_on(b, &h, len, far, here, 100, 0), here);
	assert_int_equal(pm_play_on(b, &h, len, far, here, 100, 1), here);

	/* The reactor is now where row far's window is; the stretch is not. */
	history_of_rows(r, b, &h, far - len + 1, len);
	assert_int_equal(pm_play_on(b, &h, len, far, here, 100, 0), far);
	assert_int_equal(pm_play_on(b, &h, len, far, here, 100, 1), far);
	b->p.leave_cost = 1;
	assert_int_equal(pm_play_on(b, &h, len, far, here, 100, 0), here);
	b->p.leave_cost = 0.5;

	/* Not before the stretch has played min_stretch. */
	b->min_rows = 10;
	assert_int_equal(pm_play_on(b, &h, len, far, here, 9, 0), here);
	assert_int_equal(pm_play_on(b, &h, len, far, here, 10, 0), far);

	/* Nor to within near_jump of the continuation, ahead or behind. */
	b->min_rows = 0;
	b->near_rows = 20;
	assert_int_equal(pm_play_on(b, &h, len, far, far - 20, 100, 0),
	    far - 20);
	assert_int_equal(pm_play_on(b, &h, len, far, far + 20, 100, 0),
	    far + 20);
	assert_int_equal(pm_play_on(b, &h, len, far, far - 21, 100, 0), far);

	/*
	 * While the main character stands, a reactor that holds through
	 * stands holds the last target (the window before the
	 * continuation's), whatever the metrics chose, close by or far.
	 */
	b->stand_hold = 1;
	h.sit[pm_history_slot(&h, 0)][PM_SIT_SPEED_M] = 0;
	assert_int_equal(pm_play_on(b, &h, len, far, far + 20, 100, 0),
	    far + 19);
	assert_int_equal(pm_play_on(b, &h, len, far, far - 20, 100, 0),
	    far - 21);
	assert_int_equal(pm_play_on(b, &h, len, far + 300, far, 100, 1),
	    far - 1);
	b->near_rows = 0;
	b->min_rows = 10;
	assert_int_equal(pm_play_on(b, &h, len, far - 1, far, 0, 0), far - 1);
	assert_int_equal(pm_play_on(b, &h, len, far - 2, far, 0, 0), far - 1);
	/* One that does not hold plays the stretch on (min_stretch). */
	b->stand_hold = 0;
	assert_int_equal(pm_play_on(b, &h, len, far - 2, far, 0, 0), far);

	/* With the paper's settings the metric's choice always stands. */
	{
		struct pm_behavior *bp;
		struct pm_params pp;
		const long js[] = { far - 2, far - 1, far, far + 1, far + 30 };

		pm_params_paper(&pp);
		assert_int_equal(pm_behavior_new(&bp, r->tm, r->tr, r->nt,
		    &pp), PM_OK);
		for (int st = 0; st < 2; st++) {
			h.sit[pm_history_slot(&h, 0)][PM_SIT_SPEED_M] =
			    st ? 0 : 1;
			for (size_t q = 0; q < sizeof js / sizeof js[0]; q++)
				for (long run = 0; run < 20; run += 7)
					assert_int_equal(pm_play_on(bp, &h, len,
					    js[q], far, run, st), js[q]);
		}
		pm_behavior_free(bp);
	}

	/* No stretch to play on: at the end of the training, or at the start. */
	assert_int_equal(pm_play_on(b, &h, len, far, (long)r->nt - 1, 0, 0),
	    far);
	assert_int_equal(pm_play_on(b, &h, len, far, -1, 0, 0), far);
	free(h.sit);
	free(h.coh);
	free(h.src);
	pm_behavior_free(b);
	pup_demo_free(r);
}

/* The cost makes stretches longer, the more the higher. */
static void
test_leave_cost_lengthens_stretches(void **state)
{
	struct pup_demo *r = run_new(PUP_LOVER, 60 * 40, 60 * 40);
	struct pm_pose *out = malloc(r->ni * sizeof *out);
	long *src = malloc(r->ni * sizeof *src);
	const double cost[3] = { 0, 0.2, 0.5 };
	double len[3];
	struct pm_params p;

	(void)state;
	for (int q = 0; q < 3; q++) {
		params_plain_transitions(&p);
		p.leave_cost = cost[q];
		drive(r, &p, src, out);
		len[q] = mean_stretch(src, r->ni);
	}
	print_message("mean stretch: %.2f, %.2f, %.2f steps with leave_cost "
	    "0, 0.2, 0.5\n", len[0], len[1], len[2]);
	assert_true(len[1] > 1.5 * len[0]);
	assert_true(len[2] > len[1]);
	free(out);
	free(src);
	pup_demo_free(r);
}

/* Median distance of poses r to the main character's m, after 2 s. */
static double
median_distance(const struct pm_pose *m, const struct pm_pose *r, size_t n)
{
	size_t k = 0, from = 80;
	double *d = malloc((n - from) * sizeof *d), med;

	for (size_t i = from; i < n; i++) {
		double x = hypot(r[i].x - m[i].x, r[i].y - m[i].y);
		size_t j = k++;

		/* Insertion sort: a few thousand values. */
		while (j > 0 && d[j - 1] > x) {
			d[j] = d[j - 1];
			j--;
		}
		d[j] = x;
	}
	med = d[k / 2];
	free(d);
	return med;
}

/*
 * catch_up: a follower that moves at its target's speed trails for ever
 * once behind; speeding up by how far behind it is, it keeps nearer the
 * distance its puppeteer keeps (about half as far off).
 */
static void
test_catch_up(void **state)
{
	struct pup_demo *r = run_new(PUP_FOLLOWER, 60 * 40, 60 * 40);
	struct pm_pose *out = malloc(r->ni * sizeof *out);
	struct pm_pose *pup = malloc(r->ni * sizeof *pup);
	long *src = malloc(r->ni * sizeof *src);
	struct pm_params p;
	double want, off[2];

	(void)state;
	puppeteer_react(PUP_FOLLOWER, r->im, r->ni, RATE, NULL, 74, pup);
	want = median_distance(r->im, pup, r->ni);
	for (int q = 0; q < 2; q++) {
		pm_params_default(&p);
		p.catch_up = q ? 4 : 0;
		/* Targets on the frame alone: catch_up is what is measured. */
		p.frame_follow = 1;
		drive(r, &p, src, out);
		off[q] = median_distance(r->im, out, r->ni) - want;
	}
	print_message("median distance over the puppeteer's %.2f: %+.2f "
	    "without catch_up, %+.2f with\n", want, off[0], off[1]);
	assert_true(off[0] > 0.3);
	assert_true(fabs(off[1]) < 0.65 * off[0]);
	free(out);
	free(pup);
	free(src);
	pup_demo_free(r);
}

/* Mean over steps after 2 s of how far r's distance to m is from x's. */
static double
distance_error(const struct pm_pose *m, const struct pm_pose *r,
    const struct pm_pose *x, size_t n)
{
	double sum = 0;

	for (size_t i = 80; i < n; i++)
		sum += fabs(hypot(r[i].x - m[i].x, r[i].y - m[i].y) -
		    hypot(x[i].x - m[i].x, x[i].y - m[i].y));
	return sum / (double)(n - 80);
}

/*
 * live_pace: a follower's row speed was its demonstrator's, for the
 * demonstration's main character; going at the pace its place moves
 * now, it keeps nearer its puppeteer's distance, step by step, on a new
 * path.  A target that does not turn with the main character's frame
 * (frame_follow 0) is not paced so: the same reaction, bit for bit.
 */
static void
test_live_pace(void **state)
{
	struct pup_demo *r = run_new(PUP_FOLLOWER, 60 * 40, 60 * 40);
	struct pm_pose *out[2], *pup = malloc(r->ni * sizeof *pup);
	long *src = malloc(r->ni * sizeof *src);
	struct pm_params p, p2;
	double err[2], off[2], want;

	(void)state;
	puppeteer_react(PUP_FOLLOWER, r->im, r->ni, RATE, NULL, 74, pup);
	want = median_distance(r->im, pup, r->ni);
	for (int q = 0; q < 2; q++) {
		out[q] = malloc(r->ni * sizeof *out[q]);
		pm_params_default(&p);
		p.live_pace = q ? 20 : 0;
		drive(r, &p, src, out[q]);
		err[q] = distance_error(r->im, out[q], pup, r->ni);
		off[q] = median_distance(r->im, out[q], r->ni) - want;
	}
	print_message("distance off the puppeteer's, step by step: %.3f "
	    "without live_pace, %.3f with; median %+.2f, %+.2f\n", err[0],
	    err[1], off[0], off[1]);
	assert_true(err[1] < 0.9 * err[0]);
	assert_true(fabs(off[1]) < fabs(off[0]));
	pm_params_default(&p);
	p.frame_follow = 0;
	p.live_pace = 0;
	p2 = p;
	p2.live_pace = 20;
	assert_same_reaction(r, &p, &p2);
	free(out[0]);
	free(out[1]);
	free(pup);
	free(src);
	pup_demo_free(r);
}

/* Mean angular speed of r round the main character m after 2 s, rad/s. */
static double
orbit_rate(const struct pm_pose *m, const struct pm_pose *r, size_t n)
{
	double sum = 0;

	for (size_t i = 81; i < n; i++)
		sum += pm_wrap(atan2(r[i].y - m[i].y, r[i].x - m[i].x) -
		    atan2(r[i - 1].y - m[i - 1].y, r[i - 1].x - m[i - 1].x));
	return sum * RATE / (double)(n - 81);
}

/*
 * jump_ahead: the situation matches where the reactor has been, behind
 * its target, so each jump of a circler took back the lead its target
 * had and it went round slower than its puppeteer; entering the new
 * stretch where the target goes on from the last keeps it.  On the
 * stage, over eight demonstrations and new paths (one alone can go
 * either way).  A target on the main character's frame (frame_follow 1)
 * is left as it was, bit for bit.
 */
static void
test_jump_ahead(void **state)
{
	double orbit[2] = { 0, 0 }, want = 0;
	int sets = 8;

	(void)state;
	for (int k = 0; k < sets; k++) {
		const uint64_t seeds[3] = { 300 + 10 * k, 301 + 10 * k,
		    777 + k };
		struct pup_demo *r = pup_demo_new(PUP_CIRCLER, 60 * 40,
		    90 * 40, RATE, seeds);
		struct pm_pose *out = malloc(r->ni * sizeof *out);
		struct pm_pose *pup = malloc(r->ni * sizeof *pup);
		struct pm_params p;

		puppeteer_react(PUP_CIRCLER, r->im, r->ni, RATE, NULL,
		    900 + k, pup);
		want += orbit_rate(r->im, pup, r->ni) / sets;
		for (int q = 0; q < 2; q++) {
			pm_params_default(&p);
			p.jump_ahead = q ? 0.1 : 0;
			drive_on_stage(r, &p, out);
			orbit[q] += orbit_rate(r->im, out, r->ni) / sets;
		}
		free(out);
		free(pup);
		pup_demo_free(r);
	}
	print_message("orbit %.3f rad/s without jump_ahead, %.3f with; the "
	    "puppeteers %.3f\n", orbit[0], orbit[1], want);
	assert_true(orbit[1] > orbit[0] + 0.02);
	assert_true(fabs(orbit[1] - want) < fabs(orbit[0] - want));
}

/* With targets on the main character's frame, jump_ahead is not used. */
static void
test_jump_ahead_not_on_the_frame(void **state)
{
	struct pup_demo *r = run_new(PUP_CIRCLER, 60 * 40, 60 * 40);
	struct pm_params p, p2;

	(void)state;
	pm_params_default(&p);
	p.frame_follow = 1;
	p.jump_ahead = 0;
	p2 = p;
	p2.jump_ahead = 0.1;
	assert_same_reaction(r, &p, &p2);
	pup_demo_free(r);
}

/* Mean change of the change of look per step. */
static double
look_jitter(const struct pm_pose *r, size_t n)
{
	double sum = 0;

	for (size_t i = 2; i < n; i++)
		sum += fabs(pm_wrap(r[i].dir - r[i - 1].dir) -
		    pm_wrap(r[i - 1].dir - r[i - 2].dir));
	return sum / (double)(n - 2);
}

/* look_smooth averages the wanted look, whatever smooth does. */
static void
test_look_smooth(void **state)
{
	struct pup_demo *r = run_new(PUP_CIRCLER, 60 * 40, 60 * 40);
	struct pm_pose *out = malloc(r->ni * sizeof *out);
	long *src = malloc(r->ni * sizeof *src);
	struct pm_params p;
	double jit[2];

	(void)state;
	for (int q = 0; q < 2; q++) {
		pm_params_default(&p);
		p.smooth = 1;
		p.look_lag = 0;
		p.look_smooth = q ? 5 : 1;
		drive(r, &p, src, out);
		jit[q] = look_jitter(out, r->ni);
	}
	print_message("look jitter %.4f rad a step with look_smooth 1, %.4f "
	    "with 5\n", jit[0], jit[1]);
	assert_true(jit[1] < 0.7 * jit[0]);
	free(out);
	free(src);
	pup_demo_free(r);
}

/* The defaults play stretches on; the paper's settings have none of it. */
static void
test_defaults_and_paper(void **state)
{
	struct pup_demo *r = run_new(PUP_FRIEND, 60 * 40, 60 * 40);
	struct pm_pose *out = malloc(r->ni * sizeof *out);
	long *src = malloc(r->ni * sizeof *src);
	struct pm_behavior *b;
	struct pm_params p;
	double def, paper;

	(void)state;
	pm_params_paper(&p);
	assert_true(p.blend_halflife == 0 && p.min_stretch == 0 &&
	    p.near_jump == 0 && p.leave_cost == 0 && p.catch_up == 0 &&
	    p.look_smooth == p.smooth);
	assert_int_equal(pm_behavior_new(&b, r->tm, r->tr, r->nt, &p), PM_OK);
	assert_true(b->blend_keep == 0 && b->min_rows == 0 &&
	    b->near_rows == 0);
	pm_behavior_free(b);
	drive(r, &p, src, out);
	paper = mean_stretch(src, r->ni);
	pm_params_default(&p);
	drive(r, &p, src, out);
	def = mean_stretch(src, r->ni);
	print_message("mean stretch: %.2f steps with the paper's settings, "
	    "%.2f with the defaults\n", paper, def);
	assert_true(def > 8 && def > 2 * paper);

	/* Out of range is refused. */
	p.blend_halflife = -0.1;
	assert_int_equal(pm_params_check(&p), PM_ERR_PARAM);
	pm_params_default(&p);
	p.leave_cost = NAN;
	assert_int_equal(pm_params_check(&p), PM_ERR_PARAM);
	free(out);
	free(src);
	pup_demo_free(r);
}

/*
 * stand_hold: a reactor holds while the main character stands only if
 * its demonstrator stood then too: the follower's stands, the circler's
 * goes on round.  A demonstration without such stands holds; 0 never.
 */
static void
test_stand_hold_as_demonstrated(void **state)
{
	static const struct {
		enum puppeteer_kind kind;
		int holds;
	} want[] = {
		{ PUP_FOLLOWER, 1 }, { PUP_CIRCLER, 0 }, { PUP_FRIEND, 0 },
	};
	struct pm_params p;
	struct pm_behavior *b;
	struct pm_pose *m, *r;

	(void)state;
	for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
		struct pup_demo *d = run_new(want[i].kind, 60 * 40, 10);

		pm_params_default(&p);
		assert_true(p.stand_hold > 0);

		assert_int_equal(pm_behavior_new(&b, d->tm, d->tr, d->nt, &p),
		    PM_OK);
		if (b->stand_hold != want[i].holds)
			fail_msg("%s: stand_hold %d", puppeteer_name(want[i].kind),
			    b->stand_hold);
		pm_behavior_free(b);
		p.stand_hold = 0;
		assert_int_equal(pm_behavior_new(&b, d->tm, d->tr, d->nt, &p),
		    PM_OK);
		assert_int_equal(b->stand_hold, 0);
		pm_behavior_free(b);
		pup_demo_free(d);
	}
	pm_params_default(&p);
	/* Walking all the way: no stand to go by, so it holds. */
	m = malloc(400 * sizeof *m);
	r = malloc(400 * sizeof *r);
	assert_non_null(m);
	assert_non_null(r);
	for (int i = 0; i < 400; i++) {
		m[i] = (struct pm_pose){ i * 0.25, 0, 0 };
		r[i] = (struct pm_pose){ i * 0.25 - 5, 2, 0 };
	}
	assert_int_equal(pm_behavior_new(&b, m, r, 400, &p), PM_OK);
	assert_int_equal(b->stand_hold, 1);
	pm_behavior_free(b);
	free(m);
	free(r);
}

/*
 * A slow hand's follower (puppeteer style 1) is still arriving in the
 * user's short stands of 0.5-1.3 s, so a demonstration with only those
 * reads as one that moves on, and pm_behavior_stand_hold() says its
 * longest stand was short.  One stand of 5 s shows it coming to rest: it
 * holds, and stands still through a 10 s stand of a new user (its
 * puppeteer trembles at 0.5 units/s there).  A circler shown the same
 * stand still goes on round (away from the walls: one pressed against a
 * wall stops, as it cannot slip round it).
 */
static void
stand_through(enum puppeteer_kind kind, size_t stand, int *holds,
    double *longest, double *speed)
{
	enum { NT = 60 * 40, NW = 20 * 40, NI = 30 * 40 };
	struct pm_pose *tm = malloc(NT * sizeof *tm);
	struct pm_pose *tr = malloc(NT * sizeof *tr);
	struct pm_pose *im = malloc(NI * sizeof *im);
	struct pm_pose r, last = { 0, 0, 0 };
	struct pm_behavior *b;
	struct pm_cast *c;

	assert_non_null(tm);
	assert_non_null(tr);
	assert_non_null(im);
	path_wander(tm, NT, RATE, PUP_STAGE_W, PUP_STAGE_H, 703);
	path_stand(tm, NT, NT / 2, stand);
	assert_int_equal(puppeteer_set_style(1), 0);
	puppeteer_react(kind, tm, NT, RATE, NULL, 60 * 703 + kind, tr);
	assert_int_equal(puppeteer_set_style(0), 0);
	/* This user stands mid-stage, 29 units from the nearest wall. */
	path_wander(im, NI, RATE, PUP_STAGE_W, PUP_STAGE_H, 727);
	path_stand(im, NI, NW, NI);
	assert_int_equal(pm_behavior_new(&b, tm, tr, NT, NULL), PM_OK);
	*holds = pm_behavior_stand_hold(b, longest);
	assert_int_equal(*holds, pm_behavior_stand_hold(b, NULL));
	assert_int_equal(pm_cast_new(&c, 1, PUP_STAGE_W, PUP_STAGE_H, 0),
	    PM_OK);
	assert_int_equal(pm_cast_add(c, b, NULL), PM_OK);
	*speed = 0;
	for (size_t i = 0; i < NI; i++) {
		pm_cast_step(c, &im[i], &r, NULL);
		/* The last 8 s of the stand. */
		if (i > NW + 80)
			*speed += hypot(r.x - last.x, r.y - last.y) * RATE /
			    (NI - NW - 81);
		last = r;
	}
	pm_cast_free(c);
	pm_behavior_free(b);
	free(tm);
	free(tr);
	free(im);
}

static void
test_stand_hold_needs_a_long_stand(void **state)
{
	int holds;
	double longest, speed;

	(void)state;
	stand_through(PUP_FOLLOWER, 0, &holds, &longest, &speed);
	print_message("follower, short stands: holds %d, longest %.2f s, "
	    "stands at %.2f units/s\n", holds, longest, speed);
	assert_true(longest > 0.5 && longest < 2);
	stand_through(PUP_FOLLOWER, 5 * 40, &holds, &longest, &speed);
	print_message("follower, a 5 s stand: holds %d, longest %.2f s, "
	    "stands at %.2f units/s\n", holds, longest, speed);
	assert_int_equal(holds, 1);
	assert_float_equal(longest, 5, 0.05);
	assert_true(speed < 0.75);
	stand_through(PUP_CIRCLER, 5 * 40, &holds, &longest, &speed);
	print_message("circler, a 5 s stand: holds %d, stands at %.2f "
	    "units/s\n", holds, speed);
	assert_int_equal(holds, 0);
	assert_true(speed > 5);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_blend_halves_every_halflife),
		cmocka_unit_test(test_blend_speed_not_below_zero),
		cmocka_unit_test(test_blend_angle_wraps),
		cmocka_unit_test(test_jumps_do_not_kink_the_path),
		cmocka_unit_test(test_min_stretch),
		cmocka_unit_test(test_no_jump_next_door),
		cmocka_unit_test(test_leave_cost),
		cmocka_unit_test(test_leave_cost_lengthens_stretches),
		cmocka_unit_test(test_catch_up),
		cmocka_unit_test(test_live_pace),
		cmocka_unit_test(test_jump_ahead),
		cmocka_unit_test(test_jump_ahead_not_on_the_frame),
		cmocka_unit_test(test_look_smooth),
		cmocka_unit_test(test_defaults_and_paper),
		cmocka_unit_test(test_stand_hold_as_demonstrated),
		cmocka_unit_test(test_stand_hold_needs_a_long_stand),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
