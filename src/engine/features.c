/* SPDX-License-Identifier: ISC */
/*
 * features.c - the features of section 4.2, computed the same way for the
 * training data and for the live history.
 */
#include <math.h>

#include "internal.h"

double
pm_wrap(double a)
{
	if (!isfinite(a))
		return 0.0;
	a = fmod(a + PM_PI, PM_TWO_PI);
	if (a < 0)
		a += PM_TWO_PI;
	a -= PM_PI;
	/* fmod rounding can land exactly on +pi; keep the range half open. */
	return a >= PM_PI ? -PM_PI : a;
}

void
pm_track_step(struct pm_track *tr, const struct pm_pose *p, double still_step,
    double *speed, double *mdir, double *ddir)
{
	double dx, dy, v, prev;

	if (!tr->started) {
		/* Nothing moved yet: the look is the best guess of a heading. */
		tr->started = 1;
		tr->x = p->x;
		tr->y = p->y;
		tr->mdir = pm_wrap(p->dir);
		tr->fdir = tr->mdir;
		tr->svx = tr->svy = 0;
		*speed = 0;
		*mdir = tr->mdir;
		*ddir = 0;
		return;
	}
	dx = p->x - tr->x;
	dy = p->y - tr->y;
	v = sqrt(dx * dx + dy * dy);
	prev = tr->mdir;
	if (v > still_step)
		tr->mdir = atan2(dy, dx);
	if (tr->frame_keep > 0) {
		tr->svx = tr->frame_keep * tr->svx + (1 - tr->frame_keep) * dx;
		tr->svy = tr->frame_keep * tr->svy + (1 - tr->frame_keep) * dy;
		if (sqrt(tr->svx * tr->svx + tr->svy * tr->svy) > still_step)
			tr->fdir = atan2(tr->svy, tr->svx);
	}
	tr->x = p->x;
	tr->y = p->y;
	*speed = v;
	*mdir = tr->mdir;
	*ddir = pm_wrap(tr->mdir - prev);
}

double
pm_track_frame(const struct pm_track *tm, const struct pm_pose *p)
{
	return tm->frame_keep > 0 ? tm->fdir : p->dir;
}

void
pm_frame_compute(struct pm_frame *f, const struct pm_pose *main,
    const struct pm_pose *reactor, struct pm_track *tm, struct pm_track *tr,
    double still_step)
{
	double dx = reactor->x - main->x, dy = reactor->y - main->y;
	double c, s;

	pm_track_step(tm, main, still_step, &f->speed_main, &f->mdir_main,
	    &f->ddir_main);
	pm_track_step(tr, reactor, still_step, &f->speed_reactor,
	    &f->mdir_reactor, &f->ddir_reactor);
	f->frame_main = pm_track_frame(tm, main);
	c = cos(f->frame_main);
	s = sin(f->frame_main);
	/* Rotate the offset into the main character's frame. */
	f->rel_fwd = c * dx + s * dy;
	f->rel_left = -s * dx + c * dy;
	f->rel_look = pm_wrap(reactor->dir - main->dir);
	f->norm_look_main = pm_wrap(main->dir - f->mdir_main);
	f->norm_look_reactor = pm_wrap(reactor->dir - f->mdir_reactor);
}

const int pm_situation_angle[PM_DIMS] = { 0, 0, 1, 0, 0 };
const int pm_coherence_angle[PM_DIMS] = { 1, 1, 0, 0, 0 };

void
pm_situation_vector(const struct pm_frame *f, double near_scale,
    float v[PM_DIMS])
{
	double g = near_scale > 0 ? near_scale / (near_scale +
	    sqrt(f->rel_fwd * f->rel_fwd + f->rel_left * f->rel_left)) : 1;

	v[0] = (float)(f->rel_fwd * g);
	v[1] = (float)(f->rel_left * g);
	v[2] = (float)f->rel_look;
	v[3] = (float)f->speed_main;
	v[4] = (float)f->speed_reactor;
}

/*
 * Far off, which side of the main character a reactor is on is its own
 * business: of the target at distance d, the reactor takes the distance
 * and keeps its own bearing from the main character by the share
 * d / (d + scale).  Else every turn of the main character would swing a
 * far reactor round it, at d units per radian.  What it keeps is a
 * place, not a motion: by the same share it goes on round the main
 * character as its demonstrator went on round at the target row, in the
 * world.  Else a circler kept to its side lost most of its orbit.
 */
void
pm_keep_side(double scale, const struct pm_pose *m, const struct pm_pose *r,
    double progress, double *tx, double *ty)
{
	double dx = *tx - m->x, dy = *ty - m->y, d = sqrt(dx * dx + dy * dy);
	double a = atan2(dy, dx), own = atan2(r->y - m->y, r->x - m->x);
	double share = d / (d + scale);

	a += share * (pm_wrap(own - a) + progress);
	*tx = m->x + d * cos(a);
	*ty = m->y + d * sin(a);
}

void
pm_coherence_vector(const struct pm_frame *f, float v[PM_DIMS])
{
	v[0] = (float)f->norm_look_reactor;
	v[1] = (float)f->ddir_reactor;
	v[2] = (float)f->rel_fwd;
	v[3] = (float)f->rel_left;
	v[4] = (float)f->speed_reactor;
}

double
pm_spread(const double *x, size_t n, int angle)
{
	double mean = 0, ss = 0;

	if (n == 0)
		return 0;
	if (angle) {
		double sc = 0, ss_ = 0;

		for (size_t i = 0; i < n; i++) {
			sc += cos(x[i]);
			ss_ += sin(x[i]);
		}
		mean = atan2(ss_, sc);
		for (size_t i = 0; i < n; i++) {
			double d = pm_wrap(x[i] - mean);
			ss += d * d;
		}
	} else {
		for (size_t i = 0; i < n; i++)
			mean += x[i];
		mean /= (double)n;
		for (size_t i = 0; i < n; i++)
			ss += (x[i] - mean) * (x[i] - mean);
	}
	return sqrt(ss / (double)n);
}
