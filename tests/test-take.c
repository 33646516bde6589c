/* SPDX-License-Identifier: ISC */
/*
 * test-take.c - take files: every error message, round trips, and the
 * atomic write (puppetmaster-take(5)).
 *
 * Each test gets its own directory under /tmp; inputs are written there
 * and read back through take_read(), so messages name a real path.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "take.h"
#include "testutil.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>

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

#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

#define PI 3.14159265358979323846

#define HEAD7 "t,main_x,main_y,main_dir,reactor_x,reactor_y,reactor_dir\n"
#define HEAD4 "t,main_x,main_y,main_dir\n"
#define ROW0 "0.000,50.0000,30.0000,0.00000,60.0000,30.0000,3.14159\n"
#define ROW1 "0.025,50.5000,30.0000,0.00000,59.5000,30.1000,3.10000\n"
#define ROW2 "0.050,51.0000,30.0000,0.00000,59.0000,30.2000,3.00000\n"

struct fx {
	char dir[64];
	char path[512];
	char err[1024];
	char want[1024];
};

static int
setup(void **state)
{
	struct fx *fx = calloc(1, sizeof *fx);

	if (fx == NULL)
		return -1;
	if (make_temp_dir(fx->dir, sizeof fx->dir, "test-take") != 0) {
		free(fx);
		return -1;
	}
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

static const char *
path_of(struct fx *fx, const char *name)
{
	snprintf(fx->path, sizeof fx->path, "%s/%s", fx->dir, name);
	return fx->path;
}

static int
read_data(struct fx *fx, const char *data, size_t len, struct take *t)
{
	path_of(fx, "in.take");
	write_file(fx->path, data, len);
	/* Garbage in *t: take_read() must not look at it. */
	memset(t, 0x5a, sizeof *t);
	return take_read(fx->path, t, fx->err, sizeof fx->err);
}

static void
assert_empty(const struct take *t)
{
	assert_int_equal(t->n, 0);
	assert_null(t->main);
	assert_null(t->reactor);
	assert_null(t->source);
	assert_null(t->mode);
	assert_true(t->rate == 40);
	assert_true(t->stage_w == 100 && t->stage_h == 60);
	assert_true(t->t0 == 0);
	assert_string_equal(t->name, "");
}

/* Reading data fails with exactly "PATH" followed by the formatted rest. */
static void PRINTF_LIKE(4, 5)
fails_with(struct fx *fx, const char *data, size_t len, const char *fmt, ...)
{
	struct take t;
	va_list ap;
	int n;

	assert_int_equal(read_data(fx, data, len, &t), -1);
	assert_empty(&t);
	n = snprintf(fx->want, sizeof fx->want, "%s", fx->path);
	va_start(ap, fmt);
	vsnprintf(fx->want + n, sizeof fx->want - (size_t)n, fmt, ap);
	va_end(ap);
	assert_string_equal(fx->err, fx->want);
	assert_null(strchr(fx->err, '\n'));
}

#define FAILS(fx, data, ...) fails_with(fx, data, strlen(data), __VA_ARGS__)

static void
reads_ok(struct fx *fx, const char *data, struct take *t)
{
	int rc = read_data(fx, data, strlen(data), t);

	if (rc != 0)
		fail_msg("%s", fx->err);
}

static void
assert_near(double a, double b, double tol)
{
	if (!(fabs(a - b) <= tol))
		fail_msg("%.9g and %.9g differ by more than %g", a, b, tol);
}

/* --- reading good takes --- */

static void
read_example(void **state)
{
	struct fx *fx = *state;
	struct take t;

	reads_ok(fx, "# puppetmaster take v1\n# rate: 40\n# stage: 100 60\n"
	    "# name: stalker\n" HEAD7 ROW0 ROW1 ROW2, &t);
	assert_int_equal(t.n, 3);
	assert_true(t.rate == 40);
	assert_true(t.stage_w == 100 && t.stage_h == 60);
	assert_string_equal(t.name, "stalker");
	assert_true(t.t0 == 0);
	assert_non_null(t.reactor);
	assert_null(t.source);
	assert_null(t.mode);
	assert_true(t.main[0].x == 50 && t.main[0].y == 30);
	assert_true(t.main[0].dir == 0);
	assert_true(t.reactor[0].x == 60 && t.reactor[0].y == 30);
	assert_true(t.reactor[0].dir == 3.14159);
	assert_true(t.main[2].x == 51);
	assert_true(t.reactor[1].y == 30.1);
	assert_true(t.reactor[2].dir == 3.0);
	take_free(&t);
	assert_empty(&t);
}

static void
read_defaults_and_input(void **state)
{
	struct fx *fx = *state;
	struct take t;

	reads_ok(fx, HEAD4 "1.500,1,2,3\n1.525,4,5,6\n", &t);
	assert_int_equal(t.n, 2);
	assert_true(t.rate == 40);
	assert_true(t.stage_w == 100 && t.stage_h == 60);
	assert_string_equal(t.name, "");
	assert_true(t.t0 == 1.5);
	assert_null(t.reactor);
	assert_true(t.main[1].x == 4 && t.main[1].y == 5);
	assert_true(t.main[1].dir == 6);
	take_free(&t);
}

static void
read_metadata(void **state)
{
	struct fx *fx = *state;
	struct take t;

	/* Blanks around keys and values, unknown keys, a later key wins. */
	reads_ok(fx, "#puppetmaster take v1 (written by hand)\n"
	    "# rate: 10\n#rate:30\n"
	    "  #  stage :\t80 \t 40  \n"
	    "# name:   a sneaky cat  \n"
	    "# Note: this key is unknown\n# colour: red\n"
	    "# puppetmaster take files are nice\n"
	    HEAD4
	    "# rate: 100\n"		/* before the first row: counts */
	    "0,0,0,0\n0.010,0,0,0\n"
	    "# rate: 5\n# stage: nonsense\n"	/* after: plain comments */
	    "0.020,0,0,0\n", &t);
	assert_true(t.rate == 100);
	assert_true(t.stage_w == 80 && t.stage_h == 40);
	assert_string_equal(t.name, "a sneaky cat");
	assert_int_equal(t.n, 3);
	take_free(&t);
}

static void
read_name_limits(void **state)
{
	struct fx *fx = *state;
	struct take t;
	char buf[512], name[TAKE_NAME_MAX];

	memset(name, 'n', TAKE_NAME_MAX - 1);
	name[TAKE_NAME_MAX - 1] = '\0';
	snprintf(buf, sizeof buf, "# name: %s\n" HEAD4 "0,0,0,0\n", name);
	reads_ok(fx, buf, &t);
	assert_string_equal(t.name, name);
	take_free(&t);

	/* UTF-8 is text. */
	reads_ok(fx, "# name: caf\xc3\xa9\n" HEAD4 "0,0,0,0\n", &t);
	assert_string_equal(t.name, "caf\xc3\xa9");
	take_free(&t);
}

static void
read_comments_blank_lines(void **state)
{
	struct fx *fx = *state;
	struct take t;

	reads_ok(fx, "\n# first\n\n" HEAD7 "# between header and rows\n"
	    ROW0 "# a comment\n\n   \n\t# indented comment\n" ROW1
	    "#\n" ROW2 "# trailing\n\n", &t);
	assert_int_equal(t.n, 3);
	assert_true(t.main[2].x == 51);
	take_free(&t);
}

static void
read_crlf_and_no_final_newline(void **state)
{
	struct fx *fx = *state;
	struct take t;

	reads_ok(fx, "# name: dos\r\n# stage: 10 20\r\n"
	    "t,main_x,main_y,main_dir\r\n0,1,2,3\r\n0.025,4,5,6\r\n", &t);
	assert_int_equal(t.n, 2);
	assert_string_equal(t.name, "dos");
	assert_true(t.stage_h == 20);
	assert_true(t.main[1].dir == 6);
	take_free(&t);

	reads_ok(fx, HEAD4 "0,1,2,3\n0.025,4,5,6", &t);
	assert_int_equal(t.n, 2);
	assert_true(t.main[1].dir == 6);
	take_free(&t);

	reads_ok(fx, HEAD4 "0,1,2,3\r\n0.025,4,5,6\r", &t);
	assert_int_equal(t.n, 2);
	assert_true(t.main[1].dir == 6);
	take_free(&t);
}

static void
read_bom(void **state)
{
	struct fx *fx = *state;
	struct take t;

	reads_ok(fx, "\xef\xbb\xbf" HEAD4 "0,1,2,3\n", &t);
	assert_int_equal(t.n, 1);
	take_free(&t);
}

static void
read_column_order_and_unknowns(void **state)
{
	struct fx *fx = *state;
	struct take t;

	reads_ok(fx, "reactor_dir, mode ,main_x,source,reactor_y,t,,"
	    "main_dir,reactor_x,main_y,Extra\n"
	    "1.5,start,10,-1,20,7.000,,0.5,30,40,x\n"
	    " 1.25 , coherence , 11 , 3 , 21 , 7.025 , , -0.25 , 31 , 41 , y\n",
	    &t);
	assert_int_equal(t.n, 2);
	assert_true(t.t0 == 7);
	assert_non_null(t.reactor);
	assert_null(t.source);
	assert_null(t.mode);
	assert_true(t.main[0].x == 10 && t.main[0].y == 40);
	assert_true(t.main[0].dir == 0.5);
	assert_true(t.reactor[0].x == 30 && t.reactor[0].y == 20);
	assert_true(t.reactor[0].dir == 1.5);
	assert_true(t.main[1].x == 11 && t.main[1].y == 41);
	assert_true(t.main[1].dir == -0.25);
	assert_true(t.reactor[1].x == 31 && t.reactor[1].y == 21);
	assert_true(t.reactor[1].dir == 1.25);
	take_free(&t);
}

static void
read_directions_as_written(void **state)
{
	struct fx *fx = *state;
	struct take t;

	reads_ok(fx, HEAD4 "0,0,0,12.5\n0.025,0,0,-100\n0.05,0,0,1e3\n", &t);
	assert_true(t.main[0].dir == 12.5);
	assert_true(t.main[1].dir == -100);
	assert_true(t.main[2].dir == 1000);
	take_free(&t);
}

static void
read_time_tolerance(void **state)
{
	struct fx *fx = *state;
	struct take t;

	/* 40 Hz: 0.0025 s of slack; equal times are not "backwards". */
	reads_ok(fx, HEAD4 "-2.000,0,0,0\n-1.977,0,0,0\n-1.952,0,0,0\n"
	    "-1.927,0,0,0\n", &t);
	assert_true(t.t0 == -2);
	assert_int_equal(t.n, 4);
	take_free(&t);

	/* 1000 Hz: 0.0011 s, so a row rounded to the same ms is fine. */
	reads_ok(fx, "# rate: 1000\n" HEAD4 "0.000,0,0,0\n0.001,0,0,0\n"
	    "0.002,0,0,0\n0.002,0,0,0\n0.005,0,0,0\n", &t);
	assert_int_equal(t.n, 5);
	take_free(&t);

	/* 1 Hz: 0.1 s. */
	reads_ok(fx, "# rate: 1\n" HEAD4 "0,0,0,0\n1.09,0,0,0\n1.91,0,0,0\n",
	    &t);
	assert_int_equal(t.n, 3);
	take_free(&t);

	/* The rate that holds at the first row sets the slack. */
	reads_ok(fx, "# rate: 100\n" HEAD4 "# rate: 1\n0,0,0,0\n1.05,0,0,0\n",
	    &t);
	assert_true(t.rate == 1);
	take_free(&t);
}

static void
read_many_columns(void **state)
{
	struct fx *fx = *state;
	struct take t;
	char *buf = malloc(3 * TAKE_LINE_MAX);
	size_t n = 0;
	int i;

	assert_non_null(buf);
	/* 600 unknown columns before the known ones. */
	for (i = 0; i < 600; i++)
		n += (size_t)sprintf(buf + n, "u%d,", i);
	n += (size_t)sprintf(buf + n, HEAD4);
	for (i = 0; i < 600; i++)
		n += (size_t)sprintf(buf + n, "%d,", i);
	n += (size_t)sprintf(buf + n, "0,1,2,3\n");
	reads_ok(fx, buf, &t);
	assert_int_equal(t.n, 1);
	assert_true(t.main[0].dir == 3);
	take_free(&t);

	/* As many fields as a line can hold: 4000 empty names. */
	memset(buf, ',', 4000);
	n = 4000 + (size_t)sprintf(buf + 4000, HEAD4);
	memset(buf + n, ',', 4000);
	n += 4000;
	sprintf(buf + n, "0,1,2,3\n");
	reads_ok(fx, buf, &t);
	assert_int_equal(t.n, 1);
	assert_true(t.main[0].y == 2);
	take_free(&t);
	free(buf);
}

static void
read_longest_line(void **state)
{
	struct fx *fx = *state;
	struct take t;
	char *buf = malloc(TAKE_LINE_MAX + 64);

	assert_non_null(buf);
	buf[0] = '#';
	memset(buf + 1, 'x', TAKE_LINE_MAX - 1);
	strcpy(buf + TAKE_LINE_MAX, "\r\n" HEAD4 "0,0,0,0\n");
	reads_ok(fx, buf, &t);
	assert_int_equal(t.n, 1);
	take_free(&t);
	free(buf);
}

static void
read_stream_fmemopen(void **state)
{
	static char data[] = HEAD4 "0,1,2,3\n0.025,4,5,6\n0.050,7,8,x\n";
	struct take t;
	char err[256];
	FILE *f;

	(void)state;
	f = fmemopen(data, strlen(data), "r");
	assert_non_null(f);
	assert_int_equal(take_read_stream(f, "mem", &t, err, sizeof err), -1);
	assert_string_equal(err, "mem:4:4: main_dir: 'x' is not a number");
	assert_empty(&t);
	fclose(f);
}

static void
read_stdin(void **state)
{
	struct fx *fx = *state;
	struct take t1, t2;
	int fd, saved, rc1, rc2;
	char err1[256], err2[256];

	path_of(fx, "stdin.take");
	write_file(fx->path, HEAD4 "0,1,2,3\n", strlen(HEAD4 "0,1,2,3\n"));
	saved = dup(0);
	assert_true(saved >= 0);
	fd = open(fx->path, O_RDONLY);
	assert_true(fd >= 0);
	assert_int_equal(dup2(fd, 0), 0);
	close(fd);
	clearerr(stdin);
	rc1 = take_read("-", &t1, err1, sizeof err1);
	/* At end of file now: nothing left to read. */
	clearerr(stdin);
	rc2 = take_read("-", &t2, err2, sizeof err2);
	dup2(saved, 0);
	close(saved);
	clearerr(stdin);
	if (rc1 != 0)
		fail_msg("%s", err1);
	assert_int_equal(t1.n, 1);
	assert_true(t1.main[0].dir == 3);
	take_free(&t1);
	assert_int_equal(rc2, -1);
	assert_empty(&t2);
	assert_string_equal(err2, "<stdin>: empty file, no header row");
}

/* --- errors, one by one --- */

static void
err_cannot_open(void **state)
{
	struct fx *fx = *state;
	struct take t;

	path_of(fx, "absent.take");
	memset(&t, 0x5a, sizeof t);
	assert_int_equal(take_read(fx->path, &t, fx->err, sizeof fx->err), -1);
	assert_empty(&t);
	snprintf(fx->want, sizeof fx->want, "%s: No such file or directory",
	    fx->path);
	assert_string_equal(fx->err, fx->want);

	/* A directory opens but does not read. */
	assert_int_equal(take_read(fx->dir, &t, fx->err, sizeof fx->err), -1);
	assert_empty(&t);
	snprintf(fx->want, sizeof fx->want, "%s: Is a directory", fx->dir);
	assert_string_equal(fx->err, fx->want);
}

static void
err_empty(void **state)
{
	struct fx *fx = *state;

	FAILS(fx, "", ": empty file, no header row");
	FAILS(fx, "\n\n   \n\r\n", ": empty file, no header row");
	FAILS(fx, "# puppetmaster take v1\n# rate: 40\n",
	    ": no header row, only comments");
}

static void
err_no_rows(void **state)
{
	struct fx *fx = *state;

	FAILS(fx, "# name: x\n\n" HEAD7, ":3: no data rows");
	FAILS(fx, HEAD4 "# nothing here\n\n", ":1: no data rows");
}

static void
err_missing_column(void **state)
{
	struct fx *fx = *state;

	FAILS(fx, "t,main_x,main_dir\n0,0,0\n", ":1: missing column 'main_y'");
	FAILS(fx, "# c\nmain_x,main_y,main_dir\n0,0,0\n",
	    ":2: missing column 't'");
	FAILS(fx, "t,main_x,main_y\n0,0,0\n", ":1: missing column 'main_dir'");
	FAILS(fx, "t,main_x,main_y,main_dir,reactor_x,reactor_dir\n"
	    "0,0,0,0,0,0\n", ":1: missing column 'reactor_y' (reactor_x, "
	    "reactor_y and reactor_dir go together)");
	FAILS(fx, "t,main_x,main_y,main_dir,reactor_dir\n0,0,0,0,0\n",
	    ":1: missing column 'reactor_x' (reactor_x, reactor_y and "
	    "reactor_dir go together)");
	FAILS(fx, "t,main_x,main_y,main_dir,reactor_x,reactor_y\n"
	    "0,0,0,0,0,0\n", ":1: missing column 'reactor_dir' (reactor_x, "
	    "reactor_y and reactor_dir go together)");
	/* Data where the header should be. */
	FAILS(fx, "0.000,1,2,3\n0.025,1,2,3\n", ":1: missing column 't' "
	    "(the first line that is not a comment must be the header row)");
	/* Names are exact: no case folding. */
	FAILS(fx, "T,main_x,main_y,main_dir\n0,0,0,0\n",
	    ":1: missing column 't'");
}

static void
err_duplicate_column(void **state)
{
	struct fx *fx = *state;

	FAILS(fx, "t,main_x,main_y,main_x,main_dir\n0,0,0,0,0\n",
	    ":1:4: duplicated column 'main_x' (also column 2)");
	FAILS(fx, "# c\nt,note,main_x,main_y,main_dir, note \n0,0,0,0,0,0\n",
	    ":2:6: duplicated column 'note' (also column 2)");
}

static void
err_field_count(void **state)
{
	struct fx *fx = *state;

	FAILS(fx, HEAD7 ROW0 "0.025,1,2,3,4,5,6,7\n",
	    ":3: 8 fields, header has 7");
	FAILS(fx, HEAD4 "0,1,2\n", ":2: 3 fields, header has 4");
	FAILS(fx, HEAD4 "0\n", ":2: 1 field, header has 4");
	FAILS(fx, HEAD4 "0,1,2,3,\n", ":2: 5 fields, header has 4");
}

/*
 * A recording cut by a full disk: only a short last line without its line
 * end is left out, with a warning; with its LF, or before another row,
 * it is an error as any short line.
 */
static void
read_cut_last_row(void **state)
{
	struct fx *fx = *state;
	struct take t;

	reads_ok(fx, HEAD7 ROW0 ROW1 "0.050,51.0", &t);
	assert_int_equal(t.n, 2);
	assert_true(t.reactor[1].x == 59.5);
	snprintf(fx->want, sizeof fx->want, "%s:4: last row cut short; read "
	    "the 2 whole rows", fx->path);
	assert_string_equal(fx->err, fx->want);
	take_free(&t);

	/* Cut just after a comma: every field but the last one's. */
	reads_ok(fx, HEAD7 ROW0 ROW1 "0.050,51.0,30.0,0.0,59.0,30.2,", &t);
	assert_int_equal(t.n, 2);
	assert_string_equal(fx->err, fx->want);
	take_free(&t);

	/* A whole take leaves no warning behind. */
	strcpy(fx->err, "stale");
	reads_ok(fx, HEAD7 ROW0 ROW1, &t);
	assert_string_equal(fx->err, "");
	take_free(&t);

	FAILS(fx, HEAD7 ROW0 ROW1 "0.050,51.0\n",
	    ":4: 2 fields, header has 7");
	FAILS(fx, HEAD7 ROW0 "0.025,50.5\n" ROW2,
	    ":3: 2 fields, header has 7");
	/* No whole row to keep. */
	FAILS(fx, HEAD7 "0.000,50", ":2: 2 fields, header has 7");
}

/* Positions beyond the largest stage would overflow the engine's floats. */
static void
err_beyond_stage(void **state)
{
	struct fx *fx = *state;
	struct take t;

	reads_ok(fx, HEAD7 "0,1000000,-1000000,1e300,-1e6,1e6,0\n", &t);
	assert_true(t.main[0].x == 1e6 && t.reactor[0].y == 1e6);
	take_free(&t);
	FAILS(fx, HEAD4 "0,1000000.5,0,0\n", ":2:2: main_x: '1000000.5' is "
	    "beyond the stage's limit (at most 1000000 either way)");
	FAILS(fx, HEAD4 "0,1,2,3\n0.025,0,-3.4e38,0\n", ":3:3: main_y: '-3.4e38' "
	    "is beyond the stage's limit (at most 1000000 either way)");
	FAILS(fx, HEAD7 "0,1,2,3,4,5e6,6\n", ":2:6: reactor_y: '5e6' is "
	    "beyond the stage's limit (at most 1000000 either way)");
}

/* A range one parameter sets for another, named at the line. */
static void
err_param_bound(void **state)
{
	struct fx *fx = *state;
	struct take t;

	reads_ok(fx, "# param: balance_kmax 600\n# param: balance_k0 500\n"
	    HEAD4 "0,1,2,3\n", &t);
	assert_int_equal(t.nparam, 2);
	take_free(&t);
	FAILS(fx, "# name: x\n# param: balance_k0 500\n" HEAD4 "0,1,2,3\n",
	    ":2: param balance_k0: '500' is not a number from 0 to 1e+09, "
	    "at most balance_kmax");
	FAILS(fx, "# param: smooth 2\n# param: balance_kmax 0.5\n"
	    "# param: window 20\n" HEAD4 "0,1,2,3\n",
	    ":2: param balance_kmax: leaves balance_k0 at its default 1, "
	    "which is not a number from 0 to 1e+09, at most balance_kmax");
}

/* A FIFO would block the open until a writer came: refused at once. */
static void
err_not_regular(void **state)
{
	struct fx *fx = *state;
	struct take t;

	path_of(fx, "fifo.take");
	assert_int_equal(mkfifo(fx->path, 0600), 0);
	memset(&t, 0x5a, sizeof t);
	assert_int_equal(take_read(fx->path, &t, fx->err, sizeof fx->err), -1);
	assert_empty(&t);
	snprintf(fx->want, sizeof fx->want, "%s: not a regular file",
	    fx->path);
	assert_string_equal(fx->err, fx->want);
}

static void
err_not_a_number(void **state)
{
	struct fx *fx = *state;

	FAILS(fx, HEAD7 ROW0 "0.025,50.0,abc,0,0,0,0\n",
	    ":3:3: main_y: 'abc' is not a number");
	FAILS(fx, HEAD7 "0,1,2,3,4,5,6\n0.025,1,2,3,4,5,6x\n",
	    ":3:7: reactor_dir: '6x' is not a number");
	FAILS(fx, HEAD4 "0,1, ,3\n", ":2:3: main_y: empty field, not a number");
	FAILS(fx, HEAD4 "0,,2,3\n", ":2:2: main_x: empty field, not a number");
	FAILS(fx, HEAD4 "0,1 2,2,3\n", ":2:2: main_x: '1 2' is not a number");
	FAILS(fx, HEAD4 "0x,1,2,3\n", ":2:1: t: '0x' is not a number");
	FAILS(fx, "main_dir,t,main_x,main_y\n1,0,2,3\n0,0.025,1,--3\n",
	    ":3:4: main_y: '--3' is not a number");
	/* A long field is shortened in the message. */
	FAILS(fx, HEAD4 "0,1,2,3333333333333333333333333333333333333333abc\n",
	    ":2:4: main_dir: '33333333333333333333333333333333...' is not "
	    "a number");
	/* A lone CR is no line end; it must not break the message. */
	FAILS(fx, HEAD4 "0,1,2\r,3\n", ":2:3: main_y: '2?' is not a number");
}

static void
err_not_finite(void **state)
{
	struct fx *fx = *state;

	FAILS(fx, HEAD4 "0,nan,2,3\n",
	    ":2:2: main_x: 'nan' is not a finite number");
	FAILS(fx, HEAD4 "0,1,2,-Infinity\n",
	    ":2:4: main_dir: '-Infinity' is not a finite number");
	FAILS(fx, HEAD4 "inf,1,2,3\n", ":2:1: t: 'inf' is not a finite number");
	FAILS(fx, HEAD4 "0,1,1e999,3\n",
	    ":2:3: main_y: '1e999' is not a finite number");
	FAILS(fx, HEAD7 "0,1,2,3,4,NAN,6\n",
	    ":2:6: reactor_y: 'NAN' is not a finite number");
}

static void
err_time_backwards(void **state)
{
	struct fx *fx = *state;

	FAILS(fx, HEAD4 "0.000,0,0,0\n0.025,0,0,0\n0.050,0,0,0\n"
	    "0.025,0,0,0\n",
	    ":5:1: time 0.025 goes backwards (previous row 0.050)");
	/* Even within the tolerance, and in another column. */
	FAILS(fx, "# rate: 1000\nmain_x,main_y,main_dir,t\n0,0,0,0.000\n"
	    "0,0,0,0.0015\n0,0,0,0.0012\n",
	    ":5:4: time 0.0012 goes backwards (previous row 0.0015)");
}

static void
err_time_uneven(void **state)
{
	struct fx *fx = *state;

	FAILS(fx, HEAD4 "0.000,0,0,0\n0.025,0,0,0\n0.100,0,0,0\n",
	    ":4:1: time 0.100 is not 1/40 s after the previous row "
	    "(expected 0.050)");
	FAILS(fx, HEAD4 "0.000,0,0,0\n0.025,0,0,0\n0.025,0,0,0\n",
	    ":4:1: time 0.025 is not 1/40 s after the previous row "
	    "(expected 0.050)");
	FAILS(fx, "# rate: 30\n# c\n" HEAD4 "10,0,0,0\n10.040,0,0,0\n",
	    ":5:1: time 10.040 is not 1/30 s after the previous row "
	    "(expected 10.033)");
	FAILS(fx, "# rate: 1000\n" HEAD4 "0.000,0,0,0\n0.003,0,0,0\n",
	    ":4:1: time 0.003 is not 1/1000 s after the previous row "
	    "(expected 0.001)");
	FAILS(fx, "# rate: 1\n" HEAD4 "0,0,0,0\n1.2,0,0,0\n",
	    ":4:1: time 1.2 is not 1/1 s after the previous row "
	    "(expected 1.000)");
}

static void
err_binary(void **state)
{
	struct fx *fx = *state;
	static const char nul[] = HEAD4 "0,0,0,0\n0.025,0\0,0,0\n";
	static const char png[] = "\x89PNG\r\n\x1a\n\0\0\0\rIHDR";

	fails_with(fx, nul, sizeof nul - 1, ":3: binary data, not a take file");
	fails_with(fx, png, sizeof png - 1, ":2: binary data, not a take file");
	FAILS(fx, "# colour \x1b[31mred\n" HEAD4 "0,0,0,0\n",
	    ":1: binary data, not a take file");
	FAILS(fx, HEAD4 "0,0,0,0\x7f\n", ":2: binary data, not a take file");
	FAILS(fx, HEAD4 "0,0,0,0\n\f\n", ":3: binary data, not a take file");
}

static void
err_version(void **state)
{
	struct fx *fx = *state;
	struct take t;

	FAILS(fx, "# puppetmaster take v2\n" HEAD4 "0,0,0,0\n",
	    ":1: unsupported take version 'v2' (this program reads v1)");
	FAILS(fx, "# hello\n#  puppetmaster take v1.1 beta\n" HEAD4 "0,0,0,0\n",
	    ":2: unsupported take version 'v1.1' (this program reads v1)");
	reads_ok(fx, "# puppetmaster take v1\n" HEAD4 "0,0,0,0\n", &t);
	take_free(&t);
}

static void
err_long_line(void **state)
{
	struct fx *fx = *state;
	char *buf = malloc(2 * 1024 * 1024);
	size_t n;

	assert_non_null(buf);
	n = (size_t)sprintf(buf, HEAD4 "0,0,0,0\n#");
	memset(buf + n, 'x', TAKE_LINE_MAX);		/* one byte too many */
	strcpy(buf + n + TAKE_LINE_MAX, "\n0.025,0,0,0\n");
	FAILS(fx, buf, ":3: line is longer than 4096 bytes");

	/* A megabyte of header, no newline at all. */
	memset(buf, 'a', 2 * 1024 * 1024 - 1);
	buf[2 * 1024 * 1024 - 1] = '\0';
	FAILS(fx, buf, ":1: line is longer than 4096 bytes");
	free(buf);
}

static void
err_rate_stage_name(void **state)
{
	struct fx *fx = *state;
	char buf[512];

	FAILS(fx, "# rate: 0.5\n" HEAD4 "0,0,0,0\n",
	    ":1: rate 0.5 is out of range (1 to 1000 Hz)");
	FAILS(fx, "# c\n# rate: 1e6\n" HEAD4 "0,0,0,0\n",
	    ":2: rate 1e6 is out of range (1 to 1000 Hz)");
	FAILS(fx, "# rate: nan\n" HEAD4 "0,0,0,0\n",
	    ":1: rate nan is out of range (1 to 1000 Hz)");
	FAILS(fx, "# rate: fast\n" HEAD4 "0,0,0,0\n",
	    ":1: rate 'fast' is not a number");
	FAILS(fx, "# rate:\n" HEAD4 "0,0,0,0\n",
	    ":1: rate '' is not a number");
	FAILS(fx, "# stage: 100\n" HEAD4 "0,0,0,0\n",
	    ":1: stage '100' is not two numbers (width height)");
	FAILS(fx, "# stage: 100 60 20\n" HEAD4 "0,0,0,0\n",
	    ":1: stage '100 60 20' is not two numbers (width height)");
	FAILS(fx, "# stage: 100x60\n" HEAD4 "0,0,0,0\n",
	    ":1: stage '100x60' is not two numbers (width height)");
	FAILS(fx, HEAD4 "# stage: 0 60\n0,0,0,0\n",
	    ":2: stage '0 60' is out of range (each side more than 0 and at "
	    "most 1000000)");
	FAILS(fx, "# stage: 100 2e6\n" HEAD4 "0,0,0,0\n",
	    ":1: stage '100 2e6' is out of range (each side more than 0 and "
	    "at most 1000000)");
	FAILS(fx, "# stage: 100 inf\n" HEAD4 "0,0,0,0\n",
	    ":1: stage '100 inf' is out of range (each side more than 0 and "
	    "at most 1000000)");

	memset(buf, 'n', 200);
	snprintf(buf + 200, sizeof buf - 200, "\n" HEAD4 "0,0,0,0\n");
	memcpy(buf, "# name: ", 8);
	FAILS(fx, buf, ":1: name is 192 bytes, longer than 127");
	FAILS(fx, "# name: two\twords\n" HEAD4 "0,0,0,0\n",
	    ":1: name contains a control character");
}

/* A child writes TAKE_ROWS_MAX + 1 rows down a pipe: no huge file. */
static void
err_too_many_rows(void **state)
{
	struct take t;
	char err[256], want[256];
	int fds[2], status;
	pid_t pid;
	FILE *f;

	(void)state;
	assert_int_equal(pipe(fds), 0);
	pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		FILE *w = fdopen(fds[1], "w");
		long i;

		close(fds[0]);
		if (w == NULL)
			_exit(1);
		fputs("# rate: 1000\n" HEAD4, w);
		for (i = 0; i <= TAKE_ROWS_MAX; i++)
			fprintf(w, "%ld.%03ld,0,0,0\n", i / 1000, i % 1000);
		fclose(w);
		_exit(0);
	}
	close(fds[1]);
	f = fdopen(fds[0], "r");
	assert_non_null(f);
	assert_int_equal(take_read_stream(f, "pipe", &t, err, sizeof err), -1);
	fclose(f);
	waitpid(pid, &status, 0);
	assert_empty(&t);
	snprintf(want, sizeof want, "pipe:%ld: more than %ld rows",
	    (long)TAKE_ROWS_MAX + 3, (long)TAKE_ROWS_MAX);
	assert_string_equal(err, want);
}

static void
err_small_buffers(void **state)
{
	struct fx *fx = *state;
	struct take t;
	char err[12];

	/* Truncated, still terminated; no buffer at all is fine too. */
	assert_int_equal(read_data(fx, "", 0, &t), -1);
	assert_int_equal(take_read(fx->path, &t, err, sizeof err), -1);
	assert_int_equal(strlen(err), sizeof err - 1);
	assert_memory_equal(err, fx->path, sizeof err - 1);
	assert_int_equal(take_read(fx->path, &t, NULL, 0), -1);
	assert_empty(&t);
}

/*
 * Random damage to a good take: the reader must never crash, and must
 * either succeed or leave an empty take and one line of message.
 */
static void
fuzz_mutations(void **state)
{
	static const char good[] = "# puppetmaster take v1\n# rate: 40\n"
	    "# stage: 100 60\n# name: fuzz\n" HEAD7 ROW0 ROW1 ROW2;
	char buf[sizeof good + 64], err[256];
	uint64_t seed = 42;
	struct take t;
	size_t len, pos;
	FILE *f;
	int i, k, rc, ok = 0;

	(void)state;
	for (i = 0; i < 3000; i++) {
		memcpy(buf, good, sizeof good - 1);
		len = sizeof good - 1;
		for (k = 0; k < 1 + i % 4; k++) {
			pos = (size_t)lcg(&seed, 0, (double)len);
			switch ((int)lcg(&seed, 0, 4)) {
			case 0:		/* any byte */
				buf[pos] = (char)(unsigned char)lcg(&seed, 0, 256);
				break;
			case 1:		/* a byte of the format */
				buf[pos] = ",\n\r#.-e :"[(int)lcg(&seed, 0, 9)];
				break;
			case 2:		/* delete */
				memmove(buf + pos, buf + pos + 1, len - pos - 1);
				len--;
				break;
			default:	/* cut short */
				len = pos;
				break;
			}
			if (len == 0)
				break;
		}
		f = fmemopen(buf, len > 0 ? len : 1, "r");
		assert_non_null(f);
		memset(&t, 0x5a, sizeof t);
		rc = take_read_stream(f, "fuzz", &t, err, sizeof err);
		fclose(f);
		if (rc == 0) {
			assert_true(t.n > 0 && t.n <= 3);
			assert_non_null(t.main);
			ok++;
			take_free(&t);
		} else {
			assert_int_equal(rc, -1);
			assert_empty(&t);
			assert_int_equal(strncmp(err, "fuzz:", 5), 0);
			assert_null(strchr(err, '\n'));
			assert_true(strlen(err) > 6);
		}
	}
	/* Some mutations are harmless (comments, digits). */
	assert_true(ok > 0 && ok < 3000);
}

/* --- writing --- */

static void
fill(struct take *t, size_t n, int reactor, uint64_t seed)
{
	size_t i;

	assert_int_equal(take_alloc(t, n, reactor), 0);
	for (i = 0; i < n; i++) {
		t->main[i].x = lcg(&seed, -5, t->stage_w + 5);
		t->main[i].y = lcg(&seed, -5, t->stage_h + 5);
		t->main[i].dir = lcg(&seed, -20, 20);
		if (reactor) {
			t->reactor[i].x = lcg(&seed, 0, t->stage_w);
			t->reactor[i].y = lcg(&seed, 0, t->stage_h);
			t->reactor[i].dir = lcg(&seed, -PI, PI);
		}
	}
}

static void
assert_same(const struct take *a, const struct take *b)
{
	size_t i;

	assert_int_equal(a->n, b->n);
	assert_true(a->rate == b->rate);
	assert_true(a->stage_w == b->stage_w && a->stage_h == b->stage_h);
	assert_string_equal(a->name, b->name);
	assert_near(a->t0, b->t0, 0.0005);
	assert_int_equal(a->reactor == NULL, b->reactor == NULL);
	for (i = 0; i < a->n; i++) {
		assert_near(a->main[i].x, b->main[i].x, 0.00005001);
		assert_near(a->main[i].y, b->main[i].y, 0.00005001);
		assert_near(pm_wrap(a->main[i].dir), b->main[i].dir,
		    0.000005001);
		if (a->reactor == NULL)
			continue;
		assert_near(a->reactor[i].x, b->reactor[i].x, 0.00005001);
		assert_near(a->reactor[i].y, b->reactor[i].y, 0.00005001);
		assert_near(pm_wrap(a->reactor[i].dir), b->reactor[i].dir,
		    0.000005001);
	}
}

static void
round_trip_behaviour_with_trace(void **state)
{
	struct fx *fx = *state;
	struct take a, b;
	size_t i;

	take_init(&a);
	a.rate = 30;
	a.stage_w = 80;
	a.stage_h = 40;
	a.t0 = 12.3456;
	snprintf(a.name, sizeof a.name, "shy follower");
	fill(&a, 1000, 1, 1);
	a.source = malloc(a.n * sizeof *a.source);
	a.mode = malloc(a.n * sizeof *a.mode);
	assert_non_null(a.source);
	assert_non_null(a.mode);
	for (i = 0; i < a.n; i++) {
		a.source[i] = i == 0 ? -1 : (long)(i * 7 % 1000);
		a.mode[i] = i == 0 ? PM_MODE_START :
		    i % 3 ? PM_MODE_SITUATION : PM_MODE_COHERENCE;
	}
	path_of(fx, "rt.take");
	assert_int_equal(take_write(fx->path, &a, fx->err, sizeof fx->err), 0);
	/* The trace columns are in the file, and ignored on reading. */
	{
		char *text = slurp(fx->path);

		assert_non_null(strstr(text, "reactor_dir,source,mode\n"
		    "12.346,"));
		assert_non_null(strstr(text, ",-1,start\n12.379,"));
		assert_non_null(strstr(text, ",7,situation\n"));
		assert_non_null(strstr(text, ",21,coherence\n"));
		free(text);
	}
	assert_int_equal(take_read(fx->path, &b, fx->err, sizeof fx->err), 0);
	assert_null(b.source);
	assert_null(b.mode);
	assert_same(&a, &b);
	take_free(&a);
	take_free(&b);
}

static void
round_trip_input(void **state)
{
	struct fx *fx = *state;
	struct take a, b;

	take_init(&a);
	a.rate = 100;
	a.t0 = -3;
	fill(&a, 5000, 0, 2);
	path_of(fx, "in.take");
	assert_int_equal(take_write(fx->path, &a, fx->err, sizeof fx->err), 0);
	assert_int_equal(take_read(fx->path, &b, fx->err, sizeof fx->err), 0);
	assert_null(b.reactor);
	assert_same(&a, &b);
	/* And once more: the second generation is byte-identical. */
	{
		char *one = slurp(fx->path), *two;

		path_of(fx, "in2.take");
		assert_int_equal(take_write(fx->path, &b, fx->err,
		    sizeof fx->err), 0);
		two = slurp(fx->path);
		assert_string_equal(one, two);
		free(one);
		free(two);
	}
	take_free(&a);
	take_free(&b);
}

static void
round_trip_odd_rates(void **state)
{
	struct fx *fx = *state;
	static const double rates[] = { 1, 29.97, 1000.0 / 30, 1000.0 / 7,
	    TAKE_RATE_MAX };
	struct take a, b;
	size_t i;

	for (i = 0; i < sizeof rates / sizeof rates[0]; i++) {
		take_init(&a);
		a.rate = rates[i];
		a.stage_w = 1.0 / 3;
		a.t0 = 0.5;
		fill(&a, 3000, 1, 3 + i);
		path_of(fx, "odd.take");
		assert_int_equal(take_write(fx->path, &a, fx->err,
		    sizeof fx->err), 0);
		if (take_read(fx->path, &b, fx->err, sizeof fx->err) != 0)
			fail_msg("rate %.17g: %s", rates[i], fx->err);
		assert_same(&a, &b);
		take_free(&a);
		take_free(&b);
	}
}

static void
write_exact_bytes(void **state)
{
	static const char want[] =
	    "# puppetmaster take v1\n"
	    "# rate: 40\n"
	    "# stage: 100 60\n"
	    "# name: walk\n"
	    "t,main_x,main_y,main_dir,reactor_x,reactor_y,reactor_dir,"
	    "source,mode\n"
	    "0.000,50.0000,30.0000,0.00000,60.0000,30.0000,-3.14159,-1,start\n"
	    "0.025,0.0000,0.0000,0.00000,1.2346,-2.5000,0.71681,17,situation\n"
	    "0.050,100.0000,60.0000,2.28319,0.0000,0.0000,-3.14159,18,"
	    "coherence\n";
	struct take t;
	char *buf = NULL;
	size_t len = 0;
	long source[3] = { -1, 17, 18 };
	enum pm_mode mode[3] = { PM_MODE_START, PM_MODE_SITUATION,
	    PM_MODE_COHERENCE };
	FILE *f;

	(void)state;
	take_init(&t);
	snprintf(t.name, sizeof t.name, "walk");
	assert_int_equal(take_alloc(&t, 3, 1), 0);
	t.main[0] = (struct pm_pose){ 50, 30, 0 };
	t.reactor[0] = (struct pm_pose){ 60, 30, PI };
	t.main[1] = (struct pm_pose){ -0.0, -0.00001, -1e-7 };
	t.reactor[1] = (struct pm_pose){ 1.23456, -2.5, 7.0 };
	t.main[2] = (struct pm_pose){ 100, 60, -4.0 };
	t.reactor[2] = (struct pm_pose){ 0.00004, -0.0, -PI };
	t.source = source;
	t.mode = mode;
	f = open_memstream(&buf, &len);
	assert_non_null(f);
	assert_int_equal(take_write_stream(f, &t), 0);
	fclose(f);
	assert_string_equal(buf, want);
	free(buf);

	/* No reactor, no trace, no name; odd metadata; -0 time. */
	t.source = NULL;
	t.mode = NULL;
	free(t.reactor);
	t.reactor = NULL;
	t.name[0] = '\0';
	t.rate = 29.97;
	t.stage_w = 80;
	t.stage_h = 40.5;
	t.t0 = -0.0004;
	f = open_memstream(&buf, &len);
	assert_non_null(f);
	assert_int_equal(take_write_stream(f, &t), 0);
	fclose(f);
	assert_string_equal(buf, "# puppetmaster take v1\n# rate: 29.97\n"
	    "# stage: 80 40.5\nt,main_x,main_y,main_dir\n"
	    "0.000,50.0000,30.0000,0.00000\n"
	    "0.033,0.0000,0.0000,0.00000\n"
	    "0.066,100.0000,60.0000,2.28319\n");
	free(buf);
	take_free(&t);
}

static void
write_replaces_atomically(void **state)
{
	struct fx *fx = *state;
	struct take t, back;
	struct stat st;
	char *text, old[8192];
	mode_t mask = umask(022);

	take_init(&t);
	fill(&t, 2, 0, 4);
	path_of(fx, "out.take");
	memset(old, 'o', sizeof old - 1);
	old[sizeof old - 1] = '\n';
	write_file(fx->path, old, sizeof old);
	assert_int_equal(chmod(fx->path, 0600), 0);
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), 0);
	text = slurp(fx->path);
	assert_int_equal(strncmp(text, "# puppetmaster take v1\n", 23), 0);
	assert_null(strchr(text, 'o'));
	free(text);
	/* The file replaced keeps its mode, whatever the umask. */
	assert_int_equal(stat(fx->path, &st), 0);
	assert_int_equal(st.st_mode & 0777, 0600);
	assert_int_equal(entries(fx->dir), 1);	/* no .tmp left */
	assert_int_equal(take_read(fx->path, &back, fx->err, sizeof fx->err),
	    0);
	assert_int_equal(back.n, 2);
	take_free(&back);

	/* A new file, under another umask. */
	umask(077);
	path_of(fx, "new.take");
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), 0);
	assert_int_equal(stat(fx->path, &st), 0);
	assert_int_equal(st.st_mode & 0777, 0600);
	assert_int_equal(entries(fx->dir), 2);
	umask(mask);
	take_free(&t);
}

static void
write_fails_no_directory(void **state)
{
	struct fx *fx = *state;
	struct take t;

	take_init(&t);
	fill(&t, 10, 1, 5);
	path_of(fx, "nowhere/out.take");
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s: No such file or directory",
	    fx->path);
	assert_string_equal(fx->err, fx->want);
	assert_int_equal(entries(fx->dir), 0);
	take_free(&t);
}

static void
write_fails_onto_directory(void **state)
{
	struct fx *fx = *state;
	struct take t;
	char inner[600];

	take_init(&t);
	fill(&t, 10, 1, 6);
	path_of(fx, "dir.take");
	assert_int_equal(mkdir(fx->path, 0755), 0);
	snprintf(inner, sizeof inner, "%s/keep", fx->path);
	write_file(inner, "x", 1);
	path_of(fx, "dir.take");
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s: Is a directory", fx->path);
	assert_string_equal(fx->err, fx->want);
	assert_int_equal(entries(fx->dir), 1);
	assert_int_equal(entries(fx->path), 1);
	take_free(&t);
}

/* A write that fails half way (file size limit) leaves the old file. */
static void
write_fails_midway_keeps_target(void **state)
{
	struct fx *fx = *state;
	struct take t;
	struct rlimit saved, small;
	void (*old_handler)(int);
	char *text;
	int rc;

	take_init(&t);
	fill(&t, 2000, 1, 7);
	path_of(fx, "keep.take");
	write_file(fx->path, "old content\n", 12);
	assert_int_equal(getrlimit(RLIMIT_FSIZE, &saved), 0);
	small = saved;
	small.rlim_cur = 4096;
	old_handler = signal(SIGXFSZ, SIG_IGN);
	assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
	rc = take_write(fx->path, &t, fx->err, sizeof fx->err);
	assert_int_equal(setrlimit(RLIMIT_FSIZE, &saved), 0);
	signal(SIGXFSZ, old_handler);
	assert_int_equal(rc, -1);
	snprintf(fx->want, sizeof fx->want, "%s: File too large", fx->path);
	assert_string_equal(fx->err, fx->want);
	text = slurp(fx->path);
	assert_string_equal(text, "old content\n");
	free(text);
	assert_int_equal(entries(fx->dir), 1);
	take_free(&t);
}

static void
write_refuses_unreadable_take(void **state)
{
	struct fx *fx = *state;
	struct take t;
	char *text;
	FILE *f;

	take_init(&t);
	fill(&t, 5, 1, 8);
	path_of(fx, "keep.take");
	write_file(fx->path, "old\n", 4);

	t.main[1].y = NAN;
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s: not written: row 2: main_y "
	    "is not a finite number", fx->path);
	assert_string_equal(fx->err, fx->want);
	t.main[1].y = 0;

	t.reactor[4].dir = -INFINITY;
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s: not written: row 5: "
	    "reactor_dir is not a finite number", fx->path);
	assert_string_equal(fx->err, fx->want);
	t.reactor[4].dir = 0;

	/* What the reader would refuse as beyond the stage's limit. */
	t.reactor[2].x = -1000001;
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s: not written: row 3: "
	    "reactor_x is beyond the stage's limit", fx->path);
	assert_string_equal(fx->err, fx->want);
	t.reactor[2].x = 0;

	t.rate = 0;
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s: not written: rate 0 is out "
	    "of range (1 to 1000 Hz)", fx->path);
	assert_string_equal(fx->err, fx->want);
	t.rate = 40;

	t.stage_h = -1;
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s: not written: stage 100 -1 is "
	    "out of range (each side more than 0 and at most 1000000)",
	    fx->path);
	assert_string_equal(fx->err, fx->want);
	t.stage_h = 60;

	/* A newline in the name would turn the rest into a header row. */
	snprintf(t.name, sizeof t.name, "two\nlines");
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s: not written: name contains "
	    "a control character", fx->path);
	assert_string_equal(fx->err, fx->want);
	f = fopen("/dev/null", "w");
	assert_non_null(f);
	errno = 0;
	assert_int_equal(take_write_stream(f, &t), -1);
	assert_int_equal(errno, EINVAL);
	fclose(f);
	t.name[0] = '\0';

	t.t0 = INFINITY;
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s: not written: t0 is not a "
	    "finite number", fx->path);
	assert_string_equal(fx->err, fx->want);

	text = slurp(fx->path);
	assert_string_equal(text, "old\n");
	free(text);
	assert_int_equal(entries(fx->dir), 1);
	take_free(&t);
}

static void
write_stream_full_disk(void **state)
{
	struct take t;
	FILE *f = fopen("/dev/full", "w");

	(void)state;
	if (f == NULL)
		skip();
	take_init(&t);
	fill(&t, 10, 1, 9);
	errno = 0;
	assert_int_equal(take_write_stream(f, &t), -1);
	assert_int_equal(errno, ENOSPC);
	fclose(f);
	take_free(&t);
}

static void
write_stdout(void **state)
{
	struct fx *fx = *state;
	struct take t, back;
	int fd, saved, rc;
	char *text;

	take_init(&t);
	fill(&t, 3, 0, 10);
	path_of(fx, "stdout.take");
	fflush(stdout);
	saved = dup(1);
	assert_true(saved >= 0);
	fd = open(fx->path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
	assert_true(fd >= 0);
	dup2(fd, 1);
	close(fd);
	rc = take_write("-", &t, fx->err, sizeof fx->err);
	fflush(stdout);
	dup2(saved, 1);
	close(saved);
	assert_int_equal(rc, 0);
	text = slurp(fx->path);
	assert_int_equal(strncmp(text, "# puppetmaster take v1\n", 23), 0);
	free(text);
	assert_int_equal(take_read(fx->path, &back, fx->err, sizeof fx->err),
	    0);
	assert_same(&t, &back);
	take_free(&back);

	t.rate = 5000;
	assert_int_equal(take_write("-", &t, fx->err, sizeof fx->err), -1);
	assert_string_equal(fx->err, "<stdout>: not written: rate 5000 is out "
	    "of range (1 to 1000 Hz)");
	take_free(&t);
}

/* A decimal-comma locale must not change the file or the reading. */
static void
locale_decimal_comma(void **state)
{
	struct fx *fx = *state;
	struct take t, back;
	char *saved, *text;

	saved = use_comma_locale();	/* or skip: none installed */
	take_init(&t);
	t.rate = 29.97;
	fill(&t, 3, 1, 11);
	path_of(fx, "locale.take");
	assert_int_equal(take_write(fx->path, &t, fx->err, sizeof fx->err), 0);
	assert_int_equal(take_read(fx->path, &back, fx->err, sizeof fx->err),
	    0);
	restore_locale(saved);
	text = slurp(fx->path);
	assert_non_null(strstr(text, "# rate: 29.97\n"));
	free(text);
	assert_same(&t, &back);
	take_free(&t);
	take_free(&back);
}

/* --- the small API --- */

static void
init_alloc_free(void **state)
{
	struct take t;

	(void)state;
	take_init(&t);
	assert_empty(&t);
	t.rate = 50;
	snprintf(t.name, sizeof t.name, "kept");
	assert_int_equal(take_alloc(&t, 4, 0), 0);
	assert_int_equal(t.n, 4);
	assert_non_null(t.main);
	assert_null(t.reactor);
	assert_true(t.main[3].x == 0 && t.main[3].dir == 0);
	assert_true(t.rate == 50);
	assert_string_equal(t.name, "kept");
	/* Again, with a reactor: the old rows go, no leak. */
	assert_int_equal(take_alloc(&t, 6, 1), 0);
	assert_int_equal(t.n, 6);
	assert_non_null(t.reactor);
	assert_true(t.reactor[5].y == 0);
	take_free(&t);
	assert_empty(&t);
	take_free(&t);		/* twice is fine */
	assert_int_equal(take_alloc(&t, 0, 1), 0);
	assert_int_equal(t.n, 0);
	take_free(&t);
	assert_int_equal(take_alloc(&t, SIZE_MAX / 2, 0), -1);
	assert_int_equal(errno, ENOMEM);
	assert_empty(&t);
}

static void
mode_names(void **state)
{
	(void)state;
	assert_string_equal(take_mode_name(PM_MODE_START), "start");
	assert_string_equal(take_mode_name(PM_MODE_SITUATION), "situation");
	assert_string_equal(take_mode_name(PM_MODE_COHERENCE), "coherence");
	assert_string_equal(take_mode_name((enum pm_mode)99), "unknown");
}

#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)

int
main(void)
{
	const struct CMUnitTest tests[] = {
		T(read_example),
		T(read_defaults_and_input),
		T(read_metadata),
		T(read_name_limits),
		T(read_comments_blank_lines),
		T(read_crlf_and_no_final_newline),
		T(read_bom),
		T(read_column_order_and_unknowns),
		T(read_directions_as_written),
		T(read_time_tolerance),
		T(read_many_columns),
		T(read_longest_line),
		T(read_stream_fmemopen),
		T(read_stdin),
		T(err_cannot_open),
		T(err_empty),
		T(err_no_rows),
		T(err_missing_column),
		T(err_duplicate_column),
		T(err_field_count),
		T(read_cut_last_row),
		T(err_beyond_stage),
		T(err_param_bound),
		T(err_not_regular),
		T(err_not_a_number),
		T(err_not_finite),
		T(err_time_backwards),
		T(err_time_uneven),
		T(err_binary),
		T(err_version),
		T(err_long_line),
		T(err_rate_stage_name),
		T(err_too_many_rows),
		T(err_small_buffers),
		T(fuzz_mutations),
		T(round_trip_behaviour_with_trace),
		T(round_trip_input),
		T(round_trip_odd_rates),
		T(write_exact_bytes),
		T(write_replaces_atomically),
		T(write_fails_no_directory),
		T(write_fails_onto_directory),
		T(write_fails_midway_keeps_target),
		T(write_refuses_unreadable_take),
		T(write_stream_full_disk),
		T(write_stdout),
		T(locale_decimal_comma),
		T(init_alloc_free),
		T(mode_names),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
