/* SPDX-License-Identifier: ISC */
/*
 * test-start.c - a reactor started far from where its training starts
 * eases in: no faster than its demonstrator ever went, sped up or turned
 * its look, and then it plays as it would; a start where it would have
 * started anyway changes nothing.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "engine/puppetmaster.h"
#include "puppeteer.h"

enum { NT = 40 * 40, NI = 20 * 40, RATE = 40 };

/* A behaviour trained on a wandering path, and a new path. */
struct fixture {
	struct pm_pose tm[NT], tr[NT], im[NI];
	struct pm_behavior *b;
};

/* The demonstrator's tops, per step: step, change of step, turn. */
struct tops {
	double step, accel, turn;
};

static struct tops
tops_of(const struct pm_pose *r, size_t n)
{
	struct tops t = { 0, 0, 0 };
	double last = 0;

	for (size_t i = 1; i < n; i++) {
		double v = hypot(r[i].x - r[i - 1].x, r[i].y - r[i - 1].y);

		t.step = fmax(t.step, v);
		t.accel = fmax(t.accel, fabs(v - last));
		t.turn = fmax(t.turn, fabs(pm_wrap(r[i].dir - r[i - 1].dir)));
		last = v;
	}
	return t;
}

static struct fixture *
fixture_new(enum puppeteer_kind kind)
{
	struct fixture *f = calloc(1, sizeof *f);

	assert_non_null(f);
	path_wander(f->tm, NT, RATE, PUP_STAGE_W, PUP_STAGE_H, 21);
	path_wander(f->im, NI, RATE, PUP_STAGE_W, PUP_STAGE_H, 22);
	puppeteer_react(kind, f->tm, NT, RATE, NULL, 23, f->tr);
	assert_int_equal(pm_behavior_new(&f->b, f->tm, f->tr, NT, NULL),
	    PM_OK);
	return f;
}

static void
fixture_free(struct fixture *f)
{
	pm_behavior_free(f->b);
	free(f);
}

/* The reactor's poses along the new path, from start (NULL: its own). */
static void
run(const struct fixture *f, const struct pm_pose *start,
    struct pm_pose *out)
{
	struct pm_synth *s;

	assert_int_equal(pm_synth_new(&s, f->b, start), PM_OK);
	for (size_t i = 0; i < NI; i++)
		pm_synth_step(s, &f->im[i], &out[i], NULL);
	pm_synth_free(s);
}

/*
 * From the corner farthest from where the reactor would start, looking
 * away from it, every kind: while it arrives (farther from the main
 * character than its demonstrator ever was) it keeps to the
 * demonstrator's tops (it used to cross the stage at 137 units/s), and
 * the follower then plays a follower, at the end as near the main
 * character as its demonstrator ever was.
 */
static void
test_far_start_eases_in(void **state)
{
	static const enum puppeteer_kind kinds[] = { PUP_FOLLOWER,
	    PUP_AVOIDER, PUP_CIRCLER, PUP_BULLY, PUP_AFRAID };
	static struct pm_pose out[NI], own[NI];

	(void)state;
	for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
		struct fixture *f = fixture_new(kinds[k]);
		struct tops t = tops_of(f->tr, NT);
		struct pm_pose start;
		double last = 0, far = 0, d;

		run(f, NULL, own);
		start.x = own[0].x < PUP_STAGE_W / 2 ? PUP_STAGE_W - 2 : 2;
		start.y = own[0].y < PUP_STAGE_H / 2 ? PUP_STAGE_H - 2 : 2;
		start.dir = atan2(start.y - own[0].y, start.x - own[0].x);
		run(f, &start, out);
		assert_true(out[0].x == start.x && out[0].y == start.y);
		for (size_t i = 0; i < NT; i++)
			far = fmax(far, hypot(f->tr[i].x - f->tm[i].x,
			    f->tr[i].y - f->tm[i].y));
		/* Arriving: farther than its demonstrator ever was. */
		for (size_t i = 1; i < NI && hypot(out[i - 1].x -
		    f->im[i - 1].x, out[i - 1].y - f->im[i - 1].y) > far; i++) {
			double v = hypot(out[i].x - out[i - 1].x,
			    out[i].y - out[i - 1].y);

			/* The engine's tops are floats: a little over. */
			if (v > t.step * 1.001 || fabs(v - last) > t.accel * 1.001 ||
			    fabs(pm_wrap(out[i].dir - out[i - 1].dir)) >
			    t.turn * 1.001)
				fail_msg("%s, step %zu: %.2f units/s (top %.2f), "
				    "change %.2f (top %.2f), turn %.2f rad/s "
				    "(top %.2f)", puppeteer_name(kinds[k]), i,
				    v * RATE, t.step * RATE,
				    fabs(v - last) * RATE, t.accel * RATE,
				    fabs(pm_wrap(out[i].dir - out[i - 1].dir)) *
				    RATE, t.turn * RATE);
			last = v;
		}
		if (kinds[k] == PUP_FOLLOWER) {
			d = hypot(out[NI - 1].x - f->im[NI - 1].x,
			    out[NI - 1].y - f->im[NI - 1].y);
			if (d > far)
				fail_msg("the follower ends %.1f units away, its "
				    "demonstrator at most %.1f", d, far);
		}
		fixture_free(f);
	}
}

/* Started where it would start anyway, it plays bit for bit the same. */
static void
test_own_start_changes_nothing(void **state)
{
	struct fixture *f = fixture_new(PUP_FOLLOWER);
	static struct pm_pose out[NI], own[NI];

	(void)state;
	run(f, NULL, own);
	run(f, &own[0], out);
	for (size_t i = 0; i < NI; i++)
		if (out[i].x != own[i].x || out[i].y != own[i].y ||
		    out[i].dir != own[i].dir)
			fail_msg("step %zu: %.4f,%.4f, not %.4f,%.4f", i,
			    out[i].x, out[i].y, own[i].x, own[i].y);
	fixture_free(f);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_far_start_eases_in),
		cmocka_unit_test(test_own_start_changes_nothing),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
