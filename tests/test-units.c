/* SPDX-License-Identifier: ISC */
/*
 * test-units.c - the engine does not depend on the world's units
 * (params.units): beyond the band of paces the defaults were chosen
 * for, a demonstration and a new path given in units 64 times larger,
 * or 1024 times smaller, play the same reaction in those units, bit for
 * bit (a power of two scales a double exactly), through the
 * synthesiser, a cast on a stage and the tuner; with the units fixed as
 * given (units 1, the paper's) they do not.  Within the band the units
 * are as given.  And the parameter's range.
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

#define RATE 40.0

static struct pup_demo *
demo_new(enum puppeteer_kind kind)
{
	static const uint64_t seeds[3] = { 31, 32, 33 };
	struct pup_demo *d = pup_demo_new(kind, 30 * 40, 20 * 40, RATE, seeds);

	assert_non_null(d);
	return d;
}

static struct pm_pose *
scaled(const struct pm_pose *p, size_t n, double f)
{
	struct pm_pose *q = malloc(n * sizeof *q);

	assert_non_null(q);
	for (size_t i = 0; i < n; i++)
		q[i] = (struct pm_pose){ f * p[i].x, f * p[i].y, p[i].dir };
	return q;
}

/*
 * The reaction to d's new path, in the world scaled by f: trained and
 * played there, on a 100 x 60 stage scaled alike if on_stage.  *units
 * gets what the behaviour learnt.
 */
static struct pm_pose *
play(const struct pup_demo *d, double f, const struct pm_params *p,
    int on_stage, double *units)
{
	struct pm_pose *tm = scaled(d->tm, d->nt, f);
	struct pm_pose *tr = scaled(d->tr, d->nt, f);
	struct pm_pose *im = scaled(d->im, d->ni, f);
	struct pm_pose *out = malloc(d->ni * sizeof *out);
	struct pm_behavior *b;

	assert_non_null(out);
	assert_int_equal(pm_behavior_new(&b, tm, tr, d->nt, p), PM_OK);
	*units = pm_behavior_units(b);
	if (on_stage) {
		struct pm_cast *c;

		assert_int_equal(pm_cast_new(&c, 1, 100 * f, 60 * f, 0),
		    PM_OK);
		assert_int_equal(pm_cast_add(c, b, NULL), PM_OK);
		for (size_t i = 0; i < d->ni; i++)
			pm_cast_step(c, &im[i], &out[i], NULL);
		pm_cast_free(c);
	} else {
		struct pm_synth *s;

		assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
		for (size_t i = 0; i < d->ni; i++)
			pm_synth_step(s, &im[i], &out[i], NULL);
		pm_synth_free(s);
	}
	pm_behavior_free(b);
	free(im);
	free(tr);
	free(tm);
	return out;
}

/* Mean distance between a and b scaled back by 1/f, in units of a. */
static double
apart(const struct pm_pose *a, const struct pm_pose *b, size_t n, double f)
{
	double sum = 0;

	for (size_t i = 0; i < n; i++)
		sum += hypot(b[i].x / f - a[i].x, b[i].y / f - a[i].y);
	return sum / (double)n;
}

static size_t
differing(const struct pm_pose *a, const struct pm_pose *b, size_t n,
    double f)
{
	size_t bad = 0;

	for (size_t i = 0; i < n; i++)
		bad += !(b[i].x == f * a[i].x && b[i].y == f * a[i].y &&
		    b[i].dir == a[i].dir);
	return bad;
}

/*
 * Learnt units: the same reaction, scaled, bit for bit; on a stage too.
 * From a world 4 times larger than the scripted one (a pace beyond the
 * band) 64 times larger still, and from one 4 times smaller 1024 times
 * smaller still.
 */
static void
test_learnt_units_scale(void **state)
{
	static const enum puppeteer_kind kinds[] = { PUP_AVOIDER, PUP_LOVER,
	    PUP_CIRCLER };
	static const double base[] = { 4, 0.25 }, f[] = { 64, 1.0 / 1024 };

	(void)state;
	for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
		struct pup_demo *d = demo_new(kinds[k]);

		for (int stage = 0; stage < 2; stage++)
			for (size_t j = 0; j < 2; j++) {
				double u1, uf;
				struct pm_pose *one = play(d, base[j], NULL,
				    stage, &u1);
				struct pm_pose *far = play(d, base[j] * f[j],
				    NULL, stage, &uf);

				print_message("%s, %s, x%g: units %.4f, x%g "
				    "more: %g\n", puppeteer_name(kinds[k]),
				    stage ? "stage" : "open", base[j], u1,
				    f[j], uf);
				assert_true(base[j] > 1 ? u1 > 2 : u1 < 0.5);
				assert_true(uf == f[j] * u1);
				assert_int_equal(differing(one, far, d->ni,
				    f[j]), 0);
				free(far);
				free(one);
			}
		pup_demo_free(d);
	}
}

/*
 * Within the band the units are as given: the scripted world learns 1
 * and plays as units 1 plays, bit for bit; a little beyond it, a little
 * more than 1 (no jump at the band's edge).
 */
static void
test_band(void **state)
{
	struct pup_demo *d = demo_new(PUP_FOLLOWER);
	struct pm_params p;
	double u, ug, u2;
	struct pm_pose *learnt, *given;

	(void)state;
	pm_params_default(&p);
	p.units = 1;
	learnt = play(d, 1, NULL, 1, &u);
	given = play(d, 1, &p, 1, &ug);
	assert_true(u == 1 && ug == 1);
	assert_int_equal(differing(learnt, given, d->ni, 1), 0);
	free(given);
	free(learnt);
	free(play(d, 1.2, NULL, 0, &u));
	free(play(d, 1.5 * 1.2, NULL, 0, &u2));
	print_message("units at x1.2: %g, at x1.8: %g\n", u, u2);
	assert_true(u == 1);
	assert_true(u2 > 1 && u2 < 1.5);
	pup_demo_free(d);
}

/*
 * Units as given (1, the paper's): the same demonstration in metres
 * instead of centimetres plays another reaction.  The avoider keeps far
 * off, where near_scale and side_scale shape its targets.
 */
static void
test_given_units_do_not_scale(void **state)
{
	struct pup_demo *d = demo_new(PUP_AVOIDER);
	struct pm_params p;
	double u1, uf, off;
	struct pm_pose *one, *small;

	(void)state;
	pm_params_default(&p);
	p.units = 1;
	one = play(d, 1, &p, 1, &u1);
	small = play(d, 1.0 / 64, &p, 1, &uf);
	off = apart(one, small, d->ni, 1.0 / 64);
	print_message("units 1: x1/64 plays %.2f units off on the mean\n",
	    off);
	assert_true(u1 == 1 && uf == 1);
	assert_true(off > 2);
	free(small);
	free(one);
	pup_demo_free(d);
}

/* The tuner chooses the same, whatever the units. */
static void
test_tuning_scales(void **state)
{
	struct pup_demo *d = demo_new(PUP_BULLY);
	struct pm_pose *tm = scaled(d->tm, d->nt, 4);
	struct pm_pose *tr = scaled(d->tr, d->nt, 4);
	struct pm_pose *tm64 = scaled(d->tm, d->nt, 4 * 64);
	struct pm_pose *tr64 = scaled(d->tr, d->nt, 4 * 64);
	struct pm_params a, b;
	struct pm_tune_report ra, rb;

	(void)state;
	pm_params_default(&a);
	pm_params_default(&b);
	assert_int_equal(pm_tune(tm, tr, NULL, d->nt, &a, 8, &ra), PM_OK);
	assert_int_equal(pm_tune(tm64, tr64, NULL, d->nt, &b, 8, &rb), PM_OK);
	print_message("held-out %.4f -> %.4f, x64 %.4f -> %.4f\n",
	    ra.base_score, ra.score, rb.base_score, rb.score);
	assert_true(ra.score == rb.score && ra.base_score == rb.base_score);
	assert_int_equal(memcmp(&a, &b, sizeof a), 0);
	free(tr64);
	free(tm64);
	free(tr);
	free(tm);
	pup_demo_free(d);
}

/* A main character that never moves leaves the units as given. */
static void
test_still_main(void **state)
{
	struct pup_demo *d = demo_new(PUP_AFRAID);
	struct pm_behavior *b;

	(void)state;
	for (size_t i = 0; i < d->nt; i++)
		d->tm[i] = d->tm[0];
	assert_int_equal(pm_behavior_new(&b, d->tm, d->tr, d->nt, NULL),
	    PM_OK);
	assert_true(pm_behavior_units(b) == 1);
	pm_behavior_free(b);
	pup_demo_free(d);
}

/* -1 learns, 1e-9 and more are taken as they are, the rest refused. */
static void
test_range(void **state)
{
	struct pup_demo *d = demo_new(PUP_FOLLOWER);
	struct pm_behavior *b;
	struct pm_params p;
	char why[256];
	static const double bad[] = { 0, -0.5, -2, -1e-9, 1e-10, NAN, INFINITY };

	(void)state;
	pm_params_default(&p);
	assert_true(p.units == -1);
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		assert_int_equal(pm_params_set(&p, "units", bad[i]),
		    PM_ERR_PARAM);
		p.units = bad[i];
		assert_int_equal(pm_params_explain(&p, why, sizeof why),
		    PM_ERR_PARAM);
		if (strstr(why, "units") == NULL ||
		    strstr(why, "-1 or at least 1e-09") == NULL)
			fail_msg("%s", why);
		assert_int_equal(pm_behavior_new(&b, d->tm, d->tr, d->nt, &p),
		    PM_ERR_PARAM);
	}
	assert_int_equal(pm_params_set(&p, "units", 2.5), PM_OK);
	assert_int_equal(pm_behavior_new(&b, d->tm, d->tr, d->nt, &p), PM_OK);
	assert_true(pm_behavior_units(b) == 2.5);
	pm_behavior_free(b);
	assert_int_equal(pm_params_set(&p, "units", -1), PM_OK);
	assert_int_equal(pm_behavior_new(&b, d->tm, d->tr, d->nt, &p), PM_OK);
	/* The scripted main character walks at about the defaults' pace. */
	assert_true(pm_behavior_units(b) > 0.7 && pm_behavior_units(b) < 1.4);
	pm_behavior_free(b);
	pup_demo_free(d);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_learnt_units_scale),
		cmocka_unit_test(test_band),
		cmocka_unit_test(test_given_units_do_not_scale),
		cmocka_unit_test(test_tuning_scales),
		cmocka_unit_test(test_still_main),
		cmocka_unit_test(test_range),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
