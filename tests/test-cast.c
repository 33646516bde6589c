/* SPDX-License-Identifier: ISC */
/*
 * test-cast.c - a cast steps several reactors in one call: exactly what
 * proposing, separating on the stage and committing by hand gives, and
 * kept apart.  That it never allocates is in test-noalloc.c.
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

enum { NT = 30 * 40, NI = 40 * 40, K = 3 };
#define W 100.0
#define H 60.0
#define SPACING 3.0

/* Three behaviours trained on one wandering path, and a new path. */
struct fixture {
	struct pm_behavior *b[K];
	struct pm_pose im[NI];
};

static int
setup(void **state)
{
	static const enum puppeteer_kind kind[K] = { PUP_FOLLOWER,
	    PUP_AVOIDER, PUP_CIRCLER };
	struct fixture *f = calloc(1, sizeof *f);
	struct pm_pose *tm = malloc(NT * sizeof *tm);
	struct pm_pose *tr = malloc(NT * sizeof *tr);

	assert_non_null(f);
	path_wander(tm, NT, 40, W, H, 11);
	path_wander(f->im, NI, 40, W, H, 12);
	for (int k = 0; k < K; k++) {
		puppeteer_react(kind[k], tm, NT, 40, NULL, 13 + (uint64_t)k,
		    tr);
		assert_int_equal(pm_behavior_new(&f->b[k], tm, tr, NT, NULL),
		    PM_OK);
	}
	free(tm);
	free(tr);
	*state = f;
	return 0;
}

static int
teardown(void **state)
{
	struct fixture *f = *state;

	for (int k = 0; k < K; k++)
		pm_behavior_free(f->b[k]);
	free(f);
	return 0;
}

static struct pm_cast *
cast_of(struct fixture *f, size_t n, const struct pm_pose *start)
{
	struct pm_cast *c;

	assert_int_equal(pm_cast_new(&c, n, W, H, SPACING), PM_OK);
	for (size_t k = 0; k < n; k++)
		assert_int_equal(pm_cast_add(c, f->b[k], k == 0 ? start : NULL),
		    PM_OK);
	assert_int_equal(pm_cast_size(c), n);
	return c;
}

/* Bit for bit what the engine's halves give, stepped by hand. */
static void
test_equals_by_hand(void **state)
{
	struct fixture *f = *state;
	const struct pm_pose start = { 70, 20, 1 };
	struct pm_cast *c = cast_of(f, K, &start);
	struct pm_synth *s[K];
	struct pm_crowd *crowd;

	for (int k = 0; k < K; k++)
		assert_int_equal(pm_synth_new(&s[k], f->b[k],
		    k == 0 ? &start : NULL), PM_OK);
	assert_int_equal(pm_crowd_new(&crowd, K), PM_OK);
	for (size_t i = 0; i < NI; i++) {
		struct pm_pose got[K], want[K];
		struct pm_step_info gi[K], wi[K];

		pm_cast_step(c, &f->im[i], got, gi);
		for (int k = 0; k < K; k++)
			pm_synth_propose(s[k], &f->im[i], &want[k], &wi[k]);
		pm_crowd_separate_on_stage(crowd, want, K, SPACING, W, H);
		for (int k = 0; k < K; k++)
			pm_synth_commit(s[k], &want[k]);
		assert_memory_equal(got, want, sizeof got);
		for (int k = 0; k < K; k++) {
			assert_int_equal(gi[k].source, wi[k].source);
			assert_int_equal(gi[k].mode, wi[k].mode);
		}
	}
	for (int k = 0; k < K; k++)
		pm_synth_free(s[k]);
	pm_crowd_free(crowd);
	pm_cast_free(c);
}

/* One reactor: pm_synth_step() kept on the stage. */
static void
test_one_is_a_synth(void **state)
{
	struct fixture *f = *state;
	struct pm_cast *c = cast_of(f, 1, NULL);
	struct pm_synth *s;

	assert_int_equal(pm_synth_new(&s, f->b[0], NULL), PM_OK);
	for (size_t i = 0; i < NI; i++) {
		struct pm_pose got, want;

		pm_cast_step(c, &f->im[i], &got, NULL);
		pm_synth_propose(s, &f->im[i], &want, NULL);
		pm_keep_on_stage(&want, 1, W, H);
		pm_synth_commit(s, &want);
		assert_memory_equal(&got, &want, sizeof got);
	}
	pm_synth_free(s);
	pm_cast_free(c);
}

/* Nobody is ever closer than the spacing, nor off the stage. */
static void
test_kept_apart_on_stage(void **state)
{
	struct fixture *f = *state;
	struct pm_cast *c = cast_of(f, K, NULL);
	double closest = INFINITY;

	for (size_t i = 0; i < NI; i++) {
		struct pm_pose p[K];

		pm_cast_step(c, &f->im[i], p, NULL);
		for (int a = 0; a < K; a++) {
			assert_true(p[a].x >= 0 && p[a].x <= W);
			assert_true(p[a].y >= 0 && p[a].y <= H);
			for (int b = a + 1; b < K; b++)
				closest = fmin(closest, hypot(p[a].x - p[b].x,
				    p[a].y - p[b].y));
		}
	}
	print_message("closest pair %.4f\n", closest);
	assert_true(closest > SPACING - 1e-6);
	pm_cast_free(c);
}

/* Restarted, a cast plays again what a fresh one plays. */
static void
test_restart(void **state)
{
	struct fixture *f = *state;
	const struct pm_pose start = { 10, 50, -2 };
	struct pm_cast *c = cast_of(f, K, &start), *fresh = cast_of(f, K,
	    &start);
	struct pm_pose p[K], q[K];

	for (size_t i = 0; i < NI / 2; i++)
		pm_cast_step(c, &f->im[NI - 1 - i], p, NULL);
	assert_int_equal(pm_cast_restart(c), PM_OK);
	for (size_t i = 0; i < NI / 2; i++) {
		pm_cast_step(c, &f->im[i], p, NULL);
		pm_cast_step(fresh, &f->im[i], q, NULL);
		assert_memory_equal(p, q, sizeof p);
	}
	pm_cast_free(c);
	pm_cast_free(fresh);
}

static void
test_refuses(void **state)
{
	struct fixture *f = *state;
	struct pm_cast *c;
	const struct pm_pose nan_start = { NAN, 0, 0 };

	assert_int_equal(pm_cast_new(&c, 2, 0, H, SPACING), PM_ERR_PARAM);
	assert_null(c);
	assert_int_equal(pm_cast_new(&c, 2, W, NAN, SPACING), PM_ERR_PARAM);
	assert_int_equal(pm_cast_new(&c, 2, W, H, -1), PM_ERR_PARAM);
	c = cast_of(f, 2, NULL);
	/* Full, and a bad start: the cast is unchanged. */
	assert_int_equal(pm_cast_add(c, f->b[2], NULL), PM_ERR_PARAM);
	assert_int_equal(pm_cast_size(c), 2);
	pm_cast_free(c);
	assert_int_equal(pm_cast_new(&c, 2, W, H, SPACING), PM_OK);
	assert_int_equal(pm_cast_add(c, f->b[0], &nan_start), PM_ERR_VALUE);
	assert_int_equal(pm_cast_size(c), 0);
	pm_cast_free(c);
	pm_cast_free(NULL);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_equals_by_hand),
		cmocka_unit_test(test_one_is_a_synth),
		cmocka_unit_test(test_kept_apart_on_stage),
		cmocka_unit_test(test_restart),
		cmocka_unit_test(test_refuses),
	};

	return cmocka_run_group_tests(tests, setup, teardown);
}
