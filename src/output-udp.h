/* SPDX-License-Identifier: ISC */
/*
 * output-udp.h - what the tuio and osc outputs share: a UDP socket to
 * host:port (the options host= and port=), sent on without waiting.
 */
#ifndef OUTPUT_UDP_H
#define OUTPUT_UDP_H

#include <stddef.h>

#include <lo/lo.h>

#include "output.h"

struct output_udp {
	int sock;
	char peer[128];			/* "host port P", for messages */
	unsigned char buf[4096];	/* one packet, serialised */
};

/*
 * The options host= (default 127.0.0.1) and port= (def_port) and the
 * socket to them; the options checked against known (NULL-terminated,
 * with "host" and "port").  0, or -1 with a message in err.
 */
int output_udp_open(struct output_udp *u, const char *options,
    const char *const *known, const char *def_port, char *err,
    size_t errlen);

/*
 * Send an OSC message to path, or a bundle (m NULL), at once: one the
 * network cannot take now (a full buffer, a port nobody listens on) is
 * dropped and counted in out->drops.
 */
void output_udp_send(struct output *out, struct output_udp *u,
    const char *path, lo_message m, lo_bundle b);

void output_udp_close(struct output_udp *u);

#endif
