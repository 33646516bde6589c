/* SPDX-License-Identifier: ISC */
/*
 * test-match.c - BestMatch: the balancer, coherence continuing recent
 * regions, the start, and an independent check of the situation search.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine/internal.h"
#include "puppeteer.h"

#define RATE 40.0

static struct pup_demo *
fixture_new(enum puppeteer_kind kind, size_t nt, size_t ni)
{
	static const uint64_t seeds[3] = { 5, 6, 8 };
	struct pup_demo *d = pup_demo_new(kind, nt, ni, RATE, seeds);

	assert_non_null(d);
	return d;
}

/* Share of situation matches over steps [from, to). */
static double
situation_share(const struct pm_params *p, struct pup_demo *f, size_t from,
    size_t to)
{
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_pose r;
	long nsit = 0;

	assert_int_equal(pm_behavior_new(&b, f->tm, f->tr, f->nt, p), PM_OK);
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	for (size_t i = 0; i < to; i++) {
		struct pm_step_info info;

		pm_synth_step(s, &f->im[i], &r, &info);
		if (i >= from)
			nsit += info.mode == PM_MODE_SITUATION;
		assert_true(info.k >= 0 && info.k <= p->balance_kmax);
	}
	pm_synth_free(s);
	pm_behavior_free(b);
	return (double)nsit / (double)(to - from);
}

/*
 * Over a long run, situation and coherence share the steps 1:1: the
 * paper's balancing, without drift_share's veto, which takes more steps
 * from the coherence (below).
 */
static void
test_balance_holds_ratio(void **state)
{
	struct pup_demo *f = fixture_new(PUP_CIRCLER, 60 * 40, 240 * 40);
	struct pm_params p;
	double all, late, quarter, vetoed;

	(void)state;
	pm_params_default(&p);
	vetoed = situation_share(&p, f, 1, f->ni);
	p.drift_share = 0;
	all = situation_share(&p, f, 1, f->ni);
	late = situation_share(&p, f, f->ni / 2, f->ni);
	print_message("situation share: %.3f overall, %.3f second half\n", all,
	    late);
	assert_true(fabs(all - 0.5) < 0.03);
	assert_true(fabs(late - 0.5) < 0.03);

	/* The target is a parameter: 1:3 is held as well. */
	p.balance_target = 0.25;
	quarter = situation_share(&p, f, 1, f->ni);
	print_message("with target 0.25: %.3f\n", quarter);
	assert_true(fabs(quarter - 0.25) < 0.03);
	print_message("with drift_share's default: %.3f\n", vetoed);
	assert_true(vetoed > all + 0.05);
	pup_demo_free(f);
}

/*
 * The afraid idles while the main character stands 40 units off, then
 * the main character runs at it, at 15 units/s for 4 s, on the
 * puppeteers' stage.  The least distance it lets the main character
 * come to: the engine's through a cast on that stage, with or without
 * drift_share (a step that plays on a stretch of the training where the
 * main character stood or walked slowly, because the coherence compares
 * only the reactor's own motion, lets it come on), or the puppeteer's.
 */
#define RUN_AT_STEPS	(9 * 40)
static void
run_at(struct pm_pose *m)
{
	for (int i = 0; i < RUN_AT_STEPS; i++)
		m[i] = (struct pm_pose){ 20 + (i < 200 ? 0 :
		    15 * (i - 200) / RATE), 30, 0 };
}

static double
least_distance(const struct pm_pose *m, const struct pm_pose *r)
{
	double least = INFINITY;

	for (int i = 200; i < RUN_AT_STEPS; i++)
		least = fmin(least, hypot(r[i].x - m[i].x, r[i].y - m[i].y));
	return least;
}

static double
engine_least(const struct pup_demo *f, const struct pm_pose *m,
    const struct pm_pose *start, int drift)
{
	struct pm_behavior *b;
	struct pm_cast *c;
	struct pm_params p;
	struct pm_pose r[RUN_AT_STEPS];

	pm_params_default(&p);
	if (!drift)
		p.drift_share = 0;
	assert_int_equal(pm_behavior_new(&b, f->tm, f->tr, f->nt, &p), PM_OK);
	assert_int_equal(pm_cast_new(&c, 1, PUP_STAGE_W, PUP_STAGE_H, 0),
	    PM_OK);
	assert_int_equal(pm_cast_add(c, b, start), PM_OK);
	for (int i = 0; i < RUN_AT_STEPS; i++)
		pm_cast_step(c, &m[i], &r[i], NULL);
	pm_cast_free(c);
	pm_behavior_free(b);
	return least_distance(m, r);
}

static void
test_drift_leaves_a_stretch_the_situation_left(void **state)
{
	struct pup_demo *f = fixture_new(PUP_AFRAID, 60 * 40, 10 * 40);
	struct pm_pose m[RUN_AT_STEPS], r[RUN_AT_STEPS];
	struct pm_pose start = { 60, 30, PM_PI };
	double on, off, pup = 0;

	(void)state;
	run_at(m);
	for (uint64_t seed = 1; seed <= 4; seed++) {
		puppeteer_react(PUP_AFRAID, m, RUN_AT_STEPS, RATE, &start,
		    seed, r);
		pup += least_distance(m, r) / 4;
	}
	on = engine_least(f, m, &start, 1);
	off = engine_least(f, m, &start, 0);
	print_message("least distance as the main character runs at the "
	    "afraid: %.1f, %.1f without drift_share, the puppeteer %.1f\n",
	    on, off, pup);
	assert_true(on > off + 3);
	assert_true(fabs(on - pup) < fabs(off - pup));
	pup_demo_free(f);
}

/*
 * Every coherence step continues a region that a recent step was
 * generated from: its source is that step's source carried forward.
 * When a patch is kept, consecutive coherence steps play the training
 * rows in order.
 */
static void
test_coherence_continues_recent_regions(void **state)
{
	struct pup_demo *f = fixture_new(PUP_FOLLOWER, 40 * 40, 60 * 40);
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_params p;
	long *src = malloc(f->ni * sizeof *src);
	enum pm_mode *mode = malloc(f->ni * sizeof *mode);
	long ncoh = 0, runs = 0, in_order = 0;

	(void)state;
	pm_params_default(&p);
	/* The metric's own choices: no stretch kept on over them. */
	p.min_stretch = 0;
	p.near_jump = 0;
	p.leave_cost = 0;
	p.stand_hold = 0;
	assert_int_equal(pm_behavior_new(&b, f->tm, f->tr, f->nt, &p), PM_OK);
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	for (size_t i = 0; i < f->ni; i++) {
		struct pm_step_info info;
		struct pm_pose r;

		pm_synth_step(s, &f->im[i], &r, &info);
		src[i] = info.source;
		mode[i] = info.mode;
		if (i == 0) {
			assert_int_equal(info.mode, PM_MODE_START);
			assert_int_equal(info.source, -1);
			continue;
		}
		assert_true(info.source >= 1 && info.source < (long)f->nt);
		if (info.mode != PM_MODE_COHERENCE)
			continue;
		ncoh++;
		/* One of the last `window` steps, carried forward to now. */
		{
			int found = 0;

			for (size_t lag = 1; lag <= (size_t)p.window && lag <= i &&
			    !found; lag++)
				found = src[i - lag] >= 0 &&
				    src[i - lag] + (long)lag == info.source;
			assert_true(found);
		}
		if (mode[i - 1] == PM_MODE_COHERENCE) {
			runs++;
			in_order += src[i] == src[i - 1] + 1;
		}
	}
	print_message("%ld coherence steps, %ld of %ld consecutive pairs in "
	    "order\n", ncoh, in_order, runs);
	assert_true(ncoh > (long)f->ni / 4);
	assert_true(runs > 0 && in_order > runs / 2);
	pm_synth_free(s);
	pm_behavior_free(b);
	free(src);
	free(mode);
	pup_demo_free(f);
}

/*
 * A weak situation match: the main character shakes on the spot far
 * faster than anything the training showed.  With the balance held still (tiny
 * step), coherence carries the reactor on through the training, patch
 * after patch, instead of jumping to the poor situation match.
 */
static void
test_coherence_when_situation_weak(void **state)
{
	struct pup_demo *f = fixture_new(PUP_CIRCLER, 40 * 40, 10 * 40);
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_params p;
	long ncoh = 0, nsteps = 0, normal_coh = 0;
	double sit_sum = 0, normal_sit = 0;

	(void)state;
	pm_params_default(&p);
	p.balance_step = 1e-9;
	assert_int_equal(pm_behavior_new(&b, f->tm, f->tr, f->nt, &p), PM_OK);
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	for (size_t i = 0; i < f->ni; i++) {
		struct pm_step_info info;
		struct pm_pose r, m = f->im[i];

		/*
		 * After 5 s, the main character shakes on the spot, 2 units
		 * a step each way: a speed of 160 units/s, far past anything
		 * in the training, where it is.
		 */
		if (i >= 200)
			m = (struct pm_pose){ f->im[199].x + (i % 2 ? 2 : -2),
			    f->im[199].y, f->im[199].dir };
		pm_synth_step(s, &m, &r, &info);
		if (i > 40 && i < 200) {
			normal_sit += info.situation / 159.0;
			normal_coh += info.mode == PM_MODE_COHERENCE;
		}
		if (i >= 240) {
			nsteps++;
			ncoh += info.mode == PM_MODE_COHERENCE;
			sit_sum += info.situation;
		}
	}
	print_message("situation distance %.1f normally, %.1f shaking; "
	    "coherence %ld of 159 steps normally, %ld of %ld shaking\n",
	    normal_sit, sit_sum / nsteps, normal_coh, ncoh, nsteps);
	assert_true(sit_sum / nsteps > 10 * normal_sit);
	assert_true((double)ncoh / nsteps > 0.6);
	assert_true((double)ncoh / nsteps > normal_coh / 159.0 + 0.15);
	pm_synth_free(s);
	pm_behavior_free(b);
	pup_demo_free(f);
}

/*
 * The situation search against a direct evaluation of the metric as the
 * paper states it: the best window minimises the sum over the window of
 * scaled squared distances of I vs It and R vs Rt; with w_present, the
 * newest pair counts w_present windows more in the choice (the distance
 * reported stays the window's own mean).
 */
static void
check_direct_search(const struct pm_params *p)
{
	struct pup_demo *f = fixture_new(PUP_AVOIDER, 20 * 40, 20 * 40);
	struct pm_behavior *b;
	struct pm_history h;
	struct pm_track tm = { 0 }, tr = { 0 };
	float *acc;
	int n = 40;
	struct pm_pose *rr = malloc(f->ni * sizeof *rr);

	assert_int_equal(pm_behavior_new(&b, f->tm, f->tr, f->nt, p), PM_OK);
	acc = malloc(f->nt * sizeof *acc);
	h.cap = n;
	h.count = 0;
	h.sit = malloc((size_t)n * sizeof *h.sit);
	h.coh = malloc((size_t)n * sizeof *h.coh);
	h.src = malloc((size_t)n * sizeof *h.src);
	/* Live history: the new main path with the puppeteer's own answer. */
	puppeteer_react(PUP_AVOIDER, f->im, f->ni, RATE, NULL, 77, rr);
	for (size_t i = 0; i < f->ni; i++) {
		struct pm_frame fr;
		int slot = (int)(h.count % h.cap);
		double best, want = DBL_MAX, pure_got = 0;
		long got, arg = -1;

		pm_frame_compute(&fr, &f->im[i], &rr[i], &tm, &tr,
		    b->still_step);
		pm_situation_vector(&fr, b->p.near_scale, h.sit[slot]);
		h.src[slot] = -1;
		h.count++;
		if (i % 97 != 0 || h.count < (long)n)
			continue;
		got = pm_match_situation_plain(b, &h, n, acc, &best);
		for (long j = n - 1; j <= (long)f->nt - 2; j++) {
			double sum = 0, pure = 0;

			for (int k = 0; k < n; k++) {
				const float *v = h.sit[pm_history_slot(&h, k)];
				double pair = 0;

				for (int d = 0; d < PM_DIMS; d++) {
					double e = v[d] - b->sit[d][j - k];

					if (pm_situation_angle[d])
						e = pm_wrap(e);
					pair += b->w_sit[d] * e * e;
				}
				pure += pair;
				sum += pair * (k == 0 ? 1 + p->w_present * n :
				    1);
			}
			if (sum < want) {
				want = sum;
				arg = j;
			}
			if (j == got)
				pure_got = pure;
		}
		/* Same window, or a tie within float rounding. */
		assert_true(got == arg || fabs(acc[got] - want) <= 1e-4 * want);
		assert_true(fabs(best * n - pure_got) <= 1e-4 * want + 1e-6);
	}
	free(rr);
	free(h.sit);
	free(h.coh);
	free(h.src);
	free(acc);
	pm_behavior_free(b);
	pup_demo_free(f);
}

static void
test_situation_matches_direct_search(void **state)
{
	struct pm_params p;

	(void)state;
	pm_params_paper(&p);
	check_direct_search(&p);
	pm_params_default(&p);
	assert_true(p.w_present > 0);
	check_direct_search(&p);
}

/* The start: given, or the training's first relative pose. */
static void
test_start_pose(void **state)
{
	struct pup_demo *f = fixture_new(PUP_FOLLOWER, 10 * 40, 2);
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_pose r, m, start = { 1, 2, 3 };
	double dx, dy, turn;

	(void)state;
	assert_int_equal(pm_behavior_new(&b, f->tm, f->tr, f->nt, NULL),
	    PM_OK);
	assert_int_equal(pm_synth_new(&s, b, &start), PM_OK);
	pm_synth_step(s, &f->im[0], &r, NULL);
	assert_true(r.x == 1 && r.y == 2 && r.dir == 3);
	pm_synth_free(s);

	/* Main at (20, 10) turned by +1 rad from the training's start. */
	m = (struct pm_pose){ 20, 10, f->tm[0].dir + 1 };
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	pm_synth_step(s, &m, &r, NULL);
	dx = f->tr[0].x - f->tm[0].x;
	dy = f->tr[0].y - f->tm[0].y;
	turn = 1;
	assert_true(fabs(r.x - (20 + cos(turn) * dx - sin(turn) * dy)) < 1e-9);
	assert_true(fabs(r.y - (10 + sin(turn) * dx + cos(turn) * dy)) < 1e-9);
	assert_true(fabs(pm_wrap(r.dir - (f->tr[0].dir + 1))) < 1e-9);
	pm_synth_free(s);

	start.x = NAN;
	assert_int_equal(pm_synth_new(&s, b, &start), PM_ERR_VALUE);
	pm_behavior_free(b);
	pup_demo_free(f);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_balance_holds_ratio),
		cmocka_unit_test(test_coherence_continues_recent_regions),
		cmocka_unit_test(test_coherence_when_situation_weak),
		cmocka_unit_test(test_drift_leaves_a_stretch_the_situation_left),
		cmocka_unit_test(test_situation_matches_direct_search),
		cmocka_unit_test(test_start_pose),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
