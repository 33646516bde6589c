/* SPDX-License-Identifier: ISC */
/*
 * trim.h - pauses taken out of a demonstration.  A designer who stops to
 * catch their breath is not showing a behaviour ("if you pause to catch
 * your breath, the system takes it as deliberate behavior"): stretches
 * where both characters stand still for long are shortened.
 */
#ifndef TRIM_H
#define TRIM_H

#include "take.h"

/* The defaults of puppetmaster trim and the panel's trim. */
#define TRIM_IDLE	1.0	/* seconds of standing still that is a pause */
#define TRIM_KEEP	0.25	/* seconds of it kept */
#define TRIM_STILL_SPEED 0.5	/* units/s: slower is standing (as the engine) */
#define TRIM_STILL_TURN	0.5	/* radians/s: slower is not turning */

struct trim_result {
	size_t stretches;	/* idle stretches shortened */
	size_t rows;		/* rows taken out */
};

/*
 * Shorten, in place, every stretch of t where both characters move
 * slower than still_speed (units/s) and turn slower than still_turn
 * (radians/s) for more than idle seconds, to keep seconds (half at each
 * end).  The rows after a cut move up, so times stay evenly spaced.
 * Extra reactors, the lost column and trace columns follow their rows.
 */
void take_trim_idle(struct take *t, double idle, double keep,
    double still_speed, double still_turn, struct trim_result *res);

#endif
