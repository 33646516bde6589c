/* SPDX-License-Identifier: ISC */
/*
 * recorder.c - write a take while it is being recorded.
 *
 * The header goes out when the file is created.  Each row is kept twice:
 * as poses, so the finished take comes back without rereading, and as
 * text in a pending buffer that write(2) empties once a second's worth
 * has gathered.  The buffer only ever holds whole rows, so the file is
 * always a prefix of what take_write() would write, cut at a row
 * boundary: a write that fails half-way is cut back to the last whole
 * row, and the recording stops there (a full disk would only fail
 * again, and a row written after a gap would be a tick early).
 *
 * An existing file a recording replaces is left as it was until the
 * first rows are written: they go to a temporary file beside it, which
 * is renamed over it then, so a recording of nothing changes nothing.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "recorder.h"

#include "errmsg.h"
#include "safe-output.h"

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
	int created;		/* path is a new file: ours to remove */
	int regular;		/* fd is a file: it can be cut back */
	char *tmp;		/* replacing target: the temporary file, until
				   the first rows are in it; else NULL */
	char *target;		/* the file tmp replaces (links followed) */
	off_t whole;		/* bytes on disk up to the last whole row */
	size_t written;		/* rows on disk */
	int stopped;		/* a row failed: nothing more is added */
	struct take meta;	/* rate, stage, name, t0 and nextra; no rows */
	int with_reactor, with_lost;

	struct pm_pose *main, *reactor;	/* n rows of cap */
	struct pm_pose *extra[TAKE_EXTRA_MAX];	/* meta.nextra of them */
	unsigned char *lost;		/* with the reactor: the lost column */
	size_t n, cap;

	char *buf;		/* formatted rows not yet written */
	size_t len, size;	/* bytes in buf, bytes allocated */
	size_t pending;		/* rows in buf */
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
	if (rc == 0 && (rc = write_all(r->fd, text, len, &done)) == 0)
		r->whole = (off_t)len;
	e = errno;
	free(text);
	errno = e;
	return rc;
}

/*
 * Open r->path for writing.  A new file is created, never through a
 * symbolic link.  With RECORDER_REPLACE, "-" is the standard output; an
 * existing file, or the file a link leads to, is replaced: the recording
 * goes to a temporary file beside it (with its mode, less setuid and
 * setgid) until rows are written; anything else (a device, a FIFO, a
 * pipe) is written in place, never replaced.  0, or -1 with the reason
 * in err.
 */
static int
open_take(struct recorder *r, unsigned flags, char *err, size_t errlen)
{
	struct stat st, lst;

	if ((flags & RECORDER_REPLACE) && strcmp(r->path, "-") == 0) {
		r->fd = fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
		goto done;
	}
	/* 0644 less the umask: a take is a document, not a secret. */
	r->fd = open(r->path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW |
	    O_CLOEXEC, 0644);
	if (r->fd >= 0) {
		r->created = r->regular = 1;
		return 0;
	}
	if (errno != EEXIST || !(flags & RECORDER_REPLACE))
		goto done;
	if (stat(r->path, &st) != 0) {
		/* Making a dangling link's target would follow the link. */
		if (errno == ENOENT && lstat(r->path, &lst) == 0 &&
		    S_ISLNK(lst.st_mode)) {
			errmsg_set(err, errlen, r->path, "a symbolic link to "
			    "nothing: not followed");
			return -1;
		}
		goto done;
	}
	if (!S_ISREG(st.st_mode)) {
		r->fd = open(r->path, O_WRONLY | O_NOCTTY | O_CLOEXEC);
		goto done;
	}
	if ((r->target = safe_output_follow(r->path)) == NULL)
		goto done;
	r->fd = safe_output_temp(r->target, &st, &r->tmp);
	if (r->fd < 0) {
		errmsg_set(err, errlen, r->path, "cannot create a temporary "
		    "file beside it: %s", strerror(errno));
		return -1;
	}
	r->regular = 1;
	return 0;
done:
	if (r->fd >= 0)
		return 0;
	errmsg_set(err, errlen, r->path, "%s", strerror(errno));
	return -1;
}

/* Remove what the recorder made: its temporary file or its new file. */
static void
remove_file(struct recorder *r)
{
	if (r->tmp != NULL) {
		safe_output_temp_done(r->tmp, 1);
		r->tmp = NULL;
	} else if (r->created)
		unlink(r->path);
}

/* Free what recorder_open() allocated before any row. */
static void
free_open(struct recorder *r)
{
	free(r->target);
	free(r->path);
	free(r);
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

	r->fd = -1;
	if (open_take(r, flags, err, errlen) != 0) {
		free_open(r);
		return -1;
	}
	if (write_header(r) != 0) {
		e = errno;
		remove_file(r);
		close(r->fd);
		errmsg_set(err, errlen, path, "%s", strerror(e));
		free_open(r);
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

/*
 * The file is cut back to its last whole row and the recording stops,
 * with the reason in r->error: why, or errno e's text.  -1.
 */
static int
halt(struct recorder *r, int e, const char *why)
{
	r->stopped = 1;
	r->len = r->pending = 0;
	if (r->regular)
		(void)!ftruncate(r->fd, r->whole);
	if (r->tmp != NULL && r->written == 0)
		errmsg_set(r->error, sizeof r->error, r->path, "%s: not "
		    "recorded; the file is left as it was",
		    why != NULL ? why : strerror(e));
	else
		errmsg_set(r->error, sizeof r->error, r->path, "%s: recording "
		    "stopped after %zu rows", why != NULL ? why : strerror(e),
		    r->written);
	errno = e;
	return -1;
}

/*
 * A row that cannot be added (why, or errno's text): the rows before it
 * go out and the recording stops, never to go on a row short.  -1.
 */
static int
refuse(struct recorder *r, const char *why)
{
	char what[ERROR_MAX];
	int e = errno;

	if (recorder_flush(r) != 0)
		return -1;	/* the write failed first: that is said */
	snprintf(what, sizeof what, "row %zu: %s", r->n + 1,
	    why != NULL ? why : strerror(e));
	return halt(r, e, what);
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
	if (r->stopped) {
		errno = ECANCELED;
		return -1;
	}
	if (!r->with_reactor)
		reactor = NULL;
	/* Refuses non-finite poses, which would break the file. */
	len = take_format_row(row, sizeof row - 1, &r->meta, r->n, main,
	    reactor);
	more = len < 0 ? -1 : take_format_poses(row + len,
	    sizeof row - 1 - (size_t)len, extra, r->meta.nextra);
	if (more < 0)
		return refuse(r, "a pose is not a finite number");
	len += more;
	if (r->with_lost)
		len += snprintf(row + len, sizeof row - (size_t)len - 1, ",%u",
		    lost & (TAKE_LOST_MAIN | TAKE_LOST_REACTOR));
	row[len++] = '\n';
	if (grow_rows(r) != 0 || grow_buf(r, (size_t)len) != 0)
		return refuse(r, NULL);
	memcpy(r->buf + r->len, row, (size_t)len);
	r->len += (size_t)len;
	r->pending++;
	r->main[r->n] = *main;
	if (r->with_reactor) {
		r->reactor[r->n] = *reactor;
		r->lost[r->n] = (unsigned char)(lost & (TAKE_LOST_MAIN |
		    TAKE_LOST_REACTOR));
	}
	for (size_t k = 0; k < r->meta.nextra; k++)
		r->extra[k][r->n] = extra[k];
	r->n++;
	if (++r->since >= r->every)
		return recorder_flush(r);
	return 0;
}

/*
 * The first rows are in the temporary file: it replaces the file now,
 * made durable first.  0 or -1, errno set.
 */
static int
put_in_place(struct recorder *r)
{
	if (fsync(r->fd) != 0 || rename(r->tmp, r->target) != 0)
		return -1;
	safe_output_temp_done(r->tmp, 0);
	r->tmp = NULL;
	safe_output_sync_dir(r->target);
	return 0;
}

int
recorder_flush(struct recorder *r)
{
	size_t done, i, last;
	int rc, e;

	r->since = 0;
	if (r->stopped)
		return -1;
	if (r->len == 0)
		return 0;
	rc = write_all(r->fd, r->buf, r->len, &done);
	e = errno;
	if (rc == 0) {
		r->whole += (off_t)r->len;
		r->written += r->pending;
		r->len = r->pending = 0;
	} else {
		/* What went out counts up to its last newline; cut there. */
		for (i = 0, last = 0; i < done; i++) {
			if (r->buf[i] == '\n') {
				last = i + 1;
				r->written++;
			}
		}
		r->whole += (off_t)last;
		if (r->regular)
			(void)!ftruncate(r->fd, r->whole);
	}
	/* Whole rows written, even before a failure, are the user's. */
	if (r->tmp != NULL && r->written > 0 && put_in_place(r) != 0 &&
	    rc == 0) {
		rc = -1;
		e = errno;
	}
	if (rc != 0)
		return halt(r, e, NULL);
	return 0;
}

size_t
recorder_rows(const struct recorder *r)
{
	return r->n;
}

size_t
recorder_written(const struct recorder *r)
{
	return r->written;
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
	free_open(r);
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
	/* No row written: the file it would replace stays as it was. */
	if (r->tmp != NULL)
		remove_file(r);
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
	remove_file(r);
	close(r->fd);
	release(r, NULL);
}
