/* SPDX-License-Identifier: ISC */
/*
 * take-train.h - what a take plays with: the engine's parameters it
 * carries or the defaults or the paper's, tuned by its own
 * demonstration when it chose none, and the behaviour trained on it.
 * The policy of training, kept apart from the file format (take.h).
 */
#ifndef PUPPET_TAKE_TRAIN_H
#define PUPPET_TAKE_TRAIN_H

#include "take.h"

/* take_train() flags. */
#define TAKE_TRAIN_PLAIN	1	/* params.plain_search */
#define TAKE_TRAIN_PAPER	2	/* pm_params_paper(), not the defaults */
#define TAKE_TRAIN_DEFAULTS	4	/* the defaults, not the take's params */
#define TAKE_TRAIN_TUNE		8	/* tune a take that chose nothing */

/*
 * Takes up to this long are tuned when they are trained, if they chose
 * no parameters of their own (TAKE_TRAIN_TUNE): a 60 s take tunes in
 * about 1 s, a 120 s one in 4; longer ones want puppetmaster tune.
 */
#define TAKE_TUNE_MAX_S		120.0

/*
 * What the commands train with by default: TAKE_TRAIN_TUNE, unless the
 * environment's PUPPETMASTER_NO_TUNE is set and not empty
 * (puppetmaster(1), ENVIRONMENT: the test suite's way to skip the
 * second or so each untuned take would cost; --no-tune is the user's).
 */
unsigned take_train_flags(void);

/* What take_tune_untuned() did about tuning. */
struct take_tuning {
	int tuned;		/* 1: tuned now, by pm_tune() */
	char why[80];		/* not tuned although asked: why, or "" */
};

/*
 * The parameters take_train() uses for t: the engine's defaults with the
 * take's own parameters over them, or the paper's (TAKE_TRAIN_PAPER) or
 * the defaults (TAKE_TRAIN_DEFAULTS) without the take's, at the take's
 * rate, with the search the flags ask for.
 */
void take_params(const struct take *t, unsigned flags, struct pm_params *p);

/*
 * Train a behaviour on take t (which needs its reactor) with
 * take_params(); rows the take marks lost are not learned.  As
 * pm_behavior_new_masked().
 */
enum pm_error take_train(const struct take *t, unsigned flags,
    struct pm_behavior **out);

/*
 * Tune behaviour t by its own demonstration (pm_tune(), trials at most,
 * from the defaults): its parameters become the chosen ones that differ
 * from the defaults, with a # tuned: line's scores.  As pm_tune(); on
 * failure t is unchanged.
 */
enum pm_error take_tune(struct take *t, int trials,
    struct pm_tune_report *rep);

/*
 * Whether take_tune_untuned() with these flags would tune t (rather
 * than leave it be or say why not): for a front end to say "tuning"
 * before the wait.
 */
int take_tunes_now(const struct take *t, unsigned flags);

/*
 * With TAKE_TRAIN_TUNE in flags, and neither TAKE_TRAIN_PAPER nor
 * TAKE_TRAIN_DEFAULTS, tune behaviour t (take_tune(), PM_TUNE_TRIALS) if
 * it carries no parameters of its own (no # param: or # tuned: line),
 * as puppetmaster tune would.  A take under PM_TUNE_MIN_S or over
 * TAKE_TUNE_MAX_S is left untuned and tu->why says why; tu->tuned says
 * whether t was tuned.
 */
void take_tune_untuned(struct take *t, unsigned flags,
    struct take_tuning *tu);

/*
 * take_train() of t as take_tune_untuned() would leave it (t itself is
 * left as it is); tu (may be NULL) gets what was done.
 */
enum pm_error take_train_tuned(const struct take *t, unsigned flags,
    struct pm_behavior **out, struct take_tuning *tu);

/*
 * What behaviour b, trained on take t, does, in a line of at most len
 * bytes in buf: how far from you it keeps and on which side, where it
 * looks, and what it does when you stop ("stalker: 8 units behind you,
 * facing you, stays when you stop").  The interface's first screen and
 * puppetmaster info say it.
 */
void take_describe(char *buf, size_t len, const struct take *t,
    const struct pm_behavior *b);

#endif
