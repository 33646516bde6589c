/* SPDX-License-Identifier: ISC */
/*
 * cmd-bench.c - puppetmaster bench: what a step of the engine costs.
 *
 * For 80 s, 10 min and 60 min of training it times the engine's step
 * with the carried-on search beside the plain search (every window summed
 * afresh, params.plain_search) in the same run, with the ratio; then one
 * 40 Hz tick of N reactors on an 80 s behaviour; then the memory a
 * behaviour and a reactor hold per training row.  The training is the
 * bundled behaviour tiled to length, each tile turned about the stage
 * centre so no two windows are alike; the input is the bundled walk.
 * Wall-clock figures on a shared machine are noisy: compare the ratios
 * of one run, or count instructions with valgrind --tool=callgrind.
 */
#include "config.h"

#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cmd.h"
#include "clock.h"

/*
 * Bytes the allocator has handed out and not had back.  The resident set
 * is no measure here: freed training scratch stays resident and is
 * reused, which would hide what the engine keeps.
 */
static long
held(void)
{
#ifdef __GLIBC__
	struct mallinfo2 mi = mallinfo2();

	return (long)(mi.uordblks + mi.hblkhd);
#else
	return 0;
#endif
}

static void
turn_about(struct pm_pose *p, const struct pm_pose *q, double cx, double cy,
    double a)
{
	double c = cos(a), s = sin(a), dx = q->x - cx, dy = q->y - cy;

	p->x = cx + c * dx - s * dy;
	p->y = cy + s * dx + c * dy;
	p->dir = q->dir + a;
}

/* rows of training: the behaviour's rows, tile after turned tile. */
static int
tile(const struct take *src, size_t rows, struct pm_pose **m,
    struct pm_pose **r)
{
	double cx = src->stage_w / 2, cy = src->stage_h / 2;

	*m = malloc(rows * sizeof **m);
	*r = malloc(rows * sizeof **r);
	if (*m == NULL || *r == NULL)
		return -1;
	for (size_t i = 0; i < rows; i++) {
		size_t k = i / src->n, j = i % src->n;
		double a = 0.7 * (double)k;

		turn_about(&(*m)[i], &src->main[j], cx, cy, a);
		turn_about(&(*r)[i], &src->reactor[j], cx, cy, a);
	}
	return 0;
}

/* Microseconds a step of one synthesiser takes over steps input rows. */
static double
time_steps(const struct pm_behavior *b, const struct take *in, size_t steps)
{
	struct pm_synth *s;
	struct pm_pose r;
	double t0, t1;

	if (pm_synth_new(&s, b, NULL) != PM_OK)
		return -1;
	t0 = clock_now();
	for (size_t i = 0; i < steps; i++)
		pm_synth_step(s, &in->main[i % in->n], &r, NULL);
	t1 = clock_now();
	pm_synth_free(s);
	return (t1 - t0) / (double)steps * 1e6;
}

static int
bench_training(const struct take *beh, const struct take *in, int quick)
{
	static const struct { const char *name; double seconds; } sizes[] = {
		{ "80 s", 80 }, { "10 min", 600 }, { "60 min", 3600 }
	};

	printf("Cost of one step, by length of training (%zu input steps):\n",
	    in->n);
	printf("  %-8s %8s %14s %14s %8s\n", "training", "rows",
	    "carried on", "plain search", "ratio");
	for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
		size_t rows = (size_t)(sizes[k].seconds * beh->rate);
		struct pm_pose *m, *r;
		struct pm_behavior *bi, *bp;
		struct pm_params p;
		double ti, tp;
		/* The plain search is slow at length: time fewer steps. */
		size_t plain_steps = rows > 10000 ? 60 : 600;

		if (quick && k > 0)
			break;
		if (tile(beh, rows, &m, &r) != 0)
			return -1;
		pm_params_default(&p);
		p.rate = beh->rate;
		if (pm_behavior_new(&bi, m, r, rows, &p) != PM_OK)
			return -1;
		p.plain_search = 1;
		if (pm_behavior_new(&bp, m, r, rows, &p) != PM_OK)
			return -1;
		ti = time_steps(bi, in, quick ? 200 : in->n);
		tp = time_steps(bp, in, quick ? 20 : plain_steps);
		printf("  %-8s %8zu %11.1f us %11.1f us %7.1fx\n",
		    sizes[k].name, rows, ti, tp, tp / ti);
		fflush(stdout);
		pm_behavior_free(bi);
		pm_behavior_free(bp);
		free(m);
		free(r);
	}
	return 0;
}

static int
bench_crowd(const struct take *beh, const struct take *in, int quick)
{
	static const int counts[] = { 1, 10, 100, 1000 };
	size_t rows = (size_t)(80 * beh->rate);
	struct pm_pose *m, *r;
	struct pm_behavior *b;
	struct pm_params p;

	if (tile(beh, rows, &m, &r) != 0)
		return -1;
	pm_params_default(&p);
	p.rate = beh->rate;
	if (pm_behavior_new(&b, m, r, rows, &p) != PM_OK)
		return -1;
	printf("\nOne 40 Hz tick of N reactors kept %g apart, 80 s behaviour, "
	    "one core\n(the frame is 25 ms):\n", DEFAULT_SPACING);
	printf("  %8s %12s %10s\n", "reactors", "tick", "of frame");
	for (size_t k = 0; k < sizeof counts / sizeof counts[0]; k++) {
		int n = counts[k], ticks = quick ? 5 : n >= 1000 ? 120 : 400;
		struct pm_pose *pose;
		struct pm_cast *cast;
		double t0, dt;

		if (quick && n > 100)
			break;
		pose = calloc((size_t)n, sizeof *pose);
		if (pose == NULL || pm_cast_new(&cast, (size_t)n, beh->stage_w,
		    beh->stage_h, DEFAULT_SPACING) != PM_OK)
			return -1;
		for (int i = 0; i < n; i++)
			if (pm_cast_add(cast, b, NULL) != PM_OK)
				return -1;
		/* Warm up past the start (they all begin on one spot and
		   spread out), then time whole ticks: every reactor
		   proposes, they are kept apart, every one commits. */
		t0 = clock_now();
		for (int t = 0; t < 60 + ticks; t++) {
			if (t == 60)
				t0 = clock_now();
			pm_cast_step(cast, &in->main[(size_t)t % in->n], pose,
			    NULL);
		}
		dt = (clock_now() - t0) / ticks;
		printf("  %8d %9.3f ms %9.1f%%\n", n, dt * 1e3,
		    100 * dt / 0.025);
		fflush(stdout);
		pm_cast_free(cast);
		free(pose);
	}
	pm_behavior_free(b);
	free(m);
	free(r);
	return 0;
}

/*
 * The memory per training row of a behaviour `seconds` long and of one
 * reactor stepping on it: a short take's reactor keeps its search's
 * pairs (src/engine/match.c), a long one's does not.
 */
static int
bench_memory(const struct take *beh, double seconds, const char *label)
{
	size_t rows = (size_t)(seconds * beh->rate);
	struct pm_pose *m, *r;
	struct pm_behavior *b;
	struct pm_synth *s;
	long before, trained, live;

	if (tile(beh, rows, &m, &r) != 0)
		return -1;
	before = held();
	if (pm_behavior_new(&b, m, r, rows, NULL) != PM_OK)
		return -1;
	trained = held();
	if (pm_synth_new(&s, b, NULL) != PM_OK)
		return -1;
	for (size_t i = 0; i < 100; i++) {
		struct pm_pose out;

		pm_synth_step(s, &m[i], &out, NULL);
	}
	live = held();
	printf("  %-8s %7zu %10.1f B %10.1f B %10.1f B\n", label, rows,
	    (double)(trained - before) / (double)rows,
	    (double)(live - trained) / (double)rows,
	    (double)(live - before) / (double)rows);
	pm_synth_free(s);
	pm_behavior_free(b);
	free(m);
	free(r);
	return 0;
}

static int
bench_memories(const struct take *beh)
{
	printf("\nMemory the engine holds per training row (the loader's "
	    "poses, not counted:\n%zu bytes a row; up to 10 min a reactor "
	    "keeps its search's pairs):\n", 2 * sizeof(struct pm_pose));
	printf("  %-8s %7s %12s %12s %12s\n", "training", "rows",
	    "behaviour", "one reactor", "together");
	if (bench_memory(beh, 80, "80 s") != 0 ||
	    bench_memory(beh, 3600, "60 min") != 0)
		return -1;
	return 0;
}

static const struct cmd_option bench_options[] = {
	{ "quick", 0, NULL, "only the short cases" },
	{ NULL, 0, NULL, NULL }
};

static int
cmd_bench(int argc, char **argv)
{
	char behpath[4096], inpath[4096];
	struct take beh, in;
	struct cmd_args p;
	int quick = 0, rc = 0, c;

	cmd_args_start(&p, &cmd_bench_entry, argc, argv);
	while ((c = cmd_args_next(&p)) >= 0)
		quick = 1;	/* the only option */
	if (c == CMD_ARGS_EXIT)
		return p.status;
	if (p.nrest > 1)
		return cmd_usage_error("bench", "takes one behaviour at most, "
		    "got %d files", p.nrest);
	/*
	 * A take named is timed on its own main path, needing nothing
	 * bundled; else the bundled default on the bundled walk.
	 */
	if (p.nrest == 1) {
		snprintf(behpath, sizeof behpath, "%s", p.rest[0]);
		snprintf(inpath, sizeof inpath, "%s", p.rest[0]);
	} else if (datadir_find(DEFAULT_BEHAVIOR, behpath,
	    sizeof behpath) != 0 ||
	    datadir_find("walk.take", inpath, sizeof inpath) != 0)
		return 1;
	if (cmd_load_behavior(behpath, &beh) != 0)
		return 1;
	if (cmd_load_input(inpath, &in) != 0) {
		take_free(&beh);
		return 1;
	}
	if (bench_training(&beh, &in, quick) != 0 ||
	    bench_crowd(&beh, &in, quick) != 0 ||
	    (!quick && bench_memories(&beh) != 0)) {
		cmd_error("bench: out of memory");
		rc = 1;
	}
	take_free(&in);
	take_free(&beh);
	return rc;
}

const struct cmd_entry cmd_bench_entry = {
	.name = "bench",
	.run = cmd_bench,
	.usage = "[BEHAVIOR]",
	.summary = "Time the engine on BEHAVIOR (the bundled default if none): "
	    "cost per step\nby length of training beside the plain search, N "
	    "reactors per tick, memory.",
	.options = bench_options,
};
