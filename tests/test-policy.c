/* SPDX-License-Identifier: ISC */
/*
 * test-policy.c - the reaction policy learnt from a demonstration
 * (params.policy 1), through the public API: an avoider taught by a
 * demonstrator who fled steps away when a main character comes at it,
 * and keeps the distance it was shown; the same input gives the same
 * output; the stage it sees the walls of is the training's, or a
 * cast's own; a follower shown a slow main character keeps to its
 * distance on a faster one.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "engine/puppetmaster.h"
#include "puppeteer.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define RATE	40.0
#define TRAIN_S	60.0
#define PLAY_S	20.0
#define WALK	8.0	/* units/s: the main character coming at it */
#define WARM_S	2.0	/* s left out, as the fidelity benchmark does */

/*
 * An avoider's demonstration, trained with params.policy as given, on a
 * stage of w x h (0: unknown).
 */
static struct pm_behavior *
avoider_on(int policy, double w, double h, double *nearest)
{
	size_t n = (size_t)(TRAIN_S * RATE);
	struct pm_pose *m = malloc(n * sizeof *m), *r = malloc(n * sizeof *r);
	struct pm_behavior *b;
	struct pm_params p;

	assert_non_null(m);
	assert_non_null(r);
	pm_params_default(&p);
	p.policy = policy;
	p.stage_w = w;
	p.stage_h = h;
	path_wander(m, n, RATE, PUP_STAGE_W, PUP_STAGE_H, 300);
	puppeteer_react(PUP_AVOIDER, m, n, RATE, NULL, 10001, r);
	*nearest = INFINITY;
	for (size_t i = (size_t)(WARM_S * RATE); i < n; i++)
		*nearest = fmin(*nearest, hypot(r[i].x - m[i].x,
		    r[i].y - m[i].y));
	assert_int_equal(pm_behavior_new(&b, m, r, n, &p), PM_OK);
	free(m);
	free(r);
	return b;
}

/* The same with no stage. */
static struct pm_behavior *
avoider(int policy, double *nearest)
{
	return avoider_on(policy, 0, 0, nearest);
}

/*
 * Play b for PLAY_S on the stage against a main character at the
 * centre, standing (walk 0) or walking at the reactor (1); m and r get
 * the poses.
 */
static void
play(const struct pm_behavior *b, int walk, struct pm_pose *m,
    struct pm_pose *r, size_t n)
{
	struct pm_cast *c;
	struct pm_step_info info;

	assert_int_equal(pm_cast_new(&c, 1, PUP_STAGE_W, PUP_STAGE_H, 0),
	    PM_OK);
	assert_int_equal(pm_cast_add(c, b, NULL), PM_OK);
	m[0] = (struct pm_pose){ PUP_STAGE_W / 2, PUP_STAGE_H / 2, 0 };
	for (size_t i = 0; i < n; i++) {
		if (i > 0) {
			double dx = r[i - 1].x - m[i - 1].x;
			double dy = r[i - 1].y - m[i - 1].y, d = hypot(dx, dy);

			m[i] = m[i - 1];
			if (walk && d > 1) {
				m[i].x += WALK / RATE * dx / d;
				m[i].y += WALK / RATE * dy / d;
				m[i].dir = atan2(dy, dx);
			}
		}
		pm_cast_step(c, &m[i], &r[i], &info);
	}
	pm_cast_free(c);
}

/*
 * Flight, as the fidelity benchmark counts it: of the steps after the
 * first seconds with the main character within NEAR, the share on which
 * the reactor steps away faster than RUN (over SPAN steps); standing,
 * *still gets its mean speed away.
 */
#define NEAR	32.0	/* units */
#define RUN	10.0	/* units/s */
#define SPAN	4	/* steps */
static double
flight(const struct pm_pose *m, const struct pm_pose *r, size_t n,
    double *still)
{
	size_t near = 0, fled = 0, from = (size_t)(WARM_S * RATE);

	*still = 0;
	for (size_t i = from; i < n; i++) {
		double ux = r[i - SPAN].x - m[i - SPAN].x;
		double uy = r[i - SPAN].y - m[i - SPAN].y, d = hypot(ux, uy);
		double away = d > 1e-6 ? RATE / SPAN * ((r[i].x -
		    r[i - SPAN].x) * ux + (r[i].y - r[i - SPAN].y) * uy) / d : 0;

		*still += away / (double)(n - from);
		if (d < NEAR) {
			near++;
			fled += away > RUN;
		}
	}
	return near > 0 ? (double)fled / (double)near : 0;
}

/* The share of steps after the first seconds nearer than d. */
static double
nearer(const struct pm_pose *m, const struct pm_pose *r, size_t n, double d)
{
	size_t near = 0, from = (size_t)(WARM_S * RATE);

	for (size_t i = from; i < n; i++)
		near += hypot(r[i].x - m[i].x, r[i].y - m[i].y) < d;
	return (double)near / (double)(n - from);
}

/*
 * Approached, the avoider runs from it on a good share of the steps it
 * is within reach, as its demonstrator did; with the main character
 * standing it hardly moves away at all.  The paper's matching (policy
 * 0) on the same take waits to be caught: it runs on fewer.
 */
static void
test_flees_when_approached(void **state)
{
	size_t n = (size_t)(PLAY_S * RATE);
	struct pm_pose *m = malloc(n * sizeof *m), *r = malloc(n * sizeof *r);
	double d, still[2], away, share[2];

	(void)state;
	for (int policy = 0; policy < 2; policy++) {
		struct pm_behavior *b = avoider(policy, &d);

		play(b, 0, m, r, n);
		flight(m, r, n, &still[policy]);
		play(b, 1, m, r, n);
		share[policy] = flight(m, r, n, &away);
		pm_behavior_free(b);
	}
	print_message("runs on %.0f%% of the steps within reach (matching "
	    "%.0f%%); away %.2f units/s from a standing main character\n",
	    100 * share[1], 100 * share[0], still[1]);
	assert_true(share[1] >= 0.3);
	assert_true(fabs(still[1]) < 2);
	assert_true(share[0] < share[1] - 0.1);
	free(m);
	free(r);
}

/*
 * The demonstration never came nearer than D after its first seconds:
 * nor does the policy, standing or approached, on more than a few
 * steps.  The paper's matching (policy 0) was caught on most of them.
 */
static void
test_keeps_its_distance(void **state)
{
	size_t n = (size_t)(PLAY_S * RATE);
	struct pm_pose *m = malloc(n * sizeof *m), *r = malloc(n * sizeof *r);
	double share[2][2], d;

	(void)state;
	for (int policy = 0; policy < 2; policy++) {
		struct pm_behavior *b = avoider(policy, &d);

		for (int walk = 0; walk < 2; walk++) {
			play(b, walk, m, r, n);
			share[policy][walk] = nearer(m, r, n, d);
		}
		pm_behavior_free(b);
	}
	print_message("nearer than %.1f: matching %.0f%% standing, %.0f%% "
	    "approached; policy %.0f%%, %.0f%%\n", d, 100 * share[0][0],
	    100 * share[0][1], 100 * share[1][0], 100 * share[1][1]);
	assert_true(d > 10);
	assert_true(share[1][0] <= 0.05);
	assert_true(share[1][1] <= 0.25);
	/* The check can tell: the matching is caught. */
	assert_true(share[0][1] > 0.5);
	free(m);
	free(r);
}

/* The same take and path give the same poses, reactor by reactor. */
static void
test_deterministic(void **state)
{
	size_t n = (size_t)(PLAY_S * RATE);
	struct pm_pose *m = malloc(n * sizeof *m);
	struct pm_pose *r[2] = { malloc(n * sizeof **r), malloc(n * sizeof **r) };
	double d;

	(void)state;
	path_wander(m, n, RATE, PUP_STAGE_W, PUP_STAGE_H, 77);
	for (int k = 0; k < 2; k++) {
		struct pm_behavior *b = avoider(1, &d);
		struct pm_synth *s;
		struct pm_step_info info;

		assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
		for (size_t i = 0; i < n; i++)
			pm_synth_step(s, &m[i], &r[k][i], &info);
		pm_synth_free(s);
		pm_behavior_free(b);
	}
	assert_memory_equal(r[0], r[1], n * sizeof *r[0]);
	/* And it moved: a reactor that stood still is deterministic too. */
	assert_true(hypot(r[0][n - 1].x - r[0][0].x,
	    r[0][n - 1].y - r[0][0].y) > 1);
	free(r[0]);
	free(r[1]);
	free(m);
}

/* Mean size of the second difference of the positions, from row from. */
static double
path_jerk(const struct pm_pose *r, size_t from, size_t n)
{
	double sum = 0;

	for (size_t i = from + 1; i + 1 < n; i++)
		sum += hypot(r[i + 1].x - 2 * r[i].x + r[i - 1].x,
		    r[i + 1].y - 2 * r[i].y + r[i - 1].y);
	return sum / (double)(n - from - 2);
}

/* What a path is measured by: rows from .. n of r. */
typedef double (*measure_fn)(const struct pm_pose *r, size_t from,
    size_t n);

/*
 * A follower's policy trained on one path and its puppeteer (with the
 * hand's tremor times tremor), played on another: measure of its path
 * over its puppeteer's there, after the first seconds; *gap gets how
 * far from the main character it ended.
 */
static double
follow_unseen(double tremor, measure_fn measure, double *gap)
{
	size_t n = (size_t)(TRAIN_S * RATE), from = (size_t)(WARM_S * RATE);
	struct pm_pose *m = malloc(n * sizeof *m), *r = malloc(n * sizeof *r);
	struct pm_pose *e = malloc(n * sizeof *e);
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_step_info info;
	struct pm_params p;
	double ratio;

	assert_non_null(m);
	assert_non_null(r);
	assert_non_null(e);
	assert_int_equal(puppeteer_set_tremor(tremor), 0);
	pm_params_default(&p);
	p.policy = 1;
	path_wander(m, n, RATE, PUP_STAGE_W, PUP_STAGE_H, 300);
	puppeteer_react(PUP_FOLLOWER, m, n, RATE, NULL, 10001, r);
	assert_int_equal(pm_behavior_new(&b, m, r, n, &p), PM_OK);
	path_wander(m, n, RATE, PUP_STAGE_W, PUP_STAGE_H, 310);
	puppeteer_react(PUP_FOLLOWER, m, n, RATE, NULL, 10011, r);
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	for (size_t i = 0; i < n; i++)
		pm_synth_step(s, &m[i], &e[i], &info);
	pm_synth_free(s);
	pm_behavior_free(b);
	assert_int_equal(puppeteer_set_tremor(1), 0);
	ratio = measure(e, from, n) / measure(r, from, n);
	*gap = hypot(e[n - 1].x - m[n - 1].x, e[n - 1].y - m[n - 1].y);
	free(m);
	free(r);
	free(e);
	return ratio;
}

/*
 * A follower shown by a demonstrator without tremor, played on a new
 * path: where the policy changes the row it plays, the step must not
 * kick (inertialization), so its path is about as smooth as the
 * demonstrator's own on that path.  Playing each row's step as it is,
 * the follower's path jerk was 1.3 to 1.5 times its puppeteer's.
 */
static void
test_smooth_at_a_change_of_source(void **state)
{
	double gap, ratio;

	(void)state;
	ratio = follow_unseen(0, path_jerk, &gap);
	print_message("path jerk %.2f times the demonstrator's\n", ratio);
	assert_true(ratio < 1.2);
	/* And it followed: a reactor that stood still would be smooth. */
	assert_true(gap < 30);
}

/*
 * Play b along m (n rows) into r: alone (w 0), or in a cast of one on a
 * w x h stage.
 */
static void
drive(const struct pm_behavior *b, double w, double h,
    const struct pm_pose *m, struct pm_pose *r, size_t n)
{
	struct pm_cast *c = NULL;
	struct pm_synth *s = NULL;
	struct pm_step_info info;
	/* On the stage, off the main character's start. */
	struct pm_pose start = { PUP_STAGE_W / 2, PUP_STAGE_H / 2, 0 };

	if (w > 0) {
		assert_int_equal(pm_cast_new(&c, 1, w, h, 0), PM_OK);
		assert_int_equal(pm_cast_add(c, b, &start), PM_OK);
	} else
		assert_int_equal(pm_synth_new(&s, b, &start), PM_OK);
	for (size_t i = 0; i < n; i++)
		if (c != NULL)
			pm_cast_step(c, &m[i], &r[i], &info);
		else
			pm_synth_step(s, &m[i], &r[i], &info);
	pm_cast_free(c);
	pm_synth_free(s);
}

/* Rows from the start on which r stays within the w x h stage. */
static size_t
rows_on_stage(const struct pm_pose *r, size_t n, double w, double h)
{
	size_t i = 0;

	while (i < n && r[i].x > 0 && r[i].x < w && r[i].y > 0 && r[i].y < h)
		i++;
	return i;
}

/*
 * The policy sees the walls of the stage it plays on: trained knowing
 * the stage, alone it plays on the training's (as a cast of that stage
 * does, while no wall has held it), and a cast on a larger stage plays
 * otherwise before any wall holds it.  Trained with the stage unknown,
 * the stage does not matter until a wall holds the reactor.
 */
static void
test_walls_of_the_live_stage(void **state)
{
	size_t n = (size_t)(PLAY_S * RATE), on;
	struct pm_pose *m = malloc(n * sizeof *m);
	struct pm_pose *r[3] = { malloc(n * sizeof **r),
	    malloc(n * sizeof **r), malloc(n * sizeof **r) };
	struct pm_behavior *b;
	double d;

	(void)state;
	path_wander(m, n, RATE, PUP_STAGE_W, PUP_STAGE_H, 77);
	b = avoider_on(1, PUP_STAGE_W, PUP_STAGE_H, &d);
	drive(b, 0, 0, m, r[0], n);
	drive(b, PUP_STAGE_W, PUP_STAGE_H, m, r[1], n);
	drive(b, 2 * PUP_STAGE_W, 2 * PUP_STAGE_H, m, r[2], n);
	pm_behavior_free(b);
	on = rows_on_stage(r[0], n, PUP_STAGE_W, PUP_STAGE_H);
	print_message("on the stage for %zu rows\n", on);
	assert_true(on > (size_t)RATE);
	assert_memory_equal(r[0], r[1], on * sizeof *r[0]);
	assert_memory_not_equal(r[1], r[2], on * sizeof *r[0]);

	b = avoider_on(1, 0, 0, &d);
	drive(b, PUP_STAGE_W, PUP_STAGE_H, m, r[1], n);
	drive(b, 2 * PUP_STAGE_W, 2 * PUP_STAGE_H, m, r[2], n);
	pm_behavior_free(b);
	on = rows_on_stage(r[1], n, PUP_STAGE_W, PUP_STAGE_H);
	assert_true(on > (size_t)RATE);
	assert_memory_equal(r[1], r[2], on * sizeof *r[1]);
	for (int k = 0; k < 3; k++)
		free(r[k]);
	free(m);
}

/*
 * The demonstration's last row has no row after it to play on, so a
 * state nearest it takes it again step after step.  Taken again, it is
 * still the row's step drawn to the row's distance: it was taken as a
 * change of source, whose offset keeps the last step, so the reactor
 * kept its last step for as long as the row (on the fidelity
 * benchmark's evaluation set 5500 a follower walked off into a corner
 * of the stage and stood there 20 s, 90 units from the main character).
 * Here a follower's take ends with it backing off slowly from a main
 * character standing, FAR away and more, the take's farthest rows;
 * played from farther still, the reactor stands where the row's step
 * off and its draw to the row's distance balance, a few units past it
 * (it kept backing off at 1 unit/s, 79 units away after 20 s).
 */
#define LAST_S	3.0	/* s */
#define FAR	60.0	/* units */
#define BACK	1.0	/* units/s */
static void
test_last_row_taken_again(void **state)
{
	size_t n = (size_t)(TRAIN_S * RATE), k = (size_t)(LAST_S * RATE);
	size_t play_n = (size_t)(PLAY_S * RATE);
	struct pm_pose *m = malloc(n * sizeof *m), *r = malloc(n * sizeof *r);
	/* The main character looking at the reactor, as in the take. */
	struct pm_pose stand = { 30, 30, 0 }, start = { 30 + FAR + 10, 30,
	    M_PI }, e, was = start;
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_step_info info;
	struct pm_params p;
	double d, speed;

	(void)state;
	assert_non_null(m);
	assert_non_null(r);
	pm_params_default(&p);
	p.policy = 1;
	path_wander(m, n, RATE, PUP_STAGE_W, PUP_STAGE_H, 300);
	puppeteer_react(PUP_FOLLOWER, m, n, RATE, NULL, 10001, r);
	for (size_t i = n - k; i < n; i++) {
		double at = FAR + BACK * (double)(i - (n - k)) / RATE;

		m[i] = m[n - k];
		r[i].x = m[i].x + at * cos(m[i].dir);
		r[i].y = m[i].y + at * sin(m[i].dir);
		r[i].dir = m[i].dir + M_PI;
	}
	assert_int_equal(pm_behavior_new(&b, m, r, n, &p), PM_OK);
	assert_int_equal(pm_synth_new(&s, b, &start), PM_OK);
	for (size_t i = 0; i < play_n; i++) {
		if (i == play_n - (size_t)RATE)
			was = e;
		pm_synth_step(s, &stand, &e, &info);
	}
	pm_synth_free(s);
	pm_behavior_free(b);
	d = hypot(e.x - stand.x, e.y - stand.y);
	speed = hypot(e.x - was.x, e.y - was.y);
	print_message("%.1f units from the main character after %.0f s, "
	    "%.2f units/s (row %ld of %zu)\n", d, PLAY_S, speed,
	    info.source, n);
	assert_true(d > FAR && d < FAR + BACK * LAST_S + 5);
	assert_true(speed < 0.5);
	free(m);
	free(r);
}

/* Mean |second difference| of r's look from row from on, rad a step. */
static double
look_jitter(const struct pm_pose *r, size_t from, size_t n)
{
	double sum = 0;

	for (size_t i = from; i < n; i++)
		sum += fabs(remainder(r[i].dir - r[i - 1].dir, 2 * M_PI) -
		    remainder(r[i - 1].dir - r[i - 2].dir, 2 * M_PI));
	return sum / (double)(n - from);
}

/*
 * The look shakes and turns as its demonstrator's did: towards the main
 * character, the policy puts the source rows' own look texture (their
 * look less a short moving average) beside the eased look.  Eased
 * alone, a follower's look on a path it was not shown jittered 0.59
 * times its demonstrator's, too still; with its texture, 0.99 times.
 */
static void
test_look_texture(void **state)
{
	double gap, ratio;

	(void)state;
	ratio = follow_unseen(1, look_jitter, &gap);
	print_message("look jitter %.2f times the demonstrator's\n", ratio);
	assert_true(ratio > 0.75 && ratio < 1.33);
}

/* The pace a follower is shown at, and how far off it may keep. */
#define SHOWN		0.5
#define FOLLOW_OFF	2.5	/* units */

/*
 * How far, on average after the first seconds, a follower trained by
 * the puppeteer against train_m keeps from the main character of path
 * on other than the puppeteer does on it (n poses each), into *off.
 */
static void
follow_off(const struct pm_pose *train_m, const struct pm_pose *path,
    size_t n, double *off)
{
	struct pm_pose *r = malloc(n * sizeof *r), *e = malloc(n * sizeof *e);
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_step_info info;
	struct pm_params p;
	double sum = 0;
	size_t from = (size_t)(WARM_S * RATE);

	assert_non_null(r);
	assert_non_null(e);
	pm_params_default(&p);
	p.policy = 1;
	p.policy_answer = 1;
	/* One world: a slower pace must not be read as other units. */
	p.units = 1;
	puppeteer_react(PUP_FOLLOWER, train_m, n, RATE, NULL, 10001, r);
	assert_int_equal(pm_behavior_new(&b, train_m, r, n, &p), PM_OK);
	puppeteer_react(PUP_FOLLOWER, path, n, RATE, NULL, 10002, r);
	assert_int_equal(pm_synth_new(&s, b, &r[0]), PM_OK);
	for (size_t i = 0; i < n; i++)
		pm_synth_step(s, &path[i], &e[i], &info);
	pm_synth_free(s);
	pm_behavior_free(b);
	for (size_t i = from; i < n; i++)
		sum += fabs(hypot(e[i].x - path[i].x, e[i].y - path[i].y) -
		    hypot(r[i].x - path[i].x, r[i].y - path[i].y));
	*off = sum / (double)(n - from);
	free(r);
	free(e);
}

/*
 * A follower shown only a main character that walks at SHOWN times
 * its usual pace, played on a path at the full pace: its step answers
 * the faster main character as the demonstration's did around each
 * state (the gains learnt at training; params.policy_answer 1), so
 * that it keeps within FOLLOW_OFF of its puppeteer's distance on that
 * path, on average.  Each row's step alone (policy_answer 0, the
 * default), drawn to its distance, is 3.2 units off (0.8 shown the
 * full pace; with the answer 1.9 and 0.7).
 */
static void
test_answers_a_faster_main(void **state)
{
	size_t n = (size_t)(TRAIN_S * RATE);
	struct pm_pose *full = malloc(n * sizeof *full);
	struct pm_pose *slow = malloc(n * sizeof *slow);
	struct pm_pose *path = malloc(n * sizeof *path);
	double off_slow, off_full;

	(void)state;
	assert_non_null(full);
	assert_non_null(slow);
	assert_non_null(path);
	path_wander(full, n, RATE, PUP_STAGE_W, PUP_STAGE_H, 300);
	/* The same wander at SHOWN the pace: each row SHOWN of one on. */
	for (size_t i = 0; i < n; i++) {
		double at = SHOWN * (double)i, f = at - floor(at);
		size_t k = (size_t)at;

		slow[i] = full[k];
		if (k + 1 < n) {
			slow[i].x += f * (full[k + 1].x - full[k].x);
			slow[i].y += f * (full[k + 1].y - full[k].y);
		}
	}
	path_wander(path, n, RATE, PUP_STAGE_W, PUP_STAGE_H, 77);
	follow_off(slow, path, n, &off_slow);
	follow_off(full, path, n, &off_full);
	print_message("off its puppeteer's distance by %.2f units shown %.1f "
	    "of the pace, %.2f shown the full pace\n", off_slow, SHOWN,
	    off_full);
	assert_true(off_slow < FOLLOW_OFF);
	/* The check can tell: shown the full pace, it keeps to it. */
	assert_true(off_full < 1);
	free(full);
	free(slow);
	free(path);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_flees_when_approached),
		cmocka_unit_test(test_keeps_its_distance),
		cmocka_unit_test(test_deterministic),
		cmocka_unit_test(test_smooth_at_a_change_of_source),
		cmocka_unit_test(test_walls_of_the_live_stage),
		cmocka_unit_test(test_last_row_taken_again),
		cmocka_unit_test(test_look_texture),
		cmocka_unit_test(test_answers_a_faster_main),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
