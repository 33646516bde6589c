/* SPDX-License-Identifier: ISC */
/*
 * quadrature.h - a pure quadrature decoder and an edge time filter.
 *
 * An incremental encoder drives two lines, A and B, a quarter period
 * apart.  Read as a two-bit state (A << 1 | B), turning one way walks the
 * Gray sequence 00 -> 01 -> 11 -> 10 -> 00 (one step forward each) and the
 * other way walks it backwards.  A change of both lines at once (00 <-> 11,
 * 01 <-> 10) says an edge was missed: it is counted as an error and does
 * not move the count.  No I/O, no clock: the caller feeds samples, and
 * timestamps for the filter.
 */
#ifndef QUADRATURE_H
#define QUADRATURE_H

#include <stdint.h>

/* What quad_step() says of a transition that skipped a state. */
#define QUAD_INVALID	2

struct quad {
	unsigned state;		/* A << 1 | B */
	long count;		/* steps forward less steps back */
	long errors;		/* invalid transitions seen */
};

/* Start a decoder at the lines' present levels (0 or 1 each). */
void quad_init(struct quad *q, int a, int b);

/*
 * The step from state from to state to (each A << 1 | B, 0..3): +1, -1,
 * 0 for no change, or QUAD_INVALID when both lines changed.
 */
int quad_step(unsigned from, unsigned to);

/*
 * Feed the lines' levels after an edge (or any sample); the step taken,
 * +1, -1 or 0.  An invalid transition returns 0, counts in q->errors and
 * moves to the new state, so the next edge decodes from where the lines
 * are.
 */
int quad_feed(struct quad *q, int a, int b);

/* Software debounce for one line: the time of its last accepted edge. */
struct quad_filter {
	uint64_t last_ns;
	int seen;		/* an edge has been accepted */
};

/* Start a filter with no edge accepted yet. */
void quad_filter_init(struct quad_filter *f);

/*
 * Whether an edge at t_ns (a monotonic timestamp, ns) is kept: 1 unless it
 * comes within debounce_us microseconds of the line's last accepted edge.
 * A kept edge becomes the last accepted one; a dropped one changes
 * nothing.  A timestamp earlier than the last accepted one (a clock
 * reset) is kept.  debounce_us 0 keeps every edge.
 */
int quad_filter_accept(struct quad_filter *f, uint64_t t_ns,
    uint32_t debounce_us);

#endif
