/* SPDX-License-Identifier: ISC */
/*
 * cmd-info.c - puppetmaster info: a summary of a take file.
 */
#include "config.h"

#include <langinfo.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "take-train.h"

#define SPARK_COLUMNS	60	/* at most */
#define SPARK_LABEL	12	/* "  distance |" */
#define SPARK_RANGE	28	/* "| 6.19 to 9.05 units apart", room for */

/*
 * Sparkline levels, lowest first: ASCII anywhere, blocks under UTF-8.
 * No blank level: a gap would read as missing rows.
 */
static const char *const spark_ascii[] = {
	".", ":", "-", "=", "+", "*", "#", "%", "@"
};
static const char *const spark_blocks[] = {
	"\u2581", "\u2582", "\u2583", "\u2584", "\u2585", "\u2586",
	"\u2587", "\u2588"
};

struct speeds {
	double mean, max;	/* world units per second */
};

static struct speeds
path_speeds(const struct pm_pose *p, size_t n, double rate)
{
	struct speeds s = { 0, 0 };

	for (size_t i = 1; i < n; i++) {
		double v = hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y) *
		    rate;

		s.mean += v;
		if (v > s.max)
			s.max = v;
	}
	if (n > 1)
		s.mean /= (double)(n - 1);
	return s;
}

/* Columns for n rows: one per row for a short take, and no more than
   the width leaves beside the label and the range. */
static size_t
spark_columns(size_t n)
{
	size_t room = (size_t)(cmd_columns() - SPARK_LABEL - SPARK_RANGE);

	if (room > SPARK_COLUMNS)
		room = SPARK_COLUMNS;
	if (room < 10)
		room = 10;
	return n < room ? n : room;
}

/*
 * One sparkline of v[0..n): each column the mean of its share of the
 * rows, from the lowest column (lowest level) to the highest (top
 * level), and after it "LOW to HIGH UNIT".  A range under a tenth of
 * the highest is drawn as that tenth, so a steady value stays level.
 */
static void
spark(const char *label, const double *v, size_t n, int blocks,
    const char *unit)
{
	const char *const *level = blocks ? spark_blocks : spark_ascii;
	size_t nlevels = blocks ? 8 : 9, cols = spark_columns(n);
	double mean[SPARK_COLUMNS], low = INFINITY, top = -INFINITY, span;

	for (size_t c = 0; c < cols; c++) {
		size_t from = c * n / cols, to = (c + 1) * n / cols;

		mean[c] = 0;
		for (size_t i = from; i < to; i++)
			mean[c] += v[i];
		mean[c] /= (double)(to - from);
		low = fmin(low, mean[c]);
		top = fmax(top, mean[c]);
	}
	/* Rounding in the file must not fill a steady line's range. */
	span = fmax(top - low, 0.1 * fabs(top));
	printf("  %-9s|", label);
	for (size_t c = 0; c < cols; c++)
		fputs(level[span > 0 ? (size_t)floor((mean[c] - low) / span *
		    (double)(nlevels - 1) + 0.5) : 0], stdout);
	printf("| %.2f to %.2f %s\n", low, top, unit);
}

/* Speed at each row, units/s: from the row before (row 0 as row 1). */
static void
row_speeds(const struct pm_pose *p, size_t n, double rate, double *v)
{
	for (size_t i = 1; i < n; i++)
		v[i] = hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y) * rate;
	v[0] = n > 1 ? v[1] : 0;
}

/* Distance and speeds over the take, as text sparklines. */
static void
print_sparklines(const struct take *t, int blocks)
{
	double *v = malloc(t->n * sizeof *v);

	if (v == NULL) {
		printf("over time: (no memory for %zu rows)\n", t->n);
		return;
	}
	cmd_wrapf(stdout, 11, "over time: %zu columns of %.2f s, each line "
	    "from its lowest '%s' to its highest '%s'", spark_columns(t->n),
	    (double)t->n / t->rate / (double)spark_columns(t->n),
	    blocks ? "\u2581" : ".", blocks ? "\u2588" : "@");
	if (t->reactor != NULL) {
		for (size_t i = 0; i < t->n; i++)
			v[i] = hypot(t->reactor[i].x - t->main[i].x,
			    t->reactor[i].y - t->main[i].y);
		spark("distance", v, t->n, blocks, "units apart");
	}
	row_speeds(t->main, t->n, t->rate, v);
	spark("main", v, t->n, blocks, "units/s");
	if (t->reactor != NULL) {
		row_speeds(t->reactor, t->n, t->rate, v);
		spark("reactor", v, t->n, blocks, "units/s");
	}
	free(v);
}

/* Whether the terminal's locale is UTF-8, so blocks can be shown. */
static int
locale_utf8(void)
{
	if (setlocale(LC_CTYPE, "") == NULL)
		return 0;
	return strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
}

/*
 * What the reactor does while the main character stands, and whether the
 * take showed enough to tell: a slow demonstrator is still arriving in
 * short stands, and reads as one that moves on.
 */
#define INFO_STAND_SHOWN_S	2.0

/* How late the reactor answers, and what it was learnt from. */
static void
print_reaction(const struct pm_behavior *b)
{
	double response, reaction = pm_behavior_reaction(b, &response);

	printf("reaction:  %.3g s late, ", reaction);
	if (pm_behavior_params(b)->reaction >= 0)
		printf("as set\n");
	else if (response < 0)
		printf("learnt: the demonstrator never answered an approach "
		    "(or the take is too short)\n");
	else
		printf("learnt: the demonstrator answered in %.3g s\n",
		    response);
}

static void
print_standing(const struct pm_behavior *b)
{
	double longest;
	int holds = pm_behavior_stand_hold(b, &longest);

	cmd_wrapf(stdout, 11, "standing:  %s while the main character stands "
	    "(its longest stand %.1f s)", holds ? "holds its place" :
	    "moves on", longest);
	if (longest < INFO_STAND_SHOWN_S)
		printf("           a guess: show a stand of a few seconds to "
		    "teach it\n");
}

/* How the engine will take the reactor's look, as it decides on training. */
static void
print_look(const struct pm_behavior *b)
{
	if (b == NULL) {
		printf("look:      (too short to train)\n");
		return;
	}
	printf("look:      %s\n", pm_behavior_look_mode(b) == PM_LOOK_BEARING ?
	    "relative to the main character (facing it, or looking away)" :
	    "relative to its own heading (looking where it goes)");
	printf("placing:   %.2f of the main's turns followed (1: its frame, "
	    "0: the world)\n", pm_behavior_frame_follow(b));
	cmd_wrapf(stdout, 11, "units:     %.4g world unit%s to the engine's, %s",
	    pm_behavior_units(b), pm_behavior_units(b) == 1 ? "" : "s",
	    pm_behavior_params(b)->units > 0 ?
	    "as set" : pm_behavior_units(b) == 1 ?
	    "as given (the main's pace is the defaults')" :
	    "from the main's pace");
	print_reaction(b);
	print_standing(b);
}

/*
 * The engine parameters the take carries, and how they were chosen; tu
 * says whether they were chosen just now (take_tune_untuned()).
 */
static void
print_params(const struct take *t, const struct take_tuning *tu)
{
	printf("params:    ");
	if (t->nparam == 0)
		printf("the engine's defaults");
	for (size_t i = 0; i < t->nparam; i++)
		printf("%s%s %g", i > 0 ? ", " : "", t->param[i].name,
		    t->param[i].value);
	if (tu->why[0] != '\0')
		printf(" (not tuned: %s)", tu->why);
	printf("\n");
	if (t->tuned)
		cmd_wrapf(stdout, 11, "tuned:     held-out score %.3f, the "
		    "defaults' %.3f (%ld trials; lower is closer)", t->tune_score,
		    t->tune_base, t->tune_trials);
	if (tu->tuned)
		printf("           chosen now: the take has none of its own, "
		    "so it plays tuned so\n"
		    "           (puppetmaster tune writes them in; --no-tune "
		    "plays the defaults)\n");
}

enum { INFO_ASCII, INFO_NO_TUNE };

static int
cmd_info(int argc, char **argv)
{
	struct take t;
	struct take_tuning tu;
	struct speeds ms, rs;
	struct cmd_args p;
	struct pm_behavior *b = NULL;
	const char *path;
	char does[128];
	unsigned flags = take_train_flags();
	int c, ascii = 0;

	cmd_args_start(&p, &cmd_info_entry, argc, argv);
	while ((c = cmd_args_next(&p)) >= 0) {
		if (c == INFO_ASCII)
			ascii = 1;
		else if (c == INFO_NO_TUNE)
			flags &= ~(unsigned)TAKE_TRAIN_TUNE;
	}
	if (c == CMD_ARGS_EXIT)
		return p.status;
	if (p.nrest != 1)
		return cmd_usage_error("info", "wants one TAKE file, got %d",
		    p.nrest);
	path = p.rest[0];
	if (cmd_load_input(path, &t) != 0)
		return 1;
	ms = path_speeds(t.main, t.n, t.rate);
	printf("file:      %s\n", path);
	printf("name:      %s\n", t.name[0] ? t.name : "(none)");
	printf("rows:      %zu\n", t.n);
	printf("duration:  %.3f s (t %.3f to %.3f)\n", (double)t.n / t.rate,
	    t.t0, t.t0 + (double)(t.n - 1) / t.rate);
	printf("rate:      %g Hz\n", t.rate);
	printf("stage:     %g x %g\n", t.stage_w, t.stage_h);
	printf("kind:      %s\n", t.reactor ? "behaviour (main and reactor)"
	    : "input (main only)");
	if (t.reactor != NULL) {
		/* What synth and the interface will play. */
		take_tune_untuned(&t, flags, &tu);
		if (take_train(&t, 0, &b) != PM_OK)
			b = NULL;
	}
	/*
	 * As the interface's first screen says it, which names a nameless
	 * take by its file.
	 */
	if (b != NULL) {
		if (t.name[0] == '\0') {
			const char *base = strrchr(path, '/');

			snprintf(t.name, sizeof t.name, "%.*s",
			    (int)strcspn(base ? base + 1 : path, "."),
			    base ? base + 1 : path);
		}
		take_describe(does, sizeof does, &t, b);
		cmd_wrapf(stdout, 11, "does:      %s", does);
	}
	printf("main:      speed mean %.2f, max %.2f units/s\n", ms.mean,
	    ms.max);
	if (t.reactor != NULL) {
		double dmean = 0, dmin = INFINITY, dmax = 0;

		rs = path_speeds(t.reactor, t.n, t.rate);
		for (size_t i = 0; i < t.n; i++) {
			double d = hypot(t.reactor[i].x - t.main[i].x,
			    t.reactor[i].y - t.main[i].y);

			dmean += d;
			dmin = d < dmin ? d : dmin;
			dmax = d > dmax ? d : dmax;
		}
		dmean /= (double)t.n;
		printf("reactor:   speed mean %.2f, max %.2f units/s\n",
		    rs.mean, rs.max);
		printf("distance:  mean %.2f, min %.2f, max %.2f units\n",
		    dmean, dmin, dmax);
		print_look(b);
		print_params(&t, &tu);
	}
	print_sparklines(&t, !ascii && locale_utf8());
	pm_behavior_free(b);
	take_free(&t);
	return 0;
}

static const struct cmd_option info_options[] = {
	[INFO_ASCII] = { "ascii", 0, NULL, "sparklines in ASCII, even under "
	    "a UTF-8 locale" },
	[INFO_NO_TUNE] = { "no-tune", 0, NULL, "show an untuned take "
	    "untuned, as --no-tune plays it" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_info_entry = {
	.name = "info",
	.run = cmd_info,
	.usage = "TAKE",
	.summary = "Print a summary of a take file, with sparklines of the "
	    "distance\nand the speeds over time.",
	.options = info_options,
};
