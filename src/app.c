/* SPDX-License-Identifier: ISC */
/*
 * app.c - which panel is on top, the commands that go from one panel
 * to another or act on what they share, and the user's characters, as
 * plain C (see app.h).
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
	vsnprintf(a->sh.message, sizeof a->sh.message, fmt, ap);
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

/* The stage clamps every character. */
static void
clamp_pose(const struct app *a, struct pm_pose *p)
{
	pm_keep_on_stage(p, 1, a->sh.stage_w, a->sh.stage_h);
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
	double dt = 1.0 / a->sh.rate, vx, vy, v;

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
	return walk(&a->sh.dreactor, WAY_N);
}

enum panel_result
reactor_west(struct app *a, int key)
{
	(void)key;
	return walk(&a->sh.dreactor, WAY_W);
}

enum panel_result
reactor_south(struct app *a, int key)
{
	(void)key;
	return walk(&a->sh.dreactor, WAY_S);
}

enum panel_result
reactor_east(struct app *a, int key)
{
	(void)key;
	return walk(&a->sh.dreactor, WAY_E);
}

enum panel_result
reactor_turn_left(struct app *a, int key)
{
	(void)key;
	return turn(&a->sh.dreactor, TURN_STEP);
}

enum panel_result
reactor_turn_right(struct app *a, int key)
{
	(void)key;
	return turn(&a->sh.dreactor, -TURN_STEP);
}

/*
 * The character the keys drive: the main one, but the reactor in the
 * second pass of a sequential recording.
 */
static int
drives_reactor(const struct app *a)
{
	return a->mode == MODE_RECORD && record_panel_drives_reactor(&a->rec);
}

static struct drive *
driven(struct app *a)
{
	return drives_reactor(a) ? &a->sh.dreactor : &a->sh.dmain;
}

double
app_look_offset(const struct app *a)
{
	return (drives_reactor(a) ? &a->sh.dreactor :
	    &a->sh.dmain)->look_offset;
}

/* Fresh live reactors: the active behaviour's first, then the others. */
static void
restart_synth(struct app *a)
{
	struct pm_behavior *b[PLAY_EXTRA_MAX + 1];
	size_t n = 0;

	a->sh.has_reactor = 0;
	memset(&a->play.info, 0, sizeof a->play.info);
	if (a->sh.beh != NULL)
		b[n++] = a->sh.beh;
	for (size_t i = 0; i < a->play.nextra; i++)
		b[n++] = a->play.extra[i].beh;
	if (session_cast(&a->sh.ses, b, n) != 0) {
		app_say(a, "%s", a->sh.ses.message);
		return;
	}
	a->sh.has_reactor = a->sh.beh != NULL;
}

int
app_add_reactor(struct app *a, const struct take *t, const char *name)
{
	if (play_panel_add(&a->play, t, name, a->sh.train_flags, a->sh.message,
	    sizeof a->sh.message) != 0)
		return -1;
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

	if (a->sh.ses.nreactors == 0)
		return;
	session_step(&a->sh.ses, &a->sh.main);
	/* The cast was made with beh, if any, first; beh has not changed. */
	if (a->sh.beh != NULL) {
		a->sh.reactor = a->sh.ses.reactor[n];
		a->play.info = a->sh.ses.info[n++];
	}
	for (size_t i = 0; i < a->play.nextra; i++)
		a->play.extra[i].pose = a->sh.ses.reactor[n++];
}

static void
trail_reset(struct app *a)
{
	a->sh.trail_len = 0;
}

static void
trail_push(struct app *a)
{
	if (a->sh.ticks % 2 != 0)
		return;
	memmove(a->sh.trail_main + 1, a->sh.trail_main,
	    (APP_TRAIL - 1) * sizeof *a->sh.trail_main);
	memmove(a->sh.trail_reactor + 1, a->sh.trail_reactor,
	    (APP_TRAIL - 1) * sizeof *a->sh.trail_reactor);
	a->sh.trail_main[0] = a->sh.main;
	a->sh.trail_reactor[0] = a->sh.reactor;
	if (a->sh.trail_len < APP_TRAIL)
		a->sh.trail_len++;
}

static void
enter_mode(struct app *a, enum app_mode m)
{
	a->mode = m;
	a->sh.t = 0;
	a->help.on = 0;
	trail_reset(a);
}

static void
app_play(struct app *a)
{
	enter_mode(a, MODE_PLAY);
	drive_place(&a->sh.dmain, a->sh.dmain.pose.x, a->sh.dmain.pose.y,
	    a->sh.dmain.pose.dir);
	a->sh.main = a->sh.dmain.pose;
	restart_synth(a);
	if (a->sh.beh == NULL)
		app_say(a, "no behaviour yet: press r to record one");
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
	if (take_tunes_now(t, a->sh.train_flags)) {
		app_say(a, "tuning '%s' by its demonstration...", name);
		if (a->busy != NULL)
			a->busy(a, a->busy_ctx);
	}
	take_tune_untuned(t, a->sh.train_flags, &tu);
	e = take_train(t, a->sh.train_flags & ~TAKE_TRAIN_TUNE, &b);
	if (e != PM_OK) {
		app_say(a, "'%s': %s%s", name, pm_strerror(e),
		    e == PM_ERR_SHORT ? " (record at least 1 s)" : "");
		return -1;
	}
	/* The reactors play the old behaviour: they go first. */
	(void)session_cast(&a->sh.ses, NULL, 0);
	pm_behavior_free(a->sh.beh);
	take_free(&a->sh.active);
	a->sh.beh = b;
	a->sh.active = *t;
	take_init(t);
	snprintf(a->sh.active_from, sizeof a->sh.active_from, "%s", name);
	a->sh.active_saved = 0;		/* the caller knows if it is */
	if (a->sh.active.name[0] == '\0')
		snprintf(a->sh.active.name, sizeof a->sh.active.name, "%s",
		    name);
	a->sh.active_tuned = a->sh.active.tuned;
	take_describe(a->sh.about, sizeof a->sh.about, &a->sh.active,
	    a->sh.beh);
	/* Why it is not tuned is for info to say: the line is short. */
	app_say(a, "behaviour '%s' is active (%zu rows, %.1f s%s)",
	    a->sh.active.name, a->sh.active.n,
	    (double)a->sh.active.n / a->sh.active.rate,
	    a->sh.active_tuned ? ", tuned" : tu.why[0] ? ", not tuned" : "");
	return 0;
}

int
app_init(struct app *a, struct store *store, struct take *behaviour,
    const char *name, unsigned train_flags)
{
	memset(a, 0, sizeof *a);
	a->sh.train_flags = train_flags;
	a->sh.rate = TAKE_RATE;
	a->sh.stage_w = TAKE_STAGE_W;
	a->sh.stage_h = TAKE_STAGE_H;
	a->sh.store = store;
	takes_panel_init(&a->takes, store);
	replay_panel_init(&a->replay);
	take_init(&a->sh.active);
	record_panel_init(&a->rec);
	review_panel_init(&a->review);
	take_init(&a->sh.trimmed);
	if (behaviour != NULL) {
		a->sh.rate = behaviour->rate;
		a->sh.stage_w = behaviour->stage_w;
		a->sh.stage_h = behaviour->stage_h;
	}
	session_init(&a->sh.ses, a->sh.rate, a->sh.stage_w, a->sh.stage_h);
	drive_place(&a->sh.dmain, a->sh.stage_w / 2, a->sh.stage_h / 2, 0);
	drive_place(&a->sh.dreactor, a->sh.stage_w * 0.75, a->sh.stage_h / 2,
	    3.14159265358979323846);
	a->sh.main = a->sh.dmain.pose;
	a->sh.reactor = a->sh.dreactor.pose;
	if (behaviour != NULL && app_activate(a, behaviour, name) != 0)
		return -1;
	/*
	 * Names and dates now; the files are read a few each tick, so the
	 * list is ready by the time it is opened.  An error shows then.
	 */
	(void)takes_panel_relist(&a->takes, 0, NULL, 0);
	app_play(a);
	/* The first screen: what plays against you, and where to begin. */
	if (a->sh.beh != NULL)
		app_say(a, "%s", a->sh.about);
	return 0;
}

/* Close any recording; what was recorded stays on disk. */
static void
stop_recorder(struct app *a, struct take *into)
{
	char err[PATH_MAX + 256];

	if (!session_recording(&a->sh.ses))
		return;
	if (session_record_close(&a->sh.ses, into, 0, err, sizeof err) != 0)
		app_say(a, "%s", err);
}

void
app_finish(struct app *a)
{
	stop_recorder(a, NULL);
	session_finish(&a->sh.ses);
	pm_behavior_free(a->sh.beh);
	play_panel_free(&a->play);
	take_free(&a->sh.active);
	record_panel_free(&a->rec);
	review_panel_free(&a->review);
	take_free(&a->sh.trimmed);
	replay_panel_free(&a->replay);
	takes_panel_free(&a->takes);
	a->sh.beh = NULL;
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

	if (a->sh.store == NULL) {
		app_say(a, "no takes directory: cannot record");
		return -1;
	}
	for (int tries = 0; tries < 10; tries++) {
		if (store_free_name(a->sh.store, stem, pass == 2 ? NULL :
		    "-path", name, err, sizeof err) != 0)
			break;
		snprintf(file, sizeof file, "%s%s", name, pass == 1 ? "-path" :
		    "");
		store_path(a->sh.store, file, path, sizeof path);
		if (session_record_open(&a->sh.ses, path, file, pass == 1 ? 0 :
		    RECORDER_REACTOR, 0, err, sizeof err) == 0)
			return 0;
		if (lstat(path, &st) != 0)
			break;		/* not taken meanwhile: say why */
	}
	app_say(a, "%s", err);
	return -1;
}

static void
app_record(struct app *a)
{
	stop_recorder(a, NULL);
	record_panel_ready(&a->rec);
	review_panel_start(&a->review, "");
	(void)session_cast(&a->sh.ses, NULL, 0);
	enter_mode(a, MODE_RECORD);
	a->sh.has_reactor = a->rec.kind == REC_SIMULTANEOUS;
	drive_place(&a->sh.dreactor, a->sh.reactor.x, a->sh.reactor.y,
	    a->sh.reactor.dir);
	clamp_pose(a, &a->sh.dreactor.pose);
	a->sh.message[0] = '\0';
}

/* Space in RECORD: start or stop the current pass. */
static void
app_record_pass(struct app *a)
{
	char stamp[STORE_NAME_MAX];
	time_t now = time(NULL);
	struct tm tm;

	switch (a->rec.phase) {
	case REC_READY:
		localtime_r(&now, &tm);
		strftime(stamp, sizeof stamp, "rec-%Y%m%d-%H%M%S", &tm);
		if (record_open(a, stamp, a->review.name,
		    a->rec.kind == REC_SIMULTANEOUS ? 0 : 1) != 0)
			return;
		if (a->rec.kind == REC_SIMULTANEOUS) {
			a->rec.phase = REC_BOTH;
		} else {
			/* The free name left room for it. */
			snprintf(a->rec.path_name, sizeof a->rec.path_name,
			    "%.*s-path", STORE_NAME_MAX - 6, a->review.name);
			a->rec.phase = REC_MAIN;
		}
		a->sh.t = 0;
		trail_reset(a);
		app_say(a, "recording to %s", a->rec.phase == REC_MAIN ?
		    a->rec.path_name : a->review.name);
		break;
	case REC_MAIN:
		stop_recorder(a, &a->rec.path);
		if (a->rec.path.n < 2) {
			app_say(a, "the path is too short; press Space to "
			    "record again");
			a->rec.phase = REC_READY;
			break;
		}
		a->rec.phase = REC_READY_REACTOR;
		a->sh.has_reactor = 1;
		a->sh.main = a->rec.path.main[0];
		a->sh.dmain.pose = a->sh.main;
		app_say(a, "path of %.1f s recorded; Space: perform the "
		    "reactor while it replays", (double)a->rec.path.n /
		    a->sh.rate);
		break;
	case REC_READY_REACTOR:
		snprintf(stamp, sizeof stamp, "%s", a->review.name);
		if (record_open(a, stamp, a->review.name, 2) != 0)
			return;
		a->rec.pos = 0;
		a->rec.phase = REC_REACTOR;
		a->sh.t = 0;
		trail_reset(a);
		/* What happens now and the keys for it, not the last step's. */
		app_say(a, "the path replays (%.1f s): perform the reactor with "
		    "arrows/WASD; Space stops", (double)a->rec.path.n /
		    a->sh.rate);
		break;
	case REC_REACTOR:
	case REC_BOTH:
		stop_recorder(a, &a->review.take);
		a->rec.phase = REC_REVIEW;
		if (a->rec.path_name[0] != '\0') {
			char err[PATH_MAX + 256];

			/* The full take has the path too; drop its copy. */
			store_delete(a->sh.store, a->rec.path_name, err,
			    sizeof err);
			a->rec.path_name[0] = '\0';
		}
		app_say(a, "recorded %.1f s as %s", (double)a->review.take.n /
		    a->sh.rate, a->review.name);
		break;
	case REC_REVIEW:
		break;
	}
}

/*
 * Ask before trimming the pauses out of take name (of the review if
 * review): a->sh.trimmed holds the trimmed take until the answer.
 */
static void
app_trim_ask(struct app *a, const char *name, const struct store_entry *e,
    int review)
{
	struct trim_result res;
	char err[PATH_MAX + 256];

	take_free(&a->sh.trimmed);
	if (a->sh.store == NULL || (e != NULL ? store_load_entry(a->sh.store, e,
	    &a->sh.trimmed, err, sizeof err) : store_load(a->sh.store, name,
	    &a->sh.trimmed, err, sizeof err)) != 0) {
		app_say(a, "%s", a->sh.store == NULL ? "no takes directory" :
		    err);
		return;
	}
	take_trim_idle(&a->sh.trimmed, TRIM_IDLE, TRIM_KEEP, TRIM_STILL_SPEED,
	    TRIM_STILL_TURN, &res);
	if (res.stretches == 0) {
		take_free(&a->sh.trimmed);
		app_say(a, "no pause longer than %g s in %s", TRIM_IDLE, name);
		return;
	}
	snprintf(a->sh.trim_from, sizeof a->sh.trim_from, "%s", name);
	a->sh.trim_review = review;
	/* An unsaved recording is trimmed in place, a saved take never. */
	prompt_panel_ask(&a->prompt, PROMPT_TRIM,
	    "trim %zu pause%s (%.1f s) out of %s%s? (y/n) ",
	    res.stretches, res.stretches == 1 ? "" : "s",
	    (double)res.rows / a->sh.trimmed.rate, name,
	    review && !a->review.saved ? "" : " into a copy");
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
	int in_place = a->sh.trim_review && !a->review.saved;

	if (!yes) {
		take_free(&a->sh.trimmed);
		app_say(a, "not trimmed");
		return;
	}
	a->sh.trimmed.nparam = 0;
	a->sh.trimmed.tuned = 0;
	snprintf(stem, sizeof stem, "%s-trimmed", a->sh.trim_from);
	if (in_place)
		snprintf(name, sizeof name, "%s", a->sh.trim_from);
	else if (store_free_name(a->sh.store, stem, NULL, name, err,
	    sizeof err) != 0) {
		take_free(&a->sh.trimmed);
		app_say(a, "%s", err);
		return;
	}
	if (store_save(a->sh.store, name, &a->sh.trimmed, in_place, err,
	    sizeof err) != 0) {
		take_free(&a->sh.trimmed);
		app_say(a, "%s", err);
		return;
	}
	if (a->sh.trim_review) {
		take_free(&a->review.take);
		a->review.take = a->sh.trimmed;
		take_init(&a->sh.trimmed);
		snprintf(a->review.name, sizeof a->review.name, "%s", name);
		snprintf(a->review.take.name, sizeof a->review.take.name, "%s",
		    name);
	}
	take_free(&a->sh.trimmed);
	if (in_place)
		app_say(a, "trimmed %s", name);
	else
		app_say(a, "trimmed %s into %s (%s kept)", a->sh.trim_from,
		    name, a->sh.trim_from);
}

static void
app_replay(struct app *a, struct take *t, const char *name)
{
	if (replay_panel_start(&a->replay, t, name) != 0) {
		app_say(a, "nothing to replay");
		return;
	}
	enter_mode(a, MODE_REPLAY);
	a->sh.has_reactor = a->replay.take.reactor != NULL;
	app_say(a, "replaying %s", name);
}

/* Replay a copy of the active behaviour. */
static void
replay_active(struct app *a)
{
	struct take copy;

	if (a->sh.active.n == 0) {
		app_say(a, "no behaviour to replay");
		return;
	}
	take_init(&copy);
	copy.rate = a->sh.active.rate;
	copy.stage_w = a->sh.active.stage_w;
	copy.stage_h = a->sh.active.stage_h;
	memcpy(copy.name, a->sh.active.name, sizeof copy.name);
	if (take_alloc(&copy, a->sh.active.n, 1) != 0) {
		app_say(a, "out of memory");
		return;
	}
	memcpy(copy.main, a->sh.active.main, copy.n * sizeof *copy.main);
	memcpy(copy.reactor, a->sh.active.reactor,
	    copy.n * sizeof *copy.reactor);
	app_replay(a, &copy, a->sh.active.name);
}

void
app_refresh_takes(struct app *a)
{
	char err[PATH_MAX + 256];

	if (takes_panel_relist(&a->takes, TAKES_LIST_BUDGET, err,
	    sizeof err) != 0)
		app_say(a, "%s", err);
}


/* The active behaviour is now the user's take name. */
static void
active_renamed(struct app *a, const char *name)
{
	snprintf(a->sh.active_from, sizeof a->sh.active_from, "%.*s",
	    STORE_NAME_MAX - 1, name);
	snprintf(a->sh.active.name, sizeof a->sh.active.name, "%s",
	    a->sh.active_from);
	a->sh.active_saved = 1;
}

/* Whether the active behaviour is a take of the user's still on disk. */
static int
active_is_saved(const struct app *a)
{
	char path[PATH_MAX];
	struct stat st;

	if (!a->sh.active_saved || a->sh.store == NULL)
		return 0;
	store_path(a->sh.store, a->sh.active_from, path, sizeof path);
	return lstat(path, &st) == 0;
}

/*
 * s on the active behaviour saved already: its one file renamed to name,
 * never onto another take (store_rename() refuses one that exists).
 */
static void
save_active_renamed(struct app *a, const char *name)
{
	char err[PATH_MAX + 256], from[STORE_NAME_MAX];

	if (strcmp(name, a->sh.active_from) == 0) {
		app_say(a, "%s is saved already", name);
		return;
	}
	snprintf(from, sizeof from, "%s", a->sh.active_from);
	if (store_rename(a->sh.store, from, name, err, sizeof err) != 0) {
		app_say(a, "%s", err);
		return;
	}
	active_renamed(a, name);
	app_say(a, "renamed %s to %s: it was saved already, so no copy", from,
	    name);
	app_refresh_takes(a);
	takes_panel_select(&a->takes, name);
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
		if (a->mode == MODE_RECORD && a->rec.phase == REC_REVIEW) {
			if (review_panel_save_as(&a->review, a->sh.store, text,
			    err, sizeof err) != 0) {
				app_say(a, "%s", err);
				return;
			}
			app_say(a, "saved as %s", text);
		} else if (active_is_saved(a)) {
			save_active_renamed(a, text);
		} else if (store_save(a->sh.store, text, &a->sh.active, 0, err,
		    sizeof err) != 0) {
			app_say(a, "%s", err);
		} else {
			active_renamed(a, text);
			app_say(a, "saved the active behaviour as %s", text);
		}
		break;
	case PROMPT_RENAME:
		if (e == NULL)
			break;
		if (store_rename_entry(a->sh.store, e, text, err,
		    sizeof err) != 0) {
			app_say(a, "%s", err);
			break;
		}
		app_say(a, "renamed %s to %s", e->name, text);
		/* The active behaviour, renamed, goes by its new name. */
		if (!e->bundled && strcmp(e->name, a->sh.active_from) == 0)
			active_renamed(a, text);
		/* The selection follows the take to its new place. */
		app_refresh_takes(a);
		takes_panel_select(&a->takes, text);
		break;
	case PROMPT_DELETE:
		if (e == NULL || (text[0] != 'y' && text[0] != 'Y')) {
			app_say(a, "not deleted");
			break;
		}
		if (store_delete_entry(a->sh.store, e, err, sizeof err) != 0) {
			app_say(a, "%s", err);
			break;
		}
		/* Still active, but no longer saved: s saves it again. */
		if (!e->bundled && strcmp(e->name, a->sh.active_from) == 0)
			a->sh.active_saved = 0;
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
			app_play(a);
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
	a->sh.trail_on = !a->sh.trail_on;
	trail_reset(a);
	return PANEL_HANDLED;
}

enum panel_result
app_to_play(struct app *a, int key)
{
	(void)key;
	a->sh.message[0] = '\0';	/* the last mode's news is old */
	app_play(a);
	return PANEL_HANDLED;
}

enum panel_result
app_to_record(struct app *a, int key)
{
	(void)key;
	app_record(a);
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
		take_free(&a->sh.trimmed);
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
	if (store_load_entry(a->sh.store, e, t, err, sizeof err) != 0) {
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
	if (replay) {
		app_replay(a, &t, e->name);
	} else if (app_activate(a, &t, e->name) == 0) {
		a->sh.active_saved = !e->bundled && !e->badname;
		app_play(a);
	}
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
	if (a->sh.active.n == 0) {
		app_say(a, "no active behaviour to save");
		return PANEL_HANDLED;
	}
	prompt_panel_start(&a->prompt, PROMPT_SAVE, a->sh.active.name);
	/* Saved already: a second file would be a copy nobody asked for. */
	if (active_is_saved(a))
		snprintf(a->prompt.ask, sizeof a->prompt.ask, "saved as %s; "
		    "rename to: ", a->sh.active_from);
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
		app_trim_ask(a, e->name, e, 0);
	if (a->mode == MODE_TAKES)
		takes_panel_scroll(&a->takes);
	return PANEL_HANDLED;
}
/* What the active behaviour does, without its name (take_describe()). */
static const char *
about_what(const struct app *a)
{
	size_t n = strlen(a->sh.active.name);

	if (strncmp(a->sh.about, a->sh.active.name, n) == 0 &&
	    strncmp(a->sh.about + n, ": ", 2) == 0)
		return a->sh.about + n + 2;
	return a->sh.about;
}

/*
 * Enter: the recording becomes the active behaviour and PLAY comes on
 * top; a take tuned on the way is saved again with what it plays.
 */
enum panel_result
review_accept(struct app *a, int key)
{
	struct take t = a->review.take;
	int tunes = take_tunes_now(&t, a->sh.train_flags);

	(void)key;
	take_init(&a->review.take);
	if (app_activate(a, &t, a->review.name) != 0) {
		/* Kept for a save or a retry. */
		a->review.take = t;
		return PANEL_HANDLED;
	}
	app_play(a);
	a->sh.active_saved = 1;		/* the recorder wrote it */
	/* The recorder saved it untuned: save it with what it plays. */
	if (tunes && a->sh.active.tuned) {
		char err[PATH_MAX + 256];

		if (store_save(a->sh.store, a->review.name, &a->sh.active, 1,
		    err, sizeof err) != 0) {
			app_say(a, "accepted %s, tuned, but %s", a->review.name,
			    err);
			return PANEL_HANDLED;
		}
	}
	/* What it does, as the first screen says of the bundled one; the
	   header names it. */
	app_say(a, "accepted%s, saved: %s", a->sh.active_tuned ? ", tuned" :
	    "", about_what(a));
	return PANEL_HANDLED;
}

/*
 * x or r in review: the recording goes, unless s saved it as the user's;
 * then back to RECORD, saying which.
 */
static void
discard_review(struct app *a, int retry)
{
	char name[STORE_NAME_MAX], err[PATH_MAX + 256];
	enum review_outcome done;
	int saved;

	snprintf(name, sizeof name, "%s", a->review.name);
	done = review_panel_drop(&a->review, a->sh.store, err, sizeof err);
	saved = done == REVIEW_KEPT;
	app_record(a);
	if (done == REVIEW_FAILED)
		app_say(a, "%s", err);
	else if (retry)
		app_say(a, "retry: Space to record again%s%s%s", saved ?
		    " (" : "", saved ? name : "", saved ? " is kept)" : "");
	else if (saved)
		app_say(a, "%s is kept: x in the takes list deletes it", name);
	else
		app_say(a, "discarded %s", name);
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
	app_trim_ask(a, a->review.name, NULL, 1);
	return PANEL_HANDLED;
}
/* x once the path is recorded: its file goes, and RECORD starts over. */
static void
discard_path(struct app *a)
{
	char name[STORE_NAME_MAX], err[PATH_MAX + 256];
	int rc;

	snprintf(name, sizeof name, "%s", a->rec.path_name);
	rc = store_delete(a->sh.store, name, err, sizeof err);
	app_record(a);
	if (rc != 0)
		app_say(a, "%s", err);
	else
		app_say(a, "discarded the path %s", name);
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
	app_record_pass(a);
	return PANEL_HANDLED;
}

enum panel_result
record_kind(struct app *a, int key)
{
	(void)key;
	record_panel_switch_kind(&a->rec);
	a->sh.has_reactor = a->rec.kind == REC_SIMULTANEOUS;
	return PANEL_HANDLED;
}
enum panel_result
play_restart(struct app *a, int key)
{
	(void)key;
	app_play(a);
	return PANEL_HANDLED;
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
	/* The overlay's own keys, then those it lists as any time's. */
	if (a->help.on) {
		m[n++] = KEYS_HELP;
		m[n++] = KEYS_ALWAYS;
		return n;
	}
	switch (a->mode) {
	case MODE_PLAY:
		m[n++] = KEYS_DRIVE;
		m[n++] = KEYS_PLAY;
		break;
	case MODE_RECORD:
		if (a->rec.phase == REC_REVIEW) {
			m[n++] = KEYS_REVIEW;
			break;
		}
		m[n++] = KEYS_RECORD;
		if (a->rec.phase == REC_READY)
			m[n++] = KEYS_RECORD_READY;
		if (a->rec.phase == REC_READY_REACTOR)
			m[n++] = KEYS_PATH_DONE;
		m[n++] = a->rec.kind == REC_SIMULTANEOUS ? KEYS_DRIVE_BOTH :
		    KEYS_DRIVE;
		break;
	case MODE_REPLAY:
		m[n++] = KEYS_REPLAY;
		break;
	case MODE_TAKES:
		/* First, so the hint names what s does now. */
		m[n++] = active_is_saved(a) ? KEYS_TAKES_SAVED :
		    KEYS_TAKES_UNSAVED;
		m[n++] = KEYS_TAKES;
		break;
	}
	m[n++] = KEYS_ALWAYS;
	/* While recording, the mode keys wait: stop with Space first. */
	if (!(a->mode == MODE_RECORD && session_recording(&a->sh.ses)))
		m[n++] = KEYS_MODES;
	return n;
}

void
app_pose(struct app *a, int reactor, const struct pm_pose *p)
{
	struct drive *d = reactor ? &a->sh.dreactor : &a->sh.dmain;

	/* While playing, the reactor is the engine's. */
	if (reactor && a->mode == MODE_PLAY)
		return;
	if (!(isfinite(p->x) && isfinite(p->y) && isfinite(p->dir)))
		return;
	session_seen(&a->sh.ses, reactor);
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
	struct drive *d = reactor ? &a->sh.dreactor : &a->sh.dmain;

	/* Held where it was last seen, standing. */
	session_lost(&a->sh.ses, reactor);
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
		if (strcmp(a->takes.entries[i].name, a->sh.active_from) == 0)
			start = i + 1;
	for (size_t k = 0; k < a->takes.n; k++) {
		const struct store_entry *e =
		    &a->takes.entries[(start + k) % a->takes.n];
		struct take t;

		/* One not read yet may be a behaviour: loading tells. */
		if (e->broken || (!e->pending && !e->behaviour))
			continue;
		if (store_load_entry(a->sh.store, e, &t, err, sizeof err) != 0)
			continue;
		if (app_activate(a, &t, e->name) == 0) {
			take_free(&t);
			app_play(a);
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
		if (a->mode != MODE_RECORD || a->rec.phase == REC_REVIEW)
			app_record(a);
		else if (!session_recording(&a->sh.ses))
			app_record_pass(a);
		break;
	case 1:			/* play: accept what was recorded, or play */
		if (a->mode == MODE_RECORD && a->rec.phase == REC_REVIEW)
			(void)review_accept(a, 0);
		else if (!session_recording(&a->sh.ses))
			app_play(a);
		break;
	case 2:			/* stop a recording */
		if (session_recording(&a->sh.ses))
			app_record_pass(a);
		break;
	case 3:
		if (!session_recording(&a->sh.ses))
			next_take(a);
		break;
	}
}

void
app_input_ended(struct app *a, const char *name, const char *failed)
{
	if (failed[0] != '\0')
		app_say(a, "input %s: %s", name, failed);
	else
		app_say(a, "input %s ended", name);
}

void
app_pointer(struct app *a, double x, double y)
{
	struct drive *d = &a->sh.dmain;

	if (a->mode == MODE_RECORD && (a->rec.phase == REC_READY_REACTOR ||
	    a->rec.phase == REC_REACTOR))
		d = &a->sh.dreactor;
	else if (a->mode != MODE_PLAY && a->mode != MODE_RECORD)
		return;
	d->has_target = 1;
	d->tx = x < 0 ? 0 : x > a->sh.stage_w ? a->sh.stage_w : x;
	d->ty = y < 0 ? 0 : y > a->sh.stage_h ? a->sh.stage_h : y;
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

	err = session_record_row(&a->sh.ses, m, r,
	    (a->rec.phase != REC_REACTOR ? TAKE_LOST_MAIN : 0) |
	    (a->rec.phase != REC_MAIN ? TAKE_LOST_REACTOR : 0));
	if (err != NULL) {
		/* The recorder stopped (a full disk): so does the pass. */
		app_record_pass(a);
		app_say(a, "%s", err);
		return;
	}
	if (session_record_rows(&a->sh.ses) + 1 >= a->sh.ses.rows_max) {
		app_record_pass(a);
		app_say(a, "the take limit of %zu rows is reached: pass ended",
		    a->sh.ses.rows_max);
	}
}

static void
tick_record(struct app *a)
{
	switch (a->rec.phase) {
	case REC_READY:
	case REC_MAIN:
		drive_step(a, &a->sh.dmain);
		a->sh.main = a->sh.dmain.pose;
		if (a->rec.kind == REC_SIMULTANEOUS) {
			drive_step(a, &a->sh.dreactor);
			a->sh.reactor = a->sh.dreactor.pose;
		}
		if (a->rec.phase == REC_MAIN)
			rec_row(a, &a->sh.main, NULL);
		break;
	case REC_READY_REACTOR:
		drive_step(a, &a->sh.dreactor);
		a->sh.reactor = a->sh.dreactor.pose;
		break;
	case REC_REACTOR:
		drive_step(a, &a->sh.dreactor);
		a->sh.reactor = a->sh.dreactor.pose;
		a->sh.main = a->rec.path.main[a->rec.pos];
		rec_row(a, &a->sh.main, &a->sh.reactor);
		if (++a->rec.pos >= a->rec.path.n)
			app_record_pass(a);	/* the path is over */
		break;
	case REC_BOTH:
		drive_step(a, &a->sh.dmain);
		drive_step(a, &a->sh.dreactor);
		a->sh.main = a->sh.dmain.pose;
		a->sh.reactor = a->sh.dreactor.pose;
		rec_row(a, &a->sh.main, &a->sh.reactor);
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
	size_t first = a->sh.beh != NULL;

	/* The further reactors step in PLAY only. */
	if ((msg = session_show(&a->sh.ses, &a->sh.main, &a->sh.reactor,
	    &a->sh.ses.reactor[first], a->mode == MODE_PLAY ? a->play.nextra :
	    0)) !=
	    NULL)
		app_say(a, "%s", msg);
}

int
app_hidden(const struct app *a, int reactor)
{
	return session_hidden(&a->sh.ses, reactor);
}

void
app_tick(struct app *a)
{
	takes_panel_tick(&a->takes);
	a->sh.ticks++;
	a->sh.t += 1.0 / a->sh.rate;
	session_tick(&a->sh.ses);
	switch (a->mode) {
	case MODE_PLAY:
		drive_step(a, &a->sh.dmain);
		a->sh.main = a->sh.dmain.pose;
		step_reactors(a);
		break;
	case MODE_RECORD:
		tick_record(a);
		break;
	case MODE_REPLAY:
		replay_panel_tick(&a->replay, &a->sh.main, &a->sh.reactor);
		break;
	case MODE_TAKES:
		break;
	}
	show(a);
	if (a->sh.trail_on)
		trail_push(a);
}
