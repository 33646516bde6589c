/* SPDX-License-Identifier: ISC */
/*
 * test-input-options.c - the typed options every input backend reads
 * with one wording: a default when absent, a range and its message.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "input.h"

static void
test_number_default_range_and_words(void **state)
{
	char err[128] = "";
	double v;

	(void)state;
	assert_int_equal(input_option_number("x=1", "timeout", 0.25, 0, 0,
	    3600, &v, err, sizeof err), 0);
	assert_true(v == 0.25);
	assert_int_equal(input_option_number("timeout=2.5,x", "timeout", 0.25,
	    0, 0, 3600, &v, err, sizeof err), 0);
	assert_true(v == 2.5);
	/* The low end: refused unless lo_in, with the words for each. */
	assert_int_equal(input_option_number("timeout=0", "timeout", 0.25, 0,
	    0, 3600, &v, err, sizeof err), -1);
	assert_string_equal(err, "timeout '0': not a number above 0 to 3600");
	assert_true(v == 0.25);
	assert_int_equal(input_option_number("beta=0", "beta", 0.05, 0, 1,
	    1000, &v, err, sizeof err), 0);
	assert_true(v == 0);
	assert_int_equal(input_option_number("speed=-1", "speed", 20, 0, 1,
	    HUGE_VAL, &v, err, sizeof err), -1);
	assert_string_equal(err, "speed '-1': not a number of at least 0");
	assert_int_equal(input_option_number("scale=nan", "scale", 0.5, 0, 0,
	    HUGE_VAL, &v, err, sizeof err), -1);
	assert_string_equal(err, "scale 'nan': not a number above 0");
	assert_int_equal(input_option_number("beta=1e9", "beta", 0.05, 0, 1,
	    1000, &v, err, sizeof err), -1);
	assert_int_equal(input_option_number("beta=2x", "beta", 0.05, 0, 1,
	    1000, &v, err, sizeof err), -1);
	assert_int_equal(input_option_number("beta=", "beta", 0.05, 0, 1,
	    1000, &v, err, sizeof err), -1);
}

static void
test_string_and_long(void **state)
{
	char buf[8], err[128] = "";
	long n;

	(void)state;
	assert_int_equal(input_option_string("", "port", "3333", buf,
	    sizeof buf, err, sizeof err), 0);
	assert_string_equal(buf, "3333");
	assert_int_equal(input_option_string("port=9", "port", "3333", buf,
	    sizeof buf, err, sizeof err), 0);
	assert_string_equal(buf, "9");
	assert_int_equal(input_option_string("bind=0123456789", "bind", "",
	    buf, sizeof buf, err, sizeof err), -1);
	assert_string_equal(err, "bind: value too long");
	assert_int_equal(input_parse_long("65535", 1, 65535, &n), 0);
	assert_int_equal(n, 65535);
	assert_int_equal(input_parse_long("65536", 1, 65535, &n), -1);
	assert_int_equal(input_parse_long("0", 1, 65535, &n), -1);
	assert_int_equal(input_parse_long("", 1, 65535, &n), -1);
	assert_int_equal(input_parse_long("12a", 1, 65535, &n), -1);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_number_default_range_and_words),
		cmocka_unit_test(test_string_and_long),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
