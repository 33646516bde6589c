/* SPDX-License-Identifier: ISC */
/*
 * output-lines.c - the characters as text, in the format the lines input
 * reads, one line per character per tick:
 *
 *	main X Y DIR		reactor X Y DIR		(world units, radians)
 *	main lost		reactor lost
 *
 *	--output lines			standard output
 *	--output lines:[path=]FIFO	a named pipe, which a reader has open
 *
 * so `--output lines | robot-driver` works, and a second instance's
 * --input lines reads the poses back.  Only the main character and the
 * first reactor: the lines input knows no further ones.
 *
 * A tick's lines go out in one write of less than PIPE_BUF bytes, whole
 * or not at all (a pipe takes such a write in one piece), so a reader
 * never sees half a line.  Standard output is shared with whoever wrote
 * it before us, so its flags are never changed: it is written only when
 * poll() says a write will not wait; a tick that would wait is dropped
 * and counted.  A named pipe is our own, opened non-blocking; a path
 * that is not one is refused, so that no file is overwritten.  The
 * reader gone (EPIPE, SIGPIPE being ignored by the loop) ends the output.
 */
#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "input.h"
#include "output.h"

struct lines_out {
	char path[4096];	/* "" for standard output */
	int fd, own;
};

static const char *const lines_known[] = { "path", NULL };

/* Without a path it writes standard output. */
static int
lines_writes_stdout(const char *options)
{
	return input_options_main_absent(options, lines_known, "path");
}

static int
lines_open(struct output *out, const char *options, char *err,
    size_t errlen)
{
	char path[4096];
	struct lines_out *l;
	struct stat st;
	int found;

	/* lines:FIFO is lines:path=FIFO. */
	if ((found = input_options_main(options, lines_known, "path", path,
	    sizeof path, err, errlen)) < 0)
		return -1;
	if ((l = calloc(1, sizeof *l)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	l->fd = STDOUT_FILENO;
	if (found) {
		snprintf(l->path, sizeof l->path, "%s", path);
		/* Looked at first: opening some devices does something. */
		if (stat(path, &st) == 0 && !S_ISFIFO(st.st_mode)) {
			snprintf(err, errlen, "%s: not a named pipe (for a "
			    "file, redirect standard output)", path);
			free(l);
			return -1;
		}
		/* O_NONBLOCK: ENXIO at once if nobody reads it. */
		if ((l->fd = open(path, O_WRONLY | O_NONBLOCK)) < 0) {
			snprintf(err, errlen, "%s: %s", path, errno == ENXIO ?
			    "nobody reads it: start the reader first" :
			    strerror(errno));
			free(l);
			return -1;
		}
		l->own = 1;
	}
	out->priv = l;
	return 0;
}

/* One character's line at *off in buf; lost, or at pose. */
static void
add_line(char *buf, size_t len, size_t *off, const char *who, int lost,
    const struct pm_pose *p)
{
	int n;

	if (lost)
		n = snprintf(buf + *off, len - *off, "%s lost\n", who);
	else
		n = snprintf(buf + *off, len - *off, "%s %.4f %.4f %.5f\n",
		    who, p->x, p->y, p->dir);
	if (n > 0 && (size_t)n < len - *off)
		*off += (size_t)n;
}

/* Whether a write to fd goes at once, or says the reader went. */
static int
writable(int fd)
{
	struct pollfd p = { .fd = fd, .events = POLLOUT };

	return poll(&p, 1, 0) > 0;
}

static int
lines_write(struct output *out, const struct output_frame *f)
{
	struct lines_out *l = out->priv;
	char buf[PIPE_BUF];
	size_t len = 0;
	ssize_t n;

	add_line(buf, sizeof buf, &len, "main", f->main_lost, &f->main);
	if (f->nreactors > 0)
		add_line(buf, sizeof buf, &len, "reactor", f->reactor_lost,
		    &f->reactor[0]);
	if (!l->own && !writable(l->fd)) {
		out->drops++;
		return 0;
	}
	while ((n = write(l->fd, buf, len)) < 0 && errno == EINTR)
		continue;
	if (n == (ssize_t)len)
		return 0;
	if (n >= 0 || errno == EAGAIN) {
		/* A file that took part: the rest is dropped with it. */
		out->drops++;
		return 0;
	}
	snprintf(out->message, sizeof out->message, "%.200s: %s",
	    l->path[0] != '\0' ? l->path : "stdout", errno == EPIPE ?
	    "the reader went; this output ends" : strerror(errno));
	return -1;
}

static void
lines_close(struct output *out)
{
	struct lines_out *l = out->priv;

	if (l == NULL)
		return;
	if (l->own)
		close(l->fd);
	free(l);
	out->priv = NULL;
}

const struct output_ops output_lines_ops = {
	.name = "lines",
	.help = "lines[:[path=]FIFO]  'main X Y DIR', 'reactor X Y DIR', "
	    "'main lost', a line each a tick, as --input lines reads them "
	    "(stdout by default)",
	.open = lines_open,
	.write = lines_write,
	.close = lines_close,
	.writes_stdout = lines_writes_stdout,
};
