/* SPDX-License-Identifier: ISC */
/*
 * input-lines.c - a text protocol for other programs, on standard input
 * or a named pipe, one command a line:
 *
 *	main X Y DIR		reactor X Y DIR		(world units, radians)
 *	main lost		reactor lost
 *	record			play		stop		next
 *
 * Blank lines and lines starting with # are skipped; anything else, or a
 * position off the stage, or a line holding a NUL byte, or one longer
 * than the buffer, is counted as bad and skipped (the first is said, with
 * its line number, in in->bad_what).  A last line with no newline is a
 * line all the same, also when the writer of a kept pipe goes.  Lines are
 * taken as they come: the front end keeps the latest pose of each tick,
 * so a whole file written at once is one pose, its last.
 *
 *	--input lines			standard input
 *	--input lines:[path=]FIFO[,keep] a named pipe; keep: carry on when
 *					the writer goes (else the input ends)
 *
 * Standard input is shared with whoever reads it after us, so its flags
 * are never changed: it is read only when poll() says a read will not
 * wait.  A named pipe is our own, opened non-blocking.  One read takes
 * at most LINES_READ_MAX bytes; an input with more to give is then read
 * once a tick, so a flood (/dev/zero) cannot hold up the loop.
 */
#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "input.h"

#define LINE_MAX_BYTES 256
#define LINE_MAX_TEXT "256"	/* the same, for messages */
#define LINES_READ_MAX 4096	/* bytes one read call takes at most */

struct lines {
	char path[4096];	/* "" for standard input */
	int fd, own, keep, ended;
	char buf[LINE_MAX_BYTES + 1];
	size_t len;
	int skipping;		/* in a line too long: drop to its end */
	long line;		/* the number of the line being read */
	int more;		/* the last read stopped at its limit */
};

/* What the input reads, as its messages name it. */
static const char *
lines_name(const struct lines *l)
{
	return l->path[0] != '\0' ? l->path : "stdin";
}

/* A line dropped as bad: counted, and the first said with where it is. */
static void
bad_line(struct input *in, const struct lines *l, const char *why)
{
	if (in->bad++ == 0)
		snprintf(in->bad_what, sizeof in->bad_what, "%.160s:%ld: %s",
		    lines_name(l), l->line, why);
}

/*
 * Whether fd can give lines at all: a folder, or a descriptor closed or
 * open only for writing, is said at start (name and why, in err) rather
 * than read as one bad line and an end the run would take for success;
 * so is one kept for the next writer (keep) that is no named pipe: a file
 * was replayed from its start at each end, for good.
 */
static int
lines_readable(int fd, const char *name, int keep, char *err, size_t errlen)
{
	struct stat st;
	int fl;

	if (fstat(fd, &st) == 0 && (fl = fcntl(fd, F_GETFL)) >= 0) {
		if (S_ISDIR(st.st_mode))
			errno = EISDIR;
		else if ((fl & O_ACCMODE) == O_WRONLY)
			errno = EBADF;
		else if (keep && !S_ISFIFO(st.st_mode)) {
			snprintf(err, errlen, "%s: keep waits for a named "
			    "pipe's next writer, and this is no pipe", name);
			return -1;
		} else
			return 0;
	}
	snprintf(err, errlen, "%s: %s", name, strerror(errno));
	return -1;
}

static const char *const lines_known[] = { "path", "keep", NULL };

/* Without a path it reads standard input. */
static int
lines_reads_stdin(const char *options)
{
	return input_options_main_absent(options, lines_known, "path");
}

static int
lines_open(struct input *in, const char *options, char *err, size_t errlen)
{
	char path[4096], flag[8];
	struct lines *l;
	int found;

	/* lines:FIFO is lines:path=FIFO. */
	if ((found = input_options_main(options, lines_known, "path", path,
	    sizeof path, err, errlen)) < 0)
		return -1;
	if ((l = calloc(1, sizeof *l)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	l->keep = input_option(options, "keep", flag, sizeof flag) == 1;
	l->line = 1;
	if (found) {
		snprintf(l->path, sizeof l->path, "%s", path);
		/* O_NONBLOCK: a pipe with no writer yet must not hang us. */
		if ((l->fd = open(path, O_RDONLY | O_NONBLOCK)) < 0) {
			snprintf(err, errlen, "%s: %s", path, strerror(errno));
			free(l);
			return -1;
		}
		l->own = 1;
	} else
		l->fd = STDIN_FILENO;
	if (lines_readable(l->fd, lines_name(l), l->keep && l->own, err,
	    errlen) != 0) {
		if (l->own)
			close(l->fd);
		free(l);
		return -1;
	}
	in->priv = l;
	return 0;
}

static int
lines_fd(struct input *in)
{
	struct lines *l = in->priv;

	/* With more to give than one read takes: read on the tick. */
	return l->ended || l->more ? -1 : l->fd;
}

/* A finite number that is the whole word. */
static int
number(const char *w, double *v)
{
	char *end;

	if (w == NULL)
		return -1;
	*v = strtod(w, &end);
	return end != w && *end == '\0' && isfinite(*v) ? 0 : -1;
}

/* One line into at most one event; 1 if it made one, 0 if none. */
static int
parse(struct input *in, const struct lines *l, char *line,
    struct input_event *ev)
{
	static const char *const cmds[] = { "record", "play", "stop", "next" };
	char *save = NULL, *w[5];
	int n = 0;

	for (char *t = strtok_r(line, " \t\r", &save); t != NULL;
	    t = strtok_r(NULL, " \t\r", &save))
		if (n < 5)
			w[n++] = t;
		else
			n++;
	if (n == 0 || w[0][0] == '#')
		return 0;
	for (int c = 0; c < 4; c++) {
		if (n == 1 && strcmp(w[0], cmds[c]) == 0) {
			*ev = (struct input_event){ .type = INPUT_COMMAND,
			    .command = (enum input_command)c };
			return 1;
		}
	}
	if (strcmp(w[0], "main") == 0 || strcmp(w[0], "reactor") == 0) {
		enum input_who who = w[0][0] == 'm' ? INPUT_MAIN :
		    INPUT_REACTOR;
		double x, y, d;

		if (n == 2 && strcmp(w[1], "lost") == 0) {
			*ev = (struct input_event){ .type = INPUT_LOST,
			    .who = who };
			return 1;
		}
		if (n == 4 && number(w[1], &x) == 0 && number(w[2], &y) == 0 &&
		    number(w[3], &d) == 0 && x >= 0 && x <= in->stage_w &&
		    y >= 0 && y <= in->stage_h) {
			*ev = (struct input_event){ .type = INPUT_POSE,
			    .who = who, .pose = { x, y, d } };
			return 1;
		}
	}
	bad_line(in, l, "not a command, nor a pose on the stage");
	return 0;
}

/* The first len bytes of the buffer, a line; 1 if it made an event. */
static int
take_line(struct input *in, struct lines *l, size_t len,
    struct input_event *ev)
{
	int made = 0;

	l->buf[len] = '\0';
	if (l->skipping)
		l->skipping = 0;
	/* A NUL is not text: it would hide the rest of the line. */
	else if (memchr(l->buf, '\0', len) != NULL)
		bad_line(in, l, "a NUL byte");
	else
		made = parse(in, l, l->buf, ev);
	l->line++;
	return made;
}

/* Whether a read of fd returns at once (data, the end, or an error). */
static int
readable(int fd)
{
	struct pollfd p = { .fd = fd, .events = POLLIN };

	return poll(&p, 1, 0) > 0;
}

static int
lines_read(struct input *in, struct input_event *ev, int max)
{
	struct lines *l = in->priv;
	size_t taken = 0;
	int n = 0;

	l->more = 0;
	while (n < max && !l->ended) {
		char *nl;
		ssize_t got;

		/* Whole lines already in the buffer first. */
		while (n < max && (nl = memchr(l->buf, '\n', l->len)) != NULL) {
			size_t used = (size_t)(nl - l->buf) + 1;

			n += take_line(in, l, used - 1, &ev[n]);
			memmove(l->buf, l->buf + used, l->len - used);
			l->len -= used;
		}
		if (n >= max || taken >= LINES_READ_MAX) {
			l->more = 1;	/* the rest on the next tick */
			break;
		}
		if (l->len == LINE_MAX_BYTES) {
			/* Too long to be a command: bad, skip to its end. */
			if (!l->skipping)
				bad_line(in, l, "longer than "
				    LINE_MAX_TEXT " bytes");
			l->skipping = 1;
			l->len = 0;
		}
		if (!l->own && !readable(l->fd))
			break;
		got = read(l->fd, l->buf + l->len, LINE_MAX_BYTES - l->len);
		if (got > 0) {
			l->len += (size_t)got;
			taken += (size_t)got;
		} else if (got == 0) {
			int fd;

			/* The writer went: its last line needs no newline. */
			if (l->len > 0) {
				n += take_line(in, l, l->len, &ev[n]);
				l->len = 0;
				if (n >= max)
					break;	/* the end comes next read */
			}
			/* Then wait for the next writer, if asked. */
			if (l->keep && l->own &&
			    (fd = open(l->path, O_RDONLY | O_NONBLOCK)) >= 0) {
				close(l->fd);
				l->fd = fd;
				break;
			}
			/* Asked to keep it and cannot: a failure, no end. */
			if (l->keep && l->own)
				snprintf(in->failed, sizeof in->failed,
				    "%.160s: cannot open it again for the "
				    "next writer: %s", l->path,
				    strerror(errno));
			l->ended = 1;
			ev[n++] = (struct input_event){ .type = INPUT_END };
		} else if (errno == EINTR) {
			continue;
		} else if (errno == EAGAIN) {
			break;		/* nothing more for now */
		} else {
			/* Unreadable after all: a failure, not an end; a
			   line begun is not whole, so it goes. */
			snprintf(in->failed, sizeof in->failed, "%.160s:%ld: "
			    "read error: %s", lines_name(l), l->line,
			    strerror(errno));
			l->ended = 1;
			ev[n++] = (struct input_event){ .type = INPUT_END };
		}
	}
	return n;
}

static void
lines_close(struct input *in)
{
	struct lines *l = in->priv;

	if (l == NULL)
		return;
	if (l->own)
		close(l->fd);
	free(l);
	in->priv = NULL;
}

const struct input_ops input_lines_ops = {
	.name = "lines",
	.help = "lines[:[path=]FIFO][,keep]  'main X Y DIR', 'reactor X Y DIR', "
	    "'main lost', record/play/stop/next, one a line (stdin by "
	    "default)",
	.open = lines_open,
	.fd = lines_fd,
	.read = lines_read,
	.close = lines_close,
	.reads_stdin = lines_reads_stdin,
};
