/* SPDX-License-Identifier: ISC */
/*
 * test-params.c - the parameter table: defaults, the paper's set, the
 * checks naming the field, access by name, and callers built against a
 * shorter struct pm_params.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine/puppetmaster.h"

static void
test_version(void **state)
{
	unsigned major, minor, patch;

	(void)state;
	assert_string_equal(pm_version(), PM_VERSION);
	assert_string_equal(PM_VERSION, PACKAGE_VERSION);
	assert_int_equal(sscanf(PM_VERSION, "%u.%u.%u", &major, &minor,
	    &patch), 3);
	assert_int_equal(PM_VERSION_NUMBER, major * 10000 + minor * 100 +
	    patch);
}

/*
 * The table follows the struct: every field but size, in order, with no
 * gap that a forgotten double could fill.
 */
static void
test_table_covers_struct(void **state)
{
	const struct pm_param_info *q;
	size_t end = sizeof(size_t), width;

	(void)state;
	for (size_t i = 0; (q = pm_param_info(i)) != NULL; i++) {
		width = q->type == PM_PARAM_INT ? sizeof(int) : sizeof(double);
		assert_true(q->offset >= end);
		assert_true(q->offset - end < sizeof(double));
		end = q->offset + width;
	}
	assert_true(sizeof(struct pm_params) - end < sizeof(double));
}

/* Every entry's default and paper value is what the structs hold. */
static void
test_table(void **state)
{
	struct pm_params def, paper;
	const struct pm_param_info *q;
	double v;
	size_t i;

	(void)state;
	pm_params_default(&def);
	pm_params_paper(&paper);
	assert_int_equal(def.size, sizeof def);
	for (i = 0; (q = pm_param_info(i)) != NULL; i++) {
		assert_ptr_equal(pm_param_find(q->name), q);
		assert_true(q->doc != NULL && q->doc[0] != '\0');
		assert_true(q->min <= q->def && q->def <= q->max);
		assert_true(q->min <= q->paper && q->paper <= q->max);
		assert_int_equal(pm_params_get(&def, q->name, &v), PM_OK);
		assert_true(v == q->def);
		assert_int_equal(pm_params_get(&paper, q->name, &v), PM_OK);
		assert_true(v == q->paper);
	}
	assert_true(i > 20);
	assert_null(pm_param_find("size"));
	assert_null(pm_param_find("no_such"));
	/* Some the defaults depart from the paper on, and look_mode's. */
	assert_int_equal(def.look_mode, PM_LOOK_AUTO);
	assert_int_equal(paper.look_mode, PM_LOOK_NORMALISED);
	assert_int_equal(def.smooth, 1);
	assert_int_equal(paper.smooth, 3);
	assert_true(def.detail_gain == 0.1 && paper.detail_gain == 1);
	assert_true(def.drift_share == 0.67 && paper.drift_share == 0);
	assert_true(def.jump_ahead == 0.1 && paper.jump_ahead == 0);
	assert_true(def.blend_halflife == 0.1 && paper.blend_halflife == 0);
}

static void
test_set(void **state)
{
	struct pm_params p;
	double v;

	(void)state;
	pm_params_default(&p);
	assert_int_equal(pm_params_set(&p, "smooth", 7), PM_OK);
	assert_int_equal(p.smooth, 7);
	assert_int_equal(pm_params_set(&p, "look_lag", 0.25), PM_OK);
	assert_true(p.look_lag == 0.25);
	assert_int_equal(pm_params_get(&p, "look_lag", &v), PM_OK);
	assert_true(v == 0.25);
	/* Refused: unknown, out of range, not whole, NaN; p unchanged. */
	assert_int_equal(pm_params_set(&p, "smoth", 7), PM_ERR_PARAM);
	assert_int_equal(pm_params_set(&p, "smooth", 0), PM_ERR_PARAM);
	assert_int_equal(pm_params_set(&p, "smooth", 65), PM_ERR_PARAM);
	assert_int_equal(pm_params_set(&p, "smooth", 2.5), PM_ERR_PARAM);
	assert_int_equal(pm_params_set(&p, "rate", NAN), PM_ERR_PARAM);
	assert_int_equal(pm_params_set(&p, "look_mode", 3), PM_ERR_PARAM);
	assert_int_equal(p.smooth, 7);
	assert_true(p.rate == 40);
	assert_int_equal(pm_params_get(&p, "size", &v), PM_ERR_PARAM);
}

static void
test_check(void **state)
{
	struct pm_params p;
	char msg[200];

	(void)state;
	pm_params_default(&p);
	assert_null(pm_params_check_field(&p));
	assert_int_equal(pm_params_explain(&p, msg, sizeof msg), PM_OK);
	assert_string_equal(msg, "");

	p.smooth = 0;
	assert_int_equal(pm_params_check(&p), PM_ERR_PARAM);
	assert_string_equal(pm_params_check_field(&p), "smooth");
	assert_int_equal(pm_params_explain(&p, msg, sizeof msg),
	    PM_ERR_PARAM);
	assert_non_null(strstr(msg, "smooth is 0: an integer from 1 to 64"));

	pm_params_paper(&p);
	p.w_present = NAN;
	assert_string_equal(pm_params_check_field(&p), "w_present");
	pm_params_default(&p);
	p.balance_k0 = 200;
	assert_string_equal(pm_params_check_field(&p), "balance_k0");
	pm_params_explain(&p, msg, sizeof msg);
	assert_non_null(strstr(msg, "at most balance_kmax"));
	/* A message cut to the buffer is still a string. */
	assert_int_equal(pm_params_explain(&p, msg, 8), PM_ERR_PARAM);
	assert_int_equal(strlen(msg), 7);

	/* A struct never filled in, or from a newer header. */
	memset(&p, 0, sizeof p);
	assert_string_equal(pm_params_check_field(&p), "size");
	pm_params_default(&p);
	p.size = sizeof p + 8;
	assert_string_equal(pm_params_check_field(&p), "size");
	pm_params_explain(&p, msg, sizeof msg);
	assert_non_null(strstr(msg, "built against a newer puppetmaster.h"));
	p.size = 8;
	pm_params_explain(&p, msg, sizeof msg);
	assert_non_null(strstr(msg, "pm_params_default()"));
}

/*
 * A program built against an older header has a shorter struct: the
 * library reads only what it has, defaults the rest, and trains.
 */
static void
test_older_caller(void **state)
{
	struct pm_params p, full;
	struct pm_pose main_[60], reactor[60];
	struct pm_behavior *b;
	size_t older = offsetof(struct pm_params, smooth);

	(void)state;
	/* Garbage beyond the old size must not be read. */
	memset(&p, 0x7f, sizeof p);
	pm_params_init_default(&p, older);
	assert_int_equal(p.size, older);
	assert_true(p.rate == 40);
	p.window = 20;
	assert_int_equal(pm_params_check(&p), PM_OK);
	assert_int_equal(pm_params_set(&p, "smooth", 3), PM_ERR_PARAM);
	for (int i = 0; i < 60; i++) {
		main_[i] = (struct pm_pose){ i * 0.1, 0, 0 };
		reactor[i] = (struct pm_pose){ i * 0.1, 1, 0 };
	}
	assert_int_equal(pm_behavior_new(&b, main_, reactor, 60, &p), PM_OK);
	pm_params_default(&full);
	assert_int_equal(pm_behavior_params(b)->window, 20);
	assert_int_equal(pm_behavior_params(b)->smooth, full.smooth);
	assert_true(pm_behavior_params(b)->detail_gain == full.detail_gain);
	pm_behavior_free(b);
}

/*
 * The range in words comes from the table; a parameter has `also` just
 * where min..max is not the whole story: without it, min, max and two
 * values between are all taken; with it, one of them, or 0, is refused.
 */
static void
test_range_in_words(void **state)
{
	const struct pm_param_info *q;
	char buf[128];
	int n;

	(void)state;
	q = pm_param_find("smooth");
	n = pm_param_range(q, buf, sizeof buf);
	assert_string_equal(buf, "an integer from 1 to 64");
	assert_int_equal(n, (int)strlen(buf));
	pm_param_range(pm_param_find("units"), buf, sizeof buf);
	assert_string_equal(buf, "a number from -1 to 1e+09, -1 or at least "
	    "1e-09");
	pm_param_range(pm_param_find("reaction"), buf, sizeof buf);
	assert_string_equal(buf, "a number from -1 to 1, -1 or from 0 to 1");
	pm_param_range(pm_param_find("balance_k0"), buf, sizeof buf);
	assert_string_equal(buf, "a number from 0 to 1e+09, at most "
	    "balance_kmax");
	/* Cut to the buffer, still a string; the length is the whole. */
	assert_int_equal(pm_param_range(q, buf, 5), n);
	assert_string_equal(buf, "an i");

	for (size_t i = 0; (q = pm_param_info(i)) != NULL; i++) {
		double mid = q->type == PM_PARAM_INT ?
		    floor((q->min + q->max) / 2) : (q->min + q->max) / 2;
		double quarter = q->type == PM_PARAM_INT ?
		    floor(q->min + (q->max - q->min) / 4) :
		    q->min + (q->max - q->min) / 4;
		const double v[] = { q->min, quarter, mid, q->max, 0 };
		int refused = 0;

		for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
			struct pm_params p;

			if (v[k] < q->min || v[k] > q->max)
				continue;
			pm_params_default(&p);
			/* balance_kmax's own range is whole: k0 is the bound. */
			if (strcmp(q->name, "balance_kmax") == 0)
				p.balance_k0 = 0;
			refused += pm_params_set(&p, q->name, v[k]) != PM_OK ||
			    pm_params_check(&p) != PM_OK;
		}
		if ((q->also != NULL) != (refused > 0))
			fail_msg("%s: also %s, but %d of its range refused",
			    q->name, q->also != NULL ? q->also : "NULL",
			    refused);
	}
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_version),
		cmocka_unit_test(test_table),
		cmocka_unit_test(test_table_covers_struct),
		cmocka_unit_test(test_set),
		cmocka_unit_test(test_check),
		cmocka_unit_test(test_older_caller),
		cmocka_unit_test(test_range_in_words),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
