/* SPDX-License-Identifier: ISC */
/*
 * safe-output.c - write a path atomically if it is a file, in place if
 * it is anything else (see safe-output.h).
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "safe-output.h"

#include "errmsg.h"

#include <sys/stat.h>
#include <sys/types.h>

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define TEMPS_MAX	4	/* temporary files open at once */
#define LINKS_MAX	40	/* symbolic links followed, as the kernel does */

static const char temp_suffix[] = ".tmp.XXXXXX";

/*
 * The registry the signal handler reads: a slot's path is complete
 * before it is marked used, and changes only with the signals blocked.
 */
static char temps[TEMPS_MAX][PATH_MAX];
static volatile sig_atomic_t temp_used[TEMPS_MAX];

/* The signals that kill by default and that a user or the system sends. */
static const int fatal_signals[] = {
	SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGPIPE, SIGALRM, SIGUSR1,
	SIGUSR2, SIGXCPU, SIGXFSZ, SIGSEGV, SIGBUS, SIGFPE, SIGABRT,
};
#define NFATAL	(sizeof fatal_signals / sizeof fatal_signals[0])


void
safe_output_remove_temps(void)
{
	for (int i = 0; i < TEMPS_MAX; i++) {
		if (temp_used[i])
			(void)unlink(temps[i]);
	}
}

/* Clean up, then die of the signal as if nothing had caught it. */
static void
on_fatal(int sig)
{
	safe_output_remove_temps();
	signal(sig, SIG_DFL);
	raise(sig);
}

/* Catch the fatal signals nobody else handles (once). */
static void
catch_fatal(void)
{
	static int done;
	struct sigaction sa, old;

	if (done)
		return;
	done = 1;
	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_fatal;
	for (size_t i = 0; i < NFATAL; i++) {
		/* A handler of the program's own, or an ignored signal, stays. */
		if (sigaction(fatal_signals[i], NULL, &old) == 0 &&
		    !(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_DFL)
			sigaction(fatal_signals[i], &sa, NULL);
	}
}

/* Block the fatal signals (into *old) while the registry changes. */
static void
block_fatal(sigset_t *old)
{
	sigset_t set;

	sigemptyset(&set);
	for (size_t i = 0; i < NFATAL; i++)
		sigaddset(&set, fatal_signals[i]);
	sigprocmask(SIG_BLOCK, &set, old);
}

/*
 * Create target.tmp.XXXXXX in a registry slot; the descriptor, or -1
 * (errno set).  *slot is where it went.
 */
static int
make_temp(const char *target, char **slot)
{
	size_t n = strlen(target);
	sigset_t old;
	int i, fd, e;

	if (n + sizeof temp_suffix > PATH_MAX) {
		errno = ENAMETOOLONG;
		return -1;
	}
	catch_fatal();
	block_fatal(&old);
	for (i = 0; i < TEMPS_MAX && temp_used[i]; i++)
		;
	if (i == TEMPS_MAX) {
		sigprocmask(SIG_SETMASK, &old, NULL);
		errno = EMFILE;
		return -1;
	}
	memcpy(temps[i], target, n);
	memcpy(temps[i] + n, temp_suffix, sizeof temp_suffix);
	fd = mkstemp(temps[i]);
	e = errno;
	if (fd >= 0) {
		(void)fcntl(fd, F_SETFD, FD_CLOEXEC);
		temp_used[i] = 1;
		*slot = temps[i];
	}
	sigprocmask(SIG_SETMASK, &old, NULL);
	errno = e;
	return fd;
}

/* Take the slot out of the registry, removing the file unless kept. */
static void
drop_temp(char *slot, int remove)
{
	sigset_t old;

	block_fatal(&old);
	if (remove)
		(void)unlink(slot);
	for (int i = 0; i < TEMPS_MAX; i++) {
		if (temps[i] == slot)
			temp_used[i] = 0;
	}
	sigprocmask(SIG_SETMASK, &old, NULL);
}

/* The directory part of path, for messages and fsync; malloc'd. */
static char *
dir_of(const char *path)
{
	const char *slash = strrchr(path, '/');
	char *dir;

	if (slash == NULL)
		return strdup(".");
	if ((dir = strdup(path)) != NULL)
		dir[slash == path ? 1 : slash - path] = '\0';
	return dir;
}

void
safe_output_sync_dir(const char *path)
{
	char *dir = dir_of(path);
	int fd;

	if (dir == NULL)
		return;
	fd = open(dir, O_RDONLY | O_CLOEXEC);
	free(dir);
	if (fd >= 0) {
		(void)fsync(fd);	/* a directory may refuse it */
		close(fd);
	}
}

/*
 * Path with its symbolic links followed (only the last name: a link to
 * a directory on the way does not change which directory holds it); a
 * link to nothing yet gives the name the new file gets.  What is
 * replaced then, the link stays.  malloc'd, or NULL with errno set.
 */
static char *
follow_links(const char *path)
{
	char link[PATH_MAX], *cur, *next, *dir;
	struct stat st;
	ssize_t n;
	int i, e;

	if ((cur = strdup(path)) == NULL)
		return NULL;
	for (i = 0; i < LINKS_MAX; i++) {
		if (lstat(cur, &st) != 0) {
			if (errno == ENOENT)
				return cur;	/* the new file's name */
			break;
		}
		if (!S_ISLNK(st.st_mode))
			return cur;
		n = readlink(cur, link, sizeof link - 1);
		if (n < 0)
			break;
		link[n] = '\0';
		if (link[0] == '/' || (dir = dir_of(cur)) == NULL)
			next = strdup(link);
		else {
			next = malloc(strlen(dir) + 1 + (size_t)n + 1);
			if (next != NULL)
				sprintf(next, "%s/%s", dir, link);
			free(dir);
		}
		free(cur);
		if ((cur = next) == NULL)
			return NULL;
	}
	e = errno;
	free(cur);
	errno = i == LINKS_MAX ? ELOOP : e;
	return NULL;
}

char *
safe_output_follow(const char *path)
{
	return follow_links(path);
}

/*
 * Give the temporary file fd what the file old it replaces has: its
 * owner (only root can give a file away) and its mode, less setuid,
 * setgid and sticky, which a file written anew must not inherit.  A new
 * file (old NULL) gets what open(2) gives.  0 or -1, errno set.
 */
static int
take_mode(int fd, const struct stat *old)
{
	mode_t mode;

	if (old != NULL) {
		if (old->st_uid != geteuid() || old->st_gid != getegid())
			(void)!fchown(fd, old->st_uid, old->st_gid);
		mode = old->st_mode & 0777;
	} else {
		/* mkstemp() makes 0600. */
		mode = umask(0);
		umask(mode);
		mode = 0666 & ~mode;
	}
	return fchmod(fd, mode);
}

int
safe_output_temp(const char *target, const struct stat *old, char **tmp)
{
	int fd, e;

	if ((fd = make_temp(target, tmp)) < 0)
		return -1;
	if (take_mode(fd, old) != 0) {
		e = errno;
		close(fd);
		drop_temp(*tmp, 1);
		errno = e;
		return -1;
	}
	return fd;
}

void
safe_output_temp_done(char *tmp, int remove)
{
	drop_temp(tmp, remove);
}

/* Open the temporary file beside o->target, as the file it replaces. */
static int
open_temp(struct safe_output *o, const struct stat *old, char *err,
    size_t errlen)
{
	char *dir;
	int fd;

	fd = make_temp(o->target, &o->tmp);
	if (fd < 0 && (errno == ENOENT || errno == ENOTDIR)) {
		errmsg_set(err, errlen, o->path, "%s", strerror(errno));
		return -1;
	}
	if (fd < 0) {
		/* A read-only or full directory: say which, it is not path. */
		dir = dir_of(o->target);
		errmsg_set(err, errlen, o->path, "cannot create a temporary "
		    "file in %s: %s", dir != NULL ? dir : "its directory",
		    strerror(errno));
		free(dir);
		return -1;
	}
	if (take_mode(fd, old) != 0 ||
	    (o->f = fdopen(fd, "w")) == NULL) {
		errmsg_set(err, errlen, o->path, "%s", strerror(errno));
		close(fd);
		return -1;
	}
	return 0;
}

/* Release what o holds, removing the temporary file. */
static void
release(struct safe_output *o)
{
	if (o->f != NULL && o->f != stdout)
		fclose(o->f);
	if (o->tmp != NULL)
		drop_temp(o->tmp, 1);
	free(o->path);
	free(o->target);
	memset(o, 0, sizeof *o);
}

int
safe_output_open(struct safe_output *o, const char *path, int flags,
    char *err, size_t errlen)
{
	struct stat st;
	int fd, e;

	memset(o, 0, sizeof *o);
	o->flags = flags;
	if (strcmp(path, "-") == 0) {
		if ((o->path = strdup("<stdout>")) == NULL)
			goto nomem;
		o->f = stdout;
		return 0;
	}
	if ((o->path = strdup(path)) == NULL)
		goto nomem;
	if (stat(path, &st) != 0) {
		e = errno;
		if (e != ENOENT || (o->target = follow_links(path)) == NULL) {
			errmsg_set(err, errlen, path, "%s",
			    strerror(e != ENOENT ? e : errno));
			release(o);
			errno = e;
			return -1;
		}
		if (open_temp(o, NULL, err, errlen) != 0)
			goto fail;
		return 0;
	}
	if (flags & SAFE_OUTPUT_NEW) {
		errmsg_set(err, errlen, path, "already exists");
		release(o);
		errno = EEXIST;
		return -1;
	}
	if (S_ISREG(st.st_mode)) {
		if ((o->target = follow_links(path)) == NULL) {
			errmsg_set(err, errlen, path, "%s", strerror(errno));
			goto fail;
		}
		if (open_temp(o, &st, err, errlen) != 0)
			goto fail;
		return 0;
	}
	/* Not a file: write into it as it is, never create or truncate. */
	fd = open(path, O_WRONLY | O_NOCTTY | O_CLOEXEC);
	if (fd < 0 || (o->f = fdopen(fd, "w")) == NULL) {
		errmsg_set(err, errlen, path, "%s", strerror(errno));
		if (fd >= 0)
			close(fd);
		goto fail;
	}
	return 0;

nomem:
	errmsg_set(err, errlen, path, "%s", strerror(ENOMEM));
fail:
	e = errno;
	release(o);
	errno = e;
	return -1;
}

/* Put the finished temporary file at o->target.  0 or -1, errno set. */
static int
put_in_place(struct safe_output *o)
{
	sigset_t old;
	int rc, e;

	if (!(o->flags & SAFE_OUTPUT_NEW))
		return rename(o->tmp, o->target);
	/* link(2) refuses an existing name: nothing is ever replaced. */
	if (link(o->tmp, o->target) == 0)
		return 0;
	e = errno;
	if (e != EPERM && e != ENOTSUP && e != EOPNOTSUPP && e != ENOSYS &&
	    e != EMLINK)
		return -1;
	/* No hard links here: a check and rename(2), which could race. */
	block_fatal(&old);
	rc = access(o->target, F_OK) == 0 ? (errno = EEXIST, -1) :
	    rename(o->tmp, o->target);
	e = errno;
	sigprocmask(SIG_SETMASK, &old, NULL);
	errno = e;
	return rc;
}

int
safe_output_close(struct safe_output *o, char *err, size_t errlen)
{
	FILE *f = o->f;
	int rc = 0, e = 0;

	o->f = NULL;
	if (fflush(f) != 0 || ferror(f))
		rc = -1;
	/* A pipe or a terminal cannot fsync; only a new file needs it. */
	else if (o->tmp != NULL && fsync(fileno(f)) != 0)
		rc = -1;
	e = errno;
	if (f != stdout && fclose(f) != 0 && rc == 0) {
		rc = -1;
		e = errno;
	}
	if (rc == 0 && o->tmp != NULL) {
		if (put_in_place(o) != 0) {
			rc = -1;
			e = errno;
		} else {
			/* A link leaves the temporary name to remove. */
			drop_temp(o->tmp, (o->flags & SAFE_OUTPUT_NEW) != 0);
			o->tmp = NULL;
			safe_output_sync_dir(o->target);
		}
	}
	if (rc != 0)
		errmsg_set(err, errlen, o->path, "%s", e == EEXIST ?
		    "already exists" : strerror(e));
	release(o);
	errno = e;
	return rc;
}

void
safe_output_discard(struct safe_output *o)
{
	release(o);
}
