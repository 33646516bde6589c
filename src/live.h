/*
 * live.h - the headless real-time mode (cmd-live.c).
 */
#ifndef LIVE_H
#define LIVE_H

#include "loop.h"
#include "take.h"

struct live_options {
	const char *inputs[LOOP_INPUTS_MAX];	/* --input specs */
	int ninputs;
	double duration;	/* seconds; 0 = until an input ends */
	const char *record;	/* take to write, or NULL */
	unsigned train_flags;	/* take_train()'s (--paper) */
};

/*
 * Run with no terminal: inputs drive the main character, beh (if not
 * NULL) synthesises the reactor, until the duration passes, an input
 * ends or a signal comes; then the session is written to opt->record.
 * Prints its errors; returns the exit status.
 */
int live_run(struct live_options *opt, struct take *beh);

#endif
