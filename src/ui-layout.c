/* SPDX-License-Identifier: ISC */
/*
 * ui-layout.c - the stage on the character grid: the largest area that
 * keeps the stage's aspect ratio, a cell being about twice as tall as
 * wide.  Pure arithmetic, so the tests check it without a terminal.
 */
#include <math.h>

#include "ui.h"

#define CELL_ASPECT	2.0	/* a cell's height over its width */
#define STATUS_ROWS	1
#define PANEL_ROWS	3

void
ui_layout(struct ui_layout *l, const struct shared *sh, int cols,
    int rows)
{
	int avail_cols = cols - 2, avail_rows = rows - STATUS_ROWS -
	    PANEL_ROWS - 2;
	double s;

	l->too_small = cols < UI_MIN_COLS || rows < UI_MIN_ROWS ||
	    avail_cols < 10 || avail_rows < 4;
	l->panel_top = rows - PANEL_ROWS;
	if (l->too_small) {
		l->rows = l->cols = 0;
		l->top = l->left = 0;
		l->sx = l->sy = 1;
		return;
	}
	/* World units per column: whichever axis is the tighter fit. */
	s = fmax(sh->stage_w / avail_cols,
	    sh->stage_h / (avail_rows * CELL_ASPECT));
	l->sx = s;
	l->sy = s * CELL_ASPECT;
	l->cols = (int)ceil(sh->stage_w / l->sx - 1e-9);
	l->rows = (int)ceil(sh->stage_h / l->sy - 1e-9);
	if (l->cols > avail_cols)
		l->cols = avail_cols;
	if (l->rows > avail_rows)
		l->rows = avail_rows;
	l->left = 1 + (avail_cols - l->cols) / 2;
	l->top = STATUS_ROWS + 1 + (avail_rows - l->rows) / 2;
}

void
ui_cell_to_world(const struct ui_layout *l, const struct shared *sh,
    int col, int row, double *x, double *y)
{
	*x = (col - l->left + 0.5) * l->sx;
	*y = sh->stage_h - (row - l->top + 0.5) * l->sy;
}

void
ui_world_to_cell(const struct ui_layout *l, const struct shared *sh,
    double x, double y, int *col, int *row)
{
	int c = (int)floor(x / l->sx), r = (int)floor((sh->stage_h - y) /
	    l->sy);

	c = c < 0 ? 0 : c >= l->cols ? l->cols - 1 : c;
	r = r < 0 ? 0 : r >= l->rows ? l->rows - 1 : r;
	*col = l->left + c;
	*row = l->top + r;
}

int
ui_octant(double dir)
{
	const double pi = 3.14159265358979323846;
	int o = (int)floor(pm_wrap(dir) / (pi / 4) + 0.5);

	return ((o % 8) + 8) % 8;
}
