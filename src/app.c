/* SPDX-License-Identifier: ISC */
/*
 * app.c - modes, the record/replay panel, the takes list and the user's
 * characters, as plain C (see app.h).
 */
#include <sys/stat.h>

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "app.h"
#include "keys.h"
#include "trim.h"
#include "take-train.h"

#define DRIVE_SPEED	20.0	/* keyboard walking speed, units/s */
#define POINTER_SPEED	30.0	/* fastest walk to the pointer, units/s */
#define KEY_HOLD	0.30	/* s of full speed after a key (bridges the
				   terminal's delay before auto-repeat) */
#define KEY_DECAY	0.80	/* speed kept per step once the hold ends */
#define TURN_STEP	(3.14159265358979323846 / 8)
#define TURN_HOLD	0.30	/* s a look offset holds after Q/E */
#define TURN_DECAY	0.80	/* offset kept per step after that */

static void
app_say(struct app *a, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

static void
app_say(struct app *a, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(a->message, sizeof a->message, fmt, ap);
	va_end(ap);
}

const char *
app_mode_name(enum app_mode m)
{
	switch (m) {
	case MODE_PLAY:
		return "PLAY";
	case MODE_RECORD:
		return "RECORD";
	case MODE_REPLAY:
		return "REPLAY";
	case MODE_TAKES:
		return "TAKES";
	}
	return "?";
}

const char *
app_phase_text(const struct app *a)
{
	switch (a->rec_phase) {
	case REC_READY:
		return a->rec_kind == REC_SEQUENTIAL ? "ready (sequential)" :
		    "ready (simultaneous)";
	case REC_MAIN:
		return "recording the path";
	case REC_READY_REACTOR:
		return "path done, ready for the reactor";
	case REC_REACTOR:
		return "recording the reactor";
	case REC_BOTH:
		return "recording both";
	case REC_REVIEW:
		return "review";
	}
	return "";
}

/* The stage clamps every character. */
static void
clamp_pose(const struct app *a, struct pm_pose *p)
{
	pm_keep_on_stage(p, 1, a->stage_w, a->stage_h);
	p->dir = pm_wrap(p->dir);
}

static void
drive_place(struct drive *d, double x, double y, double dir)
{
	memset(d, 0, sizeof *d);
	d->pose.x = x;
	d->pose.y = y;
	d->pose.dir = dir;
}

/* A movement key: walk that way for a moment. */
static void
drive_push(struct drive *d, double dir)
{
	d->vx = DRIVE_SPEED * cos(dir);
	d->vy = DRIVE_SPEED * sin(dir);
	d->hold = KEY_HOLD;
	d->has_target = 0;
}

static void
drive_turn(struct drive *d, double by)
{
	d->look_offset = pm_wrap(d->look_offset + by);
	d->turn_hold = TURN_HOLD;
	d->pose.dir = pm_wrap(d->pose.dir + by);
}

/* The look offset holds while Q/E repeat, then comes back to none. */
static void
turn_step(struct drive *d, double dt)
{
	if (d->turn_hold > 0) {
		d->turn_hold -= dt;
		return;
	}
	d->look_offset *= TURN_DECAY;
	if (fabs(d->look_offset) < 0.01)
		d->look_offset = 0;
}

static void
drive_step(const struct app *a, struct drive *d)
{
	double dt = 1.0 / a->rate, vx, vy, v;

	if (d->has_target) {
		double dx = d->tx - d->pose.x, dy = d->ty - d->pose.y;
		double dist = sqrt(dx * dx + dy * dy), step = POINTER_SPEED * dt;

		if (dist <= step) {
			vx = dx / dt;
			vy = dy / dt;
			d->has_target = 0;
		} else {
			vx = dx / dist * POINTER_SPEED;
			vy = dy / dist * POINTER_SPEED;
		}
	} else {
		if (d->hold > 0) {
			d->hold -= dt;
		} else {
			d->vx *= KEY_DECAY;
			d->vy *= KEY_DECAY;
			if (d->vx * d->vx + d->vy * d->vy < 0.01)
				d->vx = d->vy = 0;
		}
		vx = d->vx;
		vy = d->vy;
	}
	d->pose.x += vx * dt;
	d->pose.y += vy * dt;
	v = sqrt(vx * vx + vy * vy);
	/* It looks where it goes (turned by Q/E); standing, it keeps its look. */
	if (v > 0.5)
		d->pose.dir = atan2(vy, vx) + d->look_offset;
	turn_step(d, dt);
	clamp_pose(a, &d->pose);
}

/*
 * The driving keys: the character the keys drive (driven()) walks one
 * way for a moment or turns its look; the reactor's keys, while both
 * are recorded at once, move the reactor.
 */
#define WAY_E	0.0
#define WAY_N	(3.14159265358979323846 / 2)
#define WAY_W	3.14159265358979323846
#define WAY_S	(-3.14159265358979323846 / 2)

static struct drive *driven(struct app *);

static enum panel_result
walk(struct drive *d, double way)
{
	drive_push(d, way);
	return PANEL_HANDLED;
}

static enum panel_result
turn(struct drive *d, double by)
{
	drive_turn(d, by);
	return PANEL_HANDLED;
}

enum panel_result
drive_north(struct app *a, int key)
{
	(void)key;
	return walk(driven(a), WAY_N);
}

enum panel_result
drive_west(struct app *a, int key)
{
	(void)key;
	return walk(driven(a), WAY_W);
}

enum panel_result
drive_south(struct app *a, int key)
{
	(void)key;
	return walk(driven(a), WAY_S);
}

enum panel_result
drive_east(struct app *a, int key)
{
	(void)key;
	return walk(driven(a), WAY_E);
}

enum panel_result
drive_turn_left(struct app *a, int key)
{
	(void)key;
	return turn(driven(a), TURN_STEP);
}

enum panel_result
drive_turn_right(struct app *a, int key)
{
	(void)key;
	return turn(driven(a), -TURN_STEP);
}

enum panel_result
reactor_north(struct app *a, int key)
{
	(void)key;
	return walk(&a->dreactor, WAY_N);
}

enum panel_result
reactor_west(struct app *a, int key)
{
	(void)key;
	return walk(&a->dreactor, WAY_W);
}

enum panel_result
reactor_south(struct app *a, int key)
{
	(void)key;
	return walk(&a->dreactor, WAY_S);
}

enum panel_result
reactor_east(struct app *a, int key)
{
	(void)key;
	return walk(&a->dreactor, WAY_E);
}

enum panel_result
reactor_turn_left(struct app *a, int key)
{
	(void)key;
	return turn(&a->dreactor, TURN_STEP);
}

enum panel_result
reactor_turn_right(struct app *a, int key)
{
	(void)key;
	return turn(&a->dreactor, -TURN_STEP);
}

/*
 * The character the keys drive: the main one, but the reactor in the
 * second pass of a sequential recording.
 */
static int
drives_reactor(const struct app *a)
{
	return a->mode == MODE_RECORD && a->rec_kind == REC_SEQUENTIAL &&
	    (a->rec_phase == REC_READY_REACTOR || a->rec_phase == REC_REACTOR);
}

static struct drive *
driven(struct app *a)
{
	return drives_reactor(a) ? &a->dreactor : &a->dmain;
}

double
app_look_offset(const struct app *a)
{
	return (drives_reactor(a) ? &a->dreactor : &a->dmain)->look_offset;
}

/* Fresh live reactors: the active behaviour's first, then the others. */
static void
restart_synth(struct app *a)
{
	struct pm_behavior *b[APP_EXTRA_MAX + 1];
	size_t n = 0;

	a->has_reactor = 0;
	memset(&a->info, 0, sizeof a->info);
	if (a->beh != NULL)
		b[n++] = a->beh;
	for (size_t i = 0; i < a->nextra; i++)
		b[n++] = a->extra[i].beh;
	if (session_cast(&a->ses, b, n) != 0) {
		app_say(a, "%s", a->ses.message);
		return;
	}
	a->has_reactor = a->beh != NULL;
}

int
app_add_reactor(struct app *a, const struct take *t, const char *name)
{
	struct app_extra *e = &a->extra[a->nextra];
	enum pm_error err;

	if (a->nextra >= APP_EXTRA_MAX) {
		app_say(a, "at most %d more reactors", APP_EXTRA_MAX);
		return -1;
	}
	if (t->reactor == NULL) {
		app_say(a, "'%s' has no reactor: not a behaviour", name);
		return -1;
	}
	memset(e, 0, sizeof *e);
	err = take_train(t, a->train_flags, &e->beh);
	if (err != PM_OK) {
		app_say(a, "'%s': %s", name, pm_strerror(err));
		return -1;
	}
	snprintf(e->name, sizeof e->name, "%s", name);
	a->nextra++;
	/* It joins the reactors at once if they are playing. */
	if (a->mode == MODE_PLAY)
		restart_synth(a);
	return 0;
}

/* One PLAY step of every reactor (the session's cast). */
static void
step_reactors(struct app *a)
{
	size_t n = 0;

	if (a->ses.nreactors == 0)
		return;
	session_step(&a->ses, &a->main);
	/* The cast was made with beh, if any, first; beh has not changed. */
	if (a->beh != NULL) {
		a->reactor = a->ses.reactor[n];
		a->info = a->ses.info[n++];
	}
	for (size_t i = 0; i < a->nextra; i++)
		a->extra[i].pose = a->ses.reactor[n++];
}

static void
trail_reset(struct app *a)
{
	a->trail_len = 0;
}

static void
trail_push(struct app *a)
{
	if (a->ticks % 2 != 0)
		return;
	memmove(a->trail_main + 1, a->trail_main,
	    (APP_TRAIL - 1) * sizeof *a->trail_main);
	memmove(a->trail_reactor + 1, a->trail_reactor,
	    (APP_TRAIL - 1) * sizeof *a->trail_reactor);
	a->trail_main[0] = a->main;
	a->trail_reactor[0] = a->reactor;
	if (a->trail_len < APP_TRAIL)
		a->trail_len++;
}

static void
enter_mode(struct app *a, enum app_mode m)
{
	a->mode = m;
	a->t = 0;
	a->help.on = 0;
	trail_reset(a);
}

static void
start_play(struct app *a)
{
	enter_mode(a, MODE_PLAY);
	drive_place(&a->dmain, a->dmain.pose.x, a->dmain.pose.y,
	    a->dmain.pose.dir);
	a->main = a->dmain.pose;
	restart_synth(a);
	if (a->beh == NULL)
		app_say(a, "no behaviour yet: press r to record one");
}

/*
 * What behaviour b learnt from take t does, in a line: how far from you
 * it keeps and on which side, where it looks, and what it does when you
 * stop ("stalker: 8 units behind you, facing you, stays when you stop").
 */
static void
describe(char *buf, size_t len, const struct take *t,
    const struct pm_behavior *b)
{
	double dist = 0, longest;
	size_t front = 0;
	const char *side;

	for (size_t i = 0; i < t->n; i++) {
		double dx = t->reactor[i].x - t->main[i].x,
		    dy = t->reactor[i].y - t->main[i].y;

		dist += sqrt(dx * dx + dy * dy);
		front += dx * cos(t->main[i].dir) + dy * sin(t->main[i].dir) > 0;
	}
	dist /= t->n > 0 ? (double)t->n : 1;
	/* Two thirds of the time on one side is that side. */
	side = 3 * front > 2 * t->n ? "in front of you" : 3 * front < t->n ?
	    "behind you" : "from you";
	snprintf(buf, len, "%.40s: %.0f units %s, %s, %s", t->name, dist, side,
	    pm_behavior_look_mode(b) == PM_LOOK_BEARING ? "facing you" :
	    "looking where it goes", pm_behavior_stand_hold(b, &longest) ?
	    "stays when you stop" : "moves on when you stop");
}

int
app_activate(struct app *a, struct take *t, const char *name)
{
	struct pm_behavior *b = NULL;
	struct take_tuning tu;
	enum pm_error e;

	if (t->reactor == NULL) {
		app_say(a, "'%s' has no reactor: not a behaviour", name);
		return -1;
	}
	/*
	 * Tuned in place, so that the take saved or shown later carries
	 * what it plays; say so first, since it stalls the loop.
	 */
	if (take_tunes_now(t, a->train_flags)) {
		app_say(a, "tuning '%s' by its demonstration...", name);
		if (a->busy != NULL)
			a->busy(a, a->busy_ctx);
	}
	take_tune_untuned(t, a->train_flags, &tu);
	e = take_train(t, a->train_flags & ~TAKE_TRAIN_TUNE, &b);
	if (e != PM_OK) {
		app_say(a, "'%s': %s%s", name, pm_strerror(e),
		    e == PM_ERR_SHORT ? " (record at least 1 s)" : "");
		return -1;
	}
	/* The reactors play the old behaviour: they go first. */
	(void)session_cast(&a->ses, NULL, 0);
	pm_behavior_free(a->beh);
	take_free(&a->active);
	a->beh = b;
	a->active = *t;
	take_init(t);
	snprintf(a->active_from, sizeof a->active_from, "%s", name);
	if (a->active.name[0] == '\0')
		snprintf(a->active.name, sizeof a->active.name, "%s", name);
	a->active_tuned = a->active.tuned;
	describe(a->about, sizeof a->about, &a->active, a->beh);
	/* Why it is not tuned is for info to say: the line is short. */
	app_say(a, "behaviour '%s' is active (%zu rows, %.1f s%s)",
	    a->active.name, a->active.n, (double)a->active.n / a->active.rate,
	    a->active_tuned ? ", tuned" : tu.why[0] ? ", not tuned" : "");
	return 0;
}

int
app_init(struct app *a, struct store *store, struct take *behaviour,
    const char *name, unsigned train_flags)
{
	memset(a, 0, sizeof *a);
	a->train_flags = train_flags;
	a->rate = TAKE_RATE;
	a->stage_w = TAKE_STAGE_W;
	a->stage_h = TAKE_STAGE_H;
	a->store = store;
	takes_panel_init(&a->takes, store);
	replay_panel_init(&a->replay);
	take_init(&a->active);
	take_init(&a->rec_path);
	take_init(&a->review);
	take_init(&a->trimmed);
	if (behaviour != NULL) {
		a->rate = behaviour->rate;
		a->stage_w = behaviour->stage_w;
		a->stage_h = behaviour->stage_h;
	}
	session_init(&a->ses, a->rate, a->stage_w, a->stage_h);
	drive_place(&a->dmain, a->stage_w / 2, a->stage_h / 2, 0);
	drive_place(&a->dreactor, a->stage_w * 0.75, a->stage_h / 2,
	    3.14159265358979323846);
	a->main = a->dmain.pose;
	a->reactor = a->dreactor.pose;
	if (behaviour != NULL && app_activate(a, behaviour, name) != 0)
		return -1;
	/*
	 * Names and dates now; the files are read a few each tick, so the
	 * list is ready by the time it is opened.  An error shows then.
	 */
	(void)takes_panel_relist(&a->takes, 0, NULL, 0);
	start_play(a);
	/* The first screen: what plays against you, and where to begin. */
	if (a->beh != NULL)
		app_say(a, "%s", a->about);
	return 0;
}

/* Close any recording; what was recorded stays on disk. */
static void
stop_recorder(struct app *a, struct take *into)
{
	char err[PATH_MAX + 256];

	if (!session_recording(&a->ses))
		return;
	if (session_record_close(&a->ses, into, 0, err, sizeof err) != 0)
		app_say(a, "%s", err);
}

void
app_finish(struct app *a)
{
	stop_recorder(a, NULL);
	session_finish(&a->ses);
	pm_behavior_free(a->beh);
	for (size_t i = 0; i < a->nextra; i++)
		pm_behavior_free(a->extra[i].beh);
	a->nextra = 0;
	take_free(&a->active);
	take_free(&a->rec_path);
	take_free(&a->review);
	take_free(&a->trimmed);
	replay_panel_free(&a->replay);
	takes_panel_free(&a->takes);
	a->beh = NULL;
}

/*
 * Open the recorder on a free store name from stem, put in name: a take
 * of the reactor, or the main character's path (pass 1, stored as
 * NAME-path).  Free is against anything at the path, a dangling link
 * too, and, but in pass 2 whose own path is there, at NAME-path.  The
 * recorder creates the file exclusively and never through a link, so a
 * name another interface took since the look fails: try the next.
 */
static int
record_open(struct app *a, const char *stem, char *name, int pass)
{
	char path[PATH_MAX], file[STORE_NAME_MAX + 8], err[PATH_MAX + 256];
	struct stat st;

	if (a->store == NULL) {
		app_say(a, "no takes directory: cannot record");
		return -1;
	}
	for (int tries = 0; tries < 10; tries++) {
		if (store_free_name(a->store, stem, pass == 2 ? NULL : "-path",
		    name, err, sizeof err) != 0)
			break;
		snprintf(file, sizeof file, "%s%s", name, pass == 1 ? "-path" :
		    "");
		store_path(a->store, file, path, sizeof path);
		if (session_record_open(&a->ses, path, file, pass == 1 ? 0 :
		    RECORDER_REACTOR, 0, err, sizeof err) == 0)
			return 0;
		if (lstat(path, &st) != 0)
			break;		/* not taken meanwhile: say why */
	}
	app_say(a, "%s", err);
	return -1;
}

static void
start_record_mode(struct app *a)
{
	stop_recorder(a, NULL);
	take_free(&a->rec_path);
	take_free(&a->review);
	a->review_name[0] = '\0';
	a->review_saved = 0;
	(void)session_cast(&a->ses, NULL, 0);
	enter_mode(a, MODE_RECORD);
	a->rec_phase = REC_READY;
	a->path_name[0] = '\0';
	a->has_reactor = a->rec_kind == REC_SIMULTANEOUS;
	drive_place(&a->dreactor, a->reactor.x, a->reactor.y, a->reactor.dir);
	clamp_pose(a, &a->dreactor.pose);
	a->message[0] = '\0';
}

/* Space in RECORD: start or stop the current pass. */
static void
record_pass(struct app *a)
{
	char stamp[STORE_NAME_MAX];
	time_t now = time(NULL);
	struct tm tm;

	switch (a->rec_phase) {
	case REC_READY:
		localtime_r(&now, &tm);
		strftime(stamp, sizeof stamp, "rec-%Y%m%d-%H%M%S", &tm);
		if (record_open(a, stamp, a->review_name,
		    a->rec_kind == REC_SIMULTANEOUS ? 0 : 1) != 0)
			return;
		if (a->rec_kind == REC_SIMULTANEOUS) {
			a->rec_phase = REC_BOTH;
		} else {
			/* The free name left room for it. */
			snprintf(a->path_name, sizeof a->path_name, "%.*s-path",
			    STORE_NAME_MAX - 6, a->review_name);
			a->rec_phase = REC_MAIN;
		}
		a->t = 0;
		trail_reset(a);
		app_say(a, "recording to %s", a->rec_phase == REC_MAIN ?
		    a->path_name : a->review_name);
		break;
	case REC_MAIN:
		stop_recorder(a, &a->rec_path);
		if (a->rec_path.n < 2) {
			app_say(a, "the path is too short; press Space to "
			    "record again");
			a->rec_phase = REC_READY;
			break;
		}
		a->rec_phase = REC_READY_REACTOR;
		a->has_reactor = 1;
		a->main = a->rec_path.main[0];
		a->dmain.pose = a->main;
		app_say(a, "path of %.1f s recorded; Space: perform the "
		    "reactor while it replays", (double)a->rec_path.n /
		    a->rate);
		break;
	case REC_READY_REACTOR:
		snprintf(stamp, sizeof stamp, "%s", a->review_name);
		if (record_open(a, stamp, a->review_name, 2) != 0)
			return;
		a->rec_pos = 0;
		a->rec_phase = REC_REACTOR;
		a->t = 0;
		trail_reset(a);
		break;
	case REC_REACTOR:
	case REC_BOTH:
		stop_recorder(a, &a->review);
		a->rec_phase = REC_REVIEW;
		if (a->path_name[0] != '\0') {
			char err[PATH_MAX + 256];

			/* The full take has the path too; drop its copy. */
			store_delete(a->store, a->path_name, err, sizeof err);
			a->path_name[0] = '\0';
		}
		app_say(a, "recorded %.1f s as %s", (double)a->review.n /
		    a->rate, a->review_name);
		break;
	case REC_REVIEW:
		break;
	}
}

static void
accept_review(struct app *a)
{
	struct take t = a->review;
	int tunes = take_tunes_now(&t, a->train_flags);

	take_init(&a->review);
	if (app_activate(a, &t, a->review_name) != 0) {
		a->review = t;		/* keep it for a save or a retry */
		return;
	}
	start_play(a);
	/* The recorder saved it untuned: save it with what it plays. */
	if (tunes && a->active.tuned) {
		char err[PATH_MAX + 256];

		if (store_save(a->store, a->review_name, &a->active, 1, err,
		    sizeof err) != 0) {
			app_say(a, "accepted %s, tuned, but %s", a->review_name,
			    err);
			return;
		}
	}
	if (strcmp(a->active.name, a->review_name) == 0)
		app_say(a, "accepted %s%s: play against it (saved)",
		    a->active.name, a->active_tuned ? ", tuned" : "");
	else
		app_say(a, "accepted %s%s: play against it (saved as %s)",
		    a->active.name, a->active_tuned ? ", tuned" : "",
		    a->review_name);
}

/*
 * Ask before trimming the pauses out of take name (of the review if
 * review): a->trimmed holds the trimmed take until the answer.
 */
static void
trim_ask(struct app *a, const char *name, const struct store_entry *e,
    int review)
{
	struct trim_result res;
	char err[PATH_MAX + 256];

	take_free(&a->trimmed);
	if (a->store == NULL || (e != NULL ? store_load_entry(a->store, e,
	    &a->trimmed, err, sizeof err) : store_load(a->store, name,
	    &a->trimmed, err, sizeof err)) != 0) {
		app_say(a, "%s", a->store == NULL ? "no takes directory" : err);
		return;
	}
	take_trim_idle(&a->trimmed, TRIM_IDLE, TRIM_KEEP, TRIM_STILL_SPEED,
	    TRIM_STILL_TURN, &res);
	if (res.stretches == 0) {
		take_free(&a->trimmed);
		app_say(a, "no pause longer than %g s in %s", TRIM_IDLE, name);
		return;
	}
	snprintf(a->trim_from, sizeof a->trim_from, "%s", name);
	a->trim_review = review;
	/* An unsaved recording is trimmed in place, a saved take never. */
	prompt_panel_ask(&a->prompt, PROMPT_TRIM,
	    "trim %zu pause%s (%.1f s) out of %s%s? (y/n) ",
	    res.stretches, res.stretches == 1 ? "" : "s",
	    (double)res.rows / a->trimmed.rate, name,
	    review && !a->review_saved ? "" : " into a copy");
}

/*
 * The answer: write the trimmed take, untuned (its tuning was for the
 * longer demonstration), over the unsaved recording under review, else
 * beside the original as NAME-trimmed (-2, -3 ...).
 */
static void
trim_done(struct app *a, int yes)
{
	char name[STORE_NAME_MAX], stem[STORE_NAME_MAX + 8];
	char err[PATH_MAX + 256];
	int in_place = a->trim_review && !a->review_saved;

	if (!yes) {
		take_free(&a->trimmed);
		app_say(a, "not trimmed");
		return;
	}
	a->trimmed.nparam = 0;
	a->trimmed.tuned = 0;
	snprintf(stem, sizeof stem, "%s-trimmed", a->trim_from);
	if (in_place)
		snprintf(name, sizeof name, "%s", a->trim_from);
	else if (store_free_name(a->store, stem, NULL, name, err,
	    sizeof err) != 0) {
		take_free(&a->trimmed);
		app_say(a, "%s", err);
		return;
	}
	if (store_save(a->store, name, &a->trimmed, in_place, err,
	    sizeof err) != 0) {
		take_free(&a->trimmed);
		app_say(a, "%s", err);
		return;
	}
	if (a->trim_review) {
		take_free(&a->review);
		a->review = a->trimmed;
		take_init(&a->trimmed);
		snprintf(a->review_name, sizeof a->review_name, "%s", name);
		snprintf(a->review.name, sizeof a->review.name, "%s", name);
	}
	take_free(&a->trimmed);
	if (in_place)
		app_say(a, "trimmed %s", name);
	else
		app_say(a, "trimmed %s into %s (%s kept)", a->trim_from, name,
		    a->trim_from);
}

/*
 * x or r in review: the recording goes, unless s saved it as the user's;
 * then back to RECORD, saying which.
 */
static void
discard_review(struct app *a, int retry)
{
	char name[STORE_NAME_MAX], err[PATH_MAX + 256];
	int saved = a->review_saved, rc = 0;

	snprintf(name, sizeof name, "%s", a->review_name);
	if (!saved)
		rc = store_delete(a->store, name, err, sizeof err);
	start_record_mode(a);
	if (rc != 0)
		app_say(a, "%s", err);
	else if (retry)
		app_say(a, "retry: Space to record again%s%s%s", saved ?
		    " (" : "", saved ? name : "", saved ? " is kept)" : "");
	else if (saved)
		app_say(a, "%s is kept: x in the takes list deletes it", name);
	else
		app_say(a, "discarded %s", name);
}

/* x once the path is recorded: its file goes, and RECORD starts over. */
static void
discard_path(struct app *a)
{
	char name[STORE_NAME_MAX], err[PATH_MAX + 256];
	int rc;

	snprintf(name, sizeof name, "%s", a->path_name);
	rc = store_delete(a->store, name, err, sizeof err);
	start_record_mode(a);
	if (rc != 0)
		app_say(a, "%s", err);
	else
		app_say(a, "discarded the path %s", name);
}

static void
start_replay(struct app *a, struct take *t, const char *name)
{
	if (replay_panel_start(&a->replay, t, name) != 0) {
		app_say(a, "nothing to replay");
		return;
	}
	enter_mode(a, MODE_REPLAY);
	a->has_reactor = a->replay.take.reactor != NULL;
	app_say(a, "replaying %s", name);
}

/* Replay a copy of the active behaviour. */
static void
replay_active(struct app *a)
{
	struct take copy;

	if (a->active.n == 0) {
		app_say(a, "no behaviour to replay");
		return;
	}
	take_init(&copy);
	copy.rate = a->active.rate;
	copy.stage_w = a->active.stage_w;
	copy.stage_h = a->active.stage_h;
	memcpy(copy.name, a->active.name, sizeof copy.name);
	if (take_alloc(&copy, a->active.n, 1) != 0) {
		app_say(a, "out of memory");
		return;
	}
	memcpy(copy.main, a->active.main, copy.n * sizeof *copy.main);
	memcpy(copy.reactor, a->active.reactor, copy.n * sizeof *copy.reactor);
	start_replay(a, &copy, a->active.name);
}

void
app_refresh_takes(struct app *a)
{
	char err[PATH_MAX + 256];

	if (takes_panel_relist(&a->takes, TAKES_LIST_BUDGET, err,
	    sizeof err) != 0)
		app_say(a, "%s", err);
}


/* Act on a finished prompt. */
static void
prompt_done(struct app *a)
{
	const struct store_entry *e = takes_panel_selected(&a->takes);
	char err[PATH_MAX + 256], text[PATH_MAX];
	enum prompt_for what = prompt_panel_answer(&a->prompt, text,
	    sizeof text);
	struct take t;
	switch (what) {
	case PROMPT_SAVE:
		if (a->mode == MODE_RECORD && a->rec_phase == REC_REVIEW) {
			if (store_rename(a->store, a->review_name, text, err,
			    sizeof err) != 0) {
				app_say(a, "%s", err);
				return;
			}
			/* The store took the name, so it fits. */
			snprintf(a->review_name, sizeof a->review_name, "%.*s",
			    STORE_NAME_MAX - 1, text);
			snprintf(a->review.name, sizeof a->review.name, "%.*s",
			    STORE_NAME_MAX - 1, text);
			a->review_saved = 1;
			app_say(a, "saved as %s", text);
		} else if (store_save(a->store, text, &a->active, 0, err,
		    sizeof err) != 0) {
			app_say(a, "%s", err);
		} else {
			snprintf(a->active_from, sizeof a->active_from, "%.*s",
			    STORE_NAME_MAX - 1, text);
			snprintf(a->active.name, sizeof a->active.name, "%.*s",
			    STORE_NAME_MAX - 1, text);
			app_say(a, "saved the active behaviour as %s", text);
		}
		break;
	case PROMPT_RENAME:
		if (e == NULL)
			break;
		if (store_rename_entry(a->store, e, text, err,
		    sizeof err) != 0) {
			app_say(a, "%s", err);
			break;
		}
		app_say(a, "renamed %s to %s", e->name, text);
		/* The active behaviour, renamed, goes by its new name. */
		if (!e->bundled && strcmp(e->name, a->active_from) == 0) {
			snprintf(a->active_from, sizeof a->active_from, "%.*s",
			    STORE_NAME_MAX - 1, text);
			snprintf(a->active.name, sizeof a->active.name, "%s",
			    a->active_from);
		}
		/* The selection follows the take to its new place. */
		app_refresh_takes(a);
		takes_panel_select(&a->takes, text);
		break;
	case PROMPT_DELETE:
		if (e == NULL || (text[0] != 'y' && text[0] != 'Y')) {
			app_say(a, "not deleted");
			break;
		}
		if (store_delete_entry(a->store, e, err, sizeof err) != 0)
			app_say(a, "%s", err);
		else
			app_say(a, "deleted %s", e->name);
		break;
	case PROMPT_TRIM:
		trim_done(a, text[0] == 'y' || text[0] == 'Y');
		break;
	case PROMPT_LOAD:
		/* take_read() refuses a FIFO or a device, never waiting. */
		if (take_read(text, &t, err, sizeof err) != 0) {
			app_say(a, "%s", err);
			break;
		}
		if (app_activate(a, &t, t.name[0] ? t.name : "loaded") == 0)
			start_play(a);
		if (err[0] != '\0')	/* a last row cut short, left out */
			app_say(a, "%s", err);
		take_free(&t);
		break;
	case PROMPT_NONE:
		break;
	}
	if (a->mode == MODE_TAKES)
		app_refresh_takes(a);
}

/* The selected take, loaded into t; -1 (and a message) if none. */
static int
load_selected(struct app *a, struct take *t)
{
	const struct store_entry *e = takes_panel_selected(&a->takes);
	char err[PATH_MAX + 256];

	if (e == NULL)
		return -1;
	if (e->badname) {
		app_say(a, "%s: n renames it", e->error);
		return -1;
	}
	if (store_load_entry(a->store, e, t, err, sizeof err) != 0) {
		app_say(a, "%s", err);
		return -1;
	}
	if (err[0] != '\0')	/* a last row cut short, left out */
		app_say(a, "%s", err);
	return 0;
}

/* Whether the selected take may be renamed or deleted; if not, why. */
static int
selected_writable(struct app *a, const char *done)
{
	const struct store_entry *e = takes_panel_selected(&a->takes);
	char err[PATH_MAX + 256];

	if (e == NULL)
		return 0;
	if (store_entry_writable(e, done, err, sizeof err) != 0) {
		app_say(a, "%s", err);
		return 0;
	}
	return 1;
}

/* Enter or v in the list: the selected take made active, or replayed. */
static enum panel_result
use_selected(struct app *a, int replay)
{
	const struct store_entry *e = takes_panel_selected(&a->takes);
	struct take t;

	if (load_selected(a, &t) != 0)
		return PANEL_HANDLED;
	if (replay)
		start_replay(a, &t, e->name);
	else if (app_activate(a, &t, e->name) == 0)
		start_play(a);
	take_free(&t);
	return PANEL_HANDLED;
}

enum panel_result
takes_use(struct app *a, int key)
{
	(void)key;
	return use_selected(a, 0);
}

enum panel_result
takes_replay(struct app *a, int key)
{
	(void)key;
	return use_selected(a, 1);
}

enum panel_result
takes_save_active(struct app *a, int key)
{
	(void)key;
	if (a->active.n == 0)
		app_say(a, "no active behaviour to save");
	else
		prompt_panel_start(&a->prompt, PROMPT_SAVE, a->active.name);
	return PANEL_HANDLED;
}

enum panel_result
takes_rename(struct app *a, int key)
{
	(void)key;
	if (selected_writable(a, "renamed"))
		prompt_panel_start(&a->prompt, PROMPT_RENAME,
		    takes_panel_selected(&a->takes)->name);
	return PANEL_HANDLED;
}

enum panel_result
takes_delete(struct app *a, int key)
{
	(void)key;
	if (selected_writable(a, "deleted"))
		prompt_panel_ask(&a->prompt, PROMPT_DELETE,
		    "delete %s? (y/n) ", takes_panel_selected(&a->takes)->name);
	return PANEL_HANDLED;
}

enum panel_result
takes_load(struct app *a, int key)
{
	(void)key;
	prompt_panel_start(&a->prompt, PROMPT_LOAD, "");
	return PANEL_HANDLED;
}

enum panel_result
takes_trim(struct app *a, int key)
{
	const struct store_entry *e = takes_panel_selected(&a->takes);

	(void)key;
	if (e == NULL)
		return PANEL_HANDLED;
	if (e->badname)
		app_say(a, "%s: n renames it", e->error);
	else
		trim_ask(a, e->name, e, 0);
	if (a->mode == MODE_TAKES)
		takes_panel_scroll(&a->takes);
	return PANEL_HANDLED;
}

enum panel_result
review_accept(struct app *a, int key)
{
	(void)key;
	accept_review(a);
	return PANEL_HANDLED;
}

enum panel_result
review_save(struct app *a, int key)
{
	(void)key;
	prompt_panel_start(&a->prompt, PROMPT_SAVE, "");
	return PANEL_HANDLED;
}

enum panel_result
review_discard(struct app *a, int key)
{
	(void)key;
	discard_review(a, 0);
	return PANEL_HANDLED;
}

enum panel_result
review_retry(struct app *a, int key)
{
	(void)key;
	discard_review(a, 1);
	return PANEL_HANDLED;
}

enum panel_result
review_trim(struct app *a, int key)
{
	(void)key;
	trim_ask(a, a->review_name, NULL, 1);
	return PANEL_HANDLED;
}

enum panel_result
record_discard_path(struct app *a, int key)
{
	(void)key;
	discard_path(a);
	return PANEL_HANDLED;
}

enum panel_result
record_space(struct app *a, int key)
{
	(void)key;
	record_pass(a);
	return PANEL_HANDLED;
}

enum panel_result
record_kind(struct app *a, int key)
{
	(void)key;
	a->rec_kind = a->rec_kind == REC_SEQUENTIAL ? REC_SIMULTANEOUS :
	    REC_SEQUENTIAL;
	a->has_reactor = a->rec_kind == REC_SIMULTANEOUS;
	return PANEL_HANDLED;
}

enum panel_result
play_restart(struct app *a, int key)
{
	(void)key;
	start_play(a);
	return PANEL_HANDLED;
}

enum panel_result
app_help(struct app *a, int key)
{
	(void)key;
	help_panel_toggle(&a->help);
	return PANEL_HANDLED;
}

enum panel_result
app_quit(struct app *a, int key)
{
	(void)key;
	a->quit = 1;
	return PANEL_HANDLED;
}

enum panel_result
app_trail(struct app *a, int key)
{
	(void)key;
	a->trail_on = !a->trail_on;
	trail_reset(a);
	return PANEL_HANDLED;
}

enum panel_result
app_to_play(struct app *a, int key)
{
	(void)key;
	a->message[0] = '\0';	/* the last mode's news is old */
	start_play(a);
	return PANEL_HANDLED;
}

enum panel_result
app_to_record(struct app *a, int key)
{
	(void)key;
	start_record_mode(a);
	return PANEL_HANDLED;
}

enum panel_result
app_to_replay(struct app *a, int key)
{
	(void)key;
	replay_active(a);
	return PANEL_HANDLED;
}

enum panel_result
app_to_takes(struct app *a, int key)
{
	(void)key;
	enter_mode(a, MODE_TAKES);
	app_refresh_takes(a);
	return PANEL_HANDLED;
}

enum panel_result
prompt_enter(struct app *a, int key)
{
	(void)key;
	prompt_done(a);
	return PANEL_HANDLED;
}

enum panel_result
prompt_escape(struct app *a, int key)
{
	(void)key;
	if (a->prompt.what == PROMPT_TRIM)
		take_free(&a->trimmed);
	prompt_panel_cancel(&a->prompt);
	app_say(a, "cancelled");
	return PANEL_HANDLED;
}

/* y or n to a question: its answer, as if typed and entered. */
static enum panel_result
answer(struct app *a, const char *yes_no)
{
	prompt_panel_start(&a->prompt, a->prompt.what, yes_no);
	prompt_done(a);
	return PANEL_HANDLED;
}

enum panel_result
prompt_yes(struct app *a, int key)
{
	(void)key;
	return answer(a, "y");
}

enum panel_result
prompt_no(struct app *a, int key)
{
	(void)key;
	return answer(a, "");
}

size_t
app_key_modes(const struct app *a, enum key_mode *m)
{
	size_t n = 0;

	if (a->prompt.what != PROMPT_NONE) {
		m[n++] = prompt_panel_confirms(&a->prompt) ? KEYS_CONFIRM :
		    KEYS_PROMPT;
		return n;
	}
	if (a->help.on) {
		m[n++] = KEYS_HELP;
		return n;
	}
	switch (a->mode) {
	case MODE_PLAY:
		m[n++] = KEYS_DRIVE;
		m[n++] = KEYS_PLAY;
		break;
	case MODE_RECORD:
		if (a->rec_phase == REC_REVIEW) {
			m[n++] = KEYS_REVIEW;
			break;
		}
		m[n++] = KEYS_RECORD;
		if (a->rec_phase == REC_READY)
			m[n++] = KEYS_RECORD_READY;
		if (a->rec_phase == REC_READY_REACTOR)
			m[n++] = KEYS_PATH_DONE;
		m[n++] = a->rec_kind == REC_SIMULTANEOUS ? KEYS_DRIVE_BOTH :
		    KEYS_DRIVE;
		break;
	case MODE_REPLAY:
		m[n++] = KEYS_REPLAY;
		break;
	case MODE_TAKES:
		m[n++] = KEYS_TAKES;
		break;
	}
	m[n++] = KEYS_ALWAYS;
	/* While recording, the mode keys wait: stop with Space first. */
	if (!(a->mode == MODE_RECORD && session_recording(&a->ses)))
		m[n++] = KEYS_MODES;
	return n;
}

void
app_key(struct app *a, int key)
{
	enum key_mode m[APP_KEY_MODES];
	size_t n = app_key_modes(a, m);
	const struct key_binding *b = keys_find(m, n, key);

	if (b != NULL && b->cmd(a, key) == PANEL_HANDLED)
		return;
	if (prompt_panel_confirms(&a->prompt))
		(void)prompt_no(a, key);	/* anything but yes is no */
	else if (a->prompt.what != PROMPT_NONE)
		(void)prompt_panel_edit(&a->prompt, key);	/* typed */
	else if (a->help.on)
		a->help.on = 0;		/* any other key closes the help */
}

void
app_pose(struct app *a, int reactor, const struct pm_pose *p)
{
	struct drive *d = reactor ? &a->dreactor : &a->dmain;

	/* While playing, the reactor is the engine's. */
	if (reactor && a->mode == MODE_PLAY)
		return;
	if (!(isfinite(p->x) && isfinite(p->y) && isfinite(p->dir)))
		return;
	session_seen(&a->ses, reactor);
	d->pose = *p;
	clamp_pose(a, &d->pose);
	d->vx = d->vy = 0;
	d->hold = 0;
	d->has_target = 0;
	d->look_offset = 0;
}

void
app_lost(struct app *a, int reactor)
{
	struct drive *d = reactor ? &a->dreactor : &a->dmain;

	/* Held where it was last seen, standing. */
	session_lost(&a->ses, reactor);
	d->vx = d->vy = 0;
	d->hold = 0;
	d->has_target = 0;
}

/* The take after the active one in the store, made active. */
static void
next_take(struct app *a)
{
	size_t start = 0;
	char err[PATH_MAX + 256];

	app_refresh_takes(a);
	if (a->takes.n == 0) {
		app_say(a, "no saved takes");
		return;
	}
	for (size_t i = 0; i < a->takes.n; i++)
		if (strcmp(a->takes.entries[i].name, a->active_from) == 0)
			start = i + 1;
	for (size_t k = 0; k < a->takes.n; k++) {
		const struct store_entry *e =
		    &a->takes.entries[(start + k) % a->takes.n];
		struct take t;

		/* One not read yet may be a behaviour: loading tells. */
		if (e->broken || (!e->pending && !e->behaviour))
			continue;
		if (store_load_entry(a->store, e, &t, err, sizeof err) != 0)
			continue;
		if (app_activate(a, &t, e->name) == 0) {
			take_free(&t);
			start_play(a);
			return;
		}
		take_free(&t);
	}
	app_say(a, "no other behaviour to use");
}

void
app_command(struct app *a, int command)
{
	switch (command) {
	case 0:			/* record: the mode, then start */
		if (a->mode != MODE_RECORD || a->rec_phase == REC_REVIEW)
			start_record_mode(a);
		else if (!session_recording(&a->ses))
			record_pass(a);
		break;
	case 1:			/* play: accept what was recorded, or play */
		if (a->mode == MODE_RECORD && a->rec_phase == REC_REVIEW)
			accept_review(a);
		else if (!session_recording(&a->ses))
			start_play(a);
		break;
	case 2:			/* stop a recording */
		if (session_recording(&a->ses))
			record_pass(a);
		break;
	case 3:
		if (!session_recording(&a->ses))
			next_take(a);
		break;
	}
}

void
app_input_ended(struct app *a, const char *name)
{
	app_say(a, "input %s ended", name);
}

void
app_pointer(struct app *a, double x, double y)
{
	struct drive *d = &a->dmain;

	if (a->mode == MODE_RECORD && (a->rec_phase == REC_READY_REACTOR ||
	    a->rec_phase == REC_REACTOR))
		d = &a->dreactor;
	else if (a->mode != MODE_PLAY && a->mode != MODE_RECORD)
		return;
	d->has_target = 1;
	d->tx = x < 0 ? 0 : x > a->stage_w ? a->stage_w : x;
	d->ty = y < 0 ? 0 : y > a->stage_h ? a->stage_h : y;
	d->hold = 0;
	d->vx = d->vy = 0;
	/* A pointer's walk looks where it goes. */
	d->look_offset = 0;
	d->turn_hold = 0;
}

/*
 * One recorded row.  A tracker's dropout is not learned as the character
 * standing still (gap.h): short gaps are bridged once it is seen again,
 * long ones are marked lost in the take.  A pass that reaches the take
 * limit ends there, as if Space was pressed.
 */
static void
rec_row(struct app *a, const struct pm_pose *m, const struct pm_pose *r)
{
	const char *err;

	err = session_record_row(&a->ses, m, r,
	    (a->rec_phase != REC_REACTOR ? TAKE_LOST_MAIN : 0) |
	    (a->rec_phase != REC_MAIN ? TAKE_LOST_REACTOR : 0));
	if (err != NULL) {
		/* The recorder stopped (a full disk): so does the pass. */
		record_pass(a);
		app_say(a, "%s", err);
		return;
	}
	if (session_record_rows(&a->ses) + 1 >= a->ses.rows_max) {
		record_pass(a);
		app_say(a, "the take limit of %zu rows is reached: pass ended",
		    a->ses.rows_max);
	}
}

static void
tick_record(struct app *a)
{
	switch (a->rec_phase) {
	case REC_READY:
	case REC_MAIN:
		drive_step(a, &a->dmain);
		a->main = a->dmain.pose;
		if (a->rec_kind == REC_SIMULTANEOUS) {
			drive_step(a, &a->dreactor);
			a->reactor = a->dreactor.pose;
		}
		if (a->rec_phase == REC_MAIN)
			rec_row(a, &a->main, NULL);
		break;
	case REC_READY_REACTOR:
		drive_step(a, &a->dreactor);
		a->reactor = a->dreactor.pose;
		break;
	case REC_REACTOR:
		drive_step(a, &a->dreactor);
		a->reactor = a->dreactor.pose;
		a->main = a->rec_path.main[a->rec_pos];
		rec_row(a, &a->main, &a->reactor);
		if (++a->rec_pos >= a->rec_path.n)
			record_pass(a);	/* the path is over */
		break;
	case REC_BOTH:
		drive_step(a, &a->dmain);
		drive_step(a, &a->dreactor);
		a->main = a->dmain.pose;
		a->reactor = a->dreactor.pose;
		rec_row(a, &a->main, &a->reactor);
		break;
	case REC_REVIEW:
		break;
	}
}

/* The outputs get what the stage shows; one that ends is said. */
static void
show(struct app *a)
{
	const char *msg;
	size_t first = a->beh != NULL;

	/* The further reactors step in PLAY only. */
	if ((msg = session_show(&a->ses, &a->main, &a->reactor,
	    &a->ses.reactor[first], a->mode == MODE_PLAY ? a->nextra : 0)) !=
	    NULL)
		app_say(a, "%s", msg);
}

int
app_hidden(const struct app *a, int reactor)
{
	return session_hidden(&a->ses, reactor);
}

void
app_tick(struct app *a)
{
	takes_panel_tick(&a->takes);
	a->ticks++;
	a->t += 1.0 / a->rate;
	session_tick(&a->ses);
	switch (a->mode) {
	case MODE_PLAY:
		drive_step(a, &a->dmain);
		a->main = a->dmain.pose;
		step_reactors(a);
		break;
	case MODE_RECORD:
		tick_record(a);
		break;
	case MODE_REPLAY:
		replay_panel_tick(&a->replay, &a->main, &a->reactor);
		break;
	case MODE_TAKES:
		break;
	}
	show(a);
	if (a->trail_on)
		trail_push(a);
}
