/* SPDX-License-Identifier: ISC */
/*
 * takes-bench.c - how long the takes list takes to open with 500 takes
 * of a minute in the folder (issue: it took 2-4 s every time, and after
 * each delete).  Figures for the notes, never a timed test:
 *
 *	make takes-bench	or	tests/takes-bench [TAKES]
 *
 * Prints, in milliseconds: reading every file once as before (the cold
 * store_list()), pressing t straight after start (the files not read
 * yet are listed pending), the longest tick while the rest are read in
 * the background, pressing t again once they are, and a delete.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "app.h"
#include "puppeteer.h"

static double
now_ms(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

/* How long one key takes the app, ms. */
static double
key_ms(struct app *a, int key)
{
	double t0 = now_ms();

	app_key(a, key);
	return now_ms() - t0;
}

int
main(int argc, char **argv)
{
	int ntakes = argc > 1 ? atoi(argv[1]) : 500;
	struct store_entry *v;
	struct store store;
	struct take t, beh;
	struct app a;
	char dir[64], name[32], err[512];
	double t0, cold, worst = 0;
	size_t n;
	long nticks = 0;

	snprintf(dir, sizeof dir, "%s/takes-bench.XXXXXX",
	    getenv("TMPDIR") != NULL ? getenv("TMPDIR") : "/tmp");
	if (ntakes < 1 || mkdtemp(dir) == NULL ||
	    store_open(&store, dir, err, sizeof err) != 0) {
		fprintf(stderr, "takes-bench: cannot set up\n");
		return 1;
	}
	/* A minute at 40 Hz: a follower on a wandering path. */
	take_init(&t);
	if (take_alloc(&t, 2400, 1) != 0)
		return 1;
	path_wander(t.main, t.n, 40, 100, 60, 4);
	puppeteer_react(PUP_FOLLOWER, t.main, t.n, 40, NULL, 5, t.reactor);
	for (int i = 0; i < ntakes; i++) {
		snprintf(name, sizeof name, "take-%03d", i);
		if (store_save(&store, name, &t, 0, err, sizeof err) != 0) {
			fprintf(stderr, "takes-bench: %s\n", err);
			return 1;
		}
	}

	/* What the list did before: read every row of every file. */
	if (store_list(&store, &v, &n, err, sizeof err) != 0)
		return 1;
	t0 = now_ms();
	for (size_t i = 0; i < n; i++) {
		struct take r;

		if (take_read(v[i].path, &r, err, sizeof err) == 0)
			take_free(&r);
	}
	cold = now_ms() - t0;
	free(v);
	printf("%d takes of a minute (%zu rows each)\n", ntakes, t.n);
	printf("  reading every row (the list before):   %8.1f ms\n", cold);
	t0 = now_ms();
	if (store_list(&store, &v, &n, err, sizeof err) != 0)
		return 1;
	printf("  store_list(), nothing cached:          %8.1f ms\n",
	    now_ms() - t0);
	free(v);

	take_init(&beh);
	if (take_alloc(&beh, t.n, 1) != 0)
		return 1;
	memcpy(beh.main, t.main, t.n * sizeof *t.main);
	memcpy(beh.reactor, t.reactor, t.n * sizeof *t.reactor);
	t0 = now_ms();
	if (app_init(&a, &store, &beh, "follower", 0) != 0)
		return 1;
	printf("  start (names and dates, none read):    %8.1f ms\n",
	    now_ms() - t0);
	t0 = key_ms(&a, 't');
	printf("  t at once (%3zu of %zu left pending):  %8.1f ms\n",
	    a.takes.pending, a.takes.n, t0);
	while (a.takes.pending > 0) {
		double t1 = now_ms();

		app_tick(&a);
		t1 = now_ms() - t1;
		worst = t1 > worst ? t1 : worst;
		nticks++;
	}
	printf("  the rest read in the background:       %8ld ticks "
	    "(%.1f s), longest %.1f ms\n", nticks, (double)nticks / 40,
	    worst);
	app_key(&a, 'p');
	printf("  t again, all read:                     %8.1f ms\n",
	    key_ms(&a, 't'));
	app_key(&a, KEY_APP_END);
	app_key(&a, 'x');
	t0 = key_ms(&a, 'y');
	printf("  delete the last (x y):                 %8.1f ms "
	    "(%zu left: %s)\n", t0, a.takes.n, a.sh.message);
	app_finish(&a);
	take_free(&t);
	/* The folder holds only the takes. */
	if (store_list(&store, &v, &n, err, sizeof err) == 0)
		for (size_t i = 0; i < n; i++)
			unlink(v[i].path);
	free(v);
	rmdir(dir);
	return 0;
}
