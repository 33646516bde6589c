/*
 * input-tuio.c - TUIO 1.1 tangible objects (/tuio/2Dobj) over UDP as an
 * input backend: a tracker such as reacTIVision follows two fiducial
 * markers, one driving the main character and one the reactor.
 *
 * A TUIO frame is a bundle "source, alive, set..., fseq": the session ids
 * still on the table, the objects that moved, and a frame number.  A
 * frame's sets are held until its fseq and then given out together, so a
 * late frame (an fseq lower than the last one) can be dropped whole.  Loose
 * messages, not in a bundle, are framed the same way: an fseq ends the
 * frame begun after the previous one.
 *
 * liblo decodes and checks each OSC message (lo_message_deserialise); the
 * socket and the bundle framing are this file's own, because liblo 0.31's
 * servers always listen on every address (and its URL form crashes when
 * given a host), and this backend listens on 127.0.0.1 unless asked.
 * Nothing here prints: a bad packet is counted in in->bad.
 */
#include "config.h"

#include <sys/types.h>
#include <sys/socket.h>
#include <netinet/in.h>
#include <arpa/inet.h>

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <lo/lo.h>

#include "input.h"

#define TUIO_DEFAULT_PORT	"3333"
#define TUIO_DEFAULT_BIND	"127.0.0.1"
#define TUIO_PACKET_MAX		65536	/* the most a UDP datagram holds */
#define TUIO_PACKETS_PER_READ	64	/* then let the front end draw */
#define TUIO_BUNDLE_DEPTH	8	/* nested bundles deeper are bad */
#define TUIO_RESTART_GAP	100	/* an fseq this far back: a restart */

enum { WHO_N = 2 };	/* INPUT_MAIN, INPUT_REACTOR */

/* What the current frame said about one character. */
struct tuio_pending {
	int own_alive;		/* its session is in the frame's alive */
	int has_own;		/* a set of its session */
	struct pm_pose own;
	int has_other;		/* a set of another session, same fiducial */
	int32_t other_session;
	struct pm_pose other;
};

/* A character and the object that drives it. */
struct tuio_track {
	int32_t fiducial;	/* the class id it follows */
	int tracked;		/* an object is driving it */
	int32_t session;	/* that object's session id */
};

struct tuio {
	int fd;
	struct tuio_track track[WHO_N];

	/* The frame being read, until its fseq. */
	int frame_open;		/* a message since the last fseq */
	int alive_seen;
	struct tuio_pending pend[WHO_N];
	int have_fseq;		/* last_fseq is set */
	int64_t last_fseq;

	/* Events for read, at most one per character (the latest). */
	struct input_event out[WHO_N];
	int nout;

	unsigned char buf[TUIO_PACKET_MAX];
};

static const char *const tuio_options[] = {
	"port", "bind", "main", "reactor", NULL
};

/* Parse a whole decimal integer in [lo, hi]; 0, or -1. */
static int
parse_int(const char *s, long lo, long hi, long *v)
{
	char *end;

	errno = 0;
	*v = strtol(s, &end, 10);
	if (*s == '\0' || *end != '\0' || errno != 0 || *v < lo || *v > hi)
		return -1;
	return 0;
}

/* An option's value into buf, or dflt; 0, or -1 with a message. */
static int
get_option(const char *options, const char *key, const char *dflt,
    char *buf, size_t len, char *err, size_t errlen)
{
	switch (input_option(options, key, buf, len)) {
	case 1:
		return 0;
	case 0:
		snprintf(buf, len, "%s", dflt);
		return 0;
	default:
		snprintf(err, errlen, "%s: value too long", key);
		return -1;
	}
}

static int
get_fiducial(const char *options, const char *key, const char *dflt,
    int32_t *id, char *err, size_t errlen)
{
	char buf[32];
	long v;

	if (get_option(options, key, dflt, buf, sizeof buf, err, errlen) != 0)
		return -1;
	if (parse_int(buf, 0, INT32_MAX, &v) != 0) {
		snprintf(err, errlen, "%s '%s': not a fiducial id (0 or more)",
		    key, buf);
		return -1;
	}
	*id = (int32_t)v;
	return 0;
}

/* A non-blocking UDP socket bound to addr:port; the fd, or -1. */
static int
tuio_listen(const char *addr, long port, char *err, size_t errlen)
{
	struct sockaddr_in sin;
	struct sockaddr_in6 sin6;
	struct sockaddr *sa;
	socklen_t salen;
	int fd, flags;

	memset(&sin, 0, sizeof sin);
	memset(&sin6, 0, sizeof sin6);
	if (inet_pton(AF_INET, addr, &sin.sin_addr) == 1) {
		sin.sin_family = AF_INET;
		sin.sin_port = htons((uint16_t)port);
		sa = (struct sockaddr *)&sin;
		salen = sizeof sin;
	} else if (inet_pton(AF_INET6, addr, &sin6.sin6_addr) == 1) {
		sin6.sin6_family = AF_INET6;
		sin6.sin6_port = htons((uint16_t)port);
		sa = (struct sockaddr *)&sin6;
		salen = sizeof sin6;
	} else {
		snprintf(err, errlen, "bind '%s': not a numeric IPv4 or IPv6 "
		    "address", addr);
		return -1;
	}
	if ((fd = socket(sa->sa_family, SOCK_DGRAM, 0)) == -1) {
		snprintf(err, errlen, "socket: %s", strerror(errno));
		return -1;
	}
	if ((flags = fcntl(fd, F_GETFL)) == -1 ||
	    fcntl(fd, F_SETFL, flags | O_NONBLOCK) == -1 ||
	    fcntl(fd, F_SETFD, FD_CLOEXEC) == -1) {
		snprintf(err, errlen, "fcntl: %s", strerror(errno));
		close(fd);
		return -1;
	}
	if (bind(fd, sa, salen) == -1) {
		snprintf(err, errlen, "cannot listen on %s port %ld: %s", addr,
		    port, strerror(errno));
		close(fd);
		return -1;
	}
	return fd;
}

static int
tuio_open(struct input *in, const char *options, char *err, size_t errlen)
{
	struct tuio *t;
	char port_s[16], addr[INET6_ADDRSTRLEN + 1];
	int32_t main_id, reactor_id;
	long port;

	in->priv = NULL;
	if (input_options_check(options, tuio_options, err, errlen) != 0)
		return -1;
	if (get_option(options, "port", TUIO_DEFAULT_PORT, port_s,
	    sizeof port_s, err, errlen) != 0 ||
	    get_option(options, "bind", TUIO_DEFAULT_BIND, addr, sizeof addr,
	    err, errlen) != 0 ||
	    get_fiducial(options, "main", "0", &main_id, err, errlen) != 0 ||
	    get_fiducial(options, "reactor", "1", &reactor_id, err,
	    errlen) != 0)
		return -1;
	if (parse_int(port_s, 1, 65535, &port) != 0) {
		snprintf(err, errlen, "port '%s': not a port (1 to 65535)",
		    port_s);
		return -1;
	}
	if (main_id == reactor_id) {
		snprintf(err, errlen, "main and reactor are both fiducial %ld",
		    (long)main_id);
		return -1;
	}
	if ((t = calloc(1, sizeof *t)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	if ((t->fd = tuio_listen(addr, port, err, errlen)) == -1) {
		free(t);
		return -1;
	}
	t->track[INPUT_MAIN].fiducial = main_id;
	t->track[INPUT_REACTOR].fiducial = reactor_id;
	in->priv = t;
	return 0;
}

static int
tuio_fd(struct input *in)
{
	struct tuio *t = in->priv;

	return t->fd;
}

static void
tuio_close(struct input *in)
{
	struct tuio *t = in->priv;

	if (t == NULL)
		return;
	close(t->fd);
	free(t);
	in->priv = NULL;
}

/* Queue an event; a later one for the same character replaces it. */
static void
emit(struct tuio *t, enum input_event_type type, enum input_who who,
    const struct pm_pose *pose)
{
	struct input_event *ev = NULL;

	for (int i = 0; i < t->nout && ev == NULL; i++)
		if (t->out[i].who == who)
			ev = &t->out[i];
	if (ev == NULL)
		ev = &t->out[t->nout++];
	memset(ev, 0, sizeof *ev);
	ev->type = type;
	ev->who = who;
	if (pose != NULL)
		ev->pose = *pose;
}

static void
frame_reset(struct tuio *t)
{
	t->frame_open = 0;
	t->alive_seen = 0;
	memset(t->pend, 0, sizeof t->pend);
}

/*
 * The frame is complete: each character follows its object, or is lost
 * when that object left the alive list.  A new object with the character's
 * fiducial takes over when the old one is gone (or there was none).
 */
static void
frame_commit(struct tuio *t)
{
	for (int w = 0; w < WHO_N; w++) {
		struct tuio_track *tr = &t->track[w];
		struct tuio_pending *p = &t->pend[w];
		int lost = tr->tracked && t->alive_seen && !p->own_alive &&
		    !p->has_own;

		if (tr->tracked && !lost) {
			if (p->has_own)
				emit(t, INPUT_POSE, (enum input_who)w,
				    &p->own);
		} else if (p->has_other) {
			tr->tracked = 1;
			tr->session = p->other_session;
			emit(t, INPUT_POSE, (enum input_who)w, &p->other);
		} else if (lost) {
			tr->tracked = 0;
			emit(t, INPUT_LOST, (enum input_who)w, NULL);
		}
	}
	frame_reset(t);
}

/* "fseq f": end the frame, or drop it if it came late. */
static void
on_fseq(struct tuio *t, int32_t f)
{
	int late = f != -1 && t->have_fseq && f < t->last_fseq &&
	    t->last_fseq - f <= TUIO_RESTART_GAP;

	if (late) {
		frame_reset(t);
		return;
	}
	if (f != -1) {
		t->have_fseq = 1;
		t->last_fseq = f;
	}
	frame_commit(t);
}

/*
 * liblo's arguments point into the packet, 4-byte aligned; lo_arg is a
 * union with 8-byte members, so read them by copy, not as members.
 */
static int32_t
arg_i32(const lo_arg *a)
{
	int32_t v;

	memcpy(&v, a, sizeof v);
	return v;
}

static float
arg_f32(const lo_arg *a)
{
	float v;

	memcpy(&v, a, sizeof v);
	return v;
}

/* "alive s...": which followed objects are still there. */
static int
on_alive(struct tuio *t, const char *types, lo_arg **argv, int argc)
{
	for (int i = 1; i < argc; i++)
		if (types[i] != LO_INT32)
			return -1;
	for (int w = 0; w < WHO_N; w++) {
		t->pend[w].own_alive = 0;
		for (int i = 1; i < argc && t->track[w].tracked; i++)
			if (arg_i32(argv[i]) == t->track[w].session)
				t->pend[w].own_alive = 1;
	}
	t->alive_seen = 1;
	return 0;
}

/* "set s i x y a X Y A m r": an object's place; velocities ignored. */
static int
on_set(struct input *in, struct tuio *t, const char *types, lo_arg **argv)
{
	int32_t session, fiducial;
	double x, y, a;
	struct pm_pose pose;

	if (strcmp(types, "siiffffffff") != 0)
		return -1;
	session = arg_i32(argv[1]);
	fiducial = arg_i32(argv[2]);
	x = arg_f32(argv[3]);
	y = arg_f32(argv[4]);
	a = arg_f32(argv[5]);
	if (!isfinite(x) || !isfinite(y) || !isfinite(a) || x < 0 || x > 1 ||
	    y < 0 || y > 1)
		return -1;
	/* TUIO: y down, angles clockwise; the world: y up, counter-. */
	pose.x = x * in->stage_w;
	pose.y = (1 - y) * in->stage_h;
	pose.dir = pm_wrap(-a);
	for (int w = 0; w < WHO_N; w++) {
		struct tuio_track *tr = &t->track[w];
		struct tuio_pending *p = &t->pend[w];

		if (fiducial != tr->fiducial)
			continue;
		if (tr->tracked && session == tr->session) {
			p->has_own = 1;
			p->own = pose;
		} else {
			p->has_other = 1;
			p->other_session = session;
			p->other = pose;
		}
	}
	return 0;
}

/* One OSC message; 0, or -1 if it is not TUIO we understand. */
static int
on_message(struct input *in, struct tuio *t, unsigned char *data,
    size_t len)
{
	lo_message m;
	const char *path = (const char *)data, *types, *cmd;
	lo_arg **argv;
	int argc, rc = -1, result = 0;

	if ((m = lo_message_deserialise(data, len, &result)) == NULL)
		return -1;
	types = lo_message_get_types(m);
	argv = lo_message_get_argv(m);
	argc = lo_message_get_argc(m);
	if (strcmp(path, "/tuio/2Dobj") != 0) {
		/* Other TUIO profiles (2Dcur, 2Dblb...) are not ours. */
		rc = strncmp(path, "/tuio/", 6) == 0 ? 0 : -1;
		goto out;
	}
	if (argc < 1 || types[0] != LO_STRING)
		goto out;
	cmd = (const char *)argv[0];
	if (strcmp(cmd, "source") == 0) {
		rc = strcmp(types, "ss") == 0 ? 0 : -1;
		if (rc == 0)
			t->frame_open = 1;
	} else if (strcmp(cmd, "alive") == 0) {
		if ((rc = on_alive(t, types, argv, argc)) == 0)
			t->frame_open = 1;
	} else if (strcmp(cmd, "set") == 0) {
		if ((rc = on_set(in, t, types, argv)) == 0)
			t->frame_open = 1;
	} else if (strcmp(cmd, "fseq") == 0) {
		if ((rc = strcmp(types, "si") == 0 ? 0 : -1) == 0)
			on_fseq(t, arg_i32(argv[1]));
	}
out:
	lo_message_free(m);
	return rc;
}

static uint32_t
be32(const unsigned char *p)
{
	return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 |
	    (uint32_t)p[2] << 8 | (uint32_t)p[3];
}

/*
 * One OSC packet: a message, or a bundle "#bundle", time tag, then
 * elements each led by its size.  The time tag is ignored (TUIO sends
 * "immediately").  A bundle is one TUIO frame: one that ends without its
 * fseq is dropped and counted bad.
 */
static void
on_packet(struct input *in, struct tuio *t, unsigned char *p, size_t n,
    int depth)
{
	static const char tag[8] = "#bundle";
	size_t off;

	if (n < sizeof tag || memcmp(p, tag, sizeof tag) != 0) {
		if (on_message(in, t, p, n) != 0)
			in->bad++;
		return;
	}
	if (depth >= TUIO_BUNDLE_DEPTH || n < 16) {
		in->bad++;
		return;
	}
	if (depth == 0)
		frame_reset(t);	/* loose messages with no fseq: gone */
	for (off = 16; off < n;) {
		uint32_t len;

		if (n - off < 4 || (len = be32(p + off)) == 0 || len % 4 != 0 ||
		    len > n - off - 4) {
			in->bad++;
			break;
		}
		on_packet(in, t, p + off + 4, len, depth + 1);
		off += 4 + len;
	}
	if (depth == 0 && t->frame_open) {
		frame_reset(t);
		in->bad++;
	}
}

/* Hand out queued events, oldest first. */
static int
drain(struct tuio *t, struct input_event *ev, int max)
{
	int n = t->nout < max ? t->nout : max;

	memcpy(ev, t->out, (size_t)n * sizeof *ev);
	memmove(t->out, t->out + n, (size_t)(t->nout - n) * sizeof *ev);
	t->nout -= n;
	return n;
}

static int
tuio_read(struct input *in, struct input_event *ev, int max)
{
	struct tuio *t = in->priv;
	int n, packets = 0;

	if (max <= 0)
		return 0;
	n = drain(t, ev, max);
	/* A packet gives at most WHO_N events: take one only if they fit. */
	while (max - n >= WHO_N && packets < TUIO_PACKETS_PER_READ) {
		ssize_t r = recv(t->fd, t->buf, sizeof t->buf, 0);

		if (r < 0) {
			if (errno == EINTR)
				continue;
			break;	/* EAGAIN: nothing more pending */
		}
		packets++;
		on_packet(in, t, t->buf, (size_t)r, 0);
		n += drain(t, ev + n, max - n);
	}
	/*
	 * max was below WHO_N: let one packet in and keep what does not fit
	 * for the next read (after the tracker's next packet, at worst).
	 */
	if (max < WHO_N && n == 0) {
		ssize_t r = recv(t->fd, t->buf, sizeof t->buf, 0);

		if (r >= 0) {
			on_packet(in, t, t->buf, (size_t)r, 0);
			n = drain(t, ev, max);
		}
	}
	return n;
}

const struct input_ops input_tuio_ops = {
	.name = "tuio",
	.help = "TUIO 1.1 objects over UDP (reacTIVision): "
	    "port=3333,bind=127.0.0.1,main=0,reactor=1 (fiducial ids)",
	.open = tuio_open,
	.fd = tuio_fd,
	.read = tuio_read,
	.close = tuio_close,
};
