/* SPDX-License-Identifier: ISC */
/*
 * one-euro.h - the 1€ filter (Casiez, Roussel and Vogel, CHI 2012): a
 * low-pass filter whose cutoff rises with the speed of the signal, so a
 * tracker's jitter on a still marker is smoothed away while a fast
 * movement goes through with little lag.  mincutoff (Hz) is the cutoff
 * when still (lower: smoother, more lag); beta how fast the cutoff
 * rises with speed (higher: less lag when moving).
 */
#ifndef ONE_EURO_H
#define ONE_EURO_H

struct one_euro {
	double mincutoff, beta;
	int primed;		/* a first value was given */
	double x, dx;		/* the last output and its filtered speed */
	double t;		/* when it came, seconds */
};

/* A filter with these parameters, waiting for its first value. */
void one_euro_init(struct one_euro *f, double mincutoff, double beta);

/* Forget the signal: the next value passes through unchanged. */
void one_euro_reset(struct one_euro *f);

/* The filtered value of x, given at time t (seconds, not decreasing). */
double one_euro_step(struct one_euro *f, double x, double t);

#endif
