/* SPDX-License-Identifier: ISC */
/*
 * output-osc.c - the characters as plain OSC messages over UDP, one
 * packet each (no bundles: Pure Data's oscparse takes none), for patches
 * in Max or Pure Data and for robot bridges.  Each tick:
 *
 *	/puppetmaster/main fff X Y DIR		(world units, radians)
 *	/puppetmaster/reactor/N fff X Y DIR	N = 1 for the reactor, 2 ...
 *	/puppetmaster/lost s WHO		"main" or "reactor/1", instead
 *						of its pose, while lost
 *
 *	--output osc[:host=127.0.0.1,port=9000]
 */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>

#include <lo/lo.h>

#include "output-udp.h"

#define OSC_OUT_PORT	"9000"

static int
osc_open(struct output *out, const char *options, char *err, size_t errlen)
{
	static const char *const known[] = { "host", "port", NULL };
	struct output_udp *u;

	if ((u = calloc(1, sizeof *u)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	if (output_udp_open(u, options, known, OSC_OUT_PORT, err,
	    errlen) != 0) {
		output_udp_close(u);
		free(u);
		return -1;
	}
	out->priv = u;
	return 0;
}

/* who's message: its pose, or that it is lost. */
static void
send_one(struct output *out, const char *who, int lost,
    const struct pm_pose *p)
{
	char path[64];
	lo_message m = lo_message_new();

	if (lost) {
		lo_message_add_string(m, who);
		output_udp_send(out, out->priv, "/puppetmaster/lost", m, NULL);
	} else {
		lo_message_add_float(m, (float)p->x);
		lo_message_add_float(m, (float)p->y);
		lo_message_add_float(m, (float)p->dir);
		snprintf(path, sizeof path, "/puppetmaster/%s", who);
		output_udp_send(out, out->priv, path, m, NULL);
	}
	lo_message_free(m);
}

static int
osc_write(struct output *out, const struct output_frame *f)
{
	char who[32];

	send_one(out, "main", f->main_lost, &f->main);
	for (size_t i = 0; i < f->nreactors; i++) {
		snprintf(who, sizeof who, "reactor/%zu", i + 1);
		send_one(out, who, i == 0 && f->reactor_lost, &f->reactor[i]);
	}
	return 0;
}

static void
osc_close(struct output *out)
{
	if (out->priv == NULL)
		return;
	output_udp_close(out->priv);
	free(out->priv);
	out->priv = NULL;
}

const struct output_ops output_osc_ops = {
	.name = "osc",
	.help = "OSC messages over UDP: /puppetmaster/main fff, "
	    "/puppetmaster/reactor/N fff, /puppetmaster/lost s: "
	    "host=127.0.0.1,port=9000",
	.open = osc_open,
	.write = osc_write,
	.close = osc_close,
};
