/* SPDX-License-Identifier: ISC */
/*
 * test-quadrature.c - the quadrature decoder and the edge time filter.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "quadrature.h"

/* States written as A B. */
#define S00	0u
#define S01	1u
#define S10	2u
#define S11	3u

/* Every one of the 16 (from, to) pairs, written out by hand. */
static void
test_all_transitions(void **state)
{
	static const struct {
		unsigned from, to;
		int step;
	} t[16] = {
		{ S00, S00, 0 }, { S00, S01, 1 },
		{ S00, S11, QUAD_INVALID }, { S00, S10, -1 },
		{ S01, S00, -1 }, { S01, S01, 0 },
		{ S01, S11, 1 }, { S01, S10, QUAD_INVALID },
		{ S11, S00, QUAD_INVALID }, { S11, S01, -1 },
		{ S11, S11, 0 }, { S11, S10, 1 },
		{ S10, S00, 1 }, { S10, S01, QUAD_INVALID },
		{ S10, S11, -1 }, { S10, S10, 0 },
	};

	(void)state;
	for (int i = 0; i < 16; i++)
		assert_int_equal(quad_step(t[i].from, t[i].to), t[i].step);
}

/* quad_feed() on the same 16 pairs: count, errors and the new state. */
static void
test_feed_transitions(void **state)
{
	(void)state;
	for (unsigned from = 0; from < 4; from++)
		for (unsigned to = 0; to < 4; to++) {
			struct quad q;
			int step = quad_step(from, to), got;

			quad_init(&q, from >> 1, from & 1);
			got = quad_feed(&q, to >> 1, to & 1);
			assert_int_equal(q.state, to);
			if (step == QUAD_INVALID) {
				assert_int_equal(got, 0);
				assert_int_equal(q.count, 0);
				assert_int_equal(q.errors, 1);
			} else {
				assert_int_equal(got, step);
				assert_int_equal(q.count, step);
				assert_int_equal(q.errors, 0);
			}
		}
}

/* Feed A B levels given as a string of states "00 01 11 ...". */
static void
feed(struct quad *q, const char *s)
{
	while (s[0] != '\0') {
		quad_feed(q, s[0] == '1', s[1] == '1');
		s += s[2] == ' ' ? 3 : 2;
	}
}

static void
test_full_turns(void **state)
{
	struct quad q;

	(void)state;
	quad_init(&q, 0, 0);
	/* Two full periods forward: 8 steps. */
	feed(&q, "01 11 10 00 01 11 10 00");
	assert_int_equal(q.count, 8);
	assert_int_equal(q.errors, 0);
	/* Three periods back. */
	feed(&q, "10 11 01 00 10 11 01 00 10 11 01 00");
	assert_int_equal(q.count, -4);
	assert_int_equal(q.errors, 0);
	/* A repeated sample is no step. */
	feed(&q, "00 00 01 01");
	assert_int_equal(q.count, -3);
}

/* A missed edge in a forward run: counted, and decoding goes on. */
static void
test_invalid_ignored(void **state)
{
	struct quad q;

	(void)state;
	quad_init(&q, 0, 0);
	feed(&q, "01 10 00 01");
	/* 00->01 +1, 01->10 invalid, 10->00 +1, 00->01 +1. */
	assert_int_equal(q.count, 3);
	assert_int_equal(q.errors, 1);
}

/* A contact bouncing between two neighbours nets nothing. */
static void
test_bounce_nets_zero(void **state)
{
	struct quad q;

	(void)state;
	quad_init(&q, 0, 0);
	feed(&q, "01 00 01 00 01 00");
	assert_int_equal(q.count, 0);
	assert_int_equal(q.errors, 0);
}

static void
test_filter(void **state)
{
	struct quad_filter f;

	(void)state;
	quad_filter_init(&f);
	/* The first edge is always kept. */
	assert_true(quad_filter_accept(&f, 1000000, 2000));
	/* Bounces within 2 ms of it are dropped... */
	assert_false(quad_filter_accept(&f, 1000001, 2000));
	assert_false(quad_filter_accept(&f, 1500000, 2000));
	assert_false(quad_filter_accept(&f, 2999999, 2000));
	/* ...and do not restart the window. */
	assert_true(quad_filter_accept(&f, 3000000, 2000));
	assert_int_equal(f.last_ns, 3000000);
	assert_false(quad_filter_accept(&f, 4000000, 2000));
	/* Time going back (a clock reset) is kept. */
	assert_true(quad_filter_accept(&f, 10, 2000));
	assert_int_equal(f.last_ns, 10);
	/* No debounce keeps everything. */
	assert_true(quad_filter_accept(&f, 10, 0));
	assert_true(quad_filter_accept(&f, 11, 0));
}

/* A bouncing edge filtered before decoding: one clean step. */
static void
test_filter_then_decode(void **state)
{
	static const struct {
		uint64_t t_ns;
		int b;
	} edges[] = {
		{ 1000000, 1 }, { 1000300, 0 }, { 1000700, 1 },
		{ 1001200, 0 }, { 1001900, 1 },
	};
	struct quad q;
	struct quad_filter f;

	(void)state;
	quad_init(&q, 0, 0);
	quad_filter_init(&f);
	for (size_t i = 0; i < sizeof edges / sizeof edges[0]; i++)
		if (quad_filter_accept(&f, edges[i].t_ns, 2000))
			quad_feed(&q, 0, edges[i].b);
	assert_int_equal(q.count, 1);
	assert_int_equal(q.state, S01);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_all_transitions),
		cmocka_unit_test(test_feed_transitions),
		cmocka_unit_test(test_full_turns),
		cmocka_unit_test(test_invalid_ignored),
		cmocka_unit_test(test_bounce_nets_zero),
		cmocka_unit_test(test_filter),
		cmocka_unit_test(test_filter_then_decode),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
