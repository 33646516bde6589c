/* SPDX-License-Identifier: ISC */
/*
 * quadrature.c - a pure quadrature decoder and an edge time filter.
 */
#include "quadrature.h"

/* Each state's place along the forward Gray sequence 00 01 11 10. */
static const unsigned gray_pos[4] = { 0, 1, 3, 2 };

void
quad_init(struct quad *q, int a, int b)
{
	q->state = (unsigned)(a != 0) << 1 | (unsigned)(b != 0);
	q->count = 0;
	q->errors = 0;
}

int
quad_step(unsigned from, unsigned to)
{
	switch ((gray_pos[to & 3] - gray_pos[from & 3]) & 3) {
	case 0:
		return 0;
	case 1:
		return 1;
	case 3:
		return -1;
	}
	return QUAD_INVALID;
}

int
quad_feed(struct quad *q, int a, int b)
{
	unsigned to = (unsigned)(a != 0) << 1 | (unsigned)(b != 0);
	int step = quad_step(q->state, to);

	q->state = to;
	if (step == QUAD_INVALID) {
		q->errors++;
		return 0;
	}
	q->count += step;
	return step;
}

void
quad_filter_init(struct quad_filter *f)
{
	f->last_ns = 0;
	f->seen = 0;
}

int
quad_filter_accept(struct quad_filter *f, uint64_t t_ns,
    uint32_t debounce_us)
{
	if (f->seen && t_ns >= f->last_ns &&
	    t_ns - f->last_ns < (uint64_t)debounce_us * 1000)
		return 0;
	f->last_ns = t_ns;
	f->seen = 1;
	return 1;
}
