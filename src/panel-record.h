/* SPDX-License-Identifier: ISC */
/*
 * panel-record.h - RECORD as a panel of its own: which way it records,
 * which pass it is in, and the main character's path while the
 * reactor's pass replays it.  The app opens and closes the recorder of
 * the session; the status line says the phase from this state alone.
 */
#ifndef PANEL_RECORD_H
#define PANEL_RECORD_H

#include <stddef.h>

#include "store.h"
#include "take.h"

enum rec_kind {
	REC_SEQUENTIAL,		/* main's path first, then the reactor */
	REC_SIMULTANEOUS,	/* both at once, one set of keys each */
};

enum rec_phase {
	REC_READY,		/* waiting for Space to start */
	REC_MAIN,		/* sequential pass 1: recording main's path */
	REC_READY_REACTOR,	/* pass 1 done, waiting to start pass 2 */
	REC_REACTOR,		/* pass 2: main replays, user is the reactor */
	REC_BOTH,		/* simultaneous: recording both */
	REC_REVIEW,		/* done: accept, retry, save or discard */
};

struct record_panel {
	enum rec_kind kind;
	enum rec_phase phase;
	struct take path;		/* sequential pass 1, main only */
	size_t pos;			/* pass 2: row of the path replayed */
	char path_name[STORE_NAME_MAX];	/* pass 1 file's store name */
};

void record_panel_init(struct record_panel *p);
void record_panel_free(struct record_panel *p);

/* Ready for a new recording of the same kind: no path, no pass. */
void record_panel_ready(struct record_panel *p);

/* Tab before the first pass: sequential, or simultaneous. */
void record_panel_switch_kind(struct record_panel *p);

/* Whether the keys drive the reactor: the second pass of a sequential
   recording. */
int record_panel_drives_reactor(const struct record_panel *p);

/* The phase in the user's words ("path done, ready for the reactor"). */
const char *record_panel_phase_text(const struct record_panel *p);

#endif
