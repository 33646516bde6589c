/* SPDX-License-Identifier: ISC */
/*
 * test-panels.c - each panel's own state driven directly, without the
 * app: the prompt's line and answer, the replay's position, what review
 * keeps and deletes, the record phases, the takes list's selection, the
 * help's scrolling; and the key table, whose
 * every binding names the function it runs.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app.h"
#include "keys.h"
#include "panel-help.h"
#include "panel-prompt.h"
#include "panel-record.h"
#include "panel-replay.h"
#include "panel-review.h"
#include "panel-takes.h"
#include "testutil.h"

/* Every key runs a function; every hint says what it does; a note
   (key 0) runs nothing, and a row sharing the hint above is its mode's. */
static void
test_every_binding_names_a_function(void **state)
{
	const struct key_binding *b, *hint = NULL;
	size_t keys = 0;

	(void)state;
	for (b = keys_table; b->key != -1; b++) {
		if (b->label != NULL) {
			assert_non_null(b->help);
			assert_true(b->help[0] != '\0');
			hint = b;
		} else {
			assert_null(b->help);
			assert_non_null(hint);
			assert_int_equal(b->mode, hint->mode);
		}
		if (b->key == 0) {
			assert_null(b->cmd);
			assert_non_null(b->label);
		} else {
			assert_non_null(b->cmd);
			keys++;
		}
	}
	assert_true(keys > 50);
}

/* A value to start with is selected: typing replaces it, a motion keeps
   it; Ctrl-U clears what is before the cursor; Enter's answer is the
   name without ".take". */
static void
test_prompt_edits_and_answers(void **state)
{
	struct prompt_panel p;
	char text[PATH_MAX];

	(void)state;
	memset(&p, 0, sizeof p);
	prompt_panel_start(&p, PROMPT_RENAME, "rec-20261224-230428");
	assert_int_equal(p.what, PROMPT_RENAME);
	assert_false(prompt_panel_confirms(&p));
	assert_true(prompt_panel_edit(&p, 'z'));
	assert_string_equal(p.edit.buf, "z");
	(void)prompt_panel_edit(&p, 'z');
	for (const char *c = ".take"; *c != '\0'; c++)
		(void)prompt_panel_edit(&p, *c);
	assert_int_equal(prompt_panel_answer(&p, text, sizeof text),
	    PROMPT_RENAME);
	assert_string_equal(text, "zz");
	assert_int_equal(p.what, PROMPT_NONE);

	/* Kept by a motion, then erased before the cursor. */
	prompt_panel_start(&p, PROMPT_SAVE, "follower");
	(void)prompt_panel_edit(&p, KEY_APP_LEFT);
	assert_string_equal(p.edit.buf, "follower");
	(void)prompt_panel_edit(&p, KEY_CTRL('u'));
	assert_string_equal(p.edit.buf, "r");
	prompt_panel_cancel(&p);
	assert_int_equal(p.what, PROMPT_NONE);

	/* The name typed before comes back with Up. */
	prompt_panel_start(&p, PROMPT_SAVE, "");
	(void)prompt_panel_edit(&p, KEY_APP_UP);
	assert_string_equal(p.edit.buf, "zz.take");
	prompt_panel_cancel(&p);
}

/* A path's ~ is the home's; a path keeps its ".take". */
static void
test_prompt_load_expands_home(void **state)
{
	struct prompt_panel p;
	char text[PATH_MAX];

	(void)state;
	assert_int_equal(setenv("HOME", "/nonexistent/pm-home", 1), 0);
	memset(&p, 0, sizeof p);
	prompt_panel_start(&p, PROMPT_LOAD, "");
	for (const char *c = "~/a.take"; *c != '\0'; c++)
		(void)prompt_panel_edit(&p, *c);
	assert_int_equal(prompt_panel_answer(&p, text, sizeof text),
	    PROMPT_LOAD);
	assert_string_equal(text, "/nonexistent/pm-home/a.take");
}

/* A question names its take and takes y or n. */
static void
test_prompt_asks(void **state)
{
	struct prompt_panel p;

	(void)state;
	memset(&p, 0, sizeof p);
	prompt_panel_ask(&p, PROMPT_DELETE, "delete %s? (y/n) ", "stalky");
	assert_string_equal(p.ask, "delete stalky? (y/n) ");
	assert_true(prompt_panel_confirms(&p));
	assert_string_equal(p.edit.buf, "");
	/* A prompt for a name has no question of its own. */
	prompt_panel_start(&p, PROMPT_SAVE, "");
	assert_string_equal(p.ask, "");
}

/* A take of n rows, the main character at x = row. */
static void
make_take(struct take *t, size_t n)
{
	take_init(t);
	assert_int_equal(take_alloc(t, n, 1), 0);
	for (size_t i = 0; i < n; i++) {
		t->main[i] = (struct pm_pose){ .x = (double)i };
		t->reactor[i] = (struct pm_pose){ .x = -(double)i };
	}
}

/* The replay moves by its speed each tick, shows its row, and stops,
   paused, on the last one; an empty take is not replayed. */
static void
test_replay_plays_to_its_end(void **state)
{
	struct replay_panel p;
	struct take t, empty;
	struct pm_pose m = { 0 }, r = { 0 };

	(void)state;
	replay_panel_init(&p);
	take_init(&empty);
	assert_int_equal(replay_panel_start(&p, &empty, "none"), -1);
	make_take(&t, 10);
	assert_int_equal(replay_panel_start(&p, &t, "ten"), 0);
	assert_null(t.main);			/* moved in */
	assert_string_equal(p.take.name, "ten");
	replay_panel_tick(&p, &m, &r);
	assert_true(p.pos == 1 && m.x == 1 && r.x == -1);
	p.speed = 4;
	replay_panel_tick(&p, &m, &r);
	assert_true(p.pos == 5 && m.x == 5);
	assert_false(p.paused);
	replay_panel_tick(&p, &m, &r);
	replay_panel_tick(&p, &m, &r);
	assert_true(p.pos == 9 && m.x == 9);
	assert_true(p.paused);
	replay_panel_tick(&p, &m, &r);
	assert_true(p.pos == 9);
	replay_panel_free(&p);
}

/* Whether the store holds a file called name.take. */
static int
stored(const struct store *s, const char *name)
{
	char path[PATH_MAX];

	store_path(s, name, path, sizeof path);
	return access(path, F_OK) == 0;
}

/*
 * x or r on a recording the recorder wrote deletes it; once s saved it
 * under the user's name it is kept, and says so; a recording gone from
 * under it is an error, not a deletion.
 */
static void
test_review_keeps_what_was_saved(void **state)
{
	char dir[64], err[PATH_MAX + 256], path[PATH_MAX];
	struct store st;
	struct review_panel p;
	struct take t;

	(void)state;
	assert_int_equal(make_temp_dir(dir, sizeof dir, "pm-panels"), 0);
	assert_int_equal(store_open(&st, dir, err, sizeof err), 0);
	make_take(&t, 10);
	review_panel_init(&p);

	review_panel_start(&p, "rec-1");
	assert_int_equal(store_save(&st, "rec-1", &t, 0, err, sizeof err), 0);
	assert_int_equal(review_panel_drop(&p, &st, err, sizeof err),
	    REVIEW_DELETED);
	assert_false(stored(&st, "rec-1"));

	review_panel_start(&p, "rec-2");
	assert_false(p.saved);
	assert_int_equal(store_save(&st, "rec-2", &t, 0, err, sizeof err), 0);
	assert_int_equal(review_panel_save_as(&p, &st, "mine", err,
	    sizeof err), 0);
	assert_true(p.saved);
	assert_string_equal(p.name, "mine");
	assert_false(stored(&st, "rec-2"));
	assert_int_equal(review_panel_drop(&p, &st, err, sizeof err),
	    REVIEW_KEPT);
	assert_true(stored(&st, "mine"));

	/* A name taken is refused, and the recording stays the recorder's. */
	review_panel_start(&p, "rec-3");
	assert_int_equal(store_save(&st, "rec-3", &t, 0, err, sizeof err), 0);
	assert_int_equal(review_panel_save_as(&p, &st, "mine", err,
	    sizeof err), -1);
	assert_false(p.saved);
	assert_string_equal(p.name, "rec-3");
	store_path(&st, "rec-3", path, sizeof path);
	assert_int_equal(unlink(path), 0);
	assert_int_equal(review_panel_drop(&p, &st, err, sizeof err),
	    REVIEW_FAILED);
	assert_true(err[0] != '\0');

	review_panel_free(&p);
	take_free(&t);
	assert_int_equal(remove_tree(dir), 0);
}

/* Tab switches the kind; the keys drive the reactor in the second
   pass of a sequential recording only; the phase is said in words. */
static void
test_record_phases(void **state)
{
	struct record_panel p;

	(void)state;
	record_panel_init(&p);
	assert_string_equal(record_panel_phase_text(&p), "ready (sequential)");
	assert_false(record_panel_drives_reactor(&p));
	p.phase = REC_READY_REACTOR;
	assert_true(record_panel_drives_reactor(&p));
	assert_string_equal(record_panel_phase_text(&p),
	    "path done, ready for the reactor");
	record_panel_ready(&p);
	assert_int_equal(p.phase, REC_READY);
	record_panel_switch_kind(&p);
	assert_string_equal(record_panel_phase_text(&p),
	    "ready (simultaneous)");
	p.phase = REC_BOTH;
	assert_false(record_panel_drives_reactor(&p));
	record_panel_switch_kind(&p);
	assert_int_equal(p.kind, REC_SEQUENTIAL);
	record_panel_free(&p);
}

/* The list's selection moves within it and keeps in view. */
static void
test_takes_selection(void **state)
{
	struct takes_panel p;

	(void)state;
	takes_panel_init(&p, NULL);
	p.n = 25;
	p.entries = calloc(p.n, sizeof *p.entries);
	assert_non_null(p.entries);
	p.page = 10;
	assert_int_equal(takes_panel_key(&p, KEY_APP_UP), PANEL_HANDLED);
	assert_int_equal(p.sel, 0);
	(void)takes_panel_key(&p, KEY_APP_DOWN);
	assert_int_equal(p.sel, 1);
	(void)takes_panel_key(&p, KEY_APP_PGDN);	/* a page less one */
	assert_int_equal(p.sel, 10);
	assert_int_equal(p.top, 1);
	(void)takes_panel_key(&p, KEY_APP_END);
	assert_int_equal(p.sel, 24);
	assert_int_equal(p.top, 15);
	(void)takes_panel_key(&p, KEY_APP_PGDN);
	assert_int_equal(p.sel, 24);
	(void)takes_panel_key(&p, KEY_APP_HOME);
	assert_int_equal(p.sel, 0);
	assert_int_equal(p.top, 0);
	/* Not a moving key: the caller's. */
	assert_int_equal(takes_panel_key(&p, 'x'), PANEL_IGNORED);
	assert_int_equal(takes_panel_key(&p, KEY_APP_ENTER), PANEL_IGNORED);
	takes_panel_free(&p);
}

/* The help scrolls no further than its text, and opens at the top. */
static void
test_help_scrolls(void **state)
{
	struct help_panel h = { 0 };

	(void)state;
	help_panel_toggle(&h);
	assert_true(h.on);
	help_panel_fit(&h, 30, 12);
	(void)help_panel_key(&h, KEY_APP_UP);
	assert_int_equal(h.top, 0);
	(void)help_panel_key(&h, KEY_APP_PGDN);
	assert_int_equal(h.top, 11);
	(void)help_panel_key(&h, KEY_APP_PGDN);
	assert_int_equal(h.top, 18);
	(void)help_panel_key(&h, KEY_APP_DOWN);
	assert_int_equal(h.top, 18);
	assert_int_equal(help_panel_key(&h, 'q'), PANEL_IGNORED);
	help_panel_toggle(&h);
	help_panel_toggle(&h);
	assert_int_equal(h.top, 0);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_every_binding_names_a_function),
		cmocka_unit_test(test_prompt_edits_and_answers),
		cmocka_unit_test(test_prompt_load_expands_home),
		cmocka_unit_test(test_prompt_asks),
		cmocka_unit_test(test_replay_plays_to_its_end),
		cmocka_unit_test(test_review_keeps_what_was_saved),
		cmocka_unit_test(test_record_phases),
		cmocka_unit_test(test_takes_selection),
		cmocka_unit_test(test_help_scrolls),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
