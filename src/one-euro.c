/* SPDX-License-Identifier: ISC */
/*
 * one-euro.c - the 1€ filter (see one-euro.h).
 */
#include <math.h>

#include "one-euro.h"

#define DCUTOFF	1.0	/* Hz: the speed's own smoothing, as in the paper */
#define DT_MIN	1e-3	/* two values at one instant: taken 1 ms apart */
#define PI	3.14159265358979323846

void
one_euro_init(struct one_euro *f, double mincutoff, double beta)
{
	f->mincutoff = mincutoff;
	f->beta = beta;
	one_euro_reset(f);
}

void
one_euro_reset(struct one_euro *f)
{
	f->primed = 0;
	f->x = f->dx = f->t = 0;
}

/* The smoothing factor of a first-order low-pass at cutoff, step dt. */
static double
alpha(double cutoff, double dt)
{
	double tau = 1 / (2 * PI * cutoff);

	return 1 / (1 + tau / dt);
}

double
one_euro_step(struct one_euro *f, double x, double t)
{
	double dt, dx, cutoff;

	if (!f->primed) {
		f->primed = 1;
		f->x = x;
		f->dx = 0;
		f->t = t;
		return x;
	}
	dt = t - f->t > DT_MIN ? t - f->t : DT_MIN;
	dx = (x - f->x) / dt;
	f->dx += alpha(DCUTOFF, dt) * (dx - f->dx);
	cutoff = f->mincutoff + f->beta * fabs(f->dx);
	f->x += alpha(cutoff, dt) * (x - f->x);
	f->t = t;
	return f->x;
}
