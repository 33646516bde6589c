/* SPDX-License-Identifier: ISC */
/*
 * test-frame.c - where a target is placed: in the frame of the way the
 * main character walks, not of where it glances (params.body_frame), and
 * far off on the reactor's own side of the main character, so the main
 * character's turns do not swing a far reactor round it
 * (params.side_scale).
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "engine/internal.h"

#define RATE	40.0
#define TRAIN_N	(30 * 40)	/* 30 s of demonstration */
#define HALF_PI	1.57079632679489661923

/*
 * A demonstration with the reactor at a fixed place behind the main
 * character, which walks +x at 10 units/s looking where it goes.
 */
static struct pm_behavior *
behind_by(double behind, const struct pm_params *p)
{
	struct pm_pose *m = malloc(TRAIN_N * sizeof *m);
	struct pm_pose *r = malloc(TRAIN_N * sizeof *r);
	struct pm_behavior *b;

	assert_non_null(m);
	assert_non_null(r);
	for (int i = 0; i < TRAIN_N; i++) {
		m[i] = (struct pm_pose){ 10 * i / RATE, 0, 0 };
		r[i] = (struct pm_pose){ m[i].x - behind, 0, 0 };
	}
	assert_int_equal(pm_behavior_new(&b, m, r, TRAIN_N, p), PM_OK);
	free(m);
	free(r);
	return b;
}

/*
 * Walking +x for 3 s, the main character glances 1 rad to its left for
 * the next second, still walking +x.  Returns how far the reactor is off
 * the line behind it at the end of the glance.
 */
static double
glance_swing(const struct pm_params *p)
{
	struct pm_behavior *b = behind_by(8, p);
	struct pm_synth *s;
	struct pm_pose m = { 0 }, r = { 0 };

	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	for (int i = 0; i < 4 * RATE; i++) {
		m = (struct pm_pose){ 10 * i / RATE, 0, i >= 3 * RATE ? 1 : 0 };
		pm_synth_step(s, &m, &r, NULL);
	}
	pm_synth_free(s);
	pm_behavior_free(b);
	return fabs(r.y);
}

/*
 * Walking on as in its demonstration, the follower keeps the distance it
 * was shown from where the main character is now: the target row is the
 * relation after the matched window, placed on this step's main pose.
 * Placed on last step's, it trailed by a step (0.25 units at 10 units/s).
 */
static void
test_placed_on_the_main_as_it_is_now(void **state)
{
	struct pm_params p;
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_pose m, r;
	double worst = 0;

	(void)state;
	pm_params_default(&p);
	b = behind_by(8, &p);
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	for (int i = 0; i < 6 * RATE; i++) {
		m = (struct pm_pose){ 10 * i / RATE, 0, 0 };
		pm_synth_step(s, &m, &r, NULL);
		if (i >= 3 * RATE)
			worst = fmax(worst, fabs(hypot(r.x - m.x, r.y - m.y) -
			    8));
	}
	assert_true(worst < 0.05);
	pm_synth_free(s);
	pm_behavior_free(b);
}

static void
test_glance_does_not_swing_the_follower(void **state)
{
	struct pm_params p;
	double body, look;

	(void)state;
	pm_params_default(&p);
	assert_true(p.body_frame > 0);
	body = glance_swing(&p);
	p.body_frame = 0;
	look = glance_swing(&p);
	print_message("off the line behind after a glance: %.2f units in the "
	    "walking frame, %.2f in the look frame\n", body, look);
	assert_true(body < 0.5);
	assert_true(look > 3);
}

/*
 * Place a target at (tx, ty), d units from m = (10, 10) and due south of
 * it, for a reactor due west: it keeps its distance and turns from south
 * towards west by the share d / (d + 5).
 */
static void
placed_south_of(double d, double west, double progress)
{
	struct pm_pose m = { 10, 10, 0 }, r = { 10 - west, 10, 0 };
	double tx = 10, ty = 10 - d, a, share = d / (d + 5);

	pm_keep_side(5, &m, &r, progress, &tx, &ty);
	a = atan2(ty - 10, tx - 10);
	if (fabs(hypot(tx - 10, ty - 10) - d) > 1e-9 ||
	    fabs(a - (-HALF_PI - share * HALF_PI + share * progress)) > 1e-9)
		fail_msg("%.0f off: placed %.6f off at %.6f rad", d,
		    hypot(tx - 10, ty - 10), a);
}

/*
 * Of a target d units off, a reactor keeps its own bearing from the main
 * character by the share d / (d + side_scale) and takes the distance.
 */
static void
test_far_reactor_keeps_its_side(void **state)
{
	struct pm_pose m = { 10, 10, 0 }, r = { -20, 10, 0 };
	double tx = 10, ty = 10;

	(void)state;
	placed_south_of(30, 30, 0);	/* 30 / 35 of the way round */
	placed_south_of(3, 3, 0);	/* 3 / 8 */
	placed_south_of(3, 30, 0);	/* whatever the reactor's own distance */
	/* It goes on round by the same share of the row's own step. */
	placed_south_of(30, 30, 0.1);
	placed_south_of(3, 3, -0.2);
	/* A target on the main character stays there. */
	pm_keep_side(5, &m, &r, 0, &tx, &ty);
	assert_true(tx == 10 && ty == 10);
}

/*
 * A walk at 5 units/s turning left at `turning` rad/s on the mean, by
 * twice that and by nothing in turns, so that how a reactor turns with
 * it can be told from a steady pace of its own.
 */
static void
walk_turning(struct pm_pose *m, double turning)
{
	double x = 0, y = 0, h = 0;

	for (int i = 0; i < TRAIN_N; i++) {
		m[i] = (struct pm_pose){ x, y, h };
		x += 5 / RATE * cos(h);
		y += 5 / RATE * sin(h);
		h += turning * (1 + sin(0.6 * i / RATE)) / RATE;
	}
}

/*
 * Rad/s a reactor goes round the main character, as demonstrated and as
 * synthesised: the reactor circles the main character 12 units off at 1
 * rad/s, counter-clockwise, in the world, while the main character walks
 * at 5 units/s turning left at `turning` rad/s in the demonstration, and
 * straight along +x in the synthesis.
 */
static double
circling_rate_turning(const struct pm_params *p, double turning)
{
	struct pm_pose *m = malloc(TRAIN_N * sizeof *m);
	struct pm_pose *r = malloc(TRAIN_N * sizeof *r);
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_pose mm, rr;
	double turned = 0, last = 0;
	int from = 5 * RATE, n = 25 * RATE;

	assert_non_null(m);
	assert_non_null(r);
	walk_turning(m, turning);
	for (int i = 0; i < TRAIN_N; i++) {
		double a = i / RATE;

		r[i] = (struct pm_pose){ m[i].x + 12 * cos(a),
		    m[i].y + 12 * sin(a), a + HALF_PI };
	}
	assert_int_equal(pm_behavior_new(&b, m, r, TRAIN_N, p), PM_OK);
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	for (int i = 0; i < n; i++) {
		double a;

		mm = (struct pm_pose){ 5 * i / RATE, 0, 0 };
		pm_synth_step(s, &mm, &rr, NULL);
		a = atan2(rr.y - mm.y, rr.x - mm.x);
		if (i > from)
			turned += pm_wrap(a - last);
		last = a;
	}
	pm_synth_free(s);
	pm_behavior_free(b);
	free(m);
	free(r);
	return turned / ((n - from - 1) / RATE);
}

static double
circling_rate(const struct pm_params *p)
{
	return circling_rate_turning(p, 0);
}

/*
 * Kept to its own side, a circler still goes round as fast as it was
 * shown: the side kept is a place, its progress round is the row's.
 */
static void
test_circler_keeps_its_orbit(void **state)
{
	struct pm_params p;
	double rate, paper;

	(void)state;
	pm_params_default(&p);
	assert_true(p.side_scale > 0);
	rate = circling_rate(&p);
	pm_params_paper(&p);
	paper = circling_rate(&p);
	print_message("orbit: %.2f rad/s, the paper's placing %.2f, shown "
	    "1.00\n", rate, paper);
	assert_true(rate > 0.9 && rate < 1.1);
}

/*
 * A circler shown round a main character that turned goes round a main
 * character that walks straight as fast as it went round in the world:
 * its bearing was seen not to turn with the main character's frame
 * (frame_follow learnt near 0).  Placed on the frame, as the paper does,
 * it would go round by what it went round the frame, 1 - 0.5 rad/s (0.7
 * with side_scale, which goes on round by a far row's own step).
 */
static void
test_circler_goes_round_at_its_own_pace(void **state)
{
	struct pm_params p;
	double rate, on_frame;

	(void)state;
	pm_params_default(&p);
	assert_true(p.frame_follow == -1);
	rate = circling_rate_turning(&p, 0.5);
	p.frame_follow = 1;
	on_frame = circling_rate_turning(&p, 0.5);
	print_message("orbit: %.2f rad/s, on the frame %.2f, shown 1.00 "
	    "round a main turning 0.50\n", rate, on_frame);
	assert_true(rate > 0.9 && rate < 1.1);
	assert_true(on_frame < 0.8);
}

/*
 * frame_follow learnt: the slope of the reactor's turn round the main
 * character on the main character's own turn.  A reactor that keeps its
 * place on the main character's right turns with it (1), a circler
 * round a turning main character not at all (0); a main character that
 * never turns shows nothing, and the frame is kept (1); a value given is
 * taken as it is.
 */
static void
test_frame_follow_learnt(void **state)
{
	struct pm_pose *m = malloc(TRAIN_N * sizeof *m);
	struct pm_pose *r = malloc(TRAIN_N * sizeof *r);
	struct pm_behavior *b;
	struct pm_params p;
	double got[4];

	(void)state;
	assert_non_null(m);
	assert_non_null(r);
	pm_params_default(&p);
	for (int c = 0; c < 4; c++) {
		walk_turning(m, c == 2 ? 0 : 0.5);
		for (int i = 0; i < TRAIN_N; i++) {
			double bear = c == 0 ? m[i].dir - HALF_PI : i / RATE;

			r[i] = (struct pm_pose){ m[i].x + 6 * cos(bear),
			    m[i].y + 6 * sin(bear), bear + HALF_PI };
		}
		p.frame_follow = c == 3 ? 0.25 : -1;
		assert_int_equal(pm_behavior_new(&b, m, r, TRAIN_N, &p),
		    PM_OK);
		got[c] = pm_behavior_frame_follow(b);
		pm_behavior_free(b);
	}
	print_message("frame_follow: beside %.2f, circling %.2f, main "
	    "straight %.2f, given 0.25: %.2f\n", got[0], got[1], got[2],
	    got[3]);
	assert_true(got[0] > 0.9);
	assert_true(got[1] < 0.05);
	assert_true(got[2] == 1);
	assert_true(got[3] == 0.25);
	free(m);
	free(r);
}

/*
 * A row's step round the main character is the change of its bearing
 * from the row before, and none across a row skipped (a tracker that
 * lost the reactor and found it a quarter turn on).
 */
static void
test_orbit_steps(void **state)
{
	struct pm_pose *m = malloc(TRAIN_N * sizeof *m);
	struct pm_pose *r = malloc(TRAIN_N * sizeof *r);
	unsigned char *skip = calloc(TRAIN_N, 1);
	struct pm_behavior *b;
	struct pm_params p;
	const int lost = 600;

	(void)state;
	assert_non_null(m);
	assert_non_null(r);
	assert_non_null(skip);
	for (int i = 0; i < TRAIN_N; i++) {
		/* 0.5 rad/s round, and a quarter turn on from the lost row. */
		double a = 0.5 * i / RATE + (i >= lost ? HALF_PI : 0);

		m[i] = (struct pm_pose){ 50, 30, 0 };
		r[i] = (struct pm_pose){ 50 + 10 * cos(a), 30 + 10 * sin(a),
		    0 };
	}
	skip[lost] = 1;
	pm_params_default(&p);
	assert_int_equal(pm_behavior_new_masked(&b, m, r, skip, TRAIN_N, &p),
	    PM_OK);
	assert_true(b->orbit[0] == 0);
	assert_true(fabs(b->orbit[1] - 0.5 / RATE) < 1e-6);
	assert_true(fabs(b->orbit[lost - 1] - 0.5 / RATE) < 1e-6);
	assert_true(b->orbit[lost] == 0 && b->orbit[lost + 1] == 0);
	assert_true(fabs(b->orbit[lost + 2] - 0.5 / RATE) < 1e-6);
	pm_behavior_free(b);
	free(skip);
	free(m);
	free(r);
}

/* The paper has neither: its frame is the look, its targets placed whole. */
static void
test_paper_has_neither(void **state)
{
	struct pm_params p;
	double v;

	(void)state;
	pm_params_paper(&p);
	assert_true(p.body_frame == 0 && p.side_scale == 0);
	assert_int_equal(pm_params_get(&p, "body_frame", &v), PM_OK);
	assert_true(v == 0);
	assert_int_equal(pm_params_set(&p, "side_scale", -1), PM_ERR_PARAM);
	assert_int_equal(pm_params_set(&p, "body_frame", 61), PM_ERR_PARAM);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_glance_does_not_swing_the_follower),
		cmocka_unit_test(test_placed_on_the_main_as_it_is_now),
		cmocka_unit_test(test_far_reactor_keeps_its_side),
		cmocka_unit_test(test_circler_keeps_its_orbit),
		cmocka_unit_test(test_circler_goes_round_at_its_own_pace),
		cmocka_unit_test(test_frame_follow_learnt),
		cmocka_unit_test(test_orbit_steps),
		cmocka_unit_test(test_paper_has_neither),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
