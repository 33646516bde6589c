/* SPDX-License-Identifier: ISC */
/*
 * test-trim.c - pauses taken out of a take, and nothing else.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "trim.h"

/* 10 s: walking, a pause from 3 s to 6 s, walking; reactor likewise. */
static void
make(struct take *t, int reactor_moves_in_pause)
{
	take_init(t);
	assert_int_equal(take_alloc(t, 400, 1), 0);
	t->lost = calloc(400, 1);
	for (size_t i = 0; i < 400; i++) {
		double s = (double)(i < 120 ? i : i < 240 ? 120 : i - 120) / 40;

		t->main[i] = (struct pm_pose){ 10 + 5 * s, 30, 0 };
		t->reactor[i] = (struct pm_pose){ 5 + 5 * s, 30, 0 };
		if (reactor_moves_in_pause && i >= 120 && i < 240)
			t->reactor[i].y = 30 + 0.1 * (double)(i - 120);
		t->lost[i] = (unsigned char)(i % 3 == 0);
	}
}

static void
test_pause_shortened(void **state)
{
	struct take t;
	struct trim_result r;

	(void)state;
	make(&t, 0);
	take_trim_idle(&t, 1.0, 0.25, 0.5, 0.5, &r);
	assert_int_equal(r.stretches, 1);
	/* The still run is rows 120..240 (121 rows: row 240 is where the
	   walk starts again); 10 are kept. */
	assert_int_equal(r.rows, 111);
	assert_int_equal(t.n, 289);
	/* Walking before and after untouched, and in order. */
	assert_true(t.main[0].x == 10 && t.main[119].x == 10 + 5 * 119.0 / 40);
	assert_true(t.main[288].x == 10 + 5 * 279.0 / 40);
	for (size_t i = 1; i < t.n; i++)
		assert_true(t.main[i].x >= t.main[i - 1].x);
	/* Columns follow their rows. */
	assert_int_equal(t.lost[288], 399 % 3 == 0);
	assert_true(t.reactor[288].x == 5 + 5 * 279.0 / 40);
	take_free(&t);
}

/* Not a pause if one of them moves, or if it is short. */
static void
test_not_a_pause(void **state)
{
	struct take t;
	struct trim_result r;

	(void)state;
	make(&t, 1);
	take_trim_idle(&t, 1.0, 0.25, 0.5, 0.5, &r);
	assert_int_equal(r.stretches, 0);
	assert_int_equal(t.n, 400);
	take_free(&t);

	make(&t, 0);
	take_trim_idle(&t, 4.0, 0.25, 0.5, 0.5, &r);	/* 3 s < 4 s */
	assert_int_equal(r.stretches, 0);
	assert_int_equal(t.n, 400);
	take_free(&t);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_pause_shortened),
		cmocka_unit_test(test_not_a_pause),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
