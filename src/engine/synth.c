/* SPDX-License-Identifier: ISC */
/*
 * synth.c - one live reactor: BestMatch with dynamic balancing (4.3) and
 * output generation (4.4), one step per call, with no allocation.
 */
#include <math.h>
#include <stdlib.h>

#include "internal.h"

/* What a jump's offset is blended out of (params.blend_halflife). */
enum { BLEND_FWD, BLEND_LEFT, BLEND_SPEED, BLEND_LOOK, BLEND_COUNT };

struct pm_synth {
	const struct pm_behavior *b;
	struct pm_history h;
	struct pm_situation sit;	/* carried window sums */
	struct pm_coherence coh;
	float *acc;			/* per training row, plain search only */

	int has_start;
	struct pm_pose start;
	int easing;			/* still easing in from the start */
	double ease_last;		/* the last eased step's length */
	struct pm_pose main_now, reactor_now;	/* I[t], R[t] */
	struct pm_track tm, tr;

	double (*raw)[2];		/* last `smooth` unsmoothed steps */
	double (*look)[2];		/* last `look_smooth` wanted looks, as
					   unit vectors */
	long nraw;			/* steps generated */

	long last_g;			/* last step's target row, -1 none */
	double twist;			/* the stretch's turn of its targets
					   off the frame (frame_follow) */
	long run;			/* steps the stretch has played */
	struct pm_blend blend[BLEND_COUNT];	/* see generate() */

	double last_tx, last_ty;	/* the last step's target place, for
					   params.live_pace */
	long patch_src;			/* detail patch being played */
	int patch_pos;

	double k;			/* balancing weight */
	long n_situation, n_coherence;

	/*
	 * The main character's last react_rows + 1 poses, each with its
	 * frame for dir: targets are placed on the oldest
	 * (params.reaction).
	 */
	struct pm_pose *past;

	struct pm_pose pending_main;	/* between propose and commit */
	long pending_src;

	struct pm_policy_live pol;	/* params.policy 1 */
};

void
pm_synth_free(struct pm_synth *s)
{
	if (s == NULL)
		return;
	free(s->h.sit);
	free(s->h.coh);
	free(s->h.src);
	pm_situation_free(&s->sit);
	pm_coherence_free(&s->coh);
	free(s->acc);
	free(s->raw);
	free(s->look);
	free(s->past);
	pm_policy_live_free(&s->pol);
	free(s);
}

enum pm_error
pm_synth_new(struct pm_synth **out, const struct pm_behavior *b,
    const struct pm_pose *start)
{
	struct pm_synth *s;
	/* The window, and the step that has just left it. */
	int cap = b->p.window + 1;

	*out = NULL;
	if (start != NULL && !(isfinite(start->x) && isfinite(start->y) &&
	    isfinite(start->dir)))
		return PM_ERR_VALUE;
	if ((s = calloc(1, sizeof *s)) == NULL)
		return PM_ERR_NOMEM;
	s->b = b;
	s->h.cap = cap;
	s->h.sit = malloc((size_t)cap * sizeof *s->h.sit);
	s->h.coh = malloc((size_t)cap * sizeof *s->h.coh);
	s->h.src = malloc((size_t)cap * sizeof *s->h.src);
	s->acc = malloc((b->p.plain_search ? b->n : 1) * sizeof *s->acc);
	s->raw = malloc((size_t)b->p.smooth * sizeof *s->raw);
	s->look = malloc((size_t)b->p.look_smooth * sizeof *s->look);
	s->past = malloc((size_t)(b->react_rows + 1) * sizeof *s->past);
	if (s->h.sit == NULL || s->h.coh == NULL || s->h.src == NULL ||
	    s->acc == NULL || s->raw == NULL || s->look == NULL ||
	    s->past == NULL ||
	    pm_situation_init(&s->sit, b->n, b->p.window,
	    !b->p.plain_search && (size_t)cap * b->n <= PM_PAIRS_MAX) != 0 ||
	    pm_coherence_init(&s->coh, cap) != 0 ||
	    pm_policy_live_init(&s->pol, b) != 0) {
		pm_synth_free(s);
		return PM_ERR_NOMEM;
	}
	if (start != NULL) {
		s->has_start = 1;
		s->start = pm_pose_scaled(start, 1 / b->units);
		s->easing = b->ease_top > 0 && b->ease_acc > 0;
	}
	s->patch_pos = b->p.detail_patch;	/* pick a patch at once */
	s->last_g = -1;
	s->k = b->p.balance_k0;
	s->tm.frame_keep = b->frame_keep;
	*out = s;
	return PM_OK;
}

/*
 * A start far from the training's first pose leaves the reactor far from
 * every target, and catching up would cross the stage in a step: while
 * it is farther from the main character m than its demonstrator ever
 * was, and then until a step needs no limit, it speeds up from standing
 * at most by the demonstrator's top change of step, to at most its top
 * step, and turns its look within its turn limit.
 */
static void
ease_in(struct pm_synth *s, struct pm_pose *r, const struct pm_pose *m)
{
	const struct pm_pose *now = &s->reactor_now;
	double dx = r->x - now->x, dy = r->y - now->y;
	double d = sqrt(dx * dx + dy * dy), turn = pm_wrap(r->dir - now->dir);
	double cap = fmin(s->b->ease_top, s->ease_last + s->b->ease_acc);
	int arriving = hypot(now->x - m->x, now->y - m->y) > s->b->ease_far;

	if (!arriving && d <= cap && fabs(turn) <= s->b->turn_step) {
		s->easing = 0;
		return;
	}
	if (d > cap) {
		r->x = now->x + dx * cap / d;
		r->y = now->y + dy * cap / d;
		d = cap;
	}
	if (turn > s->b->turn_step)
		r->dir = pm_wrap(now->dir + s->b->turn_step);
	else if (turn < -s->b->turn_step)
		r->dir = pm_wrap(now->dir - s->b->turn_step);
	s->ease_last = d;
}

/* The first training pose of the reactor, moved to the main's first pose. */
static struct pm_pose
derived_start(const struct pm_behavior *b, const struct pm_pose *m)
{
	const struct pm_pose *ti = &b->main0, *tr = &b->reactor0;
	double turn = m->dir - ti->dir, c = cos(turn), s = sin(turn);
	double dx = tr->x - ti->x, dy = tr->y - ti->y;
	struct pm_pose r;

	r.x = m->x + c * dx - s * dy;
	r.y = m->y + s * dx + c * dy;
	r.dir = pm_wrap(tr->dir + turn);
	return r;
}

/*
 * Choose the target row: the best situation match, or the continuation of
 * a recent region when its coherence distance is at most k times the
 * situation's.  k moves linearly after each choice so that situation
 * matches keep their target share over time (the paper's 1:1).  The
 * coherence compares the reactor's own motion only, so a continuation
 * whose situation has drifted off the live one (params.drift_share) is
 * not taken: an idle afraid played on at rest while the main character
 * ran at it, from 32 units to 14.  Where no row fits the situation (a
 * main character far past the training), neither fits it much better,
 * and the coherence still rules, as the paper meant.
 */
static long
best_match(struct pm_synth *s, struct pm_step_info *info)
{
	const struct pm_behavior *b = s->b;
	const struct pm_params *p = &b->p;
	int len = s->h.count < p->window ? (int)s->h.count : p->window;
	double sd, cd;
	long sj, cj, j;
	int coherent;

	if (p->plain_search)
		sj = pm_match_situation_plain(b, &s->h, len, s->acc, &sd);
	else
		sj = pm_match_situation(b, &s->h, len, &s->sit, &sd);
	cj = pm_match_coherence(b, &s->h, len, &s->coh, p->plain_search, &cd);
	coherent = cj >= 0 && cd <= s->k * sd;
	if (coherent && p->drift_share > 0) {
		int span = len < b->drift_rows ? len : b->drift_rows;

		if (pm_situation_recent(b, &s->h, span, sj) <
		    p->drift_share * pm_situation_recent(b, &s->h, span, cj))
			coherent = 0;
	}
	if (cj >= 0) {
		double t = p->balance_target;

		if (coherent)
			s->k -= 2 * p->balance_step * t;
		else
			s->k += 2 * p->balance_step * (1 - t);
		if (s->k < 0)
			s->k = 0;
		if (s->k > p->balance_kmax)
			s->k = p->balance_kmax;
	}
	if (coherent)
		s->n_coherence++;
	else
		s->n_situation++;
	info->mode = coherent ? PM_MODE_COHERENCE : PM_MODE_SITUATION;
	info->situation = sd;
	info->coherence = cd;
	/* The window that continues the stretch ends where the last did. */
	j = coherent ? cj : sj;
	return pm_play_on(b, &s->h, len, j, s->last_g, s->run, coherent) + 1;
}

/*
 * How much a unit of distance to the target counts in the matching: the
 * slope of near_scale's drawing in (s / (s + d))^2 at the target's
 * distance d from the main character.  Near it that is about 1; far off
 * a target's wobble matters little and is not chased.
 */
static double
near_weight(double near_scale, double fwd, double left)
{
	double g;

	if (near_scale <= 0)
		return 1;
	g = near_scale / (near_scale + sqrt(fwd * fwd + left * left));
	return g * g;
}

/*
 * The main character's frame once its pose m of this step is in: what
 * history_push() will make of it, from a copy of the track.  The target
 * row is the relation one step after the matched window, so with no
 * reaction time it is placed on the main character as it is now, not as
 * it was a step ago (that trailed a follower by the main character's
 * step, 0.4 units at a walk); a reaction time moves both the training's
 * targets and their placing back together (reaction.c).
 */
static double
frame_after(const struct pm_synth *s, const struct pm_pose *m)
{
	struct pm_track tm = s->tm;
	double speed, mdir, ddir;

	pm_track_step(&tm, m, s->b->still_step, &speed, &mdir, &ddir);
	return pm_track_frame(&tm, m);
}

/*
 * The main character as the target is placed on, its frame for dir: as
 * it was react_rows steps ago (or as early as there is), now at m in
 * frame.
 */
static struct pm_pose
anchor(struct pm_synth *s, const struct pm_pose *m, double frame)
{
	/* Steps generated before this one: the first is the start's. */
	long now = s->h.count - 1, cap = s->b->react_rows + 1;
	long back = s->b->react_rows < now ? s->b->react_rows : now;

	s->past[now % cap] = (struct pm_pose){ m->x, m->y, frame };
	return s->past[(now - back) % cap];
}

/* Whether target row g leaves the stretch: neither its next row nor a hold. */
static int
is_jump(const struct pm_synth *s, long g)
{
	return s->last_g >= 0 && g != s->last_g + 1 && g != s->last_g;
}

/*
 * Move towards the target's relative position, placed in the main
 * character's frame as it was a reaction time ago, at the target's speed
 * (more if it is far behind); blend a jump out; smooth; add the target's
 * path detail; turn the look towards the target's, limited.
 */
static struct pm_pose
generate(struct pm_synth *s, long g, const struct pm_pose *m)
{
	const struct pm_behavior *b = s->b;
	const struct pm_params *p = &b->p;
	const struct pm_pose *r = &s->reactor_now;
	double last_frame = pm_track_frame(&s->tm, &s->main_now);
	double frame = frame_after(s, m);
	struct pm_pose at = anchor(s, m, frame);
	double c = cos(at.dir), sn = sin(at.dir);
	double fwd = b->react_fwd[g], left = b->react_left[g];
	double tx, ty, ux, uy, dist;
	double v = b->sit[PM_SIT_SPEED_R][g], scale, sx = 0, sy = 0;
	double detail = 0;
	double speed, mdir, want, turn, limit, lx = 0, ly = 0;
	long navg, slot;
	int jump, held;
	struct pm_pose out;

	/*
	 * At a jump the target's relative position and speed go on from
	 * the old stretch's and blend into the new one's (inertialization),
	 * so the reactor neither jumps nor needs averaging every step.  A
	 * step that holds the last target is no jump: the stretch pauses.
	 */
	jump = is_jump(s, g);
	held = g == s->last_g;
	s->run = jump ? 1 : s->run + 1;
	s->last_g = g;
	/*
	 * Along a stretch, a target whose bearing does not turn with the
	 * main character's frame (frame_follow < 1) is turned back by the
	 * share of the frame's turn it does not follow, now and in the
	 * training; a jump starts afresh from a row that matches now.
	 */
	if (jump)
		s->twist = 0;
	else if (!held)
		s->twist = pm_wrap(s->twist + (1 - b->frame_follow) *
		    (b->turn[g] - pm_wrap(frame - last_frame)));
	if (s->twist != 0) {
		double ct = cos(s->twist), st = sin(s->twist);
		double f2 = ct * fwd - st * left;

		left = st * fwd + ct * left;
		fwd = f2;
	}
	fwd = pm_blend(&s->blend[BLEND_FWD], fwd, jump, b->blend_keep, 0);
	left = pm_blend(&s->blend[BLEND_LEFT], left, jump, b->blend_keep, 0);
	v = pm_blend_speed(&s->blend[BLEND_SPEED], v, jump, b->blend_keep);
	tx = at.x + c * fwd - sn * left;
	ty = at.y + sn * fwd + c * left;
	if (p->side_scale > 0)
		pm_keep_side(p->side_scale, &at, r, held ? 0 : b->orbit[g],
		    &tx, &ty);
	/*
	 * A target on the main character's frame goes at the pace its
	 * place moves now: its row's speed was for the demonstration's
	 * main character, and a follower trailed one that turned or
	 * hurried where that one had not.  A jump's new place (or the
	 * first, run 1) is no pace.
	 */
	if (p->live_pace > 0 && s->run > 1) {
		double w = b->frame_follow * p->live_pace /
		    (p->live_pace + sqrt(fwd * fwd + left * left));

		v += w * w * (hypot(tx - s->last_tx, ty - s->last_ty) - v);
	}
	s->last_tx = tx;
	s->last_ty = ty;
	ux = tx - r->x;
	uy = ty - r->y;
	dist = sqrt(ux * ux + uy * uy);
	/*
	 * Behind its target, the reactor goes faster than the target's
	 * speed in proportion to how far behind it is, or a follower would
	 * trail for ever at the speed of the one it follows.
	 */
	if (b->catch_step > 0)
		v += b->catch_step * dist * near_weight(p->near_scale, fwd,
		    left);
	/* Never overshoot the target: that would only oscillate around it. */
	scale = dist > v ? v / dist : 1.0;
	slot = s->nraw % p->smooth;
	s->raw[slot][0] = ux * scale;
	s->raw[slot][1] = uy * scale;
	s->nraw++;
	navg = s->nraw < p->smooth ? s->nraw : p->smooth;
	for (long i = 0; i < navg; i++) {
		sx += s->raw[i][0];
		sy += s->raw[i][1];
	}
	sx /= (double)navg;
	sy /= (double)navg;

	/* A detail patch, once chosen, plays to its end. */
	if (s->patch_pos >= p->detail_patch) {
		s->patch_src = g;
		s->patch_pos = 0;
	}
	if (s->patch_src + s->patch_pos < (long)b->n)
		detail = p->detail_gain * b->detail[s->patch_src + s->patch_pos];
	s->patch_pos++;
	if (detail != 0) {
		double cd = cos(detail), sd = sin(detail);
		double rx = cd * sx - sd * sy, ry = sd * sx + cd * sy;

		sx = rx;
		sy = ry;
	}

	out.x = r->x + sx;
	out.y = r->y + sy;
	speed = sqrt(sx * sx + sy * sy);
	mdir = speed > b->still_step ? atan2(sy, sx) : s->tr.mdir;

	if (b->look_mode == PM_LOOK_BEARING) {
		/* Facing as the target faced: relative to the way to main. */
		want = atan2(m->y - out.y, m->x - out.x) + b->bear_look[g];
	} else {
		/*
		 * The target's normalised look on our own heading.  A slow
		 * target has hardly a heading to be relative to, so as its
		 * speed falls towards standing, its look relative to the
		 * main character takes over.
		 */
		double wh = v / (p->look_heading_speed / p->rate);
		double a = mdir + b->coh[PM_COH_NLOOK][g];
		double c2 = m->dir + b->sit[PM_SIT_LOOK][g];

		if (wh > 1)
			wh = 1;
		want = atan2(wh * sin(a) + (1 - wh) * sin(c2),
		    wh * cos(a) + (1 - wh) * cos(c2));
	}
	want = pm_blend(&s->blend[BLEND_LOOK], want, jump, b->blend_keep, 1);
	/* Smoothed: the mean direction of the last few. */
	slot = (s->nraw - 1) % p->look_smooth;
	navg = s->nraw < p->look_smooth ? s->nraw : p->look_smooth;
	s->look[slot][0] = cos(want);
	s->look[slot][1] = sin(want);
	for (long i = 0; i < navg; i++) {
		lx += s->look[i][0];
		ly += s->look[i][1];
	}
	if (lx * lx + ly * ly > 1e-12)
		want = atan2(ly, lx);
	turn = b->look_ease * pm_wrap(want - r->dir);
	limit = b->turn_step;
	if (turn > limit)
		turn = limit;
	else if (turn < -limit)
		turn = -limit;
	out.dir = pm_wrap(r->dir + turn);
	return out;
}

static void
history_push(struct pm_synth *s, const struct pm_pose *m,
    const struct pm_pose *r, long src)
{
	struct pm_frame f;
	int slot = (int)(s->h.count % s->h.cap);

	pm_frame_compute(&f, m, r, &s->tm, &s->tr, s->b->still_step);
	pm_situation_vector(&f, s->b->p.near_scale, s->h.sit[slot]);
	pm_coherence_vector(&f, s->h.coh[slot]);
	s->h.src[slot] = src;
	s->h.count++;
	s->main_now = *m;
	s->reactor_now = *r;
}

void
pm_synth_propose(struct pm_synth *s, const struct pm_pose *main,
    struct pm_pose *reactor, struct pm_step_info *info)
{
	struct pm_step_info dummy;
	struct pm_pose m = pm_pose_scaled(main, 1 / s->b->units), r;
	long src = -1;

	if (info == NULL)
		info = &dummy;
	/* A lost or broken input pose: the main character holds still. */
	if (!(isfinite(m.x) && isfinite(m.y) && isfinite(m.dir)))
		m = s->h.count > 0 ? s->main_now : (struct pm_pose){ 0, 0, 0 };

	if (s->h.count == 0) {
		r = s->has_start ? s->start : derived_start(s->b, &m);
		info->mode = PM_MODE_START;
		info->situation = 0;
		info->coherence = -1;
	} else if (s->b->p.policy == 1) {
		long last = s->pol.src;

		r = pm_policy_propose(&s->pol, s->b, &m, &s->reactor_now, &src);
		/* A source played on is the policy's coherence. */
		info->mode = last >= 0 && src == last + 1 ? PM_MODE_COHERENCE :
		    PM_MODE_SITUATION;
		info->situation = 0;
		info->coherence = -1;
		if (info->mode == PM_MODE_COHERENCE)
			s->n_coherence++;
		else
			s->n_situation++;
	} else {
		src = best_match(s, info);
		if (is_jump(s, src))
			src = pm_jump_ahead(s->b, src, s->last_g + 1,
			    s->blend[BLEND_FWD].last, s->blend[BLEND_LEFT].last);
		r = generate(s, src, &m);
	}
	if (s->easing && s->h.count > 0)
		ease_in(s, &r, &m);
	s->pending_main = m;
	s->pending_src = src;

	info->source = src;
	info->k = s->k;
	info->situation_count = s->n_situation;
	info->coherence_count = s->n_coherence;
	*reactor = pm_pose_scaled(&r, s->b->units);
}

void
pm_synth_commit(struct pm_synth *s, const struct pm_pose *reactor)
{
	struct pm_pose r = pm_pose_scaled(reactor, 1 / s->b->units);

	if (!(isfinite(r.x) && isfinite(r.y) && isfinite(r.dir)))
		r = s->h.count > 0 ? s->reactor_now : s->pending_main;
	history_push(s, &s->pending_main, &r, s->pending_src);
	pm_policy_commit(&s->pol, &s->pending_main, &r, s->pending_src);
}

void
pm_synth_set_stage(struct pm_synth *s, double w, double h)
{
	s->pol.sw = w / s->b->units;
	s->pol.sh = h / s->b->units;
}

void
pm_synth_step(struct pm_synth *s, const struct pm_pose *main,
    struct pm_pose *reactor, struct pm_step_info *info)
{
	pm_synth_propose(s, main, reactor, info);
	pm_synth_commit(s, reactor);
}
