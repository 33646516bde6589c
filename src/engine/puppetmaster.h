/* SPDX-License-Identifier: ISC */
/*
 * puppetmaster.h - the Puppet Master behaviour engine.
 *
 * The engine learns how a reacting character (the reactor) moves in
 * relation to a main character from one demonstration, and then
 * synthesises, one step at a time, the reactor's answer to a new path of
 * the main character (Young, Igarashi, Sharlin et al., "Puppet Master",
 * section 4).  It does no I/O, keeps no global state and is deterministic:
 * the same behaviour and the same input poses give bit-identical output.
 *
 * Call order:
 *
 *	struct pm_params p;
 *	pm_params_default(&p);			 tuned defaults (or _paper)
 *	p.smooth = 3;				 any field, or pm_params_set()
 *	pm_behavior_new(&b, main, reactor, n, &p); train (allocates)
 *	pm_synth_new(&s, b, NULL);		 one live reactor (allocates)
 *	for each tick:
 *		pm_synth_step(s, main_pose, &reactor_pose, &info);
 *	pm_synth_free(s);
 *	pm_behavior_free(b);
 *
 * Several reactors on one stage are a cast (pm_cast_new() below).
 *
 * pm_synth_step() never allocates, so it is safe in a real-time loop.
 *
 * Threads: the library keeps no global state, and every function may be
 * called from any thread.  A behaviour is read-only after training and
 * may be shared by any number of synthesisers and casts, on any threads
 * at once.  A synthesiser, a cast, a crowd and a struct pm_params are
 * for one thread at a time: calls on the same object from two threads
 * need the caller's lock.
 *
 * Language: the header is C99 or C++11 (or later), for the comma after
 * the last member of an enum.  In C++, the function pm_param_info()
 * hides the type's bare name: write struct pm_param_info.
 *
 * Lifetimes: a pointer a function returns into an object (as
 * pm_behavior_params()) lives as long as that object; strings the
 * library returns (pm_version(), pm_strerror(), the table's names) are
 * static and never freed.
 *
 * World: x to the right, y up, directions in radians counter-clockwise
 * from +x.  Any direction value is accepted and wrapped.  One step is one
 * sample at params.rate Hz.
 */
#ifndef PUPPETMASTER_H
#define PUPPETMASTER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/*
 * The version of this header; pm_version() gives the library's.  The
 * number is major * 10000 + minor * 100 + patch, for #if.
 */
#define PM_VERSION		"0.7.90"
#define PM_VERSION_NUMBER	790

/* The library's version, PM_VERSION as it was built; never NULL. */
const char *pm_version(void);

/* A character's pose at one time step. */
struct pm_pose {
	double x, y;	/* position in world units */
	double dir;	/* look direction, radians */
};

/*
 * Every tunable of the engine.  pm_params_default() fills in the
 * defaults, pm_params_paper() the paper's values.  Each field's
 * default, paper value, range and one line of documentation are in one
 * place only, the table in params.c: pm_param_info() and
 * pm_param_find() read it, and puppetmaster(3) lists it; the comments
 * here say what a field means.  Times and speeds are in seconds and
 * world units per second so they do not change meaning with the sample
 * rate; "units" are world units, divided by the units field.
 *
 * A struct rather than an opaque object, so a caller keeps it on the
 * stack and sets fields by the names documented here, with no call per
 * field and nothing to free.  It can still grow without breaking
 * programs built against an older header: its first field is the size
 * the caller was compiled with (pm_params_default() and
 * pm_params_paper() are macros that pass sizeof), fields are only ever
 * added at the end, and the library reads only the fields within
 * p->size and gives the rest their defaults.  A size larger than the
 * library knows (a newer header than the library) is refused with
 * PM_ERR_PARAM, as is 0 (a struct that was never filled in).
 */
struct pm_params {
	size_t size;		/* sizeof the caller's struct pm_params */
	double rate;		/* samples per second */
	int window;		/* movement-history neighbourhood n, samples */

	/*
	 * Feature weights, applied after each feature is scaled by its
	 * spread in the training data (so no unit dominates).
	 */
	double w_relpos;	/* relative position, both axes */
	double w_rellook;	/* relative look direction */
	double w_speed;		/* velocity magnitude */
	double near_scale;	/* units s: relative positions are matched
				   as if drawn in, an offset d as
				   d * s / (s + d), so a unit counts for
				   more near the main character than far
				   off; 0 = as they are */
	double w_present;	/* the newest step counts this many windows
				   more in the situation metric, so a user
				   who has just stopped is matched with a
				   demonstration that stood */
	double w_normlook;	/* normalised look direction */
	double w_deltadir;	/* change of movement direction */

	/*
	 * Dynamic balancing: coherence is chosen when its mean distance is
	 * at most k times the situation's.  k moves by balance_step after
	 * each step that had both choices, towards the target share of
	 * situation matches (0.5 is the paper's 1:1).
	 */
	double balance_target;	/* wanted share of situation matches */
	double balance_k0;	/* initial k, at most balance_kmax */
	double balance_step;	/* linear step of k per decision */
	double balance_kmax;	/* upper clamp of k */

	double still_speed;	/* units/s below which an entity stands still
				   and keeps its last movement direction */
	int smooth;		/* moving-average length of the trajectory,
				   samples; 1 = none */
	double look_lag;	/* s: a look on the reactor's heading eases
				   towards the wanted one with this time
				   constant, as a body turns; a look towards
				   the main character is not eased;
				   0 = at once */
	double turn_rate;	/* radians/s limit on the world look's turn;
				   0 = learnt from the demonstration (the
				   99th percentile of the reactor's own
				   turning) */
	int look_mode;		/* where the look comes from: enum pm_look */
	double look_heading_speed; /* PM_LOOK_NORMALISED: target speed
				   (units/s) from which the look follows the
				   heading alone; slower targets blend towards
				   their look relative to the main */

	int haar_levels;	/* Haar levels removed from the detail: cut at
				   rate / 2^levels */
	int detail_patch;	/* samples per detail patch */
	double detail_gain;	/* scale of the added detail; 0 = off */

	int plain_search;	/* 1: sum every window afresh each step, as
				   the paper states it, instead of carrying
				   the sums on (the same choices, much
				   slower; for checks and benchmarks) */

	/*
	 * Transitions.  A stretch is a run of training rows played in
	 * order; a jump starts a new one.  The paper averages every step
	 * (smooth) to hide its jumps, which makes the reactor trail;
	 * these let a stretch play on and blend only where it jumps.
	 * All 0 in the paper's set: every step may jump, nothing blends.
	 */
	double blend_halflife;	/* s: at a jump, the step and the wanted look
				   keep their offset from the old stretch's
				   and the offset halves every this long
				   (inertialization); 0 = off */
	double min_stretch;	/* s: a stretch plays at least this long
				   unless it runs out of training */
	double near_jump;	/* s: a jump to within this much training of
				   where the stretch goes next is no real
				   change: the stretch plays on */
	double leave_cost;	/* the stretch plays on unless the metric's
				   choice is better than its continuation by
				   more than this share of the continuation's
				   distance */
	double catch_up;	/* 1/s: a reactor behind its target goes
				   faster than the target's speed by this
				   much per unit it is behind (as the
				   matching measures it, drawn in by
				   near_scale) */
	int look_smooth;	/* moving-average length of the wanted look */
	double body_frame;	/* s: "ahead" and "behind" are taken from
				   the way the main character walks, its
				   velocity smoothed over this long (kept
				   while it stands), not from its look;
				   0 = its look, as the paper */
	double side_scale;	/* units: a target d units from the main
				   character is placed at its distance on
				   the reactor's own side of the main
				   character by the share d / (d + this),
				   and goes on round it by that share of
				   the target row's own step round it;
				   0 = off */
	double stand_hold;	/* units/s: while the main character stands
				   the reactor holds its last target if its
				   demonstrator moved slower than this
				   through the training's stands (or the
				   training has hardly any); 0 = never */
	double frame_follow;	/* how much a target's bearing from the main
				   character turns with the main character's
				   frame, 0-1: 1 places a target on the
				   frame (the paper); 0 lets it go round the
				   main character as its row went round, in
				   the world; -1 = learnt from the
				   demonstration */
	double units;		/* world units per unit of the parameters
				   that have units (near_scale, side_scale,
				   still_speed, stand_hold,
				   look_heading_speed, live_pace) and of
				   the engine's own lengths: the world is
				   played divided by this; -1 = learnt from
				   the main character's pace in the
				   demonstration, 1 if that is within
				   PM_UNITS_BAND of PM_UNITS_SPEED */
	double reaction;	/* s: a target is placed on the main
				   character as it was this long ago, and
				   the training's targets are taken from
				   the main character as it was as long
				   before them, so the reactor answers as
				   late as its demonstrator did; -1 = learnt
				   (pm_behavior_reaction()); 0 = on the main
				   character as it is */
	double drift_share;	/* a continuation the coherence chose is
				   not taken when the situation's own
				   choice is closer to the live situation
				   over the last PM_DRIFT_SPAN than this
				   share of the continuation's distance
				   (the coherence compares only the
				   reactor's own motion); 0 = never,
				   1 = whenever it is closer at all */
	double live_pace;	/* units s: a target whose bearing turns
				   with the main character's frame
				   (frame_follow f) goes at the speed its
				   place moves now, in the live world,
				   instead of its training row's speed, by
				   the share (f s / (s + d))^2 at the
				   target's distance d from the main
				   character; 0 = off */
	double jump_ahead;	/* s: a jump enters its new stretch up to
				   this much later, at the row whose target
				   lies nearest the last step's, so a jump
				   keeps the target's lead; only for a
				   target that keeps the world's bearing
				   (frame_follow below PM_AHEAD_FOLLOW)
				   within PM_AHEAD_NEAR units of the main
				   character; 0 = off */
	int policy;		/* how a step's reaction is chosen: 0 the
				   paper's matching of windows of the
				   reactor's past; 1 a policy learnt from the
				   demonstration: the training state nearest
				   the live one (the distance to the main
				   character, its velocity and facing and
				   the reactor's own velocity, in the frame
				   from the reactor to it) plays its next
				   step, and its source plays on while it
				   stays near the nearest; the matching's
				   parameters are then unused */
	double policy_inertia;	/* s: at a change of the policy's source,
				   the step keeps the last one's velocity
				   and the difference fades with this
				   half-life (inertialization); 0 = off */
	double policy_keep;	/* the policy's source plays on while its
				   state is within this times the nearest
				   state's distance of the live one; 1 =
				   the nearest every step */
	double policy_pull;	/* 1/s: the policy's step goes towards the
				   main character by this share a second of
				   how much farther it is than its row was
				   (drawn in by 8 / (8 + distance) units);
				   0 = the row's step alone */
	double stage_w;		/* world units: the stage the demonstration
				   was made on, from (0, 0) to (stage_w,
				   stage_h); the policy's state holds the
				   room to its walls.  0 = unknown: no
				   walls (a pm_cast's stage is the live
				   one, else this) */
	double stage_h;
	double policy_answer;	/* share of the answer to the main's
				   velocity the policy's step adds: the
				   demonstrator's step's gain on it, learnt
				   around each row, times how much the live
				   main moves otherwise than the row's;
				   0 = the row's step alone (the default) */
};

/*
 * The targets params.jump_ahead is for: one whose bearing follows the
 * main character's frame less than this (a target on the frame is kept
 * up with by live_pace), within this many units of the main character
 * (farther off, the afraid's and the avoider's scores rose with it).
 */
#define PM_AHEAD_FOLLOW	0.5
#define PM_AHEAD_NEAR	15.0

/*
 * units/s: the main character's 90th-percentile speed (its pace) for
 * which the defaults were chosen; a demonstration whose pace is within
 * PM_UNITS_BAND times of it learns units 1 (params.units).
 */
#define PM_UNITS_SPEED	22.5
#define PM_UNITS_BAND	1.4142135623730951

/* s: the span of the live situation params.drift_share compares. */
#define PM_DRIFT_SPAN	0.1

/*
 * s: the engine's own response to a target that moves, and the longest
 * reaction params.reaction -1 learns (an avoider that answers only a
 * near approach reads as answering late, 0.5-1 s, and a reactor that
 * late would be pressed into the walls).
 */
#define PM_REACTION_OWN	0.05
#define PM_REACTION_MAX	0.25

/* How the reactor's look is made (params.look_mode). */
enum pm_look {
	/* The paper's: the target's normalised look on our own heading. */
	PM_LOOK_NORMALISED,
	/*
	 * The target's look relative to the direction towards the main
	 * character, turned to where the main character now is: what an
	 * onlooker reads as facing, looking away, glancing.  In the fidelity
	 * benchmark it follows the demonstrations closer on every kind, and
	 * the facing measure most (tests/fidelity --paper --look bearing).
	 */
	PM_LOOK_BEARING,
	/*
	 * Whichever of the two the demonstration holds steadier (the
	 * smaller circular spread over the training): a reactor that faced
	 * the main character gets PM_LOOK_BEARING, one that looked where
	 * it went PM_LOOK_NORMALISED.  See pm_behavior_look_mode().
	 */
	PM_LOOK_AUTO,
};

enum pm_error {
	PM_OK = 0,
	PM_ERR_NOMEM,		/* out of memory */
	PM_ERR_PARAM,		/* a parameter is out of range */
	PM_ERR_SHORT,		/* training is shorter than window + 1 */
	PM_ERR_VALUE,		/* a pose is NaN or infinite */
};

/* Which metric chose a step's target. */
enum pm_mode {
	PM_MODE_START = 0,	/* the first pose: no match yet */
	PM_MODE_SITUATION,	/* best situation similarity over the training */
	PM_MODE_COHERENCE,	/* continuation of a recently used region */
};

/* What one step did, for tracing, the status line and tests. */
struct pm_step_info {
	enum pm_mode mode;	/* the metric that decided the step */
	long source;		/* training row used as target; -1 at start.
				   The row after the window the metric chose,
				   or, where params.min_stretch, near_jump or
				   leave_cost keep the stretch, the row after
				   the last step's (playing on) or the last
				   step's again (holding) */
	double situation;	/* best mean situation distance */
	double coherence;	/* best mean coherence distance; -1 if none */
	double k;		/* balancing weight after this step */
	long situation_count;	/* steps decided by each metric so far */
	long coherence_count;
};

struct pm_behavior;
struct pm_synth;

/*
 * Fill *p with the engine's defaults: the paper's values where the
 * fidelity benchmark (tests/fidelity.c, never on its evaluation paths)
 * found none better; pm_param_info()'s def and paper say which differ.
 * A macro, so the size of the caller's struct goes with it.
 */
#define pm_params_default(p)	pm_params_init_default((p), sizeof *(p))

/* Fill *p with section 4 as the paper gives it (PM_LOOK_NORMALISED...). */
#define pm_params_paper(p)	pm_params_init_paper((p), sizeof *(p))

/* What the two macros call: fill the first size bytes of *p. */
void pm_params_init_default(struct pm_params *p, size_t size);
void pm_params_init_paper(struct pm_params *p, size_t size);

/* Check a parameter set; PM_OK or PM_ERR_PARAM. */
enum pm_error pm_params_check(const struct pm_params *p);

/*
 * NULL if pm_params_check() passes, else the name of the first field out
 * of range ("size" if p->size is wrong).
 */
const char *pm_params_check_field(const struct pm_params *p);

/*
 * Write one line on what is wrong with p into buf (at most size bytes,
 * always terminated if size > 0), e.g. "smooth is 0: an integer from 1
 * to 64 (moving-average length ...)"; "" if nothing is.  Returns
 * pm_params_check(p).
 */
enum pm_error pm_params_explain(const struct pm_params *p, char *buf,
    size_t size);

/*
 * The parameters by name, for tools and configuration files.  Every
 * field of struct pm_params but size has an entry; pm_param_info(i)
 * gives the i-th (NULL past the last), pm_param_find() the one named
 * (NULL if none is).  Integers are given and taken as doubles.
 */
enum pm_param_type {
	PM_PARAM_DOUBLE,
	PM_PARAM_INT,
};

struct pm_param_info {
	const char *name;	/* the field's name */
	enum pm_param_type type;
	double def;		/* pm_params_default()'s value */
	double paper;		/* pm_params_paper()'s value */
	double min, max;	/* the range pm_params_check() allows,
				   with also */
	const char *doc;	/* one line of documentation */
	size_t offset;		/* offsetof(struct pm_params, the field) */
	const char *also;	/* what else bounds the range, in words,
				   or NULL: "-1 or at least 1e-09" for
				   units, "at most balance_kmax" (0.5.1) */
};

const struct pm_param_info *pm_param_info(size_t i);
const struct pm_param_info *pm_param_find(const char *name);

/*
 * The values q allows, in words, for a message: "an integer from 1 to
 * 64", "a number from -1 to 1e+09, -1 or at least 1e-09".  The same
 * snprintf() contract as pm_params_explain(); returns the length the
 * whole text needs (0.5.1).
 */
int pm_param_range(const struct pm_param_info *q, char *buf, size_t size);

/*
 * Set or read a field by name.  pm_params_set() refuses (PM_ERR_PARAM,
 * *p unchanged) an unknown name, a field beyond p->size, a value out of
 * the field's range or, for an integer, not a whole number.
 */
enum pm_error pm_params_set(struct pm_params *p, const char *name,
    double value);
enum pm_error pm_params_get(const struct pm_params *p, const char *name,
    double *value);

/* A short English message for an error code; never NULL. */
const char *pm_strerror(enum pm_error e);

/*
 * Train a behaviour from n paired poses of a demonstration: main[i] and
 * reactor[i] at step i.  The poses are copied; p is copied too (NULL means
 * defaults).  Needs n >= p->window + 1.  On success *out is set and PM_OK
 * returned; on failure *out is NULL.
 */
enum pm_error pm_behavior_new(struct pm_behavior **out,
    const struct pm_pose *main, const struct pm_pose *reactor, size_t n,
    const struct pm_params *p);

/*
 * The same, with skip (NULL for none): skip[i] non-zero marks row i as not
 * seen (a tracker had lost a character for long), so no window that
 * holds it, and no target at it, is ever chosen.
 */
enum pm_error pm_behavior_new_masked(struct pm_behavior **out,
    const struct pm_pose *main, const struct pm_pose *reactor,
    const unsigned char *skip, size_t n, const struct pm_params *p);

/* Free a behaviour; NULL is fine.  Free its synthesisers first. */
void pm_behavior_free(struct pm_behavior *b);

/* Number of training rows. */
size_t pm_behavior_length(const struct pm_behavior *b);

/* The look mode a behaviour uses: params.look_mode, AUTO resolved. */
int pm_behavior_look_mode(const struct pm_behavior *b);

/* How far its targets turn with the main's frame: params.frame_follow,
   learnt if -1 (0.3.0). */
double pm_behavior_frame_follow(const struct pm_behavior *b);

/* World units per unit of its parameters: params.units, learnt if -1
   (0.5.0). */
double pm_behavior_units(const struct pm_behavior *b);

/*
 * The reaction time a behaviour plays with, in seconds: params.reaction,
 * or if that is -1, learnt.  *response_s, if not NULL, gets how soon the
 * demonstrator answered the main character's approach (the shift of up
 * to 1 s that best matches the main character's step towards it over
 * 0.25 s with its own step along that way), or -1 if the demonstration
 * is too short to tell, it never answered, or the reaction was set.
 * The reaction learnt is that response less PM_REACTION_OWN, the
 * engine's own (its easing towards the target answers that much later
 * than the target moves), within 0 and PM_REACTION_MAX (0.6.0).
 */
double pm_behavior_reaction(const struct pm_behavior *b, double *response_s);

/*
 * Whether the reactor holds its place while the main character stands
 * (1; params.stand_hold), or goes on as its demonstrator did (0).
 * *longest_s, if not NULL, gets the main character's longest stand in
 * the demonstration, in seconds: a demonstration whose stands are all
 * short (under about 2 s) shows little of how the reactor stands, and a
 * slow demonstrator still arriving in them reads as one that moves on
 * (0.4.0).
 */
int pm_behavior_stand_hold(const struct pm_behavior *b, double *longest_s);

/*
 * The parameters the behaviour was trained with, learnt values not
 * filled in (-1 stays -1).  The struct is the behaviour's own: read it
 * until pm_behavior_free(b), never write or free it.
 */
const struct pm_params *pm_behavior_params(const struct pm_behavior *b);

/*
 * Start a live reactor on behaviour b.  If start is NULL the reactor
 * begins, at the first step, in the same pose relative to the main
 * character as in the first training sample; otherwise at *start, and
 * from a start farther off than the demonstrator ever was it eases in:
 * no faster than the demonstrator went, sped up or turned.
 */
enum pm_error pm_synth_new(struct pm_synth **out,
    const struct pm_behavior *b, const struct pm_pose *start);

/* Free a synthesiser; NULL is fine. */
void pm_synth_free(struct pm_synth *s);

/*
 * One time step: give the main character's pose now, get the reactor's
 * pose now.  The reactor's pose is generated from the history up to the
 * previous step (the paper's loop: new input is used from the next step
 * on).  info may be NULL.  Never allocates.
 *
 * A main pose with a NaN or infinite field (a lost tracker) is taken as
 * the main character's last pose, standing still (as 0,0 looking along
 * +x on the first step); nothing says so, and the reactor answers a
 * main character that stands.  The same holds for pm_synth_propose()
 * and pm_cast_step(); pm_synth_commit() keeps the reactor's last pose
 * for a pose that is not finite.
 */
void pm_synth_step(struct pm_synth *s, const struct pm_pose *main,
    struct pm_pose *reactor, struct pm_step_info *info);

/*
 * pm_synth_step() in two halves, for several reactors at once: propose
 * this step's pose, adjust it if need be (pm_crowd_separate()), then
 * commit the pose the reactor really took.  Exactly one commit follows
 * each propose, with no other call on s between.  Never allocate.
 */
void pm_synth_propose(struct pm_synth *s, const struct pm_pose *main,
    struct pm_pose *reactor, struct pm_step_info *info);
void pm_synth_commit(struct pm_synth *s, const struct pm_pose *reactor);

/*
 * Keeping a crowd of reactors from walking through each other.  A crowd
 * holds scratch for up to capacity poses, so separating never allocates.
 */
struct pm_crowd;

enum pm_error pm_crowd_new(struct pm_crowd **out, size_t capacity);
void pm_crowd_free(struct pm_crowd *c);

/*
 * Push apart, half each way, every two of the n poses (n <= capacity)
 * whose centres are closer than radius world units, round after round
 * until none are (at most 64 rounds).  Looks are untouched.
 * Deterministic; no allocation.
 */
void pm_crowd_separate(struct pm_crowd *c, struct pm_pose *poses, size_t n,
    double radius);

/*
 * The same on a w x h stage (from 0,0): each round also puts back on the
 * stage whoever a push took off it, so two pressed against a wall or
 * into a corner end radius apart there too (separating first and
 * keeping on the stage after could bring them together again).
 */
void pm_crowd_separate_on_stage(struct pm_crowd *c, struct pm_pose *poses,
    size_t n, double radius, double w, double h);

/*
 * Keep the n poses on a w x h stage (from 0,0): a reactor's demonstration
 * never showed it walls, so the caller puts them in, between propose and
 * commit.  Looks are untouched.
 */
void pm_keep_on_stage(struct pm_pose *poses, size_t n, double w, double h);

/*
 * A cast: up to capacity reactors, each with its own behaviour, answering
 * one main character on a w x h stage and kept spacing world units apart.
 * One call steps them all; a program with several reactors needs nothing
 * else from the engine while it runs.
 *
 *	pm_cast_new(&c, 3, stage_w, stage_h, 3.0);
 *	pm_cast_add(c, b1, NULL); pm_cast_add(c, b2, NULL); ...
 *	for each tick:
 *		pm_cast_step(c, main_pose, poses, infos);
 *	pm_cast_free(c);
 *
 * The cast owns its synthesisers, not the behaviours: free the cast
 * before them.
 */
struct pm_cast;

/*
 * An empty cast with room for capacity reactors (allocates).  PM_OK, or
 * PM_ERR_PARAM (stage not above 0, spacing below 0) or PM_ERR_NOMEM with
 * *out NULL.
 */
enum pm_error pm_cast_new(struct pm_cast **out, size_t capacity, double w,
    double h, double spacing);

/* Free a cast and its synthesisers; NULL is fine. */
void pm_cast_free(struct pm_cast *c);

/*
 * Add a reactor playing behaviour b, starting as pm_synth_new() says
 * (start may be NULL).  It is reactor number pm_cast_size() before the
 * call.  PM_OK, PM_ERR_PARAM if the cast is full, or pm_synth_new()'s
 * error (the cast is then unchanged).  Allocates.
 */
enum pm_error pm_cast_add(struct pm_cast *c, const struct pm_behavior *b,
    const struct pm_pose *start);

/* How many reactors the cast has. */
size_t pm_cast_size(const struct pm_cast *c);

/*
 * Start every reactor afresh, as when it was added (allocates).  PM_OK,
 * or PM_ERR_NOMEM: the reactors not yet restarted go on as they were.
 */
enum pm_error pm_cast_restart(struct pm_cast *c);

/*
 * One tick: every reactor proposes its answer to main, the crowd is
 * pushed apart on the stage (pm_crowd_separate_on_stage(); with one
 * reactor that is pm_keep_on_stage()), every reactor commits where it
 * ended.  poses receives pm_cast_size() poses in the order added; info,
 * if not NULL, as many step infos.  Deterministic; never allocates.
 */
void pm_cast_step(struct pm_cast *c, const struct pm_pose *main,
    struct pm_pose *poses, struct pm_step_info *info);

/*
 * Tuning a behaviour by its own demonstration.  pm_tune() holds out
 * blocks of the n paired poses (as pm_behavior_new_masked() takes them;
 * skip may be NULL), synthesises each from a behaviour trained on the
 * rest, driven by the block's main path, and scores how far the
 * synthesis is from what the demonstrator did there: distribution
 * distances of distance, bearing, facing, speed and orbit, each over the
 * demonstrator's spread, plus the log of the path jerk ratio where the
 * synthesis is jerkier than the demonstrator and of the look jitter
 * ratio where its look shakes more (lower is closer; 0 would
 * be the demonstrator itself).  Starting from *p, it
 * walks the parameters pm_tune_param() names that p->policy uses (the
 * matching's with 0, the policy's with 1), one grid step at a time,
 * keeping what lowers the score (with policy 1, not a step that makes
 * the held-out path more than a tenth jerkier), and writes the chosen
 * values into *p (its other fields are left as they were).  At most max_trials
 * parameter sets are tried, the starting one included, and each costs at
 * most a fixed number of held-out steps times training rows, so a long
 * take (over about 4 minutes) holds out samples of itself: a trial
 * takes about 0.07 s for a 60 s take, 1.5 s for an hour-long one.
 * Deterministic; allocates; no I/O.
 *
 * PM_OK; PM_ERR_PARAM (p out of range, max_trials < 1), PM_ERR_VALUE (a
 * pose not finite), PM_ERR_SHORT (under PM_TUNE_MIN_S, or nothing trains
 * on what is left), PM_ERR_NOMEM.  On failure *p is unchanged.
 */
struct pm_tune_report {
	double base_score;	/* held-out score of the starting *p */
	double score;		/* of the chosen parameters */
	int trials;		/* parameter sets tried, the start included */
	long steps;		/* held-out steps synthesised in all */
};

#define PM_TUNE_TRIALS	25	/* a budget that suits most takes */
/* s: the shortest take pm_tune() tunes: four held-out blocks of 4 s. */
#define PM_TUNE_MIN_S	16.0

enum pm_error pm_tune(const struct pm_pose *main,
    const struct pm_pose *reactor, const unsigned char *skip, size_t n,
    struct pm_params *p, int max_trials, struct pm_tune_report *rep);

/* The name of the i-th parameter pm_tune() may change; NULL past the end. */
const char *pm_tune_param(size_t i);

/* Wrap an angle to [-pi, pi): for a caller's own look directions. */
double pm_wrap(double a);

#ifdef __cplusplus
}
#endif

#endif
