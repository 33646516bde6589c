/* SPDX-License-Identifier: ISC */
/*
 * output-tuio.c - the characters as TUIO 1.1 objects (/tuio/2Dobj) over
 * UDP, so that any TUIO client draws them, and one instance's output is
 * another's tuio input.
 *
 * Each tick is one bundle, "source, alive, set..., fseq": the sender's
 * name, the session ids of the characters shown (a lost one is left out
 * of alive, as a tracker does), a set for each of them, and the tick's
 * frame number from 1.  The main character is fiducial 0, session 1; the
 * reactors fiducials 1, 2 ... and sessions 2, 3 ..., so the tuio input's
 * defaults (main=0, reactor=1) read them.  Positions are normalised to
 * the stage as the tuio input reads them: x / width, 1 - y / height (TUIO
 * has y down), the angle clockwise in [0, 2 pi); velocities in stage
 * units and turns per second, accelerations 0.
 *
 *	--output tuio[:host=127.0.0.1,port=3334,source=puppetmaster]
 *
 * Port 3334, not a tracker's 3333, so that a tracker and the program's
 * output can run side by side on one machine.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lo/lo.h>

#include "input.h"
#include "output-udp.h"

#define TUIO_OUT_PORT	"3334"
#define TUIO_OUT_SOURCE	"puppetmaster"
#define TUIO_OUT_CHARS	(1 + 9)		/* main and the reactors */
#define TUIO_OUT_PATH	"/tuio/2Dobj"
/* M_PI is XSI, not C11 nor POSIX.1-2008 alone. */
#define TUIO_TWO_PI	6.28318530717958647692

struct tuio_out {
	struct output_udp u;
	char source[64];
	int32_t fseq;
	struct pm_pose last[TUIO_OUT_CHARS];	/* normalised, last tick */
	int seen[TUIO_OUT_CHARS];		/* last holds a pose */
};

static int
tuio_out_open(struct output *out, const char *options, char *err,
    size_t errlen)
{
	static const char *const known[] = { "host", "port", "source", NULL };
	struct tuio_out *t;

	if ((t = calloc(1, sizeof *t)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	if (output_udp_open(&t->u, options, known, TUIO_OUT_PORT, err,
	    errlen) != 0 || input_option_string(options, "source",
	    TUIO_OUT_SOURCE, t->source, sizeof t->source, err, errlen) != 0) {
		output_udp_close(&t->u);
		free(t);
		return -1;
	}
	out->priv = t;
	return 0;
}

/* A stage coordinate as a fraction of its side, within [0, 1]. */
static double
fraction(double v, double side)
{
	double f = v / side;

	return f < 0 ? 0 : f > 1 ? 1 : f;
}

/* The TUIO pose of a world pose: x, y down, angle clockwise [0, 2 pi). */
static struct pm_pose
normalised(const struct output *out, const struct pm_pose *p)
{
	struct pm_pose n = { fraction(p->x, out->stage_w),
	    1 - fraction(p->y, out->stage_h), fmod(-p->dir, TUIO_TWO_PI) };

	/* Not -0, nor 2 pi from a tiny negative rounded up. */
	if (n.dir < 0)
		n.dir += TUIO_TWO_PI;
	if (!(n.dir > 0) || n.dir >= TUIO_TWO_PI)
		n.dir = 0;
	return n;
}

/* Character i's set message, at its normalised pose n. */
static void
add_set(lo_bundle b, struct output *out, struct tuio_out *t, int i,
    const struct pm_pose *n)
{
	lo_message m = lo_message_new();
	double vx = 0, vy = 0, va = 0;

	if (t->seen[i]) {
		vx = (n->x - t->last[i].x) * out->rate;
		vy = (n->y - t->last[i].y) * out->rate;
		va = remainder(n->dir - t->last[i].dir, TUIO_TWO_PI) /
		    TUIO_TWO_PI * out->rate;
	}
	lo_message_add_string(m, "set");
	lo_message_add_int32(m, i + 1);		/* session id */
	lo_message_add_int32(m, i);		/* fiducial */
	lo_message_add_float(m, (float)n->x);
	lo_message_add_float(m, (float)n->y);
	lo_message_add_float(m, (float)n->dir);
	lo_message_add_float(m, (float)vx);
	lo_message_add_float(m, (float)vy);
	lo_message_add_float(m, (float)va);
	lo_message_add_float(m, 0);
	lo_message_add_float(m, 0);
	lo_bundle_add_message(b, TUIO_OUT_PATH, m);
	t->last[i] = *n;
	t->seen[i] = 1;
}

static int
tuio_out_write(struct output *out, const struct output_frame *f)
{
	struct tuio_out *t = out->priv;
	const struct pm_pose *pose[TUIO_OUT_CHARS];
	int shown[TUIO_OUT_CHARS], n = 0;
	lo_bundle b = lo_bundle_new(LO_TT_IMMEDIATE);
	lo_message m;

	pose[n] = &f->main;
	shown[n++] = !f->main_lost;
	for (size_t i = 0; i < f->nreactors && n < TUIO_OUT_CHARS; i++) {
		pose[n] = &f->reactor[i];
		shown[n++] = i > 0 || !f->reactor_lost;
	}
	m = lo_message_new();
	lo_message_add_string(m, "source");
	lo_message_add_string(m, t->source);
	lo_bundle_add_message(b, TUIO_OUT_PATH, m);
	m = lo_message_new();
	lo_message_add_string(m, "alive");
	for (int i = 0; i < n; i++)
		if (shown[i])
			lo_message_add_int32(m, i + 1);
	lo_bundle_add_message(b, TUIO_OUT_PATH, m);
	for (int i = 0; i < n; i++) {
		struct pm_pose np = normalised(out, pose[i]);

		if (shown[i])
			add_set(b, out, t, i, &np);
		else
			t->seen[i] = 0;	/* back: no speed from before */
	}
	m = lo_message_new();
	lo_message_add_string(m, "fseq");
	lo_message_add_int32(m, ++t->fseq);
	lo_bundle_add_message(b, TUIO_OUT_PATH, m);
	output_udp_send(out, &t->u, NULL, NULL, b);
	lo_bundle_free_recursive(b);
	return 0;
}

static void
tuio_out_close(struct output *out)
{
	struct tuio_out *t = out->priv;

	if (t == NULL)
		return;
	output_udp_close(&t->u);
	free(t);
	out->priv = NULL;
}

const struct output_ops output_tuio_ops = {
	.name = "tuio",
	.help = "TUIO 1.1 /tuio/2Dobj bundles over UDP, main fiducial 0, "
	    "reactors 1, 2...: host=127.0.0.1,port=3334,source=puppetmaster",
	.open = tuio_out_open,
	.write = tuio_out_write,
	.close = tuio_out_close,
};
