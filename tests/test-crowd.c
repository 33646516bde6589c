/* SPDX-License-Identifier: ISC */
/*
 * test-crowd.c - several reactors at once: they keep apart, and each
 * still plays its own behaviour.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine/puppetmaster.h"
#include "puppeteer.h"

static double
closest_pair(const struct pm_pose *p, size_t n)
{
	double best = INFINITY;

	for (size_t i = 0; i < n; i++)
		for (size_t j = i + 1; j < n; j++)
			best = fmin(best, hypot(p[i].x - p[j].x,
			    p[i].y - p[j].y));
	return best;
}

static void
test_two_on_one_spot(void **state)
{
	struct pm_crowd *c;
	struct pm_pose p[2] = { { 10, 10, 1 }, { 10, 10, 2 } }, q[2];

	(void)state;
	assert_int_equal(pm_crowd_new(&c, 2), PM_OK);
	memcpy(q, p, sizeof p);
	pm_crowd_separate(c, p, 2, 3);
	assert_true(fabs(closest_pair(p, 2) - 3) < 1e-9);
	/* Each moved half the way; looks untouched; the same every time. */
	assert_true(fabs(hypot(p[0].x - 10, p[0].y - 10) - 1.5) < 1e-9);
	assert_true(p[0].dir == 1 && p[1].dir == 2);
	pm_crowd_separate(c, q, 2, 3);
	assert_memory_equal(p, q, sizeof p);
	/* Apart already: left alone. */
	p[1].x = p[0].x + 5;
	memcpy(q, p, sizeof p);
	pm_crowd_separate(c, p, 2, 3);
	assert_memory_equal(p, q, sizeof p);
	pm_crowd_free(c);
}

/* A dense crowd spreads out over a few steps. */
static void
test_dense_crowd(void **state)
{
	enum { N = 100 };
	struct pm_crowd *c;
	struct pm_pose p[N];
	struct pup_rng rng;
	double before;

	(void)state;
	pup_rng_init(&rng, 5);
	for (int i = 0; i < N; i++)
		p[i] = (struct pm_pose){ pup_rng_range(&rng, 0, 30),
		    pup_rng_range(&rng, 0, 30), (double)i };
	before = closest_pair(p, N);
	assert_int_equal(pm_crowd_new(&c, N), PM_OK);
	for (int step = 0; step < 20; step++)
		pm_crowd_separate(c, p, N, 3);
	print_message("closest pair %.3f before, %.3f after\n", before,
	    closest_pair(p, N));
	assert_true(before < 1);
	assert_true(closest_pair(p, N) > 2.7);
	for (int i = 0; i < N; i++)
		assert_true(isfinite(p[i].x) && isfinite(p[i].y) &&
		    p[i].dir == (double)i);
	pm_crowd_free(c);
}

/*
 * Three behaviours answer one main character: no two reactors come
 * closer than the spacing, and the follower still follows.
 */
static void
test_three_reactors(void **state)
{
	enum { NT = 40 * 40, NI = 60 * 40, K = 3 };
	const enum puppeteer_kind kind[K] = { PUP_FOLLOWER, PUP_AVOIDER,
	    PUP_CIRCLER };
	struct pm_pose *tm = malloc(NT * sizeof *tm);
	struct pm_pose *tr = malloc(NT * sizeof *tr);
	struct pm_pose *im = malloc(NI * sizeof *im);
	struct pm_pose *fr = malloc(NI * sizeof *fr);
	struct pm_behavior *b[K];
	struct pm_synth *s[K];
	struct pm_crowd *c;
	struct relation_stats rs;
	double closest = INFINITY;

	(void)state;
	path_wander(tm, NT, 40, 100, 60, 41);
	path_wander(im, NI, 40, 100, 60, 42);
	for (int k = 0; k < K; k++) {
		puppeteer_react(kind[k], tm, NT, 40, NULL, 43 + (uint64_t)k,
		    tr);
		assert_int_equal(pm_behavior_new(&b[k], tm, tr, NT, NULL),
		    PM_OK);
		assert_int_equal(pm_synth_new(&s[k], b[k], NULL), PM_OK);
	}
	assert_int_equal(pm_crowd_new(&c, K), PM_OK);
	for (size_t i = 0; i < NI; i++) {
		struct pm_pose p[K];

		for (int k = 0; k < K; k++)
			pm_synth_propose(s[k], &im[i], &p[k], NULL);
		pm_crowd_separate(c, p, K, 3);
		for (int k = 0; k < K; k++)
			pm_synth_commit(s[k], &p[k]);
		closest = fmin(closest, closest_pair(p, K));
		fr[i] = p[0];
	}
	relation_measure(im, fr, 80, NI, 40, &rs);
	print_message("closest pair %.3f; follower behind %.2f, distance "
	    "%.1f\n", closest, rs.behind, rs.mean_dist);
	assert_true(closest > 3 - 1e-6);
	assert_true(rs.behind > 0.8 && rs.mean_dist < 15);
	for (int k = 0; k < K; k++) {
		pm_synth_free(s[k]);
		pm_behavior_free(b[k]);
	}
	pm_crowd_free(c);
	free(tm);
	free(tr);
	free(im);
	free(fr);
}

static void
test_keep_on_stage(void **state)
{
	struct pm_pose p[3] = { { -5, 30, 1 }, { 50, 70, 2 }, { 20, 20, 3 } };

	(void)state;
	pm_keep_on_stage(p, 3, 100, 60);
	assert_true(p[0].x == 0 && p[0].y == 30 && p[0].dir == 1);
	assert_true(p[1].x == 50 && p[1].y == 60 && p[1].dir == 2);
	assert_true(p[2].x == 20 && p[2].y == 20 && p[2].dir == 3);
}

/*
 * Pressed into a corner of the stage, reactors still end apart, and on
 * the stage: separating, then keeping on the stage, would not (the wall
 * puts back whoever was pushed through it, onto its neighbour).
 */
static void
test_apart_in_a_corner(void **state)
{
	struct pm_pose p[4], q[4];
	struct pm_crowd *c;

	(void)state;
	for (int i = 0; i < 4; i++)
		p[i] = (struct pm_pose){ 0.2 * i, 0.1, 0 };
	memcpy(q, p, sizeof p);
	assert_int_equal(pm_crowd_new(&c, 4), PM_OK);
	pm_crowd_separate(c, q, 4, 3);
	pm_keep_on_stage(q, 4, 100, 60);
	print_message("in a corner: %.3f apart separated then clamped, ",
	    closest_pair(q, 4));
	assert_true(closest_pair(q, 4) < 3 - 1e-3);
	pm_crowd_separate_on_stage(c, p, 4, 3, 100, 60);
	print_message("%.3f on the stage\n", closest_pair(p, 4));
	assert_true(closest_pair(p, 4) > 3 - 1e-3);
	for (int i = 0; i < 4; i++)
		assert_true(p[i].x >= 0 && p[i].x <= 100 && p[i].y >= 0 &&
		    p[i].y <= 60);
	pm_crowd_free(c);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_two_on_one_spot),
		cmocka_unit_test(test_keep_on_stage),
		cmocka_unit_test(test_apart_in_a_corner),
		cmocka_unit_test(test_dense_crowd),
		cmocka_unit_test(test_three_reactors),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
