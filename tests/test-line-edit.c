/* SPDX-License-Identifier: ISC */
/*
 * test-line-edit.c - the prompts' line editor: moving, erasing, the
 * selected start value, history, ~ and Tab completion of paths.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "keys.h"
#include "line-edit.h"
#include "testutil.h"

static void
type(struct line_edit *e, const char *s)
{
	while (*s != '\0')
		assert_int_equal(line_edit_key(e, (unsigned char)*s++), 1);
}

/* A value to start with is selected: typing replaces it, a motion or
   Backspace ends the selection (Backspace clearing it). */
static void
start_value_selected(void **state)
{
	struct line_edit e;

	(void)state;
	line_edit_start(&e, "rec-20261224-230428", NULL);
	assert_true(e.selected);
	type(&e, "zz");
	assert_string_equal(e.buf, "zz");
	line_edit_start(&e, "rec-1", NULL);
	line_edit_key(&e, KEY_APP_BACKSPACE);
	assert_string_equal(e.buf, "");
	line_edit_start(&e, "rec-1", NULL);
	line_edit_key(&e, KEY_APP_END);
	type(&e, "x");
	assert_string_equal(e.buf, "rec-1x");
}

static void
moves_and_erases(void **state)
{
	struct line_edit e;

	(void)state;
	line_edit_start(&e, "", NULL);
	type(&e, "abc def");
	line_edit_key(&e, KEY_APP_LEFT);
	line_edit_key(&e, KEY_APP_LEFT);
	type(&e, "X");
	assert_string_equal(e.buf, "abc dXef");
	line_edit_key(&e, KEY_CTRL('a'));
	line_edit_key(&e, KEY_APP_DELETE);
	assert_string_equal(e.buf, "bc dXef");
	line_edit_key(&e, KEY_APP_RIGHT);
	line_edit_key(&e, KEY_CTRL('k'));
	assert_string_equal(e.buf, "b");
	line_edit_key(&e, KEY_CTRL('e'));
	type(&e, "/some/path");
	line_edit_key(&e, KEY_CTRL('w'));
	assert_string_equal(e.buf, "b/some/");
	line_edit_key(&e, KEY_CTRL('w'));
	assert_string_equal(e.buf, "b/");
	line_edit_key(&e, KEY_CTRL('u'));
	assert_string_equal(e.buf, "");
	assert_int_equal(e.cur, 0);
	/* Backspace at the start and Delete at the end do nothing. */
	line_edit_key(&e, KEY_APP_BACKSPACE);
	type(&e, "ab");
	line_edit_key(&e, KEY_APP_DELETE);
	line_edit_key(&e, KEY_APP_HOME);
	line_edit_key(&e, KEY_APP_BACKSPACE);
	assert_string_equal(e.buf, "ab");
	/* Not the editor's: Enter and Esc go to the caller. */
	assert_int_equal(line_edit_key(&e, KEY_APP_ENTER), 0);
	assert_int_equal(line_edit_key(&e, KEY_APP_ESC), 0);
}

/* The cursor steps over a UTF-8 character whole. */
static void
utf8_whole(void **state)
{
	struct line_edit e;

	(void)state;
	line_edit_start(&e, "", NULL);
	type(&e, "a\xc3\xa9");
	line_edit_key(&e, KEY_APP_LEFT);
	assert_int_equal(e.cur, 1);
	line_edit_key(&e, KEY_APP_END);
	line_edit_key(&e, KEY_APP_BACKSPACE);
	assert_string_equal(e.buf, "a");
}

static void
history_up_down(void **state)
{
	struct line_history h = { .n = 0 };
	struct line_edit e;

	(void)state;
	line_edit_start(&e, "", &h);
	type(&e, "one");
	line_edit_done(&e);
	line_edit_start(&e, "", &h);
	type(&e, "two");
	line_edit_done(&e);
	line_edit_start(&e, "", &h);
	line_edit_done(&e);		/* nothing: not remembered */
	line_edit_start(&e, "", &h);
	type(&e, "two");
	line_edit_done(&e);		/* the same again: once */
	assert_int_equal(h.n, 2);
	line_edit_start(&e, "", &h);
	type(&e, "new");
	line_edit_key(&e, KEY_APP_UP);
	assert_string_equal(e.buf, "two");
	line_edit_key(&e, KEY_APP_UP);
	assert_string_equal(e.buf, "one");
	line_edit_key(&e, KEY_APP_UP);
	assert_string_equal(e.buf, "one");
	line_edit_key(&e, KEY_APP_DOWN);
	line_edit_key(&e, KEY_APP_DOWN);
	assert_string_equal(e.buf, "new");
}

/* ~ is the home; Tab completes a unique match whole (a folder with its
   '/'), several to what they share. */
static void
tilde_and_tab(void **state)
{
	char dir[64], path[256], out[256];
	struct line_edit e;
	FILE *f;

	(void)state;
	assert_int_equal(make_temp_dir(dir, sizeof dir, "test-line-edit"), 0);
	assert_int_equal(setenv("HOME", dir, 1), 0);
	line_edit_expand("~/x.take", out, sizeof out);
	snprintf(path, sizeof path, "%s/x.take", dir);
	assert_string_equal(out, path);
	line_edit_expand("a~/b", out, sizeof out);
	assert_string_equal(out, "a~/b");
	snprintf(path, sizeof path, "%s/takes", dir);
	assert_int_equal(mkdir(path, 0755), 0);
	snprintf(path, sizeof path, "%s/takes/bully.take", dir);
	assert_non_null(f = fopen(path, "w"));
	fclose(f);
	snprintf(path, sizeof path, "%s/takes/bull-2.take", dir);
	assert_non_null(f = fopen(path, "w"));
	fclose(f);
	line_edit_start(&e, "", NULL);
	type(&e, "~/ta");
	assert_int_equal(line_edit_key(&e, KEY_APP_TAB), 1);
	assert_string_equal(e.buf, "~/takes/");
	line_edit_key(&e, KEY_APP_TAB);
	assert_string_equal(e.buf, "~/takes/bull");
	type(&e, "y");
	line_edit_key(&e, KEY_APP_TAB);
	assert_string_equal(e.buf, "~/takes/bully.take");
	line_edit_start(&e, "", NULL);
	type(&e, "~/nothing");
	assert_int_equal(line_edit_complete(&e), 0);
	assert_string_equal(e.buf, "~/nothing");
	assert_int_equal(remove_tree(dir), 0);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(start_value_selected),
		cmocka_unit_test(moves_and_erases),
		cmocka_unit_test(utf8_whole),
		cmocka_unit_test(history_up_down),
		cmocka_unit_test(tilde_and_tab),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
