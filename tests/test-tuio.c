/* SPDX-License-Identifier: ISC */
/*
 * test-tuio.c - the TUIO input backend, fed real OSC packets over
 * loopback with liblo: poses and losses from frames, late frames and
 * unknown fiducials ignored, sources kept apart, restarts, the silence
 * timeout (both rules also at their edges, without a socket), fingers,
 * malformed packets counted, options.
 *
 * Every wait polls the backend's descriptor against a deadline; the
 * packets of one sender arrive over loopback in the order sent, so a
 * frame sent after a dropped one shows that the dropped one was read.
 *
 * "test-tuio --listen PORT N" is a helper for tests/tuio-oscsend.sh:
 * it opens the backend on PORT (a 100 x 60 stage), prints "listening",
 * then a line per event ("pose main X Y DIR", "lost reactor", and
 * "bad N" when the count of bad packets grows), and exits 0 after N
 * lines, 1 after 5 s, 3 if it cannot open.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "input.h"
#include "input-tuio.h"

#include <sys/types.h>
#include <sys/socket.h>
#include <netinet/in.h>
#include <arpa/inet.h>

#include <errno.h>
#include <math.h>
#include <poll.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <lo/lo.h>

#include <setjmp.h>
#include <cmocka.h>

#define STAGE_W		100.0
#define STAGE_H		60.0
#define WAIT_MS		2000	/* for what must arrive */
#define EPS		1e-4	/* poses went through float32 */
#define PI		3.14159265358979323846

struct fx {
	struct input in;
	int port;
	lo_address to;
	struct input_event ev[64];
	int nev;
};

/* An object in a frame. */
struct obj {
	int32_t session, fiducial;
	float x, y, a;
};

static double
now_ms(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static int
open_at(struct input *in, const char *options, char *err, size_t errlen)
{
	memset(in, 0, sizeof *in);
	in->ops = &input_tuio_ops;
	in->stage_w = STAGE_W;
	in->stage_h = STAGE_H;
	in->rate = 40;
	return in->ops->open(in, options, err, errlen);
}

/* Open on a free port near 39000 + pid, with extra options; the port. */
static int
open_free(struct input *in, const char *extra)
{
	char opts[128], err[256] = "";

	for (int i = 0; i < 200; i++) {
		int port = 39000 + (int)((getpid() + i * 7) % 1000);

		snprintf(opts, sizeof opts, "port=%d%s%s", port,
		    *extra != '\0' ? "," : "", extra);
		if (open_at(in, opts, err, sizeof err) == 0)
			return port;
	}
	fail_msg("no free port: %s", err);
	return -1;
}

static int
setup(void **state)
{
	struct fx *fx = calloc(1, sizeof *fx);
	char port[16];

	assert_non_null(fx);
	fx->port = open_free(&fx->in, "");
	snprintf(port, sizeof port, "%d", fx->port);
	fx->to = lo_address_new("127.0.0.1", port);
	assert_non_null(fx->to);
	*state = fx;
	return 0;
}

static int
teardown(void **state)
{
	struct fx *fx = *state;

	fx->in.ops->close(&fx->in);
	lo_address_free(fx->to);
	free(fx);
	return 0;
}

/* Read until done(fx) or the deadline; what done said last. */
static int
wait_until(struct fx *fx, int (*done)(struct fx *, long), long arg, int ms)
{
	double end = now_ms() + ms;

	while (!done(fx, arg)) {
		struct pollfd p = { .fd = fx->in.ops->fd(&fx->in),
		    .events = POLLIN };
		double left = end - now_ms();
		int n;

		if (left <= 0)
			return 0;
		if (poll(&p, 1, left > 50 ? 50 : (int)left + 1) > 0) {
			int room = (int)(sizeof fx->ev / sizeof fx->ev[0]) -
			    fx->nev;

			assert_true(room > 0);
			n = fx->in.ops->read(&fx->in, fx->ev + fx->nev, room);
			assert_in_range(n, 0, room);
			fx->nev += n;
		}
	}
	return 1;
}

static int
have_events(struct fx *fx, long n)
{
	return fx->nev >= n;
}

static int
have_bad(struct fx *fx, long n)
{
	return fx->in.bad >= n;
}

static void
wait_events(struct fx *fx, int n)
{
	if (!wait_until(fx, have_events, n, WAIT_MS))
		fail_msg("%d event(s) after %d ms, wanted %d", fx->nev,
		    WAIT_MS, n);
}

static void
wait_bad(struct fx *fx, long n)
{
	if (!wait_until(fx, have_bad, n, WAIT_MS))
		fail_msg("bad %ld after %d ms, wanted %ld", fx->in.bad,
		    WAIT_MS, n);
}

static lo_message
msg_set(const struct obj *o)
{
	lo_message m = lo_message_new();

	lo_message_add_string(m, "set");
	lo_message_add_int32(m, o->session);
	lo_message_add_int32(m, o->fiducial);
	lo_message_add_float(m, o->x);
	lo_message_add_float(m, o->y);
	lo_message_add_float(m, o->a);
	for (int i = 0; i < 5; i++)	/* X Y A m r */
		lo_message_add_float(m, 0);
	return m;
}

static lo_message
msg_fseq(int32_t f)
{
	lo_message m = lo_message_new();

	lo_message_add_string(m, "fseq");
	lo_message_add_int32(m, f);
	return m;
}

/*
 * Send a frame as TUIO does: one bundle of source, alive (the sessions
 * given, or those of the objects when nalive is -1), sets, fseq.
 */
static void
send_frame(struct fx *fx, int32_t fseq, const struct obj *o, int n,
    const int32_t *alive, int nalive)
{
	lo_bundle b = lo_bundle_new(LO_TT_IMMEDIATE);
	lo_message m;

	m = lo_message_new();
	lo_message_add_string(m, "source");
	lo_message_add_string(m, "test-tuio@127.0.0.1");
	lo_bundle_add_message(b, "/tuio/2Dobj", m);
	m = lo_message_new();
	lo_message_add_string(m, "alive");
	if (nalive < 0)
		for (int i = 0; i < n; i++)
			lo_message_add_int32(m, o[i].session);
	for (int i = 0; i < nalive; i++)
		lo_message_add_int32(m, alive[i]);
	lo_bundle_add_message(b, "/tuio/2Dobj", m);
	for (int i = 0; i < n; i++)
		lo_bundle_add_message(b, "/tuio/2Dobj", msg_set(&o[i]));
	lo_bundle_add_message(b, "/tuio/2Dobj", msg_fseq(fseq));
	assert_true(lo_send_bundle(fx->to, b) > 0);
	lo_bundle_free_recursive(b);
}

/* Send one message, not in a bundle. */
static void
send_msg(struct fx *fx, const char *path, lo_message m)
{
	assert_true(lo_send_message(fx->to, path, m) > 0);
	lo_message_free(m);
}

static void
send_raw(struct fx *fx, const void *data, size_t len)
{
	struct sockaddr_in sin = { .sin_family = AF_INET };
	int s = socket(AF_INET, SOCK_DGRAM, 0);

	assert_true(s >= 0);
	sin.sin_port = htons((uint16_t)fx->port);
	sin.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
	assert_int_equal(sendto(s, data, len, 0, (struct sockaddr *)&sin,
	    sizeof sin), (ssize_t)len);
	close(s);
}

static void
assert_pose(const struct input_event *ev, enum input_who who, double x,
    double y, double dir)
{
	assert_int_equal(ev->type, INPUT_POSE);
	assert_int_equal(ev->who, who);
	if (fabs(ev->pose.x - x) > EPS || fabs(ev->pose.y - y) > EPS ||
	    fabs(ev->pose.dir - dir) > EPS)
		fail_msg("pose %g %g %g, wanted %g %g %g", ev->pose.x,
		    ev->pose.y, ev->pose.dir, x, y, dir);
}

/* The first event for who, or NULL. */
static const struct input_event *
event_of(const struct fx *fx, enum input_who who)
{
	for (int i = 0; i < fx->nev; i++)
		if (fx->ev[i].who == who)
			return &fx->ev[i];
	return NULL;
}

static void
test_frame_gives_poses(void **state)
{
	struct fx *fx = *state;
	const struct obj o[] = {
		{ 10, 0, 0.25f, 0.5f, 0.5f },
		{ 11, 1, 0.75f, 0.25f, -1.0f },
	};

	send_frame(fx, 1, o, 2, NULL, -1);
	wait_events(fx, 2);
	assert_int_equal(fx->nev, 2);
	assert_non_null(event_of(fx, INPUT_MAIN));
	assert_non_null(event_of(fx, INPUT_REACTOR));
	/* x * w, (1 - y) * h, and the angle turned counter-clockwise. */
	assert_pose(event_of(fx, INPUT_MAIN), INPUT_MAIN, 25, 30, -0.5);
	assert_pose(event_of(fx, INPUT_REACTOR), INPUT_REACTOR, 75, 45, 1.0);
	assert_int_equal(fx->in.bad, 0);
}

static void
test_angle_wrapped(void **state)
{
	struct fx *fx = *state;
	const struct obj o = { 3, 0, 0, 1, 4.0f };	/* -4 rad: 2pi - 4 */

	send_frame(fx, 1, &o, 1, NULL, -1);
	wait_events(fx, 1);
	assert_pose(&fx->ev[0], INPUT_MAIN, 0, 0, 2 * PI - 4.0);
}

static void
test_gone_from_alive_is_lost(void **state)
{
	struct fx *fx = *state;
	const struct obj o[] = {
		{ 10, 0, 0.5f, 0.5f, 0 },
		{ 11, 1, 0.5f, 0.5f, 0 },
	};
	const int32_t still[] = { 11 };

	send_frame(fx, 1, o, 2, NULL, -1);
	wait_events(fx, 2);
	fx->nev = 0;
	/* The main character's object leaves; the reactor's stays put. */
	send_frame(fx, 2, NULL, 0, still, 1);
	wait_events(fx, 1);
	assert_int_equal(fx->ev[0].type, INPUT_LOST);
	assert_int_equal(fx->ev[0].who, INPUT_MAIN);
	/* Then the reactor's, and nothing is lost twice. */
	send_frame(fx, 3, NULL, 0, NULL, 0);
	wait_events(fx, 2);
	assert_int_equal(fx->ev[1].type, INPUT_LOST);
	assert_int_equal(fx->ev[1].who, INPUT_REACTOR);
	send_frame(fx, 4, NULL, 0, NULL, 0);
	send_frame(fx, 5, &o[0], 1, NULL, -1);
	wait_events(fx, 3);
	assert_int_equal(fx->nev, 3);
	assert_pose(&fx->ev[2], INPUT_MAIN, 50, 30, 0);
}

static void
test_new_object_takes_over(void **state)
{
	struct fx *fx = *state;
	const struct obj first = { 10, 0, 0.1f, 0.1f, 0 };
	const struct obj again = { 12, 0, 0.2f, 0.2f, 0 };

	send_frame(fx, 1, &first, 1, NULL, -1);
	wait_events(fx, 1);
	/* The marker was lost and found again in one frame: no loss. */
	send_frame(fx, 2, &again, 1, NULL, -1);
	wait_events(fx, 2);
	assert_pose(&fx->ev[1], INPUT_MAIN, 20, 48, 0);
	/* A second copy of fiducial 0 does not steal the character. */
	const struct obj copy = { 13, 0, 0.9f, 0.9f, 0 };
	const struct obj both[] = { again, copy };
	struct obj moved = again;

	send_frame(fx, 3, both, 2, NULL, -1);
	moved.x = 0.3f;
	send_frame(fx, 4, &moved, 1, (const int32_t[]){ 12, 13 }, 2);
	wait_events(fx, 4);
	assert_int_equal(fx->nev, 4);
	assert_pose(&fx->ev[2], INPUT_MAIN, 20, 48, 0);
	assert_pose(&fx->ev[3], INPUT_MAIN, 30, 48, 0);
}

/*
 * Frames numbered fseq[0 .. n) of fiducial 0 moving right, the ith at x
 * = x0 + i / 10; then the main character's poses are those at x[0 .. nx).
 */
static void
play(struct fx *fx, const int32_t *fseq, int n, float x0, const double *x,
    int nx)
{
	struct obj o = { 10, 0, 0, 0.5f, 0 };

	for (int i = 0; i < n; i++) {
		o.x = x0 + 0.1f * (float)i;
		send_frame(fx, fseq[i], &o, 1, NULL, -1);
	}
	wait_events(fx, nx);
	assert_int_equal(fx->nev, nx);
	for (int i = 0; i < nx; i++)
		assert_pose(&fx->ev[i], INPUT_MAIN, x[i], 30, 0);
	fx->nev = 0;
}

static void
test_late_frame_dropped(void **state)
{
	struct fx *fx = *state;

	/* 9 late: dropped; 10 the same: taken; -1 no sequence: taken. */
	play(fx, (const int32_t[]){ 10, 9, 10, -1, 11 }, 5, 0.1f,
	    (const double[]){ 10, 30, 40, 50 }, 4);
	/* A late frame's alive is dropped too: no loss from it. */
	send_frame(fx, 5, NULL, 0, NULL, 0);
	play(fx, (const int32_t[]){ 12 }, 1, 0.6f, (const double[]){ 60 },
	    1);
	assert_int_equal(fx->in.bad, 0);
}

/*
 * The late rule at its edge, through the socket: after fseq 100, frames
 * 7 and 8 back are late and dropped, 9 back is the tracker restarted and
 * taken at once, and so are the frames after it; a frame sent after
 * them shows that nothing else came.
 */
static void
test_late_and_restart_edges(void **state)
{
	struct fx *fx = *state;

	play(fx, (const int32_t[]){ 100, 93, 92, 91, 92, 93 }, 6, 0.1f,
	    (const double[]){ 10, 40, 50, 60 }, 4);
}

/* The same rule, without a socket, across the whole range of fseq. */
static void
test_order_rule(void **state)
{
	(void)state;
	assert_int_equal(tuio_order(100, 100), TUIO_TAKEN);
	assert_int_equal(tuio_order(100, 101), TUIO_TAKEN);
	assert_int_equal(tuio_order(100, 99), TUIO_DROPPED);
	assert_int_equal(tuio_order(100, 100 - TUIO_LATE + 1), TUIO_DROPPED);
	assert_int_equal(tuio_order(100, 100 - TUIO_LATE), TUIO_DROPPED);
	assert_int_equal(tuio_order(100, 100 - TUIO_LATE - 1),
	    TUIO_RESTARTED);
	assert_int_equal(tuio_order(INT32_MAX, INT32_MIN), TUIO_RESTARTED);
	assert_int_equal(tuio_order(INT32_MIN, INT32_MAX), TUIO_TAKEN);
}

/*
 * Silence: a source is silent from exactly the timeout after its last
 * frame, not a hair before (the clock's own values, not a sleep).
 */
static void
test_silence_rule(void **state)
{
	(void)state;
	assert_false(tuio_silent(10, nextafter(10.25, 0), 0.25));
	assert_true(tuio_silent(10, 10.25, 0.25));
	assert_true(tuio_silent(10, nextafter(10.25, 11), 0.25));
	assert_false(tuio_silent(10, 10, 0.25));
	assert_false(tuio_silent(1e6, 1e6 + 0.2, 0.25));
	assert_true(tuio_silent(1e6, 1e6 + 0.25, 0.25));
}

static void
test_tracker_restart_accepted(void **state)
{
	struct fx *fx = *state;
	struct obj o = { 10, 0, 0.1f, 0.5f, 0 };

	send_frame(fx, 5000, &o, 1, NULL, -1);
	o.x = 0.2f;
	send_frame(fx, 1, &o, 1, NULL, -1);	/* far back: a new run */
	o.x = 0.3f;
	send_frame(fx, 2, &o, 1, NULL, -1);
	wait_events(fx, 3);
	assert_pose(&fx->ev[1], INPUT_MAIN, 20, 30, 0);
	assert_pose(&fx->ev[2], INPUT_MAIN, 30, 30, 0);
}

static void
test_unknown_fiducial_ignored(void **state)
{
	struct fx *fx = *state;
	const struct obj other = { 20, 7, 0.5f, 0.5f, 0 };
	const struct obj o = { 21, 1, 1, 0, 0 };

	send_frame(fx, 1, &other, 1, NULL, -1);
	send_frame(fx, 2, &o, 1, (const int32_t[]){ 20, 21 }, 2);
	wait_events(fx, 1);
	assert_int_equal(fx->nev, 1);
	assert_pose(&fx->ev[0], INPUT_REACTOR, 100, 60, 0);
	assert_int_equal(fx->in.bad, 0);
}

static void
test_loose_messages_framed_by_fseq(void **state)
{
	struct fx *fx = *state;
	const struct obj o = { 10, 0, 0.5f, 0.5f, 0 };
	lo_message m = lo_message_new();

	lo_message_add_string(m, "alive");
	lo_message_add_int32(m, 10);
	send_msg(fx, "/tuio/2Dobj", m);
	send_msg(fx, "/tuio/2Dobj", msg_set(&o));
	/* Not yet: a marker (a bad packet) shows the set was read. */
	send_msg(fx, "/not/tuio", lo_message_new());
	wait_bad(fx, 1);
	assert_int_equal(fx->nev, 0);
	send_msg(fx, "/tuio/2Dobj", msg_fseq(1));
	wait_events(fx, 1);
	assert_pose(&fx->ev[0], INPUT_MAIN, 50, 30, 0);
}

/* What liblo's oscsendfile replays: frames with no fseq, taken whole. */
static void
test_bundle_without_fseq_taken(void **state)
{
	struct fx *fx = *state;
	const struct obj o = { 10, 0, 0.5f, 0.5f, 0 };
	lo_bundle b = lo_bundle_new(LO_TT_IMMEDIATE);

	lo_bundle_add_message(b, "/tuio/2Dobj", msg_set(&o));
	assert_true(lo_send_bundle(fx->to, b) > 0);
	lo_bundle_free_recursive(b);
	wait_events(fx, 1);
	assert_pose(&fx->ev[0], INPUT_MAIN, 50, 30, 0);
	assert_int_equal(fx->in.bad, 0);
}

/* A bundle of one profile's frame from a named source. */
static void
send_named(struct fx *fx, const char *path, const char *source,
    int32_t fseq, lo_message set, int32_t alive)
{
	lo_bundle b = lo_bundle_new(LO_TT_IMMEDIATE);
	lo_message m = lo_message_new();

	lo_message_add_string(m, "source");
	lo_message_add_string(m, source);
	lo_bundle_add_message(b, path, m);
	m = lo_message_new();
	lo_message_add_string(m, "alive");
	lo_message_add_int32(m, alive);
	lo_bundle_add_message(b, path, m);
	lo_bundle_add_message(b, path, set);
	lo_bundle_add_message(b, path, msg_fseq(fseq));
	assert_true(lo_send_bundle(fx->to, b) > 0);
	lo_bundle_free_recursive(b);
}

/* Two trackers, one address: their alive lists and fseqs do not mix. */
static void
test_sources_kept_apart(void **state)
{
	struct fx *fx = *state;
	const struct obj a = { 7, 0, 0.1f, 0.5f, 0 };
	const struct obj b = { 7, 1, 0.9f, 0.5f, 0 };

	send_named(fx, "/tuio/2Dobj", "a@host", 100, msg_set(&a), 7);
	send_named(fx, "/tuio/2Dobj", "b@host", 97, msg_set(&b), 7);
	wait_events(fx, 2);
	assert_pose(event_of(fx, INPUT_MAIN), INPUT_MAIN, 10, 30, 0);
	assert_pose(event_of(fx, INPUT_REACTOR), INPUT_REACTOR, 90, 30, 0);
	/* b's session 7 is not a's: a's stays, and b's next frame counts. */
	const struct obj b2 = { 7, 1, 0.8f, 0.5f, 0 };

	send_named(fx, "/tuio/2Dobj", "b@host", 98, msg_set(&b2), 7);
	wait_events(fx, 3);
	assert_pose(&fx->ev[2], INPUT_REACTOR, 80, 30, 0);
	assert_int_equal(fx->in.bad, 0);
}

/* A session id back on another fiducial is another object. */
static void
test_session_on_other_fiducial(void **state)
{
	struct fx *fx = *state;
	const struct obj o[] = {
		{ 10, 0, 0.1f, 0.5f, 0 }, { 11, 1, 0.2f, 0.5f, 0 },
	};
	const struct obj swapped[] = {
		{ 11, 0, 0.3f, 0.5f, 0 }, { 10, 1, 0.4f, 0.5f, 0 },
	};

	send_frame(fx, 5000, o, 2, NULL, -1);
	wait_events(fx, 2);
	send_frame(fx, 1, swapped, 2, NULL, -1);	/* restarted */
	wait_events(fx, 4);
	for (int i = 2; i < 4; i++)
		assert_pose(&fx->ev[i], fx->ev[i].who, fx->ev[i].who ==
		    INPUT_MAIN ? 30 : 40, 30, 0);
	assert_int_not_equal(fx->ev[2].who, fx->ev[3].who);
}

/* The fixture's backend opened again with options, and sent to. */
static void
reopen(struct fx *fx, const char *options)
{
	char port[16];

	fx->in.ops->close(&fx->in);
	fx->port = open_free(&fx->in, options);
	snprintf(port, sizeof port, "%d", fx->port);
	lo_address_free(fx->to);
	fx->to = lo_address_new("127.0.0.1", port);
	assert_non_null(fx->to);
}

/* A tracker that falls silent: lost after the timeout, with no packet. */
static void
test_silence_is_lost(void **state)
{
	struct fx *fx = *state;
	const struct obj o = { 10, 0, 0.5f, 0.5f, 0 };
	double start;

	reopen(fx, "timeout=0.1");
	send_frame(fx, 1, &o, 1, NULL, -1);
	wait_events(fx, 1);
	start = now_ms();
	wait_events(fx, 2);
	assert_int_equal(fx->ev[1].type, INPUT_LOST);
	assert_int_equal(fx->ev[1].who, INPUT_MAIN);
	assert_true(now_ms() - start > 50);
	/* Back: followed again. */
	send_frame(fx, 2, &o, 1, NULL, -1);
	wait_events(fx, 3);
	assert_pose(&fx->ev[2], INPUT_MAIN, 50, 30, 0);
}

/*
 * A tracker whose frames wait unread behind another's is not silent: a
 * busy machine that kept the front end off the CPU past the timeout has
 * a backlog, and a read with room for only part of it must not time out
 * the tracker whose frame is further back (tuio-live.sh lost a row so).
 */
static void
test_backlog_not_timed_out(void **state)
{
	struct fx *fx = *state;
	const struct obj b = { 7, 1, 0.9f, 0.5f, 0 };
	const struct obj b2 = { 7, 1, 0.8f, 0.5f, 0 };
	struct input_event ev[8];
	double end;
	int n, reactor_lost = 0, a_poses = 0, last_b = -1;

	reopen(fx, "timeout=0.1");
	send_named(fx, "/tuio/2Dobj", "b@host", 1, msg_set(&b), 7);
	wait_events(fx, 1);
	assert_pose(&fx->ev[0], INPUT_REACTOR, 90, 30, 0);
	/* 40 frames of a, each a move of the main character, then b's. */
	for (int i = 0; i < 40; i++) {
		const struct obj a = { 3, 0, 0.1f + 0.01f * (float)i, 0.5f, 0 };

		send_named(fx, "/tuio/2Dobj", "a@host", 1 + i, msg_set(&a), 3);
	}
	send_named(fx, "/tuio/2Dobj", "b@host", 2, msg_set(&b2), 7);
	/* The front end is away for longer than the timeout. */
	nanosleep(&(struct timespec){ 0, 200 * 1000 * 1000 }, NULL);
	end = now_ms() + WAIT_MS;
	do {
		/* Room for a few events a read: the backlog takes several. */
		n = fx->in.ops->read(&fx->in, ev, 8);
		for (int i = 0; i < n; i++) {
			if (ev[i].who == INPUT_REACTOR &&
			    ev[i].type == INPUT_LOST)
				reactor_lost++;
			else if (ev[i].who == INPUT_REACTOR)
				last_b = (int)lround(ev[i].pose.x);
			else if (ev[i].type == INPUT_POSE)
				a_poses++;
		}
	} while ((last_b != 80 || a_poses < 40) && now_ms() < end);
	assert_int_equal(a_poses, 40);
	assert_int_equal(last_b, 80);
	if (reactor_lost != 0)
		fail_msg("b timed out behind a's frames (%d lost)",
		    reactor_lost);
	/* Then silence: both are lost after the timeout, as before. */
	fx->nev = 0;
	wait_events(fx, 2);
	assert_int_equal(fx->ev[0].type, INPUT_LOST);
	assert_int_equal(fx->ev[1].type, INPUT_LOST);
}

/* The 1€ filter smooths the look the short way round, across pi too. */
static void
test_filter_wraps_the_look(void **state)
{
	struct fx *fx = *state;
	struct obj o = { 10, 0, 0.5f, 0.5f, -3.1f };	/* look 3.1 */

	reopen(fx, "filter");
	send_frame(fx, 1, &o, 1, NULL, -1);
	wait_events(fx, 1);
	o.a = 3.1f;					/* look -3.1 */
	for (int f = 2; f < 8; f++) {
		send_frame(fx, f, &o, 1, NULL, -1);
		wait_events(fx, f);
	}
	/* Between 3.1 and -3.1 through pi, never through 0. */
	for (int i = 0; i < fx->nev; i++)
		if (fabs(fx->ev[i].pose.dir) < 3.0)
			fail_msg("look %g in event %d", fx->ev[i].pose.dir, i);
	/* And it went up from 3.1, towards pi and past it. */
	assert_true(fx->ev[fx->nev - 1].pose.dir > fx->ev[0].pose.dir + 1e-3 ||
	    fx->ev[fx->nev - 1].pose.dir < 0);
}

static lo_message
msg_cur(int32_t session, float x, float y)
{
	lo_message m = lo_message_new();

	lo_message_add_string(m, "set");
	lo_message_add_int32(m, session);
	lo_message_add_float(m, x);
	lo_message_add_float(m, y);
	for (int i = 0; i < 3; i++)	/* X Y m */
		lo_message_add_float(m, 0);
	return m;
}

/* With main=finger a finger drives the main character; a bad one counts. */
static void
test_finger_drives_main(void **state)
{
	struct fx *fx = *state;
	lo_message m;

	reopen(fx, "main=finger");
	send_named(fx, "/tuio/2Dcur", "touch@host", 1, msg_cur(3, 0.5f, 0.5f),
	    3);
	wait_events(fx, 1);
	assert_pose(&fx->ev[0], INPUT_MAIN, 50, 30, 0);
	/* It looks where it goes: right and up is pi/4. */
	send_named(fx, "/tuio/2Dcur", "touch@host", 2, msg_cur(3, 0.6f,
	    0.5f - 1.0f / 6), 3);
	wait_events(fx, 2);
	assert_pose(&fx->ev[1], INPUT_MAIN, 60, 40, PI / 4);
	m = lo_message_new();
	lo_message_add_string(m, "set");
	lo_message_add_int32(m, 3);
	lo_message_add_int32(m, 0);		/* an object's set */
	send_msg(fx, "/tuio/2Dcur", m);
	wait_bad(fx, 1);
}

/* Fingers are not characters unless asked; blobs never. */
static void
test_other_profiles_ignored(void **state)
{
	struct fx *fx = *state;
	lo_bundle b = lo_bundle_new(LO_TT_IMMEDIATE);
	lo_message m = lo_message_new();
	const struct obj o = { 10, 0, 0.5f, 0.5f, 0 };

	/* reacTIVision sends finger (2Dcur) frames beside the objects. */
	lo_message_add_string(m, "alive");
	lo_message_add_int32(m, 99);
	lo_bundle_add_message(b, "/tuio/2Dcur", m);
	lo_bundle_add_message(b, "/tuio/2Dcur", msg_cur(99, 0.5f, 0.5f));
	lo_bundle_add_message(b, "/tuio/2Dcur", msg_fseq(1));
	lo_bundle_add_message(b, "/tuio/2Dblb", msg_fseq(1));
	assert_true(lo_send_bundle(fx->to, b) > 0);
	lo_bundle_free_recursive(b);
	send_frame(fx, 1, &o, 1, NULL, -1);
	wait_events(fx, 1);
	assert_int_equal(fx->nev, 1);
	assert_int_equal(fx->in.bad, 0);
}

/* Send each malformed packet; each is one bad, none an event. */
static void
test_malformed_counted(void **state)
{
	struct fx *fx = *state;
	unsigned char junk[256];
	uint32_t r = 12345;
	lo_message m;
	struct obj o = { 10, 0, 0.5f, 0.5f, 0 };
	long bad = 0;

	for (size_t i = 0; i < sizeof junk; i++) {
		r = r * 1103515245u + 12345u;
		junk[i] = (unsigned char)(r >> 16);
	}
	junk[0] = 0xff;		/* neither an address nor "#bundle" */
	send_raw(fx, junk, sizeof junk);
	wait_bad(fx, ++bad);
	send_raw(fx, "#bundle", 8);	/* no time tag */
	wait_bad(fx, ++bad);
	send_raw(fx, "/tuio/2Dobj\0,s\0\0", 16);	/* string missing */
	wait_bad(fx, ++bad);

	send_msg(fx, "/some/where", msg_fseq(1));	/* unknown address */
	wait_bad(fx, ++bad);

	m = lo_message_new();			/* "sis" for a set */
	lo_message_add_string(m, "set");
	lo_message_add_int32(m, 10);
	lo_message_add_string(m, "0.5");
	send_msg(fx, "/tuio/2Dobj", m);
	wait_bad(fx, ++bad);

	m = lo_message_new();			/* doubles for floats */
	lo_message_add_string(m, "set");
	lo_message_add_int32(m, 10);
	lo_message_add_int32(m, 0);
	for (int i = 0; i < 8; i++)
		lo_message_add_double(m, 0.5);
	send_msg(fx, "/tuio/2Dobj", m);
	wait_bad(fx, ++bad);

	m = lo_message_new();			/* an unknown command */
	lo_message_add_string(m, "jump");
	send_msg(fx, "/tuio/2Dobj", m);
	wait_bad(fx, ++bad);

	m = lo_message_new();			/* alive with a string */
	lo_message_add_string(m, "alive");
	lo_message_add_string(m, "10");
	send_msg(fx, "/tuio/2Dobj", m);
	wait_bad(fx, ++bad);

	m = lo_message_new();			/* fseq with no number */
	lo_message_add_string(m, "fseq");
	send_msg(fx, "/tuio/2Dobj", m);
	wait_bad(fx, ++bad);

	send_msg(fx, "/tuio/2Dobj", lo_message_new());	/* no command */
	wait_bad(fx, ++bad);

	/* Out of range and not finite, each in an otherwise good frame. */
	const float nasty[][3] = {
		{ 1.5f, 0.5f, 0 }, { -0.1f, 0.5f, 0 }, { 0.5f, 1.01f, 0 },
		{ NAN, 0.5f, 0 }, { 0.5f, INFINITY, 0 }, { 0.5f, 0.5f, NAN },
		{ 0.5f, 0.5f, -INFINITY },
	};
	for (size_t i = 0; i < sizeof nasty / sizeof nasty[0]; i++) {
		struct obj n = { 10, 0, nasty[i][0], nasty[i][1],
		    nasty[i][2] };

		send_frame(fx, (int32_t)i + 1, &n, 1, NULL, -1);
		wait_bad(fx, ++bad);
	}
	assert_int_equal(fx->nev, 0);
	assert_int_equal(fx->in.bad, bad);

	/* And the backend still works. */
	o.x = 0.75f;
	send_frame(fx, 100, &o, 1, NULL, -1);
	wait_events(fx, 1);
	assert_int_equal(fx->nev, 1);
	assert_pose(&fx->ev[0], INPUT_MAIN, 75, 30, 0);
	assert_int_equal(fx->in.bad, bad);
}

static void
test_flood_does_not_stick(void **state)
{
	struct fx *fx = *state;
	const struct obj o = { 10, 0, 0.5f, 0.5f, 0 };
	struct input_event ev[8];
	double end;
	int n;

	/* More than one read takes, fewer than the socket holds. */
	for (int i = 0; i < 150; i++)
		send_raw(fx, "garbage", 7);
	send_frame(fx, 1, &o, 1, NULL, -1);
	/* Each read returns; all are read in a bounded number of calls. */
	end = now_ms() + WAIT_MS;
	do {
		n = fx->in.ops->read(&fx->in, ev, 8);
		assert_in_range(n, 0, 1);
		if (n == 1)
			break;
		poll(&(struct pollfd){ .fd = fx->in.ops->fd(&fx->in),
		    .events = POLLIN }, 1, 50);
	} while (now_ms() < end);
	assert_int_equal(n, 1);
	assert_int_equal(fx->in.bad, 150);
	/* Nothing pending: read returns at once with nothing. */
	assert_int_equal(fx->in.ops->read(&fx->in, ev, 8), 0);
}

static void
test_read_small_max(void **state)
{
	struct fx *fx = *state;
	const struct obj o[] = {
		{ 10, 0, 0.5f, 0.5f, 0 },
		{ 11, 1, 0.5f, 0.5f, 0 },
	};
	struct input_event ev;
	double end = now_ms() + WAIT_MS;
	int got = 0;

	send_frame(fx, 1, o, 2, NULL, -1);
	while (got == 0 && now_ms() < end) {
		poll(&(struct pollfd){ .fd = fx->in.ops->fd(&fx->in),
		    .events = POLLIN }, 1, 50);
		got = fx->in.ops->read(&fx->in, &ev, 1);
	}
	assert_int_equal(got, 1);
	assert_int_equal(fx->in.ops->read(&fx->in, &ev, 1), 1);
	assert_int_equal(fx->in.ops->read(&fx->in, &ev, 1), 0);
}

/* The message of an open that must fail. */
static const char *
open_fails(const char *options)
{
	static char err[256];
	struct input in;

	err[0] = '\0';
	if (open_at(&in, options, err, sizeof err) == 0) {
		in.ops->close(&in);
		fail_msg("'%s' opened", options);
	}
	assert_null(in.priv);
	assert_true(err[0] != '\0');
	assert_null(strchr(err, '\n'));
	return err;
}

static void
test_options_refused(void **state)
{
	(void)state;
	assert_string_equal(open_fails("port=39999,colour=red"),
	    "unknown option 'colour'");
	assert_non_null(strstr(open_fails("port=0"), "port '0'"));
	assert_non_null(strstr(open_fails("port=65536"), "port '65536'"));
	assert_non_null(strstr(open_fails("port=33x"), "port '33x'"));
	assert_non_null(strstr(open_fails("port="), "port ''"));
	assert_non_null(strstr(open_fails("port=39999,bind=300.1.2.3"),
	    "bind '300.1.2.3'"));
	assert_non_null(strstr(open_fails("port=39999,bind=localhost"),
	    "bind 'localhost'"));
	assert_non_null(strstr(open_fails("port=39999,main=-1"),
	    "main '-1'"));
	assert_non_null(strstr(open_fails("port=39999,reactor=x"),
	    "reactor 'x'"));
	assert_non_null(strstr(open_fails("port=39999,main=2,reactor=2"),
	    "both fiducial 2"));
	assert_non_null(strstr(open_fails("port=39999,reactor=fingers"),
	    "reactor 'fingers'"));
	assert_non_null(strstr(open_fails("port=39999,timeout=0"),
	    "timeout '0'"));
	assert_non_null(strstr(open_fails("port=39999,timeout=1e9"),
	    "timeout '1e9'"));
	assert_non_null(strstr(open_fails("port=39999,beta=x"), "beta 'x'"));
	assert_non_null(strstr(open_fails("port=39999,mincutoff=-2"),
	    "mincutoff '-2'"));
	assert_non_null(strstr(open_fails("bind=127.0.0.1234567890123456789"
	    "0123456789012345678901234567890"), "too long"));
}

static void
test_port_in_use(void **state)
{
	struct fx *fx = *state;
	char opts[32];
	const char *err;

	snprintf(opts, sizeof opts, "port=%d", fx->port);
	err = open_fails(opts);
	assert_non_null(strstr(err, "in use"));
	assert_non_null(strstr(err, "127.0.0.1"));
}

/* Whether /proc/net/udp lists a socket on hexaddr (as it spells it). */
static int
bound_at(const char *hexaddr, int port)
{
	char want[32], line[256];
	FILE *f = fopen("/proc/net/udp", "r");
	int found = 0;

	assert_non_null(f);
	snprintf(want, sizeof want, " %s:%04X ", hexaddr, port);
	while (!found && fgets(line, sizeof line, f) != NULL)
		found = strstr(line, want) != NULL;
	fclose(f);
	return found;
}

static void
test_bind_default_loopback(void **state)
{
	struct fx *fx = *state;
	struct input all;
	int port;

	assert_true(bound_at("0100007F", fx->port));
	assert_false(bound_at("00000000", fx->port));
	/* Every address only when asked. */
	port = open_free(&all, "bind=0.0.0.0");
	assert_true(bound_at("00000000", port));
	all.ops->close(&all);
}

static void
test_registered(void **state)
{
	(void)state;
	assert_ptr_equal(input_find("tuio"), &input_tuio_ops);
	assert_non_null(strstr(input_tuio_ops.help, "port="));
	assert_non_null(input_tuio_ops.close);
}

/* The helper for tests/tuio-oscsend.sh; see the top of the file. */
static int
listen_main(const char *port, const char *count)
{
	static const char *const who[] = { "main", "reactor" };
	struct input in;
	struct input_event ev[16];
	char opts[64], err[256];
	double end = now_ms() + 5000;
	long want = atol(count), lines = 0, bad = 0;

	snprintf(opts, sizeof opts, "port=%s", port);
	if (open_at(&in, opts, err, sizeof err) != 0) {
		fprintf(stderr, "test-tuio: %s\n", err);
		return 3;
	}
	printf("listening\n");
	fflush(stdout);
	while (lines < want && now_ms() < end) {
		struct pollfd p = { .fd = in.ops->fd(&in), .events = POLLIN };
		int n;

		if (poll(&p, 1, 50) <= 0)
			continue;
		n = in.ops->read(&in, ev, 16);
		for (int i = 0; i < n; i++, lines++)
			if (ev[i].type == INPUT_POSE)
				printf("pose %s %.4f %.4f %.4f\n",
				    who[ev[i].who], ev[i].pose.x, ev[i].pose.y,
				    ev[i].pose.dir);
			else
				printf("lost %s\n", who[ev[i].who]);
		if (in.bad != bad) {
			bad = in.bad;
			printf("bad %ld\n", bad);
			lines++;
		}
		fflush(stdout);
	}
	in.ops->close(&in);
	return lines >= want ? 0 : 1;
}

int
main(int argc, char **argv)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_frame_gives_poses,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_angle_wrapped,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_gone_from_alive_is_lost,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_new_object_takes_over,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_late_frame_dropped,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_late_and_restart_edges,
		    setup, teardown),
		cmocka_unit_test(test_order_rule),
		cmocka_unit_test(test_silence_rule),
		cmocka_unit_test_setup_teardown(test_tracker_restart_accepted,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_unknown_fiducial_ignored,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(
		    test_loose_messages_framed_by_fseq, setup, teardown),
		cmocka_unit_test_setup_teardown(
		    test_bundle_without_fseq_taken, setup, teardown),
		cmocka_unit_test_setup_teardown(test_sources_kept_apart,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(
		    test_session_on_other_fiducial, setup, teardown),
		cmocka_unit_test_setup_teardown(test_backlog_not_timed_out,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_silence_is_lost,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_finger_drives_main,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_filter_wraps_the_look,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_other_profiles_ignored,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_malformed_counted,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_flood_does_not_stick,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_read_small_max,
		    setup, teardown),
		cmocka_unit_test(test_options_refused),
		cmocka_unit_test_setup_teardown(test_port_in_use,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_bind_default_loopback,
		    setup, teardown),
		cmocka_unit_test(test_registered),
	};

	if (argc == 4 && strcmp(argv[1], "--listen") == 0)
		return listen_main(argv[2], argv[3]);
	return cmocka_run_group_tests(tests, NULL, NULL);
}
