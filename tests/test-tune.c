/* SPDX-License-Identifier: ISC */
/*
 * test-tune.c - pm_tune(): deterministic, better on held-out blocks than
 * the defaults for a scripted puppeteer (by its own score, re-measured),
 * a shaky look scored as such, within its budget, and refusing what it
 * cannot tune.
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

#define RATE	40.0
#define N	(40 * 40)	/* a 40 s demonstration */

struct demo {
	struct pm_pose main[N], reactor[N];
};

static int
setup(void **state)
{
	struct demo *d = malloc(sizeof *d);

	if (d == NULL)
		return -1;
	path_wander(d->main, N, RATE, PUP_STAGE_W, PUP_STAGE_H, 21);
	puppeteer_react(PUP_FOLLOWER, d->main, N, RATE, NULL, 22, d->reactor);
	*state = d;
	return 0;
}

static int
teardown(void **state)
{
	free(*state);
	return 0;
}

/* The same demonstration gives the same parameters and report. */
static void
test_deterministic(void **state)
{
	const struct demo *d = *state;
	struct pm_params a, b;
	struct pm_tune_report ra, rb;

	pm_params_default(&a);
	pm_params_default(&b);
	assert_int_equal(pm_tune(d->main, d->reactor, NULL, N, &a, 8, &ra),
	    PM_OK);
	assert_int_equal(pm_tune(d->main, d->reactor, NULL, N, &b, 8, &rb),
	    PM_OK);
	assert_memory_equal(&a, &b, sizeof a);
	assert_memory_equal(&ra, &rb, sizeof ra);
}

/*
 * Tuning lowers the held-out score below its start's, and the score it
 * reports is what its parameters really score (a one-trial tune from
 * them measures just that, and changes nothing).  The start is the
 * defaults with a trailing average of the steps (smooth 8): since
 * params.live_pace the defaults themselves leave this follower no change
 * worth 1%.
 */
static void
test_improves_held_out(void **state)
{
	const struct demo *d = *state;
	struct pm_params p, q;
	struct pm_tune_report r, again;

	pm_params_default(&p);
	p.smooth = 8;
	assert_int_equal(pm_tune(d->main, d->reactor, NULL, N, &p,
	    PM_TUNE_TRIALS, &r), PM_OK);
	print_message("held-out score %.4f from the start's %.4f\n",
	    r.score, r.base_score);
	/* Each change taken lowers it by at least 1%. */
	assert_true(r.score < 0.99 * r.base_score);
	q = p;
	assert_int_equal(pm_tune(d->main, d->reactor, NULL, N, &q, 1,
	    &again), PM_OK);
	assert_memory_equal(&p, &q, sizeof p);
	assert_true(fabs(again.base_score - r.score) < 1e-12);
}

/*
 * A look that shakes more than the demonstrator's costs held-out score
 * (as a jerky path does).  The circler looks where it goes; unsmoothed
 * and uneased, its look follows every wobble of its path.  A one-trial
 * tune measures a start.
 */
static double
base_score(const struct demo *d, const struct pm_params *p)
{
	struct pm_params q = *p;
	struct pm_tune_report r;

	assert_int_equal(pm_tune(d->main, d->reactor, NULL, N, &q, 1, &r),
	    PM_OK);
	return r.base_score;
}

static void
test_look_jitter_costs(void **state)
{
	struct demo *d = malloc(sizeof *d);
	struct pm_params p, shaky;
	double calm, shook;

	(void)state;
	assert_non_null(d);
	path_wander(d->main, N, RATE, PUP_STAGE_W, PUP_STAGE_H, 23);
	puppeteer_react(PUP_CIRCLER, d->main, N, RATE, NULL, 24, d->reactor);
	pm_params_default(&p);
	shaky = p;
	shaky.look_smooth = 1;
	shaky.look_lag = 0;
	shaky.detail_gain = 1;
	calm = base_score(d, &p);
	shook = base_score(d, &shaky);
	print_message("held-out score %.4f, with a shaky look %.4f\n", calm,
	    shook);
	/* Without the look's jitter in the score: 0.251 and 0.296. */
	assert_true(shook > calm + 0.3);
	free(d);
}

/* No more trials than allowed; one trial only measures the start. */
static void
test_budget(void **state)
{
	const struct demo *d = *state;
	struct pm_params p, start;
	struct pm_tune_report r;

	for (int max = 1; max <= 5; max += 2) {
		pm_params_default(&p);
		assert_int_equal(pm_tune(d->main, d->reactor, NULL, N, &p, max,
		    &r), PM_OK);
		assert_true(r.trials >= 1 && r.trials <= max);
		/* Each trial synthesises at most the demonstration once. */
		assert_true(r.steps <= (long)r.trials * N);
		assert_true(r.steps > 0);
	}
	pm_params_default(&p);
	pm_params_default(&start);
	assert_int_equal(pm_tune(d->main, d->reactor, NULL, N, &p, 1, &r),
	    PM_OK);
	assert_memory_equal(&p, &start, sizeof p);
	assert_true(r.score == r.base_score);
}

/* Whether pm_tune_param() names parameter name. */
static int
is_tuned(const char *name)
{
	for (size_t j = 0; pm_tune_param(j) != NULL; j++)
		if (strcmp(pm_tune_param(j), name) == 0)
			return 1;
	return 0;
}

/* Whether name is one of the policy's own parameters. */
static int
is_policys(const char *name)
{
	return strncmp(name, "policy_", 7) == 0;
}

/*
 * Tune *p on d's demonstration with trials, into *r; every parameter for
 * which may() is 0 stays as it was.
 */
static void
tune_changing_only(const struct demo *d, struct pm_params *p, int trials,
    struct pm_tune_report *r, int (*may)(const char *))
{
	const struct pm_param_info *info;
	struct pm_params start = *p;

	assert_int_equal(pm_tune(d->main, d->reactor, NULL, N, p, trials, r),
	    PM_OK);
	for (size_t i = 0; (info = pm_param_info(i)) != NULL; i++) {
		double a, b;

		assert_int_equal(pm_params_get(p, info->name, &a), PM_OK);
		assert_int_equal(pm_params_get(&start, info->name, &b), PM_OK);
		if (!may(info->name))
			assert_true(a == b);
	}
}

/* Only the parameters pm_tune_param() names ever change. */
static void
test_only_tuned_change(void **state)
{
	struct pm_params p;
	struct pm_tune_report r;

	pm_params_default(&p);
	p.still_speed = 0.7;
	tune_changing_only(*state, &p, 12, &r, is_tuned);
	for (size_t j = 0; pm_tune_param(j) != NULL; j++)
		assert_non_null(pm_param_find(pm_tune_param(j)));
}

/*
 * With params.policy 1, tuning moves the policy's own parameters, which
 * are what play (the matching's are unused there), and lowers the
 * held-out score: this follower's demonstration asks a stronger pull to
 * the distance its rows kept than the default.
 */
static void
test_policy_tuned(void **state)
{
	struct pm_params p;
	struct pm_tune_report r;

	pm_params_default(&p);
	p.policy = 1;
	tune_changing_only(*state, &p, PM_TUNE_TRIALS, &r, is_policys);
	print_message("policy: held-out score %.4f from the start's %.4f, "
	    "pull %g keep %g inertia %g\n", r.score, r.base_score,
	    p.policy_pull, p.policy_keep, p.policy_inertia);
	assert_true(r.score < 0.99 * r.base_score);
}

/* What cannot be tuned is refused, and *p is left as it was. */
static void
test_refuses(void **state)
{
	struct demo *d = *state;
	struct pm_params p, start;
	struct pm_tune_report r;

	pm_params_default(&p);
	start = p;
	assert_int_equal(pm_tune(d->main, d->reactor, NULL, N, &p, 0, &r),
	    PM_ERR_PARAM);
	assert_int_equal(pm_tune(d->main, d->reactor, NULL, 10 * 40, &p, 5,
	    &r), PM_ERR_SHORT);
	p.smooth = 0;
	assert_int_equal(pm_tune(d->main, d->reactor, NULL, N, &p, 5, &r),
	    PM_ERR_PARAM);
	p = start;
	d->reactor[100].x = NAN;
	assert_int_equal(pm_tune(d->main, d->reactor, NULL, N, &p, 5, &r),
	    PM_ERR_VALUE);
	puppeteer_react(PUP_FOLLOWER, d->main, N, RATE, NULL, 22, d->reactor);
	assert_memory_equal(&p, &start, sizeof p);
}

/* Rows a tracker lost are not learned, and tuning still runs. */
static void
test_skip(void **state)
{
	const struct demo *d = *state;
	static unsigned char skip[N];
	struct pm_params p;
	struct pm_tune_report r;

	memset(skip, 0, sizeof skip);
	memset(skip + 300, 1, 200);
	pm_params_default(&p);
	assert_int_equal(pm_tune(d->main, d->reactor, skip, N, &p, 3, &r),
	    PM_OK);
	assert_true(isfinite(r.score));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_deterministic),
		cmocka_unit_test(test_improves_held_out),
		cmocka_unit_test(test_look_jitter_costs),
		cmocka_unit_test(test_budget),
		cmocka_unit_test(test_only_tuned_change),
		cmocka_unit_test(test_policy_tuned),
		cmocka_unit_test(test_refuses),
		cmocka_unit_test(test_skip),
	};

	return cmocka_run_group_tests(tests, setup, teardown);
}
