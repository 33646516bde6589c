/* SPDX-License-Identifier: ISC */
/*
 * ui.h - the curses front end: the main loop (ui.c) and the drawing of
 * each screen part (ui-draw.c).  The curses code only draws and reads;
 * what the keys mean is app.c.
 */
#ifndef UI_H
#define UI_H

#include "app.h"

struct ui_options {
	int ascii;		/* force ASCII glyphs */
	int no_color;		/* force monochrome */
	int verbose;		/* the engine's figures on the status line */
};

/* Where the stage is on the screen; recomputed on every resize. */
struct ui_layout {
	int too_small;		/* the terminal cannot hold the stage */
	int top, left;		/* first inner cell of the stage */
	int rows, cols;		/* inner size, cells */
	double sx, sy;		/* world units per column and per row */
	int panel_top;		/* first panel line */
};

struct ui {
	struct ui_options opt;
	int unicode, color;
	struct ui_layout lay;
	double fps;
	/* The status line's figures, refreshed 4 times a second: redrawing
	   them each frame would cost an SSH session more than the stage. */
	char status[256];
	char status_short[256];	/* without the figures, for a narrow one */
	long status_tick;
	enum app_mode status_mode;
};

#define UI_MIN_COLS 40
#define UI_MIN_ROWS 12

/*
 * Run the interface on app until the user quits or a signal asks to.
 * Besides the terminal's keys and mouse, the nspecs --input specs drive
 * the characters.
 */
int ui_run(struct app *a, const struct ui_options *opt,
    const char *const *specs, int nspecs);

/* Fit the stage of sh into a cols x rows terminal. */
void ui_layout(struct ui_layout *l, const struct shared *sh, int cols,
    int rows);

/* World position of a screen cell's centre, and the cell of a position. */
void ui_cell_to_world(const struct ui_layout *l, const struct shared *sh,
    int col, int row, double *x, double *y);
void ui_world_to_cell(const struct ui_layout *l, const struct shared *sh,
    double x, double y, int *col, int *row);

/* Which of 8 glyphs shows direction dir: 0 east, counter-clockwise. */
int ui_octant(double dir);

/*
 * Tell the help panel how much of it a cols x lines terminal shows, so
 * its keys scroll no further than the text goes.
 */
void ui_help_fit(struct help_panel *h, int cols, int lines);

/*
 * A fatal signal (SIGQUIT, SIGSEGV...) puts the terminal back with its
 * terminfo's strings (ui-restore.c): save the line modes before curses
 * changes them, then catch once the screen and mouse are set up.
 */
void ui_restore_save_tty(void);
void ui_restore_catch(void);

/* Draw everything (curses). */
void ui_draw(struct ui *u, const struct app *a);

#endif
