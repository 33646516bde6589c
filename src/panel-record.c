/* SPDX-License-Identifier: ISC */
/*
 * panel-record.c - RECORD's state and keys (see panel-record.h).
 */
#include <stdio.h>

#include "panel-record.h"
#include "app.h"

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

/* x once the path is recorded: its file goes, and RECORD starts over. */
static void
discard_path(struct app *a)
{
	char name[STORE_NAME_MAX], err[PATH_MAX + 256];
	int rc;

	snprintf(name, sizeof name, "%s", a->rec.path_name);
	rc = store_delete(a->sh.store, name, err, sizeof err);
	app_record(a);
	if (rc != 0)
		app_say(a, "%s", err);
	else
		app_say(a, "discarded the path %s", name);
}

enum panel_result
record_discard_path(struct app *a, int key)
{
	(void)key;
	discard_path(a);
	return PANEL_HANDLED;
}

enum panel_result
record_space(struct app *a, int key)
{
	(void)key;
	app_record_pass(a);
	return PANEL_HANDLED;
}

enum panel_result
record_kind(struct app *a, int key)
{
	(void)key;
	record_panel_switch_kind(&a->rec);
	a->sh.has_reactor = a->rec.kind == REC_SIMULTANEOUS;
	return PANEL_HANDLED;
}
