/* SPDX-License-Identifier: ISC */
/*
 * internal.h - what the engine's files share; not part of the public API
 * (tests include it to check the pieces one by one).
 */
#ifndef PUPPET_INTERNAL_H
#define PUPPET_INTERNAL_H

#include "puppetmaster.h"

#define PM_PI		3.14159265358979323846
#define PM_TWO_PI	6.28318530717958647692

/*
 * The features of one time step of a pair (section 4.2).  Speeds are in
 * world units per step; angles in radians, wrapped.
 */
struct pm_frame {
	double speed_main, speed_reactor;	/* velocity magnitudes */
	double mdir_main, mdir_reactor;		/* absolute movement direction */
	double rel_fwd, rel_left;		/* reactor in the main's frame */
	double rel_look;			/* reactor look - main look */
	double norm_look_main, norm_look_reactor; /* look - movement dir */
	double ddir_main, ddir_reactor;		/* change of movement dir */
	double frame_main;			/* the main's frame direction */
};

/*
 * One entity's memory between steps: where it was and which way it last
 * moved (an entity that stands still keeps its last movement direction).
 */
struct pm_track {
	int started;
	double x, y, mdir;
	/*
	 * The body's frame (params.body_frame): the step smoothed with
	 * frame_keep of the last each step, and its direction; with
	 * frame_keep 0 (as a zeroed track is) the frame is the look.
	 */
	double frame_keep, svx, svy, fdir;
};

/* Advance tr with pose p and return its speed, direction and change. */
void pm_track_step(struct pm_track *tr, const struct pm_pose *p,
    double still_step, double *speed, double *mdir, double *ddir);

/* The frame of a main character tracked by tm, now at pose p. */
double pm_track_frame(const struct pm_track *tm, const struct pm_pose *p);

/* Features of a pair at one step, advancing both tracks. */
void pm_frame_compute(struct pm_frame *f, const struct pm_pose *main,
    const struct pm_pose *reactor, struct pm_track *tm, struct pm_track *tr,
    double still_step);

/*
 * The two feature sets the metrics compare, each PM_DIMS values per step.
 * Situation: relative position (2, drawn in by near_scale, below),
 * relative look, speed of main and of reactor.  Coherence: reactor's
 * normalised look and change of direction, relative position (2),
 * reactor speed.
 */
#define PM_DIMS 5
/*
 * params.near_scale: a relative offset at distance d is matched as one
 * at d * s / (s + d), so that near the main character a unit counts for
 * more than far off.  s = 0: unchanged.
 */
void pm_situation_vector(const struct pm_frame *f, double near_scale,
    float v[PM_DIMS]);

/*
 * Place target (tx, ty) on reactor r's side of main m (side_scale), gone
 * on round m by the same share of progress, the target row's own step
 * round its main character (0 for a row held).
 */
void pm_keep_side(double scale, const struct pm_pose *m,
    const struct pm_pose *r, double progress, double *tx, double *ty);

void pm_coherence_vector(const struct pm_frame *f, float v[PM_DIMS]);

/* Which of the PM_DIMS are angles (compared as wrapped differences). */
extern const int pm_situation_angle[PM_DIMS];
extern const int pm_coherence_angle[PM_DIMS];

/* Wrapped difference of two angles stored as floats. */
static inline float
pm_wrapf(float d)
{
	/* Stored angles lie in [-pi, pi), so one correction is enough. */
	if (d >= (float)PM_PI)
		d -= (float)PM_TWO_PI;
	else if (d < -(float)PM_PI)
		d += (float)PM_TWO_PI;
	return d;
}

/*
 * Copy the caller's p into the library's full struct, with defaults for
 * the fields beyond p->size; -1 if p->size is wrong.
 */
int pm_params_import(struct pm_params *out, const struct pm_params *p);

/*
 * The units params.units -1 learns from a demonstration's main character
 * (rows skip marks left out); scratch holds n doubles.
 */
double pm_learn_units(const struct pm_pose *main, const unsigned char *skip,
    size_t n, double rate, double *scratch);

/* Pose p with its position times f (the behaviour's units, in or out). */
static inline struct pm_pose
pm_pose_scaled(const struct pm_pose *p, double f)
{
	struct pm_pose q = { f * p->x, f * p->y, p->dir };

	return q;
}

/*
 * policy.c: the reaction learnt as a policy (params.policy).  Per
 * training row, PM_POLICY_FEATS state features, already over their
 * spread (scale), and the action: the next step in the frame from the
 * reactor to the main character, and the looks generation may use.
 */
#define PM_POLICY_FEATS	12
enum {
	PM_POLICY_ALONG,	/* the step towards the main, units */
	PM_POLICY_LEFT,		/* and to its left */
	PM_POLICY_BEAR,		/* the next look less the way to the main */
	PM_POLICY_NLOOK,	/* ... less its own heading */
	PM_POLICY_RLOOK,	/* ... less the main's look */
	PM_POLICY_DIST,		/* the row's distance to the main */
	PM_POLICY_TEX,		/* the next look less its moving average */
	PM_POLICY_GAIN_AA,	/* the step's answer to the main's velocity: */
	PM_POLICY_GAIN_AL,	/* along from along, along from left, */
	PM_POLICY_GAIN_LA,	/* left from along, */
	PM_POLICY_GAIN_LL,	/* left from left */
	PM_POLICY_OK,		/* 1 if the row can be chosen */
	PM_POLICY_ACTS
};
struct pm_policy {
	size_t rows;
	int span;			/* rows the velocities are taken over */
	float scale[PM_POLICY_FEATS];	/* 1 / spread of each feature */
	float *feat;			/* rows x PM_POLICY_FEATS */
	float *act;			/* rows x PM_POLICY_ACTS */
};

/* What a live reactor keeps for it: the last poses, the last source. */
struct pm_policy_live {
	long cap, count;
	struct pm_pose *m, *r;		/* rings of cap poses */
	long src;			/* row played last, -1 none */
	double lx, ly;			/* the look (its offset), eased */
	double be, bv;			/* the bearing, filtered, and its turn */
	double tex, tex_keep;		/* the look's texture, played on */
	double ox, oy;			/* the step's offset, fading */
	double next_ox, next_oy;	/* this step's, until committed */
	double cx, cy;			/* the answer to the main's velocity */
	double next_cx, next_cy;	/* this step's, eased, until committed */
	double sw, sh;			/* the live stage, behaviour units */
};

struct pm_behavior;
int pm_policy_build(struct pm_behavior *b, const struct pm_pose *main,
    const struct pm_pose *reactor, const unsigned char *skip);
void pm_policy_free(struct pm_policy *t);
int pm_policy_live_init(struct pm_policy_live *l,
    const struct pm_behavior *b);
void pm_policy_live_free(struct pm_policy_live *l);
/*
 * The reactor's pose this step, main m now and reactor r as committed
 * last; *src gets the training row played.  Nothing is kept until
 * pm_policy_commit() with the poses the step ended at.
 */
struct pm_pose pm_policy_propose(struct pm_policy_live *l,
    const struct pm_behavior *b, const struct pm_pose *m,
    const struct pm_pose *r, long *src);
void pm_policy_commit(struct pm_policy_live *l, const struct pm_pose *m,
    const struct pm_pose *r, long src);

/*
 * synth.c: the stage s plays on, w x h world units from (0, 0), for the
 * policy's walls (a cast's own; by default the training's).
 */
void pm_synth_set_stage(struct pm_synth *s, double w, double h);

struct pm_behavior {
	struct pm_params p;
	size_t n;			/* training rows */
	struct pm_pose main0, reactor0;	/* the first poses, for the start */

	/*
	 * Feature tables, one flat array per dimension so the search runs
	 * along contiguous memory: sit[d][i], coh[d][i].  Generation reads
	 * its targets' look and speed from them too (relative look and
	 * speed from sit, normalised look from coh), so a training row
	 * costs 10 floats here, one for the detail, one for the look
	 * relative to the way to the main character, two for the steps
	 * round it and of its frame (orbit, turn) and two for the target's
	 * place (react_fwd, react_left): 64 bytes.
	 */
	float *sit[PM_DIMS], *coh[PM_DIMS];
	float w_sit[PM_DIMS], w_coh[PM_DIMS];	/* weight / spread^2 */
	int drift_rows;			/* PM_DRIFT_SPAN in rows, at least 1 */
	float *detail;			/* high-pass movement direction */
	float *bear_look;		/* look relative to the way to main */
	float *orbit;			/* the reactor's step round the main
					   character, rad, in the world: its
					   bearing from it, row i-1 to i */
	float *turn;			/* the main character's frame's turn,
					   rad, row i-1 to i */
	unsigned *skipped;		/* rows skipped before row i (n + 1
					   counts), or NULL if none are */
	double still_step;		/* params.still_speed per step */
	int look_mode;			/* params.look_mode, AUTO resolved */
	double turn_step;		/* look turn limit per step */
	double ease_top, ease_acc;	/* the reactor's top step and top
					   change of step between rows */
	double ease_far;		/* its farthest from the main
					   character: a start beyond eases in */
	double look_ease;		/* share of the way the look turns in
					   a step (params.look_lag), 1 = all */
	double blend_keep;		/* share of a jump's offset kept each
					   step (params.blend_halflife) */
	long min_rows, near_rows;	/* params.min_stretch, near_jump */
	long ahead_rows;		/* params.jump_ahead */
	double catch_step;		/* params.catch_up per step */
	double frame_keep;		/* see struct pm_track */
	double frame_follow;		/* params.frame_follow, learnt if -1 */
	double units;			/* params.units, learnt if -1: the
					   world is divided by it on the way
					   in, multiplied on the way out */
	int stand_hold;			/* hold while the main stands: the
					   demonstrator stood then too */
	long longest_stand;		/* rows: the main's longest stand */
	double response;		/* s: the demonstrator's, -1 unknown
					   or not learnt (reaction set) */
	long react_rows;		/* params.reaction, learnt if -1 */
	float *react_fwd, *react_left;	/* the reactor relative to the main
					   character react_rows before, in
					   its frame then: the targets */
	struct pm_policy pol;		/* params.policy 1 only */
};

/*
 * reaction.c: how soon the demonstrator x answered m's approach, s, or -1
 * if the demonstration is too short or it never did; the reaction in
 * rows params p ask for with that response; b's targets, react_rows after
 * the main character's poses m and frames frame they are placed on.
 */
double pm_learn_response(const struct pm_pose *m, const struct pm_pose *x,
    const unsigned char *skip, size_t n, double rate);
long pm_reaction_rows(const struct pm_params *p, double response_s);
void pm_reaction_offsets(struct pm_behavior *b, const struct pm_pose *m,
    const struct pm_pose *x, const unsigned char *skip,
    const double *frame);

/* Where generation finds a target row's features. */
#define PM_SIT_FWD	0
#define PM_SIT_LEFT	1
#define PM_SIT_LOOK	2
#define PM_SIT_SPEED_M	3
#define PM_SIT_SPEED_R	4
#define PM_COH_NLOOK	0

/*
 * Whether the window of len rows ending at row j, and its target j + 1,
 * hold no skipped row.
 */
static inline int
pm_window_ok(const struct pm_behavior *b, long j, int len)
{
	return b->skipped == NULL ||
	    b->skipped[j + 2] == b->skipped[j + 1 - len];
}

/* Spread of a feature column: standard deviation, circular for angles. */
double pm_spread(const double *x, size_t n, int angle);


/*
 * The live history a synthesiser keeps: the feature vectors of the last
 * `cap` steps in a ring, and for each the training row it was generated
 * from (-1 for the start pose).
 */
struct pm_history {
	int cap;
	long count;			/* steps pushed so far */
	float (*sit)[PM_DIMS];
	float (*coh)[PM_DIMS];
	long *src;
};

/* Ring slot of the step `lag` steps back from the newest (lag < count). */
static inline int
pm_history_slot(const struct pm_history *h, int lag)
{
	return (int)((h->count - 1 - lag) % h->cap);
}

/*
 * Situation similarity (section 4.3): compare the last len steps of the
 * history with every training window of len rows and return the row that
 * ends the best window; *best gets its mean distance per step.
 *
 * The plain search sums every window afresh each step: rows x len x
 * features.  The incremental one carries each window's sum from the step
 * before along its diagonal, adding the newest pair and dropping the one
 * that left the window: rows x features, the pair dropped read back from
 * the step it was added (or computed again, rows x features x 2, where
 * keeping pairs would cost too much memory).  It keeps its sums in a
 * struct pm_situation, which must see every step's history exactly once.
 */
long pm_match_situation_plain(const struct pm_behavior *b,
    const struct pm_history *h, int len, float *acc, double *best);

struct pm_situation {
	double *sum[2];		/* window sums by end row, this step and last */
	float *now;		/* the newest pair's distance by row */
	/*
	 * Or, if kept: the last window + 1 steps' newest-pair distances
	 * (params.window), rows floats a step, so the pair that leaves the
	 * window is read back rather than computed again (now points into
	 * them).
	 */
	float *pairs;
	long steps;		/* history frames taken in */
};

/*
 * Most floats of kept pairs a reactor holds, 4 MB (a 10 min take at 40 Hz
 * with the default window fits): a longer take's pairs are computed
 * again, as they all were up to 0.4.0, so that a crowd on hour-long
 * takes does not hold 24 MB a reactor.
 */
#define PM_PAIRS_MAX	((size_t)1 << 20)

/*
 * Sums for a search of rows training rows with windows of window steps;
 * keep_pairs 1 keeps the pairs (window + 1) x rows floats, 0 does not.
 */
int pm_situation_init(struct pm_situation *st, size_t rows, int window,
    int keep_pairs);
void pm_situation_free(struct pm_situation *st);
long pm_match_situation(const struct pm_behavior *b,
    const struct pm_history *h, int len, struct pm_situation *st,
    double *best);

/*
 * Generated-path coherency: compare the last len steps with the training
 * windows that continue the regions recent steps were generated from.
 * Returns the row ending the best such window, or -1 if there is none.
 * The plain version sums each candidate window afresh; the cached one
 * carries the sums of last step's candidates on (a continued region is
 * the same diagonal as before), so only a new region costs a full window.
 */
struct pm_coherence_entry {
	long diag;		/* training row minus live step */
	long step;		/* live step the sum is for */
	int len;		/* pairs in it */
	double sum;
};

struct pm_coherence {
	struct pm_coherence_entry *e, *next;	/* this step's, the next */
	int n;
	long *cand;		/* candidates, room for the window */
};

int pm_coherence_init(struct pm_coherence *co, int window);
void pm_coherence_free(struct pm_coherence *co);
long pm_match_coherence(const struct pm_behavior *b,
    const struct pm_history *h, int len, struct pm_coherence *co,
    int plain, double *best);

/*
 * Window means of one row, summed afresh in doubles so that either search
 * gets the same figure: the situation's as its search weighs it (the
 * newest step counting w_present windows more), the coherence's.
 */
double pm_situation_score(const struct pm_behavior *b,
    const struct pm_history *h, int len, long row);
/*
 * How far the history's last span steps are from the rows ending at row,
 * as the situation measures it, without the newest step's extra
 * (params.drift_share).
 */
double pm_situation_recent(const struct pm_behavior *b,
    const struct pm_history *h, int span, long row);
double pm_coherence_score(const struct pm_behavior *b,
    const struct pm_history *h, int len, long row);

/*
 * Inertialization (transition.c): one value a step takes from its target
 * row (a component of the relative position, the speed, or the wanted
 * look, an angle), with the offset a jump left it from the old stretch's
 * value, decaying.
 */
struct pm_blend {
	double off;		/* old stretch's minus new, decaying */
	double last;		/* last step's value before blending */
};

/*
 * This step's value v, blended: at a jump (keep > 0 only) the offset
 * takes up the difference between last step's value and v, so the output
 * goes on as it went; then the offset is multiplied by keep.  The first
 * step must not be a jump.
 */
double pm_blend(struct pm_blend *bl, double v, int jump, double keep,
    int angle);

/*
 * The same for a speed, never below 0: a jump from a slower stretch
 * leaves a negative offset that can outlast the new stretch's speed, and
 * a speed below 0 would walk the reactor away from its target (at the
 * target, 0/0: a pose that is not a number).
 */
double pm_blend_speed(struct pm_blend *bl, double v, int jump, double keep);

/*
 * Where the stretch goes on from: given j, the row ending the window the
 * metrics chose (coherence if coherent), and c, the row ending the one
 * that continues the stretch (the last target; -1 at the start), the row
 * to use: c to play on, c - 1 to hold the last target, or j to jump.
 * run is how many steps the stretch has played.  See params.min_stretch,
 * near_jump and leave_cost.
 */
long pm_play_on(const struct pm_behavior *b, const struct pm_history *h,
    int len, long j, long c, long run, int coherent);

/*
 * Where a jump to target row g enters its stretch (params.jump_ahead):
 * g, or up to b->ahead_rows later the row whose target lies nearest
 * (fwd, left), the last step's target relative to the main character,
 * but not within near_rows of next, the row the old stretch went on to.
 */
long pm_jump_ahead(const struct pm_behavior *b, long g, long next,
    double fwd, double left);

/*
 * Multi-level Haar transform of n samples in place; n must be a multiple
 * of 2^levels.  After pm_haar_forward, x[0 .. n>>levels) holds the
 * averages and the rest the details of each level; pm_haar_inverse undoes
 * it exactly (up to rounding).
 */
void pm_haar_forward(double *x, size_t n, int levels, double *tmp);
void pm_haar_inverse(double *x, size_t n, int levels, double *tmp);

/*
 * The high-frequency part of x (n samples, any n): x minus its Haar
 * reconstruction with the detail of all `levels` levels removed.  The tail
 * that does not fill a block of 2^levels is padded with its last value.
 * tmp needs room for 2 * (n rounded up to 2^levels) doubles.
 */
void pm_haar_highpass(const double *x, size_t n, int levels, double *out,
    double *tmp);

#endif
