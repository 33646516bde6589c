/* SPDX-License-Identifier: ISC */
/*
 * test-app.c - the interface's logic without a terminal: driving with
 * keys and pointer, play, the record/accept/play cycle, replay, the
 * takes list and its prompts, and the stage layout.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <limits.h>
#include <unistd.h>

#include "app.h"
#include "errmsg.h"
#include "puppeteer.h"
#include "testutil.h"
#include "ui.h"
#include "take-train.h"

struct fx {
	char dir[64];
	struct store store;
	struct app a;
};

/* A behaviour take: a follower demonstrated on a wandering path. */
static void
make_behaviour(struct take *t, size_t n)
{
	take_init(t);
	snprintf(t->name, sizeof t->name, "follower");
	assert_int_equal(take_alloc(t, n, 1), 0);
	path_wander(t->main, n, 40, 100, 60, 4);
	puppeteer_react(PUP_FOLLOWER, t->main, n, 40, NULL, 5, t->reactor);
}

static int
setup(void **state)
{
	struct fx *fx = calloc(1, sizeof *fx);
	char err[256];
	struct take t;

	if (make_temp_dir(fx->dir, sizeof fx->dir, "pm-app") != 0)
		return -1;
	if (store_open(&fx->store, fx->dir, err, sizeof err) != 0)
		return -1;
	make_behaviour(&t, 20 * 40);
	if (app_init(&fx->a, &fx->store, &t, "follower", 0) != 0)
		return -1;
	*state = fx;
	return 0;
}

static int
teardown(void **state)
{
	struct fx *fx = *state;

	app_finish(&fx->a);
	if (remove_tree(fx->dir) != 0)
		return -1;
	free(fx);
	return 0;
}

static void
ticks(struct app *a, int n)
{
	while (n-- > 0)
		app_tick(a);
}

/* Hold a key down as a terminal repeats it: every 2 ticks, n times. */
static void
hold(struct app *a, int key, int n)
{
	for (int i = 0; i < n; i++) {
		app_key(a, key);
		ticks(a, 2);
	}
}

static size_t
count_takes(struct fx *fx, int behaviours)
{
	struct store_entry *e;
	size_t n, k = 0;
	char err[256];

	assert_int_equal(store_list(&fx->store, &e, &n, err, sizeof err), 0);
	for (size_t i = 0; i < n; i++)
		k += !e[i].broken && (!behaviours || e[i].behaviour);
	free(e);
	return k;
}

static void
test_starts_playing(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;

	assert_int_equal(a->mode, MODE_PLAY);
	assert_true(a->sh.has_reactor);
	assert_string_equal(a->sh.active.name, "follower");
	assert_true(a->sh.main.x == 50 && a->sh.main.y == 30);
	ticks(a, 80);
	assert_int_equal(a->play.info.situation_count +
	    a->play.info.coherence_count, 79);
}

/* Keys move the main character; the reactor answers and follows. */
static void
test_keys_move_and_reactor_answers(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	double x0 = a->sh.main.x, y0;

	ticks(a, 40);
	hold(a, KEY_APP_RIGHT, 40);		/* 2 s walking east */
	assert_true(a->sh.main.x > x0 + 25);
	/* It looks where it goes. */
	assert_true(fabs(a->sh.main.dir) < 0.01);
	y0 = a->sh.main.y;
	hold(a, 'w', 20);			/* WASD too: north */
	assert_true(a->sh.main.y > y0 + 10);
	/* The follower ends up behind and near. */
	hold(a, KEY_APP_LEFT, 60);
	{
		double dx = a->sh.reactor.x - a->sh.main.x;
		double dy = a->sh.reactor.y - a->sh.main.y;

		assert_true(sqrt(dx * dx + dy * dy) < 20);
		assert_true(dx > 0);		/* behind a westward walker */
	}
	/* No key: it glides briefly, then stands. */
	x0 = a->sh.main.x;
	ticks(a, 4);
	assert_true(a->sh.main.x < x0);
	ticks(a, 40);
	x0 = a->sh.main.x;
	ticks(a, 10);
	assert_true(a->sh.main.x == x0);
	/* Q turns the look while standing. */
	{
		double d0 = a->sh.main.dir;

		app_key(a, 'q');
		assert_true(fabs(pm_wrap(a->sh.main.dir - d0) -
		    3.14159265358979 / 8) < 1e-6 ||
		    fabs(pm_wrap(a->sh.dmain.pose.dir - d0) -
		    3.14159265358979 / 8) < 1e-6);
	}
}

/*
 * Q/E turn the look from the walk while they repeat; let go, and the
 * walk looks where it goes again.  A pointer's walk has no offset.
 */
static void
test_look_offset_decays(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;

	hold(a, 'e', 4);
	assert_true(fabs(app_look_offset(a) + 3.14159265358979 / 2) < 1e-6);
	ticks(a, 40);
	assert_true(app_look_offset(a) == 0);
	hold(a, KEY_APP_RIGHT, 20);
	assert_true(fabs(a->sh.main.dir) < 0.01);
	/* Ten e and a q: 157.5 degrees, none of it on the pointer's way. */
	hold(a, 'e', 10);
	app_key(a, 'q');
	app_pointer(a, a->sh.main.x, a->sh.main.y + 20);
	assert_true(app_look_offset(a) == 0);
	ticks(a, 10);
	assert_true(fabs(a->sh.main.dir - 3.14159265358979 / 2) < 0.01);
}

/* A message too long keeps its subject's end and the reason's ends. */
static void
test_message_fit(void **state)
{
	char out[256];

	(void)state;
	errmsg_fit(out, sizeof out, "short: fits", 20);
	assert_string_equal(out, "short: fits");
	errmsg_fit(out, sizeof out, "/a/very/long/folder/name/bad.take:4: "
	    "missing column 't' (the header row first)", 60);
	assert_int_equal(strlen(out), 60);
	assert_non_null(strstr(out, "bad.take:4: missing"));
	assert_non_null(strstr(out, "first)"));
	assert_int_equal(strncmp(out, "/a/", 3), 0);
	errmsg_fit(out, sizeof out, "'rec-20261224-230428-a-long-one' is not a "
	    "take name: use up to 63 letters, digits, '-', '_' and '.' and "
	    "start with a letter or digit", 80);
	assert_int_equal(strlen(out), 80);
	assert_int_equal(strncmp(out, "'rec-20261224-230428-a-long-one' is "
	    "not a take name: use", 55), 0);
	/* UTF-8: a character is a column and is never cut. */
	errmsg_fit(out, sizeof out, "\u2192\u2192\u2192\u2192\u2192\u2192"
	    "\u2192\u2192\u2192\u2192", 7);
	assert_string_equal(out, "\u2192\u2192...\u2192\u2192");
	errmsg_fit(out, sizeof out, "no subject but long enough", 10);
	assert_string_equal(out, "no ...ough");
}

static void
test_pointer_walks_there(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;

	/* Turned by Q/E first (10 e and a q: 158 degrees), the pointer's
	   walk still looks where it goes, from its first step. */
	for (int i = 0; i < 10; i++)
		app_key(a, 'e');
	app_key(a, 'q');
	app_pointer(a, 80, 10);
	ticks(a, 1);
	assert_true(fabs(pm_wrap(a->sh.main.dir - atan2(-20, 30))) < 0.05);
	ticks(a, 9);
	assert_true(a->sh.main.x > 50 && a->sh.main.y < 30);
	assert_true(fabs(pm_wrap(a->sh.main.dir - atan2(-20, 30))) < 0.05);
	ticks(a, 80);
	assert_true(fabs(a->sh.main.x - 80) < 1e-6 &&
	    fabs(a->sh.main.y - 10) < 1e-6);
	/* Off the stage: clamped to its edge. */
	app_pointer(a, 500, -5);
	ticks(a, 200);
	assert_true(a->sh.main.x == 100 && a->sh.main.y == 0);
}

/* Sequential: path, then reactor, review, accept, play against it. */
static void
test_record_accept_play(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	size_t before = count_takes(fx, 1);

	app_key(a, 'r');
	assert_int_equal(a->mode, MODE_RECORD);
	assert_int_equal(a->rec.phase, REC_READY);
	app_key(a, ' ');
	assert_int_equal(a->rec.phase, REC_MAIN);
	hold(a, KEY_APP_RIGHT, 30);
	hold(a, KEY_APP_UP, 20);
	app_key(a, ' ');
	assert_int_equal(a->rec.phase, REC_READY_REACTOR);
	assert_true(a->rec.path.n >= 95 && a->rec.path.n <= 105);
	/* The path file is on disk meanwhile, as an input take. */
	assert_int_equal(count_takes(fx, 0) - count_takes(fx, 1), 1);
	app_key(a, ' ');
	assert_int_equal(a->rec.phase, REC_REACTOR);
	/* Be the reactor until the path has replayed: it ends by itself. */
	for (int i = 0; i < 80 && a->rec.phase == REC_REACTOR; i++)
		hold(a, KEY_APP_DOWN, 1);
	assert_int_equal(a->rec.phase, REC_REVIEW);
	assert_int_equal(a->review.take.n, a->rec.path.n);
	assert_non_null(a->review.take.reactor);
	/* The main character in the take is the recorded path. */
	assert_true(a->review.take.main[50].x == a->rec.path.main[50].x);
	/* The path copy is gone; the full take is in the store. */
	assert_int_equal(count_takes(fx, 0), count_takes(fx, 1));
	assert_int_equal(count_takes(fx, 1), before + 1);
	app_key(a, KEY_APP_ENTER);
	assert_int_equal(a->mode, MODE_PLAY);
	assert_true(strncmp(a->sh.active_from, "rec-", 4) == 0);
	assert_int_equal(a->sh.active.n, a->rec.path.n);
	ticks(a, 40);
	assert_true(a->sh.has_reactor);
	assert_true(a->play.info.situation_count > 0);
}

/* A front end's busy hook: keeps the message it was called with. */
static void
note_busy(struct app *a, void *ctx)
{
	snprintf(ctx, sizeof a->sh.message, "%s", a->sh.message);
}

/*
 * With tuning asked for (as the program asks unless --no-tune), an
 * accepted recording of 16 s or more is tuned before it plays, after
 * the front end was asked to show "tuning"; the status line says so,
 * and the take is saved again with what it plays.
 */

static void
test_record_accept_tunes(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	static const int walk[] = { KEY_APP_RIGHT, KEY_APP_UP, KEY_APP_LEFT,
	    KEY_APP_DOWN };
	char name[STORE_NAME_MAX], err[256], busy[sizeof a->sh.message] = "";
	struct take back;

	a->sh.train_flags = TAKE_TRAIN_TUNE;
	app_key(a, 'r');
	app_key(a, ' ');
	for (int i = 0; i < 8; i++)
		hold(a, walk[i % 4], i % 2 == 0 ? 120 : 60);
	app_key(a, ' ');
	app_key(a, ' ');
	for (int i = 0; i < 2000 && a->rec.phase == REC_REACTOR; i++)
		hold(a, walk[(i / 40) % 4], 1);
	assert_int_equal(a->rec.phase, REC_REVIEW);
	assert_true(a->review.take.n >= 16 * 40);
	snprintf(name, sizeof name, "%s", a->review.name);
	assert_int_equal(store_load(&fx->store, name, &back, err, sizeof err),
	    0);
	assert_false(back.tuned);	/* the recorder saved it untuned */
	take_free(&back);
	a->busy = note_busy;
	a->busy_ctx = busy;
	app_key(a, KEY_APP_ENTER);
	a->busy = NULL;
	/* Before the wait, the front end was asked to say what it does. */
	if (strstr(busy, "tuning") == NULL || strstr(busy, name) == NULL)
		fail_msg("before tuning: '%s'", busy);
	assert_int_equal(a->mode, MODE_PLAY);
	/* It says what the behaviour does, as the first screen does. */
	if (strncmp(a->sh.message, "accepted, tuned, saved: ", 24) != 0 ||
	    strstr(a->sh.message, " units ") == NULL)
		fail_msg("%s", a->sh.message);
	/* What it plays is saved with it: loaded again, it is not retuned. */
	assert_true(a->sh.active.tuned);
	assert_int_equal(store_load(&fx->store, name, &back, err, sizeof err),
	    0);
	assert_true(back.tuned);
	assert_int_equal(back.nparam, a->sh.active.nparam);
	assert_int_equal(back.n, a->sh.active.n);
	for (size_t i = 0; i < back.nparam; i++) {
		assert_string_equal(back.param[i].name,
		    a->sh.active.param[i].name);
		assert_true(back.param[i].value == a->sh.active.param[i].value);
	}
	ticks(a, 40);
	assert_true(a->play.info.situation_count > 0);
	busy[0] = '\0';
	assert_false(take_tunes_now(&back, a->sh.train_flags));
	a->busy = note_busy;
	assert_int_equal(app_activate(a, &back, name), 0);
	a->busy = NULL;
	assert_string_equal(busy, "");
	assert_true(a->sh.active_tuned);
	if (strstr(a->sh.message, ", tuned)") == NULL)
		fail_msg("%s", a->sh.message);
}

/* Simultaneous recording with a key set each; discard removes it. */
static void
test_record_simultaneous_discard(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	size_t before = count_takes(fx, 0);
	double rx;

	app_key(a, 'r');
	app_key(a, KEY_APP_TAB);
	assert_int_equal(a->rec.kind, REC_SIMULTANEOUS);
	app_key(a, ' ');
	assert_int_equal(a->rec.phase, REC_BOTH);
	rx = a->sh.reactor.x;
	for (int i = 0; i < 30; i++) {
		app_key(a, 'd');		/* main east */
		app_key(a, KEY_APP_LEFT);	/* reactor west */
		ticks(a, 2);
	}
	assert_true(a->sh.main.x > 60 && a->sh.reactor.x < rx - 10);
	app_key(a, 'p');			/* mode keys wait while recording */
	assert_int_equal(a->mode, MODE_RECORD);
	app_key(a, ' ');
	assert_int_equal(a->rec.phase, REC_REVIEW);
	assert_int_equal(count_takes(fx, 0), before + 1);
	app_key(a, 'x');
	assert_int_equal(count_takes(fx, 0), before);
	assert_int_equal(a->rec.phase, REC_READY);
}

/* Too short to be a behaviour: refused, kept for a retry or a save. */
static void
test_short_recording_refused(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;

	app_key(a, 'r');
	app_key(a, KEY_APP_TAB);
	app_key(a, ' ');
	ticks(a, 10);
	app_key(a, ' ');
	app_key(a, KEY_APP_ENTER);
	assert_int_equal(a->mode, MODE_RECORD);
	assert_int_equal(a->rec.phase, REC_REVIEW);
	assert_non_null(strstr(a->sh.message, "shorter than the window"));
	assert_string_equal(a->sh.active.name, "follower");
}

/* Save the reviewed take under a name of one's own. */
static void
test_save_as_after_recording(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	struct take t;
	char err[256];

	app_key(a, 'r');
	app_key(a, KEY_APP_TAB);
	app_key(a, ' ');
	ticks(a, 60);
	app_key(a, ' ');
	app_key(a, 's');
	assert_int_equal(a->prompt.what, PROMPT_SAVE);
	for (const char *c = "shy-one"; *c; c++)
		app_key(a, *c);
	app_key(a, KEY_APP_ENTER);
	assert_int_equal(a->prompt.what, PROMPT_NONE);
	assert_int_equal(store_load(&fx->store, "shy-one", &t, err,
	    sizeof err), 0);
	assert_string_equal(t.name, "shy-one");
	assert_int_equal(t.n, a->review.take.n);
	take_free(&t);
	app_key(a, KEY_APP_ENTER);
	assert_int_equal(a->mode, MODE_PLAY);
	assert_string_equal(a->sh.active_from, "shy-one");
}

/* s on a take saved already (an accepted recording) renames its one
   file, and never onto another take. */
static void
test_save_renames_saved_take(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	struct take t;
	char err[256], rec[STORE_NAME_MAX];
	size_t before;

	app_key(a, 'r');
	app_key(a, KEY_APP_TAB);
	app_key(a, ' ');
	ticks(a, 60);
	app_key(a, ' ');
	app_key(a, KEY_APP_ENTER);
	snprintf(rec, sizeof rec, "%s", a->sh.active_from);
	assert_true(strncmp(rec, "rec-", 4) == 0);
	assert_int_equal(store_save(&fx->store, "taken", &a->sh.active, 0,
	    err, sizeof err), 0);
	before = count_takes(fx, 0);
	app_key(a, 't');
	app_key(a, 's');
	assert_int_equal(a->prompt.what, PROMPT_SAVE);
	assert_non_null(strstr(a->prompt.ask, "rename to"));
	for (const char *c = "taken"; *c; c++)
		app_key(a, *c);
	app_key(a, KEY_APP_ENTER);
	assert_non_null(strstr(a->sh.message, "already exists"));
	assert_string_equal(a->sh.active_from, rec);
	assert_int_equal(count_takes(fx, 0), before);
	app_key(a, 's');
	for (const char *c = "mine"; *c; c++)
		app_key(a, *c);
	app_key(a, KEY_APP_ENTER);
	assert_string_equal(a->sh.active_from, "mine");
	assert_string_equal(a->sh.active.name, "mine");
	assert_int_equal(count_takes(fx, 0), before);	/* no copy */
	assert_int_equal(store_load(&fx->store, "mine", &t, err, sizeof err),
	    0);
	take_free(&t);
	assert_int_equal(store_load(&fx->store, rec, &t, err, sizeof err), -1);
}

static void
test_replay_controls(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;

	app_key(a, 'v');
	assert_int_equal(a->mode, MODE_REPLAY);
	ticks(a, 10);
	assert_true(a->replay.pos == 10);
	assert_true(a->sh.main.x == a->sh.active.main[10].x);
	assert_true(a->sh.reactor.y == a->sh.active.reactor[10].y);
	app_key(a, ' ');			/* pause */
	ticks(a, 10);
	assert_true(a->replay.pos == 10);
	app_key(a, '.');
	app_key(a, '.');
	assert_true(a->replay.pos == 12);
	app_key(a, ',');
	assert_true(a->replay.pos == 11);
	app_key(a, KEY_APP_RIGHT);		/* one second on */
	assert_true(a->replay.pos == 51);
	app_key(a, KEY_APP_LEFT);
	app_key(a, KEY_APP_LEFT);
	assert_true(a->replay.pos == 0);
	app_key(a, '+');
	app_key(a, ' ');
	ticks(a, 5);
	assert_true(a->replay.pos == 10);	/* twice as fast */
	app_key(a, KEY_APP_END);
	ticks(a, 3);
	assert_true(a->replay.paused);		/* stops at the end */
	assert_true(a->replay.pos == (double)(a->sh.active.n - 1));
}

/* The takes list: save the active one, rename, use, delete. */
static void
test_takes_list(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;

	app_key(a, 't');
	assert_int_equal(a->mode, MODE_TAKES);
	assert_int_equal(a->takes.n, 0);
	app_key(a, 's');
	assert_int_equal(a->prompt.what, PROMPT_SAVE);
	assert_string_equal(a->prompt.edit.buf, "follower");
	app_key(a, KEY_APP_ENTER);
	assert_int_equal(a->takes.n, 1);
	assert_string_equal(a->takes.entries[0].name, "follower");
	assert_true(a->takes.entries[0].behaviour);
	/* A bad name is refused with a message; the take stays. */
	app_key(a, 'n');
	app_key(a, KEY_APP_BACKSPACE);
	app_key(a, '/');
	app_key(a, KEY_APP_ENTER);
	assert_int_equal(a->takes.n, 1);
	assert_string_equal(a->takes.entries[0].name, "follower");
	assert_true(a->sh.message[0] != '\0');
	app_key(a, 'n');
	for (int i = 0; i < 8; i++)
		app_key(a, KEY_APP_BACKSPACE);
	/* Typed as its file's name, it is the name; the active one, renamed,
	   goes by it. */
	for (const char *c = "stalky.take"; *c; c++)
		app_key(a, *c);
	app_key(a, KEY_APP_ENTER);
	assert_string_equal(a->takes.entries[0].name, "stalky");
	assert_string_equal(a->sh.active_from, "stalky");
	assert_string_equal(a->sh.active.name, "stalky");
	app_key(a, KEY_APP_ENTER);
	assert_int_equal(a->mode, MODE_PLAY);
	assert_string_equal(a->sh.active_from, "stalky");
	app_key(a, 't');
	app_key(a, 'x');
	assert_int_equal(a->prompt.what, PROMPT_DELETE);
	assert_string_equal(a->prompt.ask, "delete stalky? (y/n) ");
	app_key(a, 'n');			/* no: kept */
	assert_int_equal(a->takes.n, 1);
	app_key(a, 'x');
	app_key(a, 'y');
	assert_int_equal(a->takes.n, 0);
	/* Esc cancels a prompt; a load of a missing file says why. */
	app_key(a, 'l');
	for (const char *c = "/nonexistent.take"; *c; c++)
		app_key(a, *c);
	app_key(a, KEY_APP_ENTER);
	assert_non_null(strstr(a->sh.message, "No such file"));
	app_key(a, 'l');
	app_key(a, KEY_APP_ESC);
	assert_int_equal(a->prompt.what, PROMPT_NONE);
	assert_int_equal(a->mode, MODE_TAKES);
}

/*
 * A tracker loses the main character while recording: a short gap is
 * bridged by a straight line once it is seen again; a long one is
 * written marked lost, not as the character standing still.
 */
static void
test_dropout_while_recording(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	struct pm_pose p = { 20, 30, 0 };
	struct take t;
	size_t lost_rows = 0, i0;

	app_key(a, 'r');
	app_key(a, KEY_APP_TAB);
	app_key(a, ' ');
	for (int i = 0; i < 10; i++) {		/* seen, walking east */
		p.x += 0.5;
		app_pose(a, 0, &p);
		app_tick(a);
	}
	app_lost(a, 0);
	ticks(a, 9);				/* short: 9 rows */
	p.x += 5;				/* seen again further on */
	app_pose(a, 0, &p);
	app_tick(a);
	app_lost(a, 0);
	ticks(a, 30);				/* long: 30 rows */
	app_pose(a, 0, &p);
	app_tick(a);
	app_key(a, ' ');
	assert_int_equal(a->rec.phase, REC_REVIEW);
	t = a->review.take;
	assert_int_equal(t.n, 10 + 9 + 1 + 30 + 1);
	assert_non_null(t.lost);
	/* The short gap: evenly spaced from 25 to 30, nothing marked. */
	i0 = 9;
	for (size_t k = 1; k <= 10; k++) {
		double want = 25 + 5.0 * (double)k / 10;

		assert_true(fabs(t.main[i0 + k].x - want) < 1e-9);
		assert_int_equal(t.lost[i0 + k], 0);
	}
	/* The long one: held and marked. */
	for (size_t k = 20; k < 50; k++) {
		lost_rows += t.lost[k] == TAKE_LOST_MAIN;
		assert_true(t.main[k].x == 30);
	}
	assert_int_equal(lost_rows, 30);
	assert_int_equal(t.lost[50], 0);
	/* And so the file says. */
	{
		struct take back;
		char err[256];

		assert_int_equal(store_load(&fx->store, a->review.name, &back,
		    err, sizeof err), 0);
		assert_non_null(back.lost);
		assert_memory_equal(back.lost, t.lost, t.n);
		take_free(&back);
	}
}

/* A lost character is shown as lost for the hold time, then hidden. */
static void
test_lost_hold(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	struct pm_pose p = { 40, 20, 1 };

	app_pose(a, 0, &p);
	app_tick(a);
	assert_false(a->sh.ses.lost[0]);
	app_lost(a, 0);
	ticks(a, 40);
	assert_true(a->sh.ses.lost[0] && !app_hidden(a, 0));
	assert_true(a->sh.main.x == 40 && a->sh.main.y == 20);	/* held */
	ticks(a, 41);
	assert_true(app_hidden(a, 0));
	app_pose(a, 0, &p);
	assert_false(a->sh.ses.lost[0]);
	assert_false(app_hidden(a, 0));
}

/*
 * i in the review asks, saying what it takes out; on a y it trims the
 * unsaved recording, on disk too.  Once saved with s, the take is the
 * user's: i writes the trimmed copy beside it, and x leaves it.
 */
static void
test_trim_in_review(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	struct take back;
	char err[256];

	app_key(a, 'r');
	app_key(a, KEY_APP_TAB);
	app_key(a, ' ');
	hold(a, 'd', 20);			/* walk 1 s */
	ticks(a, 160);				/* stop: stand 4 s */
	hold(a, 'd', 20);
	app_key(a, ' ');
	assert_int_equal(a->rec.phase, REC_REVIEW);
	assert_true(a->review.take.n > 230);
	app_key(a, 'i');
	assert_int_equal(a->prompt.what, PROMPT_TRIM);
	assert_non_null(strstr(a->prompt.ask, "trim 1 pause ("));
	app_key(a, 'n');
	assert_true(a->review.take.n > 230);
	assert_string_equal(a->sh.message, "not trimmed");
	app_key(a, 'i');
	app_key(a, 'y');
	assert_non_null(strstr(a->sh.message, "trimmed rec-"));
	assert_true(a->review.take.n < 120);
	assert_int_equal(store_load(&fx->store, a->review.name, &back, err,
	    sizeof err), 0);
	assert_int_equal(back.n, a->review.take.n);
	take_free(&back);
	app_key(a, 'i');			/* nothing more to trim */
	assert_non_null(strstr(a->sh.message, "no pause"));

	/* Saved: trimmed beside it, and x keeps it. */
	app_key(a, 'r');
	app_key(a, ' ');
	hold(a, 'd', 20);
	ticks(a, 160);
	hold(a, 'd', 20);
	app_key(a, ' ');
	app_key(a, 's');
	for (const char *c = "mine"; *c; c++)
		app_key(a, *c);
	app_key(a, KEY_APP_ENTER);
	assert_true(a->review.saved);
	app_key(a, 'i');
	assert_non_null(strstr(a->prompt.ask, "out of mine into a copy?"));
	app_key(a, 'y');
	assert_string_equal(a->review.name, "mine-trimmed");
	assert_int_equal(store_load(&fx->store, "mine", &back, err,
	    sizeof err), 0);
	assert_true(back.n > 230);
	take_free(&back);
	app_key(a, 'x');
	assert_int_equal(a->rec.phase, REC_READY);
	assert_int_equal(store_load(&fx->store, "mine", &back, err,
	    sizeof err), 0);
	take_free(&back);
	assert_int_equal(store_load(&fx->store, "mine-trimmed", &back, err,
	    sizeof err), 0);
	take_free(&back);
}

/* Buttons or a script: record, stop, play (accept), next take. */
static void
test_commands(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	char err[PATH_MAX + 256];

	app_command(a, 0);			/* record: the mode */
	assert_int_equal(a->mode, MODE_RECORD);
	app_key(a, KEY_APP_TAB);
	app_command(a, 0);			/* record: start */
	assert_int_equal(a->rec.phase, REC_BOTH);
	ticks(a, 60);
	app_command(a, 1);			/* play waits while recording */
	assert_int_equal(a->rec.phase, REC_BOTH);
	app_command(a, 2);			/* stop */
	assert_int_equal(a->rec.phase, REC_REVIEW);
	app_command(a, 1);			/* play: accept */
	assert_int_equal(a->mode, MODE_PLAY);
	assert_true(strncmp(a->sh.active_from, "rec-", 4) == 0);
	/* next: back to another saved behaviour (a copy, saved beside it:
	   s would rename the accepted take, saved already). */
	assert_int_equal(store_save(&fx->store, "saved", &a->sh.active, 0,
	    err, sizeof err), 0);
	app_key(a, 't');
	app_command(a, 3);
	assert_int_equal(a->mode, MODE_PLAY);
	assert_string_equal(a->sh.active_from, "saved");
	app_command(a, 3);
	assert_true(strncmp(a->sh.active_from, "rec-", 4) == 0);
}

static void
test_help_and_quit(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;

	app_key(a, '?');
	assert_true(a->help.on);
	app_key(a, 'z');			/* any key closes it */
	assert_false(a->help.on);
	assert_false(a->quit);
	app_key(a, 'X');
	assert_true(a->quit);
	/* The overlay lists X under "Any time": it quits from there too. */
	a->quit = 0;
	app_key(a, '?');
	app_key(a, 'X');
	assert_true(a->quit);
}

/* The help overlay: it scrolls as far as the front end says, a page at
   a time too, and a key that closes it does nothing else. */
static void
test_help_scrolls_and_closes(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;

	app_key(a, KEY_APP_F1);
	assert_true(a->help.on);
	a->help.max = 5;
	a->help.page = 3;
	app_key(a, KEY_APP_DOWN);
	assert_int_equal(a->help.top, 1);
	app_key(a, KEY_APP_PGDN);
	assert_int_equal(a->help.top, 4);
	app_key(a, KEY_APP_PGDN);
	assert_int_equal(a->help.top, 5);	/* no further than the end */
	app_key(a, KEY_APP_UP);
	assert_int_equal(a->help.top, 4);
	app_key(a, KEY_APP_PGUP);
	app_key(a, KEY_APP_PGUP);
	assert_int_equal(a->help.top, 0);
	app_key(a, 'r');			/* closes, records nothing */
	assert_false(a->help.on);
	assert_int_equal(a->mode, MODE_PLAY);
	app_key(a, '?');
	assert_int_equal(a->help.top, 0);	/* opens at the top */
	app_key(a, '?');
	assert_false(a->help.on);
}

/* Capitals mean what the small letters do, unless taken: X quits where
   x does not, T is the trail where t is the takes list. */
static void
test_capitals(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	double y0, x0, dir0;

	ticks(a, 40);
	y0 = a->sh.main.y;
	hold(a, 'W', 20);
	assert_true(a->sh.main.y > y0 + 10);
	x0 = a->sh.main.x;
	hold(a, 'A', 20);
	assert_true(a->sh.main.x < x0 - 10);
	y0 = a->sh.main.y;
	hold(a, 'S', 20);
	assert_true(a->sh.main.y < y0 - 10);
	x0 = a->sh.main.x;
	hold(a, 'D', 20);
	assert_true(a->sh.main.x > x0 + 10);
	ticks(a, 40);				/* stands still */
	dir0 = a->sh.dmain.pose.dir;
	app_key(a, 'Q');
	assert_true(fabs(pm_wrap(a->sh.dmain.pose.dir - dir0 -
	    3.14159265 / 8)) < 1e-6);
	app_key(a, 'E');
	assert_true(fabs(pm_wrap(a->sh.dmain.pose.dir - dir0)) < 1e-6);

	app_key(a, 'x');			/* nothing in PLAY */
	assert_false(a->quit);
	assert_int_equal(a->mode, MODE_PLAY);
	app_key(a, 'T');
	assert_true(a->sh.trail_on);
	assert_int_equal(a->mode, MODE_PLAY);
	app_key(a, 'R');			/* record, as r */
	assert_int_equal(a->mode, MODE_RECORD);
	app_key(a, 'P');
	assert_int_equal(a->mode, MODE_PLAY);
	app_key(a, 'V');
	assert_int_equal(a->mode, MODE_REPLAY);
	app_key(a, KEY_APP_ESC);		/* back to play */
	assert_int_equal(a->mode, MODE_PLAY);
	app_key(a, 'X');
	assert_true(a->quit);
}

/* A yes/no question: Y is yes; n, Esc and any other key are no. */
static void
test_delete_confirm(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;

	app_key(a, 't');
	app_key(a, 's');			/* save the active one */
	app_key(a, KEY_APP_ENTER);
	assert_int_equal(count_takes(fx, 1), 1);
	app_key(a, 't');
	for (int i = 0; i < 3; i++) {
		static const int no[] = { 'n', KEY_APP_ESC, 'q' };

		app_key(a, KEY_APP_DELETE);
		assert_int_equal(a->prompt.what, PROMPT_DELETE);
		app_key(a, no[i]);
		assert_int_equal(a->prompt.what, PROMPT_NONE);
		assert_string_equal(a->sh.message, "not deleted");
		assert_int_equal(count_takes(fx, 1), 1);
	}
	app_key(a, 'x');
	app_key(a, 'X');			/* no, and no quitting */
	assert_false(a->quit);
	assert_int_equal(count_takes(fx, 1), 1);
	app_key(a, 'x');
	app_key(a, 'Y');
	assert_int_equal(count_takes(fx, 1), 0);
	assert_false(a->quit);
}

/* A name is typed as it is: capitals and the letters the modes bind. */
static void
test_prompt_types_every_letter(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;

	app_key(a, 't');
	app_key(a, 's');
	while (a->prompt.edit.len > 0)
		app_key(a, KEY_APP_BACKSPACE);
	for (const char *c = "XTpwSq?"; *c != '\0'; c++)
		app_key(a, *c);
	assert_string_equal(a->prompt.edit.buf, "XTpwSq?");
	assert_false(a->quit);
	assert_false(a->help.on);
	app_key(a, KEY_APP_ESC);
	assert_int_equal(a->prompt.what, PROMPT_NONE);
	assert_string_equal(a->sh.message, "cancelled");
}

/* The modes that apply follow the state; the panel's hints come from
   them. */
static void
test_key_modes(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	enum key_mode m[APP_KEY_MODES];
	char hints[512];
	size_t n;

	n = app_key_modes(a, m);
	assert_int_equal(n, 4);
	assert_int_equal(m[0], KEYS_DRIVE);
	assert_int_equal(m[1], KEYS_PLAY);
	keys_hints(m, 2, hints, sizeof hints, 0);
	assert_non_null(strstr(hints, "arrows/WASD move"));
	assert_non_null(strstr(hints, "Space restart"));
	app_key(a, 'r');
	/* Sequential, ready: its hints are wider than 80 columns, and at 80
	   the last that fits whole ends the line, not a label cut off. */
	n = app_key_modes(a, m);
	assert_int_equal(m[2], KEYS_DRIVE);	/* the panel's own three */
	keys_hints(m, 3, hints, sizeof hints, 0);
	assert_true(strlen(hints) > 80);
	assert_non_null(strstr(hints, "Q/E turn  mouse walk to the pointer"));
	keys_hints(m, 3, hints, sizeof hints, 80);
	assert_true(strlen(hints) <= 80);
	assert_null(strstr(hints, "mouse"));
	assert_int_equal(strcmp(hints + strlen(hints) - strlen("Q/E turn"),
	    "Q/E turn"), 0);
	keys_hints(m, 3, hints, sizeof hints, 5);
	assert_string_equal(hints, "");
	app_key(a, KEY_APP_TAB);		/* simultaneous */
	n = app_key_modes(a, m);
	assert_int_equal(m[0], KEYS_RECORD);
	assert_int_equal(m[1], KEYS_RECORD_READY);
	assert_int_equal(m[2], KEYS_DRIVE_BOTH);
	assert_int_equal(m[n - 1], KEYS_MODES);
	app_key(a, ' ');			/* recording: no mode keys */
	n = app_key_modes(a, m);
	assert_int_equal(n, 3);
	assert_int_equal(m[1], KEYS_DRIVE_BOTH);
	assert_int_equal(m[2], KEYS_ALWAYS);
}

/* A recording interrupted (the program stops): its rows are on disk. */
static void
test_finish_keeps_recording(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	struct store_entry *e;
	size_t n, rows = 0;
	char err[256];

	app_key(a, 'r');
	app_key(a, KEY_APP_TAB);
	app_key(a, ' ');
	ticks(a, 100);
	app_finish(a);
	assert_int_equal(store_list(&fx->store, &e, &n, err, sizeof err), 0);
	for (size_t i = 0; i < n; i++)
		rows += e[i].rows;
	free(e);
	assert_int_equal(n, 1);
	assert_int_equal(rows, 100);
	app_init(a, &fx->store, NULL, NULL, 0);	/* for teardown */
}

static void
test_layout(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	struct ui_layout l;
	int c, r;
	double x, y;

	ui_layout(&l, &a->sh, 80, 24);
	assert_false(l.too_small);
	assert_int_equal(l.cols, 60);
	assert_int_equal(l.rows, 18);
	/* Square world units: a row is twice a column's height. */
	assert_true(fabs(l.sy - 2 * l.sx) < 1e-12);
	assert_true(l.top >= 2 && l.top + l.rows < l.panel_top);
	assert_true(l.left >= 1 && l.left + l.cols < 80);
	ui_world_to_cell(&l, &a->sh, 0, 60, &c, &r);
	assert_int_equal(c, l.left);
	assert_int_equal(r, l.top);
	ui_world_to_cell(&l, &a->sh, 100, 0, &c, &r);
	assert_int_equal(c, l.left + l.cols - 1);
	assert_int_equal(r, l.top + l.rows - 1);
	ui_cell_to_world(&l, &a->sh, l.left + 30, l.top + 9, &x, &y);
	ui_world_to_cell(&l, &a->sh, x, y, &c, &r);
	assert_int_equal(c, l.left + 30);
	assert_int_equal(r, l.top + 9);
	/* A wide terminal: height bounds it. */
	ui_layout(&l, &a->sh, 200, 30);
	assert_int_equal(l.rows, 24);
	assert_int_equal(l.cols, 80);
	ui_layout(&l, &a->sh, 39, 24);
	assert_true(l.too_small);
	ui_layout(&l, &a->sh, 80, 11);
	assert_true(l.too_small);
	assert_int_equal(ui_octant(0), 0);
	assert_int_equal(ui_octant(3.14159265 / 2), 2);
	assert_int_equal(ui_octant(-3.14159265 / 2), 6);
	assert_int_equal(ui_octant(3.14159265), 4);
	assert_int_equal(ui_octant(-0.3), 0);
	assert_int_equal(ui_octant(-0.5), 7);
}

/* n takes named t00, t01, ... in the store, of 2 s each. */
static void
save_takes(struct fx *fx, int n)
{
	char name[16], err[256];
	struct take t;

	make_behaviour(&t, 80);
	for (int i = 0; i < n; i++) {
		snprintf(name, sizeof name, "t%02d", i);
		if (store_save(&fx->store, name, &t, 0, err, sizeof err) != 0)
			fail_msg("%s", err);
	}
	take_free(&t);
}

/* Home, End, PgUp and PgDn move the selection; the view follows it. */
static void
test_takes_list_keys(void **state)
{
	/* Each key, and where the selection and the view's top then are. */
	static const struct { int key; size_t sel, top; } steps[] = {
		{ KEY_APP_END, 29, 20 },
		{ KEY_APP_PGDN, 29, 20 },	/* stays at the end */
		{ KEY_APP_HOME, 0, 0 },
		/* A page keeps one row of the last in view: 9 rows on. */
		{ KEY_APP_PGDN, 9, 0 },
		{ KEY_APP_PGDN, 18, 9 },
		{ KEY_APP_PGUP, 9, 9 },
		{ KEY_APP_UP, 8, 8 },
		{ KEY_APP_PGUP, 0, 0 },
		{ KEY_APP_PGUP, 0, 0 },
	};
	struct fx *fx = *state;
	struct app *a = &fx->a;

	save_takes(fx, 30);
	app_key(a, 't');
	assert_int_equal(a->takes.n, 30);
	a->takes.page = 10;		/* as the front end sets it */
	for (size_t i = 0; i < sizeof steps / sizeof steps[0]; i++) {
		app_key(a, steps[i].key);
		assert_int_equal(a->takes.sel, steps[i].sel);
		assert_int_equal(a->takes.top, steps[i].top);
	}
	/* Deleting the last keeps the selection on the list. */
	app_key(a, KEY_APP_END);
	app_key(a, 'x');
	app_key(a, 'y');
	assert_int_equal(a->takes.n, 29);
	assert_int_equal(a->takes.sel, 28);
	assert_int_equal(a->takes.top, 19);
}

/* The files are read while the program runs, not when t is pressed. */
static void
test_takes_read_in_the_background(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	struct take t;

	save_takes(fx, 5);
	app_finish(a);
	make_behaviour(&t, 20 * 40);
	assert_int_equal(app_init(a, &fx->store, &t, "follower", 0), 0);
	/* Listed at start, none read yet. */
	assert_int_equal(a->takes.n, 5);
	assert_int_equal(a->takes.pending, 5);
	assert_int_equal(a->takes.entries[0].rows, 0);
	ticks(a, 5);
	assert_int_equal(a->takes.pending, 0);
	for (size_t i = 0; i < a->takes.n; i++) {
		assert_int_equal(a->takes.entries[i].rows, 80);
		assert_true(a->takes.entries[i].behaviour);
	}
	app_key(a, 't');
	assert_int_equal(a->takes.pending, 0);
	assert_int_equal(a->takes.entries[4].rows, 80);
}

/* A file named "bad name.take" can be renamed to a take name, or deleted. */
static void
test_takes_bad_file_name(void **state)
{
	struct fx *fx = *state;
	struct app *a = &fx->a;
	char from[PATH_MAX], to[PATH_MAX + 32];

	save_takes(fx, 2);
	store_path(&fx->store, "t00", from, sizeof from);
	snprintf(to, sizeof to, "%s/bad name.take", fx->store.dir);
	assert_int_equal(rename(from, to), 0);
	store_path(&fx->store, "t01", from, sizeof from);
	snprintf(to, sizeof to, "%s/also bad.take", fx->store.dir);
	assert_int_equal(rename(from, to), 0);
	app_key(a, 't');
	assert_int_equal(a->takes.n, 2);
	assert_string_equal(a->takes.entries[0].name, "also bad");
	assert_string_equal(a->takes.entries[1].name, "bad name");

	/* Enter cannot use it, and says to rename it. */
	app_key(a, KEY_APP_DOWN);
	app_key(a, KEY_APP_ENTER);
	assert_int_equal(a->mode, MODE_TAKES);
	assert_non_null(strstr(a->sh.message, "n renames it"));
	app_key(a, 'n');
	assert_string_equal(a->prompt.edit.buf, "bad name");
	/* Selected: End keeps it, to edit its end. */
	app_key(a, KEY_APP_END);
	for (int i = 0; i < 5; i++)
		app_key(a, KEY_APP_BACKSPACE);
	app_key(a, '_');
	for (const char *c = "one"; *c; c++)
		app_key(a, *c);
	app_key(a, KEY_APP_ENTER);
	assert_string_equal(a->sh.message, "renamed bad name to bad_one");
	assert_int_equal(a->takes.n, 2);
	assert_string_equal(a->takes.entries[1].name, "bad_one");
	assert_int_equal(a->takes.entries[1].badname, 0);
	assert_int_equal(a->takes.entries[1].broken, 0);
	assert_int_equal(access(to, F_OK), 0);	/* "also bad" stays */

	app_key(a, KEY_APP_HOME);
	app_key(a, 'x');
	app_key(a, 'y');
	assert_string_equal(a->sh.message, "deleted also bad");
	assert_int_equal(a->takes.n, 1);
	assert_int_equal(access(to, F_OK), -1);
	assert_string_equal(a->takes.entries[0].name, "bad_one");
	app_key(a, KEY_APP_ENTER);
	assert_int_equal(a->mode, MODE_PLAY);
	assert_string_equal(a->sh.active_from, "bad_one");
}

int
main(void)
{
#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)
	const struct CMUnitTest tests[] = {
		T(test_starts_playing),
		T(test_keys_move_and_reactor_answers),
		T(test_look_offset_decays),
		T(test_message_fit),
		T(test_pointer_walks_there),
		T(test_record_accept_play),
	T(test_record_accept_tunes),
		T(test_record_simultaneous_discard),
		T(test_short_recording_refused),
		T(test_save_as_after_recording),
		T(test_save_renames_saved_take),
		T(test_replay_controls),
		T(test_takes_list),
		T(test_takes_list_keys),
		T(test_takes_read_in_the_background),
		T(test_takes_bad_file_name),
		T(test_dropout_while_recording),
		T(test_lost_hold),
		T(test_commands),
		T(test_trim_in_review),
		T(test_help_and_quit),
		T(test_help_scrolls_and_closes),
		T(test_capitals),
		T(test_delete_confirm),
		T(test_prompt_types_every_letter),
		T(test_key_modes),
		T(test_finish_keeps_recording),
		T(test_layout),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
