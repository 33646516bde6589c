/* SPDX-License-Identifier: ISC */
/*
 * app.h - the interactive program's state and logic, without a terminal.
 *
 * The front end (ui.c) turns what the user does into app_key() and
 * app_pointer() calls, calls app_tick() 40 times a second, and draws the
 * panel on top from that panel's state (ui-draw.c).  Each mode is a
 * panel of its own, with its state and keys (panel-*.h, htop's Panels);
 * the app holds which is on top, the panels, and what they share
 * (struct shared: the stage, the characters' motion under keys and
 * mouse, the active behaviour, the session and the takes folder).  A key
 * runs the command keys.c binds it to in the panel on top.  Everything
 * here is plain C that the tests drive directly.
 *
 * Call order:
 *	app_init(&a, &store, behaviour_take_or_NULL, path);
 *	loop: app_key() / app_pointer() as input comes, app_tick() each 1/40 s
 *	app_finish(&a);		closes a recording so nothing is lost
 */
#ifndef APP_H
#define APP_H

#include <limits.h>
#include <stddef.h>

#include "engine/puppetmaster.h"
#include "keys.h"
#include "line-edit.h"
#include "panel-help.h"
#include "panel-play.h"
#include "panel-prompt.h"
#include "panel-record.h"
#include "panel-replay.h"
#include "panel-review.h"
#include "panel-takes.h"
#include "session.h"
#include "store.h"
#include "take.h"

enum app_mode {
	MODE_PLAY,		/* user drives main, reactor synthesised */
	MODE_RECORD,		/* demonstrate a behaviour */
	MODE_REPLAY,		/* play a take back */
	MODE_TAKES,		/* the list of takes */
};

/*
 * A character moved by the user.  Terminals send no key releases: a key
 * press sets a velocity that holds for a moment (bridging the gap until
 * the key repeats) and then decays.  A pointer sets a target the
 * character walks to.
 */
struct drive {
	struct pm_pose pose;
	double vx, vy;		/* world units per second */
	double hold;		/* seconds of full speed left */
	/*
	 * Q/E turn the look relative to the way it walks while they
	 * repeat; TURN_HOLD after the last one the offset decays back to
	 * none, so a walk looks where it goes again.  Standing, the turn
	 * stays.  A pointer's walk has none.
	 */
	double look_offset;	/* radians, counter-clockwise */
	double turn_hold;	/* seconds before it starts to decay */
	int has_target;		/* pointer target */
	double tx, ty;
};

#define APP_TRAIL 24		/* trail length, samples */
#define APP_EXTRA_MAX PLAY_EXTRA_MAX
#define APP_MSG_MAX (PATH_MAX + 256)	/* a path and why */

/*
 * What every panel is handed: the stage and its characters, the active
 * behaviour, the session playing and recording them, the takes folder
 * and the message of the moment.
 */
struct shared {
	double rate;			/* 40 */
	double stage_w, stage_h;
	unsigned train_flags;		/* take_train()'s, for every behaviour */
	int active_tuned;		/* the active behaviour plays tuned */
	double t;			/* s since the panel came on top */
	long ticks;

	struct pm_pose main, reactor;	/* what is drawn */
	int has_reactor;		/* reactor shown at all */
	struct drive dmain, dreactor;
	struct pm_pose trail_main[APP_TRAIL], trail_reactor[APP_TRAIL];
	int trail_len, trail_on;

	/* The active behaviour. */
	struct take active;
	char active_from[STORE_NAME_MAX];	/* store name, or "" */
	int active_saved;		/* it is the user's take active_from,
					   so s renames that, not copies it */
	char about[APP_MSG_MAX];	/* what it does, in the user's words */
	struct pm_behavior *beh;
	/*
	 * What the interface shares with the headless mode: in PLAY, the
	 * reactors (beh first, then PLAY's further ones); who a tracker
	 * lost and how long a lost one is shown (ses.hold); the recording.
	 */
	struct session ses;
	struct store *store;		/* NULL: no saving */

	/* Trim: the trimmed take while its prompt asks, and whose it is. */
	struct take trimmed;
	char trim_from[STORE_NAME_MAX];
	int trim_review;		/* of the take under review */

	long bad_inputs;		/* dropped as malformed, all inputs */
	char message[APP_MSG_MAX];	/* shown in the panel */
};

/* The front end's: which panel is on top, the panels, what they share. */
struct app {
	enum app_mode mode;		/* the panel on top, under any prompt
					   or help */
	struct play_panel play;		/* PLAY's further reactors */
	struct record_panel rec;	/* RECORD (panel-record.h) */
	struct review_panel review;	/* a recording done */
	struct replay_panel replay;	/* REPLAY (panel-replay.h) */
	struct takes_panel takes;	/* the takes list (panel-takes.h) */
	struct prompt_panel prompt;	/* a name, path or y/n asked for */
	struct help_panel help;		/* the ? overlay (panel-help.h) */
	struct shared sh;

	/*
	 * Called (if set) before work that stalls the loop, such as
	 * tuning, so that the front end can show sh.message first.
	 */
	void (*busy)(struct app *, void *);
	void *busy_ctx;
	int quit;			/* the user asked to leave */
};

/*
 * Set up: stage and rate from behaviour (if non-NULL, made active; name
 * names it) or the defaults.  Every behaviour is trained with
 * train_flags (take_train()'s: TAKE_TRAIN_TUNE tunes untuned ones).  The
 * app takes ownership of *behaviour (it is moved, and *behaviour left
 * empty).  store may be NULL (no saving).  Returns 0, or -1 with a
 * message in a->sh.message.
 */
int app_init(struct app *a, struct store *store, struct take *behaviour,
    const char *name, unsigned train_flags);

/* Close a recording in progress (it stays on disk) and free everything. */
void app_finish(struct app *a);

/* One key (a character or an enum app_keycode): the command keys.c
   binds it to in the panel on top (defined in keys.c, beside the table,
   so that no command calls back into the file that runs it). */
void app_key(struct app *a, int key);

/*
 * Which modes of the key table (enum key_mode, keys.h) apply now, the
 * first binding of a key winning: into m, which holds APP_KEY_MODES.
 * Returns how many.
 */
#define APP_KEY_MODES 6
size_t app_key_modes(const struct app *a, enum key_mode *m);

/* The pointer is at world position (x, y). */
void app_pointer(struct app *a, double x, double y);

/* Advance one time step (1 / rate seconds). */
void app_tick(struct app *a);

/* Make take t the active behaviour (moved in, like app_init).  0 or -1. */
int app_activate(struct app *a, struct take *t, const char *name);

/*
 * Add a further reactor playing behaviour t (trained here; t is left as
 * it is) in PLAY.  0, or -1 with a message in a->sh.message.
 */
int app_add_reactor(struct app *a, const struct take *t, const char *name);

/*
 * A tracker or device placed a character (reactor: 0 main, 1 reactor),
 * or lost it (it then holds its last pose and is drawn as lost).  In
 * PLAY the reactor is synthesised, so poses for it are ignored there.
 */
void app_pose(struct app *a, int reactor, const struct pm_pose *p);
void app_lost(struct app *a, int reactor);

/* Whether character (0 main, 1 reactor) is lost and no longer shown. */
int app_hidden(const struct app *a, int reactor);

/* A command from a device or script: an enum input_command. */
void app_command(struct app *a, int command);

/* An input other than the terminal ended, or failed: why (input.h's
   failed), "" if it just ended. */
void app_input_ended(struct app *a, const char *name, const char *failed);

/* Re-read the takes list from the store. */
void app_refresh_takes(struct app *a);

/* How far Q/E turned the driven character's look from its walk, radians
   counter-clockwise (0 once it has come back). */
double app_look_offset(const struct app *a);

/*
 * The keys that go from one panel to another or act on what they share
 * (keys.c binds them; a panel's own are in its header).
 */
key_cmd app_help, app_quit, app_trail;
key_cmd app_to_play, app_to_record, app_to_replay, app_to_takes;
key_cmd drive_north, drive_west, drive_south, drive_east, drive_turn_left,
    drive_turn_right;
key_cmd reactor_north, reactor_west, reactor_south, reactor_east,
    reactor_turn_left, reactor_turn_right;
key_cmd play_restart, record_space, record_kind, record_discard_path;
key_cmd review_accept, review_retry, review_save, review_discard,
    review_trim;
key_cmd takes_use, takes_replay, takes_save_active, takes_rename,
    takes_delete, takes_load, takes_trim;
key_cmd prompt_enter, prompt_escape, prompt_yes, prompt_no;

/* Short names, for the status line and panel. */
const char *app_mode_name(enum app_mode m);

#endif
