/* SPDX-License-Identifier: ISC */
/*
 * test-loop.c - the real-time loop's input half: a polled input is read
 * when its descriptor has something, an input without a descriptor on
 * every tick, and so is one that queues input of its own (curses, which
 * takes in a resize while it draws and says so only by a queued
 * KEY_RESIZE), though nothing arrives on its descriptor.  And the lines
 * input on a flood: a bounded amount a tick, standard input's flags left
 * as they were.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <fcntl.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "loop.h"
#include "clock.h"

/* A fake backend: a pipe to poll, and events queued beside it. */
struct fake {
	int fds[2];		/* the pipe: [0] polled, [1] written */
	int use_fd;		/* 0: no descriptor, read every tick */
	int queued;		/* events waiting in the backend itself */
	int reads;		/* calls of read */
};

static int
fake_fd(struct input *in)
{
	struct fake *f = in->priv;

	return f->use_fd ? f->fds[0] : -1;
}

/* What the backend has queued, a resize each. */
static int
fake_read(struct input *in, struct input_event *ev, int max)
{
	struct fake *f = in->priv;
	int n = 0;

	f->reads++;
	while (n < max && f->queued > 0) {
		ev[n++] = (struct input_event){ .type = INPUT_RESIZE };
		f->queued--;
	}
	return n;
}

/* The queue, then a byte of the pipe as a key (called once poll says so). */
static int
fake_read_pipe(struct input *in, struct input_event *ev, int max)
{
	struct fake *f = in->priv;
	char c;
	int n = fake_read(in, ev, max);

	if (n < max && read(f->fds[0], &c, 1) == 1)
		ev[n++] = (struct input_event){ .type = INPUT_KEY, .key = c };
	return n;
}

static const struct input_ops plain_ops = {
	.name = "plain", .fd = fake_fd, .read = fake_read,
};
static const struct input_ops buffered_ops = {
	.name = "buffered", .fd = fake_fd, .read = fake_read, .buffered = 1,
};
static const struct input_ops pipe_ops = {
	.name = "pipe", .fd = fake_fd, .read = fake_read_pipe,
};

static int events;

static void
count(void *ctx, struct input *in, const struct input_event *ev)
{
	(void)ctx;
	(void)in;
	(void)ev;
	events++;
}

static void
fake_open(struct fake *f, struct input *in, const struct input_ops *ops,
    int use_fd)
{
	f->use_fd = use_fd;
	f->queued = 0;
	f->reads = 0;
	assert_int_equal(pipe(f->fds), 0);
	*in = (struct input){ .ops = ops, .priv = f };
}

static void
fake_close(struct fake *f)
{
	close(f->fds[0]);
	close(f->fds[1]);
}

/*
 * A queued resize reaches the handler on the tick after it, though the
 * descriptor stays empty: before input_ops.buffered, a resize that
 * ncurses took in while drawing waited for the next key, and the
 * interface said "too small" at 80x24 until then.
 */
static void
test_buffered_input_read_every_tick(void **state)
{
	struct fake fb, fp;
	struct input in[2];
	volatile sig_atomic_t stop = 0;

	(void)state;
	fake_open(&fb, &in[0], &buffered_ops, 1);
	fake_open(&fp, &in[1], &plain_ops, 1);
	fb.queued = 1;
	fp.queued = 1;
	events = 0;
	loop_pump(in, 2, clock_now() + 0.02, &stop, count, NULL);
	/* Nothing on either pipe: poll wakes neither. */
	assert_int_equal(fb.reads, 0);
	assert_int_equal(fp.reads, 0);
	loop_read_ticked(in, 2, count, NULL);
	assert_int_equal(fb.reads, 1);
	assert_int_equal(fb.queued, 0);
	/* A polled input without a queue of its own is left to poll. */
	assert_int_equal(fp.reads, 0);
	assert_int_equal(events, 1);
	fake_close(&fb);
	fake_close(&fp);
}

/* An input without a descriptor is read on every tick, and only then. */
static void
test_no_descriptor_read_every_tick(void **state)
{
	struct fake f;
	struct input in;
	volatile sig_atomic_t stop = 0;

	(void)state;
	fake_open(&f, &in, &plain_ops, 0);
	f.queued = 2;
	events = 0;
	loop_pump(&in, 1, clock_now() + 0.02, &stop, count, NULL);
	assert_int_equal(f.reads, 0);
	loop_read_ticked(&in, 1, count, NULL);
	loop_read_ticked(&in, 1, count, NULL);
	assert_int_equal(f.reads, 2);
	assert_int_equal(events, 2);
	fake_close(&f);
}

/* A polled input is read as soon as its descriptor has something. */
static void
test_polled_input_read_when_ready(void **state)
{
	struct fake f;
	struct input in;
	volatile sig_atomic_t stop = 0;

	(void)state;
	fake_open(&f, &in, &pipe_ops, 1);
	assert_int_equal(write(f.fds[1], "k", 1), 1);
	events = 0;
	loop_pump(&in, 1, clock_now() + 0.05, &stop, count, NULL);
	assert_true(f.reads >= 1);
	assert_int_equal(events, 1);
	fake_close(&f);
}

/* Bytes waiting in a pipe. */
static int
pending(int fd)
{
	int n = -1;

	assert_int_equal(ioctl(fd, FIONREAD, &n), 0);
	return n;
}

/*
 * Standard input a pipe full of a line with no end: a tick's pump and
 * the tick's read take 8 KiB at most, so the loop keeps its deadline
 * (before, the read went on as long as the flood did: /dev/zero never
 * let it return); and stdin's flags are not changed, for whoever reads
 * it next.
 */
static void
test_lines_flood_bounded_a_tick(void **state)
{
	static char flood[32768];
	volatile sig_atomic_t stop = 0;
	struct input in;
	char err[256];
	int fds[2], saved, flags;
	double t0;

	(void)state;
	assert_int_equal(pipe(fds), 0);
	memset(flood, 'x', sizeof flood);
	assert_int_equal(write(fds[1], flood, sizeof flood),
	    (ssize_t)sizeof flood);
	saved = dup(STDIN_FILENO);
	assert_true(dup2(fds[0], STDIN_FILENO) == STDIN_FILENO);
	flags = fcntl(STDIN_FILENO, F_GETFL);
	in = (struct input){ .ops = &input_lines_ops, .stage_w = 100,
	    .stage_h = 60, .rate = 40 };
	assert_int_equal(in.ops->open(&in, "", err, sizeof err), 0);
	t0 = clock_now();
	loop_pump(&in, 1, t0 + 0.025, &stop, count, NULL);
	assert_true(clock_now() - t0 < 0.5);
	loop_read_ticked(&in, 1, count, NULL);
	assert_true(pending(fds[0]) >= (int)sizeof flood - 8192);
	assert_true(pending(fds[0]) < (int)sizeof flood);
	assert_int_equal(in.bad, 1);	/* the one endless line */
	assert_int_equal(fcntl(STDIN_FILENO, F_GETFL), flags);
	loop_close(&in, 1);
	assert_int_equal(fcntl(STDIN_FILENO, F_GETFL), flags);
	assert_true(dup2(saved, STDIN_FILENO) == STDIN_FILENO);
	close(saved);
	close(fds[0]);
	close(fds[1]);
}

/*
 * A tick is a period after the last one's deadline, even late; fallen
 * behind by more than LOOP_BEHIND_S, the ticks start again from now
 * instead of racing to catch up.
 */
static void
test_next_tick_does_not_catch_up(void **state)
{
	(void)state;
	assert_true(loop_next_tick(10.0, 0.025, 10.0) == 10.025);
	/* Late, but by no more than the limit: the old rhythm holds. */
	assert_true(loop_next_tick(10.0, 0.025, 10.025 + LOOP_BEHIND_S) ==
	    10.025);
	/* Beyond it: a period from now. */
	assert_true(loop_next_tick(10.0, 0.025, 10.6) == 10.6 + 0.025);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_buffered_input_read_every_tick),
		cmocka_unit_test(test_no_descriptor_read_every_tick),
		cmocka_unit_test(test_polled_input_read_when_ready),
		cmocka_unit_test(test_lines_flood_bounded_a_tick),
		cmocka_unit_test(test_next_tick_does_not_catch_up),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
