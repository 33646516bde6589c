/* SPDX-License-Identifier: ISC */
/*
 * puppeteer.c - scripted puppeteers: main-character paths, rule-based
 * reactors and the relation measurements that check them.
 *
 * A reactor is a point body with a velocity, steered each step by a rule
 * that wants a velocity and a look direction.  The body then gets there
 * as a hand with a puck would: limited acceleration, speed and turn rate,
 * and a little tremor on top.  The rule only sees the main character as
 * it was one reaction time ago.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "puppeteer.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * Random numbers.
 */

void
pup_rng_init(struct pup_rng *r, uint64_t seed)
{
	r->state = seed;
	r->spare = 0;
	r->has_spare = 0;
}

/* splitmix64 (Steele, Lea, Flood): passes BigCrush, any seed is fine. */
uint64_t
pup_rng_next(struct pup_rng *r)
{
	uint64_t z;

	r->state += 0x9e3779b97f4a7c15ULL;
	z = r->state;
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

double
pup_rng_uniform(struct pup_rng *r)
{
	/* The top 53 bits fill a double's mantissa exactly. */
	return (double)(pup_rng_next(r) >> 11) * 0x1.0p-53;
}

double
pup_rng_range(struct pup_rng *r, double lo, double hi)
{
	return lo + (hi - lo) * pup_rng_uniform(r);
}

double
pup_rng_gauss(struct pup_rng *r)
{
	double u, v, m;

	if (r->has_spare) {
		r->has_spare = 0;
		return r->spare;
	}
	/* 1 - uniform is in (0, 1], so the log is finite. */
	u = 1.0 - pup_rng_uniform(r);
	v = pup_rng_uniform(r);
	m = sqrt(-2.0 * log(u));
	r->spare = m * sin(2.0 * M_PI * v);
	r->has_spare = 1;
	return m * cos(2.0 * M_PI * v);
}

/*
 * Small helpers.
 */

static double
clamp(double v, double lo, double hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

/* Turn angle a towards b by at most step radians; the result is wrapped. */
static double
turn_towards(double a, double b, double step)
{
	double e;

	e = pm_wrap(b - a);
	return pm_wrap(a + clamp(e, -step, step));
}

/* Scale (x, y) down to length at most max. */
static void
limit(double *x, double *y, double max)
{
	double l;

	l = hypot(*x, *y);
	if (l > max && l > 0) {
		*x *= max / l;
		*y *= max / l;
	}
}

/*
 * A push away from the walls of a w x h stage for a point at (x, y): each
 * wall nearer than range adds its inward normal scaled by how far inside
 * the range the point is (0 at the range, 1 on the wall).
 */
static void
wall_push(double x, double y, double w, double h, double range, double *px,
    double *py)
{
	*px = 0;
	*py = 0;
	if (x < range)
		*px += (range - x) / range;
	if (w - x < range)
		*px -= (range - (w - x)) / range;
	if (y < range)
		*py += (range - y) / range;
	if (h - y < range)
		*py -= (range - (h - y)) / range;
}

/*
 * Paths.
 */

/* Wandering: the tunables, in seconds and world units. */
#define WANDER_SPEED_MIN	3.0	/* slowest stroll of a walking leg */
#define WANDER_SPEED_MAX	25.0	/* fastest walk */
#define WANDER_ACCEL		18.0	/* speeding up, units/s^2 */
#define WANDER_DECEL		30.0	/* slowing down: stopping is quicker */
#define WANDER_PAUSE_P		0.25	/* chance that the next leg is a pause */
#define WANDER_TURN_TAU		0.8	/* memory of the turn rate, s */
#define WANDER_TURN_SD		1.0	/* typical turn rate, rad/s */
#define WANDER_TURN_MAX		3.5	/* sharpest turn, rad/s */
#define WANDER_WALL_GAIN	3.0	/* how hard walls turn the walker */
#define WANDER_GLANCE_WALK	0.15	/* typical glance off the heading, rad */
#define WANDER_GLANCE_STAND	0.6	/* looking around while standing */
#define WANDER_LOOK_RATE	4.0	/* the head turns at most this fast */

void
path_wander(struct pm_pose *out, size_t n, double rate, double stage_w,
    double stage_h, uint64_t seed)
{
	struct pup_rng r;
	double dt, x, y, heading, look, speed, target, leg, turn, glance;
	double glance_t;
	double margin, range, px, py, want, steer, a, glance_sd;
	int pausing;
	size_t i;

	pup_rng_init(&r, seed);
	dt = 1.0 / rate;
	margin = 0.2 * fmin(stage_w, stage_h);
	x = pup_rng_range(&r, margin, stage_w - margin);
	y = pup_rng_range(&r, margin, stage_h - margin);
	heading = pup_rng_range(&r, -M_PI, M_PI);
	look = heading;
	speed = 0;
	target = pup_rng_range(&r, 8, 20);
	leg = pup_rng_range(&r, 1, 3);
	turn = 0;
	glance = 0;
	glance_t = 0;
	pausing = 0;

	for (i = 0; i < n; i++) {
		out[i].x = x;
		out[i].y = y;
		out[i].dir = look;

		/* A walk is a run of legs, each with its own pace. */
		leg -= dt;
		if (leg <= 0) {
			if (!pausing && pup_rng_uniform(&r) < WANDER_PAUSE_P) {
				pausing = 1;
				target = 0;
				leg = pup_rng_range(&r, 0.5, 2.0);
			} else {
				pausing = 0;
				target = pup_rng_range(&r, WANDER_SPEED_MIN,
				    WANDER_SPEED_MAX);
				leg = pup_rng_range(&r, 1.5, 5.0);
			}
		}
		if (speed < target)
			speed = fmin(target, speed + WANDER_ACCEL * dt);
		else
			speed = fmax(target, speed - WANDER_DECEL * dt);

		/*
		 * The turn rate drifts as an Ornstein-Uhlenbeck process, so
		 * the heading bends smoothly instead of jittering.
		 */
		a = exp(-dt / WANDER_TURN_TAU);
		turn = a * turn + WANDER_TURN_SD * sqrt(1 - a * a) *
		    pup_rng_gauss(&r);

		/*
		 * Walls push the wanted heading inwards; the faster the
		 * walk, the earlier the walker starts to turn.
		 */
		range = 6.0 + 0.6 * speed;
		wall_push(x, y, stage_w, stage_h, range, &px, &py);
		want = atan2(sin(heading) + 2 * py, cos(heading) + 2 * px);
		steer = WANDER_WALL_GAIN * pm_wrap(want - heading);
		heading = pm_wrap(heading + clamp(turn + steer,
		    -WANDER_TURN_MAX, WANDER_TURN_MAX) * dt);

		x += speed * cos(heading) * dt;
		y += speed * sin(heading) * dt;
		x = clamp(x, 0.5, stage_w - 0.5);
		y = clamp(y, 0.5, stage_h - 0.5);

		/*
		 * Glances: the eyes settle on one thing, then another; a
		 * little off the way ahead while walking, wider while
		 * standing.  The head turns there at a human pace.
		 */
		glance_t -= dt;
		if (glance_t <= 0) {
			glance_sd = speed < 1 ? WANDER_GLANCE_STAND :
			    WANDER_GLANCE_WALK;
			glance = clamp(glance_sd * pup_rng_gauss(&r), -1.2, 1.2);
			glance_t = pup_rng_range(&r, 0.4, 2.0);
		}
		look = turn_towards(look, heading + glance,
		    WANDER_LOOK_RATE * dt);
	}
}

void
path_figure_eight(struct pm_pose *out, size_t n, double rate, double stage_w,
    double stage_h, double period)
{
	double ax, ay, w, t, ph;
	size_t i;

	ax = 0.35 * stage_w;
	ay = 0.30 * stage_h;
	w = 2.0 * M_PI / period;
	for (i = 0; i < n; i++) {
		t = (double)i / rate;
		ph = w * t;
		out[i].x = 0.5 * stage_w + ax * sin(ph);
		out[i].y = 0.5 * stage_h + ay * sin(2 * ph);
		/* The look is the tangent, the derivative's direction. */
		out[i].dir = pm_wrap(atan2(2 * ay * cos(2 * ph),
		    ax * cos(ph)));
	}
}

void
path_line(struct pm_pose *out, size_t n, double rate, double x0, double y0,
    double dir, double speed)
{
	size_t i;
	double t;

	for (i = 0; i < n; i++) {
		t = (double)i / rate;
		out[i].x = x0 + speed * t * cos(dir);
		out[i].y = y0 + speed * t * sin(dir);
		out[i].dir = pm_wrap(dir);
	}
}

void
path_stand(struct pm_pose *out, size_t n, size_t at, size_t rows)
{
	/* From the end back, so every pose moved is still the old one. */
	for (size_t i = n; i-- > at + 1;)
		out[i] = i >= at + rows ? out[i - rows] : out[at];
}

size_t
path_count_outside(const struct pm_pose *p, size_t n, double stage_w,
    double stage_h)
{
	size_t i, bad;

	bad = 0;
	for (i = 0; i < n; i++) {
		if (!isfinite(p[i].x) || !isfinite(p[i].y) ||
		    !isfinite(p[i].dir) || p[i].x < 0 || p[i].x > stage_w ||
		    p[i].y < 0 || p[i].y > stage_h)
			bad++;
	}
	return bad;
}

/*
 * Reactors.
 */

static const char *const kind_names[PUP_KIND_COUNT] = {
	[PUP_FOLLOWER] = "follower",
	[PUP_AVOIDER] = "avoider",
	[PUP_CIRCLER] = "circler",
	[PUP_LOVER] = "lover",
	[PUP_BULLY] = "bully",
	[PUP_FRIEND] = "friend",
	[PUP_AFRAID] = "afraid",
};

const char *
puppeteer_name(enum puppeteer_kind k)
{
	if ((unsigned)k >= PUP_KIND_COUNT)
		return "?";
	return kind_names[k];
}

int
puppeteer_from_name(const char *name, enum puppeteer_kind *out)
{
	int k;

	for (k = 0; k < PUP_KIND_COUNT; k++) {
		if (strcmp(name, kind_names[k]) == 0) {
			*out = (enum puppeteer_kind)k;
			return 0;
		}
	}
	return -1;
}

/*
 * Whose hand plays the puppets (puppeteer_set_style()): scales of its
 * reaction time, of its acceleration and turning, of its tremor, of the
 * distances it keeps and of the speeds it moves at.
 */
struct pup_style {
	double lat, accel, tremor, dist, speed;
};
static const struct pup_style pup_styles[] = {
	{ 1, 1, 1, 1, 1 },
	{ 1.6, 0.6, 1.5, 1.2, 0.8 },	/* slow and wide */
	{ 0.7, 1.5, 0.7, 0.8, 1.2 },	/* quick and close */
};
static struct pup_style pup_style = { 1, 1, 1, 1, 1 };
/* puppeteer_set_tremor(): the tremor's scale over the style's. */
static double pup_tremor = 1;

int
puppeteer_set_style(int style)
{
	if (style < 0 ||
	    style >= (int)(sizeof pup_styles / sizeof pup_styles[0]))
		return -1;
	pup_style = pup_styles[style];
	return 0;
}

int
puppeteer_set_tremor(double scale)
{
	if (!(scale >= 0 && scale <= 10))
		return -1;
	pup_tremor = scale;
	return 0;
}

/* The hand: limits every puppeteer shares. */
#define HAND_LATENCY_MIN	(0.15 * pup_style.lat)	/* reaction time, s */
#define HAND_LATENCY_MAX	(0.25 * pup_style.lat)
#define HAND_SPEED_MAX		(30.0 * pup_style.speed)	/* units/s */
#define HAND_ACCEL_MAX		(60.0 * pup_style.accel)	/* units/s^2 */
/* look turn rate, rad/s */
#define HAND_TURN_MAX		(6.0 * pup_style.accel)
#define HAND_MOTION_WINDOW	0.2	/* s over which motion is judged */
/* sd of the tremor at rest, units */
#define HAND_TREMOR_REST	(0.01 * pup_style.tremor * pup_tremor)
/* more per unit/s of speed */
#define HAND_TREMOR_MOVE	(0.004 * pup_style.tremor * pup_tremor)
/* sd of the look tremor, rad */
#define HAND_TREMOR_LOOK	(0.015 * pup_style.tremor * pup_tremor)
#define HAND_TREMOR_TAU		0.1	/* tremor memory, s */
#define HAND_WALL_GAP		0.5	/* the body keeps this off the walls */

/* The behaviours' distances, world units. */
/* behind the main character */
#define FOLLOW_DIST		(8.0 * pup_style.dist)
#define KEEP_GAIN		4.0	/* 1/s: how fast an offset error closes */
#define KEEP_DEADBAND		1.5	/* near enough while the main stands */
#define KEEP_SETTLE		0.3	/* but walk this near before standing */
/* never closer than this, if it can */
#define PERSONAL_SPACE		(4.0 * pup_style.dist)
/* starts backing off inside this */
#define AVOID_NEAR		(28.0 * pup_style.dist)
/* and stops again outside this */
#define AVOID_CALM		(32.0 * pup_style.dist)
/* distance band over which it speeds up */
#define AVOID_PANIC		(14.0 * pup_style.dist)
#define AVOID_WALL_RANGE	10.0	/* walls felt within this */
#define AVOID_FAN		32	/* flight directions weighed */
#define AVOID_ROOM_WEIGHT	1.0	/* worth of a unit of room to the walls */
#define AVOID_TURN_COST		3.0	/* cost of turning right round, units */
#define CIRCLE_RADIUS		(12.0 * pup_style.dist)
/* tangential speed around the main */
#define CIRCLE_SPEED		(12.0 * pup_style.speed)
#define CIRCLE_GAIN		2.5	/* 1/s: radial error correction */
/* drifting while nothing happens */
#define IDLE_SPEED		(1.5 * pup_style.speed)
/* units/s^2 a hand plans to stop with */
#define HAND_BRAKE		(40.0 * pup_style.accel)
/* close by the main character */
#define LOVER_DIST		(4.5 * pup_style.dist)
#define LOVER_GAIN		5.0	/* 1/s: eager to close the distance */
/* units/s round a standing main */
#define LOVER_ORBIT		(1.5 * pup_style.speed)
#define LOVER_STAND		3.0	/* main speed it counts as standing */
/* in its face, in front of its look */
#define BULLY_NEAR		(2.5 * pup_style.dist)
/* backs off to between these */
#define BULLY_BACK_MIN		(6.0 * pup_style.dist)
#define BULLY_BACK_MAX		(9.0 * pup_style.dist)
/* backing off is slow */
#define BULLY_BACK_SPEED	(7.0 * pup_style.speed)
#define BULLY_GAIN		6.0	/* 1/s: a charge is all out */
/* bounces about between these */
#define FRIEND_DIST_MIN		(8.0 * pup_style.dist)
#define FRIEND_DIST_MAX		(15.0 * pup_style.dist)
#define FRIEND_AHEAD_P		0.3	/* chance a new goal is running ahead */
/* how far ahead it runs */
#define FRIEND_AHEAD		(22.0 * pup_style.dist)
#define FRIEND_GAIN		3.0	/* 1/s: to its goal */
/* its top speed */
#define FRIEND_SPEED		(24.0 * pup_style.speed)
/* sideways speed of a zigzag */
#define FRIEND_ZIG		(10.0 * pup_style.speed)
/* speed of a hop */
#define FRIEND_HOP		(14.0 * pup_style.speed)
/* withdraws until this far */
#define AFRAID_FAR		(32.0 * pup_style.dist)
/* flees in earnest inside this */
#define AFRAID_NEAR		(20.0 * pup_style.dist)
#define AFRAID_SEEN		0.45	/* rad: looked at within this angle */
/* ... and this distance */
#define AFRAID_SEEN_RANGE	(50.0 * pup_style.dist)
/* speed of withdrawing, units/s */
#define AFRAID_WITHDRAW		(7.0 * pup_style.speed)
/* running when looked at far off, and near (or flight's least) */
#define AFRAID_RUN_FAR		(16.0 * pup_style.speed)
#define AFRAID_RUN		(22.0 * pup_style.speed)
/* the avoider's least speed of flight */
#define AVOID_FLEE		(6.0 * pup_style.speed)
#define AFRAID_CORNER		8.0	/* walls this near make a corner */
#define AFRAID_TREMBLE		0.5	/* sd of its trembling look, rad */
#define STILL_SPEED		1.0	/* the main "stands" below this */

/* The main character as the reactor perceives it. */
struct percept {
	double x, y, dir;	/* where it was one reaction time ago */
	double vx, vy, speed;	/* its velocity then */
	double heading;		/* its movement direction then, or the last
				   one seen if it stands */
	double px, py;		/* where the reactor guesses it is now */
	double dir_rate;	/* how fast its look turned then, rad/s */
};

/* One running puppeteer. */
struct puppeteer {
	enum puppeteer_kind kind;
	double rate, dt, w, h;
	struct pup_rng rng;
	size_t lag;		/* reaction time in samples */
	double lead;		/* s the reactor extrapolates ahead */

	double x, y, vx, vy, look;	/* the body */
	double tx, ty, tlook;		/* its tremor */
	int fleeing;			/* the avoider is backing off */
	double idle_dir;		/* the avoider's drift heading */
	double heading;			/* main's last seen heading */
	int settled;			/* standing at its place */
	int phase;			/* the bully's and friend's mode */
	double phase_t;			/* s left in the phase */
	double goal_a, goal_r;		/* the friend's place, main's frame */
	double goal_f;			/* the bully's back-off distance */
	double zig, zig_t;		/* the friend's zigzag: side, s left */
	double hop_x, hop_y, hop_t;	/* the friend's hop: velocity, s left */
	double hop_next;		/* s to the friend's next hop */
	double orbit;			/* the lover's way round: +1 ccw, -1 cw */
	int standing;			/* the lover saw main stand */
};

/* The bully's phases. */
enum { BULLY_CHARGE, BULLY_GLARE, BULLY_RETREAT };

/* The friend's phases. */
enum { FRIEND_ABOUT, FRIEND_AHEAD_RUN };

/* Mean velocity of path m from sample a to b > a, units/s. */
static void
mean_velocity(const struct pm_pose *m, size_t a, size_t b, double rate,
    double *vx, double *vy)
{
	*vx = (m[b].x - m[a].x) * rate / (double)(b - a);
	*vy = (m[b].y - m[a].y) * rate / (double)(b - a);
}

/*
 * What the puppeteer sees of main at step i: main[i - lag] and before.
 * Motion is judged over a window, as the eye does, and the frame that
 * "behind" and "in front" refer to is the way the main character walks:
 * people follow a body, not a glance, and a standing body keeps its
 * last heading.
 */
static void
perceive(struct puppeteer *p, const struct pm_pose *main, size_t i,
    struct percept *m)
{
	size_t j, win;

	j = i > p->lag ? i - p->lag : 0;
	win = (size_t)lround(HAND_MOTION_WINDOW * p->rate);
	if (win < 1)
		win = 1;
	m->x = main[j].x;
	m->y = main[j].y;
	m->dir = main[j].dir;
	m->vx = m->vy = 0;
	m->dir_rate = 0;
	if (j >= win) {
		mean_velocity(main, j - win, j, p->rate, &m->vx, &m->vy);
		m->dir_rate = pm_wrap(main[j].dir - main[j - win].dir) *
		    p->rate / (double)win;
	}
	m->speed = hypot(m->vx, m->vy);
	if (m->speed > STILL_SPEED)
		p->heading = atan2(m->vy, m->vx);
	m->heading = p->heading;

	/*
	 * People anticipate: they act on where the other is by now, not
	 * where it was when they saw it.
	 */
	m->px = m->x + m->vx * p->lead;
	m->py = m->y + m->vy * p->lead;
}

/*
 * Keep a place at (fwd, left) in the main character's frame, looking at
 * it: the follower.
 */
static void
want_offset(struct puppeteer *p, const struct percept *m, double fwd,
    double left, double *wvx, double *wvy, double *wlook)
{
	double c, s, ex, ey, rx, ry, d, push;

	c = cos(m->heading);
	s = sin(m->heading);
	/* The error as it will be once this step's drift is made. */
	ex = m->px + fwd * c - left * s - (p->x + m->vx * p->dt);
	ey = m->py + fwd * s + left * c - (p->y + m->vy * p->dt);

	/*
	 * By a standing main character it walks right up to its place and
	 * then stands: a person does not shuffle for a small error.
	 */
	if (m->speed >= STILL_SPEED || hypot(ex, ey) > KEEP_DEADBAND)
		p->settled = 0;
	else if (hypot(ex, ey) < KEEP_SETTLE)
		p->settled = 1;
	if (p->settled) {
		*wvx = 0;
		*wvy = 0;
	} else {
		/*
		 * Drift with the main character and close the error.  A
		 * hand cannot follow the place as it swings round a
		 * turning main character, so it cuts the corner a little.
		 */
		*wvx = m->vx + KEEP_GAIN * ex;
		*wvy = m->vy + KEEP_GAIN * ey;
	}

	/*
	 * Too close (say the main character turned round and came back):
	 * step out of the way, and sideways so as to go round it.
	 */
	rx = p->x - m->px;
	ry = p->y - m->py;
	d = hypot(rx, ry);
	if (d < PERSONAL_SPACE) {
		if (d < 1e-6) {
			rx = -c;
			ry = -s;
			d = 1;
		}
		push = HAND_SPEED_MAX * (PERSONAL_SPACE - d) / PERSONAL_SPACE;
		*wvx += push * (rx - 0.5 * ry) / d;
		*wvy += push * (ry + 0.5 * rx) / d;
	}
	*wlook = d > 0.5 ? atan2(-ry, -rx) : p->look;
}

/*
 * How good fleeing in direction a at speed is: the least distance from
 * the main character over the next second, both moving on as they do,
 * the avoider stopped by the walls; plus a little for room to spare at
 * the end, since corners are traps.
 */
static double
escape_score(const struct puppeteer *p, const struct percept *m, double a,
    double speed)
{
	double t, qx, qy, least, room;
	int k;

	least = INFINITY;
	qx = p->x;
	qy = p->y;
	for (k = 1; k <= 4; k++) {
		t = 0.25 * k;
		qx = clamp(p->x + speed * t * cos(a), HAND_WALL_GAP,
		    p->w - HAND_WALL_GAP);
		qy = clamp(p->y + speed * t * sin(a), HAND_WALL_GAP,
		    p->h - HAND_WALL_GAP);
		least = fmin(least, hypot(qx - (m->px + m->vx * t),
		    qy - (m->py + m->vy * t)));
	}
	room = fmin(fmin(qx, p->w - qx), fmin(qy, p->h - qy));
	return least + AVOID_ROOM_WEIGHT * fmin(room, AVOID_WALL_RANGE);
}

/*
 * The avoider: back off when approached, drift when left alone.  To flee
 * it weighs a fan of directions (escape_score()), so a cornered avoider
 * slips out along a wall instead of pressing into it.
 */
static void
want_avoid(struct puppeteer *p, const struct percept *m, double *wvx,
    double *wvy, double *wlook)
{
	double dn, u, speed, wx, wy, a, best, score, going, best_a;
	int k;

	/* Someone coming at you feels nearer than they are. */
	dn = fmin(hypot(p->x - m->px, p->y - m->py),
	    hypot(p->x - (m->px + 0.5 * m->vx), p->y - (m->py + 0.5 * m->vy)));
	if (dn < AVOID_NEAR)
		p->fleeing = 1;
	else if (dn > AVOID_CALM)
		p->fleeing = 0;

	*wlook = atan2(m->py - p->y, m->px - p->x);
	if (p->fleeing) {
		u = clamp((AVOID_CALM - dn) / AVOID_PANIC, 0, 1);
		speed = AVOID_FLEE + (HAND_SPEED_MAX - AVOID_FLEE) * u;
		going = hypot(p->vx, p->vy) > 1 ? atan2(p->vy, p->vx) :
		    atan2(p->y - m->py, p->x - m->px);
		best = -INFINITY;
		best_a = going;
		for (k = 0; k < AVOID_FAN; k++) {
			a = 2.0 * M_PI * k / AVOID_FAN;
			/* Keep the way it goes unless another is better. */
			score = escape_score(p, m, a, speed) -
			    AVOID_TURN_COST * (1 - cos(a - going));
			if (score > best) {
				best = score;
				best_a = a;
			}
		}
		*wvx = speed * cos(best_a);
		*wvy = speed * sin(best_a);
		/* In a hurry it turns to run; otherwise it backs away. */
		if (u > 0.6)
			*wlook = best_a;
	} else {
		wall_push(p->x, p->y, p->w, p->h, AVOID_WALL_RANGE, &wx, &wy);
		p->idle_dir = pm_wrap(p->idle_dir + 0.8 * sqrt(p->dt) *
		    pup_rng_gauss(&p->rng));
		*wvx = IDLE_SPEED * cos(p->idle_dir) + 4.0 * wx;
		*wvy = IDLE_SPEED * sin(p->idle_dir) + 4.0 * wy;
	}
}

/* The circler: orbit counter-clockwise, looking where it goes. */
static void
want_circle(const struct puppeteer *p, const struct percept *m, double *wvx,
    double *wvy, double *wlook)
{
	double rx, ry, d, err, v;

	rx = p->x - m->px;
	ry = p->y - m->py;
	d = hypot(rx, ry);
	if (d < 1e-6) {
		rx = cos(m->dir - M_PI / 2);
		ry = sin(m->dir - M_PI / 2);
		d = 1;
	}
	rx /= d;
	ry /= d;
	err = clamp(CIRCLE_RADIUS - d, -CIRCLE_RADIUS, CIRCLE_RADIUS);
	/* Main's velocity, plus the tangent (-ry, rx), plus a radial fix. */
	*wvx = m->vx - CIRCLE_SPEED * ry + CIRCLE_GAIN * err * rx;
	*wvy = m->vy + CIRCLE_SPEED * rx + CIRCLE_GAIN * err * ry;
	v = hypot(p->vx, p->vy);
	*wlook = v > 2.0 ? atan2(p->vy, p->vx) : p->look;
}

/*
 * The most a hand closes a gap of e units at, so as to stop on the spot
 * rather than overshoot it.
 */
static double
brake_speed(double e)
{
	return sqrt(2.0 * HAND_BRAKE * fmax(e, 0));
}

/*
 * The lover: close by, looking at the main character.  Round a standing
 * main it circles slowly, one way or the other as the fancy takes it; a
 * main walking away it follows at once, a little faster than it goes.
 */
static void
want_lover(struct puppeteer *p, const struct percept *m, double *wvx,
    double *wvy, double *wlook)
{
	double rx, ry, d, err, t, away;

	rx = p->x - m->px;
	ry = p->y - m->py;
	d = hypot(rx, ry);
	if (d < 1e-6) {
		rx = -cos(m->heading);
		ry = -sin(m->heading);
		d = 1;
	}
	rx /= d;
	ry /= d;
	/* Main's velocity plus a radial fix towards its distance. */
	err = LOVER_DIST - d;
	t = LOVER_GAIN * err;
	if (t < 0)
		t = -fmin(-t, brake_speed(-err));
	*wvx = m->vx + t * rx;
	*wvy = m->vy + t * ry;
	if (m->speed < LOVER_STAND) {
		if (!p->standing) {
			p->standing = 1;
			p->orbit = pup_rng_uniform(&p->rng) < 0.5 ? -1 : 1;
		}
		/* Round it on the tangent, once near enough. */
		t = p->orbit * LOVER_ORBIT *
		    clamp(1 - fabs(err) / LOVER_DIST, 0, 1);
		*wvx -= t * ry;
		*wvy += t * rx;
	} else {
		p->standing = 0;
		/* Walking away from it: hurry after. */
		away = -(m->vx * rx + m->vy * ry);
		if (away > 0) {
			*wvx += 0.3 * m->vx;
			*wvy += 0.3 * m->vy;
		}
	}
	*wlook = atan2(-ry, -rx);
}

/*
 * The bully: charge at a place just in front of the main character's
 * look, glare there for a moment, back off a few steps still facing it,
 * and charge again.  Its place moves with the main character, so it
 * stays in the way.
 */
static void
want_bully(struct puppeteer *p, const struct percept *m, double *wvx,
    double *wvy, double *wlook)
{
	double c, s, f, gx, gy, ex, ey, ax, ay, g, rx, ry, d, push;

	/* Where it will be looking by now, turning on as it turns. */
	c = cos(m->dir + m->dir_rate * p->lead);
	s = sin(m->dir + m->dir_rate * p->lead);
	f = p->phase == BULLY_RETREAT ? p->goal_f : BULLY_NEAR;
	gx = clamp(m->px + f * c, HAND_WALL_GAP, p->w - HAND_WALL_GAP);
	gy = clamp(m->py + f * s, HAND_WALL_GAP, p->h - HAND_WALL_GAP);
	ex = gx - (p->x + m->vx * p->dt);
	ey = gy - (p->y + m->vy * p->dt);

	p->phase_t -= p->dt;
	switch (p->phase) {
	case BULLY_CHARGE:
		if (hypot(ex, ey) < 1.0) {
			p->phase = BULLY_GLARE;
			p->phase_t = pup_rng_range(&p->rng, 0.5, 1.3);
		}
		break;
	case BULLY_GLARE:
		if (p->phase_t <= 0) {
			p->phase = BULLY_RETREAT;
			p->goal_f = pup_rng_range(&p->rng, BULLY_BACK_MIN,
			    BULLY_BACK_MAX);
			p->phase_t = 1.5;
		}
		break;
	case BULLY_RETREAT:
	default:
		/* Backed off, or thrown off by a turn: charge. */
		if (hypot(ex, ey) < 1.0 || hypot(ex, ey) > BULLY_BACK_MAX ||
		    p->phase_t <= 0)
			p->phase = BULLY_CHARGE;
		break;
	}

	g = p->phase == BULLY_RETREAT ? KEEP_GAIN : BULLY_GAIN;
	ax = g * ex;
	ay = g * ey;
	if (p->phase == BULLY_RETREAT)
		limit(&ax, &ay, BULLY_BACK_SPEED);
	else
		limit(&ax, &ay, brake_speed(hypot(ex, ey)));
	*wvx = m->vx + ax;
	*wvy = m->vy + ay;

	/* Charging from behind, it goes round the main, not through. */
	rx = p->x - m->px;
	ry = p->y - m->py;
	d = hypot(rx, ry);
	if (d < BULLY_NEAR - 0.5) {
		if (d < 1e-6) {
			rx = c;
			ry = s;
			d = 1;
		}
		push = HAND_SPEED_MAX * (BULLY_NEAR - 0.5 - d) /
		    (BULLY_NEAR - 0.5);
		*wvx += push * (rx - 0.5 * ry) / d;
		*wvy += push * (ry + 0.5 * rx) / d;
	}
	*wlook = d > 0.5 ? atan2(-ry, -rx) : p->look;
}

/* The friend picks its next place: about the main, or ahead of it. */
static void
friend_goal(struct puppeteer *p, const struct percept *m)
{
	double side;

	if (p->phase != FRIEND_AHEAD_RUN && m->speed > 5.0 &&
	    pup_rng_uniform(&p->rng) < FRIEND_AHEAD_P) {
		p->phase = FRIEND_AHEAD_RUN;
		p->goal_a = pup_rng_range(&p->rng, -0.3, 0.3);
		p->goal_r = FRIEND_AHEAD;
		p->phase_t = pup_rng_range(&p->rng, 1.5, 2.5);
	} else {
		if (p->phase == FRIEND_AHEAD_RUN)
			p->goal_a = pup_rng_range(&p->rng, -M_PI, M_PI);
		else {
			/* A bounce to somewhere else round it. */
			side = pup_rng_uniform(&p->rng) < 0.5 ? -1 : 1;
			p->goal_a = pm_wrap(p->goal_a + side *
			    pup_rng_range(&p->rng, 0.6, 1.8));
		}
		p->phase = FRIEND_ABOUT;
		p->goal_r = pup_rng_range(&p->rng, FRIEND_DIST_MIN,
		    FRIEND_DIST_MAX);
		p->phase_t = pup_rng_range(&p->rng, 0.5, 1.4);
	}
}

/*
 * The playful friend: bounces from place to place about the main
 * character, in zigzags and little hops, and now and then runs ahead of
 * a walking main and comes back.  It looks where it goes when it runs,
 * at the main character otherwise.
 */
static void
want_friend(struct puppeteer *p, const struct percept *m, double *wvx,
    double *wvy, double *wlook)
{
	double a, gx, gy, ex, ey, ux, uy, sp, rx, ry;

	p->phase_t -= p->dt;
	if (p->phase_t <= 0)
		friend_goal(p, m);
	a = m->heading + p->goal_a;
	gx = clamp(m->px + p->goal_r * cos(a), 2.0, p->w - 2.0);
	gy = clamp(m->py + p->goal_r * sin(a), 2.0, p->h - 2.0);
	ex = gx - (p->x + m->vx * p->dt);
	ey = gy - (p->y + m->vy * p->dt);
	*wvx = m->vx + FRIEND_GAIN * ex;
	*wvy = m->vy + FRIEND_GAIN * ey;
	/* Running ahead it goes all out. */
	limit(wvx, wvy, p->phase == FRIEND_AHEAD_RUN ? HAND_SPEED_MAX :
	    FRIEND_SPEED);

	/* Zigzag across the way it goes, or round the main if it idles. */
	p->zig_t -= p->dt;
	if (p->zig_t <= 0) {
		p->zig = p->zig > 0 ? -1 : 1;
		p->zig_t = pup_rng_range(&p->rng, 0.15, 0.3);
	}
	rx = p->x - m->px;
	ry = p->y - m->py;
	sp = hypot(*wvx, *wvy);
	if (sp > 3.0) {
		ux = *wvx / sp;
		uy = *wvy / sp;
	} else {
		sp = fmax(hypot(rx, ry), 1e-6);
		ux = -ry / sp;
		uy = rx / sp;
	}
	*wvx -= p->zig * FRIEND_ZIG * uy;
	*wvy += p->zig * FRIEND_ZIG * ux;

	/* A hop: a short dash in any direction. */
	p->hop_next -= p->dt;
	if (p->hop_next <= 0) {
		a = pup_rng_range(&p->rng, -M_PI, M_PI);
		p->hop_x = FRIEND_HOP * cos(a);
		p->hop_y = FRIEND_HOP * sin(a);
		p->hop_t = 0.15;
		p->hop_next = pup_rng_range(&p->rng, 0.6, 1.5);
	}
	if (p->hop_t > 0) {
		p->hop_t -= p->dt;
		*wvx += p->hop_x;
		*wvy += p->hop_y;
	}

	if (hypot(p->vx, p->vy) > 8.0)
		*wlook = atan2(p->vy, p->vx);
	else
		*wlook = hypot(rx, ry) > 0.5 ? atan2(-ry, -rx) : p->look;
}

/*
 * The afraid: keeps well away and watches the main character from
 * there, never turning its back on it; withdraws when it comes nearer than AFRAID_FAR, runs when it
 * comes within AFRAID_NEAR or looks its way, and trembles when a wall
 * leaves it nowhere to go.  It flees along the best of a fan of
 * directions, as the avoider does.
 */
static void
want_afraid(struct puppeteer *p, const struct percept *m, double *wvx,
    double *wvy, double *wlook)
{
	double rx, ry, d, dn, speed, going, best, best_a, a, score, wx, wy;
	double room;
	int k, seen, cornered;

	rx = p->x - m->px;
	ry = p->y - m->py;
	d = hypot(rx, ry);
	dn = fmin(d, hypot(p->x - (m->px + 0.5 * m->vx),
	    p->y - (m->py + 0.5 * m->vy)));
	seen = d > 1e-6 && d < AFRAID_SEEN_RANGE &&
	    cos(atan2(ry, rx) - m->dir) > cos(AFRAID_SEEN);
	room = fmin(fmin(p->x, p->w - p->x), fmin(p->y, p->h - p->y));
	cornered = room < AFRAID_CORNER && dn < AFRAID_FAR;

	if (dn < AFRAID_NEAR)
		speed = AFRAID_RUN + (HAND_SPEED_MAX - AFRAID_RUN) *
		    clamp((AFRAID_NEAR - dn) / 10.0, 0, 1);
	else if (seen)
		speed = d < AFRAID_FAR ? AFRAID_RUN : AFRAID_RUN_FAR;
	else if (d < AFRAID_FAR)
		speed = AFRAID_WITHDRAW;
	else
		speed = 0;

	*wlook = d > 0.5 ? atan2(-ry, -rx) : p->look;
	if (speed > 0) {
		going = hypot(p->vx, p->vy) > 1 ? atan2(p->vy, p->vx) :
		    atan2(ry, rx);
		best = -INFINITY;
		best_a = going;
		for (k = 0; k < AVOID_FAN; k++) {
			a = 2.0 * M_PI * k / AVOID_FAN;
			score = escape_score(p, m, a, speed) -
			    AVOID_TURN_COST * (1 - cos(a - going));
			if (score > best) {
				best = score;
				best_a = a;
			}
		}
		*wvx = speed * cos(best_a);
		*wvy = speed * sin(best_a);
		/* Even running it never takes its eyes off the threat. */
	} else {
		wall_push(p->x, p->y, p->w, p->h, AVOID_WALL_RANGE, &wx, &wy);
		p->idle_dir = pm_wrap(p->idle_dir + 0.8 * sqrt(p->dt) *
		    pup_rng_gauss(&p->rng));
		*wvx = IDLE_SPEED * cos(p->idle_dir) + 4.0 * wx;
		*wvy = IDLE_SPEED * sin(p->idle_dir) + 4.0 * wy;
	}
	if (cornered) {
		/* Its eyes dart back and forth, its body shivers. */
		*wlook += AFRAID_TREMBLE * pup_rng_gauss(&p->rng);
		*wvx += 3.0 * pup_rng_gauss(&p->rng);
		*wvy += 3.0 * pup_rng_gauss(&p->rng);
	}
}

/* Move the body one step towards the wanted velocity and look. */
static void
body_step(struct puppeteer *p, double wvx, double wvy, double wlook)
{
	double dvx, dvy;

	limit(&wvx, &wvy, HAND_SPEED_MAX);
	dvx = wvx - p->vx;
	dvy = wvy - p->vy;
	limit(&dvx, &dvy, HAND_ACCEL_MAX * p->dt);
	p->vx += dvx;
	p->vy += dvy;
	limit(&p->vx, &p->vy, HAND_SPEED_MAX);
	p->x += p->vx * p->dt;
	p->y += p->vy * p->dt;

	/* At a wall, lose the part of the velocity into it: slide. */
	if (p->x < HAND_WALL_GAP || p->x > p->w - HAND_WALL_GAP) {
		p->x = clamp(p->x, HAND_WALL_GAP, p->w - HAND_WALL_GAP);
		p->vx = 0;
	}
	if (p->y < HAND_WALL_GAP || p->y > p->h - HAND_WALL_GAP) {
		p->y = clamp(p->y, HAND_WALL_GAP, p->h - HAND_WALL_GAP);
		p->vy = 0;
	}
	p->look = turn_towards(p->look, wlook, HAND_TURN_MAX * p->dt);
}

/*
 * A place dist away from main pose m, in whichever direction has the most
 * room, looking at m.
 */
static void
start_away(const struct puppeteer *p, const struct pm_pose *m, double dist,
    struct pm_pose *out)
{
	double best, a, x, y, room;
	int i;

	best = -1e300;
	out->x = m->x;
	out->y = m->y;
	for (i = 0; i < 16; i++) {
		a = 2.0 * M_PI * i / 16;
		x = m->x + dist * cos(a);
		y = m->y + dist * sin(a);
		room = fmin(fmin(x, p->w - x), fmin(y, p->h - y));
		if (room > best) {
			best = room;
			out->x = x;
			out->y = y;
		}
	}
	out->dir = atan2(m->y - out->y, m->x - out->x);
}

/* A sensible first pose for kind k against main pose m. */
static void
default_start(const struct puppeteer *p, const struct pm_pose *m,
    struct pm_pose *out)
{
	double c, s;

	c = cos(m->dir);
	s = sin(m->dir);
	switch (p->kind) {
	case PUP_AVOIDER:
		/* Well away, in whichever direction has the most room. */
		start_away(p, m, AVOID_CALM, out);
		break;
	case PUP_AFRAID:
		start_away(p, m, AFRAID_FAR + 4.0, out);
		break;
	case PUP_LOVER:
		/* Some way off, to come close. */
		start_away(p, m, 3 * LOVER_DIST, out);
		break;
	case PUP_BULLY:
		/* Some way in front, to charge from. */
		out->x = m->x + 3 * BULLY_BACK_MAX * c;
		out->y = m->y + 3 * BULLY_BACK_MAX * s;
		out->dir = pm_wrap(m->dir + M_PI);
		break;
	case PUP_FRIEND:
		/* At its left, looking the same way. */
		out->x = m->x - FRIEND_DIST_MIN * s;
		out->y = m->y + FRIEND_DIST_MIN * c;
		out->dir = m->dir;
		break;
	case PUP_CIRCLER:
		/* On the orbit at the main character's right, heading on. */
		out->x = m->x + CIRCLE_RADIUS * s;
		out->y = m->y - CIRCLE_RADIUS * c;
		out->dir = m->dir;
		break;
	case PUP_FOLLOWER:
	default:
		out->x = m->x - FOLLOW_DIST * c;
		out->y = m->y - FOLLOW_DIST * s;
		out->dir = m->dir;
		break;
	}
	out->x = clamp(out->x, HAND_WALL_GAP, p->w - HAND_WALL_GAP);
	out->y = clamp(out->y, HAND_WALL_GAP, p->h - HAND_WALL_GAP);
	out->dir = pm_wrap(out->dir);
}

/* Low-pass noise: an Ornstein-Uhlenbeck step with stationary sd. */
static double
tremor(struct pup_rng *r, double prev, double a, double sd)
{
	return a * prev + sd * sqrt(1 - a * a) * pup_rng_gauss(r);
}

void
puppeteer_react_stage(enum puppeteer_kind k, const struct pm_pose *main,
    size_t n, double rate, double stage_w, double stage_h,
    const struct pm_pose *start, uint64_t seed, struct pm_pose *reactor)
{
	struct puppeteer p;
	struct percept m;
	struct pm_pose s;
	double wvx, wvy, wlook, latency, a, sd;
	size_t i;

	if (n == 0)
		return;
	memset(&p, 0, sizeof p);
	p.kind = k;
	p.rate = rate;
	p.dt = 1.0 / rate;
	p.w = stage_w;
	p.h = stage_h;
	/* Mixed, so that one seed can drive both a path and its reactor. */
	pup_rng_init(&p.rng, seed ^ 0x5ca1ab1e0ddba11ULL);
	latency = pup_rng_range(&p.rng, HAND_LATENCY_MIN, HAND_LATENCY_MAX);
	p.lag = (size_t)lround(latency * rate);
	p.lead = (double)p.lag / rate;
	p.idle_dir = pup_rng_range(&p.rng, -M_PI, M_PI);
	p.heading = pm_wrap(main[0].dir);

	if (start != NULL)
		s = *start;
	else
		default_start(&p, &main[0], &s);
	reactor[0] = s;
	p.x = clamp(s.x, HAND_WALL_GAP, stage_w - HAND_WALL_GAP);
	p.y = clamp(s.y, HAND_WALL_GAP, stage_h - HAND_WALL_GAP);
	p.look = pm_wrap(s.dir);

	a = exp(-p.dt / HAND_TREMOR_TAU);
	for (i = 1; i < n; i++) {
		perceive(&p, main, i, &m);
		switch (k) {
		case PUP_AVOIDER:
			want_avoid(&p, &m, &wvx, &wvy, &wlook);
			break;
		case PUP_CIRCLER:
			want_circle(&p, &m, &wvx, &wvy, &wlook);
			break;
		case PUP_LOVER:
			want_lover(&p, &m, &wvx, &wvy, &wlook);
			break;
		case PUP_BULLY:
			want_bully(&p, &m, &wvx, &wvy, &wlook);
			break;
		case PUP_FRIEND:
			want_friend(&p, &m, &wvx, &wvy, &wlook);
			break;
		case PUP_AFRAID:
			want_afraid(&p, &m, &wvx, &wvy, &wlook);
			break;
		case PUP_FOLLOWER:
		default:
			want_offset(&p, &m, -FOLLOW_DIST, 0, &wvx, &wvy,
			    &wlook);
			break;
		}
		body_step(&p, wvx, wvy, wlook);

		/*
		 * Tremor rides on the output, so it never accumulates; a
		 * hand resting on its puck hardly shakes it.
		 */
		sd = HAND_TREMOR_REST + HAND_TREMOR_MOVE * hypot(p.vx, p.vy);
		p.tx = tremor(&p.rng, p.tx, a, sd);
		p.ty = tremor(&p.rng, p.ty, a, sd);
		p.tlook = tremor(&p.rng, p.tlook, a, HAND_TREMOR_LOOK);
		reactor[i].x = clamp(p.x + p.tx, 0, stage_w);
		reactor[i].y = clamp(p.y + p.ty, 0, stage_h);
		reactor[i].dir = pm_wrap(p.look + p.tlook);
	}
}

void
puppeteer_react(enum puppeteer_kind k, const struct pm_pose *main, size_t n,
    double rate, const struct pm_pose *start, uint64_t seed,
    struct pm_pose *reactor)
{
	puppeteer_react_stage(k, main, n, rate, PUP_STAGE_W, PUP_STAGE_H,
	    start, seed, reactor);
}

/*
 * Measurement.
 */

/* Velocity of path p at sample i, units/s: backward difference. */
static void
velocity(const struct pm_pose *p, size_t i, size_t n, double rate,
    double *vx, double *vy)
{
	size_t a, b;

	if (n < 2) {
		*vx = 0;
		*vy = 0;
		return;
	}
	a = i > 0 ? i - 1 : 0;
	b = i > 0 ? i : 1;
	*vx = (p[b].x - p[a].x) * rate;
	*vy = (p[b].y - p[a].y) * rate;
}

void
relation_measure(const struct pm_pose *main, const struct pm_pose *reactor,
    size_t from, size_t n, double rate, struct relation_stats *out)
{
	double sum_d, sum_d2, rx, ry, d, c, s, f, l, mvx, mvy, rvx, rvy;
	double cross, sp, mean;
	size_t i, cnt, n_face, n_motion, n_orbit;

	memset(out, 0, sizeof *out);
	if (from >= n)
		return;
	sum_d = sum_d2 = 0;
	n_face = n_motion = n_orbit = 0;
	out->min_dist = INFINITY;
	out->max_dist = 0;
	for (i = from; i < n; i++) {
		rx = reactor[i].x - main[i].x;
		ry = reactor[i].y - main[i].y;
		d = hypot(rx, ry);
		sum_d += d;
		sum_d2 += d * d;
		out->min_dist = fmin(out->min_dist, d);
		out->max_dist = fmax(out->max_dist, d);

		c = cos(main[i].dir);
		s = sin(main[i].dir);
		f = rx * c + ry * s;
		l = -rx * s + ry * c;
		out->mean_forward += f;
		out->mean_left += l;
		if (f < 0)
			out->behind += 1;

		if (d > 0.5) {
			out->facing_main += cos(reactor[i].dir -
			    atan2(-ry, -rx));
			n_face++;
		}

		velocity(main, i, n, rate, &mvx, &mvy);
		velocity(reactor, i, n, rate, &rvx, &rvy);
		sp = hypot(rvx, rvy);
		out->mean_speed += sp;
		out->main_speed += hypot(mvx, mvy);
		if (sp > 2.0) {
			out->facing_motion += cos(reactor[i].dir -
			    atan2(rvy, rvx));
			n_motion++;
		}

		cross = rx * (rvy - mvy) - ry * (rvx - mvx);
		if (cross > 0)
			out->ccw += 1;
		if (d > 0.5) {
			out->orbit_rate += cross / (d * d);
			n_orbit++;
		}
	}

	cnt = n - from;
	out->n = cnt;
	mean = sum_d / (double)cnt;
	out->mean_dist = mean;
	/* fmax: rounding can make the variance a hair below zero. */
	out->sd_dist = sqrt(fmax(0, sum_d2 / (double)cnt - mean * mean));
	out->mean_forward /= (double)cnt;
	out->mean_left /= (double)cnt;
	out->behind /= (double)cnt;
	out->ccw /= (double)cnt;
	out->mean_speed /= (double)cnt;
	out->main_speed /= (double)cnt;
	out->facing_main = n_face ? out->facing_main / (double)n_face : 0;
	out->facing_motion = n_motion ?
	    out->facing_motion / (double)n_motion : 0;
	out->orbit_rate = n_orbit ? out->orbit_rate / (double)n_orbit : 0;
}

struct pup_demo *
pup_demo_new(enum puppeteer_kind kind, size_t nt, size_t ni, double rate,
    const uint64_t seeds[3])
{
	struct pup_demo *d = calloc(1, sizeof *d);

	if (d == NULL)
		return NULL;
	d->nt = nt;
	d->ni = ni;
	d->tm = malloc(nt * sizeof *d->tm);
	d->tr = malloc(nt * sizeof *d->tr);
	d->im = malloc(ni * sizeof *d->im);
	if (d->tm == NULL || d->tr == NULL || d->im == NULL) {
		pup_demo_free(d);
		return NULL;
	}
	path_wander(d->tm, nt, rate, 100, 60, seeds[0]);
	puppeteer_react(kind, d->tm, nt, rate, NULL, seeds[1], d->tr);
	path_wander(d->im, ni, rate, 100, 60, seeds[2]);
	return d;
}

void
pup_demo_free(struct pup_demo *d)
{
	if (d == NULL)
		return;
	free(d->tm);
	free(d->tr);
	free(d->im);
	free(d);
}
