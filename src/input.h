/* SPDX-License-Identifier: ISC */
/*
 * input.h - the pluggable input layer.
 *
 * An input backend is a const struct input_ops registered in the
 * NULL-terminated input_backends[] table (input.c); an optional backend is
 * one #ifdef line there.  The front end opens the backends it was asked
 * for (--input NAME[:OPTIONS], several allowed), polls each one's file
 * descriptor with the 40 Hz tick, and calls read when it is readable, or
 * on every tick for a backend without a descriptor.  No backend call may
 * block.
 *
 * Call order: fill in ops, stage_w, stage_h and rate, then open; then fd
 * and read as often as needed; then close.
 */
#ifndef INPUT_H
#define INPUT_H

#include <stddef.h>

#include "engine/puppetmaster.h"

enum input_event_type {
	INPUT_KEY,	/* key: a character or an enum app_keycode */
	INPUT_POINTER,	/* col, row: the pointer moved over a cell */
	INPUT_RESIZE,	/* the terminal changed size */
	INPUT_END,	/* the input ended (end of file, device gone) */
	INPUT_POSE,	/* who is at pose (world units, radians) */
	INPUT_LOST,	/* who is lost to the tracker */
	INPUT_COMMAND,	/* command: a button or a scripted command */
};

/* Whose pose an event carries. */
enum input_who {
	INPUT_MAIN,
	INPUT_REACTOR,
};

enum input_command {
	INPUT_CMD_RECORD,
	INPUT_CMD_PLAY,
	INPUT_CMD_STOP,
	INPUT_CMD_NEXT,		/* next take */
};

struct input_event {
	enum input_event_type type;
	int key;			/* INPUT_KEY */
	int col, row;			/* INPUT_POINTER */
	enum input_who who;		/* INPUT_POSE, INPUT_LOST */
	struct pm_pose pose;		/* INPUT_POSE */
	enum input_command command;	/* INPUT_COMMAND */
};

struct input;

struct input_ops {
	const char *name;	/* as given to --input */
	const char *help;	/* one line for --list-inputs, with options */
	/*
	 * Open with an option string, "key=value,key=value" or "" (see
	 * input_option()); 0, or -1 with a one-line message in err.
	 */
	int (*open)(struct input *in, const char *options, char *err,
	    size_t errlen);
	/* The descriptor to poll for reading, or -1: read on every tick. */
	int (*fd)(struct input *in);
	/*
	 * Read up to max pending events without blocking; the count.  What
	 * cannot be understood (a bad packet, a garbage line) is dropped
	 * and counted in in->bad, never fatal.  An input that cannot go on
	 * (a read error) says why in in->failed and ends (INPUT_END).
	 */
	int (*read)(struct input *in, struct input_event *ev, int max);
	/* Close and free what open made.  May be NULL. */
	void (*close)(struct input *in);
	/*
	 * 1 if the backend queues input of its own, beside what its
	 * descriptor holds, so it is read on every tick as well: ncurses
	 * takes in a resize while it draws and queues KEY_RESIZE, and
	 * nothing arrives on the terminal to say so.
	 */
	int buffered;
	/*
	 * Whether, opened with options, it reads standard input: the
	 * terminal interface keeps that for its keys and refuses such an
	 * input.  NULL: it never does.
	 */
	int (*reads_stdin)(const char *options);
	/* 1 for the terminal itself, which the interface opens once curses
	   is set up, whatever --input says. */
	int terminal;
};

struct input {
	const struct input_ops *ops;
	void *priv;		/* the backend's own state */
	double stage_w, stage_h;	/* to map device units to the stage */
	double rate;		/* the tick, Hz */
	long bad;		/* inputs dropped as malformed */
	char bad_what[256];	/* the first of them said, or "" */
	/*
	 * Why the input failed ("stdin:4: read error: ..."), or "": its
	 * INPUT_END then is no end of its own but an error, which the
	 * front end says and a headless run ends non-zero on.
	 */
	char failed[256];
};

/* The backends built in, NULL-terminated. */
extern const struct input_ops *const input_backends[];

/* The backend called name, or NULL. */
const struct input_ops *input_find(const char *name);

/*
 * Open the backend a spec names, "NAME" or "NAME:OPTIONS", on a stage of
 * stage_w x stage_h at rate Hz.  0, or -1 with "NAME: what" in err.
 */
int input_open_spec(struct input *in, const char *spec, double stage_w,
    double stage_h, double rate, char *err, size_t errlen);

/*
 * Where the backend a spec names reads, as the terminal interface must
 * know before it opens it: the terminal itself, standard input (the
 * terminal's too), or elsewhere (a spec that names none included: its
 * opening says what is wrong).
 */
enum input_source {
	INPUT_ELSEWHERE,
	INPUT_TERMINAL,
	INPUT_STDIN,
};
enum input_source input_spec_source(const char *spec);

/*
 * A spec "NAME[:OPTIONS]" split: NAME into name (len bytes), and its
 * options returned ("" for none).  NULL with "'SPEC': not an WHAT
 * (NAME[:OPTIONS])" in err if it has no name, or one too long.  The
 * outputs' specs are split so too.
 */
const char *input_spec_split(const char *spec, const char *what, char *name,
    size_t len, char *err, size_t errlen);

/*
 * The value of key in an option string "k=v,k=v" into buf (a key alone
 * has the value "1").  Returns 1 if found, 0 if not, -1 if the value does
 * not fit in buf.
 */
int input_option(const char *options, const char *key, char *buf,
    size_t len);

/*
 * Check that options names only keys in the NULL-terminated known list;
 * 0, or -1 with "unknown option 'k'" in err.
 */
int input_options_check(const char *options, const char *const *known,
    char *err, size_t errlen);

/*
 * The value of a backend's main option, key (file, path), given as
 * key=VALUE or as a bare first item (script:TAKE,loop: one that is not
 * one of the known keys), into buf; and the options checked as
 * input_options_check() does.  Returns 1 if given, 0 if not, -1 with a
 * message in err (an unknown option, key given twice, or too long).
 */
int input_options_main(const char *options, const char *const *known,
    const char *key, char *buf, size_t len, char *err, size_t errlen);

/*
 * The first key options give as "key=" with nothing after it, into key
 * (len bytes, cut to fit): 1, or 0 if none.  No option means anything
 * empty (a path, a host, a number), so the front end refuses such a
 * spec before it opens anything.
 */
int input_options_empty(const char *options, char *key, size_t len);

/*
 * Whether options are good ones that give the main option key no value:
 * a backend given none uses standard input or output (options in error
 * are not: opening says what is wrong).
 */
int input_options_main_absent(const char *options, const char *const *known,
    const char *key);

/*
 * Typed options, with one wording for every backend.  Each leaves its
 * default when the key is absent; 0, or -1 with "KEY: ..." in err.
 * input_option_string(): the value into buf ("KEY: value too long").
 * input_option_number(): a finite number from lo (above lo unless
 * lo_in) to hi (HUGE_VAL for no bound): "KEY 'V': not a number from
 * LO to HI".  input_parse_long(): a whole decimal number from lo to hi
 * in s, 0 or -1, for a value that may also be a word.
 */
int input_option_string(const char *options, const char *key,
    const char *def, char *buf, size_t len, char *err, size_t errlen);
int input_option_number(const char *options, const char *key, double def,
    double lo, int lo_in, double hi, double *v, char *err, size_t errlen);
int input_parse_long(const char *s, long lo, long hi, long *v);

extern const struct input_ops input_curses_ops;

/* What turns the curses input's mouse off ("" if it never went on). */
const char *input_curses_mouse_off(void);
extern const struct input_ops input_script_ops;
extern const struct input_ops input_lines_ops;
/* Optional backends: built when configure found their library. */
extern const struct input_ops input_tuio_ops;
extern const struct input_ops input_gpio_ops;

#endif
