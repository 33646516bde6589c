/* SPDX-License-Identifier: ISC */
/*
 * tuio-send.c - plays one or more TUIO trackers for the tests, as
 * reacTIVision sends: per frame and profile one bundle "source, alive,
 * set..., fseq", built with liblo's bundle API.  The scenario is read
 * from standard input, a command a line (blank lines and # skipped):
 *
 *   tracker NAME [SOURCE|-]  select tracker NAME, made on first use with
 *                            its own socket; SOURCE is its source message
 *                            (default NAME@127.0.0.1; - for none)
 *   obj S CLASS X Y A [VX VY]  an object (session S, fiducial CLASS) on
 *                            the table, moving VX, VY a frame
 *   cur S X Y [VX VY]        a finger
 *   remove S                 the object or finger S leaves
 *   fseq N                   the tracker's next frame number
 *   nofseq                   its frames carry no fseq (oscsendfile's)
 *   restart                  it restarts: a new socket, so a new address,
 *                            frames from 1, nothing on the table
 *   frames N                 N frames at 40 Hz from every tracker
 *   jitter D                 from now on every frame shakes each place
 *                            by up to D (a tracker's noise; reproducible)
 *   sleep SECONDS            silence
 *   hold                     "holding" on standard output, then frames
 *                            with nothing moving until SIGTERM, so the
 *                            tracker is not silent before the receiver
 *                            stops, however late that comes
 *
 * Usage: tuio-send PORT <SCENARIO.  Exits 1 with a message on a bad line.
 * Two frames sent more than 0.2 s apart (the machine stalled it; sleeps
 * aside) are reported on standard error, "tuio-send: stalled: ...".
 */
#include <errno.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lo/lo.h>

#define TRACKERS	4
#define THINGS		16
#define RATE		40
#define STALL		0.2	/* s between frames reported as a stall */

struct thing {
	int cursor;
	int32_t session, cls;
	double x, y, a, vx, vy;
};

struct tracker {
	char name[32], source[64];
	lo_address to;
	int32_t fseq;
	int nofseq;
	int used_profile[2];	/* obj, cur: once used, sent every frame */
	struct thing thing[THINGS];
	int n;
};

static struct tracker trackers[TRACKERS];
static int ntrackers;
static const char *port;
static double jitter;
static uint32_t seed = 1;
static volatile sig_atomic_t stop;

/* Noise in [-d, d], the same every run. */
static double
noise(double d)
{
	seed = seed * 1103515245u + 12345u;
	return d * ((double)(seed >> 8) / (double)(1u << 24) * 2 - 1);
}

static void
die(int line, const char *what)
{
	fprintf(stderr, "tuio-send: line %d: %s\n", line, what);
	exit(1);
}

static lo_message
str_msg(const char *cmd)
{
	lo_message m = lo_message_new();

	lo_message_add_string(m, cmd);
	return m;
}

static double
clamp01(double v)
{
	return v < 0 ? 0 : v > 1 ? 1 : v;
}

/* One profile's frame of tracker k, as one bundle. */
static void
send_profile(struct tracker *k, int cursor)
{
	const char *path = cursor ? "/tuio/2Dcur" : "/tuio/2Dobj";
	lo_bundle b = lo_bundle_new(LO_TT_IMMEDIATE);
	lo_message m;

	if (k->source[0] != '\0') {
		m = str_msg("source");
		lo_message_add_string(m, k->source);
		lo_bundle_add_message(b, path, m);
	}
	m = str_msg("alive");
	for (int i = 0; i < k->n; i++)
		if (k->thing[i].cursor == cursor)
			lo_message_add_int32(m, k->thing[i].session);
	lo_bundle_add_message(b, path, m);
	for (int i = 0; i < k->n; i++) {
		const struct thing *t = &k->thing[i];

		if (t->cursor != cursor)
			continue;
		m = str_msg("set");
		lo_message_add_int32(m, t->session);
		if (!cursor)
			lo_message_add_int32(m, t->cls);
		lo_message_add_float(m, (float)clamp01(t->x + noise(jitter)));
		lo_message_add_float(m, (float)clamp01(t->y + noise(jitter)));
		if (!cursor)
			lo_message_add_float(m, (float)t->a);
		for (int v = 0; v < (cursor ? 3 : 5); v++)
			lo_message_add_float(m, 0);
		lo_bundle_add_message(b, path, m);
	}
	if (!k->nofseq) {
		m = str_msg("fseq");
		lo_message_add_int32(m, k->fseq);
		lo_bundle_add_message(b, path, m);
	}
	if (lo_send_bundle(k->to, b) < 0)
		fprintf(stderr, "tuio-send: %s\n", lo_address_errstr(k->to));
	lo_bundle_free_recursive(b);
}

static void
add_time(struct timespec *ts, double s)
{
	long ns = ts->tv_nsec + (long)(s * 1e9);

	ts->tv_sec += ns / 1000000000L;
	ts->tv_nsec = ns % 1000000000L;
}

/*
 * The longest gap between two frames' sends, in seconds, over the whole
 * scenario but its sleeps: a loaded machine that stalls this sender
 * for longer than a receiver's timeout makes the receiver lose its
 * objects though nothing is wrong with it.  Reported at the end, so a
 * test can tell such a run from a real loss (tests/tuio-live.sh).
 */
static double worst_gap;
static struct timespec last_send;
static int sent_any;

static double
seconds(const struct timespec *ts)
{
	return (double)ts->tv_sec + (double)ts->tv_nsec * 1e-9;
}

static void
frame_sent(void)
{
	struct timespec now;
	double gap;

	clock_gettime(CLOCK_MONOTONIC, &now);
	gap = seconds(&now) - seconds(&last_send);
	if (sent_any && gap > worst_gap)
		worst_gap = gap;
	last_send = now;
	sent_any = 1;
}

static void
on_term(int sig)
{
	(void)sig;
	stop = 1;
}

/* n frames, or with n < 0 frames of nothing moving until SIGTERM. */
static void
frames(long n)
{
	struct timespec next;

	clock_gettime(CLOCK_MONOTONIC, &next);
	for (long f = 0; n < 0 ? !stop : f < n; f++) {
		frame_sent();
		for (int i = 0; i < ntrackers; i++) {
			struct tracker *k = &trackers[i];

			for (int c = 0; c < 2; c++)
				if (k->used_profile[c])
					send_profile(k, c);
			k->fseq++;
			for (int j = 0; j < k->n && n >= 0; j++) {
				struct thing *t = &k->thing[j];

				t->x = clamp01(t->x + t->vx);
				t->y = clamp01(t->y + t->vy);
			}
		}
		add_time(&next, 1.0 / RATE);
		while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next,
		    NULL) == EINTR && !stop)
			continue;
	}
}

static struct tracker *
tracker(const char *name, const char *source, int line)
{
	struct tracker *k;

	for (int i = 0; i < ntrackers; i++)
		if (strcmp(trackers[i].name, name) == 0)
			return &trackers[i];
	if (ntrackers == TRACKERS)
		die(line, "too many trackers");
	k = &trackers[ntrackers++];
	snprintf(k->name, sizeof k->name, "%s", name);
	if (source == NULL)
		snprintf(k->source, sizeof k->source, "%s@127.0.0.1", name);
	else if (strcmp(source, "-") != 0)
		snprintf(k->source, sizeof k->source, "%s", source);
	k->fseq = 1;
	if ((k->to = lo_address_new("127.0.0.1", port)) == NULL)
		die(line, "lo_address_new failed");
	return k;
}

/* Put a thing on the table, or move it there if its session is on. */
static void
place(struct tracker *k, const struct thing *t, int line)
{
	for (int i = 0; i < k->n; i++)
		if (k->thing[i].session == t->session) {
			k->thing[i] = *t;
			return;
		}
	if (k->n == THINGS)
		die(line, "too many objects");
	k->thing[k->n++] = *t;
	k->used_profile[t->cursor] = 1;
}

int
main(int argc, char **argv)
{
	char buf[256], cmd[32], a1[64], a2[64];
	struct tracker *k = NULL;
	int line = 0;

	if (argc != 2) {
		fprintf(stderr, "usage: tuio-send PORT <SCENARIO\n");
		return 2;
	}
	port = argv[1];
	while (fgets(buf, sizeof buf, stdin) != NULL) {
		struct thing t = { 0 };
		int n;

		line++;
		if (sscanf(buf, "%31s", cmd) != 1 || cmd[0] == '#')
			continue;
		if (strcmp(cmd, "tracker") == 0) {
			n = sscanf(buf, "%*s %63s %63s", a1, a2);
			if (n < 1)
				die(line, "tracker NAME [SOURCE]");
			k = tracker(a1, n == 2 ? a2 : NULL, line);
			continue;
		}
		if (strcmp(cmd, "frames") == 0) {
			frames(strtol(buf + 6, NULL, 10));
			continue;
		}
		if (strcmp(cmd, "hold") == 0) {
			struct sigaction sa;

			memset(&sa, 0, sizeof sa);
			sa.sa_handler = on_term;
			sigaction(SIGTERM, &sa, NULL);
			printf("holding\n");
			fflush(stdout);
			frames(-1);
			continue;
		}
		if (strcmp(cmd, "sleep") == 0) {
			struct timespec ts = { 0, 0 };

			add_time(&ts, strtod(buf + 5, NULL));
			nanosleep(&ts, NULL);
			sent_any = 0;	/* a silence asked for is no stall */
			continue;
		}
		if (k == NULL)
			k = tracker("tuio-send", NULL, line);
		if (strcmp(cmd, "obj") == 0) {
			n = sscanf(buf, "%*s %d %d %lf %lf %lf %lf %lf",
			    &t.session, &t.cls, &t.x, &t.y, &t.a, &t.vx,
			    &t.vy);
			if (n != 5 && n != 7)
				die(line, "obj S CLASS X Y A [VX VY]");
			place(k, &t, line);
		} else if (strcmp(cmd, "cur") == 0) {
			t.cursor = 1;
			n = sscanf(buf, "%*s %d %lf %lf %lf %lf", &t.session,
			    &t.x, &t.y, &t.vx, &t.vy);
			if (n != 3 && n != 5)
				die(line, "cur S X Y [VX VY]");
			place(k, &t, line);
		} else if (strcmp(cmd, "remove") == 0) {
			int32_t s;

			if (sscanf(buf, "%*s %d", &s) != 1)
				die(line, "remove S");
			for (int i = k->n - 1; i >= 0; i--)
				if (k->thing[i].session == s)
					k->thing[i] = k->thing[--k->n];
		} else if (strcmp(cmd, "fseq") == 0) {
			if (sscanf(buf, "%*s %d", &k->fseq) != 1)
				die(line, "fseq N");
		} else if (strcmp(cmd, "jitter") == 0) {
			if (sscanf(buf, "%*s %lf", &jitter) != 1)
				die(line, "jitter D");
		} else if (strcmp(cmd, "nofseq") == 0) {
			k->nofseq = 1;
		} else if (strcmp(cmd, "restart") == 0) {
			lo_address_free(k->to);
			if ((k->to = lo_address_new("127.0.0.1", port)) == NULL)
				die(line, "lo_address_new failed");
			k->fseq = 1;
			k->n = 0;
		} else {
			die(line, "unknown command");
		}
	}
	for (int i = 0; i < ntrackers; i++)
		lo_address_free(trackers[i].to);
	if (worst_gap > STALL)
		fprintf(stderr, "tuio-send: stalled: two frames %.0f ms apart\n",
		    worst_gap * 1000);
	return 0;
}
