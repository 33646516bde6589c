/* SPDX-License-Identifier: ISC */
/*
 * store.c - the takes directory.
 *
 * A take's name is its file name less ".take", kept to a small safe
 * alphabet so it can never leave the directory or need quoting.  Writes
 * go through take_write(), which replaces a file only by rename(2); a
 * take that must not replace another is first written under a private
 * name and then link(2)ed into place, which fails if the name is taken,
 * so two programs saving the same name cannot overwrite each other.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "store.h"
#include "errmsg.h"
#include "regular-file.h"
#include "clock.h"

#include <sys/stat.h>
#include <sys/types.h>

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pwd.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#if defined(__GNUC__)
#define STORE_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define STORE_PRINTF(f, a)
#endif

#define SUFFIX		".take"
#define SUFFIX_LEN	(sizeof SUFFIX - 1)

/*
 * Bytes a path in the store may add to the directory: "/", a name, the
 * suffix, and what take_write() and write_new() put on temporaries.
 */
#define PATH_EXTRA	(1 + (STORE_NAME_MAX - 1) + SUFFIX_LEN + 1 + 7 + 11)

/* Control bytes become '?', so a message stays one line. */
static void
one_line(char *s)
{
	for (; *s != '\0'; s++) {
		if ((unsigned char)*s < 0x20 || *s == 0x7f)
			*s = '?';
	}
}

static void STORE_PRINTF(3, 4)
set_error(char *err, size_t errlen, const char *fmt, ...)
{
	va_list ap;

	if (err == NULL || errlen == 0)
		return;
	va_start(ap, fmt);
	vsnprintf(err, errlen, fmt, ap);
	va_end(ap);
	one_line(err);
}

/* Refuse a bad name with a message saying what a good one is. */
static int
check_name(const char *name, char *err, size_t errlen)
{
	char q[ERRMSG_CLIP_MAX + 4];

	if (store_name_ok(name))
		return 0;
	if (name[0] == '\0')
		set_error(err, errlen, "a take needs a name");
	else
		set_error(err, errlen, "'%s' is not a take name: use up to %d "
		    "letters, digits, '-', '_' and '.', not starting with '.'",
		    errmsg_clip(q, sizeof q, name), STORE_NAME_MAX - 1);
	return -1;
}

int
store_name_ok(const char *name)
{
	size_t i;
	char c;

	if (name == NULL || name[0] == '\0' || name[0] == '.')
		return 0;
	for (i = 0; (c = name[i]) != '\0'; i++) {
		if (i == STORE_NAME_MAX - 1)
			return 0;
		if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
		    (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.'))
			return 0;
	}
	return 1;
}

/* Whether anything, a dangling link too, is at path. */
static int
exists(const char *path)
{
	struct stat st;

	return lstat(path, &st) == 0;
}

/*
 * mkdir -p, each new directory 0755 less the umask.  On failure err
 * names the directory wanted and, if another, the one at fault.
 */
static int
make_dirs(const char *dir, char *err, size_t errlen)
{
	char part[PATH_MAX];
	struct stat st;
	size_t i, n = strlen(dir);
	int e;

	memcpy(part, dir, n + 1);
	for (i = 1; i <= n; i++) {
		if (part[i] != '/' && part[i] != '\0')
			continue;
		part[i] = '\0';
		/*
		 * mkdir() may say EACCES or EROFS for what already exists,
		 * so look; for what is not there, mkdir()'s reason stands.
		 */
		if (mkdir(part, 0755) != 0) {
			e = errno;
			if (stat(part, &st) == 0)
				e = S_ISDIR(st.st_mode) ? 0 : ENOTDIR;
		} else
			e = 0;
		if (e != 0) {
			if (i == n && e == ENOTDIR)
				set_error(err, errlen, "%s: not a directory, "
				    "cannot hold takes", dir);
			else if (i == n)
				set_error(err, errlen, "%s: cannot create the "
				    "takes directory: %s", dir, strerror(e));
			else
				set_error(err, errlen, "%s: cannot create the "
				    "takes directory: %s: %s", dir, part,
				    strerror(e));
			return -1;
		}
		part[i] = dir[i];
	}
	return 0;
}

/*
 * The home directory: $HOME, or without it the password entry's (a
 * service or a container may run with no HOME).  from says which, for
 * messages.  NULL if neither gives one.
 */
static const char *
home_dir(const char **from)
{
	const char *home = getenv("HOME");
	struct passwd *pw;

	*from = " ($HOME)";
	if (home != NULL && home[0] != '\0')
		return home;
	*from = " (the home directory of the password entry)";
	pw = getpwuid(getuid());
	if (pw != NULL && pw->pw_dir != NULL && pw->pw_dir[0] != '\0')
		return pw->pw_dir;
	return NULL;
}

int
store_open(struct store *s, const char *dir, char *err, size_t errlen)
{
	const char *base, *home, *from;
	struct stat st;
	size_t n;
	int len;

	s->dir[0] = '\0';
	s->bundled[0] = '\0';
	if (dir != NULL) {
		len = snprintf(s->dir, sizeof s->dir, "%s", dir);
	} else if ((base = getenv("XDG_DATA_HOME")) != NULL &&
	    base[0] == '/') {
		/* The XDG spec: a relative value is invalid, ignore it. */
		len = snprintf(s->dir, sizeof s->dir, "%s/puppetmaster/takes",
		    base);
	} else if ((home = home_dir(&from)) != NULL) {
		/* Only beneath a home that is there: never make a home. */
		if (stat(home, &st) != 0 || !S_ISDIR(st.st_mode)) {
			set_error(err, errlen, "cannot keep takes in %s%s: %s "
			    "(give a directory with --takes-dir)", home, from,
			    stat(home, &st) != 0 ? strerror(errno) :
			    strerror(ENOTDIR));
			return -1;
		}
		len = snprintf(s->dir, sizeof s->dir,
		    "%s/.local/share/puppetmaster/takes", home);
	} else {
		set_error(err, errlen, "cannot find the takes directory: "
		    "neither XDG_DATA_HOME nor HOME is set, and the password "
		    "entry gives no home");
		return -1;
	}
	if (len < 0 || (size_t)len + PATH_EXTRA >= sizeof s->dir) {
		set_error(err, errlen, "%.64s...: takes directory path is too "
		    "long", s->dir);
		s->dir[0] = '\0';
		return -1;
	}
	if (s->dir[0] == '\0') {
		set_error(err, errlen, "the takes directory path is empty");
		return -1;
	}
	/* "a/b/" and "a/b" are the same directory; keep "/" as it is. */
	n = strlen(s->dir);
	while (n > 1 && s->dir[n - 1] == '/')
		s->dir[--n] = '\0';
	if (make_dirs(s->dir, err, errlen) != 0) {
		s->dir[0] = '\0';
		return -1;
	}
	return 0;
}

char *
store_path(const struct store *s, const char *name, char *buf, size_t len)
{
	int n;

	if (len == 0)
		return buf;
	/* "//x.take" from the root would still work, but reads badly. */
	n = snprintf(buf, len, "%s/%s" SUFFIX, strcmp(s->dir, "/") == 0 ? "" :
	    s->dir, name);
	/* A cut path could name another file: give none instead. */
	if (n < 0 || (size_t)n >= len)
		buf[0] = '\0';
	return buf;
}

/* Whether anything is at take name's path; a path too long counts. */
static int
name_taken(const struct store *s, const char *name)
{
	char path[PATH_MAX];

	return store_path(s, name, path, sizeof path)[0] == '\0' ||
	    exists(path);
}

int
store_free_name(const struct store *s, const char *stem, const char *also,
    char *buf, char *err, size_t errlen)
{
	char name[STORE_NAME_MAX], with[STORE_NAME_MAX * 2];
	/* Room for the stem, "-999" and also. */
	int room = STORE_NAME_MAX - 1 - 4 - (also != NULL ? (int)strlen(also) :
	    0);

	if (room < 1) {
		set_error(err, errlen, "%s: no room for a take name", s->dir);
		return -1;
	}
	for (int i = 1; i < 1000; i++) {
		if (i == 1)
			snprintf(name, sizeof name, "%.*s", room, stem);
		else
			snprintf(name, sizeof name, "%.*s-%d", room, stem, i);
		snprintf(with, sizeof with, "%s%s", name, also ? also : "");
		if (!name_taken(s, name) && (also == NULL ||
		    !name_taken(s, with))) {
			memcpy(buf, name, sizeof name);
			return 0;
		}
	}
	set_error(err, errlen, "%s: no free take name for %.*s (up to -999)",
	    s->dir, room, stem);
	return -1;
}

/* Check name and put its path in buf (PATH_MAX bytes).  0, or -1. */
static int
name_path(const struct store *s, const char *name, char *buf, char *err,
    size_t errlen)
{
	if (check_name(name, err, errlen) != 0)
		return -1;
	if (store_path(s, name, buf, PATH_MAX)[0] == '\0') {
		set_error(err, errlen, "%.64s...: %s", s->dir,
		    strerror(ENAMETOOLONG));
		return -1;
	}
	return 0;
}

/* Make a rename, link or unlink in the directory durable. */
static void
sync_dir(const struct store *s)
{
	int fd = open(s->dir, O_RDONLY);

	if (fd >= 0) {
		(void)fsync(fd);	/* some file systems refuse; fine */
		close(fd);
	}
}

/* The message when take name is not there, or another stat() failure. */
static void
missing_error(const char *name, const char *path, int e, char *err,
    size_t errlen)
{
	if (e == ENOENT)
		set_error(err, errlen, "take '%s' does not exist", name);
	else
		set_error(err, errlen, "%s: %s", path, strerror(e));
}

/*
 * take_read() names the whole path in its messages; in a listing the
 * directory is known, so keep "NAME.take:LINE: what" and room for it.
 */
static void
entry_error(const struct store *s, struct store_entry *e, const char *msg)
{
	size_t n = strlen(s->dir);

	if (strncmp(msg, s->dir, n) == 0 && msg[n] == '/')
		msg += n + 1;
	n = strlen(msg);
	if (n >= sizeof e->error)
		n = sizeof e->error - 1;
	memcpy(e->error, msg, n);
	e->error[n] = '\0';
}

/*
 * Fill e from directory entry fname without reading the file: its
 * name, path and what shows a change.  0 if it is a take, 1 to skip it.
 */
static int
scan_one(const char *dir, const char *fname, struct store_entry *e)
{
	struct stat st;
	size_t n = strlen(fname), stem;
	int len;

	/* Hidden files, our temporaries among them, are not takes. */
	if (fname[0] == '.' || n <= SUFFIX_LEN ||
	    strcmp(fname + n - SUFFIX_LEN, SUFFIX) != 0)
		return 1;
	memset(e, 0, sizeof *e);
	len = snprintf(e->path, sizeof e->path, "%s/%s",
	    strcmp(dir, "/") == 0 ? "" : dir, fname);
	if (len < 0 || (size_t)len >= sizeof e->path)
		return 1;
	/* Follows links: a take linked in from elsewhere is a take. */
	if (stat(e->path, &st) != 0 || !S_ISREG(st.st_mode))
		return 1;
	e->mtime = st.st_mtime;
	e->mtime_ns = st.st_mtim.tv_nsec;
	e->size = st.st_size;
	e->ino = st.st_ino;
	e->dev = st.st_dev;
	e->pending = 1;

	stem = n - SUFFIX_LEN;
	if (stem < STORE_NAME_MAX) {
		memcpy(e->name, fname, stem);
		e->name[stem] = '\0';
	} else {
		/* '~' is no name character: nothing can act on a wrong one. */
		memcpy(e->name, fname, STORE_NAME_MAX - 2);
		e->name[STORE_NAME_MAX - 2] = '~';
		e->name[STORE_NAME_MAX - 1] = '\0';
	}
	if (!store_name_ok(e->name)) {
		/* Listed so it can be renamed or deleted, but not used. */
		e->badname = e->broken = 1;
		snprintf(e->error, sizeof e->error, "%s: not a take name; "
		    "rename the file (letters, digits, '-', '_', '.')", fname);
		one_line(e->error);
	}
	return 0;
}

/*
 * Where the line holding buf[i] ends: after its newline, or at n.
 */
static size_t
line_end(const char *buf, size_t i, size_t n)
{
	const char *nl = memchr(buf + i, '\n', n - i);

	return nl != NULL ? (size_t)(nl - buf) + 1 : n;
}

/*
 * Count the lines of buf[0..n) that hold data (the header and rows, not
 * blank lines or comments, as take_read() tells them apart).  *at_start
 * says whether buf begins a line, and is left saying whether the next
 * buffer will: lines may run on from one buffer to the next.
 */
static size_t
data_lines(const char *buf, size_t n, int *at_start)
{
	size_t i = 0, lines = 0;

	while (i < n) {
		if (!*at_start) {
			i = line_end(buf, i, n);
			*at_start = i > 0 && buf[i - 1] == '\n';
			continue;
		}
		if (buf[i] == ' ' || buf[i] == '\t' || buf[i] == '\r') {
			i++;
			continue;
		}
		if (buf[i] != '\n' && buf[i] != '#')
			lines++;
		*at_start = 0;
	}
	return lines;
}

/*
 * The end of the header and first rows in buf[0..n): the first
 * HEAD_LINES data lines, or up to the last whole line.
 */
#define HEAD_LINES 3
static size_t
head_end(const char *buf, size_t n)
{
	size_t i = 0, next, last = 0, lines = 0;
	int at_start = 1;

	while (i < n && lines < HEAD_LINES) {
		next = line_end(buf, i, n);
		if (buf[next - 1] != '\n')
			break;
		at_start = 1;
		lines += data_lines(buf + i, next - i, &at_start);
		last = i = next;
	}
	return last > 0 ? last : n;
}

/*
 * What the list shows of a take without reading every row, so hundreds
 * of takes list at once: the metadata, header and first rows checked by
 * the reader itself, the rows counted by their lines.  A fault further
 * in shows when the take is loaded.
 */
static void
read_one(const struct store *s, struct store_entry *e)
{
	char err[PATH_MAX + 256], buf[16384];
	struct take t;
	size_t n, lines, bom;
	int at_start = 1, rc = -1;
	const char *why;
	FILE *f, *head;

	e->pending = 0;
	/* Never waits on a FIFO that took a listed take's place. */
	if ((f = regular_fopen(e->path, &why)) == NULL)
		set_error(err, sizeof err, "%s: %s", e->path, why);
	if (f != NULL) {
		n = fread(buf, 1, sizeof buf, f);
		/* An empty file reads as one blank line: "no header row". */
		if (n == 0)
			buf[n++] = '\n';
		head = fmemopen(buf, head_end(buf, n), "r");
		if (head == NULL)
			snprintf(err, sizeof err, "%s: %s", e->path,
			    strerror(errno));
		else {
			rc = take_read_stream(head, e->path, &t, err,
			    sizeof err);
			fclose(head);
		}
		/* A UTF-8 byte order mark is no data. */
		bom = n >= 3 && memcmp(buf, "\xef\xbb\xbf", 3) == 0 ? 3 : 0;
		lines = data_lines(buf + bom, n - bom, &at_start);
		while ((n = fread(buf, 1, sizeof buf, f)) > 0)
			lines += data_lines(buf, n, &at_start);
		fclose(f);
		if (rc == 0) {
			e->rows = lines - 1;		/* the header */
			e->seconds = (double)e->rows / t.rate;
			e->behaviour = t.reactor != NULL;
			take_free(&t);
			return;
		}
	}
	/* A bad name says what to do first. */
	if (!e->badname) {
		e->broken = 1;
		entry_error(s, e, err);
	}
}

/* The user's first, then by name, then path: two long names can share
   a shortened name. */
static int
entry_cmp(const void *a, const void *b)
{
	const struct store_entry *x = a, *y = b;
	int c = x->bundled - y->bundled;

	if (c == 0)
		c = strcmp(x->name, y->name);
	return c != 0 ? c : strcmp(x->path, y->path);
}

/* Whether cached entry c was read from the file e now scans as. */
static int
same_file(const struct store_entry *c, const struct store_entry *e)
{
	return !c->pending && c->size == e->size && c->mtime == e->mtime &&
	    c->mtime_ns == e->mtime_ns && c->ino == e->ino &&
	    c->dev == e->dev;
}

int
store_list(const struct store *s, struct store_entry **out, size_t *n,
    char *err, size_t errlen)
{
	*out = NULL;
	*n = 0;
	return store_relist(s, out, n, INFINITY, err, errlen);
}

/*
 * Append the takes of folder dir to the listing *nv (*len of *cap), as
 * bundled if bundled, from the cache v (n, sorted) where unchanged and
 * reading the rest until until.  0, or an errno.
 */
static int
list_folder(const struct store *s, const char *dir, int bundled,
    struct store_entry **nv, size_t *len, size_t *cap,
    const struct store_entry *v, size_t n, double until)
{
	struct store_entry *p;
	const struct store_entry *c;
	struct dirent *d;
	size_t ncap;
	DIR *dp;
	int e;

	if ((dp = opendir(dir)) == NULL)
		return errno;
	for (;;) {
		errno = 0;
		if ((d = readdir(dp)) == NULL)
			break;
		if (*len == *cap) {
			ncap = *cap > 0 ? *cap * 2 : 16;
			p = realloc(*nv, ncap * sizeof *p);
			if (p == NULL) {
				errno = ENOMEM;
				break;
			}
			*nv = p;
			*cap = ncap;
		}
		p = &(*nv)[*len];
		if (scan_one(dir, d->d_name, p) != 0)
			continue;
		p->bundled = bundled;
		/* The earlier listing is sorted the same way. */
		c = n > 0 ? bsearch(p, v, n, sizeof *v, entry_cmp) : NULL;
		if (c != NULL && same_file(c, p))
			*p = *c;
		else if (clock_now() < until)
			read_one(s, p);
		(*len)++;
	}
	e = errno;
	closedir(dp);
	return e;
}

int
store_relist(const struct store *s, struct store_entry **v, size_t *n,
    double budget, char *err, size_t errlen)
{
	struct store_entry *nv = NULL;
	size_t len = 0, cap = 0;
	double until = clock_now() + budget;
	int e;

	e = list_folder(s, s->dir, 0, &nv, &len, &cap, *v, *n, until);
	if (e != 0)
		goto fail;
	/* A bundled folder that is gone lists none: it is not the user's. */
	if (s->bundled[0] != '\0')
		(void)list_folder(s, s->bundled, 1, &nv, &len, &cap, *v, *n,
		    until);
	if (len > 0)
		qsort(nv, len, sizeof *nv, entry_cmp);
	free(*v);
	*v = nv;
	*n = len;
	return 0;

fail:
	set_error(err, errlen, "%s: %s", s->dir, strerror(e));
	free(nv);
	free(*v);
	*v = NULL;
	*n = 0;
	return -1;
}

void
store_bundle(struct store *s, const char *dir)
{
	struct stat a, b;

	s->bundled[0] = '\0';
	if (dir == NULL || stat(dir, &a) != 0 || stat(s->dir, &b) != 0 ||
	    (a.st_dev == b.st_dev && a.st_ino == b.st_ino))
		return;
	snprintf(s->bundled, sizeof s->bundled, "%s", dir);
}

int
store_load_entry(const struct store *s, const struct store_entry *e,
    struct take *t, char *err, size_t errlen)
{
	if (e->bundled) {
		take_init(t);
		return take_read(e->path, t, err, errlen);
	}
	return store_load(s, e->name, t, err, errlen);
}

size_t
store_fill(const struct store *s, struct store_entry *v, size_t n,
    double budget)
{
	double until = clock_now() + budget;
	size_t left = 0, read = 0;

	for (size_t i = 0; i < n; i++) {
		if (!v[i].pending)
			continue;
		if (read == 0 || clock_now() < until) {
			read_one(s, &v[i]);
			read++;
		} else
			left++;
	}
	return left;
}

int
store_load(const struct store *s, const char *name, struct take *t,
    char *err, size_t errlen)
{
	char path[PATH_MAX];
	struct stat st;

	take_init(t);
	if (name_path(s, name, path, err, errlen) != 0)
		return -1;
	if (stat(path, &st) != 0) {
		missing_error(name, path, errno, err, errlen);
		return -1;
	}
	return take_read(path, t, err, errlen);
}

/*
 * Write t as a new file path that must not exist: the temporary file is
 * link(2)ed into place, which refuses an existing name, so two programs
 * saving the same name cannot overwrite each other.
 */
static int
write_new(const char *name, const char *path, const struct take *t,
    char *err, size_t errlen)
{
	struct safe_output o;

	if (safe_output_open(&o, path, SAFE_OUTPUT_NEW, err, errlen) == 0 &&
	    take_write_output(&o, t, err, errlen) == 0)
		return 0;
	if (errno == EEXIST)
		set_error(err, errlen, "take '%s' already exists", name);
	return -1;
}

int
store_save(const struct store *s, const char *name, const struct take *t,
    int replace, char *err, size_t errlen)
{
	char path[PATH_MAX];
	struct take named;

	if (name_path(s, name, path, err, errlen) != 0)
		return -1;
	/* The rows are borrowed, only the metadata differs. */
	named = *t;
	snprintf(named.name, sizeof named.name, "%s", name);
	if (replace)
		return take_write(path, &named, err, errlen);
	/* Say so before writing a large take only to find the name taken. */
	if (exists(path)) {
		set_error(err, errlen, "take '%s' already exists", name);
		return -1;
	}
	return write_new(name, path, &named, err, errlen);
}

/*
 * Rename the take at from_path (named from in messages) to take name to,
 * whose path is to_path: the name is inside the file too, so the take
 * is written anew and only then the old file removed.
 */
static int
rename_file(const struct store *s, const char *from, const char *from_path,
    const char *to, const char *to_path, char *err, size_t errlen)
{
	struct take t;
	int rc;

	if (!exists(from_path)) {
		missing_error(from, from_path, errno, err, errlen);
		return -1;
	}
	if (exists(to_path)) {
		set_error(err, errlen, "take '%s' already exists", to);
		return -1;
	}
	if (take_read(from_path, &t, err, errlen) != 0)
		return -1;
	snprintf(t.name, sizeof t.name, "%s", to);
	rc = write_new(to, to_path, &t, err, errlen);
	take_free(&t);
	if (rc != 0)
		return -1;
	if (unlink(from_path) != 0) {
		set_error(err, errlen, "%s: saved as '%s' but the old file "
		    "stays: %s", from_path, to, strerror(errno));
		return -1;
	}
	sync_dir(s);
	return 0;
}

static int
delete_file(const struct store *s, const char *name, const char *path,
    char *err, size_t errlen)
{
	if (unlink(path) != 0) {
		missing_error(name, path, errno, err, errlen);
		return -1;
	}
	sync_dir(s);
	return 0;
}

int
store_rename(const struct store *s, const char *from, const char *to,
    char *err, size_t errlen)
{
	char from_path[PATH_MAX], to_path[PATH_MAX];

	if (name_path(s, from, from_path, err, errlen) != 0 ||
	    name_path(s, to, to_path, err, errlen) != 0)
		return -1;
	return rename_file(s, from, from_path, to, to_path, err, errlen);
}

int
store_delete(const struct store *s, const char *name, char *err,
    size_t errlen)
{
	char path[PATH_MAX];

	if (name_path(s, name, path, err, errlen) != 0)
		return -1;
	return delete_file(s, name, path, err, errlen);
}

/*
 * The file name of entry e if e is a file directly in the store (as
 * store_list() makes them), else NULL with a message.
 */
static const char *
entry_file(const struct store *s, const struct store_entry *e, char *err,
    size_t errlen)
{
	const char *slash = strrchr(e->path, '/');
	size_t n = strlen(s->dir);

	if (strcmp(s->dir, "/") == 0)
		n = 0;
	if (slash == NULL || (size_t)(slash - e->path) != n ||
	    strncmp(e->path, s->dir, n) != 0 || slash[1] == '\0') {
		set_error(err, errlen, "%.64s: not a file of the takes "
		    "directory", e->path);
		return NULL;
	}
	return slash + 1;
}

/* A bundled behaviour is the program's, not the user's to change. */
int
store_entry_writable(const struct store_entry *e, const char *done,
    char *err, size_t errlen)
{
	if (!e->bundled)
		return 0;
	set_error(err, errlen, "%s is bundled, read-only, not %s (Enter "
	    "then s keeps a copy)", e->name, done);
	return -1;
}

int
store_rename_entry(const struct store *s, const struct store_entry *e,
    const char *to, char *err, size_t errlen)
{
	char to_path[PATH_MAX], q[ERRMSG_CLIP_MAX + 4];
	const char *file;

	if (store_entry_writable(e, "renamed", err, errlen) != 0)
		return -1;
	file = entry_file(s, e, err, errlen);
	if (file == NULL || name_path(s, to, to_path, err, errlen) != 0)
		return -1;
	return rename_file(s, errmsg_clip(q, sizeof q, file), e->path, to, to_path,
	    err, errlen);
}

int
store_delete_entry(const struct store *s, const struct store_entry *e,
    char *err, size_t errlen)
{
	char q[ERRMSG_CLIP_MAX + 4];
	const char *file;

	if (store_entry_writable(e, "deleted", err, errlen) != 0)
		return -1;
	file = entry_file(s, e, err, errlen);
	if (file == NULL)
		return -1;
	return delete_file(s, errmsg_clip(q, sizeof q, file), e->path, err, errlen);
}
