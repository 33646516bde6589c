/* SPDX-License-Identifier: ISC */
/*
 * test-search.c - the carried-on searches choose what the plain ones
 * choose, step after step over long runs (ties aside: where two windows
 * are equal to rounding, either may win), and exact ties go to the
 * earliest row (situation) or to the newest step's region (coherence).
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "engine/internal.h"
#include "puppeteer.h"

#define RATE 40.0

/* Same row, or the plain distances of both rows tie within rounding. */
static int
same_or_tie(long got, double got_d, long want, double want_d)
{
	return got == want || fabs(got_d - want_d) <= 1e-5 * fabs(want_d) +
	    1e-9;
}

/*
 * Situation: a live history of `steps` frames (a new main path with the
 * puppeteer's own answer) against `rows` of training.  The two carried-on
 * searches are compared at every step; the plain one, which carries
 * nothing from step to step, at the first PLAIN_FIRST and then every
 * PLAIN_EVERY-th (it costs a window's worth of the others; under the
 * sanitizers every step of it took most of the test's time limit).
 */
#define PLAIN_FIRST	200
#define PLAIN_EVERY	4
static void
check_situation(enum puppeteer_kind kind, size_t rows, size_t steps)
{
	struct pm_pose *tm = malloc(rows * sizeof *tm);
	struct pm_pose *tr = malloc(rows * sizeof *tr);
	struct pm_pose *im = malloc(steps * sizeof *im);
	struct pm_pose *ir = malloc(steps * sizeof *ir);
	struct pm_behavior *b;
	struct pm_situation st, kept;
	struct pm_history h;
	struct pm_track tmk = { 0 }, trk = { 0 };
	float *acc = malloc(rows * sizeof *acc);
	int n = 40;
	long differ = 0;

	path_wander(tm, rows, RATE, 100, 60, 11);
	puppeteer_react(kind, tm, rows, RATE, NULL, 12, tr);
	path_wander(im, steps, RATE, 100, 60, 13);
	puppeteer_react(kind, im, steps, RATE, NULL, 14, ir);
	assert_int_equal(pm_behavior_new(&b, tm, tr, rows, NULL), PM_OK);
	assert_int_equal(pm_situation_init(&st, rows, b->p.window, 0), 0);
	assert_int_equal(pm_situation_init(&kept, rows, b->p.window, 1), 0);
	h.cap = n + 1;
	h.count = 0;
	h.sit = malloc((size_t)h.cap * sizeof *h.sit);
	h.coh = malloc((size_t)h.cap * sizeof *h.coh);
	h.src = malloc((size_t)h.cap * sizeof *h.src);
	for (size_t i = 0; i < steps; i++) {
		struct pm_frame f;
		int slot = (int)(h.count % h.cap);
		int len = h.count + 1 < n ? (int)h.count + 1 : n;
		double dp, di, dk;
		long jp, ji, jk;

		pm_frame_compute(&f, &im[i], &ir[i], &tmk, &trk,
		    b->still_step);
		pm_situation_vector(&f, b->p.near_scale, h.sit[slot]);
		h.src[slot] = -1;
		h.count++;
		ji = pm_match_situation(b, &h, len, &st, &di);
		/* Pairs kept or computed again: the very same sums. */
		jk = pm_match_situation(b, &h, len, &kept, &dk);
		if (jk != ji || dk != di)
			fail_msg("step %zu: pairs kept chose row %ld (%.17g), "
			    "computed again %ld (%.17g)", i, jk, dk, ji, di);
		if (i >= PLAIN_FIRST && i % PLAIN_EVERY != 0)
			continue;
		jp = pm_match_situation_plain(b, &h, len, acc, &dp);
		if (ji != jp)
			differ++;
		if (!same_or_tie(ji, acc[ji], jp, acc[jp]))
			fail_msg("step %zu: incremental row %ld (%.9g), plain "
			    "row %ld (%.9g)", i, ji, acc[ji], jp, acc[jp]);
		/*
		 * The same row reports the same window mean.  (Two rows tied
		 * in the choice, which w_present weighs, can have windows of
		 * their own that differ.)
		 */
		if (ji == jp)
			assert_true(fabs(di - dp) <= 1e-4 * dp + 1e-9);
	}
	print_message("%s: %zu steps against %zu rows, %ld ties decided "
	    "differently\n", puppeteer_name(kind), steps, rows, differ);
	free(h.sit);
	free(h.coh);
	free(h.src);
	free(acc);
	pm_situation_free(&st);
	pm_situation_free(&kept);
	pm_behavior_free(b);
	free(tm);
	free(tr);
	free(im);
	free(ir);
}

static void
test_situation_long_runs(void **state)
{
	(void)state;
	check_situation(PUP_CIRCLER, 80 * 40, 6000);
	check_situation(PUP_FOLLOWER, 30 * 40, 20000);
}

/*
 * Coherence: the cached sums against a fresh sum of every candidate, on
 * the history and sources of a real run.
 */
static void
test_coherence_long_run(void **state)
{
	enum { ROWS = 60 * 40, STEPS = 12000 };
	struct pm_pose *tm = malloc(ROWS * sizeof *tm);
	struct pm_pose *tr = malloc(ROWS * sizeof *tr);
	struct pm_pose *im = malloc(STEPS * sizeof *im);
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_coherence cached, plain;
	struct pm_history h;
	struct pm_track tmk = { 0 }, trk = { 0 };
	long with = 0, carried = 0;
	int n = 40;

	(void)state;
	path_wander(tm, ROWS, RATE, 100, 60, 21);
	puppeteer_react(PUP_AVOIDER, tm, ROWS, RATE, NULL, 22, tr);
	path_wander(im, STEPS, RATE, 100, 60, 23);
	assert_int_equal(pm_behavior_new(&b, tm, tr, ROWS, NULL), PM_OK);
	assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
	assert_int_equal(pm_coherence_init(&cached, n + 1), 0);
	assert_int_equal(pm_coherence_init(&plain, n + 1), 0);
	h.cap = n + 1;
	h.count = 0;
	h.sit = malloc((size_t)h.cap * sizeof *h.sit);
	h.coh = malloc((size_t)h.cap * sizeof *h.coh);
	h.src = malloc((size_t)h.cap * sizeof *h.src);
	for (size_t i = 0; i < STEPS; i++) {
		struct pm_step_info info;
		struct pm_pose r;
		struct pm_frame f;
		int slot, len;
		double dc, dp;
		long jc, jp;

		/* The real run supplies the reactor and its sources. */
		pm_synth_step(s, &im[i], &r, &info);
		pm_frame_compute(&f, &im[i], &r, &tmk, &trk, b->still_step);
		slot = (int)(h.count % h.cap);
		pm_situation_vector(&f, b->p.near_scale, h.sit[slot]);
		pm_coherence_vector(&f, h.coh[slot]);
		h.src[slot] = info.source;
		h.count++;
		len = h.count < n ? (int)h.count : n;
		jc = pm_match_coherence(b, &h, len, &cached, 0, &dc);
		jp = pm_match_coherence(b, &h, len, &plain, 1, &dp);
		assert_true((jc < 0) == (jp < 0));
		if (jp < 0)
			continue;
		with++;
		carried += cached.n;
		assert_true(jc == jp || fabs(dc - dp) <= 1e-6 * dp + 1e-12);
		assert_true(fabs(dc - dp) <= 1e-6 * dp + 1e-12);
	}
	print_message("coherence: %ld steps with candidates, %.1f candidates "
	    "a step on average\n", with, (double)carried / (double)with);
	assert_true(with > STEPS / 2);
	pm_coherence_free(&cached);
	pm_coherence_free(&plain);
	free(h.sit);
	free(h.coh);
	free(h.src);
	pm_synth_free(s);
	pm_behavior_free(b);
	free(tm);
	free(tr);
	free(im);
}

/*
 * A behaviour whose rows from..to (and their features) are written again
 * TWIN rows on: windows there and TWIN rows later tie exactly.
 */
#define TWIN	400
static struct pm_behavior *
twin_behavior(const struct pm_params *p, long from, long to)
{
	enum { ROWS = 30 * 40 };
	struct pm_pose *tm = malloc(ROWS * sizeof *tm);
	struct pm_pose *tr = malloc(ROWS * sizeof *tr);
	struct pm_behavior *b;

	path_wander(tm, ROWS, RATE, 100, 60, 71);
	puppeteer_react(PUP_FOLLOWER, tm, ROWS, RATE, NULL, 72, tr);
	assert_int_equal(pm_behavior_new(&b, tm, tr, ROWS, p), PM_OK);
	assert_true(to + TWIN < (long)b->n && b->skipped == NULL);
	for (int d = 0; d < PM_DIMS; d++)
		for (long r = from; r <= to; r++) {
			b->sit[d][r + TWIN] = b->sit[d][r];
			b->coh[d][r + TWIN] = b->coh[d][r];
		}
	free(tm);
	free(tr);
	return b;
}

static void
history_new(struct pm_history *h, int cap)
{
	h->cap = cap;
	h->count = 0;
	h->sit = calloc((size_t)cap, sizeof *h->sit);
	h->coh = calloc((size_t)cap, sizeof *h->coh);
	h->src = calloc((size_t)cap, sizeof *h->src);
	assert_true(h->sit != NULL && h->coh != NULL && h->src != NULL);
}

static void
history_free(struct pm_history *h)
{
	free(h->sit);
	free(h->coh);
	free(h->src);
}

/*
 * The carried-on situation search, live along rows R.. a little off
 * them: at every step the window ending at R + t and its twin TWIN rows
 * on tie exactly (the same pairs summed in the same order), and the
 * earliest wins, as the plain search documents; with w_present (its
 * extra tied too) and without.
 */
static void
test_situation_tie_earliest(void **state)
{
	enum { R = 200, STEPS = 100 };
	struct pm_params p;
	double w_present;

	(void)state;
	pm_params_default(&p);
	w_present = p.w_present;
	assert_true(w_present > 0);
	for (int q = 0; q < 2; q++) {
		struct pm_behavior *b;
		struct pm_situation st;
		struct pm_history h;
		int n;

		p.w_present = q ? w_present : 0;
		b = twin_behavior(&p, R, R + STEPS);
		n = b->p.window;
		assert_int_equal(pm_situation_init(&st, b->n, n, 0), 0);
		history_new(&h, n + 1);
		for (long t = 0; t < STEPS; t++) {
			int slot = (int)(h.count % h.cap), len;
			const double *sum;
			double best;
			long j;

			for (int d = 0; d < PM_DIMS; d++)
				h.sit[slot][d] = b->sit[d][R + t] +
				    (d == 0 ? 0.05f : 0);
			h.src[slot] = -1;
			h.count++;
			len = h.count < n ? (int)h.count : n;
			j = pm_match_situation(b, &h, len, &st, &best);
			sum = st.sum[st.steps & 1];
			/* The tie is there, or this proves nothing. */
			assert_true(sum[R + t] == sum[R + t + TWIN]);
			if (j != R + t)
				fail_msg("w_present %g, step %ld: row %ld "
				    "(%.17g), not %ld (%.17g)", p.w_present, t,
				    j, sum[j], (long)(R + t), sum[R + t]);
		}
		history_free(&h);
		pm_situation_free(&st);
		pm_behavior_free(b);
	}
}

/*
 * Coherence: two candidate regions whose windows tie exactly.  The one
 * the newest step came from (lag 0) goes on, whichever row is earlier.
 */
static void
test_coherence_tie_newest_region(void **state)
{
	enum { J = 300 };
	struct pm_behavior *b;
	struct pm_coherence co;
	struct pm_history h;
	int n;

	(void)state;
	b = twin_behavior(NULL, J - 60, J + 1);
	n = b->p.window;
	assert_true(n < 60);
	assert_int_equal(pm_coherence_init(&co, n + 1), 0);
	history_new(&h, n + 1);
	/* Live steps just off rows J - n + 1 .. J. */
	for (int k = n - 1; k >= 0; k--) {
		int slot = (int)(h.count % h.cap);

		for (int d = 0; d < PM_DIMS; d++)
			h.coh[slot][d] = b->coh[d][J - k] + 0.05f;
		h.src[slot] = -1;
		h.count++;
	}
	for (int q = 0; q < 2; q++) {
		long newest = q ? J : J + TWIN, other = q ? J + TWIN : J;
		double best;
		long c;

		/* The newest step from newest, the one before from other - 1. */
		h.src[pm_history_slot(&h, 0)] = newest;
		h.src[pm_history_slot(&h, 1)] = other - 1;
		c = pm_match_coherence(b, &h, n, &co, 1, &best);
		assert_int_equal(co.n, 2);
		assert_true(co.e[0].sum == co.e[1].sum && best > 0);
		if (c != newest)
			fail_msg("row %ld, not the newest step's %ld", c,
			    newest);
	}
	history_free(&h);
	pm_coherence_free(&co);
	pm_behavior_free(b);
}

/* Whole runs: a synthesiser with each search makes the same reaction. */
static void
test_same_reaction(void **state)
{
	enum { ROWS = 80 * 40, STEPS = 4000 };
	struct pm_pose *tm = malloc(ROWS * sizeof *tm);
	struct pm_pose *tr = malloc(ROWS * sizeof *tr);
	struct pm_pose *im = malloc(STEPS * sizeof *im);
	struct pm_behavior *b[2];
	struct pm_synth *s[2];
	struct pm_params p;
	long same = 0;

	(void)state;
	path_wander(tm, ROWS, RATE, 100, 60, 31);
	puppeteer_react(PUP_CIRCLER, tm, ROWS, RATE, NULL, 32, tr);
	path_wander(im, STEPS, RATE, 100, 60, 33);
	pm_params_default(&p);
	for (int q = 0; q < 2; q++) {
		p.plain_search = q;
		assert_int_equal(pm_behavior_new(&b[q], tm, tr, ROWS, &p),
		    PM_OK);
		assert_int_equal(pm_synth_new(&s[q], b[q], NULL), PM_OK);
	}
	for (size_t i = 0; i < STEPS; i++) {
		struct pm_step_info info[2];
		struct pm_pose r[2];

		for (int q = 0; q < 2; q++)
			pm_synth_step(s[q], &im[i], &r[q], &info[q]);
		if (info[0].source != info[1].source)
			break;
		assert_true(r[0].x == r[1].x && r[0].y == r[1].y);
		same++;
	}
	print_message("identical for %ld of %d steps\n", same, STEPS);
	/* A tie may part them eventually, but not early on. */
	assert_true(same >= STEPS / 2);
	for (int q = 0; q < 2; q++) {
		pm_synth_free(s[q]);
		pm_behavior_free(b[q]);
	}
	free(tm);
	free(tr);
	free(im);
}

/*
 * Rows marked as not seen (a tracker lost the character) are never in a
 * chosen window nor its target, with either search.
 */
static void
test_skipped_rows_never_chosen(void **state)
{
	enum { ROWS = 40 * 40, STEPS = 3000, N = 40 };
	struct pm_pose *tm = malloc(ROWS * sizeof *tm);
	struct pm_pose *tr = malloc(ROWS * sizeof *tr);
	struct pm_pose *im = malloc(STEPS * sizeof *im);
	unsigned char skip[ROWS] = { 0 };
	struct pm_params p;
	long used_near = 0;

	(void)state;
	path_wander(tm, ROWS, RATE, 100, 60, 61);
	puppeteer_react(PUP_FOLLOWER, tm, ROWS, RATE, NULL, 62, tr);
	/* Drive along the training's own path: it would want those rows. */
	for (size_t i = 0; i < STEPS; i++)
		im[i] = tm[i % ROWS];
	for (int i = 400; i < 800; i++)
		skip[i] = 1;
	pm_params_default(&p);
	for (int plain = 0; plain < 2; plain++) {
		struct pm_behavior *b;
		struct pm_synth *s;

		p.plain_search = plain;
		assert_int_equal(pm_behavior_new_masked(&b, tm, tr, skip, ROWS,
		    &p), PM_OK);
		assert_int_equal(pm_synth_new(&s, b, NULL), PM_OK);
		for (size_t i = 0; i < STEPS; i++) {
			struct pm_step_info info;
			struct pm_pose r;

			pm_synth_step(s, &im[i], &r, &info);
			if (info.source < 0 || i < N)
				continue;
			/* The window is rows source - N .. source - 1, then
			   the target: none of them skipped. */
			for (long k = info.source - N; k <= info.source; k++)
				if (skip[k])
					fail_msg("step %zu (%s): source %ld uses "
					    "skipped row %ld", i, plain ?
					    "plain" : "carried", info.source, k);
			used_near += info.source >= 350 && info.source < 850;
		}
		pm_synth_free(s);
		pm_behavior_free(b);
	}
	print_message("%ld choices next to the skipped stretch\n", used_near);
	/* The stretch is avoided, not everything near it. */
	assert_true(used_near > 0);
	free(tm);
	free(tr);
	free(im);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_skipped_rows_never_chosen),
		cmocka_unit_test(test_situation_long_runs),
		cmocka_unit_test(test_coherence_long_run),
		cmocka_unit_test(test_same_reaction),
		cmocka_unit_test(test_situation_tie_earliest),
		cmocka_unit_test(test_coherence_tie_newest_region),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
