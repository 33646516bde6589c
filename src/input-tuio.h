/* SPDX-License-Identifier: ISC */
/*
 * input-tuio.h - the TUIO backend's rules for a source's frames in time,
 * exported so that tests can check them at their edges without a clock
 * or a socket (input-tuio.c applies them to every frame).
 */
#ifndef INPUT_TUIO_H
#define INPUT_TUIO_H

#include <stdint.h>

#define TUIO_LATE	8	/* an fseq this far back or less: late */

enum tuio_order {
	TUIO_TAKEN,		/* the same fseq, or after: applied */
	TUIO_DROPPED,		/* 1 to TUIO_LATE back: late, dropped whole */
	TUIO_RESTARTED		/* further back: the tracker restarted */
};

/* What a frame numbered f is to a source whose last frame was last. */
enum tuio_order tuio_order(int32_t last, int32_t f);

/*
 * Whether a source last heard at last (s) is silent at now: timeout
 * seconds or more since.
 */
int tuio_silent(double last, double now, double timeout);

#endif
