/* SPDX-License-Identifier: ISC */
/*
 * input-tuio.c - TUIO 1.1 over UDP as an input backend: a tracker such as
 * reacTIVision follows fiducial markers (/tuio/2Dobj) or a touch table
 * follows fingers (/tuio/2Dcur), and two of them drive the characters.
 *
 * A TUIO frame is a bundle "source, alive, set..., fseq" for one profile:
 * who sent it, the session ids still there, the objects that moved, and a
 * frame number.  Each sender is a source of its own, named by its source
 * message (or, without one, by its address), with its own objects, alive
 * list and fseq per profile, so two trackers on one port do not mix.  A
 * frame is applied at its fseq, or at the end of its bundle when it has
 * none (liblo's oscsendfile replays bundles so).  A frame a little behind
 * the last one is late and dropped whole; one far behind, or a named
 * source from a new address, is the tracker restarted: its objects are
 * forgotten and the new ones taken at once.  Loose messages (oscsend, not
 * in a bundle) come from a new address each: they are one source, framed
 * by their fseq.
 *
 * A character follows one object (a source's session of the right class,
 * or a finger) until it is gone from alive, replaced (a session id back
 * on another class after a restart), or its source falls silent for the
 * timeout; then another one takes over, or the character is lost.  The
 * timeout needs a wake-up with no packet: the descriptor given to the
 * front end is an epoll set of the socket and a timer.
 *
 * liblo decodes and checks each OSC message (lo_message_deserialise); the
 * socket and the bundle framing are this file's own, because liblo 0.31's
 * servers always listen on every address (and its URL form crashes when
 * given a host), and this backend listens on 127.0.0.1 unless asked.
 * Nothing here prints: a bad packet is counted in in->bad.
 */
#include "config.h"

#include <sys/types.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <sys/timerfd.h>
#include <netinet/in.h>
#include <arpa/inet.h>

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <lo/lo.h>

#include "input.h"
#include "input-tuio.h"
#include "one-euro.h"
#include "clock.h"

#define TUIO_DEFAULT_PORT	"3333"
#define TUIO_DEFAULT_BIND	"127.0.0.1"
#define TUIO_DEFAULT_TIMEOUT	0.25	/* s: ten frames at 40 Hz */
#define TUIO_DEFAULT_MINCUTOFF	1.0	/* Hz, the 1€ paper's start */
#define TUIO_DEFAULT_BETA	0.05
#define TUIO_PACKET_MAX		65536	/* the most a UDP datagram holds */
#define TUIO_PACKETS_PER_READ	64	/* then let the front end draw */
#define TUIO_BUNDLE_DEPTH	8	/* nested bundles deeper are bad */
#define TUIO_SOURCES		8	/* trackers at once; the oldest goes */
#define TUIO_OBJECTS		64	/* per source and profile */
#define TUIO_ALIVE_MAX		256	/* a longer alive deletes nothing */
#define TUIO_NAME_MAX		64
#define TUIO_TURN_MIN		0.05	/* world units a finger moves to turn */

enum { WHO_N = 2 };	/* INPUT_MAIN, INPUT_REACTOR */
enum profile { PROF_OBJ, PROF_CUR, PROF_N };

static const char *const profile_path[PROF_N] = {
	"/tuio/2Dobj", "/tuio/2Dcur"
};

/* An object or finger a source reported. */
struct tuio_object {
	int32_t session;
	int32_t cls;		/* fiducial id; -1 for a finger */
	unsigned long serial;	/* unique, in order of arrival */
	int moved;		/* set in the frame just applied */
	struct pm_pose pose;
};

struct tuio_source {
	int used;
	int loose;		/* the messages not in a bundle */
	char name[TUIO_NAME_MAX];	/* its source message, or "" */
	struct sockaddr_storage from;	/* where its last bundle came from */
	socklen_t fromlen;
	double last;		/* when its last frame came */
	int have_fseq[PROF_N];
	int32_t fseq[PROF_N];
	struct tuio_object obj[PROF_N][TUIO_OBJECTS];
	int nobj[PROF_N];
};

/* One profile's share of the frame being read. */
struct tuio_part {
	int open;		/* a message since its last fseq */
	int alive_seen, nalive;
	int32_t alive[TUIO_ALIVE_MAX];
	int nset;
	struct tuio_object set[TUIO_OBJECTS];
};

/* A character and the object that drives it. */
struct tuio_char {
	int finger;		/* follows a finger, not a fiducial */
	int32_t fiducial;
	int tracked;		/* an object is driving it */
	int src;
	enum profile prof;
	int32_t session;
	unsigned long serial;	/* that object */
	double dir;		/* its look unwrapped, for the filter */
	struct one_euro f[3];	/* x, y, dir */
};

struct tuio {
	int sock, timer, ep;	/* ep: the set of both, for the front end */
	double timeout;
	int filter;
	struct tuio_char ch[WHO_N];
	struct tuio_source src[TUIO_SOURCES];
	unsigned long serial;

	/* The frame being read. */
	char name[TUIO_NAME_MAX];
	int named;		/* a source message came */
	struct tuio_part part[PROF_N];

	/* Events for read, at most one per character (the latest). */
	struct input_event out[WHO_N];
	int nout;

	unsigned char buf[TUIO_PACKET_MAX];
};

static const char *const tuio_options[] = {
	"port", "bind", "main", "reactor", "fingers", "timeout", "filter",
	"mincutoff", "beta", NULL
};

/* A character's option: a fiducial id, or "finger". */
static int
get_char(const char *options, const char *key, const char *dflt,
    struct tuio_char *c, char *err, size_t errlen)
{
	char buf[32];
	long v;

	if (input_option_string(options, key, dflt, buf, sizeof buf, err, errlen) != 0)
		return -1;
	if (strcmp(buf, "finger") == 0) {
		c->finger = 1;
		return 0;
	}
	if (input_parse_long(buf, 0, INT32_MAX, &v) != 0) {
		snprintf(err, errlen, "%s '%s': not a fiducial id (0 or more) "
		    "nor 'finger'", key, buf);
		return -1;
	}
	c->fiducial = (int32_t)v;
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

/* The timer and the epoll set over it and the socket; 0, or -1. */
static int
tuio_waker(struct tuio *t, char *err, size_t errlen)
{
	struct epoll_event ev = { .events = EPOLLIN };

	t->timer = timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
	t->ep = epoll_create1(EPOLL_CLOEXEC);
	if (t->timer == -1 || t->ep == -1 ||
	    epoll_ctl(t->ep, EPOLL_CTL_ADD, t->sock, &ev) == -1 ||
	    epoll_ctl(t->ep, EPOLL_CTL_ADD, t->timer, &ev) == -1) {
		snprintf(err, errlen, "timer: %s", strerror(errno));
		return -1;
	}
	return 0;
}

static void
tuio_free(struct tuio *t)
{
	if (t->ep != -1)
		close(t->ep);
	if (t->timer != -1)
		close(t->timer);
	if (t->sock != -1)
		close(t->sock);
	free(t);
}

/* The options into t; 0, or -1 with a message. */
static int
tuio_configure(struct tuio *t, const char *options, char *port_s,
    size_t port_len, char *addr, size_t addr_len, char *err, size_t errlen)
{
	double mincutoff, beta;
	char flag[4];
	int fingers, filter;

	if (input_options_check(options, tuio_options, err, errlen) != 0)
		return -1;
	fingers = input_option(options, "fingers", flag, sizeof flag) != 0;
	filter = input_option(options, "filter", flag, sizeof flag) != 0 ||
	    input_option(options, "mincutoff", flag, sizeof flag) != 0 ||
	    input_option(options, "beta", flag, sizeof flag) != 0;
	if (input_option_string(options, "port", TUIO_DEFAULT_PORT, port_s, port_len,
	    err, errlen) != 0 ||
	    input_option_string(options, "bind", TUIO_DEFAULT_BIND, addr, addr_len,
	    err, errlen) != 0 ||
	    get_char(options, "main", fingers ? "finger" : "0",
	    &t->ch[INPUT_MAIN], err, errlen) != 0 ||
	    get_char(options, "reactor", fingers ? "finger" : "1",
	    &t->ch[INPUT_REACTOR], err, errlen) != 0 ||
	    input_option_number(options, "timeout", TUIO_DEFAULT_TIMEOUT, 0, 0,
	    3600, &t->timeout, err, errlen) != 0 ||
	    input_option_number(options, "mincutoff", TUIO_DEFAULT_MINCUTOFF,
	    0, 0, 1000, &mincutoff, err, errlen) != 0 ||
	    input_option_number(options, "beta", TUIO_DEFAULT_BETA, 0, 1,
	    1000, &beta, err, errlen) != 0)
		return -1;
	if (!t->ch[INPUT_MAIN].finger && !t->ch[INPUT_REACTOR].finger &&
	    t->ch[INPUT_MAIN].fiducial == t->ch[INPUT_REACTOR].fiducial) {
		snprintf(err, errlen, "main and reactor are both fiducial %ld",
		    (long)t->ch[INPUT_MAIN].fiducial);
		return -1;
	}
	t->filter = filter;
	for (int w = 0; w < WHO_N; w++)
		for (int k = 0; k < 3; k++)
			one_euro_init(&t->ch[w].f[k], mincutoff, beta);
	return 0;
}

static int
tuio_open(struct input *in, const char *options, char *err, size_t errlen)
{
	struct tuio *t;
	char port_s[16], addr[INET6_ADDRSTRLEN + 1];
	long port;

	in->priv = NULL;
	if ((t = calloc(1, sizeof *t)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	t->sock = t->timer = t->ep = -1;
	if (tuio_configure(t, options, port_s, sizeof port_s, addr,
	    sizeof addr, err, errlen) != 0) {
		tuio_free(t);
		return -1;
	}
	if (input_parse_long(port_s, 1, 65535, &port) != 0) {
		snprintf(err, errlen, "port '%s': not a port (1 to 65535)",
		    port_s);
		tuio_free(t);
		return -1;
	}
	if ((t->sock = tuio_listen(addr, port, err, errlen)) == -1 ||
	    tuio_waker(t, err, errlen) != 0) {
		tuio_free(t);
		return -1;
	}
	in->priv = t;
	return 0;
}

static int
tuio_fd(struct input *in)
{
	struct tuio *t = in->priv;

	return t->ep;
}

static void
tuio_close(struct input *in)
{
	if (in->priv == NULL)
		return;
	tuio_free(in->priv);
	in->priv = NULL;
}

/* Queue an event; a later one for the same character replaces it. */
static void
emit(struct tuio *t, enum input_event_type type, int who,
    const struct pm_pose *pose)
{
	struct input_event *ev = NULL;

	for (int i = 0; i < t->nout && ev == NULL; i++)
		if ((int)t->out[i].who == who)
			ev = &t->out[i];
	if (ev == NULL)
		ev = &t->out[t->nout++];
	memset(ev, 0, sizeof *ev);
	ev->type = type;
	ev->who = (enum input_who)who;
	if (pose != NULL)
		ev->pose = *pose;
}

/* A character's pose from its object, through the filter if asked. */
static void
emit_pose(struct tuio *t, int who, const struct pm_pose *p, double now)
{
	struct tuio_char *c = &t->ch[who];
	struct pm_pose f = *p;

	if (t->filter) {
		/* The look filtered unwrapped, or a turn past pi jumps. */
		c->dir = c->f[2].primed ? c->dir + pm_wrap(p->dir - c->dir) :
		    p->dir;
		f.x = one_euro_step(&c->f[0], p->x, now);
		f.y = one_euro_step(&c->f[1], p->y, now);
		f.dir = pm_wrap(one_euro_step(&c->f[2], c->dir, now));
	}
	emit(t, INPUT_POSE, who, &f);
}

static struct tuio_object *
find_object(struct tuio_source *s, int prof, int32_t session)
{
	for (int i = 0; i < s->nobj[prof]; i++)
		if (s->obj[prof][i].session == session)
			return &s->obj[prof][i];
	return NULL;
}

/* The object a character follows, or NULL if it is gone. */
static struct tuio_object *
followed(struct tuio *t, const struct tuio_char *c)
{
	struct tuio_object *o;

	if (!c->tracked || !t->src[c->src].used)
		return NULL;
	o = find_object(&t->src[c->src], c->prof, c->session);
	return o != NULL && o->serial == c->serial ? o : NULL;
}

/*
 * The oldest object character who could follow and the other does not:
 * the first finger down, or the first copy of its fiducial.
 */
static struct tuio_object *
candidate(struct tuio *t, int who, int *src, int *prof)
{
	const struct tuio_char *c = &t->ch[who], *other = &t->ch[!who];
	struct tuio_object *best = NULL;
	int p = c->finger ? PROF_CUR : PROF_OBJ;

	for (int s = 0; s < TUIO_SOURCES; s++) {
		if (!t->src[s].used)
			continue;
		for (int i = 0; i < t->src[s].nobj[p]; i++) {
			struct tuio_object *o = &t->src[s].obj[p][i];

			if ((!c->finger && o->cls != c->fiducial) ||
			    (other->tracked && other->serial == o->serial) ||
			    (best != NULL && best->serial < o->serial))
				continue;
			best = o;
			*src = s;
			*prof = p;
		}
	}
	return best;
}

/*
 * After a frame or a timeout: a character follows its object if it
 * moved; if the object is gone another takes over at once, or the
 * character is lost.
 */
static void
resolve(struct tuio *t, int who, double now)
{
	struct tuio_char *c = &t->ch[who];
	struct tuio_object *o = followed(t, c);
	int src, prof;

	if (o != NULL) {
		if (o->moved)
			emit_pose(t, who, &o->pose, now);
		return;
	}
	if ((o = candidate(t, who, &src, &prof)) != NULL) {
		c->tracked = 1;
		c->src = src;
		c->prof = (enum profile)prof;
		c->session = o->session;
		c->serial = o->serial;
		for (int k = 0; k < 3; k++)
			one_euro_reset(&c->f[k]);
		emit_pose(t, who, &o->pose, now);
	} else if (c->tracked) {
		c->tracked = 0;
		emit(t, INPUT_LOST, who, NULL);
	}
}

static void
resolve_all(struct tuio *t, double now)
{
	for (int w = 0; w < WHO_N; w++)
		resolve(t, w, now);
}

static void
source_clear(struct tuio_source *s)
{
	memset(s, 0, sizeof *s);
}

/* A restarted tracker: what it said before means nothing now. */
static void
source_restart(struct tuio_source *s, int prof)
{
	s->have_fseq[prof] = 0;
	s->nobj[prof] = 0;
}

static int
same_address(const struct tuio_source *s, const struct sockaddr *from,
    socklen_t fromlen)
{
	return s->fromlen == fromlen && memcmp(&s->from, from, fromlen) == 0;
}

/* Whether s is the source of the frame being read. */
static int
is_frame_source(const struct tuio *t, const struct tuio_source *s,
    const struct sockaddr *from, socklen_t fromlen)
{
	if (t->named)
		return strcmp(s->name, t->name) == 0;
	if (s->name[0] != '\0' || s->loose != (from == NULL))
		return 0;
	return from == NULL || same_address(s, from, fromlen);
}

/*
 * The source of the frame being read, made if new (in place of the one
 * silent longest when all are taken).  from is NULL for loose messages.
 * A named source from a new address is its tracker restarted.
 */
static struct tuio_source *
frame_source(struct tuio *t, const struct sockaddr *from, socklen_t fromlen)
{
	struct tuio_source *s = NULL;

	for (int i = 0; i < TUIO_SOURCES && s == NULL; i++)
		if (t->src[i].used &&
		    is_frame_source(t, &t->src[i], from, fromlen))
			s = &t->src[i];
	if (s != NULL) {
		if (from == NULL || same_address(s, from, fromlen))
			return s;
		if (s->fromlen != 0)
			for (int p = 0; p < PROF_N; p++)
				source_restart(s, p);
	} else {
		s = &t->src[0];
		for (int i = 0; i < TUIO_SOURCES && s->used; i++)
			if (!t->src[i].used || t->src[i].last < s->last)
				s = &t->src[i];
		source_clear(s);
		s->used = 1;
		s->loose = from == NULL;
		snprintf(s->name, sizeof s->name, "%s",
		    t->named ? t->name : "");
		if (from == NULL)
			return s;
	}
	memcpy(&s->from, from, fromlen);
	s->fromlen = fromlen;
	return s;
}

static void
part_reset(struct tuio_part *p)
{
	p->open = 0;
	p->alive_seen = 0;
	p->nalive = 0;
	p->nset = 0;
}

static void
frame_reset(struct tuio *t)
{
	t->named = 0;
	t->name[0] = '\0';
	for (int p = 0; p < PROF_N; p++)
		part_reset(&t->part[p]);
}

static int
in_alive(const struct tuio_part *p, int32_t session)
{
	for (int i = 0; i < p->nalive; i++)
		if (p->alive[i] == session)
			return 1;
	return 0;
}

/* A finger looks where it goes; it keeps its look when still. */
static void
finger_turn(struct tuio_object *o, const struct pm_pose *to)
{
	double dx = to->x - o->pose.x, dy = to->y - o->pose.y;

	if (dx * dx + dy * dy >= TUIO_TURN_MIN * TUIO_TURN_MIN)
		o->pose.dir = atan2(dy, dx);
}

/* A frame's alive and sets, into its source's objects. */
static void
apply(struct tuio *t, struct tuio_source *s, int prof,
    const struct tuio_part *p)
{
	struct tuio_object *obj = s->obj[prof];
	int n = 0;

	if (p->alive_seen) {
		for (int i = 0; i < s->nobj[prof]; i++)
			if (in_alive(p, obj[i].session))
				obj[n++] = obj[i];
		s->nobj[prof] = n;
	}
	for (int i = 0; i < p->nset; i++) {
		const struct tuio_object *set = &p->set[i];
		struct tuio_object *o = find_object(s, prof, set->session);

		if (o != NULL && o->cls == set->cls) {
			if (prof == PROF_CUR)
				finger_turn(o, &set->pose);
			o->pose.x = set->pose.x;
			o->pose.y = set->pose.y;
			if (prof == PROF_OBJ)
				o->pose.dir = set->pose.dir;
		} else {
			/* New, or its session id now on another class. */
			if (o == NULL && s->nobj[prof] == TUIO_OBJECTS)
				continue;
			if (o == NULL)
				o = &obj[s->nobj[prof]++];
			*o = *set;
			o->serial = ++t->serial;
		}
		o->moved = 1;
	}
}

enum tuio_order
tuio_order(int32_t last, int32_t f)
{
	int64_t back = (int64_t)last - f;

	if (back <= 0)
		return TUIO_TAKEN;
	return back <= TUIO_LATE ? TUIO_DROPPED : TUIO_RESTARTED;
}

int
tuio_silent(double last, double now, double timeout)
{
	return now - last >= timeout;
}

/*
 * The frame's part for prof is complete (its fseq f, or has_f 0): apply
 * it, unless it came late, then let the characters follow.
 */
static void
frame_commit(struct tuio *t, int prof, int has_f, int32_t f,
    const struct sockaddr *from, socklen_t fromlen)
{
	double now = clock_now();
	struct tuio_source *s = frame_source(t, from, fromlen);
	struct tuio_part *p = &t->part[prof];

	s->last = now;
	if (has_f && s->have_fseq[prof]) {
		switch (tuio_order(s->fseq[prof], f)) {
		case TUIO_DROPPED:
			part_reset(p);
			return;
		case TUIO_RESTARTED:
			source_restart(s, prof);
			break;
		case TUIO_TAKEN:
			break;
		}
	}
	if (has_f) {
		s->have_fseq[prof] = 1;
		s->fseq[prof] = f;
	}
	apply(t, s, prof, p);
	part_reset(p);
	resolve_all(t, now);
	for (int i = 0; i < s->nobj[prof]; i++)
		s->obj[prof][i].moved = 0;
}

/* Sources silent for the timeout are gone, and their objects with them. */
static void
expire(struct tuio *t)
{
	double now = clock_now(), next = 0;
	struct itimerspec its;
	int gone = 0;

	for (int i = 0; i < TUIO_SOURCES; i++) {
		struct tuio_source *s = &t->src[i];

		if (!s->used)
			continue;
		if (tuio_silent(s->last, now, t->timeout)) {
			source_clear(s);
			gone = 1;
		} else if (next == 0 || s->last + t->timeout < next) {
			next = s->last + t->timeout;
		}
	}
	if (gone)
		resolve_all(t, now);
	/* Wake when the next one would expire (a zero time disarms). */
	memset(&its, 0, sizeof its);
	if (next > 0) {
		next += 1e-3;
		its.it_value.tv_sec = (time_t)next;
		its.it_value.tv_nsec = (long)((next - floor(next)) * 1e9);
	}
	timerfd_settime(t->timer, TFD_TIMER_ABSTIME, &its, NULL);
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

/* "alive s...": which objects are still there. */
static int
on_alive(struct tuio_part *p, const char *types, lo_arg **argv, int argc)
{
	for (int i = 1; i < argc; i++)
		if (types[i] != LO_INT32)
			return -1;
	p->alive_seen = argc - 1 <= TUIO_ALIVE_MAX;
	p->nalive = 0;
	for (int i = 1; i < argc && p->alive_seen; i++)
		p->alive[p->nalive++] = arg_i32(argv[i]);
	return 0;
}

/*
 * "set s i x y a X Y A m r" (an object) or "set s x y X Y m" (a
 * finger): its place; velocities ignored.
 */
static int
on_set(struct input *in, struct tuio_part *p, int prof, const char *types,
    lo_arg **argv)
{
	struct tuio_object o = { .cls = -1 };
	double x, y, a = 0;
	int k = 2;

	if (strcmp(types, prof == PROF_OBJ ? "siiffffffff" : "sifffff") != 0)
		return -1;
	o.session = arg_i32(argv[1]);
	if (prof == PROF_OBJ && (o.cls = arg_i32(argv[k++])) < 0)
		return -1;
	x = arg_f32(argv[k]);
	y = arg_f32(argv[k + 1]);
	if (prof == PROF_OBJ)
		a = arg_f32(argv[k + 2]);
	if (!isfinite(x) || !isfinite(y) || !isfinite(a) || x < 0 || x > 1 ||
	    y < 0 || y > 1)
		return -1;
	if (p->nset == TUIO_OBJECTS)
		return 0;	/* a crowd: the first ones are enough */
	/* TUIO: y down, angles clockwise; the world: y up, counter-. */
	o.pose.x = x * in->stage_w;
	o.pose.y = (1 - y) * in->stage_h;
	o.pose.dir = pm_wrap(-a);
	p->set[p->nset++] = o;
	return 0;
}

/*
 * One OSC message; 0, or -1 if it is not TUIO we understand.  from is
 * its bundle's sender, NULL for a loose message.
 */
static int
on_message(struct input *in, struct tuio *t, unsigned char *data,
    size_t len, const struct sockaddr *from, socklen_t fromlen)
{
	lo_message m;
	const char *path = (const char *)data, *types, *cmd;
	lo_arg **argv;
	int argc, prof, rc = -1, result = 0;
	struct tuio_part *p;

	if ((m = lo_message_deserialise(data, len, &result)) == NULL)
		return -1;
	types = lo_message_get_types(m);
	argv = lo_message_get_argv(m);
	argc = lo_message_get_argc(m);
	for (prof = 0; prof < PROF_N; prof++)
		if (strcmp(path, profile_path[prof]) == 0)
			break;
	if (prof == PROF_N) {
		/* Other TUIO profiles (2Dblb, 25Dobj...) are not ours. */
		rc = strncmp(path, "/tuio/", 6) == 0 ? 0 : -1;
		goto out;
	}
	if (argc < 1 || types[0] != LO_STRING)
		goto out;
	p = &t->part[prof];
	cmd = (const char *)argv[0];
	if (strcmp(cmd, "source") == 0) {
		if ((rc = strcmp(types, "ss") == 0 ? 0 : -1) == 0) {
			snprintf(t->name, sizeof t->name, "%s",
			    (const char *)argv[1]);
			t->named = 1;
		}
	} else if (strcmp(cmd, "alive") == 0) {
		rc = on_alive(p, types, argv, argc);
	} else if (strcmp(cmd, "set") == 0) {
		rc = on_set(in, p, prof, types, argv);
	} else if (strcmp(cmd, "fseq") == 0) {
		if ((rc = strcmp(types, "si") == 0 ? 0 : -1) == 0) {
			int32_t f = arg_i32(argv[1]);

			frame_commit(t, prof, f != -1, f, from, fromlen);
			if (from == NULL && !t->part[!prof].open)
				t->named = 0;	/* the next loose frame's own */
			goto out;
		}
	}
	if (rc == 0)
		p->open = 1;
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
 * "immediately").  A bundle holds a frame per profile: one that ends
 * without its fseq is applied as it is.
 */
static void
on_packet(struct input *in, struct tuio *t, unsigned char *p, size_t n,
    int depth, const struct sockaddr *from, socklen_t fromlen)
{
	static const char tag[8] = "#bundle";
	size_t off;

	if (n < sizeof tag || memcmp(p, tag, sizeof tag) != 0) {
		if (on_message(in, t, p, n, depth > 0 ? from : NULL,
		    fromlen) != 0)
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
			frame_reset(t);	/* a broken frame: none of it */
			return;
		}
		on_packet(in, t, p + off + 4, len, depth + 1, from, fromlen);
		off += 4 + len;
	}
	if (depth > 0)
		return;
	for (int prof = 0; prof < PROF_N; prof++)
		if (t->part[prof].open)
			frame_commit(t, prof, 0, 0, from, fromlen);
	frame_reset(t);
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

/* One datagram into the frames; 0, or -1 if none was pending. */
static int
take_packet(struct input *in, struct tuio *t)
{
	struct sockaddr_storage from;
	socklen_t fromlen;
	ssize_t r;

	do {
		fromlen = sizeof from;
		r = recvfrom(t->sock, t->buf, sizeof t->buf, 0,
		    (struct sockaddr *)&from, &fromlen);
	} while (r < 0 && errno == EINTR);
	if (r < 0)
		return -1;	/* EAGAIN: nothing more pending */
	on_packet(in, t, t->buf, (size_t)r, 0, (struct sockaddr *)&from,
	    fromlen);
	return 0;
}

static int
tuio_read(struct input *in, struct input_event *ev, int max)
{
	struct tuio *t = in->priv;
	uint64_t fired;
	int n, packets = 0, drained = 0;

	if (max <= 0)
		return 0;
	n = drain(t, ev, max);
	/* A packet gives at most WHO_N events: take one only if they fit. */
	while (max - n >= WHO_N && packets < TUIO_PACKETS_PER_READ) {
		if (take_packet(in, t) != 0) {
			drained = 1;
			break;
		}
		packets++;
		n += drain(t, ev + n, max - n);
	}
	/*
	 * max was below WHO_N: let one packet in and keep what does not fit
	 * for the next read (after the tracker's next packet, at worst).
	 */
	if (max < WHO_N && n == 0) {
		if (take_packet(in, t) == 0)
			n = drain(t, ev, max);
		else
			drained = 1;
	}
	/*
	 * Sources time out only with nothing left unread: after a stall (a
	 * busy machine) a tracker's frames can wait behind another's, and
	 * it is not silent (tuio-live.sh lost a row so).  Left unread, the
	 * packets, or the timer's wake-up, keep the epoll set readable, so
	 * the next read comes at once and expires then.  Clear the wake-up
	 * only here; expire() looks at the clock itself and arms it again.
	 */
	if (drained) {
		while (read(t->timer, &fired, sizeof fired) < 0 &&
		    errno == EINTR)
			continue;
		expire(t);
	}
	return n + drain(t, ev + n, max - n);
}

const struct input_ops input_tuio_ops = {
	.name = "tuio",
	.help = "TUIO 1.1 objects or fingers over UDP (reacTIVision): "
	    "port=3333,bind=127.0.0.1,main=0,reactor=1 (fiducial ids or "
	    "'finger'),fingers,timeout=0.25,filter,mincutoff=1,beta=0.05",
	.open = tuio_open,
	.fd = tuio_fd,
	.read = tuio_read,
	.close = tuio_close,
};
