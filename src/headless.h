/* SPDX-License-Identifier: ISC */
/*
 * headless.h - the headless real-time mode (headless.c): the session driven by inputs with no terminal.
 */
#ifndef HEADLESS_H
#define HEADLESS_H

#include "loop.h"
#include "output.h"
#include "take.h"

struct headless_options {
	const char *inputs[LOOP_INPUTS_MAX];	/* --input specs */
	int ninputs;
	const char *outputs[OUTPUTS_MAX];	/* --output specs */
	int noutputs;
	double duration;	/* seconds; 0 = until an input ends */
	const char *record;	/* take to write, or NULL */
	unsigned train_flags;	/* take_train()'s (--paper) */
	int fast;		/* --fast: script inputs at once, no waiting */
};

/*
 * Run with no terminal: inputs drive the main character, the nbeh
 * behaviours beh (read from beh_path; none: the inputs drive the reactor
 * too) synthesise the reactors, until the duration passes, an input ends
 * or a signal comes.  The session is written to opt->record as it goes,
 * the further reactors as reactor2_x ...  Prints its errors; returns the
 * exit status (128 + the signal if one stopped it).
 */
int headless_run(struct headless_options *opt, const struct take *beh,
    const char *const *beh_path, size_t nbeh);

#endif
