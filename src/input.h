/*
 * input.h - the pluggable input layer.
 *
 * An input backend is a const struct input_ops registered in the
 * NULL-terminated input_backends[] table (input.c); an optional backend is
 * one #ifdef line there.  The front end opens the backends it was asked
 * for, polls each one's file descriptor with the 40 Hz tick, and calls
 * read when it is readable.  No backend call may block.
 *
 * Call order: open, then fd and read as often as needed, then close.
 */
#ifndef INPUT_H
#define INPUT_H

#include <stddef.h>

enum input_event_type {
	INPUT_KEY,	/* key: a character or an enum app_keycode */
	INPUT_POINTER,	/* col, row: the pointer moved over a cell */
	INPUT_RESIZE,	/* the terminal changed size */
	INPUT_END,	/* the input ended (end of file, device gone) */
};

struct input_event {
	enum input_event_type type;
	int key;
	int col, row;
};

struct input;

struct input_ops {
	const char *name;	/* as given to --input */
	const char *help;	/* one line for --list-inputs */
	/* Open with an option string (may be ""); 0, or -1 and a message. */
	int (*open)(struct input *in, const char *options, char *err,
	    size_t errlen);
	/* The descriptor to poll for reading, or -1 for none. */
	int (*fd)(struct input *in);
	/* Read up to max pending events without blocking; the count. */
	int (*read)(struct input *in, struct input_event *ev, int max);
	/* Close and free what open made.  May be NULL. */
	void (*close)(struct input *in);
};

struct input {
	const struct input_ops *ops;
	void *priv;		/* the backend's own state */
};

/* The backends built in, NULL-terminated. */
extern const struct input_ops *const input_backends[];

/* The backend called name, or NULL. */
const struct input_ops *input_find(const char *name);

extern const struct input_ops input_curses_ops;

#endif
