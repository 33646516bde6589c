/* SPDX-License-Identifier: ISC */
/*
 * take-train.c - a take's parameters, its tuning when it chose none,
 * the behaviour trained on it and what it does, in a line
 * (take-train.h).
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "take-train.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void
take_params(const struct take *t, unsigned flags, struct pm_params *p)
{
	if (flags & TAKE_TRAIN_PAPER) {
		pm_params_paper(p);
	} else {
		pm_params_default(p);
		if (!(flags & TAKE_TRAIN_DEFAULTS))
			take_apply_params(t, p);
	}
	p->rate = t->rate;
	/* The policy's walls are the take's stage's. */
	p->stage_w = t->stage_w;
	p->stage_h = t->stage_h;
	p->plain_search = (flags & TAKE_TRAIN_PLAIN) != 0;
}

unsigned
take_train_flags(void)
{
	const char *no = getenv("PUPPETMASTER_NO_TUNE");

	return no != NULL && *no != '\0' ? 0 : TAKE_TRAIN_TUNE;
}

/*
 * Put the parameters p has other than the defaults into t, with the
 * tuning's scores (a # tuned: line); t's earlier parameters go.
 */
static void
take_store_tuning(struct take *t, const struct pm_params *p,
    const struct pm_tune_report *rep)
{
	struct pm_params def;
	const char *name;

	take_params(t, TAKE_TRAIN_DEFAULTS, &def);
	t->nparam = 0;
	for (size_t i = 0; (name = pm_tune_param(i)) != NULL; i++) {
		double v, d;

		if (pm_params_get(p, name, &v) == PM_OK &&
		    pm_params_get(&def, name, &d) == PM_OK && v != d)
			(void)take_set_param(t, name, v);
	}
	t->tuned = 1;
	t->tune_score = rep->score;
	t->tune_base = rep->base_score;
	t->tune_trials = rep->trials;
}

enum pm_error
take_tune(struct take *t, int trials, struct pm_tune_report *rep)
{
	struct pm_params p;
	enum pm_error e;

	/* From the defaults, so that tuning a tuned take changes nothing. */
	take_params(t, TAKE_TRAIN_DEFAULTS, &p);
	e = pm_tune(t->main, t->reactor, t->lost, t->n, &p, trials, rep);
	if (e == PM_OK)
		take_store_tuning(t, &p, rep);
	return e;
}

/* Asked to tune t, and t chose nothing of its own. */
static int
wants_tuning(const struct take *t, unsigned flags)
{
	return (flags & TAKE_TRAIN_TUNE) && !(flags & (TAKE_TRAIN_PAPER |
	    TAKE_TRAIN_DEFAULTS)) && t->nparam == 0 && !t->tuned &&
	    t->reactor != NULL;
}

static int
short_enough_to_tune(const struct take *t)
{
	return t->rate > 0 && (double)t->n / t->rate <= TAKE_TUNE_MAX_S;
}

int
take_tunes_now(const struct take *t, unsigned flags)
{
	return wants_tuning(t, flags) && short_enough_to_tune(t) &&
	    (double)t->n / t->rate >= PM_TUNE_MIN_S;
}

void
take_tune_untuned(struct take *t, unsigned flags, struct take_tuning *tu)
{
	struct pm_tune_report rep;
	enum pm_error e;

	memset(tu, 0, sizeof *tu);
	if (!wants_tuning(t, flags))
		return;
	if (!short_enough_to_tune(t)) {
		snprintf(tu->why, sizeof tu->why, "longer than %.0f s; "
		    "puppetmaster tune tunes it", TAKE_TUNE_MAX_S);
		return;
	}
	if ((e = take_tune(t, PM_TUNE_TRIALS, &rep)) != PM_OK) {
		if (e == PM_ERR_SHORT)
			snprintf(tu->why, sizeof tu->why, "too short to tune "
			    "(under %g s)", PM_TUNE_MIN_S);
		else
			snprintf(tu->why, sizeof tu->why, "%s", pm_strerror(e));
		return;
	}
	tu->tuned = 1;
}

enum pm_error
take_train_tuned(const struct take *t, unsigned flags,
    struct pm_behavior **out, struct take_tuning *tu)
{
	struct take_tuning dummy;
	/*
	 * A shallow copy: its parameters are its own, its rows t's, which
	 * tuning only reads.
	 */
	struct take c = *t;
	struct pm_params p;

	take_tune_untuned(&c, flags, tu != NULL ? tu : &dummy);
	take_params(&c, flags, &p);
	return pm_behavior_new_masked(out, c.main, c.reactor, c.lost, c.n,
	    &p);
}

enum pm_error
take_train(const struct take *t, unsigned flags, struct pm_behavior **out)
{
	return take_train_tuned(t, flags, out, NULL);
}

/* What a behaviour does, in a line (take-train.h). */
void
take_describe(char *buf, size_t len, const struct take *t,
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
