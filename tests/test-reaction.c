/* SPDX-License-Identifier: ISC */
/*
 * test-reaction.c - params.reaction: how late the reactor answers the
 * main character.  The demonstrator's response is learnt from a pair
 * whose reactor is known to answer so many rows late; a reaction set is
 * kept; and a behaviour learnt from a scripted puppeteer answers a new
 * path later than with reaction 0 (the paper's), without trailing
 * further behind.  How near the puppeteers' own answers that comes is
 * the fidelity benchmark's response (tests/fidelity.sh).
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "engine/internal.h"
#include "engine/puppetmaster.h"
#include "puppeteer.h"

#define RATE	40.0
#define ROWS	(60 * 40)

/*
 * n rows at rate Hz, allocated into *mp and *rp: a main character pacing
 * to and fro along x at changing speeds, and a reactor 30 units ahead
 * along x of where it was lag rows before (it keeps ahead of it: the main
 * character walks at most 39 units/s).
 */
static void
late_pair(struct pm_pose **mp, struct pm_pose **rp, size_t n, size_t lag,
    double rate)
{
	struct pm_pose *m = malloc(n * sizeof *m);
	struct pm_pose *r = malloc(n * sizeof *r);

	assert_non_null(m);
	assert_non_null(r);
	*mp = m;
	*rp = r;
	for (size_t i = 0; i < n; i++) {
		double t = (double)i / rate;

		m[i] = (struct pm_pose){ 30 * sin(0.7 * t) + 8 * sin(2.3 * t),
		    4 * sin(0.31 * t), 0 };
	}
	for (size_t i = 0; i < n; i++) {
		size_t k = i >= lag ? i - lag : 0;

		r[i] = (struct pm_pose){ m[k].x + 30, m[k].y, PM_PI };
	}
}

static struct pm_behavior *
trained(const struct pm_pose *m, const struct pm_pose *r,
    const unsigned char *skip, size_t n, double reaction)
{
	struct pm_behavior *b;
	struct pm_params p;

	pm_params_default(&p);
	p.reaction = reaction;
	assert_int_equal(pm_behavior_new_masked(&b, m, r, skip, n, &p),
	    PM_OK);
	return b;
}

/* A reactor 4, 8 or 16 rows late is found so, and the reaction with it. */
static void
test_learns_the_response(void **state)
{
	static const size_t lags[] = { 0, 4, 8, 16 };

	(void)state;
	for (size_t i = 0; i < sizeof lags / sizeof lags[0]; i++) {
		double want = (double)lags[i] / RATE, response, reaction;
		struct pm_behavior *b;
		struct pm_pose *m, *r;

		late_pair(&m, &r, ROWS, lags[i], RATE);
		b = trained(m, r, NULL, ROWS, -1);
		reaction = pm_behavior_reaction(b, &response);
		if (fabs(response - want) > 0.5 / RATE)
			fail_msg("lag %zu rows: response %.4f s, want %.4f",
			    lags[i], response, want);
		want = fmin(fmax(want - PM_REACTION_OWN, 0), PM_REACTION_MAX);
		if (fabs(reaction - want) > 0.5 / RATE + 1e-12)
			fail_msg("lag %zu rows: reaction %.4f s, want %.4f",
			    lags[i], reaction, want);
		pm_behavior_free(b);
		free(m);
		free(r);
	}
}

/*
 * At 1000 Hz (a take's fastest) the shifts are tried 10 rows apart, and
 * a reactor 0.2 s late is still read within 5 ms.
 */
static void
test_fast_rate(void **state)
{
	size_t n = 60 * 1000;
	struct pm_pose *m, *r;
	struct pm_behavior *b;
	struct pm_params p;
	double response;

	(void)state;
	late_pair(&m, &r, n, 200, 1000);
	pm_params_default(&p);
	p.rate = 1000;
	assert_int_equal(pm_behavior_new(&b, m, r, n, &p), PM_OK);
	pm_behavior_reaction(b, &response);
	if (fabs(response - 0.2) > 0.005)
		fail_msg("response %.4f s, want 0.2", response);
	pm_behavior_free(b);
	free(m);
	free(r);
}

/*
 * Rows skipped (lost tracking, here thrown far off) are left out of the
 * learning, and no target is taken from the main character across them.
 */
static void
test_skipped_rows(void **state)
{
	unsigned char *skip = calloc(ROWS, 1);
	struct pm_pose *m, *r;
	struct pm_behavior *b;
	double response;

	(void)state;
	assert_non_null(skip);
	late_pair(&m, &r, ROWS, 8, RATE);
	for (size_t i = 1000; i < 1100; i++) {
		skip[i] = 1;
		m[i] = (struct pm_pose){ 5000, -5000, 0 };
	}
	b = trained(m, r, skip, ROWS, -1);
	pm_behavior_reaction(b, &response);
	assert_true(fabs(response - 8 / RATE) <= 0.5 / RATE);
	for (size_t i = 0; i < ROWS; i++)
		if (!skip[i] && hypot(b->react_fwd[i], b->react_left[i]) > 100)
			fail_msg("row %zu's target is %.0f units off", i,
			    hypot(b->react_fwd[i], b->react_left[i]));
	pm_behavior_free(b);
	free(skip);
	free(m);
	free(r);
}

/* A reaction set is kept; too short a take, or no answer, learns 0. */
static void
test_set_or_unknown(void **state)
{
	struct pm_pose *m, *r;
	struct pm_behavior *b;
	struct pm_params p;
	double response;

	(void)state;
	late_pair(&m, &r, ROWS, 8, RATE);
	b = trained(m, r, NULL, ROWS, 0.1);
	assert_true(fabs(pm_behavior_reaction(b, &response) - 0.1) < 1e-12);
	assert_true(response == -1);	/* not learnt: not needed */
	pm_behavior_free(b);
	b = trained(m, r, NULL, ROWS, 0);
	assert_true(pm_behavior_reaction(b, NULL) == 0);
	pm_behavior_free(b);
	/* The paper placed targets on the main character as it is. */
	pm_params_paper(&p);
	assert_true(p.reaction == 0);

	b = trained(m, r, NULL, 100, -1);	/* 2.5 s */
	assert_true(pm_behavior_reaction(b, &response) == 0);
	assert_true(response == -1);
	pm_behavior_free(b);
	for (size_t i = 0; i < ROWS; i++)
		r[i] = (struct pm_pose){ 50, 50, 0 };	/* stands */
	b = trained(m, r, NULL, ROWS, -1);
	assert_true(pm_behavior_reaction(b, &response) == 0);
	assert_true(response == -1);
	pm_behavior_free(b);
	free(m);
	free(r);
}

/* The engine's answer to path im, trained on d as p says. */
static struct pm_pose *
play(const struct pup_demo *d, double reaction)
{
	struct pm_behavior *b = trained(d->tm, d->tr, NULL, d->nt, reaction);
	struct pm_pose *out = malloc(d->ni * sizeof *out);
	struct pm_synth *s;

	assert_non_null(out);
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	for (size_t i = 0; i < d->ni; i++)
		pm_synth_step(s, &d->im[i], &out[i], NULL);
	pm_synth_free(s);
	pm_behavior_free(b);
	return out;
}

static double
mean_distance(const struct pm_pose *m, const struct pm_pose *r, size_t n)
{
	double sum = 0;

	for (size_t i = 0; i < n; i++)
		sum += hypot(r[i].x - m[i].x, r[i].y - m[i].y);
	return sum / (double)n;
}

/*
 * Learnt from a follower and a lover, whose puppeteers answer 150-250 ms
 * late, the reaction is at least 0.1 s, and the reactor answers a new
 * path later than with targets placed on the main character as it is
 * (reaction 0, the paper's) by at least 0.35 of it (the response is
 * taken over steps of 0.25 s, and a reactor easing towards its target
 * answers a later target sooner than by all of the shift; the follower,
 * going at the pace its place moves since params.live_pace, by 0.40).
 * Taking the training's targets as late as they are placed keeps the
 * follower as near as its puppeteer keeps on that path: the reaction is
 * not counted twice (placing late targets alone trailed it, 0.4.2).
 */
static void
test_answers_later(void **state)
{
	static const enum puppeteer_kind kinds[] = { PUP_FOLLOWER,
	    PUP_LOVER };
	static const uint64_t seeds[3] = { 41, 42, 43 };

	(void)state;
	for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
		struct pup_demo *d = pup_demo_new(kinds[k], ROWS, 40 * 40,
		    RATE, seeds);
		struct pm_behavior *b;
		struct pm_pose *pup, *late, *now;
		double reaction, rl, rn, dp, dl;

		assert_non_null(d);
		pup = malloc(d->ni * sizeof *pup);
		assert_non_null(pup);
		puppeteer_react(kinds[k], d->im, d->ni, RATE, NULL, seeds[1],
		    pup);
		b = trained(d->tm, d->tr, NULL, d->nt, -1);
		reaction = pm_behavior_reaction(b, NULL);
		pm_behavior_free(b);
		late = play(d, -1);
		now = play(d, 0);
		rl = pm_learn_response(d->im, late, NULL, d->ni, RATE);
		rn = pm_learn_response(d->im, now, NULL, d->ni, RATE);
		dp = mean_distance(d->im, pup, d->ni);
		dl = mean_distance(d->im, late, d->ni);
		print_message("kind %d: reaction %.0f ms; answers at %.0f ms, "
		    "%.0f with reaction 0; mean distance %.2f (puppeteer "
		    "%.2f)\n", (int)kinds[k], 1000 * reaction, 1000 * rl,
		    1000 * rn, dl, dp);
		assert_true(reaction >= 0.1);
		assert_true(rl - rn >= 0.35 * reaction);
		assert_true(dl <= 1.25 * dp);
		free(pup);
		free(late);
		free(now);
		pup_demo_free(d);
	}
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_learns_the_response),
		cmocka_unit_test(test_fast_rate),
		cmocka_unit_test(test_skipped_rows),
		cmocka_unit_test(test_set_or_unknown),
		cmocka_unit_test(test_answers_later),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
