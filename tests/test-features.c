/* SPDX-License-Identifier: ISC */
/*
 * test-features.c - the features of section 4.2 on cases worked by hand.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>

#include "engine/internal.h"

#define EPS 1e-9

static void
close_to(double got, double want, double eps)
{
	if (fabs(got - want) > eps)
		fail_msg("got %.12f, want %.12f", got, want);
}

static void
test_wrap(void **state)
{
	(void)state;
	close_to(pm_wrap(0.5), 0.5, EPS);
	close_to(pm_wrap(PM_PI), -PM_PI, EPS);
	close_to(pm_wrap(-PM_PI), -PM_PI, EPS);
	close_to(pm_wrap(3 * PM_PI), -PM_PI, 1e-9);
	close_to(pm_wrap(7.0), 7.0 - PM_TWO_PI, EPS);
	close_to(pm_wrap(-7.0), -7.0 + PM_TWO_PI, EPS);
	close_to(pm_wrap(100 * PM_TWO_PI + 1.0), 1.0, 1e-9);
	close_to(pm_wrap(NAN), 0.0, 0);
	assert_true(pm_wrap(1e300) >= -PM_PI && pm_wrap(1e300) < PM_PI);
}

/* Speed, held movement direction and change of direction of one entity. */
static void
test_track(void **state)
{
	struct pm_track tr = { 0 };
	struct pm_pose p;
	double v, m, dd;

	(void)state;
	p = (struct pm_pose){ 0, 0, 1.0 };
	pm_track_step(&tr, &p, 0.01, &v, &m, &dd);
	close_to(v, 0, EPS);
	close_to(m, 1.0, EPS);	/* no movement yet: the look stands in */
	close_to(dd, 0, EPS);

	p = (struct pm_pose){ 3, 4, 0 };
	pm_track_step(&tr, &p, 0.01, &v, &m, &dd);
	close_to(v, 5, EPS);
	close_to(m, atan2(4, 3), EPS);
	close_to(dd, atan2(4, 3) - 1.0, EPS);

	/* Standing still, and creeping below the threshold: direction held. */
	pm_track_step(&tr, &p, 0.01, &v, &m, &dd);
	close_to(v, 0, EPS);
	close_to(m, atan2(4, 3), EPS);
	close_to(dd, 0, EPS);
	p.y += 0.005;
	pm_track_step(&tr, &p, 0.01, &v, &m, &dd);
	close_to(v, 0.005, 1e-12);
	close_to(m, atan2(4, 3), EPS);

	/* Moving straight down (-y): direction -pi/2. */
	p.y -= 2;
	pm_track_step(&tr, &p, 0.01, &v, &m, &dd);
	close_to(v, 2, EPS);
	close_to(m, -PM_PI / 2, EPS);
	close_to(dd, -PM_PI / 2 - atan2(4, 3), EPS);
}

/* A change of direction across +-pi is small, not almost 2 pi. */
static void
test_delta_direction_wraps(void **state)
{
	struct pm_track tr = { 0 };
	struct pm_pose p = { 0, 0, 0 };
	double v, m, dd;

	(void)state;
	pm_track_step(&tr, &p, 0.01, &v, &m, &dd);
	p.x = cos(3.1);
	p.y = sin(3.1);
	pm_track_step(&tr, &p, 0.01, &v, &m, &dd);
	close_to(m, 3.1, 1e-9);
	p.x += cos(-3.1);
	p.y += sin(-3.1);
	pm_track_step(&tr, &p, 0.01, &v, &m, &dd);
	close_to(m, -3.1, 1e-9);
	close_to(dd, PM_TWO_PI - 6.2, 1e-9);
}

/* The reactor in the main character's frame, and the look features. */
static void
test_relative_position_and_look(void **state)
{
	struct pm_track tm = { 0 }, tr = { 0 };
	struct pm_frame f;
	struct pm_pose m = { 0, 0, 0 }, r = { 3, 4, PM_PI / 2 };

	(void)state;
	pm_frame_compute(&f, &m, &r, &tm, &tr, 0.01);
	close_to(f.rel_fwd, 3, EPS);	/* ahead */
	close_to(f.rel_left, 4, EPS);	/* and to the left */
	close_to(f.rel_look, PM_PI / 2, EPS);

	/* Main faces +y: the same reactor is 4 ahead and 3 to the right. */
	tm = (struct pm_track){ 0 };
	tr = (struct pm_track){ 0 };
	m.dir = PM_PI / 2;
	pm_frame_compute(&f, &m, &r, &tm, &tr, 0.01);
	close_to(f.rel_fwd, 4, EPS);
	close_to(f.rel_left, -3, EPS);
	close_to(f.rel_look, 0, EPS);

	/* Behind: main at (10, 10) facing -x, reactor at (14, 10). */
	tm = (struct pm_track){ 0 };
	tr = (struct pm_track){ 0 };
	m = (struct pm_pose){ 10, 10, PM_PI };
	r = (struct pm_pose){ 14, 10, -PM_PI / 2 };
	pm_frame_compute(&f, &m, &r, &tm, &tr, 0.01);
	close_to(f.rel_fwd, -4, EPS);
	close_to(f.rel_left, 0, EPS);
	close_to(f.rel_look, PM_PI / 2, EPS);	/* -pi/2 - pi, wrapped */
}

/*
 * The body frame: a main character walking +x while it glances to its
 * left has the reactor behind it in the walking frame, not off to one
 * side; standing, it keeps the frame of its walk; with frame_keep 0 the
 * frame is the look, as the paper has it.
 */
static void
test_body_frame(void **state)
{
	struct pm_track tm = { 0 }, tr = { 0 }, tl = { 0 }, tq = { 0 };
	struct pm_frame f, g;
	struct pm_pose m = { 0, 0, 0 }, r = { -8, 0, 0 };

	(void)state;
	tm.frame_keep = exp(-1.0 / 40);	/* one second at 40 samples/s */
	for (int i = 0; i < 80; i++) {
		m.x += 0.5;
		r.x += 0.5;
		/* Two seconds of walking, glancing 1 rad left at the end. */
		m.dir = i >= 70 ? 1.0 : 0;
		pm_frame_compute(&f, &m, &r, &tm, &tr, 0.01);
		pm_frame_compute(&g, &m, &r, &tl, &tq, 0.01);
	}
	close_to(f.frame_main, 0, 1e-9);
	close_to(f.rel_fwd, -8, 1e-9);
	close_to(f.rel_left, 0, 1e-9);
	/* The look frame puts the reactor behind and to the right. */
	close_to(g.frame_main, 1.0, EPS);
	close_to(g.rel_left, 8 * sin(1.0), 1e-9);

	/* Turning: the frame follows the walk, a smoothed step behind. */
	for (int i = 0; i < 4; i++) {
		m.y += 0.5;
		pm_frame_compute(&f, &m, &r, &tm, &tr, 0.01);
	}
	assert_true(f.frame_main > 0.01 && f.frame_main < PM_PI / 2 - 0.1);
	for (int i = 0; i < 400; i++) {
		m.y += 0.5;
		pm_frame_compute(&f, &m, &r, &tm, &tr, 0.01);
	}
	close_to(f.frame_main, PM_PI / 2, 1e-3);
	/* Standing, glancing about: the frame stays where the walk went. */
	for (int i = 0; i < 200; i++) {
		m.dir = i % 2 ? -2 : 2;
		pm_frame_compute(&f, &m, &r, &tm, &tr, 0.01);
	}
	close_to(f.frame_main, PM_PI / 2, 1e-3);
}

/* Normalised look: sideways and backing up, and velocity of both. */
static void
test_normalised_look(void **state)
{
	struct pm_track tm = { 0 }, tr = { 0 };
	struct pm_frame f;
	struct pm_pose m = { 0, 0, PM_PI / 2 }, r = { 20, 0, 0 };

	(void)state;
	pm_frame_compute(&f, &m, &r, &tm, &tr, 0.01);
	/* Main moves +x looking +y (sideways); reactor backs up along -x. */
	m.x += 1;
	r.x -= 0.5;
	pm_frame_compute(&f, &m, &r, &tm, &tr, 0.01);
	close_to(f.speed_main, 1, EPS);
	close_to(f.speed_reactor, 0.5, EPS);
	close_to(f.mdir_main, 0, EPS);
	close_to(f.norm_look_main, PM_PI / 2, EPS);
	close_to(f.mdir_reactor, PM_PI, 1e-9);
	close_to(fabs(f.norm_look_reactor), PM_PI, 1e-9);
	close_to(f.ddir_main, -PM_PI / 2, EPS);	/* first move: from the look */
}

/* The vectors the metrics compare, and which dimensions are angles. */
static void
test_vectors(void **state)
{
	struct pm_frame f = { .speed_main = 1, .speed_reactor = 2,
	    .rel_fwd = 3, .rel_left = 4, .rel_look = 0.5,
	    .norm_look_reactor = 0.25, .ddir_reactor = -0.125 };
	float s[PM_DIMS], c[PM_DIMS];

	(void)state;
	pm_situation_vector(&f, 0, s);
	pm_coherence_vector(&f, c);
	assert_true(s[0] == 3 && s[1] == 4 && s[2] == 0.5f && s[3] == 1 &&
	    s[4] == 2);
	assert_true(c[0] == 0.25f && c[1] == -0.125f && c[2] == 3 &&
	    c[3] == 4 && c[4] == 2);
	assert_int_equal(pm_situation_angle[2], 1);
	assert_int_equal(pm_situation_angle[0] + pm_situation_angle[1] +
	    pm_situation_angle[3] + pm_situation_angle[4], 0);
	assert_int_equal(pm_coherence_angle[0] + pm_coherence_angle[1], 2);
	assert_int_equal(pm_coherence_angle[2] + pm_coherence_angle[3] +
	    pm_coherence_angle[4], 0);
	close_to(pm_wrapf(3.0f - -3.0f), 6.0 - PM_TWO_PI, 1e-6);
	close_to(pm_wrapf(-3.0f - 3.0f), PM_TWO_PI - 6.0, 1e-6);
}

/* Spreads: plain standard deviation, and circular across +-pi. */
static void
test_spread(void **state)
{
	const double lin[] = { 1, 2, 3, 4 };
	const double ang[] = { PM_PI - 0.1, -PM_PI + 0.1, PM_PI - 0.1,
	    -PM_PI + 0.1 };

	(void)state;
	close_to(pm_spread(lin, 4, 0), sqrt(1.25), EPS);
	close_to(pm_spread(ang, 4, 1), 0.1, 1e-9);
	close_to(pm_spread(lin, 0, 0), 0, 0);
}

/*
 * Training scales each feature by its spread: a reactor that swings 2
 * units ahead and behind weighs relative position by 1/4, whatever the
 * unit, and a feature that never varies gets its floor, not infinity.
 * (Relative positions as they are: near_scale 0.)
 */
static void
test_training_scales(void **state)
{
	enum { N = 200 };
	struct pm_pose m[N], r[N];
	struct pm_behavior *b;
	struct pm_params p;

	(void)state;
	for (int i = 0; i < N; i++) {
		m[i] = (struct pm_pose){ 50, 30, 0 };
		r[i] = (struct pm_pose){ 50 + (i % 2 ? 2 : -2), 30, 0 };
	}
	pm_params_default(&p);
	p.near_scale = 0;
	assert_int_equal(pm_behavior_new(&b, m, r, N, &p), PM_OK);
	close_to(b->w_sit[0], 0.25, 1e-6);	/* rel_fwd: sd 2 */
	close_to(b->w_sit[1], 1 / 0.25, 1e-6);	/* rel_left: floor 0.5 */
	close_to(b->w_sit[2], 1 / 0.0025, 1e-3); /* rel_look: floor 0.05 */
	assert_true(isfinite(b->w_sit[3]) && b->w_sit[3] > 0);
	pm_behavior_free(b);

	/* Shorter than the window, or not finite: refused. */
	assert_int_equal(pm_behavior_new(&b, m, r, 40, NULL), PM_ERR_SHORT);
	assert_null(b);
	r[7].dir = NAN;
	assert_int_equal(pm_behavior_new(&b, m, r, N, NULL), PM_ERR_VALUE);
	assert_null(b);
}

/* How far ahead an offset d straight ahead is matched, near_scale 5. */
static double
drawn_in(double d)
{
	struct pm_frame f = { .rel_fwd = d };
	float v[PM_DIMS];

	pm_situation_vector(&f, 5, v);
	return v[0];
}

/*
 * near_scale draws relative positions in, d to d * s / (s + d), keeping
 * their direction; 0 leaves them.
 */
static void
test_near_scale(void **state)
{
	struct pm_frame f = { .rel_fwd = 6, .rel_left = 8 };	/* d = 10 */
	float v[PM_DIMS];

	(void)state;
	pm_situation_vector(&f, 5, v);
	close_to(v[0], 6 * 5.0 / 15, 1e-6);
	close_to(v[1], 8 * 5.0 / 15, 1e-6);
	/* One unit nearer counts for more near than far. */
	assert_true(drawn_in(3) - drawn_in(2) > 10 * (drawn_in(41) -
	    drawn_in(40)));
	f.rel_fwd = 41;
	f.rel_left = 0;
	pm_situation_vector(&f, 0, v);
	assert_true(v[0] == 41 && v[1] == 0);
}

static void
test_params(void **state)
{
	struct pm_params p;

	(void)state;
	pm_params_default(&p);
	assert_int_equal(pm_params_check(&p), PM_OK);
	assert_int_equal(p.window, 40);
	close_to(p.rate, 40, 0);
	close_to(p.balance_target, 0.5, 0);
	assert_int_equal(p.smooth, 1);
	assert_int_equal(p.look_mode, PM_LOOK_AUTO);
	assert_int_equal(p.haar_levels, 4);
	assert_int_equal(p.detail_patch, 16);
	/* The paper's own values, where the defaults depart from them. */
	pm_params_paper(&p);
	assert_int_equal(pm_params_check(&p), PM_OK);
	assert_int_equal(p.window, 40);
	assert_int_equal(p.smooth, 3);
	assert_int_equal(p.look_mode, PM_LOOK_NORMALISED);
	close_to(p.detail_gain, 1, 0);
	close_to(p.look_lag, 0, 0);
	close_to(p.w_present, 0, 0);
	p.look_lag = -1;
	assert_int_equal(pm_params_check(&p), PM_ERR_PARAM);
	pm_params_paper(&p);
	p.w_present = NAN;
	assert_int_equal(pm_params_check(&p), PM_ERR_PARAM);
	p.window = 0;
	assert_int_equal(pm_params_check(&p), PM_ERR_PARAM);
	pm_params_default(&p);
	p.balance_target = 1;
	assert_int_equal(pm_params_check(&p), PM_ERR_PARAM);
	pm_params_default(&p);
	p.rate = NAN;
	assert_int_equal(pm_params_check(&p), PM_ERR_PARAM);
	assert_non_null(pm_strerror(PM_ERR_SHORT));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_wrap),
		cmocka_unit_test(test_track),
		cmocka_unit_test(test_delta_direction_wraps),
		cmocka_unit_test(test_relative_position_and_look),
		cmocka_unit_test(test_normalised_look),
		cmocka_unit_test(test_body_frame),
		cmocka_unit_test(test_vectors),
		cmocka_unit_test(test_spread),
		cmocka_unit_test(test_training_scales),
		cmocka_unit_test(test_near_scale),
		cmocka_unit_test(test_params),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
