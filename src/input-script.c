/* SPDX-License-Identifier: ISC */
/*
 * input-script.c - a take's path fed as if a user drove it: one row per
 * tick at the take's rate, for demos and scripted replay tests.
 *
 *	--input script:[file=]PATH[,reactor][,loop]
 *
 * With `reactor` the take's reactor is fed as well (a whole
 * demonstration, for recording); with `loop` it starts again at the end,
 * else the input ends after the last row.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input.h"
#include "take.h"

struct script {
	struct take take;
	double pos;		/* next row, fractional */
	double step;		/* rows per tick: take rate / tick rate */
	int reactor, loop, ended;
};

static int
script_open(struct input *in, const char *options, char *err, size_t errlen)
{
	static const char *const known[] = { "file", "reactor", "loop", NULL };
	char path[4096], flag[8], why[512];
	struct script *s;
	int found;

	/* script:TAKE, the common case, is script:file=TAKE. */
	if ((found = input_options_main(options, known, "file", path,
	    sizeof path, err, errlen)) < 0)
		return -1;
	if (found == 0 || path[0] == '\0') {
		snprintf(err, errlen, "wants a take file: script:PATH");
		return -1;
	}
	if ((s = calloc(1, sizeof *s)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	if (take_read(path, &s->take, why, sizeof why) != 0) {
		snprintf(err, errlen, "%s", why);
		free(s);
		return -1;
	}
	s->reactor = input_option(options, "reactor", flag, sizeof flag) == 1;
	s->loop = input_option(options, "loop", flag, sizeof flag) == 1;
	if (s->reactor && s->take.reactor == NULL) {
		snprintf(err, errlen, "%s: no reactor columns to feed", path);
		take_free(&s->take);
		free(s);
		return -1;
	}
	s->step = s->take.rate / in->rate;
	in->priv = s;
	return 0;
}

static int
script_fd(struct input *in)
{
	(void)in;
	return -1;		/* a clock, not a device: read every tick */
}

static int
script_read(struct input *in, struct input_event *ev, int max)
{
	struct script *s = in->priv;
	size_t row;
	int n = 0;

	if (s->ended || max < 2)
		return 0;
	if (s->pos >= (double)s->take.n && s->loop)
		s->pos = 0;
	if (s->pos >= (double)s->take.n) {
		s->ended = 1;
		ev[0] = (struct input_event){ .type = INPUT_END };
		return 1;
	}
	row = (size_t)s->pos;
	ev[n++] = (struct input_event){ .type = INPUT_POSE,
	    .who = INPUT_MAIN, .pose = s->take.main[row] };
	if (s->reactor)
		ev[n++] = (struct input_event){ .type = INPUT_POSE,
		    .who = INPUT_REACTOR, .pose = s->take.reactor[row] };
	s->pos += s->step;
	return n;
}

static void
script_close(struct input *in)
{
	struct script *s = in->priv;

	if (s == NULL)
		return;
	take_free(&s->take);
	free(s);
	in->priv = NULL;
}

const struct input_ops input_script_ops = {
	.name = "script",
	.help = "script:TAKE[,reactor][,loop]  a take's main path, one row "
	    "a tick",
	.open = script_open,
	.fd = script_fd,
	.read = script_read,
	.close = script_close,
};
