/* SPDX-License-Identifier: ISC */
/*
 * clock.h - the one clock of the program: monotonic, so a change of the
 * wall clock never moves a tick, a timeout or a benchmark.
 */
#ifndef PUPPET_CLOCK_H
#define PUPPET_CLOCK_H

#include <stdint.h>

/* Seconds on the monotonic clock, from an arbitrary start. */
double clock_now(void);

/* The same in nanoseconds, for counting without rounding. */
uint64_t clock_now_ns(void);

#endif
