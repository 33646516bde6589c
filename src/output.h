/* SPDX-License-Identifier: ISC */
/*
 * output.h - the pluggable output layer: the characters' poses, out to
 * other programs as they happen (a projector sketch, a patch, a robot).
 *
 * An output is a const struct output_ops registered in the
 * NULL-terminated output_backends[] table (output.c); an optional one is
 * one #ifdef line there.  The front end opens those it was asked for
 * (--output NAME[:OPTIONS], several allowed) and hands them to the
 * session (session_outputs()), which writes each one frame per tick,
 * after the cast has stepped (session_show(): through the ops alone, so
 * the session needs nothing of this layer but its header).  No output call may block: what cannot go
 * at once is dropped and counted, and the tick goes on.
 *
 * Call order: output_open_spec(); then write once per tick while the
 * output has not ended; then outputs_close().
 */
#ifndef OUTPUT_H
#define OUTPUT_H

#include <stddef.h>

#include "engine/puppetmaster.h"

#define OUTPUTS_MAX	8	/* --output, at most */
#define OUTPUT_MSG_MAX	256

/* One tick's characters, in world units and radians. */
struct output_frame {
	struct pm_pose main;
	int main_lost;			/* lost to a tracker */
	const struct pm_pose *reactor;	/* reactor[0] is the reactor */
	size_t nreactors;		/* 0: none shown */
	int reactor_lost;		/* the first one lost to a tracker */
};

struct output;

struct output_ops {
	const char *name;	/* as given to --output */
	const char *help;	/* one line for --list-outputs, with options */
	/*
	 * Open with an option string, "key=value,key=value" or "" (the
	 * input layer's, parsed by input_option_number() and the rest);
	 * 0, or -1 with a one-line message in err.
	 */
	int (*open)(struct output *out, const char *options, char *err,
	    size_t errlen);
	/*
	 * Send one tick without blocking; what the reader cannot take now
	 * is dropped and counted in out->drops.  0, or -1 if the output
	 * has ended for good (its reader went), with why in out->message.
	 */
	int (*write)(struct output *out, const struct output_frame *f);
	/* Close and free what open made.  May be NULL. */
	void (*close)(struct output *out);
	/*
	 * Whether, opened with options, it writes standard output: the
	 * terminal interface draws there and refuses such an output.
	 * NULL: it never does.
	 */
	int (*writes_stdout)(const char *options);
};

struct output {
	const struct output_ops *ops;
	void *priv;		/* the backend's own state */
	double stage_w, stage_h;	/* to map the stage to device units */
	double rate;		/* the tick, Hz */
	long ticks;		/* ticks written */
	long drops;		/* ticks, or packets, the reader did not take */
	int ended;		/* write said -1: written no more (2:
				   and session_show() said so) */
	char message[OUTPUT_MSG_MAX];	/* why it ended */
	/*
	 * Why a send first failed ("127.0.0.1 port 9000: Connection
	 * refused"), or "": a drop not the reader's pace, which nothing
	 * else would name; a headless run says it once, at the end.
	 */
	char drop_what[OUTPUT_MSG_MAX];
};

/* The outputs built in, NULL-terminated. */
extern const struct output_ops *const output_backends[];

/* The output called name, or NULL. */
const struct output_ops *output_find(const char *name);

/*
 * Open the output a spec names, "NAME" or "NAME:OPTIONS", for a stage
 * of stage_w x stage_h at rate Hz.  0, or -1 with "NAME: what" in err.
 */
int output_open_spec(struct output *out, const char *spec, double stage_w,
    double stage_h, double rate, char *err, size_t errlen);

/*
 * Whether the output a spec names writes standard output, as the
 * terminal interface must know before it opens it (0 for a spec that
 * names none: its opening says what is wrong).
 */
int output_spec_writes_stdout(const char *spec);

/* Close the n outputs. */
void outputs_close(struct output *out, int n);

/* Print the outputs built in, for --list-outputs. */
void outputs_list(void);

extern const struct output_ops output_lines_ops;
/* Optional outputs: built when configure found their library. */
extern const struct output_ops output_tuio_ops;
extern const struct output_ops output_osc_ops;

#endif
