/* SPDX-License-Identifier: ISC */
/*
 * take.c - read and write take files (puppetmaster-take(5)).
 *
 * The reader makes one pass over bounded lines: comments and metadata,
 * the header row, then data rows checked one at a time, so that every
 * error can name the line and column at fault.  The writer prints fixed
 * precision in the C locale, so a take is the same file byte for byte on
 * every machine and reads back to the same values.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "take.h"

#include "errmsg.h"
#include "regular-file.h"

#include <sys/stat.h>

#include <errno.h>
#include <fcntl.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#if defined(__GNUC__)
#define TAKE_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define TAKE_PRINTF(f, a)
#endif

#define TAKE_VERSION	"v1"

/* The columns the reader knows, in the order take_write() puts them. */
enum column {
	COL_T,
	COL_MAIN_X,
	COL_MAIN_Y,
	COL_MAIN_DIR,
	COL_REACTOR_X,
	COL_REACTOR_Y,
	COL_REACTOR_DIR,
	COL_LOST,		/* optional */
	NCOLUMNS
};

static const char *const column_names[NCOLUMNS] = {
	"t", "main_x", "main_y", "main_dir",
	"reactor_x", "reactor_y", "reactor_dir", "lost",
};

struct reader {
	FILE *f;
	const char *path;
	char *err;
	size_t errlen;
	long lineno;		/* of the line in line[] */
	int cut;		/* line[] ended at the end, without LF */

	/* The longest line, a CR before its LF and the NUL. */
	char line[TAKE_LINE_MAX + 2];

	size_t nfields;		/* in the header row */
	int col[NCOLUMNS];	/* field index of each known column, or -1 */

	/* Known column of each field of the header row, or -1. */
	signed char which[TAKE_LINE_MAX + 1];

	/* The line of each of the take's parameters, as take.param[]. */
	long param_line[TAKE_PARAMS_MAX];
};

/* While reading or writing numbers, LC_NUMERIC is "C" on this thread. */
struct c_numeric {
	locale_t loc, old;
};

static void
c_numeric_enter(struct c_numeric *c)
{
	locale_t base;

	/*
	 * The program may have called setlocale() for the terminal; a
	 * decimal comma must not leak into the file.  Only LC_NUMERIC is
	 * changed so strerror() still speaks the user's language.  Without
	 * memory for a locale object the current one is used.
	 */
	c->loc = c->old = (locale_t)0;
	base = duplocale(uselocale((locale_t)0));
	if (base == (locale_t)0)
		return;
	c->loc = newlocale(LC_NUMERIC_MASK, "C", base);
	if (c->loc == (locale_t)0) {
		freelocale(base);
		return;
	}
	c->old = uselocale(c->loc);
}

static void
c_numeric_leave(struct c_numeric *c)
{
	if (c->loc == (locale_t)0)
		return;
	uselocale(c->old);
	freelocale(c->loc);
}


/* An error at a line and, if col > 0, a 1-based column of the reader. */
static void TAKE_PRINTF(4, 5)
read_error(struct reader *r, long line, long col, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	errmsg_vset(r->err, r->errlen, r->path, line, col, fmt, ap);
	va_end(ap);
}

static int
is_blank(char c)
{
	return c == ' ' || c == '\t';
}

static char *
skip_blanks(char *s)
{
	while (is_blank(*s))
		s++;
	return s;
}

/* Strip blanks at both ends, in place. */
static char *
trim(char *s)
{
	size_t n;

	s = skip_blanks(s);
	n = strlen(s);
	while (n > 0 && is_blank(s[n - 1]))
		n--;
	s[n] = '\0';
	return s;
}

/* The whole of s is a number (strtod); finiteness is the caller's. */
static int
parse_double(const char *s, double *v)
{
	char *end;

	if (*s == '\0' || is_blank(*s))
		return 0;
	*v = strtod(s, &end);
	return end != s && *end == '\0';
}

static size_t
count_fields(const char *s)
{
	size_t n = 1;

	while ((s = strchr(s, ',')) != NULL) {
		n++;
		s++;
	}
	return n;
}

/* Cut the next comma-separated field off *cursor; NULL after the last. */
static char *
next_field(char **cursor)
{
	char *s = *cursor, *comma = strchr(s, ',');

	if (comma != NULL) {
		*comma = '\0';
		*cursor = comma + 1;
	} else
		*cursor = NULL;
	return trim(s);
}

enum { LINE_OK, LINE_EOF, LINE_ERROR };

/*
 * Read one line into r->line without its LF or CRLF.  Never holds more
 * than TAKE_LINE_MAX + 1 bytes, so no input can make it allocate, and it
 * stops at the first byte that no text file has.
 */
static int
read_line(struct reader *r)
{
	size_t len = 0;
	int c, any = 0;

	r->lineno++;
	for (;;) {
		c = getc_unlocked(r->f);
		if (c == EOF) {
			if (ferror(r->f)) {
				read_error(r, 0, 0, "%s",
				    strerror(errno != 0 ? errno : EIO));
				return LINE_ERROR;
			}
			if (!any)
				return LINE_EOF;
			r->cut = 1;	/* a last line without LF */
			break;
		}
		any = 1;
		if (c == '\n')
			break;
		if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
			read_error(r, r->lineno, 0,
			    "binary data, not a take file");
			return LINE_ERROR;
		}
		if (len == TAKE_LINE_MAX + 1) {
			read_error(r, r->lineno, 0,
			    "line is longer than %d bytes", TAKE_LINE_MAX);
			return LINE_ERROR;
		}
		r->line[len++] = (char)c;
	}
	if (len > 0 && r->line[len - 1] == '\r')
		len--;
	if (len > TAKE_LINE_MAX) {
		read_error(r, r->lineno, 0, "line is longer than %d bytes",
		    TAKE_LINE_MAX);
		return LINE_ERROR;
	}
	r->line[len] = '\0';
	return LINE_OK;
}

static int
is_key_char(char c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
	    (c >= '0' && c <= '9') || c == '_' || c == '-';
}

/* The version line; anything else starting with the words is a comment. */
static int
parse_version(struct reader *r, char *s)
{
	char q[ERRMSG_CLIP_MAX + 4];
	char *end;

	s = skip_blanks(s);
	if (s[0] != 'v' || s[1] < '0' || s[1] > '9')
		return 0;
	for (end = s; *end != '\0' && !is_blank(*end); end++)
		continue;
	*end = '\0';
	if (strcmp(s, TAKE_VERSION) != 0) {
		read_error(r, r->lineno, 0, "unsupported take version '%s' "
		    "(this program reads " TAKE_VERSION ")",
		    errmsg_clip(q, sizeof q, s));
		return -1;
	}
	return 0;
}

static int
parse_rate(struct reader *r, struct take *t, const char *val)
{
	char q[ERRMSG_CLIP_MAX + 4];
	double v;

	if (!parse_double(val, &v)) {
		read_error(r, r->lineno, 0, "rate '%s' is not a number",
		    errmsg_clip(q, sizeof q, val));
		return -1;
	}
	if (!(v >= TAKE_RATE_MIN && v <= TAKE_RATE_MAX)) {
		read_error(r, r->lineno, 0,
		    "rate %s is out of range (%g to %g Hz)",
		    errmsg_clip(q, sizeof q, val), TAKE_RATE_MIN, TAKE_RATE_MAX);
		return -1;
	}
	t->rate = v;
	return 0;
}

static int
parse_stage(struct reader *r, struct take *t, char *val)
{
	char q[ERRMSG_CLIP_MAX + 4];
	char *h;
	double w, hh;

	errmsg_clip(q, sizeof q, val);
	for (h = val; *h != '\0' && !is_blank(*h); h++)
		continue;
	if (*h == '\0') {
		read_error(r, r->lineno, 0,
		    "stage '%s' is not two numbers (width height)", q);
		return -1;
	}
	*h++ = '\0';
	h = skip_blanks(h);
	if (!parse_double(val, &w) || !parse_double(h, &hh)) {
		read_error(r, r->lineno, 0,
		    "stage '%s' is not two numbers (width height)", q);
		return -1;
	}
	if (!(w > 0 && w <= TAKE_STAGE_MAX && hh > 0 &&
	    hh <= TAKE_STAGE_MAX)) {
		read_error(r, r->lineno, 0, "stage '%s' is out of range "
		    "(each side more than 0 and at most %.0f)", q,
		    TAKE_STAGE_MAX);
		return -1;
	}
	t->stage_w = w;
	t->stage_h = hh;
	return 0;
}

static int
parse_name(struct reader *r, struct take *t, const char *val)
{
	size_t n = strlen(val);

	if (n > TAKE_NAME_MAX - 1) {
		read_error(r, r->lineno, 0,
		    "name is %zu bytes, longer than %d", n, TAKE_NAME_MAX - 1);
		return -1;
	}
	/* Tabs and lone CRs pass the binary check but not into a name. */
	if (strpbrk(val, "\t\r") != NULL) {
		read_error(r, r->lineno, 0, "name contains a control character");
		return -1;
	}
	memcpy(t->name, val, n + 1);
	return 0;
}

/* "param: NAME VALUE": an engine parameter of the behaviour. */
static int
parse_param(struct reader *r, struct take *t, char *val)
{
	char q[ERRMSG_CLIP_MAX + 4];
	const struct pm_param_info *info;
	char *v;
	double x;

	for (v = val; *v != '\0' && !is_blank(*v); v++)
		continue;
	if (*v != '\0')
		*v++ = '\0';
	v = skip_blanks(v);
	if ((info = pm_param_find(val)) == NULL) {
		read_error(r, r->lineno, 0, "unknown engine parameter '%s'",
		    errmsg_clip(q, sizeof q, val));
		return -1;
	}
	if (!parse_double(v, &x) || take_set_param(t, val, x) != 0) {
		char range[128];

		pm_param_range(info, range, sizeof range);
		read_error(r, r->lineno, 0, "param %s: '%s' is not %s", val,
		    errmsg_clip(q, sizeof q, v), range);
		return -1;
	}
	for (size_t i = 0; i < t->nparam; i++)
		if (strcmp(t->param[i].name, val) == 0)
			r->param_line[i] = r->lineno;
	return 0;
}

/*
 * The parameters together, once the metadata are settled: a range that
 * depends on another parameter (balance_k0 at most balance_kmax) is
 * checked here, at the line of the parameter out of it or, if that is
 * a default, of the one that moved its bound.
 */
static int
check_params(struct reader *r, const struct take *t)
{
	const struct pm_param_info *info;
	struct pm_params p;
	const char *bad;
	char range[128];
	double v;
	size_t i;

	if (t->nparam == 0)
		return 0;
	pm_params_default(&p);
	take_apply_params(t, &p);
	if ((bad = pm_params_check_field(&p)) == NULL ||
	    (info = pm_param_find(bad)) == NULL ||
	    pm_params_get(&p, bad, &v) != PM_OK)
		return 0;
	pm_param_range(info, range, sizeof range);
	for (i = 0; i < t->nparam; i++)
		if (strcmp(t->param[i].name, bad) == 0) {
			read_error(r, r->param_line[i], 0,
			    "param %s: '%g' is not %s", bad, v, range);
			return -1;
		}
	/* The bound's name is in the range's words. */
	for (i = t->nparam - 1; i > 0; i--)
		if (info->also != NULL &&
		    strstr(info->also, t->param[i].name) != NULL)
			break;
	read_error(r, r->param_line[i], 0, "param %s: leaves %s at its "
	    "default %g, which is not %s", t->param[i].name, bad, v, range);
	return -1;
}

/* "tuned: SCORE BASE TRIALS": how puppetmaster tune chose the params. */
static int
parse_tuned(struct reader *r, struct take *t, const char *val)
{
	char q[ERRMSG_CLIP_MAX + 4];
	double s, b;
	long n;
	int end = 0;

	if (sscanf(val, "%lf %lf %ld%n", &s, &b, &n, &end) != 3 ||
	    val[end] != '\0' || !(s >= 0 && b >= 0 && isfinite(s) &&
	    isfinite(b)) || n < 1) {
		read_error(r, r->lineno, 0, "tuned '%s' is not a score, the "
		    "defaults' score and a count of trials",
		    errmsg_clip(q, sizeof q, val));
		return -1;
	}
	t->tuned = 1;
	t->tune_score = s;
	t->tune_base = b;
	t->tune_trials = n;
	return 0;
}

/*
 * A comment, s just after its '#'.  "key: value" sets metadata; every
 * other comment, unknown keys included, is ignored.
 */
static int
parse_comment(struct reader *r, struct take *t, char *s)
{
	static const char magic[] = "puppetmaster take";
	char *key, *key_end, *val;

	s = skip_blanks(s);
	if (strncmp(s, magic, sizeof magic - 1) == 0 &&
	    is_blank(s[sizeof magic - 1]))
		return parse_version(r, s + sizeof magic - 1);

	key = s;
	while (is_key_char(*s))
		s++;
	key_end = s;
	s = skip_blanks(s);
	if (key_end == key || *s != ':')
		return 0;
	*key_end = '\0';
	val = trim(s + 1);
	if (strcmp(key, "rate") == 0)
		return parse_rate(r, t, val);
	if (strcmp(key, "stage") == 0)
		return parse_stage(r, t, val);
	if (strcmp(key, "name") == 0)
		return parse_name(r, t, val);
	if (strcmp(key, "param") == 0)
		return parse_param(r, t, val);
	if (strcmp(key, "tuned") == 0)
		return parse_tuned(r, t, val);
	return 0;
}

/*
 * A "header" with no column we know may be the start of a binary file
 * whose first bytes look like text (PNG, PDF).  Look a little further so
 * such a file gets the message that fits.
 */
static int
sniff_binary(struct reader *r)
{
	long line = r->lineno + 1, n;
	int c;

	for (n = 0; n < 65536 && (c = getc_unlocked(r->f)) != EOF; n++) {
		if (c == '\n')
			line++;
		else if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
			read_error(r, line, 0, "binary data, not a take file");
			return 1;
		}
	}
	return 0;
}

/* The header row: map field indexes to known columns. */
static int
parse_header(struct reader *r, char *s)
{
	char q[ERRMSG_CLIP_MAX + 4];
	char **names, *cursor = s;
	size_t i, j, nf = count_fields(s);
	int c, known = 0, reactor = 0;

	/* A line of TAKE_LINE_MAX bytes has at most one more field. */
	names = malloc(nf * sizeof *names);
	if (names == NULL) {
		read_error(r, r->lineno, 0, "%s", strerror(ENOMEM));
		return -1;
	}
	for (c = 0; c < NCOLUMNS; c++)
		r->col[c] = -1;
	for (i = 0; i < nf; i++) {
		names[i] = next_field(&cursor);
		r->which[i] = -1;
		/* Empty names (a trailing comma) are ignored, like unknowns. */
		if (names[i][0] == '\0')
			continue;
		for (j = 0; j < i; j++) {
			if (strcmp(names[i], names[j]) == 0) {
				read_error(r, r->lineno, (long)i + 1,
				    "duplicated column '%s' (also column %zu)",
				    errmsg_clip(q, sizeof q, names[i]), j + 1);
				free(names);
				return -1;
			}
		}
		for (c = 0; c < NCOLUMNS; c++) {
			if (strcmp(names[i], column_names[c]) == 0) {
				r->col[c] = (int)i;
				r->which[i] = (signed char)c;
				known++;
			}
		}
	}
	free(names);
	r->nfields = nf;

	for (c = COL_T; c <= COL_MAIN_DIR; c++) {
		if (r->col[c] >= 0)
			continue;
		if (known == 0 && sniff_binary(r))
			return -1;
		read_error(r, r->lineno, 0, "missing column '%s'%s",
		    column_names[c], known > 0 ? "" : " (the first line that "
		    "is not a comment must be the header row)");
		return -1;
	}
	for (c = COL_REACTOR_X; c <= COL_REACTOR_DIR; c++)
		reactor += r->col[c] >= 0;
	if (reactor == 0 || reactor == 3)
		return 0;
	for (c = COL_REACTOR_X; r->col[c] >= 0; c++)
		continue;
	read_error(r, r->lineno, 0, "missing column '%s' (reactor_x, "
	    "reactor_y and reactor_dir go together)", column_names[c]);
	return -1;
}

/*
 * An x or y: the engine keeps these in floats, which a value of 3.4e38
 * would overflow, so no position goes beyond the largest stage.
 */
static int
is_position(int c)
{
	return c == COL_MAIN_X || c == COL_MAIN_Y || c == COL_REACTOR_X ||
	    c == COL_REACTOR_Y;
}

/*
 * One data row: the known columns into v[], and where the time field
 * sits so a later row can quote it.
 */
static int
parse_row(struct reader *r, char *s, double v[NCOLUMNS], char **t_text)
{
	char q[ERRMSG_CLIP_MAX + 4];
	char *cursor = s, *f;
	size_t i, nf = count_fields(s);
	int c;

	if (nf != r->nfields) {
		read_error(r, r->lineno, 0, "%zu field%s, header has %zu", nf,
		    nf == 1 ? "" : "s", r->nfields);
		return -1;
	}
	for (i = 0; i < nf; i++) {
		f = next_field(&cursor);
		c = r->which[i];
		if (c < 0)
			continue;
		if (f[0] == '\0') {
			read_error(r, r->lineno, (long)i + 1,
			    "%s: empty field, not a number", column_names[c]);
			return -1;
		}
		if (!parse_double(f, &v[c])) {
			read_error(r, r->lineno, (long)i + 1,
			    "%s: '%s' is not a number", column_names[c],
			    errmsg_clip(q, sizeof q, f));
			return -1;
		}
		if (!isfinite(v[c])) {
			read_error(r, r->lineno, (long)i + 1,
			    "%s: '%s' is not a finite number", column_names[c],
			    errmsg_clip(q, sizeof q, f));
			return -1;
		}
		if (is_position(c) && fabs(v[c]) > TAKE_STAGE_MAX) {
			read_error(r, r->lineno, (long)i + 1,
			    "%s: '%s' is beyond the stage's limit (at most "
			    "%.0f either way)", column_names[c],
			    errmsg_clip(q, sizeof q, f), TAKE_STAGE_MAX);
			return -1;
		}
		if (c == COL_T)
			*t_text = f;
		if (c == COL_LOST && (v[c] != floor(v[c]) || v[c] < 0 ||
		    v[c] > (TAKE_LOST_MAIN | TAKE_LOST_REACTOR))) {
			read_error(r, r->lineno, (long)i + 1,
			    "lost: '%s' is not 0, 1, 2 or 3",
			    errmsg_clip(q, sizeof q, f));
			return -1;
		}
	}
	return 0;
}

/* Room for one more row: double the arrays when full. */
static int
grow(struct take *t, size_t *cap, int with_reactor, int with_lost)
{
	struct pm_pose *p;
	unsigned char *l;
	size_t ncap;

	if (t->n < *cap)
		return 0;
	ncap = *cap > 0 ? *cap * 2 : 256;
	if (ncap > (size_t)TAKE_ROWS_MAX)
		ncap = (size_t)TAKE_ROWS_MAX;
	p = realloc(t->main, ncap * sizeof *p);
	if (p == NULL)
		return -1;
	t->main = p;
	if (with_reactor) {
		p = realloc(t->reactor, ncap * sizeof *p);
		if (p == NULL)
			return -1;
		t->reactor = p;
	}
	if (with_lost) {
		if ((l = realloc(t->lost, ncap)) == NULL)
			return -1;
		t->lost = l;
	}
	*cap = ncap;
	return 0;
}

/* Give back what doubling over-allocated; keep the arrays if that fails. */
static void
shrink(struct take *t)
{
	struct pm_pose *p;

	if ((p = realloc(t->main, t->n * sizeof *p)) != NULL)
		t->main = p;
	if (t->reactor != NULL &&
	    (p = realloc(t->reactor, t->n * sizeof *p)) != NULL)
		t->reactor = p;
	if (t->lost != NULL) {
		unsigned char *l = realloc(t->lost, t->n);

		if (l != NULL)
			t->lost = l;
	}
}

void
take_init(struct take *t)
{
	*t = (struct take){ .rate = TAKE_RATE, .stage_w = TAKE_STAGE_W,
	    .stage_h = TAKE_STAGE_H };
}

/* Free every row array a take holds; its metadata stays. */
static void
free_rows(struct take *t)
{
	free(t->main);
	free(t->reactor);
	free(t->source);
	free(t->mode);
	free(t->lost);
	for (size_t k = 0; k < t->nextra; k++)
		free(t->extra[k]);
	t->main = t->reactor = NULL;
	t->source = NULL;
	t->mode = NULL;
	t->lost = NULL;
	t->nextra = 0;
}

int
take_alloc(struct take *t, size_t n, int with_reactor)
{
	struct pm_pose *m, *r = NULL;
	size_t k = n > 0 ? n : 1;	/* calloc(0) may return NULL */

	/* No take is longer than the reader accepts. */
	if (n > (size_t)TAKE_ROWS_MAX) {
		errno = ENOMEM;
		return -1;
	}
	m = calloc(k, sizeof *m);
	if (m == NULL || (with_reactor && (r = calloc(k, sizeof *r)) == NULL)) {
		free(m);
		errno = ENOMEM;
		return -1;
	}
	/*
	 * Rows are replaced, the rate, stage and name kept (callers set
	 * them first); parameters chosen for the old rows are forgotten.
	 */
	free_rows(t);
	t->nparam = 0;
	t->tuned = 0;
	t->tune_score = t->tune_base = 0;
	t->tune_trials = 0;
	t->main = m;
	t->reactor = r;
	t->n = n;
	return 0;
}

void
take_free(struct take *t)
{
	free_rows(t);
	take_init(t);
}

void
take_apply_params(const struct take *t, struct pm_params *p)
{
	/* Each was checked alone when it was set. */
	for (size_t i = 0; i < t->nparam; i++)
		(void)pm_params_set(p, t->param[i].name, t->param[i].value);
}

int
take_set_param(struct take *t, const char *name, double value)
{
	struct pm_params p;
	size_t i;

	pm_params_default(&p);
	if (strlen(name) >= TAKE_PARAM_NAME ||
	    pm_params_set(&p, name, value) != PM_OK)
		return -1;
	for (i = 0; i < t->nparam; i++)
		if (strcmp(t->param[i].name, name) == 0)
			break;
	if (i == TAKE_PARAMS_MAX)
		return -1;
	if (i == t->nparam)
		t->nparam++;
	strcpy(t->param[i].name, name);
	t->param[i].value = value;
	return 0;
}

const char *
take_mode_name(enum pm_mode m)
{
	switch (m) {
	case PM_MODE_START:
		return "start";
	case PM_MODE_SITUATION:
		return "situation";
	case PM_MODE_COHERENCE:
		return "coherence";
	}
	return "unknown";
}

int
take_read(const char *path, struct take *t, char *err, size_t errlen)
{
	const char *why;
	FILE *f;
	int rc;

	if (strcmp(path, "-") == 0)
		return take_read_stream(stdin, "<stdin>", t, err, errlen);
	if ((f = regular_fopen(path, &why)) == NULL) {
		errmsg_set(err, errlen, path, "%s", why);
		take_init(t);
		return -1;
	}
	rc = take_read_stream(f, path, t, err, errlen);
	fclose(f);		/* read-only: nothing to lose */
	return rc;
}

int
take_read_stream(FILE *f, const char *path, struct take *out, char *err,
    size_t errlen)
{
	struct reader *r;
	struct take t;
	struct c_numeric cn;
	char prev_t[ERRMSG_CLIP_MAX + 4] = "";
	char q[ERRMSG_CLIP_MAX + 4];
	char *s, *t_text = NULL;
	double v[NCOLUMNS], expected, prev = 0, tol = 0;
	size_t cap = 0;
	long header_line = 0;
	int got, comments = 0, reactor = 0, lost = 0, rc = -1;

	if (path == NULL)
		path = "<stream>";
	take_init(&t);
	take_init(out);
	/* Eight kilobytes of buffers: the heap, not the caller's stack. */
	r = malloc(sizeof *r);
	if (r == NULL) {
		errmsg_set(err, errlen, path, "%s", strerror(ENOMEM));
		return -1;
	}
	r->f = f;
	r->path = path;
	r->err = err;
	r->errlen = errlen;
	r->lineno = 0;
	r->cut = 0;
	r->nfields = 0;
	memset(v, 0, sizeof v);
	if (errlen > 0)
		err[0] = '\0';

	c_numeric_enter(&cn);
	flockfile(f);
	for (;;) {
		got = read_line(r);
		if (got == LINE_EOF)
			break;
		if (got == LINE_ERROR)
			goto out;
		s = r->line;
		/* A UTF-8 byte order mark, as spreadsheets write. */
		if (r->lineno == 1 && strncmp(s, "\xef\xbb\xbf", 3) == 0)
			s += 3;
		s = skip_blanks(s);
		if (*s == '#') {
			comments = 1;
			/* Metadata must be settled before the first row. */
			if (t.n == 0 && parse_comment(r, &t, s + 1) != 0)
				goto out;
			continue;
		}
		if (*s == '\0')
			continue;
		if (header_line == 0) {
			if (parse_header(r, s) != 0)
				goto out;
			header_line = r->lineno;
			/* parse_header() saw all three or none. */
			reactor = r->col[COL_REACTOR_X] >= 0;
			lost = r->col[COL_LOST] >= 0;
			continue;
		}

		if (t.n == (size_t)TAKE_ROWS_MAX) {
			read_error(r, r->lineno, 0, "more than %ld rows",
			    (long)TAKE_ROWS_MAX);
			goto out;
		}
		/*
		 * A recording cut by a crash or a full disk: the whole rows
		 * before it are kept, as a journal is recovered.  A cut just
		 * after a comma leaves the last field empty.
		 */
		if (r->cut && t.n > 0 && (count_fields(s) < r->nfields ||
		    (*s != '\0' && s[strlen(s) - 1] == ','))) {
			read_error(r, r->lineno, 0, "last row cut short; read "
			    "the %zu whole rows", t.n);
			break;
		}
		if (t.n == 0 && check_params(r, &t) != 0)
			goto out;
		if (parse_row(r, s, v, &t_text) != 0)
			goto out;
		if (t.n == 0) {
			t.t0 = v[COL_T];
			/* Times carry 3 decimals; a slow rate gets more. */
			tol = fmax(0.0011, 0.1 / t.rate);
		} else {
			/* Always wrong, even within the tolerance. */
			if (v[COL_T] < prev) {
				read_error(r, r->lineno, r->col[COL_T] + 1,
				    "time %s goes backwards (previous row %s)",
				    errmsg_clip(q, sizeof q, t_text), prev_t);
				goto out;
			}
			/* Against t0, so small errors cannot add up. */
			expected = t.t0 + (double)t.n / t.rate;
			if (fabs(v[COL_T] - expected) > tol) {
				read_error(r, r->lineno, r->col[COL_T] + 1,
				    "time %s is not 1/%g s after the previous "
				    "row (expected %.3f)",
				    errmsg_clip(q, sizeof q, t_text), t.rate,
				    expected);
				goto out;
			}
		}
		prev = v[COL_T];
		errmsg_clip(prev_t, sizeof prev_t, t_text);

		if (grow(&t, &cap, reactor, lost) != 0) {
			read_error(r, r->lineno, 0, "%s", strerror(ENOMEM));
			goto out;
		}
		t.main[t.n].x = v[COL_MAIN_X];
		t.main[t.n].y = v[COL_MAIN_Y];
		t.main[t.n].dir = v[COL_MAIN_DIR];
		if (reactor) {
			t.reactor[t.n].x = v[COL_REACTOR_X];
			t.reactor[t.n].y = v[COL_REACTOR_Y];
			t.reactor[t.n].dir = v[COL_REACTOR_DIR];
		}
		if (lost)
			t.lost[t.n] = (unsigned char)v[COL_LOST];
		t.n++;
	}

	if (header_line == 0) {
		if (comments)
			read_error(r, 0, 0, "no header row, only comments");
		else
			read_error(r, 0, 0, "empty file, no header row");
		goto out;
	}
	if (t.n == 0) {
		read_error(r, header_line, 0, "no data rows");
		goto out;
	}
	shrink(&t);
	*out = t;
	rc = 0;
out:
	funlockfile(f);
	c_numeric_leave(&cn);
	free(r);
	if (rc != 0)
		take_free(&t);
	return rc;
}

/* Which coordinate of a pose is not finite, or NULL. */
static const char *
pose_not_finite(const struct pm_pose *p)
{
	if (!isfinite(p->x))
		return "x";
	if (!isfinite(p->y))
		return "y";
	if (!isfinite(p->dir))
		return "dir";
	return NULL;
}

/* Which coordinate of a pose the reader would refuse, or NULL. */
static const char *
pose_bad(const struct pm_pose *p, const char **why)
{
	const char *bad = pose_not_finite(p);

	*why = "is not a finite number";
	if (bad != NULL)
		return bad;
	*why = "is beyond the stage's limit";
	if (fabs(p->x) > TAKE_STAGE_MAX)
		return "x";
	if (fabs(p->y) > TAKE_STAGE_MAX)
		return "y";
	return NULL;
}

int
take_check(const struct take *t, char *why, size_t len)
{
	const char *bad, *what;
	size_t i, nlen;

	if (!(t->rate >= TAKE_RATE_MIN && t->rate <= TAKE_RATE_MAX)) {
		snprintf(why, len, "rate %g is out of range (%g to %g Hz)",
		    t->rate, TAKE_RATE_MIN, TAKE_RATE_MAX);
		return -1;
	}
	if (!(t->stage_w > 0 && t->stage_w <= TAKE_STAGE_MAX &&
	    t->stage_h > 0 && t->stage_h <= TAKE_STAGE_MAX)) {
		snprintf(why, len, "stage %g %g is out of range (each side "
		    "more than 0 and at most %.0f)", t->stage_w, t->stage_h,
		    TAKE_STAGE_MAX);
		return -1;
	}
	nlen = strnlen(t->name, TAKE_NAME_MAX);
	if (nlen == TAKE_NAME_MAX) {
		snprintf(why, len, "name is not terminated within %d bytes",
		    TAKE_NAME_MAX);
		return -1;
	}
	for (i = 0; i < nlen; i++) {
		if ((unsigned char)t->name[i] < 0x20 || t->name[i] == 0x7f) {
			snprintf(why, len, "name contains a control character");
			return -1;
		}
	}
	if (!isfinite(t->t0)) {
		snprintf(why, len, "t0 is not a finite number");
		return -1;
	}
	if (t->n > (size_t)TAKE_ROWS_MAX) {
		snprintf(why, len, "%zu rows, more than %ld", t->n,
		    (long)TAKE_ROWS_MAX);
		return -1;
	}
	if (t->n > 0 && t->main == NULL) {
		snprintf(why, len, "%zu rows but no main poses", t->n);
		return -1;
	}
	if (t->nextra > TAKE_EXTRA_MAX || (t->nextra > 0 && t->reactor == NULL)) {
		snprintf(why, len, "%zu more reactors: at most %d, and only "
		    "beside a first", t->nextra, TAKE_EXTRA_MAX);
		return -1;
	}
	for (i = 0; i < t->n; i++) {
		if ((bad = pose_bad(&t->main[i], &what)) != NULL) {
			snprintf(why, len, "row %zu: main_%s %s", i + 1, bad,
			    what);
			return -1;
		}
		if (t->reactor != NULL &&
		    (bad = pose_bad(&t->reactor[i], &what)) != NULL) {
			snprintf(why, len, "row %zu: reactor_%s %s", i + 1,
			    bad, what);
			return -1;
		}
		for (size_t k = 0; k < t->nextra; k++) {
			if ((bad = pose_bad(&t->extra[k][i], &what)) != NULL) {
				snprintf(why, len, "row %zu: reactor%zu_%s %s",
				    i + 1, k + 2, bad, what);
				return -1;
			}
		}
	}
	return 0;
}

/*
 * The shortest %g that reads back as v, so "40" stays "40" but an odd
 * rate like 1000/30 keeps every digit and the times still line up.
 */
static int
put_exact(FILE *f, const char *sep, double v)
{
	char buf[64];
	int prec;

	for (prec = 6; prec < 17; prec++) {
		snprintf(buf, sizeof buf, "%.*g", prec, v);
		if (strtod(buf, NULL) == v)
			break;
	}
	snprintf(buf, sizeof buf, "%.*g", prec, v);
	return fprintf(f, "%s%s", sep, buf) < 0 ? -1 : 0;
}

/*
 * Append v with prec decimals at *off in buf, and "0.0000" where printf
 * would say "-0.0000".  *off counts what would be written, as snprintf()
 * does, so the caller sees truncation; buf stays NUL-terminated.
 */
static void
append_fixed(char *buf, size_t len, size_t *off, int prec, double v)
{
	/* Room for DBL_MAX in %f: 309 digits, the sign, point, decimals. */
	char num[400];
	const char *p = num;
	size_t n, room;

	snprintf(num, sizeof num, "%.*f", prec, v);
	if (num[0] == '-' && strspn(num + 1, "0.") == strlen(num + 1))
		p++;
	n = strlen(p);
	if (*off < len) {
		room = len - 1 - *off;
		memcpy(buf + *off, p, n < room ? n : room);
		buf[*off + (n < room ? n : room)] = '\0';
	}
	*off += n;
}

static void
append_char(char *buf, size_t len, size_t *off, char c)
{
	if (*off + 1 < len) {
		buf[*off] = c;
		buf[*off + 1] = '\0';
	}
	(*off)++;
}

/* One pose: a comma before each of x, y and the wrapped direction. */
static void
append_pose(char *buf, size_t len, size_t *off, const struct pm_pose *p)
{
	append_char(buf, len, off, ',');
	append_fixed(buf, len, off, 4, p->x);
	append_char(buf, len, off, ',');
	append_fixed(buf, len, off, 4, p->y);
	append_char(buf, len, off, ',');
	append_fixed(buf, len, off, 5, pm_wrap(p->dir));
}

/*
 * Row i of a take with meta's t0 and rate, without trace columns or
 * newline, in whatever LC_NUMERIC is current: the callers settle that.
 */
static size_t
format_row(char *buf, size_t len, const struct take *meta, size_t i,
    const struct pm_pose *main, const struct pm_pose *reactor)
{
	size_t off = 0;

	if (len > 0)
		buf[0] = '\0';
	append_fixed(buf, len, &off, 3, meta->t0 + (double)i / meta->rate);
	append_pose(buf, len, &off, main);
	if (reactor != NULL)
		append_pose(buf, len, &off, reactor);
	return off;
}

int
take_format_row(char *buf, size_t len, const struct take *meta, size_t i,
    const struct pm_pose *main, const struct pm_pose *reactor)
{
	struct c_numeric cn;
	const char *why;
	size_t n;

	/* What take_check() would refuse must not reach a file either. */
	if (!(meta->rate >= TAKE_RATE_MIN && meta->rate <= TAKE_RATE_MAX) ||
	    !isfinite(meta->t0) || pose_bad(main, &why) != NULL ||
	    (reactor != NULL && pose_bad(reactor, &why) != NULL)) {
		errno = EINVAL;
		return -1;
	}
	c_numeric_enter(&cn);
	n = format_row(buf, len, meta, i, main, reactor);
	c_numeric_leave(&cn);
	if (n >= len) {
		errno = ENOBUFS;
		return -1;
	}
	return (int)n;
}

int
take_format_poses(char *buf, size_t len, const struct pm_pose *p, size_t n)
{
	struct c_numeric cn;
	const char *why;
	size_t off = 0;

	if (len > 0)
		buf[0] = '\0';
	for (size_t k = 0; k < n; k++)
		if (pose_bad(&p[k], &why) != NULL) {
			errno = EINVAL;
			return -1;
		}
	c_numeric_enter(&cn);
	for (size_t k = 0; k < n && off < len; k++)
		append_pose(buf, len, &off, &p[k]);
	c_numeric_leave(&cn);
	if (off >= len && n > 0) {
		errno = ENOBUFS;
		return -1;
	}
	return (int)off;
}

static int
write_rows(FILE *f, const struct take *t)
{
	char row[TAKE_LINE_MAX + 1];
	size_t i;

	if (fputs("# puppetmaster take " TAKE_VERSION "\n", f) == EOF ||
	    put_exact(f, "# rate: ", t->rate) != 0 ||
	    put_exact(f, "\n# stage: ", t->stage_w) != 0 ||
	    put_exact(f, " ", t->stage_h) != 0 ||
	    fputs("\n", f) == EOF)
		return -1;
	if (t->name[0] != '\0' && fprintf(f, "# name: %s\n", t->name) < 0)
		return -1;
	for (i = 0; i < t->nparam; i++)
		if (fprintf(f, "# param: %s", t->param[i].name) < 0 ||
		    put_exact(f, " ", t->param[i].value) != 0 ||
		    fputs("\n", f) == EOF)
			return -1;
	if (t->tuned && fprintf(f, "# tuned: %.4f %.4f %ld\n", t->tune_score,
	    t->tune_base, t->tune_trials) < 0)
		return -1;
	if (fprintf(f, "t,main_x,main_y,main_dir%s",
	    t->reactor != NULL ? ",reactor_x,reactor_y,reactor_dir" : "") < 0)
		return -1;
	for (size_t k = 0; k < t->nextra; k++)
		if (fprintf(f, ",reactor%zu_x,reactor%zu_y,reactor%zu_dir", k + 2,
		    k + 2, k + 2) < 0)
			return -1;
	if (fprintf(f, "%s%s%s\n", t->lost != NULL ? ",lost" : "",
	    t->source != NULL ? ",source" : "",
	    t->mode != NULL ? ",mode" : "") < 0)
		return -1;
	for (i = 0; i < t->n; i++) {
		size_t off;

		/* Finite values take well under TAKE_LINE_MAX bytes. */
		off = format_row(row, sizeof row, t, i, &t->main[i],
		    t->reactor != NULL ? &t->reactor[i] : NULL);
		for (size_t k = 0; k < t->nextra && off < sizeof row; k++)
			append_pose(row, sizeof row, &off, &t->extra[k][i]);
		if (off >= sizeof row) {
			errno = ENOBUFS;
			return -1;
		}
		if (fputs(row, f) == EOF ||
		    (t->lost != NULL && fprintf(f, ",%u", t->lost[i]) < 0) ||
		    (t->source != NULL &&
		    fprintf(f, ",%ld", t->source[i]) < 0) ||
		    (t->mode != NULL &&
		    fprintf(f, ",%s", take_mode_name(t->mode[i])) < 0) ||
		    putc_unlocked('\n', f) == EOF)
			return -1;
	}
	return 0;
}

int
take_write_stream(FILE *f, const struct take *t)
{
	struct c_numeric cn;
	char why[160];
	int rc;

	if (take_check(t, why, sizeof why) != 0) {
		errno = EINVAL;
		return -1;
	}
	c_numeric_enter(&cn);
	flockfile(f);
	rc = write_rows(f, t);
	funlockfile(f);
	c_numeric_leave(&cn);
	/* A full disk shows only when the buffer goes out. */
	if (fflush(f) != 0 || ferror(f))
		rc = -1;
	return rc;
}

int
take_write_output(struct safe_output *o, const struct take *t, char *err,
    size_t errlen)
{
	char why[160];

	if (take_check(t, why, sizeof why) != 0) {
		errmsg_set(err, errlen, o->path, "not written: %s", why);
		safe_output_discard(o);
		return -1;
	}
	if (take_write_stream(o->f, t) != 0) {
		/* A full disk, a closed pipe: the old file stays. */
		errmsg_set(err, errlen, o->path, "%s", strerror(errno));
		safe_output_discard(o);
		return -1;
	}
	return safe_output_close(o, err, errlen);
}

int
take_write(const char *path, const struct take *t, char *err,
    size_t errlen)
{
	struct safe_output o;
	char why[160];

	/* Say so before touching path. */
	if (take_check(t, why, sizeof why) != 0) {
		errmsg_set(err, errlen, strcmp(path, "-") == 0 ? "<stdout>" :
		    path, "not written: %s", why);
		return -1;
	}
	if (safe_output_open(&o, path, 0, err, errlen) != 0)
		return -1;
	return take_write_output(&o, t, err, errlen);
}
