/* SPDX-License-Identifier: ISC */
/*
 * test-behaviour.c - train on scripted demonstrations and check, on a
 * new main path, that the reaction keeps the demonstrated relation
 * (distance, side, facing) and is not a replay of the training path.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "engine/internal.h"
#include "puppeteer.h"

#define RATE	40.0
#define TRAIN_N	(60 * 40)
#define RUN_N	(45 * 40)
#define SKIP	(2 * 40)	/* start-up not measured */

struct run {
	struct relation_stats engine;	/* synthesised reactor, new path */
	struct relation_stats blind;	/* training reactor against new path */
	double off_training;		/* mean |R_out[i] - R_train[i]| */
	double close;			/* share of steps within 10 units */
	size_t outside;			/* poses not finite or off stage */
};

/* Demonstrate kind on wander(train_seed), react to wander(run_seed). */
static void
play(enum puppeteer_kind kind, uint64_t train_seed, uint64_t run_seed,
    struct run *out)
{
	struct pm_pose *tm = malloc(TRAIN_N * sizeof *tm);
	struct pm_pose *tr = malloc(TRAIN_N * sizeof *tr);
	struct pm_pose *im = malloc(RUN_N * sizeof *im);
	struct pm_pose *ir = malloc(RUN_N * sizeof *ir);
	struct pm_behavior *b;
	struct pm_synth *s;
	double off = 0;

	assert_non_null(tm);
	assert_non_null(tr);
	assert_non_null(im);
	assert_non_null(ir);
	path_wander(tm, TRAIN_N, RATE, 100, 60, train_seed);
	puppeteer_react(kind, tm, TRAIN_N, RATE, NULL, train_seed + 100, tr);
	path_wander(im, RUN_N, RATE, 100, 60, run_seed);

	assert_int_equal(pm_behavior_new(&b, tm, tr, TRAIN_N, NULL), PM_OK);
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	for (size_t i = 0; i < RUN_N; i++)
		pm_synth_step(s, &im[i], &ir[i], NULL);
	for (size_t i = 0; i < RUN_N; i++)
		off += hypot(ir[i].x - tr[i].x, ir[i].y - tr[i].y);
	out->off_training = off / RUN_N;
	out->outside = 0;
	out->close = 0;
	for (size_t i = SKIP; i < RUN_N; i++)
		out->close += hypot(ir[i].x - im[i].x, ir[i].y - im[i].y) < 10;
	out->close /= RUN_N - SKIP;
	for (size_t i = 0; i < RUN_N; i++)
		out->outside += !(isfinite(ir[i].x) && isfinite(ir[i].y) &&
		    isfinite(ir[i].dir));
	relation_measure(im, ir, SKIP, RUN_N, RATE, &out->engine);
	relation_measure(im, tr, SKIP, RUN_N, RATE, &out->blind);

	print_message("%-8s seeds %llu/%llu: dist %.1f (blind %.1f) behind %.2f "
	    "(blind %.2f) facing main %.2f motion %.2f ccw %.2f orbit %.2f "
	    "off-training %.1f close %.3f\n", puppeteer_name(kind),
	    (unsigned long long)train_seed, (unsigned long long)run_seed,
	    out->engine.mean_dist, out->blind.mean_dist, out->engine.behind,
	    out->blind.behind, out->engine.facing_main,
	    out->engine.facing_motion, out->engine.ccw,
	    out->engine.orbit_rate, out->off_training, out->close);
	print_message("         blind ccw %.2f orbit %.2f\n", out->blind.ccw,
	    out->blind.orbit_rate);
	pm_synth_free(s);
	pm_behavior_free(b);
	free(tm);
	free(tr);
	free(im);
	free(ir);
}

static const uint64_t seeds[][2] = { { 1, 7 }, { 3, 9 } };

/* Keeps behind the main character, close, looking at it. */
static void
test_follower(void **state)
{
	(void)state;
	for (size_t i = 0; i < 2; i++) {
		struct run r;

		play(PUP_FOLLOWER, seeds[i][0], seeds[i][1], &r);
		assert_int_equal(r.outside, 0);
		assert_true(r.engine.behind > 0.9);
		assert_true(r.blind.behind < 0.75);	/* replay would not */
		assert_true(r.engine.mean_dist > 5 && r.engine.mean_dist < 14);
		assert_true(r.blind.mean_dist > 20);
		assert_true(r.engine.facing_main > 0.5);
		assert_true(r.off_training > 15);	/* not a copy */
	}
}

/* Keeps its distance. */
static void
test_avoider(void **state)
{
	(void)state;
	for (size_t i = 0; i < 2; i++) {
		struct run r;

		play(PUP_AVOIDER, seeds[i][0], seeds[i][1], &r);
		assert_int_equal(r.outside, 0);
		assert_true(r.engine.mean_dist > 20);
		/*
		 * Seldom near: 0.02 and 0.04 of the time on these seeds
		 * (the follower: 0.48 and 0.40).
		 */
		assert_true(r.close < 0.1);
		assert_true(r.engine.facing_main > 0.3);
		assert_true(r.off_training > 10);
	}
}

/* Orbits counter-clockwise at about 12 units, facing where it goes. */
static void
test_circler(void **state)
{
	(void)state;
	for (size_t i = 0; i < 2; i++) {
		struct run r;

		play(PUP_CIRCLER, seeds[i][0], seeds[i][1], &r);
		assert_int_equal(r.outside, 0);
		assert_true(r.engine.mean_dist > 7 && r.engine.mean_dist < 18);
		assert_true(r.blind.mean_dist > 20);
		assert_true(r.engine.ccw > 0.6);
		/*
		 * 0.29 and 0.82 rad/s on these seeds (0.34 and 0.67 before
		 * the transitions of #9; its puppeteer about 1): slow, and
		 * README says why, but going round.
		 */
		assert_true(r.engine.orbit_rate > 0.25);
		assert_true(r.engine.facing_motion > 0.5);
		assert_true(r.off_training > 15);
	}
}

/*
 * PM_LOOK_AUTO takes the look in the frame the demonstrator kept it
 * steadiest in: the way to the main character for those that face it,
 * the own heading for those that look where they go.  A mode given
 * outright is kept.
 */
static void
test_look_mode_from_demonstration(void **state)
{
	static const struct {
		enum puppeteer_kind kind;
		int mode;
	} want[] = {
		{ PUP_FOLLOWER, PM_LOOK_BEARING },
		{ PUP_LOVER, PM_LOOK_BEARING },
		{ PUP_BULLY, PM_LOOK_BEARING },
		{ PUP_AFRAID, PM_LOOK_BEARING },
		{ PUP_CIRCLER, PM_LOOK_NORMALISED },
		{ PUP_FRIEND, PM_LOOK_NORMALISED },
	};
	struct pm_pose *tm = malloc(TRAIN_N * sizeof *tm);
	struct pm_pose *tr = malloc(TRAIN_N * sizeof *tr);
	struct pm_behavior *b;
	struct pm_params p;

	(void)state;
	assert_non_null(tm);
	assert_non_null(tr);
	path_wander(tm, TRAIN_N, RATE, 100, 60, 1);
	for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
		puppeteer_react(want[i].kind, tm, TRAIN_N, RATE, NULL, 101, tr);
		pm_params_default(&p);
		assert_int_equal(p.look_mode, PM_LOOK_AUTO);
		assert_int_equal(pm_behavior_new(&b, tm, tr, TRAIN_N, &p),
		    PM_OK);
		if (pm_behavior_look_mode(b) != want[i].mode)
			fail_msg("%s: look mode %d, want %d",
			    puppeteer_name(want[i].kind),
			    pm_behavior_look_mode(b), want[i].mode);
		pm_behavior_free(b);
		/* Given outright, the other mode is what it gets. */
		p.look_mode = want[i].mode == PM_LOOK_BEARING ?
		    PM_LOOK_NORMALISED : PM_LOOK_BEARING;
		assert_int_equal(pm_behavior_new(&b, tm, tr, TRAIN_N, &p),
		    PM_OK);
		assert_int_equal(pm_behavior_look_mode(b), p.look_mode);
		pm_behavior_free(b);
	}
	free(tm);
	free(tr);
}

/*
 * How far the look of a reactor started 0.3 rad off turns in 5 steps,
 * trained on (tm, tr) with defaults but for the look's mode, lag and
 * turn limit, and averaging none (the easing alone).
 */
static double
first_turns(const struct pm_pose *tm, const struct pm_pose *tr, int mode,
    double look_lag, double turn_rate)
{
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_pose r, prev, start = { tm[0].x - 8, tm[0].y, 0.3 };
	struct pm_params p;
	double turned = 0;

	pm_params_default(&p);
	p.look_mode = mode;
	p.look_lag = look_lag;
	p.turn_rate = turn_rate;
	p.look_smooth = 1;
	assert_int_equal(pm_behavior_new(&b, tm, tr, TRAIN_N, &p), PM_OK);
	assert_int_equal(pm_synth_new(&s, b, &start), PM_OK);
	pm_synth_step(s, &tm[0], &prev, NULL);
	for (int i = 1; i <= 5; i++) {
		pm_synth_step(s, &tm[i], &r, NULL);
		turned += fabs(pm_wrap(r.dir - prev.dir));
		prev = r;
	}
	pm_synth_free(s);
	pm_behavior_free(b);
	return turned;
}

/*
 * look_lag: a look on the reactor's own heading eases towards where it
 * should be, as a body turns, instead of swinging there as fast as the
 * turn limit allows.  A look towards the main character is not eased
 * (the way to it is smooth already): look_lag changes nothing there.
 */
static void
test_look_eases(void **state)
{
	struct pm_pose *tm = malloc(TRAIN_N * sizeof *tm);
	struct pm_pose *tr = malloc(TRAIN_N * sizeof *tr);
	struct pm_params p;
	double eased, at_once, bearing_eased, bearing_at_once;

	(void)state;
	assert_non_null(tm);
	assert_non_null(tr);
	path_wander(tm, TRAIN_N, RATE, 100, 60, 1);
	puppeteer_react(PUP_FOLLOWER, tm, TRAIN_N, RATE, NULL, 101, tr);
	pm_params_default(&p);
	assert_true(p.look_lag > 0);
	/* On the heading, with the turn unlimited; towards main, learnt. */
	eased = first_turns(tm, tr, PM_LOOK_NORMALISED, p.look_lag, 1000);
	at_once = first_turns(tm, tr, PM_LOOK_NORMALISED, 0, 1000);
	bearing_eased = first_turns(tm, tr, PM_LOOK_BEARING, p.look_lag, 0);
	bearing_at_once = first_turns(tm, tr, PM_LOOK_BEARING, 0, 0);
	print_message("0.3 rad off at the start: turned %.3f rad in 5 steps "
	    "eased, %.3f at once; towards the main character %.3f and "
	    "%.3f\n", eased, at_once, bearing_eased, bearing_at_once);
	assert_true(at_once > 0.1);
	assert_true(eased < 0.8 * at_once);
	assert_true(bearing_at_once > 0.1);
	assert_true(bearing_eased == bearing_at_once);
	free(tm);
	free(tr);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_follower),
		cmocka_unit_test(test_avoider),
		cmocka_unit_test(test_circler),
		cmocka_unit_test(test_look_mode_from_demonstration),
		cmocka_unit_test(test_look_eases),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
