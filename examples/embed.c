/* SPDX-License-Identifier: ISC */
/*
 * embed.c - train a behaviour and drive a reactor with libpuppetmaster.
 *
 *	cc embed.c $(pkg-config --cflags --libs puppetmaster) -lm -o embed
 *
 * The demonstration is made up here: a main character walks round a
 * circle at a varying pace and the reactor keeps two units behind it.
 * Then a new main character walks a wider circle, and the reactor,
 * stepped once per tick, has to follow it the way it was shown.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <puppetmaster.h>

#define RATE	40		/* samples per second (params.rate) */
#define TRAIN	(60 * RATE)	/* one minute of demonstration */
#define DRIVE	(20 * RATE)	/* twenty seconds live */

static struct pm_pose demo_main[TRAIN], demo_reactor[TRAIN];

/* Step i of a walk round (20, 20) at radius r, at a varying pace. */
static void
circle(struct pm_pose *p, int i, double r)
{
	double t = (double)i / RATE;
	double a = (t + 2.0 * sin(t / 4.0)) / r * 2.0;

	p->x = 20.0 + r * cos(a);
	p->y = 20.0 + r * sin(a);
	p->dir = a + 1.5707963;		/* along the circle */
}

/* The pose d units behind p, looking at it. */
static void
behind(struct pm_pose *out, const struct pm_pose *p, double d)
{
	out->x = p->x - d * cos(p->dir);
	out->y = p->y - d * sin(p->dir);
	out->dir = p->dir;
}

int
main(void)
{
	struct pm_params params;
	struct pm_behavior *b;
	struct pm_synth *s;
	struct pm_pose m, r;
	struct pm_step_info info;
	const struct pm_param_info *q;
	enum pm_error err;
	char why[200];
	double far = 0.0, d;
	int i;

	for (i = 0; i < TRAIN; i++) {
		circle(&demo_main[i], i, 10.0);
		behind(&demo_reactor[i], &demo_main[i], 2.0);
	}

	/* The defaults, with two fields changed: directly and by name. */
	pm_params_default(&params);
	params.smooth = 3;
	q = pm_param_find("look_lag");
	if (q == NULL || pm_params_set(&params, q->name, 0.1) != PM_OK) {
		fprintf(stderr, "embed: look_lag: %s\n",
		    pm_strerror(PM_ERR_PARAM));
		return 1;
	}
	/* why is written whatever the answer, "" when nothing is wrong. */
	if (pm_params_explain(&params, why, sizeof why) != PM_OK) {
		fprintf(stderr, "embed: %s\n", why);
		return 1;
	}

	err = pm_behavior_new(&b, demo_main, demo_reactor, TRAIN, &params);
	if (err != PM_OK) {
		fprintf(stderr, "embed: training: %s\n", pm_strerror(err));
		return 1;
	}
	err = pm_synth_new(&s, b, NULL);
	if (err != PM_OK) {
		fprintf(stderr, "embed: %s\n", pm_strerror(err));
		pm_behavior_free(b);
		return 1;
	}

	/* The live loop: one call per tick, which never allocates. */
	for (i = 0; i < DRIVE; i++) {
		circle(&m, i, 15.0);
		pm_synth_step(s, &m, &r, &info);
		d = hypot(r.x - m.x, r.y - m.y);
		if (i >= RATE && d > far)
			far = d;
		if (i % (5 * RATE) == 0)
			printf("%4.0f s  main %5.1f %5.1f  reactor %5.1f %5.1f"
			    "  by %s\n", (double)i / RATE, m.x, m.y, r.x, r.y,
			    info.mode == PM_MODE_COHERENCE ? "coherence" :
			    "situation");
	}
	pm_synth_free(s);
	pm_behavior_free(b);

	printf("libpuppetmaster %s: %ld training rows, the reactor kept "
	    "within %.1f units\n", pm_version(), (long)TRAIN, far);
	return far < 8.0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
