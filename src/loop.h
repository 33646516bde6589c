/* SPDX-License-Identifier: ISC */
/*
 * loop.h - the real-time loop's input half, shared by the terminal
 * interface and the headless mode: one poll() over every input's
 * descriptor with the next 40 Hz tick as its deadline.
 */
#ifndef LOOP_H
#define LOOP_H

#include <signal.h>

#include "input.h"

#define LOOP_INPUTS_MAX 8

typedef void loop_handler(void *ctx, struct input *in,
    const struct input_event *ev);

/*
 * The signal that asked the loop to stop (SIGHUP, SIGTERM, SIGINT), or 0;
 * loop_catch_stop() installs the handler that sets it and ignores
 * SIGPIPE.  The handler only sets the flag; the loop then finishes.
 */
extern volatile sig_atomic_t loop_stop;
void loop_catch_stop(void);

/*
 * The exit status after a run that would otherwise end with rc: 128 +
 * the signal if one stopped it (as a shell reports a program the signal
 * killed), else rc.
 */
int loop_exit_status(int rc);

/*
 * The deadline of the tick after the one due at next, period seconds
 * on; or a period from now if the loop has fallen behind by more than
 * LOOP_BEHIND_S (suspended, a slow terminal), so it never races to
 * catch up.
 */
#define LOOP_BEHIND_S	0.5
double loop_next_tick(double next, double period, double now);

/*
 * Wait until deadline (clock_now() seconds), handing every event of the
 * polled inputs to handler as it comes; returns early if *stop is set.
 * A signal wakes it too, and every input is then read once (curses
 * reports a resize as a key).
 */
void loop_pump(struct input *in, int n, double deadline,
    volatile sig_atomic_t *stop, loop_handler *handler, void *ctx);

/*
 * Read the inputs that have no descriptor, and those that queue input of
 * their own (input_ops.buffered): once a tick.
 */
void loop_read_ticked(struct input *in, int n, loop_handler *handler,
    void *ctx);

/* Close every input. */
void loop_close(struct input *in, int n);

#endif
