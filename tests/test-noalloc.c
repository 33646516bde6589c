/* SPDX-License-Identifier: ISC */
/*
 * test-noalloc.c - pm_synth_step() and pm_cast_step() never allocate:
 * malloc, calloc, realloc and free are wrapped at link time
 * (-Wl,--wrap=...) and counted while the engine steps.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdlib.h>

#include "engine/puppetmaster.h"
#include "puppeteer.h"

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t size);
void *__wrap_realloc(void *p, size_t n);
void __wrap_free(void *p);

static int counting;
static long calls;

void *
__wrap_malloc(size_t n)
{
	calls += counting;
	return __real_malloc(n);
}

void *
__wrap_calloc(size_t n, size_t size)
{
	calls += counting;
	return __real_calloc(n, size);
}

void *
__wrap_realloc(void *p, size_t n)
{
	calls += counting;
	return __real_realloc(p, n);
}

void
__wrap_free(void *p)
{
	calls += counting && p != NULL;
	__real_free(p);
}

/* Train on a circler's demonstration with params.policy as given. */
static void
steps_do_not_allocate(int policy)
{
	enum { NT = 30 * 40, NI = 60 * 40 };
	struct pm_pose *tm = malloc(NT * sizeof *tm);
	struct pm_pose *tr = malloc(NT * sizeof *tr);
	struct pm_pose *im = malloc(NI * sizeof *im);
	struct pm_behavior *b;
	struct pm_synth *s, *probe;
	struct pm_params par;

	pm_params_default(&par);
	par.policy = policy;
	path_wander(tm, NT, 40, 100, 60, 1);
	puppeteer_react(PUP_CIRCLER, tm, NT, 40, NULL, 2, tr);
	path_wander(im, NI, 40, 100, 60, 3);
	assert_int_equal(pm_behavior_new(&b, tm, tr, NT, &par), PM_OK);
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);

	/* The wrap is in place: the engine's allocations are counted. */
	counting = 1;
	assert_int_equal(pm_synth_new(&probe, b, NULL), PM_OK);
	pm_synth_free(probe);
	counting = 0;
	assert_true(calls > 2);

	calls = 0;
	counting = 1;
	for (size_t i = 0; i < NI; i++) {
		struct pm_pose r;
		struct pm_step_info info;

		pm_synth_step(s, &im[i], &r, &info);
	}
	counting = 0;
	assert_int_equal(calls, 0);

	/* Three reactors in a cast, kept apart: no allocation either. */
	{
		struct pm_cast *c;

		assert_int_equal(pm_cast_new(&c, 3, 100, 60, 3), PM_OK);
		for (int k = 0; k < 3; k++)
			assert_int_equal(pm_cast_add(c, b, NULL), PM_OK);
		counting = 1;
		for (size_t i = 0; i < NI; i++) {
			struct pm_pose p[3];
			struct pm_step_info info[3];

			pm_cast_step(c, &im[i], p, info);
		}
		counting = 0;
		assert_int_equal(calls, 0);
		pm_cast_free(c);
	}

	pm_synth_free(s);
	pm_behavior_free(b);
	free(tm);
	free(tr);
	free(im);
}

static void
test_step_does_not_allocate(void **state)
{
	(void)state;
	steps_do_not_allocate(0);
}

/* The learnt policy (params.policy 1) keeps its rings from the start. */
static void
test_policy_step_does_not_allocate(void **state)
{
	(void)state;
	steps_do_not_allocate(1);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_step_does_not_allocate),
		cmocka_unit_test(test_policy_step_does_not_allocate),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
