/* SPDX-License-Identifier: ISC */
/*
 * testutil.h - helpers the cmocka tests share: a scratch directory under
 * /tmp and its removal, whole files written and read back, a count of a
 * directory's entries, deterministic test data, and a decimal-comma
 * locale.
 *
 * Helpers that check something do it with cmocka's assertions, so they
 * are for use inside a running test (or its setup and teardown); a
 * failed check fails that test.
 *
 * Typical use, in a test's setup and teardown:
 *
 *	if (make_temp_dir(fx->dir, sizeof fx->dir, "test-take") != 0)
 *		return -1;
 *	...
 *	remove_tree(fx->dir);
 */
#ifndef TESTUTIL_H
#define TESTUTIL_H

#include <stddef.h>
#include <stdint.h>

/*
 * Make a new, empty directory "/tmp/NAME.XXXXXX" (the Xs made unique by
 * mkdtemp()) and put its path in dir, which holds size bytes.  Returns 0,
 * or -1 with errno set when the path does not fit or mkdtemp() fails.
 */
int make_temp_dir(char *dir, size_t size, const char *name);

/*
 * Remove path and, if it is a directory, everything below it, as
 * "rm -rf" would; symbolic links are removed, never followed.  A path
 * that does not exist is not an error.  Returns 0 when path is gone,
 * -1 when something could not be removed (what could be is).
 */
int remove_tree(const char *path);

/*
 * Create or truncate the file path and write the len bytes at data
 * (NUL bytes included); asserts that every step succeeds.
 */
void write_file(const char *path, const char *data, size_t len);

/* write_file() of the string text, without its terminating NUL. */
void write_text(const char *path, const char *text);

/*
 * The whole file path (its first 1 MiB less one byte) in a new,
 * NUL-terminated buffer of 1 MiB; the caller frees it.  Asserts that
 * the file opens.
 */
char *slurp(const char *path);

/*
 * How many entries the directory dir holds other than "." and "..":
 * say, that no temporary file was left behind.  Asserts that it opens.
 */
int entries(const char *dir);

/*
 * The next number of a deterministic stream, uniform in [lo, hi): no
 * rand(), the same on every host.  *s is the stream's state: any value
 * seeds it, and each call moves it on.
 */
double lcg(uint64_t *s, double lo, double hi);

/*
 * Set LC_NUMERIC to the first installed locale of a few whose decimal
 * point is a comma, and return the setting it had, for restore_locale().
 * When none is installed the test is skipped (cmocka's skip()), and this
 * does not return.
 */
char *use_comma_locale(void);

/* Put back the LC_NUMERIC setting use_comma_locale() returned; frees it. */
void restore_locale(char *saved);

#endif
