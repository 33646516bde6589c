/* SPDX-License-Identifier: ISC */
/*
 * output-udp.c - the socket of the tuio and osc outputs (output-udp.h).
 *
 * The socket is connected, so that a port nobody listens on is told
 * (ECONNREFUSED on a later send: a drop, not the end: a receiver may
 * come), and every send is MSG_DONTWAIT, so that the 40 Hz loop never
 * waits on the network.  The host is looked up once, at open.  liblo
 * only builds and serialises the packets: its own sends may wait.
 */
#include <sys/types.h>
#include <sys/socket.h>
#include <netdb.h>

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "input.h"
#include "output-udp.h"

#define UDP_DEFAULT_HOST "127.0.0.1"

/* A socket connected to host:port; or -1 with a message in err. */
static int
udp_connect(const char *host, const char *port, char *err, size_t errlen)
{
	struct addrinfo hints = { .ai_family = AF_UNSPEC,
	    .ai_socktype = SOCK_DGRAM }, *res, *ai;
	int rc, s = -1, e = 0;

	if ((rc = getaddrinfo(host, port, &hints, &res)) != 0) {
		snprintf(err, errlen, "host '%.100s': %s", host,
		    gai_strerror(rc));
		return -1;
	}
	for (ai = res; ai != NULL && s < 0; ai = ai->ai_next) {
		if ((s = socket(ai->ai_family, ai->ai_socktype | SOCK_CLOEXEC,
		    ai->ai_protocol)) < 0) {
			e = errno;
			continue;
		}
		if (connect(s, ai->ai_addr, ai->ai_addrlen) != 0) {
			e = errno;
			close(s);
			s = -1;
		}
	}
	freeaddrinfo(res);
	if (s < 0)
		snprintf(err, errlen, "%.100s port %s: %s", host, port,
		    strerror(e));
	return s;
}

int
output_udp_open(struct output_udp *u, const char *options,
    const char *const *known, const char *def_port, char *err,
    size_t errlen)
{
	char host[256], port[16];
	long n;

	u->sock = -1;
	if (input_options_check(options, known, err, errlen) != 0 ||
	    input_option_string(options, "host", UDP_DEFAULT_HOST, host,
	    sizeof host, err, errlen) != 0 ||
	    input_option_string(options, "port", def_port, port, sizeof port,
	    err, errlen) != 0)
		return -1;
	if (input_parse_long(port, 1, 65535, &n) != 0) {
		snprintf(err, errlen, "port '%s': not a port (1 to 65535)",
		    port);
		return -1;
	}
	if ((u->sock = udp_connect(host, port, err, errlen)) < 0)
		return -1;
	snprintf(u->peer, sizeof u->peer, "%.100s port %s", host, port);
	return 0;
}

void
output_udp_send(struct output *out, struct output_udp *u, const char *path,
    lo_message m, lo_bundle b)
{
	size_t len = m != NULL ? lo_message_length(m, path) :
	    lo_bundle_length(b);
	ssize_t n;

	/* Never more than a packet of ours: nine characters are less. */
	if (len > sizeof u->buf) {
		out->drops++;
		return;
	}
	if (m != NULL)
		lo_message_serialise(m, path, u->buf, &len);
	else
		lo_bundle_serialise(b, u->buf, &len);
	while ((n = send(u->sock, u->buf, len, MSG_DONTWAIT)) < 0 &&
	    errno == EINTR)
		continue;
	/* Refused, full, unreachable: this packet is lost, not the output. */
	if (n == (ssize_t)len)
		return;
	if (n < 0 && out->drop_what[0] == '\0')
		snprintf(out->drop_what, sizeof out->drop_what, "%s: %s",
		    u->peer, strerror(errno));
	out->drops++;
}

void
output_udp_close(struct output_udp *u)
{
	if (u->sock >= 0)
		close(u->sock);
	u->sock = -1;
}
