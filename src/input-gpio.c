/* SPDX-License-Identifier: ISC */
/*
 * input-gpio.c - GPIO pucks and buttons through libgpiod.
 *
 * Each character is driven by quadrature encoders (x, y and heading), or
 * by a four-line joystick that moves it at a set speed while a line is
 * held, plus a heading encoder.  Three buttons give the record, play and
 * stop commands.  One source builds against libgpiod 1.6 and 2.x; the
 * two differ only in how lines are requested and edges read, kept in the
 * hw_* functions below.
 *
 * Every edge is read from the kernel with its timestamp.  A software
 * filter drops an edge within the debounce time of that line's last kept
 * one (quadrature.c) and counts it in in->bad, with both APIs: the 2.x
 * kernel could debounce, but what it drops nobody can count.  The
 * descriptor fd returns is an epoll set of the line descriptors (one a
 * line in 1.6, one for the request in 2.x) and a timer that ticks at the
 * front end's rate while a joystick line is held (or events wait for
 * room), so held lines move the character without edges.  A line whose
 * last edge was a bounce may have settled at the level the filter hid:
 * the debounce time after the last bounce a one-shot timer (in the same
 * set) has it read again, and a changed level is taken as an edge then,
 * not at the line's next edge.
 *
 * A line is an offset or a name, with its own bias and polarity after a
 * colon if it needs them; the chip a path, a name under /dev, a number
 * or a label, or, when not given and lines are named, the first chip
 * that has the first named line (as gpiofind does).
 */
#include "config.h"

#include <errno.h>
#include <gpiod.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <sys/epoll.h>
#include <sys/timerfd.h>

#include "input.h"
#include "quadrature.h"
#include "regular-file.h"
#include "clock.h"

#define CONSUMER	"puppetmaster"
#define MAX_LINES	24	/* 6 encoders, 2 joysticks, 3 buttons */
#define EDGE_BATCH	64	/* edges read per call at most */
#define CMD_QUEUE	EDGE_BATCH	/* room for a batch of presses */
#define TAG_TIMER	UINT32_MAX
#define TAG_REQUEST	(UINT32_MAX - 1)
#define TAG_SETTLE	(UINT32_MAX - 2)
#define PI		3.14159265358979323846
#define SPEC_MAX	48	/* a line as given, with its :flags */

/* The options read; config= may add more from a file. */
static const char *const known_options[] = {
	"chip", "main-x", "main-y", "main-dir", "main-joy",
	"reactor-x", "reactor-y", "reactor-dir", "reactor-joy",
	"record", "play", "stop", "scale", "turn", "speed", "debounce",
	"active-low", "bias", "config", NULL
};

enum axis { AXIS_X, AXIS_Y, AXIS_DIR };
enum bias { BIAS_AS_IS, BIAS_PULL_UP, BIAS_PULL_DOWN, BIAS_DISABLE };
enum joy { JOY_UP, JOY_DOWN, JOY_LEFT, JOY_RIGHT };

enum role {
	ROLE_ENC_A,	/* what: the encoder */
	ROLE_ENC_B,
	ROLE_JOY,	/* what: who * 4 + enum joy */
	ROLE_BUTTON,	/* what: enum input_command */
};

struct line {
	char spec[32];		/* as given: an offset or a name */
	char label[32];		/* what it does, for messages */
	enum bias bias;		/* bias=, or the line's own :flag */
	int active_low;		/* active-low, or :active-low/:active-high */
	unsigned offset;
	enum role role;
	int what;
	int level;		/* 1 active */
	struct quad_filter filter;	/* the debounce */
	int unsettled;		/* its last edge was dropped: read it again */
#ifndef HAVE_LIBGPIOD_V2
	struct gpiod_line *line;
#endif
};

struct encoder {
	int used;
	int a, b;		/* line indices */
	int pending;		/* a line changed, not yet decoded */
	struct quad q;
};

struct edge {
	int line;
	int level;
	uint64_t t_ns;
};

struct gpio {
	struct gpiod_chip *chip;
#ifdef HAVE_LIBGPIOD_V2
	struct gpiod_line_request *req;
	struct gpiod_edge_event_buffer *buf;
#endif
	char chip_name[64];
	char chip_path[80];	/* as opened, for what the read says */
	int chip_given;		/* chip= was given */
	int epfd, timerfd;
	int timer_armed;
	int settlefd;		/* the debounce time after a bounce */
	int bounced;		/* an edge was dropped in this read */
	int dead;

	struct line lines[MAX_LINES];
	int nlines;
	struct encoder enc[2][3];	/* [who][axis] */
	int joy[2];			/* who has a joystick */

	double scale, turn, speed;
	uint32_t debounce_us;
	int active_low;
	enum bias bias;

	struct pm_pose pose[2];
	int dirty[2];
	uint64_t joy_t_ns;		/* held lines moved up to here */
	enum input_command cmds[CMD_QUEUE];
	int ncmds;
};

/* Parsing the options. */

/* Split "A/B/..." into n line specs; -1 if the count or a name is wrong. */
static int
split_specs(const char *val, char specs[][SPEC_MAX], int n)
{
	const char *p = val;

	for (int i = 0; i < n; i++) {
		const char *end = strchr(p, '/');
		size_t len = end != NULL ? (size_t)(end - p) : strlen(p);

		if (len == 0 || len >= sizeof specs[i] ||
		    (i == n - 1) != (end == NULL))
			return -1;
		memcpy(specs[i], p, len);
		specs[i][len] = '\0';
		p += len + 1;
	}
	return 0;
}

static const char *const bias_name[] = {
	[BIAS_AS_IS] = "as-is", [BIAS_PULL_UP] = "pull-up",
	[BIAS_PULL_DOWN] = "pull-down", [BIAS_DISABLE] = "disable",
};

/* The bias a word names, or -1. */
static int
bias_of(const char *w)
{
	for (int b = 0; b < (int)(sizeof bias_name / sizeof bias_name[0]); b++)
		if (strcmp(w, bias_name[b]) == 0)
			return b;
	return -1;
}

/*
 * A line's own settings after its name, "NAME:FLAG:FLAG", each a bias
 * (pull-up, pull-down, disable, as-is) or active-low / active-high; they
 * win over bias= and active-low for that line.
 */
static int
line_flags(struct line *l, char *flags, char *err, size_t errlen)
{
	char *save = NULL;

	for (char *w = strtok_r(flags, ":", &save); w != NULL;
	    w = strtok_r(NULL, ":", &save)) {
		int b = bias_of(w);

		if (b >= 0)
			l->bias = (enum bias)b;
		else if (strcmp(w, "active-low") == 0 ||
		    strcmp(w, "active-high") == 0)
			l->active_low = w[7] == 'l';
		else {
			snprintf(err, errlen, "%s: '%s' is not pull-up, "
			    "pull-down, disable, as-is, active-low or "
			    "active-high", l->label, w);
			return -1;
		}
	}
	return 0;
}

static int
add_line(struct gpio *g, const char *spec, const char *label,
    enum role role, int what, char *err, size_t errlen)
{
	char name[SPEC_MAX], *flags;
	struct line *l;

	if (g->nlines == MAX_LINES) {
		snprintf(err, errlen, "more than %d lines", MAX_LINES);
		return -1;
	}
	l = &g->lines[g->nlines];
	snprintf(name, sizeof name, "%s", spec);
	if ((flags = strchr(name, ':')) != NULL)
		*flags++ = '\0';
	if (strlen(name) >= sizeof l->spec ||
	    strlen(label) >= sizeof l->label) {
		snprintf(err, errlen, "%s: line name too long", label);
		return -1;
	}
	memcpy(l->spec, name, strlen(name) + 1);
	memcpy(l->label, label, strlen(label) + 1);
	l->role = role;
	l->what = what;
	l->bias = g->bias;
	l->active_low = g->active_low;
	if (flags != NULL && (name[0] == '\0' ||
	    line_flags(l, flags, err, errlen) != 0)) {
		if (name[0] == '\0')
			snprintf(err, errlen, "%s: '%s' has no line", label,
			    spec);
		return -1;
	}
	return g->nlines++;
}

/* The key's lines, n of them ("A/B" or "UP/DOWN/LEFT/RIGHT"); 0 if absent. */
static int
get_specs(const char *opts, const char *key, char specs[][SPEC_MAX], int n,
    char *err, size_t errlen)
{
	char buf[4 * SPEC_MAX];
	int r = input_option(opts, key, buf, sizeof buf);

	if (r == 0)
		return 0;
	if (r < 0 || split_specs(buf, specs, n) != 0) {
		snprintf(err, errlen, "%s: '%s' is not %s", key,
		    r < 0 ? "(too long)" : buf,
		    n == 2 ? "A/B (two line offsets or names)" :
		    "UP/DOWN/LEFT/RIGHT (four line offsets or names)");
		return -1;
	}
	return 1;
}

static int
parse_character(struct gpio *g, const char *opts, int who, char *err,
    size_t errlen)
{
	static const char *const axis_name[3] = { "x", "y", "dir" };
	static const char *const joy_name[4] = {
		"up", "down", "left", "right"
	};
	const char *whoname = who == INPUT_MAIN ? "main" : "reactor";
	char key[16], label[32], specs[4][SPEC_MAX];
	int r;

	for (int ax = 0; ax < 3; ax++) {
		struct encoder *e = &g->enc[who][ax];

		snprintf(key, sizeof key, "%s-%s", whoname, axis_name[ax]);
		if ((r = get_specs(opts, key, specs, 2, err, errlen)) < 0)
			return -1;
		if (r == 0)
			continue;
		e->used = 1;
		snprintf(label, sizeof label, "%s A", key);
		if ((e->a = add_line(g, specs[0], label, ROLE_ENC_A,
		    who * 3 + ax, err, errlen)) < 0)
			return -1;
		snprintf(label, sizeof label, "%s B", key);
		if ((e->b = add_line(g, specs[1], label, ROLE_ENC_B,
		    who * 3 + ax, err, errlen)) < 0)
			return -1;
	}
	snprintf(key, sizeof key, "%s-joy", whoname);
	if ((r = get_specs(opts, key, specs, 4, err, errlen)) < 0)
		return -1;
	if (r == 0)
		return 0;
	if (g->enc[who][AXIS_X].used || g->enc[who][AXIS_Y].used) {
		snprintf(err, errlen, "%s-joy and %s-x/%s-y cannot both be "
		    "given", whoname, whoname, whoname);
		return -1;
	}
	g->joy[who] = 1;
	for (int j = 0; j < 4; j++) {
		snprintf(label, sizeof label, "%s %s", key, joy_name[j]);
		if (add_line(g, specs[j], label, ROLE_JOY, who * 4 + j, err,
		    errlen) < 0)
			return -1;
	}
	return 0;
}

/* Whether s is a whole decimal number; its value in *out. */
static int
is_offset(const char *s, unsigned *out)
{
	char *end;
	unsigned long v;

	if (*s < '0' || *s > '9')
		return 0;
	errno = 0;
	v = strtoul(s, &end, 10);
	if (errno != 0 || *end != '\0' || v > 0xffffffu)
		return 0;
	*out = (unsigned)v;
	return 1;
}

/* Whether two line specs are the same line (as far as names tell). */
static int
same_line(const char *a, const char *b)
{
	unsigned x, y;

	if (is_offset(a, &x) && is_offset(b, &y))
		return x == y;
	return strcmp(a, b) == 0;
}

static void
duplicate(const struct gpio *g, int first, int second, char *err,
    size_t errlen)
{
	snprintf(err, errlen, "line %s is both %s and %s",
	    g->lines[second].spec, g->lines[first].label,
	    g->lines[second].label);
}

static int
parse_options(struct gpio *g, const char *opts, char *err, size_t errlen)
{
	static const char *const button_key[3] = { "record", "play", "stop" };
	static const enum input_command button_cmd[3] = {
		INPUT_CMD_RECORD, INPUT_CMD_PLAY, INPUT_CMD_STOP
	};
	char buf[64], specs[1][SPEC_MAX];
	double debounce;
	int r;

	if (input_options_check(opts, known_options, err, errlen) != 0)
		return -1;
	r = input_option(opts, "chip", buf, sizeof buf);
	if (r < 0 || (r > 0 && buf[0] == '\0')) {
		snprintf(err, errlen, "chip: not a chip name or path");
		return -1;
	}
	snprintf(g->chip_name, sizeof g->chip_name, "%s",
	    r > 0 ? buf : "gpiochip0");
	g->chip_given = r > 0;
	if (input_option_number(opts, "scale", 0.5, 0, 0, HUGE_VAL,
	    &g->scale, err, errlen) != 0 ||
	    input_option_number(opts, "turn", PI / 24, 0, 0, HUGE_VAL,
	    &g->turn, err, errlen) != 0 ||
	    input_option_number(opts, "speed", 20, 0, 1, HUGE_VAL, &g->speed,
	    err, errlen) != 0 ||
	    input_option_number(opts, "debounce", 2000, 0, 1, 1000000,
	    &debounce, err, errlen) != 0)
		return -1;
	if (debounce > 1000000 || debounce != floor(debounce)) {
		snprintf(err, errlen, "debounce: %g is not a whole number of "
		    "microseconds up to 1000000", debounce);
		return -1;
	}
	g->debounce_us = (uint32_t)debounce;
	r = input_option(opts, "active-low", buf, sizeof buf);
	if (r != 0 && (r < 0 || (strcmp(buf, "0") != 0 &&
	    strcmp(buf, "1") != 0))) {
		snprintf(err, errlen, "active-low: '%s' is not 0 or 1",
		    r < 0 ? "(too long)" : buf);
		return -1;
	}
	g->active_low = r > 0 && strcmp(buf, "1") == 0;
	r = input_option(opts, "bias", buf, sizeof buf);
	g->bias = r > 0 && bias_of(buf) >= 0 ? (enum bias)bias_of(buf) :
	    BIAS_AS_IS;
	if (r != 0 && (r < 0 || bias_of(buf) < 0)) {
		snprintf(err, errlen, "bias: '%s' is not pull-up, pull-down, "
		    "disable or as-is", r < 0 ? "(too long)" : buf);
		return -1;
	}
	if (parse_character(g, opts, INPUT_MAIN, err, errlen) != 0 ||
	    parse_character(g, opts, INPUT_REACTOR, err, errlen) != 0)
		return -1;
	for (int i = 0; i < 3; i++) {
		if ((r = get_specs(opts, button_key[i], specs, 1, err,
		    errlen)) < 0)
			return -1;
		if (r > 0 && add_line(g, specs[0], button_key[i],
		    ROLE_BUTTON, (int)button_cmd[i], err, errlen) < 0)
			return -1;
	}
	if (g->nlines == 0) {
		snprintf(err, errlen, "no lines given (main-x=A/B, "
		    "main-joy=UP/DOWN/LEFT/RIGHT, record=LINE, ...)");
		return -1;
	}
	/* A line given twice, before any chip is opened. */
	for (int i = 0; i < g->nlines; i++)
		for (int j = 0; j < i; j++)
			if (same_line(g->lines[j].spec, g->lines[i].spec)) {
				duplicate(g, j, i, err, errlen);
				return -1;
			}
	return 0;
}

/*
 * The options of a config file, one key=value a line, # comments, as one
 * "k=v,k=v" string before the command line's own (which win); NULL with
 * a message naming file and line.
 */
static char *
read_config(const char *path, const char *opts, char *err, size_t errlen)
{
	static const char *const file_options[] = {
		"chip", "main-x", "main-y", "main-dir", "main-joy",
		"reactor-x", "reactor-y", "reactor-dir", "reactor-joy",
		"record", "play", "stop", "scale", "turn", "speed",
		"debounce", "active-low", "bias", NULL
	};
	const char *cause;
	FILE *f = regular_fopen(path, &cause);
	char line[256], why[128], *all;
	size_t len = 0, cap = strlen(opts) + 2;
	int n = 0;

	if (f == NULL) {
		snprintf(err, errlen, "config %s: %s", path, cause);
		return NULL;
	}
	if ((all = malloc(cap)) == NULL) {
		fclose(f);
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	all[0] = '\0';
	while (fgets(line, sizeof line, f) != NULL) {
		char *s = line, *e;
		size_t sl;

		n++;
		if (strchr(line, '\n') == NULL && !feof(f)) {
			snprintf(err, errlen, "%s:%d: line too long", path, n);
			goto fail;
		}
		if ((e = strchr(s, '#')) != NULL)
			*e = '\0';
		while (*s == ' ' || *s == '\t')
			s++;
		e = s + strlen(s);
		while (e > s && (e[-1] == ' ' || e[-1] == '\t' ||
		    e[-1] == '\n' || e[-1] == '\r'))
			*--e = '\0';
		if (*s == '\0')
			continue;
		/* Blanks around the '=' are fine. */
		if ((e = strchr(s, '=')) != NULL) {
			char *k = e, *v = e + 1;

			while (k > s && (k[-1] == ' ' || k[-1] == '\t'))
				k--;
			while (*v == ' ' || *v == '\t')
				v++;
			*k = '=';
			memmove(k + 1, v, strlen(v) + 1);
		}
		if (strchr(s, ',') != NULL || strchr(s, ' ') != NULL ||
		    strchr(s, '\t') != NULL) {
			snprintf(err, errlen, "%s:%d: not one key=value",
			    path, n);
			goto fail;
		}
		if (input_options_check(s, file_options, why,
		    sizeof why) != 0) {
			snprintf(err, errlen, "%s:%d: %s", path, n, why);
			goto fail;
		}
		sl = strlen(s);
		if (len + sl + 2 + strlen(opts) + 2 > cap) {
			char *p;

			cap = (len + sl + strlen(opts) + 4) * 2;
			if ((p = realloc(all, cap)) == NULL) {
				snprintf(err, errlen, "out of memory");
				goto fail;
			}
			all = p;
		}
		memcpy(all + len, s, sl);
		len += sl;
		all[len++] = ',';
		all[len] = '\0';
	}
	if (ferror(f)) {
		snprintf(err, errlen, "config %s: %s", path, strerror(errno));
		goto fail;
	}
	fclose(f);
	memcpy(all + len, opts, strlen(opts) + 1);
	return all;
fail:
	fclose(f);
	free(all);
	return NULL;
}

static int hw_value(struct gpio *g, const struct line *l);

/*
 * Whether a line descriptor's events say its chip is gone: the kernel
 * hangs up a request whose chip was removed (errno ENODEV, as its read
 * would fail).
 */
static int
hung_up(uint32_t events)
{
	if ((events & (EPOLLERR | EPOLLHUP)) == 0)
		return 0;
	errno = ENODEV;
	return 1;
}

/* A line's level as it is requested, or a message naming it. */
static int
hw_first_value(struct gpio *g, struct line *l, char *err, size_t errlen)
{
	int v = hw_value(g, l);

	if (v < 0) {
		snprintf(err, errlen, "line %s (%s) on chip %s: cannot read: "
		    "%s", l->spec, l->label, g->chip_name, strerror(errno));
		return -1;
	}
	l->level = v;
	return 0;
}

/* The hardware: the libgpiod 2.x API. */
#ifdef HAVE_LIBGPIOD_V2

static int
hw_resolve(struct gpio *g, struct line *l, char *err, size_t errlen)
{
	if (is_offset(l->spec, &l->offset)) {
		struct gpiod_chip_info *info = gpiod_chip_get_info(g->chip);
		size_t n;

		if (info == NULL) {
			snprintf(err, errlen, "chip %s: %s", g->chip_name,
			    strerror(errno));
			return -1;
		}
		n = gpiod_chip_info_get_num_lines(info);
		gpiod_chip_info_free(info);
		if (l->offset >= n) {
			snprintf(err, errlen, "chip %s has no line %s (%s; "
			    "it has %zu)", g->chip_name, l->spec, l->label, n);
			return -1;
		}
		return 0;
	}
	int off = gpiod_chip_get_line_offset_from_name(g->chip, l->spec);

	if (off < 0) {
		snprintf(err, errlen, "chip %s has no line named '%s' (%s)",
		    g->chip_name, l->spec, l->label);
		return -1;
	}
	l->offset = (unsigned)off;
	return 0;
}

/* Whether the chip's label is label. */
static int
hw_labelled(struct gpiod_chip *chip, const char *label)
{
	struct gpiod_chip_info *info = gpiod_chip_get_info(chip);
	int same;

	if (info == NULL)
		return 0;
	same = strcmp(gpiod_chip_info_get_label(info), label) == 0;
	gpiod_chip_info_free(info);
	return same;
}

static int
hw_has_line(struct gpiod_chip *chip, const char *name)
{
	return gpiod_chip_get_line_offset_from_name(chip, name) >= 0;
}

/* After a request failed with EBUSY: say which line, and who holds it. */
static void
busy_message(struct gpio *g, char *err, size_t errlen)
{
	for (int i = 0; i < g->nlines; i++) {
		struct line *l = &g->lines[i];
		struct gpiod_line_info *info =
		    gpiod_chip_get_line_info(g->chip, l->offset);
		const char *who;

		if (info == NULL)
			continue;
		if (gpiod_line_info_is_used(info)) {
			who = gpiod_line_info_get_consumer(info);
			snprintf(err, errlen, "line %s (%s) on chip %s is busy"
			    " (used by '%s')", l->spec, l->label, g->chip_name,
			    who != NULL ? who : "?");
			gpiod_line_info_free(info);
			return;
		}
		gpiod_line_info_free(info);
	}
	snprintf(err, errlen, "lines on chip %s are busy", g->chip_name);
}

/* A requested line's level, 1 active; -1 (errno) if it cannot be read. */
static int
hw_value(struct gpio *g, const struct line *l)
{
	enum gpiod_line_value v = gpiod_line_request_get_value(g->req,
	    l->offset);

	if (v == GPIOD_LINE_VALUE_ERROR)
		return -1;
	return v == GPIOD_LINE_VALUE_ACTIVE;
}

static int
hw_request(struct gpio *g, char *err, size_t errlen)
{
	struct gpiod_line_settings *ls = gpiod_line_settings_new();
	struct gpiod_line_config *lc = gpiod_line_config_new();
	struct gpiod_request_config *rc = gpiod_request_config_new();
	static const enum gpiod_line_bias bias[] = {
		[BIAS_AS_IS] = GPIOD_LINE_BIAS_AS_IS,
		[BIAS_PULL_UP] = GPIOD_LINE_BIAS_PULL_UP,
		[BIAS_PULL_DOWN] = GPIOD_LINE_BIAS_PULL_DOWN,
		[BIAS_DISABLE] = GPIOD_LINE_BIAS_DISABLED,
	};
	struct epoll_event ev = { .events = EPOLLIN };
	int rv = -1, saved, ok;

	ok = ls != NULL && lc != NULL && rc != NULL &&
	    gpiod_line_settings_set_direction(ls,
	    GPIOD_LINE_DIRECTION_INPUT) == 0 &&
	    gpiod_line_settings_set_edge_detection(ls,
	    GPIOD_LINE_EDGE_BOTH) == 0;
	/* Each line with its own bias and polarity (the config copies). */
	for (int i = 0; ok && i < g->nlines; i++) {
		struct line *l = &g->lines[i];

		gpiod_line_settings_set_active_low(ls, l->active_low);
		ok = gpiod_line_settings_set_bias(ls, bias[l->bias]) == 0 &&
		    gpiod_line_config_add_line_settings(lc, &l->offset, 1,
		    ls) == 0;
	}
	if (!ok) {
		snprintf(err, errlen, "chip %s: cannot set up a request: %s",
		    g->chip_name, strerror(errno));
		goto out;
	}
	gpiod_request_config_set_consumer(rc, CONSUMER);
	g->req = gpiod_chip_request_lines(g->chip, rc, lc);
	if (g->req == NULL) {
		saved = errno;
		if (saved == EBUSY)
			busy_message(g, err, errlen);
		else
			snprintf(err, errlen, "chip %s: cannot request the "
			    "lines: %s", g->chip_name, strerror(saved));
		goto out;
	}
	for (int i = 0; i < g->nlines; i++)
		if (hw_first_value(g, &g->lines[i], err, errlen) != 0)
			goto out;
	if ((g->buf = gpiod_edge_event_buffer_new(EDGE_BATCH)) == NULL) {
		snprintf(err, errlen, "out of memory");
		goto out;
	}
	ev.data.u32 = TAG_REQUEST;
	if (epoll_ctl(g->epfd, EPOLL_CTL_ADD,
	    gpiod_line_request_get_fd(g->req), &ev) != 0) {
		snprintf(err, errlen, "chip %s: epoll: %s", g->chip_name,
		    strerror(errno));
		goto out;
	}
	rv = 0;
out:
	gpiod_request_config_free(rc);
	gpiod_line_config_free(lc);
	gpiod_line_settings_free(ls);
	return rv;
}

/*
 * Pending edges, oldest first, up to max; -1 (errno) if the device
 * failed.
 */
static int
hw_read(struct gpio *g, struct edge *out, int max)
{
	struct epoll_event ev[2];
	int ready = 0, n, k = 0;

	n = epoll_wait(g->epfd, ev, 2, 0);
	for (int i = 0; i < n; i++)
		if (ev[i].data.u32 == TAG_REQUEST) {
			if (hung_up(ev[i].events))
				return -1;
			ready = 1;
		}
	if (!ready)
		return 0;
	n = gpiod_line_request_read_edge_events(g->req, g->buf,
	    (size_t)max);
	if (n < 0)
		return -1;
	for (int i = 0; i < n; i++) {
		struct gpiod_edge_event *e =
		    gpiod_edge_event_buffer_get_event(g->buf,
		    (unsigned long)i);
		unsigned off = gpiod_edge_event_get_line_offset(e);

		for (int j = 0; j < g->nlines; j++)
			if (g->lines[j].offset == off) {
				out[k].line = j;
				out[k].level = gpiod_edge_event_get_event_type(
				    e) == GPIOD_EDGE_EVENT_RISING_EDGE;
				out[k].t_ns =
				    gpiod_edge_event_get_timestamp_ns(e);
				k++;
				break;
			}
	}
	return k;
}

static void
hw_close(struct gpio *g)
{
	if (g->buf != NULL)
		gpiod_edge_event_buffer_free(g->buf);
	if (g->req != NULL)
		gpiod_line_request_release(g->req);
}

/* The hardware: the libgpiod 1.6 API. */
#else

static int
hw_labelled(struct gpiod_chip *chip, const char *label)
{
	return strcmp(gpiod_chip_label(chip), label) == 0;
}

static int
hw_has_line(struct gpiod_chip *chip, const char *name)
{
	return gpiod_chip_find_line(chip, name) != NULL;
}

static int
hw_resolve(struct gpio *g, struct line *l, char *err, size_t errlen)
{
	if (is_offset(l->spec, &l->offset)) {
		if ((l->line = gpiod_chip_get_line(g->chip,
		    l->offset)) == NULL) {
			snprintf(err, errlen, "chip %s has no line %s (%s)",
			    g->chip_name, l->spec, l->label);
			return -1;
		}
		return 0;
	}
	if ((l->line = gpiod_chip_find_line(g->chip, l->spec)) == NULL) {
		snprintf(err, errlen, "chip %s has no line named '%s' (%s)",
		    g->chip_name, l->spec, l->label);
		return -1;
	}
	l->offset = gpiod_line_offset(l->line);
	return 0;
}

/* A requested line's level, 1 active; -1 (errno) if it cannot be read. */
static int
hw_value(struct gpio *g, const struct line *l)
{
	(void)g;
	return gpiod_line_get_value(l->line);
}

static int
hw_request(struct gpio *g, char *err, size_t errlen)
{
	static const int bias[] = {
		[BIAS_AS_IS] = 0,
		[BIAS_PULL_UP] = GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP,
		[BIAS_PULL_DOWN] = GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_DOWN,
		[BIAS_DISABLE] = GPIOD_LINE_REQUEST_FLAG_BIAS_DISABLE,
	};
	struct gpiod_line_request_config rc = {
		.consumer = CONSUMER,
		.request_type = GPIOD_LINE_REQUEST_EVENT_BOTH_EDGES,
	};

	for (int i = 0; i < g->nlines; i++) {
		struct line *l = &g->lines[i];
		struct epoll_event ev = { .events = EPOLLIN };

		rc.flags = bias[l->bias] |
		    (l->active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0);
		if (gpiod_line_request(l->line, &rc, 0) != 0) {
			if (errno == EBUSY)
				snprintf(err, errlen, "line %s (%s) on chip %s "
				    "is busy", l->spec, l->label, g->chip_name);
			else
				snprintf(err, errlen, "line %s (%s) on chip %s:"
				    " cannot request: %s", l->spec, l->label,
				    g->chip_name, strerror(errno));
			return -1;
		}
		if (hw_first_value(g, l, err, errlen) != 0)
			return -1;
		ev.data.u32 = (uint32_t)i;
		if (epoll_ctl(g->epfd, EPOLL_CTL_ADD,
		    gpiod_line_event_get_fd(l->line), &ev) != 0) {
			snprintf(err, errlen, "chip %s: epoll: %s",
			    g->chip_name, strerror(errno));
			return -1;
		}
	}
	return 0;
}

/*
 * Pending edges, oldest first, up to max; -1 (errno) if the device
 * failed.  Each line has its own descriptor: take one edge from each
 * ready line a round, never more than is ready (a read would block),
 * then put the lines' edges in time order.
 */
static int
hw_read(struct gpio *g, struct edge *out, int max)
{
	struct epoll_event ev[MAX_LINES + 1];
	int k = 0, n;

	while (k < max && (n = epoll_wait(g->epfd, ev, MAX_LINES + 1,
	    0)) > 0) {
		int got = 0;

		for (int i = 0; i < n && k < max; i++) {
			struct gpiod_line_event le;
			uint32_t tag = ev[i].data.u32;

			if (tag >= (uint32_t)g->nlines)
				continue;	/* a timer's */
			if (hung_up(ev[i].events) ||
			    gpiod_line_event_read(g->lines[tag].line,
			    &le) != 0)
				return -1;
			out[k].line = (int)tag;
			out[k].level =
			    le.event_type == GPIOD_LINE_EVENT_RISING_EDGE;
			out[k].t_ns = (uint64_t)le.ts.tv_sec * 1000000000u +
			    (uint64_t)le.ts.tv_nsec;
			k++;
			got = 1;
		}
		if (!got)
			break;
	}
	/* Stable insertion sort by time: few edges, mostly in order. */
	for (int i = 1; i < k; i++) {
		struct edge e = out[i];
		int j = i;

		for (; j > 0 && out[j - 1].t_ns > e.t_ns; j--)
			out[j] = out[j - 1];
		out[j] = e;
	}
	return k;
}

static void
hw_close(struct gpio *g)
{
	/* gpiod_chip_close() releases the chip's lines. */
	(void)g;
}

#endif

/* Decoding. */

static void
clamp_pose(const struct input *in, struct pm_pose *p)
{
	if (p->x < 0)
		p->x = 0;
	if (p->x > in->stage_w)
		p->x = in->stage_w;
	if (p->y < 0)
		p->y = 0;
	if (p->y > in->stage_h)
		p->y = in->stage_h;
}

/* Move the characters on joysticks for what was held up to t_ns. */
static void
joy_advance(struct input *in, struct gpio *g, uint64_t t_ns)
{
	double dt;

	if (t_ns <= g->joy_t_ns)
		return;
	dt = (double)(t_ns - g->joy_t_ns) / 1e9;
	g->joy_t_ns = t_ns;
	for (int who = 0; who < 2; who++) {
		int held[4] = { 0, 0, 0, 0 };
		double vx, vy;

		if (!g->joy[who])
			continue;
		for (int i = 0; i < g->nlines; i++)
			if (g->lines[i].role == ROLE_JOY &&
			    g->lines[i].what / 4 == who)
				held[g->lines[i].what % 4] = g->lines[i].level;
		vx = (held[JOY_RIGHT] - held[JOY_LEFT]) * g->speed;
		vy = (held[JOY_UP] - held[JOY_DOWN]) * g->speed;
		if (vx == 0 && vy == 0)
			continue;
		g->pose[who].x += vx * dt;
		g->pose[who].y += vy * dt;
		clamp_pose(in, &g->pose[who]);
		g->dirty[who] = 1;
	}
}

/* The encoder a line belongs to, or NULL. */
static struct encoder *
line_encoder(struct gpio *g, const struct line *l)
{
	if (l->role != ROLE_ENC_A && l->role != ROLE_ENC_B)
		return NULL;
	return &g->enc[l->what / 3][l->what % 3];
}

/* A step of encoder what (who * 3 + axis) moves its character. */
static void
encoder_step(struct input *in, struct gpio *g, int what)
{
	int who = what / 3, ax = what % 3, step;
	struct encoder *enc = &g->enc[who][ax];
	struct pm_pose *p = &g->pose[who];
	long errors = enc->q.errors;

	step = quad_feed(&enc->q, g->lines[enc->a].level,
	    g->lines[enc->b].level);
	if (enc->q.errors != errors)
		in->bad++;
	if (step == 0)
		return;
	if (ax == AXIS_X)
		p->x += step * g->scale;
	else if (ax == AXIS_Y)
		p->y += step * g->scale;
	else
		p->dir = remainder(p->dir + step * g->turn, 2 * PI);
	clamp_pose(in, p);
	g->dirty[who] = 1;
}

/*
 * Apply the edges, oldest first.  Two edges of one encoder with the same
 * timestamp are one sample: both lines changed at once, which decodes as
 * an invalid transition (counted in in->bad, no step).
 */
static void
edges_apply(struct input *in, struct gpio *g, const struct edge *e, int n,
    uint64_t now)
{
	for (int i = 0; i < n; i++) {
		struct line *l = &g->lines[e[i].line];
		struct encoder *enc = line_encoder(g, l);
		int changed = 1;

		/* A bounce: dropped, and counted; read again once settled. */
		l->unsettled = !quad_filter_accept(&l->filter, e[i].t_ns,
		    g->debounce_us);
		if (l->unsettled) {
			changed = 0;
			in->bad++;
			g->bounced = 1;
		}
		if (l->level == e[i].level)
			changed = 0;
		/* A stamp from another clock (old kernels) counts as now. */
		if (changed && l->role == ROLE_JOY)
			joy_advance(in, g, e[i].t_ns < now ? e[i].t_ns : now);
		if (changed)
			l->level = e[i].level;
		if (enc != NULL) {
			if (changed)
				enc->pending = 1;
			if (i + 1 < n && e[i + 1].t_ns == e[i].t_ns &&
			    line_encoder(g, &g->lines[e[i + 1].line]) == enc)
				continue;
			if (enc->pending)
				encoder_step(in, g, l->what);
			enc->pending = 0;
		} else if (changed && l->role == ROLE_BUTTON && l->level &&
		    g->ncmds < CMD_QUEUE)
			g->cmds[g->ncmds++] = (enum input_command)l->what;
	}
}

static int
joy_held(const struct gpio *g)
{
	for (int i = 0; i < g->nlines; i++)
		if (g->lines[i].role == ROLE_JOY && g->lines[i].level)
			return 1;
	return 0;
}

/*
 * Tick while a joystick line is held or events wait; quiet otherwise.
 * The first tick comes at once: what is waiting is given now.
 */
static void
timer_set(struct input *in, struct gpio *g, int on)
{
	struct itimerspec its;
	double period = 1.0 / (in->rate > 0 ? in->rate : 40);

	if (on == g->timer_armed)
		return;
	memset(&its, 0, sizeof its);
	if (on) {
		its.it_interval.tv_sec = (time_t)period;
		its.it_interval.tv_nsec =
		    (long)((period - (double)(time_t)period) * 1e9);
		its.it_value.tv_nsec = 1;
	}
	if (timerfd_settime(g->timerfd, 0, &its, NULL) == 0)
		g->timer_armed = on;
}

/* After a bounce, wait the debounce time from now (again). */
static void
settle_arm(struct gpio *g)
{
	struct itimerspec its;

	memset(&its, 0, sizeof its);
	its.it_value.tv_sec = (time_t)(g->debounce_us / 1000000);
	its.it_value.tv_nsec = (long)(g->debounce_us % 1000000) * 1000 + 1;
	timerfd_settime(g->settlefd, 0, &its, NULL);
}

/*
 * The debounce time passed since the last bounce: each line whose last
 * edge was dropped is read, and where it settled is an edge now (lines
 * of one encoder at once, as one sample).
 */
static void
settle_lines(struct input *in, struct gpio *g, uint64_t now)
{
	struct edge e[MAX_LINES];
	int n = 0, v;

	for (int i = 0; i < g->nlines; i++) {
		struct line *l = &g->lines[i];

		if (!l->unsettled)
			continue;
		l->unsettled = 0;
		if ((v = hw_value(g, l)) < 0 || v == l->level)
			continue;
		e[n].line = i;
		e[n].level = v;
		e[n++].t_ns = now;
	}
	/* Where a line settled is its level, whatever the filter says. */
	for (int i = 0; i < n; i++)
		quad_filter_init(&g->lines[e[i].line].filter);
	edges_apply(in, g, e, n, now);
}

/* Finding the chip. */

#define CHIPS_MAX	64	/* /dev/gpiochip0 to 63 are looked through */

/*
 * The first of /dev/gpiochip0... labelled label, or else having a line
 * named line, into g->chip; 0, or -1 if none.
 */
static int
find_chip(struct gpio *g, const char *label, const char *line)
{
	char path[32];

	for (int k = 0; k < CHIPS_MAX; k++) {
		struct gpiod_chip *c;

		snprintf(path, sizeof path, "/dev/gpiochip%d", k);
		if ((c = gpiod_chip_open(path)) == NULL)
			continue;
		if (label != NULL ? hw_labelled(c, label) :
		    hw_has_line(c, line)) {
			g->chip = c;
			snprintf(g->chip_name, sizeof g->chip_name,
			    "gpiochip%d", k);
			snprintf(g->chip_path, sizeof g->chip_path, "%s",
			    path);
			return 0;
		}
		gpiod_chip_close(c);
	}
	return -1;
}

/* Whether the lines move who (encoders or a joystick). */
static int
drives(const struct gpio *g, int who)
{
	for (int ax = 0; ax < 3; ax++)
		if (g->enc[who][ax].used)
			return 1;
	return g->joy[who];
}

/* A line given by name, not offset, or NULL. */
static const struct line *
first_named(const struct gpio *g)
{
	unsigned off;

	for (int i = 0; i < g->nlines; i++)
		if (!is_offset(g->lines[i].spec, &off))
			return &g->lines[i];
	return NULL;
}

/*
 * The chip: chip= as a path, a name under /dev, a number or a label; or,
 * with no chip= and a named line, the first chip that has it.
 */
static int
open_chip(struct gpio *g, char *err, size_t errlen)
{
	const struct line *named = first_named(g);
	char *path = g->chip_path;
	size_t len = sizeof g->chip_path;
	unsigned k;
	int e;

	if (!g->chip_given && named != NULL) {
		if (find_chip(g, NULL, named->spec) == 0)
			return 0;
		snprintf(err, errlen, "no GPIO chip has a line named '%s' (%s)",
		    named->spec, named->label);
		return -1;
	}
	if (strchr(g->chip_name, '/') != NULL)
		snprintf(path, len, "%s", g->chip_name);
	else if (is_offset(g->chip_name, &k))
		snprintf(path, len, "/dev/gpiochip%u", k);
	else
		snprintf(path, len, "/dev/%s", g->chip_name);
	if ((g->chip = gpiod_chip_open(path)) != NULL)
		return 0;
	e = errno;
	if (e == ENOENT && strchr(g->chip_name, '/') == NULL &&
	    find_chip(g, g->chip_name, NULL) == 0)
		return 0;
	if (strcmp(path, g->chip_name) == 0)
		snprintf(err, errlen, "cannot open chip %s: %s", g->chip_name,
		    strerror(e));
	else
		snprintf(err, errlen, "cannot open chip %s (%s): %s%s",
		    g->chip_name, path, strerror(e), e == ENOENT ?
		    ", and no chip has that label" : "");
	return -1;
}

/* The backend. */

static void gpio_close(struct input *in);

static int
gpio_open(struct input *in, const char *options, char *err, size_t errlen)
{
	struct gpio *g;
	char path[4096], *opts = NULL;
	struct epoll_event ev = { .events = EPOLLIN };
	int r;

	if ((g = calloc(1, sizeof *g)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	g->epfd = g->timerfd = g->settlefd = -1;
	in->priv = g;
	r = input_option(options, "config", path, sizeof path);
	if (r < 0) {
		snprintf(err, errlen, "config: file name too long");
		goto fail;
	}
	if (r > 0 && (opts = read_config(path, options, err,
	    errlen)) == NULL)
		goto fail;
	if (parse_options(g, opts != NULL ? opts : options, err,
	    errlen) != 0)
		goto fail;
	free(opts);
	opts = NULL;

	/*
	 * Encoders count from where the characters start, mid-stage, and
	 * say so at once: a still puck is still a pose (a session records
	 * from its first tick, not from the first edge).
	 */
	for (int i = 0; i < 2; i++) {
		g->pose[i].x = in->stage_w / 2;
		g->pose[i].y = in->stage_h / 2;
		g->pose[i].dir = 0;
		g->dirty[i] = drives(g, i);
	}
	if ((g->epfd = epoll_create1(EPOLL_CLOEXEC)) < 0 ||
	    (g->timerfd = timerfd_create(CLOCK_MONOTONIC,
	    TFD_NONBLOCK | TFD_CLOEXEC)) < 0 ||
	    (g->settlefd = timerfd_create(CLOCK_MONOTONIC,
	    TFD_NONBLOCK | TFD_CLOEXEC)) < 0) {
		snprintf(err, errlen, "cannot make descriptors: %s",
		    strerror(errno));
		goto fail;
	}
	ev.data.u32 = TAG_TIMER;
	if (epoll_ctl(g->epfd, EPOLL_CTL_ADD, g->timerfd, &ev) != 0) {
		snprintf(err, errlen, "epoll: %s", strerror(errno));
		goto fail;
	}
	ev.data.u32 = TAG_SETTLE;
	if (epoll_ctl(g->epfd, EPOLL_CTL_ADD, g->settlefd, &ev) != 0) {
		snprintf(err, errlen, "epoll: %s", strerror(errno));
		goto fail;
	}

	if (open_chip(g, err, errlen) != 0)
		goto fail;
	for (int i = 0; i < g->nlines; i++) {
		if (hw_resolve(g, &g->lines[i], err, errlen) != 0)
			goto fail;
		/* A name and an offset for one line show only now. */
		for (int j = 0; j < i; j++)
			if (g->lines[j].offset == g->lines[i].offset) {
				duplicate(g, j, i, err, errlen);
				goto fail;
			}
	}
	if (hw_request(g, err, errlen) != 0)
		goto fail;
	for (int who = 0; who < 2; who++)
		for (int ax = 0; ax < 3; ax++) {
			struct encoder *e = &g->enc[who][ax];

			if (e->used)
				quad_init(&e->q, g->lines[e->a].level,
				    g->lines[e->b].level);
		}
	g->joy_t_ns = clock_now_ns();
	timer_set(in, g, joy_held(g) || g->dirty[0] || g->dirty[1]);
	return 0;
fail:
	free(opts);
	gpio_close(in);
	return -1;
}

static int
gpio_fd(struct input *in)
{
	struct gpio *g = in->priv;

	return g->epfd;
}

static int
gpio_read(struct input *in, struct input_event *ev, int max)
{
	struct gpio *g = in->priv;
	struct edge edges[EDGE_BATCH];
	uint64_t ticks, now = clock_now_ns();
	int n = 0, k, room, settled;

	if (g->dead)
		return 0;
	/* Clear the ticks; EAGAIN when one has not fired is fine. */
	if (read(g->timerfd, &ticks, sizeof ticks) < 0)
		ticks = 0;
	settled = read(g->settlefd, &ticks, sizeof ticks) > 0;
	g->bounced = 0;
	/* An edge makes at most one command. */
	room = CMD_QUEUE - g->ncmds;
	if (room > EDGE_BATCH)
		room = EDGE_BATCH;
	if (room > 0) {
		if ((k = hw_read(g, edges, room)) < 0) {
			/* Said once; the events end with it. */
			snprintf(in->failed, sizeof in->failed, "%s: read "
			    "error: %s", g->chip_path, strerror(errno));
			g->dead = 1;
			timer_set(in, g, 0);
			epoll_ctl(g->epfd, EPOLL_CTL_DEL, g->timerfd, NULL);
			epoll_ctl(g->epfd, EPOLL_CTL_DEL, g->settlefd, NULL);
#ifdef HAVE_LIBGPIOD_V2
			epoll_ctl(g->epfd, EPOLL_CTL_DEL,
			    gpiod_line_request_get_fd(g->req), NULL);
#else
			for (int i = 0; i < g->nlines; i++)
				epoll_ctl(g->epfd, EPOLL_CTL_DEL,
				    gpiod_line_event_get_fd(g->lines[i].line),
				    NULL);
#endif
			if (max > 0) {
				memset(&ev[0], 0, sizeof ev[0]);
				ev[0].type = INPUT_END;
				return 1;
			}
			return 0;
		}
		edges_apply(in, g, edges, k, now);
	}
	/*
	 * A bounce now waits its own debounce time, as do lines whose edges
	 * wait for room; else read the lines.
	 */
	if (g->bounced || (settled && room <= 0))
		settle_arm(g);
	else if (settled)
		settle_lines(in, g, now);
	joy_advance(in, g, now);

	k = 0;
	while (n < max && k < g->ncmds) {
		memset(&ev[n], 0, sizeof ev[n]);
		ev[n].type = INPUT_COMMAND;
		ev[n++].command = g->cmds[k++];
	}
	memmove(g->cmds, g->cmds + k, (size_t)(g->ncmds - k) *
	    sizeof g->cmds[0]);
	g->ncmds -= k;
	for (int who = 0; who < 2 && n < max; who++)
		if (g->dirty[who]) {
			memset(&ev[n], 0, sizeof ev[n]);
			ev[n].type = INPUT_POSE;
			ev[n].who = (enum input_who)who;
			ev[n++].pose = g->pose[who];
			g->dirty[who] = 0;
		}
	timer_set(in, g, joy_held(g) || g->ncmds > 0 || g->dirty[0] ||
	    g->dirty[1]);
	return n;
}

static void
gpio_close(struct input *in)
{
	struct gpio *g = in->priv;

	if (g == NULL)
		return;
	hw_close(g);
	if (g->chip != NULL)
		gpiod_chip_close(g->chip);
	if (g->timerfd >= 0)
		close(g->timerfd);
	if (g->settlefd >= 0)
		close(g->settlefd);
	if (g->epfd >= 0)
		close(g->epfd);
	free(g);
	in->priv = NULL;
}

const struct input_ops input_gpio_ops = {
	.name = "gpio",
	.help = "GPIO encoders and buttons: chip=gpiochip0|N|LABEL,"
	    "main-x=A/B,main-y=A/B,main-dir=A/B|main-joy=U/D/L/R,"
	    "reactor-...,record=L,play=L,stop=L (a line: offset or name, "
	    "then :pull-up,:active-low...),scale=0.5,turn=0.13,speed=20,"
	    "debounce=2000,active-low,bias=pull-up,config=FILE",
	.open = gpio_open,
	.fd = gpio_fd,
	.read = gpio_read,
	.close = gpio_close,
};
