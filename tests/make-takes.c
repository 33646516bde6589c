/* SPDX-License-Identifier: ISC */
/*
 * make-takes.c - write a demonstration take played by a scripted
 * puppeteer: a wandering main character and a rule-based reactor.
 *
 *	make-takes [-n NAME] [-s STAND] KIND SECONDS SEED [OUTPUT]
 *
 * KIND is a puppeteer_name() ("follower", "avoider", "circler", "lover",
 * "bully", "friend", "afraid"), or "path" for an input with the main
 * character's path alone; NAME the take's name (default: the kind's).
 * SECONDS the length, SEED an unsigned decimal number that picks the path
 * and the reactor's quirks, OUTPUT the take file ("-", the default, is
 * standard output).  -s STAND has the main character stand still for
 * STAND seconds halfway through (the wandering path waits for it).  The
 * same arguments always write the same file.  Exit status: 0 written, 1
 * could not write, 2 usage.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "puppeteer.h"
#include "take.h"

#define RATE	40.0

static void
usage(void)
{
	enum puppeteer_kind k;

	fprintf(stderr, "usage: make-takes [-n NAME] [-s STAND] KIND SECONDS "
	    "SEED [OUTPUT]\nKIND is path (main character only) or one of:");
	for (k = 0; k < PUP_KIND_COUNT; k++)
		fprintf(stderr, " %s", puppeteer_name(k));
	fprintf(stderr, "\n");
	exit(2);
}

/* Parse an unsigned decimal seed; strtoull alone would take "-1". */
static int
parse_seed(const char *s, uint64_t *out)
{
	unsigned long long v;
	char *end;

	if (!isdigit((unsigned char)s[0]))
		return -1;
	errno = 0;
	v = strtoull(s, &end, 10);
	if (errno != 0 || *end != '\0')
		return -1;
	*out = (uint64_t)v;
	return 0;
}

/* Parse a length in seconds into a row count within what takes allow. */
static int
parse_rows(const char *s, size_t *out)
{
	double v;
	char *end;

	errno = 0;
	v = strtod(s, &end);
	if (end == s || *end != '\0' || errno != 0 || !isfinite(v) || v <= 0)
		return -1;
	v = floor(v * RATE + 0.5);
	if (v < 1 || v > (double)TAKE_ROWS_MAX)
		return -1;
	*out = (size_t)v;
	return 0;
}

int
main(int argc, char **argv)
{
	enum puppeteer_kind kind = PUP_FOLLOWER;
	struct take t;
	const char *output, *name = NULL;
	int path_only;
	char err[512];
	uint64_t seed;
	size_t n, stand = 0;

	for (;;) {
		if (argc > 2 && strcmp(argv[1], "-n") == 0)
			name = argv[2];
		else if (argc > 2 && strcmp(argv[1], "-s") == 0) {
			if (parse_rows(argv[2], &stand) != 0) {
				fprintf(stderr, "make-takes: bad stand in "
				    "seconds: %s\n", argv[2]);
				usage();
			}
		} else
			break;
		argc -= 2;
		argv += 2;
	}
	if (argc < 4 || argc > 5)
		usage();
	path_only = strcmp(argv[1], "path") == 0;
	if (!path_only && puppeteer_from_name(argv[1], &kind) != 0) {
		fprintf(stderr, "make-takes: unknown kind: %s\n", argv[1]);
		usage();
	}
	if (parse_rows(argv[2], &n) != 0) {
		fprintf(stderr, "make-takes: bad length in seconds: %s\n",
		    argv[2]);
		usage();
	}
	if (parse_seed(argv[3], &seed) != 0) {
		fprintf(stderr, "make-takes: bad seed: %s\n", argv[3]);
		usage();
	}
	output = argc == 5 ? argv[4] : "-";

	/* take_init() gives the default stage and rate; say them anyway. */
	take_init(&t);
	t.rate = RATE;
	t.stage_w = PUP_STAGE_W;
	t.stage_h = PUP_STAGE_H;
	snprintf(t.name, sizeof t.name, "%s", name != NULL ? name :
	    path_only ? "path" : puppeteer_name(kind));
	if (take_alloc(&t, n, !path_only) != 0) {
		fprintf(stderr, "make-takes: %s\n", strerror(errno));
		return 1;
	}
	path_wander(t.main, n, t.rate, t.stage_w, t.stage_h, seed);
	if (stand > 0)
		path_stand(t.main, n, n / 2, stand);
	if (!path_only)
		puppeteer_react_stage(kind, t.main, n, t.rate, t.stage_w,
		    t.stage_h, NULL, seed, t.reactor);

	if (take_write(output, &t, err, sizeof err) != 0) {
		fprintf(stderr, "make-takes: %s\n", err);
		take_free(&t);
		return 1;
	}
	take_free(&t);
	return 0;
}
