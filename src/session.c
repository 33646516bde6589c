/* SPDX-License-Identifier: ISC */
/*
 * session.c - the reactors, the tracker's dropouts and the recording of
 * one live session (session.h).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "session.h"

void
session_init(struct session *s, double rate, double stage_w,
    double stage_h)
{
	memset(s, 0, sizeof *s);
	s->rate = rate;
	s->stage_w = stage_w;
	s->stage_h = stage_h;
	session_set_hold(s, 2);
	s->rows_max = (size_t)TAKE_ROWS_MAX;
}

void
session_finish(struct session *s)
{
	char err[SESSION_MSG_MAX];

	if (s->rec != NULL)
		(void)session_record_close(s, NULL, 0, err, sizeof err);
	pm_cast_free(s->cast);
	s->cast = NULL;
	s->nreactors = 0;
}

int
session_cast(struct session *s, struct pm_behavior *const *b, size_t n)
{
	enum pm_error e = PM_OK;

	pm_cast_free(s->cast);
	s->cast = NULL;
	s->nreactors = 0;
	memset(s->info, 0, sizeof s->info);
	if (n == 0)
		return 0;
	if (n > SESSION_REACTORS_MAX) {
		snprintf(s->message, sizeof s->message, "at most %d reactors",
		    SESSION_REACTORS_MAX);
		return -1;
	}
	e = pm_cast_new(&s->cast, n, s->stage_w, s->stage_h, SESSION_SPACING);
	for (size_t i = 0; i < n && e == PM_OK; i++)
		e = pm_cast_add(s->cast, b[i], NULL);
	if (e != PM_OK) {
		snprintf(s->message, sizeof s->message, "reactors: %s",
		    pm_strerror(e));
		pm_cast_free(s->cast);
		s->cast = NULL;
		return -1;
	}
	s->nreactors = n;
	return 0;
}

int
session_restart(struct session *s)
{
	enum pm_error e;

	memset(s->info, 0, sizeof s->info);
	if (s->cast == NULL || (e = pm_cast_restart(s->cast)) == PM_OK)
		return 0;
	snprintf(s->message, sizeof s->message, "reactors: %s",
	    pm_strerror(e));
	return -1;
}

void
session_step(struct session *s, const struct pm_pose *main)
{
	if (s->cast != NULL)
		pm_cast_step(s->cast, main, s->reactor, s->info);
}

void
session_set_hold(struct session *s, double seconds)
{
	/* Whole ticks: a sum of 1 / rate drifts (2 s at 40 Hz, one late). */
	s->hold = lround(seconds * s->rate);
}

void
session_seen(struct session *s, int who)
{
	s->lost[who != 0] = 0;
	s->lost_for[who != 0] = 0;
}

void
session_lost(struct session *s, int who)
{
	/* Lost for as long as since the first time, not the latest. */
	if (!s->lost[who != 0])
		s->lost_for[who != 0] = 0;
	s->lost[who != 0] = 1;
}

void
session_tick(struct session *s)
{
	for (int w = 0; w < 2; w++)
		if (s->lost[w])
			s->lost_for[w]++;
}

int
session_hidden(const struct session *s, int who)
{
	return s->lost[who != 0] && s->lost_for[who != 0] >= s->hold;
}

void
session_outputs(struct session *s, struct output *out, int n)
{
	s->out = out;
	s->nout = n;
}

const char *
session_show(struct session *s, const struct pm_pose *main,
    const struct pm_pose *reactor, const struct pm_pose *more,
    size_t nmore)
{
	struct pm_pose all[SESSION_REACTORS_MAX];
	struct output_frame f = { .main = *main, .main_lost = s->lost[0],
	    .reactor = all, .reactor_lost = s->lost[1] };
	const char *said = NULL;

	if (s->nout == 0)
		return NULL;	/* the common case: no frame to build a tick */
	if (reactor != NULL) {
		all[f.nreactors++] = *reactor;
		for (size_t i = 0; i < nmore &&
		    f.nreactors < SESSION_REACTORS_MAX; i++)
			all[f.nreactors++] = more[i];
	}
	for (int i = 0; i < s->nout; i++) {
		struct output *o = &s->out[i];

		if (o->ended)
			continue;
		if (o->ops->write(o, &f) != 0) {
			char msg[OUTPUT_MSG_MAX];

			/* Named: the session goes on without it. */
			snprintf(msg, sizeof msg, "%.30s: %.200s", o->ops->name,
			    o->message);
			snprintf(o->message, sizeof o->message, "%s", msg);
			o->ended = 1;
		} else
			o->ticks++;
	}
	/* One ended output said a tick, each once. */
	for (int i = 0; i < s->nout && said == NULL; i++)
		if (s->out[i].ended == 1) {
			s->out[i].ended = 2;
			said = s->out[i].message;
		}
	return said;
}

long
session_output_drops(const struct session *s)
{
	long n = 0;

	for (int i = 0; i < s->nout; i++)
		n += s->out[i].drops;
	return n;
}

int
session_record_open(struct session *s, const char *path, const char *name,
    unsigned flags, size_t nextra, char *err, size_t errlen)
{
	struct take meta;

	if (s->rec != NULL) {
		snprintf(err, errlen, "%s: already recording", path);
		return -1;
	}
	if (nextra + 1 > s->nreactors && nextra > 0) {
		snprintf(err, errlen, "%s: %zu further reactors, the session "
		    "has %zu", path, nextra, s->nreactors ? s->nreactors - 1 :
		    0);
		return -1;
	}
	take_init(&meta);
	meta.rate = s->rate;
	meta.stage_w = s->stage_w;
	meta.stage_h = s->stage_h;
	meta.nextra = nextra;
	snprintf(meta.name, sizeof meta.name, "%s", name);
	if (recorder_open(&s->rec, path, &meta, flags, err, errlen) != 0)
		return -1;
	gap_init(&s->gap);
	s->nextra = nextra;
	s->held_first = s->held_n = 0;
	s->message[0] = '\0';
	s->failure_said = 0;
	s->written = 0;
	return 0;
}

int
session_recording(const struct session *s)
{
	return s->rec != NULL;
}

/*
 * Where the gap's decided rows go: out with the oldest held extras.  A
 * row the recorder refuses stops it (recorder_error() says why).
 */
static void
emit(void *ctx, const struct pm_pose *m, const struct pm_pose *r,
    unsigned lost)
{
	struct session *s = ctx;
	const struct pm_pose *extra = s->held[s->held_first];

	recorder_add_row(s->rec, m, r, s->nextra > 0 ? extra : NULL, lost);
	s->held_first = (s->held_first + 1) % (GAP_ROWS + 1);
	s->held_n--;
}

size_t
session_record_rows(const struct session *s)
{
	return s->rec != NULL ? recorder_rows(s->rec) + s->held_n : 0;
}

const char *
session_record_row(struct session *s, const struct pm_pose *main,
    const struct pm_pose *reactor, unsigned tracked)
{
	unsigned lost = 0;
	size_t last;
	char err[SESSION_MSG_MAX];

	if (s->rec == NULL)
		return NULL;
	/* Stop before the limit, with everything so far on disk. */
	if (session_record_rows(s) + 1 > s->rows_max) {
		snprintf(s->message, sizeof s->message, "%.120s: recording "
		    "stopped at the take limit of %zu rows (%.0f s); what was "
		    "recorded is kept", recorder_path(s->rec), s->rows_max,
		    (double)s->rows_max / s->rate);
		if (session_record_close(s, NULL, 0, err, sizeof err) != 0)
			snprintf(s->message, sizeof s->message, "%s", err);
		return NULL;
	}
	if ((tracked & TAKE_LOST_MAIN) && s->lost[0])
		lost |= TAKE_LOST_MAIN;
	if ((tracked & TAKE_LOST_REACTOR) && s->lost[1])
		lost |= TAKE_LOST_REACTOR;
	last = (s->held_first + s->held_n) % (GAP_ROWS + 1);
	memcpy(s->held[last], &s->reactor[1], s->nextra * sizeof *s->reactor);
	s->held_n++;
	gap_row(&s->gap, main, reactor, lost, emit, s);
	if (recorder_error(s->rec) == NULL || s->failure_said)
		return NULL;
	s->failure_said = 1;
	return recorder_error(s->rec);
}

int
session_record_close(struct session *s, struct take *into,
    int discard_empty, char *err, size_t errlen)
{
	int rc;

	if (s->rec == NULL) {
		snprintf(err, errlen, "not recording");
		return -1;
	}
	/* A dropout still open when the recording stops stays marked. */
	gap_finish(&s->gap, emit, s);
	if (discard_empty && recorder_rows(s->rec) == 0 &&
	    recorder_error(s->rec) == NULL) {
		recorder_discard(s->rec);
		s->rec = NULL;
		s->written = 0;
		return 1;
	}
	(void)recorder_flush(s->rec);	/* a failure is close's too */
	s->written = recorder_written(s->rec);
	rc = recorder_close(s->rec, into, err, errlen);
	s->rec = NULL;
	return rc;
}
