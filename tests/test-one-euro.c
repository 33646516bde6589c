/* SPDX-License-Identifier: ISC */
/*
 * test-one-euro.c - the 1€ filter: the first value passes, a still
 * signal's noise is smoothed, a fast move goes through with little lag
 * when beta is high, and reset forgets.
 */
#include <math.h>
#include <stdint.h>

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "one-euro.h"

#define DT	(1.0 / 40)

/* Noise in [-1, 1], the same every run. */
static double
noise(uint32_t *seed)
{
	*seed = *seed * 1103515245u + 12345u;
	return (double)(*seed >> 8) / (double)(1u << 24) * 2 - 1;
}

static void
test_first_value_passes(void **state)
{
	struct one_euro f;

	(void)state;
	one_euro_init(&f, 1, 0);
	assert_true(one_euro_step(&f, 42.5, 3) == 42.5);
	/* And a constant stays put. */
	for (int i = 1; i < 100; i++)
		assert_true(fabs(one_euro_step(&f, 42.5, 3 + i * DT) - 42.5) <
		    1e-12);
}

/* Standard deviation of the filtered noise around a still value. */
static double
still_spread(double mincutoff, double beta)
{
	struct one_euro f;
	uint32_t seed = 7;
	double s = 0, ss = 0;
	int n = 0;

	one_euro_init(&f, mincutoff, beta);
	for (int i = 0; i < 400; i++) {
		double y = one_euro_step(&f, 50 + noise(&seed), i * DT);

		if (i >= 40) {
			s += y;
			ss += y * y;
			n++;
		}
	}
	return sqrt(ss / n - (s / n) * (s / n));
}

static void
test_still_noise_smoothed(void **state)
{
	double raw = 1 / sqrt(3.0);	/* of uniform noise in [-1, 1] */

	(void)state;
	assert_true(still_spread(1, 0) < raw / 3);
	/* A lower cutoff smooths more. */
	assert_true(still_spread(0.3, 0) < still_spread(3, 0));
}

/* How far behind a ramp of speed v the output is after a second. */
static double
ramp_lag(double beta, double v)
{
	struct one_euro f;
	double y = 0;

	one_euro_init(&f, 1, beta);
	for (int i = 0; i <= 40; i++)
		y = one_euro_step(&f, v * i * DT, i * DT);
	return v * 1.0 - y;
}

static void
test_beta_cuts_lag(void **state)
{
	(void)state;
	assert_true(ramp_lag(0, 40) > 4);	/* a plain low-pass lags */
	assert_true(ramp_lag(1, 40) < ramp_lag(0, 40) / 4);
	assert_true(ramp_lag(1, 40) > 0);	/* but never leads */
}

static void
test_reset_forgets(void **state)
{
	struct one_euro f;

	(void)state;
	one_euro_init(&f, 1, 0);
	one_euro_step(&f, 0, 0);
	assert_true(one_euro_step(&f, 100, DT) < 50);
	one_euro_reset(&f);
	assert_true(one_euro_step(&f, 100, 2 * DT) == 100);
	/* Two values at one instant do not divide by zero. */
	assert_true(isfinite(one_euro_step(&f, 0, 2 * DT)));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_first_value_passes),
		cmocka_unit_test(test_still_noise_smoothed),
		cmocka_unit_test(test_beta_cuts_lag),
		cmocka_unit_test(test_reset_forgets),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
