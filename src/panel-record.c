/* SPDX-License-Identifier: ISC */
/*
 * panel-record.c - RECORD's state (see panel-record.h).
 */
#include "panel-record.h"

void
record_panel_init(struct record_panel *p)
{
	p->kind = REC_SEQUENTIAL;
	take_init(&p->path);
	record_panel_ready(p);
}

void
record_panel_free(struct record_panel *p)
{
	take_free(&p->path);
}

void
record_panel_ready(struct record_panel *p)
{
	take_free(&p->path);
	p->phase = REC_READY;
	p->pos = 0;
	p->path_name[0] = '\0';
}

void
record_panel_switch_kind(struct record_panel *p)
{
	p->kind = p->kind == REC_SEQUENTIAL ? REC_SIMULTANEOUS :
	    REC_SEQUENTIAL;
}

int
record_panel_drives_reactor(const struct record_panel *p)
{
	return p->kind == REC_SEQUENTIAL && (p->phase == REC_READY_REACTOR ||
	    p->phase == REC_REACTOR);
}

const char *
record_panel_phase_text(const struct record_panel *p)
{
	switch (p->phase) {
	case REC_READY:
		return p->kind == REC_SEQUENTIAL ? "ready (sequential)" :
		    "ready (simultaneous)";
	case REC_MAIN:
		return "recording the path";
	case REC_READY_REACTOR:
		return "path done, ready for the reactor";
	case REC_REACTOR:
		return "recording the reactor";
	case REC_BOTH:
		return "recording both";
	case REC_REVIEW:
		return "review";
	}
	return "";
}
