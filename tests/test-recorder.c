/* SPDX-License-Identifier: ISC */
/*
 * test-recorder.c - a take written while it is recorded: what is on
 * disk after each second, after a crash, after close, and after a write
 * error.
 *
 * Each test gets its own directory under /tmp.  The file is read with
 * take_read() while the recorder still holds it open, as a program
 * starting after a crash would.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "recorder.h"
#include "testutil.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <setjmp.h>
#include <cmocka.h>

#define HEADER7 "# puppetmaster take v1\n# rate: 40\n# stage: 100 60\n" \
	"# name: rec\n" \
	"t,main_x,main_y,main_dir,reactor_x,reactor_y,reactor_dir,lost\n"

struct fx {
	char dir[64];
	char path[512];
	char other[512];
	char err[1024];
	char want[1024];	/* an expected message */
};

static int
setup(void **state)
{
	struct fx *fx = calloc(1, sizeof *fx);

	if (fx == NULL)
		return -1;
	if (make_temp_dir(fx->dir, sizeof fx->dir, "test-recorder") != 0) {
		free(fx);
		return -1;
	}
	snprintf(fx->path, sizeof fx->path, "%s/rec.take", fx->dir);
	snprintf(fx->other, sizeof fx->other, "%s/other.take", fx->dir);
	*state = fx;
	return 0;
}

static int
teardown(void **state)
{
	struct fx *fx = *state;

	remove_tree(fx->dir);
	free(fx);
	return 0;
}

static off_t
file_size(const char *path)
{
	struct stat st;

	assert_int_equal(stat(path, &st), 0);
	return st.st_size;
}

/*
 * Row i of the test recording.  Values that print exactly at 4 and 5
 * decimals, so what reads back can be compared with ==.
 */
static void
pose_at(size_t i, struct pm_pose *m, struct pm_pose *r)
{
	m->x = 10 + 0.25 * (double)i;
	m->y = 20 - 0.5 * (double)i;
	m->dir = 0.125 * (double)(i % 20);
	r->x = 60 - 0.75 * (double)i;
	r->y = 30 + 0.0625 * (double)i;
	r->dir = -0.03125 * (double)(i % 50);
}

static void
meta_init(struct take *meta, double rate)
{
	take_init(meta);
	meta->rate = rate;
	snprintf(meta->name, sizeof meta->name, "rec");
}

static struct recorder *
start(struct fx *fx, double rate, int with_reactor)
{
	struct recorder *r;
	struct take meta;

	meta_init(&meta, rate);
	if (recorder_open(&r, fx->path, &meta, with_reactor, fx->err,
	    sizeof fx->err) != 0)
		fail_msg("%s", fx->err);
	assert_non_null(r);
	return r;
}

static void
add_rows(struct recorder *r, size_t from, size_t to)
{
	struct pm_pose m, re;
	size_t i;

	for (i = from; i < to; i++) {
		pose_at(i, &m, &re);
		assert_int_equal(recorder_add(r, &m, &re), 0);
	}
}

/* The file reads back as a take of exactly rows 0..n-1. */
static void
reads_back(struct fx *fx, size_t n, int with_reactor)
{
	struct take t;
	struct pm_pose m, re;
	size_t i;

	if (take_read(fx->path, &t, fx->err, sizeof fx->err) != 0)
		fail_msg("%s", fx->err);
	assert_int_equal(t.n, n);
	assert_true(t.rate == 40);
	assert_string_equal(t.name, "rec");
	assert_true(t.t0 == 0);
	if (with_reactor)
		assert_non_null(t.reactor);
	else
		assert_null(t.reactor);
	for (i = 0; i < n; i++) {
		pose_at(i, &m, &re);
		assert_true(t.main[i].x == m.x && t.main[i].y == m.y);
		assert_true(t.main[i].dir == m.dir);
		if (with_reactor) {
			assert_true(t.reactor[i].x == re.x);
			assert_true(t.reactor[i].y == re.y);
			assert_true(t.reactor[i].dir == re.dir);
		}
	}
	take_free(&t);
}

/* The recorded file holds what take_write() writes for got, byte for byte. */
static void
written_as_take(struct fx *fx, const struct take *got)
{
	char *a, *b;

	assert_int_equal(take_write(fx->other, got, fx->err, sizeof fx->err),
	    0);
	a = slurp(fx->path);
	b = slurp(fx->other);
	assert_string_equal(a, b);
	free(a);
	free(b);
}

/* --- what is on disk, and when --- */

static void
header_until_a_second(void **state)
{
	struct fx *fx = *state;
	struct recorder *r = start(fx, 40, 1);
	struct stat st;
	char *text;
	mode_t mask;

	assert_string_equal(recorder_path(r), fx->path);
	assert_null(recorder_error(r));
	assert_int_equal(recorder_rows(r), 0);
	text = slurp(fx->path);
	assert_string_equal(text, HEADER7);
	free(text);
	/* 0644 less the umask. */
	mask = umask(0);
	umask(mask);
	assert_int_equal(stat(fx->path, &st), 0);
	assert_int_equal(st.st_mode & 0777, 0644 & ~mask);

	/* 39 rows: still only the header; the reader says so. */
	add_rows(r, 0, 39);
	assert_int_equal(recorder_rows(r), 39);
	text = slurp(fx->path);
	assert_string_equal(text, HEADER7);
	free(text);
	assert_int_equal(take_read(fx->path, &(struct take){ 0 }, fx->err,
	    sizeof fx->err), -1);
	assert_non_null(strstr(fx->err, "no data rows"));

	/* The 40th: a second's worth, written as a take of 40 rows. */
	add_rows(r, 39, 40);
	reads_back(fx, 40, 1);

	/* Up to 79 more wait; the 80th goes out. */
	add_rows(r, 40, 79);
	reads_back(fx, 40, 1);
	add_rows(r, 79, 80);
	reads_back(fx, 80, 1);

	/* Flush writes the rest at once, and whole rows only. */
	add_rows(r, 80, 83);
	assert_int_equal(recorder_flush(r), 0);
	reads_back(fx, 83, 1);
	assert_int_equal(recorder_flush(r), 0);		/* nothing to do */
	assert_int_equal(recorder_rows(r), 83);
	assert_int_equal(recorder_close(r, NULL, fx->err, sizeof fx->err), 0);
	reads_back(fx, 83, 1);
}

/* A crash (abort() without close) loses at most the last second. */
static void
crash_keeps_whole_seconds(void **state)
{
	struct fx *fx = *state;
	pid_t pid;
	int status;

	fflush(NULL);
	pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		struct recorder *r;
		struct take meta;
		struct pm_pose m, re;
		size_t i;

		/* No core file in the test directory. */
		setrlimit(RLIMIT_CORE, &(struct rlimit){ 0, 0 });
		signal(SIGABRT, SIG_DFL);
		meta_init(&meta, 40);
		if (recorder_open(&r, fx->path, &meta, 1, NULL, 0) != 0)
			_exit(3);
		for (i = 0; i < 95; i++) {
			pose_at(i, &m, &re);
			if (recorder_add(r, &m, &re) != 0)
				_exit(4);
		}
		abort();
	}
	assert_int_equal(waitpid(pid, &status, 0), pid);
	assert_true(WIFSIGNALED(status));
	assert_int_equal(WTERMSIG(status), SIGABRT);
	reads_back(fx, 80, 1);
}

/* Rows whose printed values differ from the doubles: rounding, -0, wrap. */
static void
add_awkward(struct recorder *r, struct take *want, size_t n, uint64_t seed)
{
	size_t i;

	assert_int_equal(take_alloc(want, n, 1), 0);
	for (i = 0; i < n; i++) {
		want->main[i].x = lcg(&seed, -50, 150);
		want->main[i].y = lcg(&seed, -10, 70);
		want->main[i].dir = lcg(&seed, -20, 20);
		want->reactor[i].x = i % 7 == 0 ? -0.00001 : lcg(&seed, 0, 100);
		want->reactor[i].y = i % 11 == 0 ? -0.0 : lcg(&seed, 0, 60);
		want->reactor[i].dir = i % 13 == 0 ? -1e-9 : lcg(&seed, -4, 4);
		assert_int_equal(recorder_add(r, &want->main[i],
		    &want->reactor[i]), 0);
	}
}

static void
assert_same_rows(const struct take *a, const struct take *b)
{
	size_t i;

	assert_int_equal(a->n, b->n);
	assert_true((a->reactor == NULL) == (b->reactor == NULL));
	for (i = 0; i < a->n; i++) {
		assert_memory_equal(&a->main[i], &b->main[i],
		    sizeof a->main[i]);
		if (a->reactor != NULL)
			assert_memory_equal(&a->reactor[i], &b->reactor[i],
			    sizeof a->reactor[i]);
	}
}

/* close hands back what was added; the file is take_write()'s, exactly. */
static void
close_equals_take_write(void **state)
{
	struct fx *fx = *state;
	struct recorder *r = start(fx, 40, 1);
	struct take want, got;
	char *a, *b;

	take_init(&want);
	add_awkward(r, &want, 1234, 7);
	assert_int_equal(recorder_rows(r), 1234);
	memset(&got, 0x5a, sizeof got);
	assert_int_equal(recorder_close(r, &got, fx->err, sizeof fx->err), 0);

	assert_true(got.rate == 40);
	assert_true(got.stage_w == 100 && got.stage_h == 60);
	assert_string_equal(got.name, "rec");
	assert_true(got.t0 == 0);
	assert_null(got.source);
	assert_null(got.mode);
	assert_same_rows(&got, &want);

	assert_int_equal(take_write(fx->other, &got, fx->err, sizeof fx->err),
	    0);
	a = slurp(fx->path);
	b = slurp(fx->other);
	assert_string_equal(a, b);
	assert_int_equal(file_size(fx->path), (off_t)strlen(a));
	assert_non_null(strstr(a, ",0.0000,"));
	assert_null(strstr(a, "-0.0000"));
	assert_null(strstr(a, "-0.00000"));
	free(a);
	free(b);
	take_free(&got);
	take_free(&want);
}

/* A rate that is no whole number: the header keeps every digit. */
static void
odd_rate(void **state)
{
	struct fx *fx = *state;
	struct recorder *r = start(fx, 1000.0 / 30, 1);
	struct take want, got, back;

	take_init(&want);
	add_awkward(r, &want, 32, 3);
	assert_int_equal(take_read(fx->path, &back, fx->err, sizeof fx->err),
	    -1);
	take_free(&want);
	/* 33 rows are less than a second but as close as whole rows get. */
	take_init(&want);
	add_awkward(r, &want, 1, 4);
	if (take_read(fx->path, &back, fx->err, sizeof fx->err) != 0)
		fail_msg("%s", fx->err);
	assert_int_equal(back.n, 33);
	assert_true(back.rate == 1000.0 / 30);
	take_free(&back);
	take_free(&want);

	assert_int_equal(recorder_close(r, &got, fx->err, sizeof fx->err), 0);
	assert_int_equal(got.n, 33);
	written_as_take(fx, &got);
	take_free(&got);
}

/* Without a reactor: an input take, reactor arguments ignored. */
static void
input_take(void **state)
{
	struct fx *fx = *state;
	struct recorder *r = start(fx, 40, 0);
	struct pm_pose m, re;
	struct take got;
	char *a, *b;

	add_rows(r, 0, 45);
	reads_back(fx, 40, 0);
	/* NULL is fine for the reactor of an input. */
	pose_at(45, &m, &re);
	assert_int_equal(recorder_add(r, &m, NULL), 0);
	assert_int_equal(recorder_close(r, &got, fx->err, sizeof fx->err), 0);
	reads_back(fx, 46, 0);
	assert_int_equal(got.n, 46);
	assert_null(got.reactor);
	a = slurp(fx->path);
	assert_non_null(strstr(a, "\nt,main_x,main_y,main_dir\n0.000,"));
	assert_int_equal(take_write(fx->other, &got, fx->err, sizeof fx->err),
	    0);
	b = slurp(fx->other);
	assert_string_equal(a, b);
	free(a);
	free(b);
	take_free(&got);
}

/* Metadata the recorder gets from meta: stage, no name, not t0. */
static void
metadata(void **state)
{
	struct fx *fx = *state;
	struct recorder *r;
	struct take meta, got;
	char *text;

	take_init(&meta);
	meta.rate = 50;
	meta.stage_w = 80.5;
	meta.stage_h = 40;
	meta.t0 = 12.5;
	assert_int_equal(recorder_open(&r, fx->path, &meta, 1, fx->err,
	    sizeof fx->err), 0);
	add_rows(r, 0, 2);
	assert_int_equal(recorder_close(r, &got, fx->err, sizeof fx->err), 0);
	text = slurp(fx->path);
	assert_int_equal(strncmp(text, "# puppetmaster take v1\n# rate: 50\n"
	    "# stage: 80.5 40\nt,main_x,", 60), 0);
	assert_non_null(strstr(text, "\n0.000,10.0000,20.0000,0.00000,"));
	assert_non_null(strstr(text, "\n0.020,10.2500,19.5000,0.12500,"));
	free(text);
	assert_true(got.t0 == 0);
	assert_string_equal(got.name, "");
	assert_true(got.stage_w == 80.5);
	take_free(&got);
}

/* An empty recording closes to an empty take; the file is the header. */
static void
empty_recording(void **state)
{
	struct fx *fx = *state;
	struct recorder *r = start(fx, 40, 1);
	struct take got;
	char *text;

	assert_int_equal(recorder_close(r, &got, fx->err, sizeof fx->err), 0);
	assert_int_equal(got.n, 0);
	/* Still a behaviour: take_write() gives the same header. */
	assert_non_null(got.reactor);
	assert_int_equal(take_write(fx->other, &got, fx->err, sizeof fx->err),
	    0);
	take_free(&got);
	text = slurp(fx->path);
	assert_string_equal(text, HEADER7);
	free(text);
	text = slurp(fx->other);
	assert_string_equal(text, HEADER7);
	free(text);
}

/* --- refusals --- */

static void
discard_removes(void **state)
{
	struct fx *fx = *state;
	struct recorder *r = start(fx, 40, 1);

	add_rows(r, 0, 100);
	assert_int_equal(access(fx->path, F_OK), 0);
	recorder_discard(r);
	assert_int_equal(access(fx->path, F_OK), -1);
	assert_int_equal(errno, ENOENT);
	recorder_discard(NULL);		/* fine */

	/* Discarding before anything was added. */
	r = start(fx, 40, 0);
	recorder_discard(r);
	assert_int_equal(access(fx->path, F_OK), -1);
}

static void
open_existing_fails(void **state)
{
	struct fx *fx = *state;
	struct recorder *r = (struct recorder *)fx;
	struct take meta;
	FILE *f;
	char *text;

	f = fopen(fx->path, "w");
	assert_non_null(f);
	fputs("precious\n", f);
	fclose(f);
	meta_init(&meta, 40);
	assert_int_equal(recorder_open(&r, fx->path, &meta, 1, fx->err,
	    sizeof fx->err), -1);
	assert_null(r);
	snprintf(fx->want, sizeof fx->want, "%s: %s", fx->path,
	    strerror(EEXIST));
	assert_string_equal(fx->err, fx->want);
	text = slurp(fx->path);
	assert_string_equal(text, "precious\n");
	free(text);

	/* A directory that is not there. */
	snprintf(fx->other, sizeof fx->other, "%s/no/such.take", fx->dir);
	assert_int_equal(recorder_open(&r, fx->other, &meta, 1, fx->err,
	    sizeof fx->err), -1);
	assert_non_null(strstr(fx->err, strerror(ENOENT)));
}

static void
bad_metadata(void **state)
{
	struct fx *fx = *state;
	struct recorder *r;
	struct take meta;

	meta_init(&meta, 0.5);
	assert_int_equal(recorder_open(&r, fx->path, &meta, 1, fx->err,
	    sizeof fx->err), -1);
	assert_null(r);
	snprintf(fx->want, sizeof fx->want, "%s: not recorded: rate is out "
	    "of range", fx->path);
	assert_string_equal(fx->err, fx->want);
	assert_int_equal(access(fx->path, F_OK), -1);

	meta_init(&meta, 40);
	meta.stage_h = NAN;
	assert_int_equal(recorder_open(&r, fx->path, &meta, 1, fx->err,
	    sizeof fx->err), -1);
	assert_non_null(strstr(fx->err, "stage is out of range"));

	/* A newline in the name would end the comment early. */
	meta_init(&meta, 40);
	snprintf(meta.name, sizeof meta.name, "two\nlines");
	assert_int_equal(recorder_open(&r, fx->path, &meta, 1, fx->err,
	    sizeof fx->err), -1);
	assert_non_null(strstr(fx->err, "name contains a control character"));
	assert_int_equal(access(fx->path, F_OK), -1);
}

/*
 * A pose that would not read back is refused, and the recording stops
 * there with the rows before it on disk: a row left out would put every
 * later one a tick early.
 */
static void
non_finite_stops(void **state)
{
	struct fx *fx = *state;
	struct recorder *r = start(fx, 40, 1);
	struct pm_pose m, re;
	struct take got;

	/* A missing argument is the caller's mistake: nothing stops. */
	pose_at(0, &m, &re);
	assert_int_equal(recorder_add(r, &m, NULL), -1);
	assert_int_equal(errno, EINVAL);
	assert_null(recorder_error(r));
	add_rows(r, 0, 5);
	pose_at(5, &m, &re);
	m.x = NAN;
	errno = 0;
	assert_int_equal(recorder_add(r, &m, &re), -1);
	assert_int_equal(errno, EINVAL);
	snprintf(fx->want, sizeof fx->want, "%s: row 6: a pose is not a "
	    "finite number: recording stopped after 5 rows", fx->path);
	assert_non_null(recorder_error(r));
	assert_string_equal(recorder_error(r), fx->want);
	reads_back(fx, 5, 1);
	/* Nothing after it, good or not. */
	pose_at(5, &m, &re);
	assert_int_equal(recorder_add(r, &m, &re), -1);
	assert_int_equal(errno, ECANCELED);
	assert_int_equal(recorder_rows(r), 5);
	assert_int_equal(recorder_written(r), 5);
	assert_int_equal(recorder_close(r, &got, fx->err, sizeof fx->err), -1);
	assert_string_equal(fx->err, fx->want);
	assert_int_equal(got.n, 5);
	reads_back(fx, 5, 1);
	take_free(&got);
}

/* Lower the file size limit to bytes (or skip); the old one in *old. */
static void
limit_size(struct rlimit *old, rlim_t bytes)
{
	struct rlimit lim;

	assert_int_equal(getrlimit(RLIMIT_FSIZE, old), 0);
	if (old->rlim_cur != RLIM_INFINITY && old->rlim_cur < bytes + 100000)
		skip();
	lim = *old;
	lim.rlim_cur = bytes;
	assert_int_equal(setrlimit(RLIMIT_FSIZE, &lim), 0);
}

/*
 * A write that fails (here the file size limit, part-way through a
 * row) cuts the file back to its last whole row and stops the
 * recording, with one error; the file reads as a take of those rows.
 */
static void
write_error_stops(void **state)
{
	struct fx *fx = *state;
	struct recorder *r = start(fx, 40, 1);
	struct take got;
	struct pm_pose m, re;
	struct rlimit old;
	void (*oldsig)(int);
	off_t header;
	char *text;
	int rc;

	header = file_size(fx->path);
	oldsig = signal(SIGXFSZ, SIG_IGN);
	limit_size(&old, (rlim_t)header + 100);		/* mid-row */
	add_rows(r, 0, 39);
	pose_at(39, &m, &re);
	rc = recorder_add(r, &m, &re);
	assert_int_equal(rc, -1);
	assert_int_equal(setrlimit(RLIMIT_FSIZE, &old), 0);
	signal(SIGXFSZ, oldsig);
	snprintf(fx->want, sizeof fx->want, "%s: %s: recording stopped "
	    "after 1 rows", fx->path, strerror(EFBIG));
	assert_non_null(recorder_error(r));
	assert_string_equal(recorder_error(r), fx->want);
	/* The 100 bytes held one row and part of the next: cut there. */
	text = slurp(fx->path);
	assert_int_equal(strlen(text), file_size(fx->path));
	assert_true(file_size(fx->path) < header + 100);
	assert_int_equal(text[strlen(text) - 1], '\n');
	free(text);
	reads_back(fx, 1, 1);
	assert_int_equal(recorder_written(r), 1);

	/* Room again, but the recording stays stopped. */
	assert_int_equal(recorder_add(r, &m, &re), -1);
	assert_int_equal(recorder_flush(r), -1);
	assert_int_equal(recorder_rows(r), 40);
	reads_back(fx, 1, 1);
	assert_int_equal(recorder_close(r, &got, fx->err, sizeof fx->err), -1);
	assert_string_equal(fx->err, fx->want);
	/* The take handed back has every row, for a save elsewhere. */
	assert_int_equal(got.n, 40);
	take_free(&got);
	reads_back(fx, 1, 1);
}

/* Close fails if the last rows cannot be written, but gives the take. */
static void
close_error_keeps_take(void **state)
{
	struct fx *fx = *state;
	struct recorder *r = start(fx, 40, 1);
	struct take got;
	struct rlimit old;
	void (*oldsig)(int);
	off_t header;
	int rc;

	header = file_size(fx->path);
	add_rows(r, 0, 10);
	oldsig = signal(SIGXFSZ, SIG_IGN);
	limit_size(&old, (rlim_t)header);
	rc = recorder_close(r, &got, fx->err, sizeof fx->err);
	assert_int_equal(setrlimit(RLIMIT_FSIZE, &old), 0);
	signal(SIGXFSZ, oldsig);
	assert_int_equal(rc, -1);
	snprintf(fx->want, sizeof fx->want, "%s: %s: recording stopped "
	    "after 0 rows", fx->path, strerror(EFBIG));
	assert_string_equal(fx->err, fx->want);
	assert_int_equal(got.n, 10);
	assert_non_null(got.reactor);
	assert_int_equal(file_size(fx->path), header);
	take_free(&got);
}

/* --- replacing a file --- */

/* Write text to path with mode. */
static void
put_file(const char *path, const char *text, mode_t mode)
{
	FILE *f = fopen(path, "w");

	assert_non_null(f);
	fputs(text, f);
	assert_int_equal(fclose(f), 0);
	assert_int_equal(chmod(path, mode), 0);
}

/* How many files the test's folder holds (a temporary file too). */
static int
files_in(struct fx *fx)
{
	struct dirent *e;
	DIR *d = opendir(fx->dir);
	int n = 0;

	assert_non_null(d);
	while ((e = readdir(d)) != NULL)
		n += e->d_name[0] != '.';
	closedir(d);
	return n;
}

/* The file put_file() wrote is still there, alone in its folder. */
static void
still_precious(struct fx *fx, int others)
{
	char *text = slurp(fx->path);

	assert_string_equal(text, "precious\n");
	free(text);
	assert_int_equal(files_in(fx), 1 + others);
}

static struct recorder *
start_replacing(struct fx *fx)
{
	struct recorder *r;
	struct take meta;

	meta_init(&meta, 40);
	if (recorder_open(&r, fx->path, &meta, RECORDER_REACTOR |
	    RECORDER_REPLACE, fx->err, sizeof fx->err) != 0)
		fail_msg("%s", fx->err);
	return r;
}

/*
 * An existing file is left as it was until the first rows are written,
 * then replaced whole, with its mode less setuid and setgid.
 */
static void
replace_at_first_rows(void **state)
{
	struct fx *fx = *state;
	struct recorder *r;
	struct stat st;

	put_file(fx->path, "precious\n", 06750);
	r = start_replacing(fx);
	add_rows(r, 0, 39);
	still_precious(fx, 1);		/* and the temporary file */
	add_rows(r, 39, 40);
	reads_back(fx, 40, 1);
	assert_int_equal(files_in(fx), 1);
	assert_int_equal(stat(fx->path, &st), 0);
	assert_int_equal(st.st_mode & 07777, 0750);
	add_rows(r, 40, 45);
	assert_int_equal(recorder_close(r, NULL, fx->err, sizeof fx->err), 0);
	reads_back(fx, 45, 1);
	assert_int_equal(files_in(fx), 1);
}

/* Nothing recorded: the file is untouched, discarded or closed. */
static void
replace_nothing_keeps_file(void **state)
{
	struct fx *fx = *state;
	struct recorder *r;
	struct stat st;

	put_file(fx->path, "precious\n", 0640);
	r = start_replacing(fx);
	add_rows(r, 0, 10);
	recorder_discard(r);
	still_precious(fx, 0);

	r = start_replacing(fx);
	assert_int_equal(recorder_close(r, NULL, fx->err, sizeof fx->err), 0);
	still_precious(fx, 0);
	assert_int_equal(stat(fx->path, &st), 0);
	assert_int_equal(st.st_mode & 07777, 0640);
	assert_int_equal(files_in(fx), 1);
}

/* A link to nothing is not followed to make a file, replacing or not. */
static void
dangling_link_refused(void **state)
{
	struct fx *fx = *state;
	struct recorder *r;
	struct take meta;

	assert_int_equal(symlink(fx->other, fx->path), 0);
	meta_init(&meta, 40);
	assert_int_equal(recorder_open(&r, fx->path, &meta, RECORDER_REACTOR |
	    RECORDER_REPLACE, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s: a symbolic link to nothing: "
	    "not followed", fx->path);
	assert_string_equal(fx->err, fx->want);
	assert_int_equal(recorder_open(&r, fx->path, &meta, RECORDER_REACTOR,
	    fx->err, sizeof fx->err), -1);
	assert_int_equal(access(fx->other, F_OK), -1);
}

/* A decimal-comma locale must not reach the file. */
static void
locale_decimal_comma(void **state)
{
	struct fx *fx = *state;
	struct recorder *r;
	char *saved;

	saved = use_comma_locale();	/* or skip: none installed */
	r = start(fx, 40, 1);
	add_rows(r, 0, 40);
	assert_int_equal(recorder_close(r, NULL, fx->err, sizeof fx->err), 0);
	restore_locale(saved);
	reads_back(fx, 40, 1);
}

#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)

int
main(void)
{
	const struct CMUnitTest tests[] = {
		T(header_until_a_second),
		T(crash_keeps_whole_seconds),
		T(close_equals_take_write),
		T(odd_rate),
		T(input_take),
		T(metadata),
		T(empty_recording),
		T(discard_removes),
		T(open_existing_fails),
		T(bad_metadata),
		T(non_finite_stops),
		T(write_error_stops),
		T(close_error_keeps_take),
		T(replace_at_first_rows),
		T(replace_nothing_keeps_file),
		T(dangling_link_refused),
		T(locale_decimal_comma),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
