/* SPDX-License-Identifier: ISC */
/*
 * loop.c - poll the inputs up to the next tick (see loop.h).
 */
#include <errno.h>
#include <poll.h>
#include <string.h>
#include <time.h>

#include "loop.h"
#include "clock.h"

volatile sig_atomic_t loop_stop;

static void
on_stop(int sig)
{
	loop_stop = sig;
}

void
loop_catch_stop(void)
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_stop;
	sigaction(SIGHUP, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGINT, &sa, NULL);
	signal(SIGPIPE, SIG_IGN);
}

double
loop_next_tick(double next, double period, double now)
{
	next += period;
	return now - next > LOOP_BEHIND_S ? now + period : next;
}

int
loop_exit_status(int rc)
{
	return loop_stop != 0 ? 128 + loop_stop : rc;
}

static void
read_one(struct input *in, loop_handler *handler, void *ctx)
{
	struct input_event ev[64];
	int got = in->ops->read(in, ev, 64);

	for (int i = 0; i < got; i++)
		handler(ctx, in, &ev[i]);
}

void
loop_pump(struct input *in, int n, double deadline,
    volatile sig_atomic_t *stop, loop_handler *handler, void *ctx)
{
	struct pollfd pfd[LOOP_INPUTS_MAX];
	int who[LOOP_INPUTS_MAX];

	while (!*stop) {
		double left = deadline - clock_now();
		int np = 0, ready;

		if (left <= 0)
			return;
		for (int i = 0; i < n; i++) {
			int fd = in[i].ops->fd(&in[i]);

			if (fd < 0)
				continue;
			pfd[np] = (struct pollfd){ .fd = fd, .events = POLLIN };
			who[np++] = i;
		}
		ready = poll(pfd, (nfds_t)np, (int)(left * 1000) + 1);
		if (ready < 0 && errno == EINTR) {
			for (int i = 0; i < np; i++)
				read_one(&in[who[i]], handler, ctx);
			continue;
		}
		for (int i = 0; ready > 0 && i < np; i++)
			if (pfd[i].revents != 0)
				read_one(&in[who[i]], handler, ctx);
	}
}

void
loop_read_ticked(struct input *in, int n, loop_handler *handler, void *ctx)
{
	for (int i = 0; i < n; i++)
		if (in[i].ops->fd(&in[i]) < 0 || in[i].ops->buffered)
			read_one(&in[i], handler, ctx);
}

void
loop_close(struct input *in, int n)
{
	for (int i = 0; i < n; i++)
		if (in[i].ops->close != NULL)
			in[i].ops->close(&in[i]);
}
