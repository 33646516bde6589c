/* SPDX-License-Identifier: ISC */
/*
 * puppeteer.h - scripted puppeteers: deterministic, rule-based
 * demonstrators for tests and for making bundled behaviours.
 *
 * A scripted puppeteer stands in for the human of a demonstration: path_*()
 * make the main character's path, puppeteer_react() plays a reactor against
 * it the way a person with a puck would (late, with limited speed and
 * acceleration, a little shaky), and relation_measure() says how the two
 * moved in relation, so a test can check that a synthesised reaction kept
 * the demonstrated relation.
 *
 * Typical use:
 *
 *	path_wander(main, n, 40, 100, 60, seed);
 *	puppeteer_react(PUP_FOLLOWER, main, n, 40, NULL, seed + 1, reactor);
 *	relation_measure(main, reactor, 40, n, 40, &st);
 *
 * World as in engine/puppetmaster.h: x right, y up, directions in radians
 * counter-clockwise from +x, positions in world units, one pose per sample
 * at `rate` samples per second.  Everything is a pure function of its
 * arguments (and the seed): no globals, no rand(), no allocation.
 */
#ifndef PUPPETEER_H
#define PUPPETEER_H

#include <stddef.h>
#include <stdint.h>

#include "engine/puppetmaster.h"

/* The default stage, world units; puppeteer_react() keeps inside it. */
#define PUP_STAGE_W	100.0
#define PUP_STAGE_H	60.0

/*
 * A small deterministic random generator (splitmix64).  Seed it with
 * pup_rng_init(); any seed, 0 included, is fine.  Copying the struct
 * copies the stream.
 */
struct pup_rng {
	uint64_t state;
	double spare;		/* second Box-Muller value, if has_spare */
	int has_spare;
};

/* Start a stream from seed. */
void pup_rng_init(struct pup_rng *r, uint64_t seed);

/* The next 64 random bits. */
uint64_t pup_rng_next(struct pup_rng *r);

/* Uniform in [0, 1), 53 bits of resolution. */
double pup_rng_uniform(struct pup_rng *r);

/* Uniform in [lo, hi). */
double pup_rng_range(struct pup_rng *r, double lo, double hi);

/* Standard normal (mean 0, sd 1), by Box-Muller. */
double pup_rng_gauss(struct pup_rng *r);

/*
 * Main-character paths.  Each writes n poses sampled at rate Hz into out.
 */

/*
 * A person wandering about a stage_w x stage_h stage: smooth heading
 * changes, walking speed varying between a stroll and about 25 units/s,
 * pauses of 0.5 to 2 s (glancing around while standing), turning away
 * from the walls.  The look direction is the heading, give or take a
 * glance.  Stays inside the stage; different seeds give clearly
 * different paths.
 */
void path_wander(struct pm_pose *out, size_t n, double rate,
    double stage_w, double stage_h, uint64_t seed);

/*
 * A figure eight (lemniscate of Gerono) around the stage centre, 70% of
 * the stage wide and 60% high, one loop every period seconds, looking
 * along the path.  Starts at the centre heading up and right.
 */
void path_figure_eight(struct pm_pose *out, size_t n, double rate,
    double stage_w, double stage_h, double period);

/*
 * A straight line from (x0, y0) in direction dir at speed units/s,
 * looking along it.  speed 0 stands still.  Nothing keeps it on a stage.
 */
void path_line(struct pm_pose *out, size_t n, double rate, double x0,
    double y0, double dir, double speed);

/*
 * The main character of path out (n poses) stands still for rows poses
 * from pose at on, where it was at pose at; the rest of the path comes
 * after, as late, and the end falls off.
 */
void path_stand(struct pm_pose *out, size_t n, size_t at, size_t rows);

/*
 * Number of poses in p[0 .. n) that are not finite or lie outside the
 * stage [0, stage_w] x [0, stage_h]; 0 means all are fine.
 */
size_t path_count_outside(const struct pm_pose *p, size_t n, double stage_w,
    double stage_h);

/*
 * Scripted reactors.
 */
enum puppeteer_kind {
	PUP_FOLLOWER,	/* about 8 units behind the main character's look,
			   looking at it; stops behind it when it stops */
	PUP_AVOIDER,	/* keeps at least about 25 units away: backs off
			   or flees when approached, idles when far */
	PUP_CIRCLER,	/* orbits the main character at about 12 units,
			   counter-clockwise, facing where it goes */
	PUP_LOVER,	/* keeps close, about 4.5 units, facing it; circles
			   slowly round it while it stands and follows
			   eagerly when it walks away */
	PUP_BULLY,	/* charges into its face (about 2.5 units in front
			   of its look), stands there glaring, backs off a
			   little and charges again: blocks its way */
	PUP_FRIEND,	/* "playful friend": bounces about it at 8-15 units
			   in quick zigzags and hops, now and then runs
			   ahead of it and comes back */
	PUP_AFRAID,	/* keeps beyond about 30 units, flees fast when
			   looked at or nearer than about 20, trembles when
			   cornered, and never takes its eyes off it, even
			   running (the avoider turns and runs) */
	PUP_KIND_COUNT
};

/*
 * Another hand at the puppets: the same kinds played by someone with
 * other habits, to measure on puppeteers no default was chosen on.
 * Style 0 is the one every test uses; 1 is a slow, wide hand (reacts
 * later, turns and speeds up less, trembles more, keeps further off and
 * moves slower); 2 a quick, close one.  Lasts until changed; -1 if there
 * is no such style.
 */
int puppeteer_set_style(int style);

/*
 * The hand's tremor times scale (0 to 10; 1 as the style has it, 0 none):
 * a smooth demonstrator, so that jerk is judged where the puppeteer's
 * shaking is not in the denominator.  The random stream is drawn the
 * same whatever the scale, so the puppeteer moves as before beneath it.
 * Lasts until changed; -1 if scale is out of range.
 */
int puppeteer_set_tremor(double scale);

/*
 * The kind's lower-case name ("follower", "avoider", "circler", "lover",
 * "bully", "friend", "afraid"); "?" if out of range.
 */
const char *puppeteer_name(enum puppeteer_kind k);

/* Find a kind by name; 0 and *out set, or -1 if there is none. */
int puppeteer_from_name(const char *name, enum puppeteer_kind *out);

/*
 * Play reactor kind k against the n main poses in main (sampled at rate
 * Hz) on the default stage, writing n reactor poses.  reactor[0] is
 * *start, or if start is NULL a pose that suits the kind (behind the main
 * character for the follower, well away for the avoider and the afraid,
 * on the orbit for the circler, some way off for the lover and the bully
 * to come closer, at its side for the friend).
 *
 * The puppeteer is causal and human-like: a reaction time of 150-250 ms
 * (so step i sees main[0 .. i - latency] only), speed at most 30 units/s,
 * acceleration and turn rate limited, and a small tremor on position and
 * look.  The seed chooses the latency, the tremor and any idling; the
 * same arguments give the same poses.  The reactor stays on the stage
 * (sliding along walls) even where main leaves it.
 */
void puppeteer_react(enum puppeteer_kind k, const struct pm_pose *main,
    size_t n, double rate, const struct pm_pose *start, uint64_t seed,
    struct pm_pose *reactor);

/* Same on a stage_w x stage_h stage. */
void puppeteer_react_stage(enum puppeteer_kind k, const struct pm_pose *main,
    size_t n, double rate, double stage_w, double stage_h,
    const struct pm_pose *start, uint64_t seed, struct pm_pose *reactor);

/*
 * A scripted demonstration and a new main path, as the engine's tests
 * use them: the main character wanders nt steps on a 100 x 60 stage
 * (path seed seeds[0]), the puppeteer reacts (seeds[1]), and the main
 * character wanders a new path of ni steps (seeds[2]).  NULL when out of
 * memory; free with pup_demo_free().
 */
struct pup_demo {
	size_t nt, ni;
	struct pm_pose *tm, *tr;	/* the demonstration: main, reactor */
	struct pm_pose *im;		/* the new main path */
};

struct pup_demo *pup_demo_new(enum puppeteer_kind kind, size_t nt,
    size_t ni, double rate, const uint64_t seeds[3]);
void pup_demo_free(struct pup_demo *d);

/*
 * How a reactor R moved in relation to a main character M.  Below, for
 * one sample, d = |R - M|; f and l are R's position in M's frame, forward
 * along M's look and to its left; v_R and v_M are backward-difference
 * velocities (units/s; the first sample uses the forward difference);
 * "x" is the 2D cross product a.x * b.y - a.y * b.x.  Means are over the
 * measured samples unless said otherwise.
 */
struct relation_stats {
	size_t n;		/* samples measured */
	double mean_dist;	/* mean of d */
	double sd_dist;		/* population sd of d */
	double min_dist;	/* smallest d */
	double max_dist;	/* largest d */
	double mean_forward;	/* mean of f = (R - M) . (cos M.dir, sin M.dir) */
	double mean_left;	/* mean of l = (R - M) . (-sin M.dir, cos M.dir) */
	double behind;		/* fraction of samples with f < 0 */
	double facing_main;	/* mean of cos(R.dir - atan2(M - R)), over
				   samples with d > 0.5: 1 = looks at M */
	double facing_motion;	/* mean of cos(R.dir - atan2(v_R)), over
				   samples with |v_R| > 2: 1 = looks where
				   it goes; 0 if there are none */
	double ccw;		/* fraction of samples with
				   (R - M) x (v_R - v_M) > 0: orbiting
				   counter-clockwise */
	double orbit_rate;	/* mean of (R - M) x (v_R - v_M) / d^2, over
				   samples with d > 0.5: angular speed of R
				   around M, rad/s, + = counter-clockwise */
	double mean_speed;	/* mean of |v_R| */
	double main_speed;	/* mean of |v_M| */
};

/*
 * Measure samples from .. n-1 of the paired poses main[0 .. n) and
 * reactor[0 .. n) (skip the first `from` to ignore a start-up), sampled at
 * rate Hz.  If from >= n, *out is all zero.
 */
void relation_measure(const struct pm_pose *main,
    const struct pm_pose *reactor, size_t from, size_t n, double rate,
    struct relation_stats *out);

#endif
