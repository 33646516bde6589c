/* SPDX-License-Identifier: ISC */
/*
 * cmd-plot.c - puppetmaster plot: a take's paths on its stage as SVG.
 *
 * One panel per take: the stage (its size from the take), each
 * character's path as a polyline with a ring at its start, a tick in its
 * look direction every --ticks seconds and a dot with the time every
 * --marks seconds, the time placed where nothing else is drawn; a legend
 * under the panels.  With --synth, the behaviour's training and
 * a run synthesised from it along the take stand side by side.  The world
 * has y up, SVG y down: rows are flipped into pixels here, so the file
 * needs no transforms and every number in it is a pixel.
 */
#include "config.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "svg.h"
#include "take-train.h"

#define STAGE_PX_W	800.0	/* largest stage drawn, pixels */
#define STAGE_PX_H	560.0
#define MARGIN		20.0
#define HEADING		28.0	/* above each stage */
#define LEGEND_ROW	20.0
#define TICK_PX		18.0	/* length of a direction tick */
#define TICK_WIDTH	2.5	/* its stroke, on a white halo this much
				   wider each side */
#define TICK_HALO	1.5
#define START_R		6.0	/* the ring at a path's start */
#define TIME_FONT	10.0	/* pixels, as the style sheet says */
#define TIME_CHAR	6.0	/* a time label's width per character */
#define CELL		2.0	/* pixels of the map of what is drawn */
#define POINTS_MAX	20000	/* per path; longer ones are thinned */

#define DEFAULT_TICKS	1.0	/* seconds between direction ticks */
#define DEFAULT_MARKS	10.0	/* seconds between time marks */

/* How each character is drawn: a colour and a dash (without colour too). */
struct look {
	const char *cls, *label, *colour, *dash;
};

static const struct look main_look = {
	"main", "main character", "#1f5fbf", "none"
};
static const struct look reactor_look = {
	"reactor", "reactor", "#c0392b", "6 3"
};
static const struct look synth_look = {
	"reactor synthesised", "reactor, synthesised", "#d9822b", "2 3"
};
static const char *const extra_colours[] = {
	"#2e8b57", "#8e44ad", "#7f8c8d", "#b8860b"
};
#define NCOLOURS (sizeof extra_colours / sizeof extra_colours[0])

struct panel {
	const struct take *t;
	const char *heading;
	const struct look *reactor;	/* how its first reactor is drawn */
	double x, y, w, h, scale;	/* stage on the page, pixels */
};

struct plot {
	double ticks, marks;		/* seconds */
	struct panel panel[2];
	size_t npanels;
};

/*
 * Which cells of a stage hold ink (a path, a tick, a dot or a label
 * placed already), so that a time label goes where it hides nothing.
 */
struct ink {
	unsigned char *cell;		/* NULL: no map, labels go anywhere */
	long cols, rows;
};

/* A label's box on the stage, pixels. */
struct box {
	double x0, y0, x1, y1;
};

/* Row i of a path, in the panel's pixels. */
static double
px(const struct panel *p, const struct pm_pose *q)
{
	return q->x * p->scale;
}

static double
py(const struct panel *p, const struct pm_pose *q)
{
	return (p->t->stage_h - q->y) * p->scale;
}

/* Rows a thinned path keeps: every step-th, and the last. */
static size_t
path_step(size_t n)
{
	return n <= POINTS_MAX ? 1 : (n + POINTS_MAX - 2) / (POINTS_MAX - 1);
}

/* Every how many rows an event of period seconds falls; at least 1. */
static size_t
every_rows(double period, double rate)
{
	double r = floor(period * rate + 0.5);

	return r < 1 ? 1 : (size_t)r;
}

static long
ink_col(const struct ink *k, double x)
{
	long c = (long)floor(x / CELL);

	return c < 0 ? 0 : c >= k->cols ? k->cols - 1 : c;
}

static long
ink_row(const struct ink *k, double y)
{
	long r = (long)floor(y / CELL);

	return r < 0 ? 0 : r >= k->rows ? k->rows - 1 : r;
}

/* Ink along a segment, a cell at a time. */
static void
ink_line(struct ink *k, double x0, double y0, double x1, double y1)
{
	long n = (long)ceil(hypot(x1 - x0, y1 - y0) / (CELL / 2)) + 1;

	if (k->cell == NULL)
		return;
	for (long i = 0; i <= n; i++) {
		double u = (double)i / (double)n;

		k->cell[ink_row(k, y0 + u * (y1 - y0)) * k->cols +
		    ink_col(k, x0 + u * (x1 - x0))] = 1;
	}
}

/* Ink over a box (or how many of its cells hold ink, mark 0). */
static long
ink_box(struct ink *k, const struct box *b, int mark)
{
	long n = 0;

	if (k->cell == NULL)
		return 0;
	for (long r = ink_row(k, b->y0); r <= ink_row(k, b->y1); r++)
		for (long c = ink_col(k, b->x0); c <= ink_col(k, b->x1); c++) {
			n += k->cell[r * k->cols + c];
			if (mark)
				k->cell[r * k->cols + c] = 1;
		}
	return n;
}

/* Where the look tick of pose q ends, from (x, y). */
static void
tick_end(const struct pm_pose *q, double x, double y, double *x2,
    double *y2)
{
	/* World y is up, so the tick's y goes the other way. */
	*x2 = x + TICK_PX * cos(q->dir);
	*y2 = y - TICK_PX * sin(q->dir);
}

/* Ink of one path as drawn: its points, its ticks, its dots. */
static void
ink_path(struct ink *k, const struct plot *pl, const struct panel *p,
    const struct pm_pose *path)
{
	size_t n = p->t->n, step = path_step(n);
	size_t ticks = every_rows(pl->ticks, p->t->rate);
	size_t marks = every_rows(pl->marks, p->t->rate);

	for (size_t i = 0; i + 1 < n; i += step) {
		size_t j = i + step < n ? i + step : n - 1;

		ink_line(k, px(p, &path[i]), py(p, &path[i]), px(p, &path[j]),
		    py(p, &path[j]));
	}
	for (size_t i = 0; i < n; i += ticks) {
		double x = px(p, &path[i]), y = py(p, &path[i]), x2, y2;

		tick_end(&path[i], x, y, &x2, &y2);
		ink_line(k, x, y, x2, y2);
	}
	for (size_t i = 0; i < n; i += marks) {
		struct box b = { px(p, &path[i]) - 3, py(p, &path[i]) - 3,
		    px(p, &path[i]) + 3, py(p, &path[i]) + 3 };

		(void)ink_box(k, &b, 1);
	}
}

/*
 * Where the time label of the dot at (x, y) goes: the place nearest
 * the dot, round it, whose box holds no ink and lies on the stage, or
 * of those tried the one with least ink.  Its box is inked.
 */
static void
place_label(struct ink *k, const struct panel *p, double x, double y,
    const char *label, double *lx, double *ly)
{
	/* Round the dot: right, left, above, below, then the corners. */
	static const double dir[8][2] = { { 1, -1 }, { 1, 1 }, { -1, -1 },
	    { -1, 1 }, { 1, 0 }, { -1, 0 }, { 0, -1 }, { 0, 1 } };
	static const double gap[] = { 4, 10, 18, 28 };
	double w = TIME_CHAR * (double)strlen(label), h = TIME_FONT;
	long least = -1;
	struct box best = { 0, 0, 0, 0 };

	for (size_t g = 0; g < sizeof gap / sizeof gap[0]; g++)
		for (size_t d = 0; d < 8; d++) {
			/* The box's centre, its near side gap from the dot. */
			double cx = x + dir[d][0] * (gap[g] + w / 2),
			    cy = y + dir[d][1] * (gap[g] + h / 2);
			struct box b = { cx - w / 2, cy - h / 2, cx + w / 2,
			    cy + h / 2 };
			long n;

			if (b.x0 < 0 || b.y0 < 0 || b.x1 > p->w || b.y1 > p->h)
				continue;
			n = ink_box(k, &b, 0);
			if (least < 0 || n < least) {
				least = n;
				best = b;
			}
			if (n == 0)
				goto found;
		}
	if (least < 0)
		best = (struct box){ x + 4, y - 4 - h, x + 4 + w, y - 4 };
found:
	(void)ink_box(k, &best, 1);
	/* Text sits on its baseline, a fifth of the size above the foot. */
	*lx = best.x0;
	*ly = best.y1 - 0.2 * h;
}

static void
path_polyline(FILE *f, const struct panel *p, const struct pm_pose *path,
    const struct look *lk, const char *colour)
{
	size_t n = p->t->n, step = path_step(n);

	fprintf(f, "<polyline class=\"path %s\" fill=\"none\" stroke=\"%s\" "
	    "stroke-width=\"1.5\" stroke-dasharray=\"%s\" points=\"", lk->cls,
	    colour, lk->dash);
	for (size_t i = 0; i < n; i += step)
		fprintf(f, "%s%.2f,%.2f", i == 0 ? "" : " ", px(p, &path[i]),
		    py(p, &path[i]));
	if ((n - 1) % step != 0)
		fprintf(f, " %.2f,%.2f", px(p, &path[n - 1]),
		    py(p, &path[n - 1]));
	fputs("\"/>\n", f);
}

/* The look direction every so often: a tick from the character. */
static void
path_ticks(FILE *f, const struct plot *pl, const struct panel *p,
    const struct pm_pose *path, const struct look *lk, const char *colour)
{
	size_t every = every_rows(pl->ticks, p->t->rate);

	/* A white halo first, so a tick stands out on any path. */
	for (int halo = 1; halo >= 0; halo--) {
		fprintf(f, "<g class=\"%s %s\" stroke=\"%s\" "
		    "stroke-width=\"%.1f\" stroke-linecap=\"round\">\n",
		    halo ? "tick-halos" : "ticks", lk->cls,
		    halo ? "white" : colour,
		    TICK_WIDTH + (halo ? 2 * TICK_HALO : 0));
		for (size_t i = 0; i < p->t->n; i += every) {
			double x = px(p, &path[i]), y = py(p, &path[i]), x2,
			    y2;

			tick_end(&path[i], x, y, &x2, &y2);
			fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" "
			    "x2=\"%.2f\" y2=\"%.2f\"/>\n", x, y, x2, y2);
		}
		fputs("</g>\n", f);
	}
}

/*
 * A dot and the time since the take began, every so many seconds, the
 * time where it hides no ink.
 */
static void
path_marks(FILE *f, const struct plot *pl, const struct panel *p,
    const struct pm_pose *path, const struct look *lk, const char *colour,
    struct ink *k)
{
	size_t every = every_rows(pl->marks, p->t->rate);
	char label[32];

	fprintf(f, "<g class=\"marks %s\" fill=\"%s\">\n", lk->cls, colour);
	for (size_t i = 0; i < p->t->n; i += every) {
		double x = px(p, &path[i]), y = py(p, &path[i]), lx, ly;

		snprintf(label, sizeof label, "%g s", (double)i / p->t->rate);
		fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"3\"/>\n", x, y);
		place_label(k, p, x, y, label, &lx, &ly);
		svg_text(f, lx, ly, "time", label);
	}
	fputs("</g>\n", f);
}

/* A ring round the path's first point. */
static void
path_start(FILE *f, const struct panel *p, const struct pm_pose *path,
    const struct look *lk, const char *colour)
{
	fprintf(f, "<circle class=\"start %s\" cx=\"%.2f\" cy=\"%.2f\" "
	    "r=\"%.0f\" fill=\"none\" stroke=\"%s\" stroke-width=\"2\"/>\n",
	    lk->cls, px(p, &path[0]), py(p, &path[0]), START_R, colour);
}

/* The panel's characters: path, look, how drawn, colour. */
struct drawn {
	const struct pm_pose *path;
	const struct look *lk;
	const char *colour;
};

static void
draw_panel(FILE *f, const struct plot *pl, const struct panel *p)
{
	const struct take *t = p->t;
	struct look extra = { "reactor extra", NULL, NULL, "4 2 1 2" };
	struct drawn d[2 + TAKE_EXTRA_MAX];
	struct ink k;
	size_t nd = 0;

	svg_text(f, p->x, p->y - 10, "heading", p->heading);
	/* A stage of its own: its viewBox is the stage, and clips to it. */
	fprintf(f, "<svg class=\"stage\" x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" "
	    "height=\"%.2f\" viewBox=\"0 0 %.2f %.2f\">\n", p->x, p->y, p->w,
	    p->h, p->w, p->h);
	fprintf(f, "<desc>stage %g x %g units, %zu rows at %g Hz</desc>\n",
	    t->stage_w, t->stage_h, t->n, t->rate);
	fprintf(f, "<rect class=\"stage\" x=\"0\" y=\"0\" width=\"%.2f\" "
	    "height=\"%.2f\" fill=\"#fbfaf5\" stroke=\"#444\"/>\n", p->w, p->h);
	if (t->n == 0) {
		fputs("</svg>\n", f);
		return;
	}
	d[nd++] = (struct drawn){ t->main, &main_look, main_look.colour };
	if (t->reactor != NULL)
		d[nd++] = (struct drawn){ t->reactor, p->reactor,
		    p->reactor->colour };
	for (size_t i = 0; i < t->nextra && nd < 2 + TAKE_EXTRA_MAX; i++)
		d[nd++] = (struct drawn){ t->extra[i], &extra,
		    extra_colours[i % NCOLOURS] };
	/* Every path's ink is known before a time label is placed. */
	k.cols = (long)ceil(p->w / CELL);
	k.rows = (long)ceil(p->h / CELL);
	k.cell = calloc((size_t)(k.cols * k.rows), 1);
	for (size_t i = 0; i < nd; i++)
		ink_path(&k, pl, p, d[i].path);
	for (size_t i = 0; i < nd; i++) {
		path_polyline(f, p, d[i].path, d[i].lk, d[i].colour);
		path_ticks(f, pl, p, d[i].path, d[i].lk, d[i].colour);
	}
	for (size_t i = 0; i < nd; i++)
		path_marks(f, pl, p, d[i].path, d[i].lk, d[i].colour, &k);
	for (size_t i = 0; i < nd; i++)
		path_start(f, p, d[i].path, d[i].lk, d[i].colour);
	free(k.cell);
	fputs("</svg>\n", f);
}

/* One legend row: a sample of the line and its label. */
static void
legend_row(FILE *f, double x, double y, const char *colour,
    const char *dash, const char *label)
{
	fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
	    "stroke=\"%s\" stroke-width=\"2\" stroke-dasharray=\"%s\"/>\n",
	    x, y - 4, x + 30, y - 4, colour, dash);
	svg_text(f, x + 38, y, "legend", label);
}

/* The legend: who is who, then what the ticks and dots mean. */
static void
draw_legend(FILE *f, const struct plot *pl, double y)
{
	const struct panel *p;
	char label[64];
	size_t k, nextra = 0;
	int reactor = 0, synth = 0;

	for (size_t i = 0; i < pl->npanels; i++) {
		p = &pl->panel[i];
		if (p->t->reactor != NULL && p->reactor == &synth_look)
			synth = 1;
		else if (p->t->reactor != NULL)
			reactor = 1;
		if (p->t->nextra > nextra)
			nextra = p->t->nextra;
	}
	fputs("<g class=\"legend\">\n", f);
	legend_row(f, MARGIN, y += LEGEND_ROW, main_look.colour,
	    main_look.dash, main_look.label);
	if (reactor)
		legend_row(f, MARGIN, y += LEGEND_ROW, reactor_look.colour,
		    reactor_look.dash, synth ? "reactor, demonstrated" :
		    reactor_look.label);
	if (synth)
		legend_row(f, MARGIN, y += LEGEND_ROW, synth_look.colour,
		    synth_look.dash, synth_look.label);
	for (k = 0; k < nextra; k++) {
		snprintf(label, sizeof label, "reactor %zu%s", k + 2,
		    synth ? ", synthesised" : "");
		legend_row(f, MARGIN, y += LEGEND_ROW,
		    extra_colours[k % NCOLOURS], "4 2 1 2", label);
	}
	fprintf(f, "<circle class=\"start\" cx=\"%.1f\" cy=\"%.1f\" "
	    "r=\"%.0f\" fill=\"none\" stroke=\"#444\" stroke-width=\"2\"/>\n",
	    MARGIN + 15, (y += LEGEND_ROW) - 4, START_R);
	svg_text(f, MARGIN + 38, y, "legend", "start of each path");
	snprintf(label, sizeof label, "ticks: look direction every %g s",
	    pl->ticks);
	svg_text(f, MARGIN, y += LEGEND_ROW, "legend", label);
	snprintf(label, sizeof label, "dots: time since the start, every "
	    "%g s", pl->marks);
	svg_text(f, MARGIN, y + LEGEND_ROW, "legend", label);
	fputs("</g>\n", f);
}

/* Place the panels side by side, each stage as large as fits. */
static void
layout(struct plot *pl, double *width, double *height)
{
	double x = MARGIN, tallest = 0;

	for (size_t i = 0; i < pl->npanels; i++) {
		struct panel *p = &pl->panel[i];

		p->scale = fmin(STAGE_PX_W / p->t->stage_w,
		    STAGE_PX_H / p->t->stage_h);
		p->w = p->t->stage_w * p->scale;
		p->h = p->t->stage_h * p->scale;
		p->x = x;
		p->y = MARGIN + HEADING;
		x += p->w + MARGIN;
		tallest = fmax(tallest, p->h);
	}
	*width = x;
	*height = MARGIN + HEADING + tallest;
}

static void
plot_write(FILE *f, struct plot *pl)
{
	double w, h, legend_h;
	size_t nextra = 0, n = 0;
	char title[1024] = "";

	/* The document's title: what each panel shows. */
	for (size_t i = 0; i < pl->npanels && n < sizeof title; i++) {
		int k = snprintf(title + n, sizeof title - n, "%s%s",
		    i > 0 ? "; " : "", pl->panel[i].heading);

		n += k > 0 ? (size_t)k : 0;
	}
	layout(pl, &w, &h);
	for (size_t i = 0; i < pl->npanels; i++)
		if (pl->panel[i].t->nextra > nextra)
			nextra = pl->panel[i].t->nextra;
	/* Who is who (a row per panel besides main), starts, ticks, dots. */
	legend_h = LEGEND_ROW * (double)(4 + pl->npanels + nextra) + MARGIN;
	svg_begin(f, fmax(w, 420), h + legend_h, title);
	/* SVG 1.1 wants the style sheet's type. */
	fputs("<style type=\"text/css\">text { font: 12px sans-serif; fill: #222 } "
	    "text.heading { font-size: 14px; font-weight: bold } "
	    "text.time { font-size: 10px; fill: #555 }</style>\n", f);
	fputs("<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n", f);
	for (size_t i = 0; i < pl->npanels; i++)
		draw_panel(f, pl, &pl->panel[i]);
	draw_legend(f, pl, h);
	svg_end(f);
}

/*
 * Write the plot to path ("-": standard output) as take_write() writes a
 * take (safe-output.h).  0, or -1 and a message.
 */
static int
plot_output(const char *path, struct plot *pl)
{
	struct safe_output o;
	char err[512], why[160];

	/* A value the SVG cannot hold (-nan) fails the plot, not the file. */
	for (size_t i = 0; i < pl->npanels; i++)
		if (take_check(pl->panel[i].t, why, sizeof why) != 0) {
			cmd_error("%s: not plotted: %s", path, why);
			return -1;
		}
	if (safe_output_open(&o, path, 0, err, sizeof err) != 0) {
		cmd_error("%s", err);
		return -1;
	}
	plot_write(o.f, pl);
	if (safe_output_close(&o, err, sizeof err) != 0) {
		cmd_error("%s", err);
		return -1;
	}
	return 0;
}

/* A period in seconds for --ticks or --marks: positive, at most a day. */
static int
parse_period(const char *opt, const char *arg, double *out)
{
	char *end;
	double v = strtod(arg, &end);

	if (end == arg || *end != '\0' || !(v > 0) || v > 86400)
		return cmd_usage_error("plot", "--%s wants seconds (more than "
		    "0), not '%s'", opt, arg);
	*out = v;
	return 0;
}

/* The take alone, or the first behaviour's training beside a run. */
static int
plot_takes(const char *path, const char *const *synth, size_t nsynth,
    const char *output, struct plot *pl)
{
	struct take in, beh[TAKE_EXTRA_MAX + 1], out;
	char left[600], right[600];
	size_t loaded = 0;
	int rc = 1;

	if (cmd_load_input(path, &in) != 0)
		return 1;
	if (nsynth == 0) {
		snprintf(left, sizeof left, "%s%s%s", path, in.name[0] ?
		    ": " : "", in.name);
		pl->panel[0] = (struct panel){ &in, left, &reactor_look,
		    0, 0, 0, 0, 0 };
		pl->npanels = 1;
		rc = plot_output(output, pl) == 0 ? 0 : 1;
		take_free(&in);
		return rc;
	}
	for (; loaded < nsynth; loaded++)
		if (cmd_load_behavior(synth[loaded], &beh[loaded]) != 0)
			goto done;
	if (cmd_synthesize(beh, synth, nsynth, &in, path, NULL, 0,
	    DEFAULT_SPACING, take_train_flags(), &out) != 0)
		goto done;
	snprintf(left, sizeof left, "demonstrated: %s", synth[0]);
	snprintf(right, sizeof right, "synthesised along %s", path);
	pl->panel[0] = (struct panel){ &beh[0], left, &reactor_look,
	    0, 0, 0, 0, 0 };
	pl->panel[1] = (struct panel){ &out, right, &synth_look,
	    0, 0, 0, 0, 0 };
	pl->npanels = 2;
	rc = plot_output(output, pl) == 0 ? 0 : 1;
	take_free(&out);
done:
	for (size_t i = 0; i < loaded; i++)
		take_free(&beh[i]);
	take_free(&in);
	return rc;
}

enum { PLOT_OUTPUT, PLOT_SYNTH, PLOT_TICKS, PLOT_MARKS };

static const struct cmd_option plot_options[] = {
	[PLOT_OUTPUT] = { "output", 'o', "FILE.svg",
	    "write to FILE.svg, not standard output" },
	[PLOT_SYNTH] = { "synth", 0, "BEHAVIOR",
	    "draw beside BEHAVIOR's demonstration a run synthesised\n"
	    "from it along TAKE; again for more reactors" },
	[PLOT_TICKS] = { "ticks", 0, "SECONDS",
	    "a look direction tick this often (1)" },
	[PLOT_MARKS] = { "marks", 0, "SECONDS",
	    "a dot with the time this often (10)" },
	{ NULL, 0, NULL, NULL }
};

static int
cmd_plot(int argc, char **argv)
{
	struct plot pl = { DEFAULT_TICKS, DEFAULT_MARKS, { { 0 } }, 0 };
	const char *output = "-", *synth[TAKE_EXTRA_MAX + 1];
	struct cmd_args p;
	size_t nsynth = 0;
	int c;

	cmd_args_start(&p, &cmd_plot_entry, argc, argv);
	while ((c = cmd_args_next(&p)) >= 0) {
		switch (c) {
		case PLOT_OUTPUT:
			output = p.arg;
			break;
		case PLOT_SYNTH:
			if (nsynth > TAKE_EXTRA_MAX)
				return cmd_usage_error("plot", "at most %d "
				    "--synth behaviours", TAKE_EXTRA_MAX + 1);
			synth[nsynth++] = p.arg;
			break;
		case PLOT_TICKS:
		case PLOT_MARKS:
			if (parse_period(plot_options[c].name, p.arg,
			    c == PLOT_TICKS ? &pl.ticks : &pl.marks) != 0)
				return EXIT_USAGE;
			break;
		}
	}
	if (c == CMD_ARGS_EXIT)
		return p.status;
	if (p.nrest != 1)
		return cmd_usage_error("plot", "wants one TAKE, got %d",
		    p.nrest);
	return plot_takes(p.rest[0], synth, nsynth, output, &pl);
}

const struct cmd_entry cmd_plot_entry = {
	.name = "plot",
	.run = cmd_plot,
	.usage = "TAKE",
	.summary = "Draw a take's paths on its stage as SVG, with look "
	    "direction ticks,\ntime marks and a legend.",
	.options = plot_options,
};
