/*
 * params.c - the engine's parameters: the defaults, tuned with the
 * fidelity benchmark (tests/fidelity.c), and the paper's own values.
 */
#include <math.h>

#include "internal.h"

void
pm_params_default(struct pm_params *p)
{
	p->rate = 40.0;
	p->window = 40;

	p->w_relpos = 1.0;
	p->w_rellook = 1.0;
	p->w_speed = 1.0;
	p->w_present = 1.0;
	p->near_scale = 5.0;
	p->w_normlook = 1.0;
	p->w_deltadir = 1.0;

	p->balance_target = 0.5;
	p->balance_k0 = 1.0;
	p->balance_step = 0.02;
	p->balance_kmax = 100.0;

	p->still_speed = 0.5;
	p->smooth = 5;
	p->look_lag = 0.15;
	p->turn_rate = 0.0;
	p->look_mode = PM_LOOK_AUTO;
	p->look_heading_speed = 5.0;

	p->haar_levels = 4;
	p->detail_patch = 16;
	p->detail_gain = 0.3;
	p->plain_search = 0;

	p->blend_halflife = 0.1;
	p->min_stretch = 0.2;
	p->near_jump = 0.5;
	p->leave_cost = 0.2;
}

void
pm_params_paper(struct pm_params *p)
{
	pm_params_default(p);
	p->w_present = 0.0;
	p->near_scale = 0.0;
	p->smooth = 3;
	p->look_lag = 0.0;
	p->look_mode = PM_LOOK_NORMALISED;
	p->detail_gain = 1.0;
	p->blend_halflife = 0.0;
	p->min_stretch = 0.0;
	p->near_jump = 0.0;
	p->leave_cost = 0.0;
}

static int
finite_in(double v, double lo, double hi)
{
	return isfinite(v) && v >= lo && v <= hi;
}

enum pm_error
pm_params_check(const struct pm_params *p)
{
	if (!finite_in(p->rate, 1.0, 10000.0) ||
	    p->window < 1 || p->window > 4096 ||
	    !finite_in(p->w_relpos, 0, 1e6) ||
	    !finite_in(p->w_rellook, 0, 1e6) ||
	    !finite_in(p->w_speed, 0, 1e6) ||
	    !finite_in(p->w_present, 0, 1e6) ||
	    !finite_in(p->near_scale, 0, 1e6) ||
	    !finite_in(p->w_normlook, 0, 1e6) ||
	    !finite_in(p->w_deltadir, 0, 1e6) ||
	    !(p->balance_target > 0 && p->balance_target < 1) ||
	    !finite_in(p->balance_kmax, 1e-9, 1e9) ||
	    !finite_in(p->balance_k0, 0, p->balance_kmax) ||
	    !finite_in(p->balance_step, 1e-9, 1e9) ||
	    !finite_in(p->still_speed, 0, 1e6) ||
	    p->smooth < 1 || p->smooth > 64 ||
	    !finite_in(p->look_lag, 0, 60) ||
	    !finite_in(p->turn_rate, 0, 1e6) ||
	    (p->look_mode != PM_LOOK_BEARING &&
	    p->look_mode != PM_LOOK_NORMALISED &&
	    p->look_mode != PM_LOOK_AUTO) ||
	    !finite_in(p->look_heading_speed, 1e-6, 1e6) ||
	    p->haar_levels < 0 || p->haar_levels > 10 ||
	    p->detail_patch < 1 || p->detail_patch > 4096 ||
	    !finite_in(p->detail_gain, 0, 100) ||
	    (p->plain_search != 0 && p->plain_search != 1) ||
	    !finite_in(p->blend_halflife, 0, 60) ||
	    !finite_in(p->min_stretch, 0, 60) ||
	    !finite_in(p->near_jump, 0, 3600) ||
	    !finite_in(p->leave_cost, 0, 1e6))
		return PM_ERR_PARAM;
	return PM_OK;
}

const char *
pm_strerror(enum pm_error e)
{
	switch (e) {
	case PM_OK:
		return "no error";
	case PM_ERR_NOMEM:
		return "out of memory";
	case PM_ERR_PARAM:
		return "engine parameter out of range";
	case PM_ERR_SHORT:
		return "training is shorter than the window";
	case PM_ERR_VALUE:
		return "a pose is not a finite number";
	}
	return "unknown error";
}
