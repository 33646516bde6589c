/* SPDX-License-Identifier: ISC */
/*
 * test-haar.c - the Haar decomposition behind the motion detail.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "engine/internal.h"

/* A repeatable test signal without rand(): a mix of incommensurate sines. */
static double
signal_at(size_t i)
{
	return sin(0.37 * (double)i) + 0.5 * sin(2.9 * (double)i + 1) +
	    0.01 * (double)i;
}

static void
test_forward_inverse_exact(void **state)
{
	enum { N = 256 };
	double x[N], y[N], tmp[N];

	(void)state;
	for (size_t i = 0; i < N; i++)
		x[i] = y[i] = signal_at(i);
	pm_haar_forward(y, N, 4, tmp);
	/* Transformed: no longer the signal. */
	assert_true(fabs(y[1] - x[1]) > 1e-3);
	pm_haar_inverse(y, N, 4, tmp);
	for (size_t i = 0; i < N; i++)
		assert_true(fabs(y[i] - x[i]) < 1e-12);
}

/* The smooth part plus the detail is the signal, at any length. */
static void
test_smooth_plus_detail(void **state)
{
	const size_t lengths[] = { 16, 50, 64, 257, 1 };

	(void)state;
	for (size_t li = 0; li < sizeof lengths / sizeof lengths[0]; li++) {
		size_t n = lengths[li], padded = (n + 15) / 16 * 16;
		double x[272], hp[272], smooth[272], tmp[2 * 272];

		for (size_t i = 0; i < n; i++)
			x[i] = signal_at(i);
		pm_haar_highpass(x, n, 4, hp, tmp);
		/* The smooth part on its own: keep averages, drop details. */
		memcpy(smooth, x, n * sizeof *x);
		for (size_t i = n; i < padded; i++)
			smooth[i] = x[n - 1];
		pm_haar_forward(smooth, padded, 4, tmp);
		memset(smooth + padded / 16, 0,
		    (padded - padded / 16) * sizeof *smooth);
		pm_haar_inverse(smooth, padded, 4, tmp);
		for (size_t i = 0; i < n; i++)
			assert_true(fabs(smooth[i] + hp[i] - x[i]) < 1e-12);
	}
}

/* Constant over each aligned 16-sample block: no detail at all. */
static void
test_block_constant_has_no_detail(void **state)
{
	enum { N = 80 };
	double x[N], hp[N], tmp[2 * N];

	(void)state;
	for (size_t i = 0; i < N; i++)
		x[i] = (double)((i / 16) * 7 % 5) - 1.5;
	pm_haar_highpass(x, N, 4, hp, tmp);
	for (size_t i = 0; i < N; i++)
		assert_true(hp[i] == 0.0);

	/* Not aligned (blocks 8 samples off): now there is detail. */
	for (size_t i = 0; i < N; i++)
		x[i] = (double)(((i + 8) / 16) * 7 % 5);
	pm_haar_highpass(x, N, 4, hp, tmp);
	{
		double e = 0;

		for (size_t i = 0; i < N; i++)
			e += hp[i] * hp[i];
		assert_true(e > 1);
	}
}

/* Energy of a sine kept by the 4-level high-pass (cut at fs/16). */
static double
kept(double period)
{
	enum { N = 1024 };
	static double x[N], hp[N], tmp[2 * N];
	double ex = 0, eh = 0;

	for (size_t i = 0; i < N; i++)
		x[i] = sin(2 * PM_PI * (double)i / period);
	pm_haar_highpass(x, N, 4, hp, tmp);
	for (size_t i = 0; i < N; i++) {
		ex += x[i] * x[i];
		eh += hp[i] * hp[i];
	}
	return eh / ex;
}

static void
test_cut_frequency(void **state)
{
	(void)state;
	assert_true(kept(4) > 0.9);	/* fs/4: texture, kept */
	assert_true(kept(16) > 0.9);	/* a whole period per block */
	assert_true(kept(256) < 0.02);	/* fs/256: trajectory, removed */
	assert_true(kept(512) < 0.005);
	assert_true(kept(8) > kept(32) && kept(32) > kept(128));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_forward_inverse_exact),
		cmocka_unit_test(test_smooth_plus_detail),
		cmocka_unit_test(test_block_constant_has_no_detail),
		cmocka_unit_test(test_cut_frequency),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
