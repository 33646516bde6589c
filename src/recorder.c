/* SPDX-License-Identifier: ISC */
/*
 * recorder.c - write a take while it is being recorded.
 *
 * The header goes out when the file is created.  Each row is kept twice:
 * as poses, so the finished take comes back without rereading, and as
 * text in a pending buffer that write(2) empties once a second's worth
 * has gathered.  The buffer only ever holds whole rows and is written
 * from where the last write stopped, so the file is always a prefix of
 * what take_write() would write, cut at a row boundary unless a write
 * failed half-way (then the next write completes that row).
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "recorder.h"

#include "errmsg.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define ERROR_MAX	256		/* bytes of recorder_error(), NUL too */

struct recorder {
	char *path;
	int fd;
	struct take meta;	/* rate, stage, name, t0 and nextra; no rows */
	int with_reactor, with_lost;

	struct pm_pose *main, *reactor;	/* n rows of cap */
	struct pm_pose *extra[TAKE_EXTRA_MAX];	/* meta.nextra of them */
	unsigned char *lost;		/* with the reactor: the lost column */
	size_t n, cap;

	char *buf;		/* formatted rows not yet written */
	size_t len, size;	/* bytes in buf, bytes allocated */
	size_t since;		/* rows added since the last write attempt */
	size_t every;		/* rows in a second: write after that many */

	char error[ERROR_MAX];	/* the last write error, "" if none */
};


/*
 * Why meta cannot start a take that reads back, or NULL.  The same
 * limits as take_write(); the reader would refuse anything else.
 */
static const char *
meta_invalid(const struct take *meta)
{
	size_t i, n;

	if (!(meta->rate >= TAKE_RATE_MIN && meta->rate <= TAKE_RATE_MAX))
		return "rate is out of range";
	if (!(meta->stage_w > 0 && meta->stage_w <= TAKE_STAGE_MAX &&
	    meta->stage_h > 0 && meta->stage_h <= TAKE_STAGE_MAX))
		return "stage is out of range";
	n = strnlen(meta->name, TAKE_NAME_MAX);
	if (n == TAKE_NAME_MAX)
		return "name is not terminated";
	for (i = 0; i < n; i++) {
		if ((unsigned char)meta->name[i] < 0x20 ||
		    meta->name[i] == 0x7f)
			return "name contains a control character";
	}
	return NULL;
}

/*
 * Write n bytes, through short writes and signals.  *done is how many
 * went out, also on failure, so the caller can go on from there.
 */
static int
write_all(int fd, const char *p, size_t n, size_t *done)
{
	ssize_t w;

	*done = 0;
	while (*done < n) {
		w = write(fd, p + *done, n - *done);
		if (w < 0) {
			if (errno == EINTR)
				continue;
			return -1;
		}
		if (w == 0) {		/* no progress and no reason */
			errno = EIO;
			return -1;
		}
		*done += (size_t)w;
	}
	return 0;
}

/*
 * The header take_write() would write for this recording, through
 * take_write_stream() itself, so the two cannot differ.
 */
static int
write_header(struct recorder *r)
{
	struct take hdr = r->meta;
	struct pm_pose dummy = { 0, 0, 0 };
	size_t k;
	char *text = NULL;
	size_t len = 0, done;
	FILE *f;
	int rc, e;

	hdr.n = 0;
	hdr.main = &dummy;
	/* With no rows, only whether reactor and lost are set matters. */
	hdr.reactor = r->with_reactor ? &dummy : NULL;
	hdr.lost = r->with_lost ? (unsigned char *)"" : NULL;
	for (k = 0; k < hdr.nextra; k++)
		hdr.extra[k] = &dummy;
	f = open_memstream(&text, &len);
	if (f == NULL)
		return -1;
	rc = take_write_stream(f, &hdr);
	if (fclose(f) != 0)
		rc = -1;
	if (rc == 0)
		rc = write_all(r->fd, text, len, &done);
	e = errno;
	free(text);
	errno = e;
	return rc;
}

/*
 * Open path for writing: created; or, with RECORDER_REPLACE, "-" (the
 * standard output), an existing file emptied (through a symbolic link:
 * the target keeps its mode), or anything else (a device, a FIFO, a
 * pipe) written in place, never replaced.  The descriptor, or -1 with
 * errno set.
 */
static int
open_take(const char *path, unsigned flags)
{
	struct stat st;
	int fd;

	if ((flags & RECORDER_REPLACE) && strcmp(path, "-") == 0)
		return fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
	/* 0644 less the umask: a take is a document, not a secret. */
	fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
	if (fd >= 0 || errno != EEXIST || !(flags & RECORDER_REPLACE))
		return fd;
	if (stat(path, &st) != 0)	/* a dangling link: make its target */
		return open(path, O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
	return open(path, O_WRONLY | O_CLOEXEC |
	    (S_ISREG(st.st_mode) ? O_TRUNC : 0));
}

/* Remove what the recorder wrote, if it is a file (never a device). */
static void
remove_file(int fd, const char *path)
{
	struct stat st;

	if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
	    strcmp(path, "-") != 0)
		unlink(path);
}

int
recorder_open(struct recorder **out, const char *path,
    const struct take *meta, unsigned flags, char *err, size_t errlen)
{
	struct recorder *r;
	const char *why;
	int e;

	*out = NULL;
	if ((why = meta_invalid(meta)) == NULL && meta->nextra > 0 &&
	    (meta->nextra > TAKE_EXTRA_MAX || !(flags & RECORDER_REACTOR)))
		why = "further reactors without the first";
	if (why != NULL) {
		errmsg_set(err, errlen, path, "not recorded: %s", why);
		return -1;
	}
	r = calloc(1, sizeof *r);
	if (r == NULL || (r->path = strdup(path)) == NULL) {
		free(r);
		errmsg_set(err, errlen, path, "%s", strerror(ENOMEM));
		return -1;
	}
	/* Rows start at 0 s: a recording is a new take, whatever meta's t0. */
	take_init(&r->meta);
	r->meta.rate = meta->rate;
	r->meta.stage_w = meta->stage_w;
	r->meta.stage_h = meta->stage_h;
	memcpy(r->meta.name, meta->name, strlen(meta->name) + 1);
	r->meta.nextra = meta->nextra;
	r->with_reactor = (flags & RECORDER_REACTOR) != 0;
	r->with_lost = r->with_reactor && !(flags & RECORDER_NO_LOST);
	/* At least once a second: never wait for more than rate rows. */
	r->every = (size_t)floor(meta->rate);

	r->fd = open_take(path, flags);
	if (r->fd < 0) {
		errmsg_set(err, errlen, path, "%s", strerror(errno));
		free(r->path);
		free(r);
		return -1;
	}
	if (write_header(r) != 0) {
		e = errno;
		remove_file(r->fd, path);
		close(r->fd);
		errmsg_set(err, errlen, path, "%s", strerror(e));
		free(r->path);
		free(r);
		return -1;
	}
	*out = r;
	return 0;
}

/* Room for one more row of poses: double when full. */
static int
grow_rows(struct recorder *r)
{
	struct pm_pose *p;
	unsigned char *l;
	size_t ncap;

	if (r->n < r->cap)
		return 0;
	if (r->n == (size_t)TAKE_ROWS_MAX) {
		errno = EFBIG;		/* the reader would refuse more */
		return -1;
	}
	ncap = r->cap > 0 ? r->cap * 2 : 256;
	if (ncap > (size_t)TAKE_ROWS_MAX)
		ncap = (size_t)TAKE_ROWS_MAX;
	p = realloc(r->main, ncap * sizeof *p);
	if (p == NULL)
		return -1;
	r->main = p;
	if (r->with_reactor) {
		p = realloc(r->reactor, ncap * sizeof *p);
		if (p == NULL)
			return -1;
		r->reactor = p;
		if ((l = realloc(r->lost, ncap)) == NULL)
			return -1;
		r->lost = l;
	}
	for (size_t k = 0; k < r->meta.nextra; k++) {
		if ((p = realloc(r->extra[k], ncap * sizeof *p)) == NULL)
			return -1;
		r->extra[k] = p;
	}
	r->cap = ncap;
	return 0;
}

/* Room for need more bytes of text: double when full. */
static int
grow_buf(struct recorder *r, size_t need)
{
	char *p;
	size_t nsize;

	if (r->size - r->len >= need)
		return 0;
	nsize = r->size > 0 ? r->size : 4096;
	while (nsize - r->len < need)
		nsize *= 2;
	p = realloc(r->buf, nsize);
	if (p == NULL)
		return -1;
	r->buf = p;
	r->size = nsize;
	return 0;
}

int
recorder_add(struct recorder *r, const struct pm_pose *main,
    const struct pm_pose *reactor)
{
	return recorder_add_lost(r, main, reactor, 0);
}

int
recorder_add_lost(struct recorder *r, const struct pm_pose *main,
    const struct pm_pose *reactor, unsigned lost)
{
	return recorder_add_row(r, main, reactor, NULL, lost);
}

int
recorder_add_row(struct recorder *r, const struct pm_pose *main,
    const struct pm_pose *reactor, const struct pm_pose *extra,
    unsigned lost)
{
	char row[TAKE_LINE_MAX + 1];
	int len, more;

	if (main == NULL || (r->with_reactor && reactor == NULL) ||
	    (r->meta.nextra > 0 && extra == NULL)) {
		errno = EINVAL;
		return -1;
	}
	if (!r->with_reactor)
		reactor = NULL;
	/* Refuses non-finite poses, which would break the file. */
	len = take_format_row(row, sizeof row - 1, &r->meta, r->n, main,
	    reactor);
	if (len < 0)
		return -1;
	more = take_format_poses(row + len, sizeof row - 1 - (size_t)len,
	    extra, r->meta.nextra);
	if (more < 0)
		return -1;
	len += more;
	if (r->with_lost)
		len += snprintf(row + len, sizeof row - (size_t)len - 1, ",%u",
		    lost & (TAKE_LOST_MAIN | TAKE_LOST_REACTOR));
	row[len++] = '\n';
	if (grow_rows(r) != 0 || grow_buf(r, (size_t)len) != 0)
		return -1;
	memcpy(r->buf + r->len, row, (size_t)len);
	r->len += (size_t)len;
	r->main[r->n] = *main;
	if (r->with_reactor) {
		r->reactor[r->n] = *reactor;
		r->lost[r->n] = (unsigned char)(lost & (TAKE_LOST_MAIN |
		    TAKE_LOST_REACTOR));
	}
	for (size_t k = 0; k < r->meta.nextra; k++)
		r->extra[k][r->n] = extra[k];
	r->n++;
	/* After a failed write, wait another second before trying again. */
	if (++r->since >= r->every)
		return recorder_flush(r);
	return 0;
}

int
recorder_flush(struct recorder *r)
{
	size_t done;
	int rc;

	r->since = 0;
	if (r->len == 0)
		return 0;
	rc = write_all(r->fd, r->buf, r->len, &done);
	if (rc != 0)
		errmsg_set(r->error, sizeof r->error, r->path, "%s",
		    strerror(errno));
	/* Keep what did not go out, to be written next time. */
	memmove(r->buf, r->buf + done, r->len - done);
	r->len -= done;
	return rc;
}

size_t
recorder_rows(const struct recorder *r)
{
	return r->n;
}

const char *
recorder_path(const struct recorder *r)
{
	return r->path;
}

const char *
recorder_error(const struct recorder *r)
{
	return r->error[0] != '\0' ? r->error : NULL;
}

/* Free r; its poses go to t if non-NULL. */
static void
release(struct recorder *r, struct take *t)
{
	struct pm_pose *p;

	if (t != NULL) {
		*t = r->meta;
		t->n = r->n;
		t->main = r->main;
		t->reactor = r->reactor;
		/* Without rows, still a behaviour if recorded as one. */
		if (r->with_reactor && t->reactor == NULL)
			t->reactor = calloc(1, sizeof *t->reactor);
		/* Give back what doubling over-allocated, if realloc can. */
		if (r->n > 0 && (p = realloc(t->main, r->n * sizeof *p)) != NULL)
			t->main = p;
		if (r->n > 0 && t->reactor != NULL &&
		    (p = realloc(t->reactor, r->n * sizeof *p)) != NULL)
			t->reactor = p;
		t->lost = r->lost;
		if (r->with_reactor && t->lost == NULL)
			t->lost = calloc(1, 1);
		/* The lost column only if the file has one. */
		if (!r->with_lost) {
			free(t->lost);
			t->lost = NULL;
		}
		/* A further reactor without rows has none to give. */
		t->nextra = r->n > 0 ? r->meta.nextra : 0;
		for (size_t k = 0; k < r->meta.nextra; k++) {
			if (r->n > 0)
				t->extra[k] = r->extra[k];
			else
				free(r->extra[k]);
		}
	} else {
		free(r->main);
		free(r->reactor);
		free(r->lost);
		for (size_t k = 0; k < r->meta.nextra; k++)
			free(r->extra[k]);
	}
	free(r->buf);
	free(r->path);
	free(r);
}

int
recorder_close(struct recorder *r, struct take *t, char *err, size_t errlen)
{
	int rc = 0;

	if (r == NULL) {
		errmsg_set(err, errlen, "recorder", "%s", strerror(EINVAL));
		return -1;
	}
	/*
	 * Each step is tried even if one before failed; the first failure
	 * is the one reported.  The take is handed back either way, so a
	 * recording the disk refused can still be saved somewhere else.
	 */
	if (recorder_flush(r) != 0) {
		rc = -1;
		snprintf(err, errlen, "%s", r->error);
	}
	/* A pipe or a device has nothing to make durable (EINVAL). */
	if (fsync(r->fd) != 0 && errno != EINVAL && rc == 0) {
		rc = -1;
		errmsg_set(err, errlen, r->path, "%s", strerror(errno));
	}
	if (close(r->fd) != 0 && rc == 0) {
		rc = -1;
		errmsg_set(err, errlen, r->path, "%s", strerror(errno));
	}
	if (rc == 0)
		safe_output_sync_dir(r->path);
	release(r, t);
	return rc;
}

void
recorder_discard(struct recorder *r)
{
	if (r == NULL)
		return;
	remove_file(r->fd, r->path);
	close(r->fd);
	release(r, NULL);
}
