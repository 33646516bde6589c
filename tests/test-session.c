/* SPDX-License-Identifier: ISC */
/*
 * test-session.c - the live session both front ends share: its cast is
 * what synth plays, a recording with further reactors is what
 * take_write() writes, a dropout holds those reactors back in step, a
 * reactor not seen yet is marked lost, a
 * recording stops at the take limit keeping what it has, and a lost
 * character is hidden after the hold.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "session.h"
#include "puppeteer.h"
#include "testutil.h"

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <setjmp.h>
#include <cmocka.h>

enum { NT = 20 * 40, NI = 10 * 40, K = 3 };

struct fx {
	char dir[64];
	char path[512];
	char err[512];
	struct pm_behavior *b[K];
	struct pm_pose im[NI];
	struct session s;
};

static int
setup(void **state)
{
	static const enum puppeteer_kind kind[K] = { PUP_FOLLOWER,
	    PUP_AVOIDER, PUP_CIRCLER };
	struct fx *fx = calloc(1, sizeof *fx);
	struct pm_pose *tm = malloc(NT * sizeof *tm);
	struct pm_pose *tr = malloc(NT * sizeof *tr);

	if (fx == NULL || tm == NULL || tr == NULL ||
	    make_temp_dir(fx->dir, sizeof fx->dir, "test-session") != 0)
		return -1;
	snprintf(fx->path, sizeof fx->path, "%s/s.take", fx->dir);
	path_wander(tm, NT, 40, 100, 60, 31);
	path_wander(fx->im, NI, 40, 100, 60, 32);
	for (int k = 0; k < K; k++) {
		puppeteer_react(kind[k], tm, NT, 40, NULL, 33 + (uint64_t)k,
		    tr);
		if (pm_behavior_new(&fx->b[k], tm, tr, NT, NULL) != PM_OK)
			return -1;
	}
	free(tm);
	free(tr);
	session_init(&fx->s, 40, 100, 60);
	*state = fx;
	return 0;
}

static int
teardown(void **state)
{
	struct fx *fx = *state;

	session_finish(&fx->s);
	for (int k = 0; k < K; k++)
		pm_behavior_free(fx->b[k]);
	remove_tree(fx->dir);
	free(fx);
	return 0;
}

static void
read_back(struct fx *fx, struct take *t)
{
	if (take_read(fx->path, t, fx->err, sizeof fx->err) != 0)
		fail_msg("%s", fx->err);
}

/*
 * Three reactors recorded as they go: the file is what take_write()
 * writes of the same rows (further reactors as reactor2_x ...), and the
 * rows are what a cast of the same behaviours plays.
 */
static void
test_records_the_cast(void **state)
{
	struct fx *fx = *state;
	struct take want, got;
	struct pm_cast *c;
	char *a, *b, path2[600];

	assert_int_equal(session_cast(&fx->s, fx->b, K), 0);
	assert_int_equal(fx->s.nreactors, K);
	assert_int_equal(session_record_open(&fx->s, fx->path, "cast",
	    RECORDER_REACTOR | RECORDER_NO_LOST, K - 1, fx->err,
	    sizeof fx->err), 0);
	for (size_t i = 0; i < NI; i++) {
		session_step(&fx->s, &fx->im[i]);
		assert_null(session_record_row(&fx->s, &fx->im[i],
		    &fx->s.reactor[0], TAKE_LOST_MAIN));
	}
	assert_int_equal(session_record_rows(&fx->s), NI);
	assert_int_equal(session_record_close(&fx->s, &got, 0, fx->err,
	    sizeof fx->err), 0);
	assert_false(session_recording(&fx->s));
	assert_int_equal(got.n, NI);
	assert_int_equal(got.nextra, K - 1);
	assert_null(got.lost);

	/* The rows are what a cast of the same behaviours plays... */
	take_init(&want);
	snprintf(want.name, sizeof want.name, "cast");
	assert_int_equal(take_alloc(&want, NI, 1), 0);
	for (int k = 1; k < K; k++) {
		want.extra[k - 1] = malloc(NI * sizeof(struct pm_pose));
		assert_non_null(want.extra[k - 1]);
		want.nextra = (size_t)k;
	}
	assert_int_equal(pm_cast_new(&c, K, 100, 60, SESSION_SPACING), PM_OK);
	for (int k = 0; k < K; k++)
		assert_int_equal(pm_cast_add(c, fx->b[k], NULL), PM_OK);
	for (size_t i = 0; i < NI; i++) {
		struct pm_pose p[K];

		pm_cast_step(c, &fx->im[i], p, NULL);
		want.main[i] = fx->im[i];
		want.reactor[i] = p[0];
		for (int k = 1; k < K; k++)
			want.extra[k - 1][i] = p[k];
		assert_memory_equal(&got.reactor[i], &p[0], sizeof p[0]);
		for (int k = 1; k < K; k++)
			assert_memory_equal(&got.extra[k - 1][i], &p[k],
			    sizeof p[k]);
	}
	pm_cast_free(c);
	/* ...and the file is take_write()'s of them, byte for byte. */
	snprintf(path2, sizeof path2, "%s/want.take", fx->dir);
	assert_int_equal(take_write(path2, &want, fx->err, sizeof fx->err), 0);
	a = slurp(fx->path);
	b = slurp(path2);
	assert_string_equal(a, b);
	free(a);
	free(b);
	take_free(&want);
	take_free(&got);
}

/*
 * While the main character is lost, the gap holds its rows back; the
 * further reactors' poses are held with them, so every row still has
 * the poses of its own tick.
 */
static void
test_dropout_keeps_reactors_in_step(void **state)
{
	struct fx *fx = *state;
	struct pm_pose extra[NI];
	struct take got;

	assert_int_equal(session_cast(&fx->s, fx->b, 2), 0);
	assert_int_equal(session_record_open(&fx->s, fx->path, "gap",
	    RECORDER_REACTOR, 1, fx->err, sizeof fx->err), 0);
	for (size_t i = 0; i < 100; i++) {
		/* Lost for 10 ticks (bridged), then for 30 (marked). */
		if (i == 20 || i == 50)
			session_lost(&fx->s, 0);
		if (i == 30 || i == 80)
			session_seen(&fx->s, 0);
		session_tick(&fx->s);
		session_step(&fx->s, &fx->im[i]);
		extra[i] = fx->s.reactor[1];
		session_record_row(&fx->s, &fx->im[i], &fx->s.reactor[0],
		    TAKE_LOST_MAIN);
	}
	assert_int_equal(session_record_close(&fx->s, &got, 0, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(got.n, 100);
	for (size_t i = 0; i < 100; i++) {
		assert_memory_equal(&got.extra[0][i], &extra[i],
		    sizeof extra[i]);
		/* Bridged rows are not marked; the long dropout is. */
		assert_int_equal(got.lost[i], i >= 50 && i < 80 ?
		    TAKE_LOST_MAIN : 0);
	}
	/* The short dropout is bridged on a straight line. */
	for (size_t i = 20; i < 30; i++) {
		double f = (double)(i - 19) / 11;

		assert_float_equal(got.main[i].x, fx->im[19].x + f *
		    (fx->im[30].x - fx->im[19].x), 1e-9);
	}
	take_free(&got);
	read_back(fx, &got);
	assert_int_equal(got.n, 100);
	take_free(&got);
}

/*
 * A reactor that a tracker has not seen yet has no pose: its rows are
 * marked lost from the first, not bridged from wherever it was drawn
 * (the headless mode draws it on the main character), even when it comes
 * within a short dropout's rows.  A main character lost meanwhile is
 * still bridged.
 */
static void
test_reactor_not_seen_yet_is_marked(void **state)
{
	struct fx *fx = *state;
	struct take got;

	assert_int_equal(session_record_open(&fx->s, fx->path, "unseen",
	    RECORDER_REACTOR, 0, fx->err, sizeof fx->err), 0);
	session_lost(&fx->s, 1);
	for (size_t i = 0; i < 40; i++) {
		/* Main lost on 6-9, the reactor first seen on 10. */
		if (i == 6)
			session_lost(&fx->s, 0);
		if (i == 10) {
			session_seen(&fx->s, 0);
			session_seen(&fx->s, 1);
		}
		session_tick(&fx->s);
		session_record_row(&fx->s, &fx->im[i], i < 10 ? &fx->im[i] :
		    &fx->im[i + 100], TAKE_LOST_MAIN | TAKE_LOST_REACTOR);
	}
	assert_int_equal(session_record_close(&fx->s, &got, 0, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(got.n, 40);
	assert_non_null(got.lost);
	for (size_t i = 0; i < 40; i++) {
		assert_int_equal(got.lost[i], i < 10 ? TAKE_LOST_REACTOR : 0);
		/* Not bridged from the main character's pose. */
		if (i < 10)
			assert_float_equal(got.reactor[i].x, fx->im[i].x, 1e-9);
	}
	for (size_t i = 6; i < 10; i++) {
		double f = (double)(i - 5) / 5;

		assert_float_equal(got.main[i].x, fx->im[5].x + f *
		    (fx->im[10].x - fx->im[5].x), 1e-9);
	}
	take_free(&got);
}

/* At the take limit the recording stops, with all it had on disk. */
static void
test_stops_at_the_limit(void **state)
{
	struct fx *fx = *state;
	struct take got;

	fx->s.rows_max = 60;
	assert_int_equal(session_record_open(&fx->s, fx->path, "long",
	    RECORDER_REACTOR, 0, fx->err, sizeof fx->err), 0);
	for (size_t i = 0; i < 100; i++)
		session_record_row(&fx->s, &fx->im[i], &fx->im[i], 0);
	assert_false(session_recording(&fx->s));
	assert_non_null(strstr(fx->s.message, "s.take: recording stopped at "
	    "the take limit of 60 rows"));
	read_back(fx, &got);
	assert_int_equal(got.n, 60);
	assert_float_equal(got.main[59].x, fx->im[59].x, 1e-4);
	take_free(&got);
}

/*
 * A lost character is held for hold seconds, counted in ticks, then
 * hidden: at 2 s and 40 Hz exactly at tick 80, where a sum of 1 / 40
 * per tick (79.99... short at 80) would hide it a tick late.
 */
static void
test_hidden_after_hold(void **state)
{
	struct fx *fx = *state;

	session_set_hold(&fx->s, 2);
	session_lost(&fx->s, 1);
	for (int i = 0; i < 79; i++) {
		session_tick(&fx->s);
		/* Lost again while lost: the time runs on from the first. */
		session_lost(&fx->s, 1);
	}
	assert_false(session_hidden(&fx->s, 1));
	session_tick(&fx->s);
	assert_true(session_hidden(&fx->s, 1));
	session_tick(&fx->s);
	assert_true(session_hidden(&fx->s, 1));
	assert_false(session_hidden(&fx->s, 0));
	session_seen(&fx->s, 1);
	assert_false(session_hidden(&fx->s, 1));
}

/* The hold rounds to the nearest tick: 0.51 s at 40 Hz is 20 ticks. */
static void
test_hold_rounded_to_ticks(void **state)
{
	struct fx *fx = *state;

	session_set_hold(&fx->s, 0.51);
	session_lost(&fx->s, 0);
	for (int i = 0; i < 19; i++)
		session_tick(&fx->s);
	assert_false(session_hidden(&fx->s, 0));
	session_tick(&fx->s);
	assert_true(session_hidden(&fx->s, 0));
}

/* Without reactors, asking to record further ones is refused. */
static void
test_refuses(void **state)
{
	struct fx *fx = *state;

	assert_int_equal(session_record_open(&fx->s, fx->path, "x",
	    RECORDER_REACTOR, 1, fx->err, sizeof fx->err), -1);
	assert_non_null(strstr(fx->err, "further reactors"));
	assert_int_equal(session_record_close(&fx->s, NULL, 0, fx->err,
	    sizeof fx->err), -1);
	/* An empty recording is deleted when asked. */
	assert_int_equal(session_record_open(&fx->s, fx->path, "x",
	    RECORDER_REACTOR, 0, fx->err, sizeof fx->err), 0);
	assert_int_equal(session_record_close(&fx->s, NULL, 1, fx->err,
	    sizeof fx->err), 1);
	assert_int_equal(entries(fx->dir), 0);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_records_the_cast, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(
		    test_dropout_keeps_reactors_in_step, setup, teardown),
		cmocka_unit_test_setup_teardown(
		    test_reactor_not_seen_yet_is_marked, setup, teardown),
		cmocka_unit_test_setup_teardown(test_stops_at_the_limit, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_hidden_after_hold, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_hold_rounded_to_ticks,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_refuses, setup, teardown),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
