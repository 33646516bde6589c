/* SPDX-License-Identifier: ISC */
/*
 * test-gpio.c - the GPIO backend against a scripted fake chip.
 *
 * Every libgpiod function the backend calls is replaced at link time
 * (-Wl,--wrap=NAME) by a __wrap_NAME here, so no GPIO hardware or real
 * libgpiod is needed, and the same source tests the 1.6 path and, built
 * with -DHAVE_LIBGPIOD_V2 against the 2.x header, the 2.x path.  The fake
 * chip has named lines, a busy flag per line and a queue of recorded edges
 * with timestamps; clock_gettime(CLOCK_MONOTONIC) is wrapped too, so held
 * joystick lines move by a known time.  As the kernel does in 2.x, the fake
 * debounces edges itself with the period the request asked for.
 */
#include "config.h"

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <errno.h>
#include <gpiod.h>
#include <math.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "input.h"

#define STAGE_W	100.0
#define STAGE_H	60.0
#define PI	3.14159265358979323846

/* The fake chip. */

enum {
	MX_A, MX_B, MD_A, MD_B, J_UP, J_DOWN, J_LEFT, J_RIGHT,
	B_REC, B_PLAY, B_STOP, RX_A, RX_B, NLINES
};

static const char *const line_names[NLINES] = {
	"MX_A", "MX_B", "MD_A", "MD_B", "JOY_UP", "JOY_DOWN", "JOY_LEFT",
	"JOY_RIGHT", "BTN_REC", "BTN_PLAY", "BTN_STOP", "RX_A", "RX_B",
};

struct fake_edge {
	unsigned offset;
	int rising;
	uint64_t t_ns;
};

static struct {
	const char *path;		/* the chip that exists */
	int open;
	int value[NLINES];		/* present levels */
	int busy[NLINES];		/* held by another program */
	int requested[NLINES];
	int pipe[NLINES][2];		/* 1.6: one descriptor a line */
	int req_pipe[2];		/* 2.x: one for the request */
	struct fake_edge q[256];
	int nq;
	uint64_t clock_ns;
	/* What the request asked for. */
	char consumer[32];
	unsigned long debounce_us;
	int active_low;
	int both_edges;
	int bias;			/* 0 as-is, or the API's own value */
	/* The same for each line. */
	int line_bias[NLINES], line_active_low[NLINES];
	const char *label;		/* the chip's */
	/* 2.x: the kernel's debounce, per line. */
	uint64_t last_edge_ns[NLINES];
	int edge_seen[NLINES];
	int read_errno;			/* reading edges fails so, or 0 */
} fake;

static void
fake_reset(void)
{
	for (int i = 0; i < NLINES; i++)
		fake.pipe[i][0] = fake.pipe[i][1] = -1;
	fake.req_pipe[0] = fake.req_pipe[1] = -1;
}

static void
fake_poke(int fd)
{
	char c = 'e';

	assert_int_equal(write(fd, &c, 1), 1);
}

static void
fake_drain(int fd)
{
	char c;

	assert_int_equal(read(fd, &c, 1), 1);
}

/* The line at offset changes to level at t_us: queue its edge. */
static void
edge(unsigned offset, int level, uint64_t t_us)
{
	uint64_t t = t_us * 1000;

	assert_true(offset < NLINES);
	if (fake.value[offset] == level)
		return;
	fake.value[offset] = level;
#ifdef HAVE_LIBGPIOD_V2
	if (fake.edge_seen[offset] &&
	    t - fake.last_edge_ns[offset] < fake.debounce_us * 1000)
		return;
	fake.edge_seen[offset] = 1;
	fake.last_edge_ns[offset] = t;
#endif
	assert_true(fake.nq < 256);
	fake.q[fake.nq].offset = offset;
	fake.q[fake.nq].rising = level;
	fake.q[fake.nq].t_ns = t;
	fake.nq++;
#ifdef HAVE_LIBGPIOD_V2
	fake_poke(fake.req_pipe[1]);
#else
	fake_poke(fake.pipe[offset][1]);
#endif
}

/*
 * The chip is removed: the kernel hangs up the line descriptors (each
 * line's in 1.6, the request's in 2.x).
 */
static void
fake_hang_up(void)
{
#ifdef HAVE_LIBGPIOD_V2
	close(fake.req_pipe[1]);
	fake.req_pipe[1] = -1;
#else
	for (int i = 0; i < NLINES; i++)
		if (fake.requested[i]) {
			close(fake.pipe[i][1]);
			fake.pipe[i][1] = -1;
		}
#endif
}

/* Take the first queued edge (of offset, or any if offset < 0). */
static int
fake_pop(int offset, struct fake_edge *out)
{
	for (int i = 0; i < fake.nq; i++)
		if (offset < 0 || fake.q[i].offset == (unsigned)offset) {
			*out = fake.q[i];
			memmove(fake.q + i, fake.q + i + 1,
			    (size_t)(fake.nq - i - 1) * sizeof fake.q[0]);
			fake.nq--;
			return 1;
		}
	return 0;
}

static int
fake_offset(const char *name)
{
	for (int i = 0; i < NLINES; i++)
		if (strcmp(line_names[i], name) == 0)
			return i;
	return -1;
}

struct gpiod_chip {
	int unused;
};

static struct gpiod_chip the_chip;

struct gpiod_chip *__wrap_gpiod_chip_open(const char *path);
void __wrap_gpiod_chip_close(struct gpiod_chip *chip);
int __wrap_clock_gettime(clockid_t clk, struct timespec *ts);
int __real_clock_gettime(clockid_t clk, struct timespec *ts);

struct gpiod_chip *
__wrap_gpiod_chip_open(const char *path)
{
	assert_false(fake.open);
	if (strcmp(path, fake.path) != 0) {
		errno = ENOENT;
		return NULL;
	}
	fake.open = 1;
	return &the_chip;
}

int
__wrap_clock_gettime(clockid_t clk, struct timespec *ts)
{
	if (clk != CLOCK_MONOTONIC)
		return __real_clock_gettime(clk, ts);
	ts->tv_sec = (time_t)(fake.clock_ns / 1000000000u);
	ts->tv_nsec = (long)(fake.clock_ns % 1000000000u);
	return 0;
}

#ifdef HAVE_LIBGPIOD_V2

struct gpiod_chip_info {
	size_t num_lines;
	const char *label;
};

struct gpiod_line_info {
	unsigned offset;
};

struct gpiod_line_settings {
	int input, both_edges, active_low, bias;
	unsigned long debounce_us;
};

struct gpiod_line_config {
	unsigned offsets[64];
	size_t n;
	struct gpiod_line_settings settings;	/* the last added */
	struct gpiod_line_settings line[64];	/* by offsets[] */
};

struct gpiod_request_config {
	char consumer[32];
};

struct gpiod_line_request {
	unsigned offsets[64];
	size_t n;
};

struct gpiod_edge_event {
	struct fake_edge e;
};

struct gpiod_edge_event_buffer {
	size_t capacity, n;
	struct gpiod_edge_event *ev;
};

void __wrap_gpiod_chip_close(struct gpiod_chip *chip);
struct gpiod_chip_info *__wrap_gpiod_chip_get_info(struct gpiod_chip *chip);
size_t __wrap_gpiod_chip_info_get_num_lines(struct gpiod_chip_info *info);
const char *__wrap_gpiod_chip_info_get_label(struct gpiod_chip_info *info);
void __wrap_gpiod_chip_info_free(struct gpiod_chip_info *info);
int __wrap_gpiod_chip_get_line_offset_from_name(struct gpiod_chip *chip,
    const char *name);
struct gpiod_line_info *__wrap_gpiod_chip_get_line_info(
    struct gpiod_chip *chip, unsigned int offset);
bool __wrap_gpiod_line_info_is_used(struct gpiod_line_info *info);
const char *__wrap_gpiod_line_info_get_consumer(struct gpiod_line_info *info);
void __wrap_gpiod_line_info_free(struct gpiod_line_info *info);
struct gpiod_line_settings *__wrap_gpiod_line_settings_new(void);
void __wrap_gpiod_line_settings_free(struct gpiod_line_settings *s);
int __wrap_gpiod_line_settings_set_direction(struct gpiod_line_settings *s,
    enum gpiod_line_direction d);
int __wrap_gpiod_line_settings_set_edge_detection(
    struct gpiod_line_settings *s, enum gpiod_line_edge e);
void __wrap_gpiod_line_settings_set_active_low(struct gpiod_line_settings *s,
    bool active_low);
int __wrap_gpiod_line_settings_set_bias(struct gpiod_line_settings *s,
    enum gpiod_line_bias bias);
void __wrap_gpiod_line_settings_set_debounce_period_us(
    struct gpiod_line_settings *s, unsigned long period);
struct gpiod_line_config *__wrap_gpiod_line_config_new(void);
void __wrap_gpiod_line_config_free(struct gpiod_line_config *c);
int __wrap_gpiod_line_config_add_line_settings(struct gpiod_line_config *c,
    const unsigned int *offsets, size_t n, struct gpiod_line_settings *s);
struct gpiod_request_config *__wrap_gpiod_request_config_new(void);
void __wrap_gpiod_request_config_free(struct gpiod_request_config *c);
void __wrap_gpiod_request_config_set_consumer(struct gpiod_request_config *c,
    const char *consumer);
struct gpiod_line_request *__wrap_gpiod_chip_request_lines(
    struct gpiod_chip *chip, struct gpiod_request_config *rc,
    struct gpiod_line_config *lc);
void __wrap_gpiod_line_request_release(struct gpiod_line_request *r);
int __wrap_gpiod_line_request_get_fd(struct gpiod_line_request *r);
enum gpiod_line_value __wrap_gpiod_line_request_get_value(
    struct gpiod_line_request *r, unsigned int offset);
int __wrap_gpiod_line_request_read_edge_events(struct gpiod_line_request *r,
    struct gpiod_edge_event_buffer *b, size_t max);
struct gpiod_edge_event_buffer *__wrap_gpiod_edge_event_buffer_new(
    size_t capacity);
void __wrap_gpiod_edge_event_buffer_free(struct gpiod_edge_event_buffer *b);
struct gpiod_edge_event *__wrap_gpiod_edge_event_buffer_get_event(
    struct gpiod_edge_event_buffer *b, unsigned long index);
enum gpiod_edge_event_type __wrap_gpiod_edge_event_get_event_type(
    struct gpiod_edge_event *e);
uint64_t __wrap_gpiod_edge_event_get_timestamp_ns(struct gpiod_edge_event *e);
unsigned int __wrap_gpiod_edge_event_get_line_offset(
    struct gpiod_edge_event *e);

void
__wrap_gpiod_chip_close(struct gpiod_chip *chip)
{
	assert_ptr_equal(chip, &the_chip);
	assert_true(fake.open);
	fake.open = 0;
}

struct gpiod_chip_info *
__wrap_gpiod_chip_get_info(struct gpiod_chip *chip)
{
	struct gpiod_chip_info *info = malloc(sizeof *info);

	assert_ptr_equal(chip, &the_chip);
	info->num_lines = NLINES;
	info->label = fake.label;
	return info;
}

const char *
__wrap_gpiod_chip_info_get_label(struct gpiod_chip_info *info)
{
	return info->label;
}

size_t
__wrap_gpiod_chip_info_get_num_lines(struct gpiod_chip_info *info)
{
	return info->num_lines;
}

void
__wrap_gpiod_chip_info_free(struct gpiod_chip_info *info)
{
	free(info);
}

int
__wrap_gpiod_chip_get_line_offset_from_name(struct gpiod_chip *chip,
    const char *name)
{
	int off = fake_offset(name);

	assert_ptr_equal(chip, &the_chip);
	if (off < 0)
		errno = ENOENT;
	return off;
}

struct gpiod_line_info *
__wrap_gpiod_chip_get_line_info(struct gpiod_chip *chip, unsigned int offset)
{
	struct gpiod_line_info *info;

	assert_ptr_equal(chip, &the_chip);
	if (offset >= NLINES) {
		errno = EINVAL;
		return NULL;
	}
	info = malloc(sizeof *info);
	info->offset = offset;
	return info;
}

bool
__wrap_gpiod_line_info_is_used(struct gpiod_line_info *info)
{
	return fake.busy[info->offset] || fake.requested[info->offset];
}

const char *
__wrap_gpiod_line_info_get_consumer(struct gpiod_line_info *info)
{
	return fake.busy[info->offset] ? "other-program" : NULL;
}

void
__wrap_gpiod_line_info_free(struct gpiod_line_info *info)
{
	free(info);
}

struct gpiod_line_settings *
__wrap_gpiod_line_settings_new(void)
{
	return calloc(1, sizeof(struct gpiod_line_settings));
}

void
__wrap_gpiod_line_settings_free(struct gpiod_line_settings *s)
{
	free(s);
}

int
__wrap_gpiod_line_settings_set_direction(struct gpiod_line_settings *s,
    enum gpiod_line_direction d)
{
	s->input = d == GPIOD_LINE_DIRECTION_INPUT;
	return 0;
}

int
__wrap_gpiod_line_settings_set_edge_detection(struct gpiod_line_settings *s,
    enum gpiod_line_edge e)
{
	s->both_edges = e == GPIOD_LINE_EDGE_BOTH;
	return 0;
}

void
__wrap_gpiod_line_settings_set_active_low(struct gpiod_line_settings *s,
    bool active_low)
{
	s->active_low = active_low;
}

int
__wrap_gpiod_line_settings_set_bias(struct gpiod_line_settings *s,
    enum gpiod_line_bias bias)
{
	s->bias = bias == GPIOD_LINE_BIAS_AS_IS ? 0 : (int)bias;
	return 0;
}

void
__wrap_gpiod_line_settings_set_debounce_period_us(
    struct gpiod_line_settings *s, unsigned long period)
{
	s->debounce_us = period;
}

struct gpiod_line_config *
__wrap_gpiod_line_config_new(void)
{
	return calloc(1, sizeof(struct gpiod_line_config));
}

void
__wrap_gpiod_line_config_free(struct gpiod_line_config *c)
{
	free(c);
}

int
__wrap_gpiod_line_config_add_line_settings(struct gpiod_line_config *c,
    const unsigned int *offsets, size_t n, struct gpiod_line_settings *s)
{
	assert_true(c->n + n <= 64);
	memcpy(c->offsets + c->n, offsets, n * sizeof *offsets);
	for (size_t i = 0; i < n; i++)
		c->line[c->n + i] = *s;
	c->n += n;
	c->settings = *s;
	return 0;
}

struct gpiod_request_config *
__wrap_gpiod_request_config_new(void)
{
	return calloc(1, sizeof(struct gpiod_request_config));
}

void
__wrap_gpiod_request_config_free(struct gpiod_request_config *c)
{
	free(c);
}

void
__wrap_gpiod_request_config_set_consumer(struct gpiod_request_config *c,
    const char *consumer)
{
	snprintf(c->consumer, sizeof c->consumer, "%s", consumer);
}

struct gpiod_line_request *
__wrap_gpiod_chip_request_lines(struct gpiod_chip *chip,
    struct gpiod_request_config *rc, struct gpiod_line_config *lc)
{
	struct gpiod_line_request *r;

	assert_ptr_equal(chip, &the_chip);
	for (size_t i = 0; i < lc->n; i++)
		if (fake.busy[lc->offsets[i]]) {
			errno = EBUSY;
			return NULL;
		}
	assert_true(lc->settings.input);
	r = calloc(1, sizeof *r);
	memcpy(r->offsets, lc->offsets, lc->n * sizeof lc->offsets[0]);
	r->n = lc->n;
	for (size_t i = 0; i < lc->n; i++) {
		fake.requested[lc->offsets[i]] = 1;
		fake.line_bias[lc->offsets[i]] = lc->line[i].bias;
		fake.line_active_low[lc->offsets[i]] = lc->line[i].active_low;
	}
	snprintf(fake.consumer, sizeof fake.consumer, "%s", rc->consumer);
	fake.debounce_us = lc->settings.debounce_us;
	fake.active_low = lc->settings.active_low;
	fake.both_edges = lc->settings.both_edges;
	fake.bias = lc->settings.bias;
	assert_int_equal(pipe(fake.req_pipe), 0);
	return r;
}

void
__wrap_gpiod_line_request_release(struct gpiod_line_request *r)
{
	for (size_t i = 0; i < r->n; i++)
		fake.requested[r->offsets[i]] = 0;
	close(fake.req_pipe[0]);
	close(fake.req_pipe[1]);
	fake.req_pipe[0] = fake.req_pipe[1] = -1;
	free(r);
}

int
__wrap_gpiod_line_request_get_fd(struct gpiod_line_request *r)
{
	(void)r;
	return fake.req_pipe[0];
}

enum gpiod_line_value
__wrap_gpiod_line_request_get_value(struct gpiod_line_request *r,
    unsigned int offset)
{
	(void)r;
	assert_true(fake.requested[offset]);
	return fake.value[offset] ? GPIOD_LINE_VALUE_ACTIVE :
	    GPIOD_LINE_VALUE_INACTIVE;
}

int
__wrap_gpiod_line_request_read_edge_events(struct gpiod_line_request *r,
    struct gpiod_edge_event_buffer *b, size_t max)
{
	(void)r;
	if (fake.read_errno != 0) {
		errno = fake.read_errno;
		return -1;
	}
	/* Reading with nothing queued would block: the backend must not. */
	assert_true(fake.nq > 0);
	if (max > b->capacity)
		max = b->capacity;
	b->n = 0;
	while (b->n < max && fake_pop(-1, &b->ev[b->n].e)) {
		fake_drain(fake.req_pipe[0]);
		b->n++;
	}
	return (int)b->n;
}

struct gpiod_edge_event_buffer *
__wrap_gpiod_edge_event_buffer_new(size_t capacity)
{
	struct gpiod_edge_event_buffer *b = calloc(1, sizeof *b);

	b->capacity = capacity;
	b->ev = calloc(capacity, sizeof b->ev[0]);
	return b;
}

void
__wrap_gpiod_edge_event_buffer_free(struct gpiod_edge_event_buffer *b)
{
	free(b->ev);
	free(b);
}

struct gpiod_edge_event *
__wrap_gpiod_edge_event_buffer_get_event(struct gpiod_edge_event_buffer *b,
    unsigned long index)
{
	assert_true(index < b->n);
	return &b->ev[index];
}

enum gpiod_edge_event_type
__wrap_gpiod_edge_event_get_event_type(struct gpiod_edge_event *e)
{
	return e->e.rising ? GPIOD_EDGE_EVENT_RISING_EDGE :
	    GPIOD_EDGE_EVENT_FALLING_EDGE;
}

uint64_t
__wrap_gpiod_edge_event_get_timestamp_ns(struct gpiod_edge_event *e)
{
	return e->e.t_ns;
}

unsigned int
__wrap_gpiod_edge_event_get_line_offset(struct gpiod_edge_event *e)
{
	return e->e.offset;
}

#else /* libgpiod 1.6 */

struct gpiod_line {
	unsigned offset;
};

static struct gpiod_line the_lines[NLINES];

const char *__wrap_gpiod_chip_label(struct gpiod_chip *chip);
struct gpiod_line *__wrap_gpiod_chip_get_line(struct gpiod_chip *chip,
    unsigned int offset);
struct gpiod_line *__wrap_gpiod_chip_find_line(struct gpiod_chip *chip,
    const char *name);
unsigned int __wrap_gpiod_line_offset(struct gpiod_line *line);
int __wrap_gpiod_line_request(struct gpiod_line *line,
    const struct gpiod_line_request_config *config, int default_val);
int __wrap_gpiod_line_get_value(struct gpiod_line *line);
int __wrap_gpiod_line_event_get_fd(struct gpiod_line *line);
int __wrap_gpiod_line_event_read(struct gpiod_line *line,
    struct gpiod_line_event *event);

void
__wrap_gpiod_chip_close(struct gpiod_chip *chip)
{
	assert_ptr_equal(chip, &the_chip);
	assert_true(fake.open);
	/* As libgpiod does: closing the chip releases its lines. */
	for (int i = 0; i < NLINES; i++)
		if (fake.requested[i]) {
			close(fake.pipe[i][0]);
			close(fake.pipe[i][1]);
			fake.pipe[i][0] = fake.pipe[i][1] = -1;
			fake.requested[i] = 0;
		}
	fake.open = 0;
}

const char *
__wrap_gpiod_chip_label(struct gpiod_chip *chip)
{
	assert_ptr_equal(chip, &the_chip);
	return fake.label;
}

struct gpiod_line *
__wrap_gpiod_chip_get_line(struct gpiod_chip *chip, unsigned int offset)
{
	assert_ptr_equal(chip, &the_chip);
	if (offset >= NLINES) {
		errno = EINVAL;
		return NULL;
	}
	the_lines[offset].offset = offset;
	return &the_lines[offset];
}

struct gpiod_line *
__wrap_gpiod_chip_find_line(struct gpiod_chip *chip, const char *name)
{
	int off = fake_offset(name);

	assert_ptr_equal(chip, &the_chip);
	if (off < 0) {
		errno = ENOENT;
		return NULL;
	}
	the_lines[off].offset = (unsigned)off;
	return &the_lines[off];
}

unsigned int
__wrap_gpiod_line_offset(struct gpiod_line *line)
{
	return line->offset;
}

int
__wrap_gpiod_line_request(struct gpiod_line *line,
    const struct gpiod_line_request_config *config, int default_val)
{
	unsigned off = line->offset;

	(void)default_val;
	if (fake.busy[off] || fake.requested[off]) {
		errno = EBUSY;
		return -1;
	}
	assert_int_equal(config->request_type,
	    GPIOD_LINE_REQUEST_EVENT_BOTH_EDGES);
	fake.both_edges = 1;
	fake.active_low = (config->flags &
	    GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW) != 0;
	fake.bias = config->flags & (GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP |
	    GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_DOWN |
	    GPIOD_LINE_REQUEST_FLAG_BIAS_DISABLE);
	fake.line_bias[off] = fake.bias;
	fake.line_active_low[off] = fake.active_low;
	snprintf(fake.consumer, sizeof fake.consumer, "%s", config->consumer);
	assert_int_equal(pipe(fake.pipe[off]), 0);
	fake.requested[off] = 1;
	return 0;
}

int
__wrap_gpiod_line_get_value(struct gpiod_line *line)
{
	assert_true(fake.requested[line->offset]);
	return fake.value[line->offset];
}

int
__wrap_gpiod_line_event_get_fd(struct gpiod_line *line)
{
	assert_true(fake.requested[line->offset]);
	return fake.pipe[line->offset][0];
}

int
__wrap_gpiod_line_event_read(struct gpiod_line *line,
    struct gpiod_line_event *event)
{
	struct fake_edge e = { 0, 0, 0 };

	if (fake.read_errno != 0) {
		errno = fake.read_errno;
		return -1;
	}
	/* Reading with nothing queued would block: the backend must not. */
	assert_true(fake_pop((int)line->offset, &e));
	fake_drain(fake.pipe[line->offset][0]);
	event->ts.tv_sec = (time_t)(e.t_ns / 1000000000u);
	event->ts.tv_nsec = (long)(e.t_ns % 1000000000u);
	event->event_type = e.rising ? GPIOD_LINE_EVENT_RISING_EDGE :
	    GPIOD_LINE_EVENT_FALLING_EDGE;
	return 0;
}

#endif

/* Helpers. */

static int
setup(void **state)
{
	(void)state;
	memset(&fake, 0, sizeof fake);
	fake_reset();
	fake.path = "/dev/gpiochip0";
	fake.label = "pinctrl-fake";
	fake.clock_ns = 1000000000u;	/* 1 s */
	return 0;
}

static int
teardown(void **state)
{
	(void)state;
	/* Everything the backend opened, it closed. */
	assert_false(fake.open);
	for (int i = 0; i < NLINES; i++)
		assert_false(fake.requested[i]);
	return 0;
}

static struct input in;

static int read_events(struct input_event *ev, int max);

/* Open, and leave the first poses unread. */
static void
open_only(const char *opts)
{
	char err[256] = "";
	int r;

	memset(&in, 0, sizeof in);
	in.ops = &input_gpio_ops;
	in.stage_w = STAGE_W;
	in.stage_h = STAGE_H;
	in.rate = 40;
	r = in.ops->open(&in, opts, err, sizeof err);
	if (r != 0)
		fail_msg("open '%s': %s", opts, err);
	assert_true(in.ops->fd(&in) >= 0);
}

/* The first read after open: who the lines drive, at mid-stage; how many. */
static int
first_poses(void)
{
	struct input_event ev[4];
	int n = read_events(ev, 4);

	assert_true(n <= 2);
	for (int i = 0; i < n; i++) {
		assert_int_equal(ev[i].type, INPUT_POSE);
		assert_true(fabs(ev[i].pose.x - STAGE_W / 2) < 1e-9);
		assert_true(fabs(ev[i].pose.y - STAGE_H / 2) < 1e-9);
		assert_true(fabs(ev[i].pose.dir) < 1e-9);
	}
	return n;
}

/* Open, the first poses taken (test_first_pose_at_once checks them). */
static void
open_ok(const char *opts)
{
	open_only(opts);
	first_poses();
}

/* Open must fail, with a message holding each of the words. */
static void
open_fails(const char *opts, const char *word1, const char *word2)
{
	char err[256] = "";

	memset(&in, 0, sizeof in);
	in.ops = &input_gpio_ops;
	in.stage_w = STAGE_W;
	in.stage_h = STAGE_H;
	in.rate = 40;
	assert_int_equal(in.ops->open(&in, opts, err, sizeof err), -1);
	assert_null(strchr(err, '\n'));
	if (strstr(err, word1) == NULL ||
	    (word2 != NULL && strstr(err, word2) == NULL))
		fail_msg("'%s': message '%s' lacks '%s'/'%s'", opts, err,
		    word1, word2 != NULL ? word2 : "");
	assert_null(in.priv);
}

static void
close_it(void)
{
	in.ops->close(&in);
}

static int
read_events(struct input_event *ev, int max)
{
	return in.ops->read(&in, ev, max);
}

/* The last pose of who among n events; 0 if there was none. */
static int
last_pose(const struct input_event *ev, int n, enum input_who who,
    struct pm_pose *out)
{
	int found = 0;

	for (int i = 0; i < n; i++)
		if (ev[i].type == INPUT_POSE && ev[i].who == who) {
			*out = ev[i].pose;
			found = 1;
		}
	return found;
}

/* Turn encoder lines a/b steps steps (negative: back), 5 ms an edge. */
static uint64_t
turn(unsigned a, unsigned b, int steps, uint64_t t_us)
{
	/* The forward Gray sequence as (A, B): 00 01 11 10. */
	static const int seq[4][2] = { { 0, 0 }, { 0, 1 }, { 1, 1 },
	    { 1, 0 } };
	int pos = 0;

	for (int i = 0; i < 4; i++)
		if (seq[i][0] == fake.value[a] && seq[i][1] == fake.value[b])
			pos = i;
	for (int s = 0; s < abs(steps); s++) {
		pos = (pos + (steps > 0 ? 1 : 3)) % 4;
		edge(a, seq[pos][0], t_us);
		edge(b, seq[pos][1], t_us);
		t_us += 5000;
	}
	return t_us;
}

#define ENCODERS "main-x=MX_A/MX_B,main-dir=2/3,reactor-x=RX_A/RX_B"

/* Tests. */

static void
test_open_valid(void **state)
{
	struct input_event ev[8];

	(void)state;
	open_ok(ENCODERS ",record=BTN_REC,play=9,stop=BTN_STOP");
	assert_string_equal(fake.consumer, "puppetmaster");
	assert_true(fake.both_edges);
	assert_false(fake.active_low);
	for (int i = 0; i < NLINES; i++)
		assert_int_equal(fake.requested[i], i == MX_A || i == MX_B ||
		    i == MD_A || i == MD_B || i == RX_A || i == RX_B ||
		    i == B_REC || i == B_PLAY || i == B_STOP);
	/* Nothing happened since the first poses: nothing to say. */
	assert_int_equal(read_events(ev, 8), 0);
	assert_int_equal(in.bad, 0);
	close_it();
}

static void
test_encoder_forward_back(void **state)
{
	struct input_event ev[8];
	struct pm_pose p = { 0, 0, 0 };
	uint64_t t;
	int n;

	(void)state;
	open_ok(ENCODERS);
	t = turn(MX_A, MX_B, 8, 2000000);
	n = read_events(ev, 8);
	assert_int_equal(n, 1);
	assert_true(last_pose(ev, n, INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 8 * 0.5)) < 1e-9);
	assert_true(fabs(p.y - STAGE_H / 2) < 1e-9);
	assert_true(fabs(p.dir) < 1e-9);
	/* Back 12: 4 * 0.5 left of the centre. */
	t = turn(MX_A, MX_B, -12, t);
	n = read_events(ev, 8);
	assert_true(last_pose(ev, n, INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 - 2)) < 1e-9);
	/* The heading: 3 steps of pi/24. */
	t = turn(MD_A, MD_B, 3, t);
	n = read_events(ev, 8);
	assert_true(last_pose(ev, n, INPUT_MAIN, &p));
	assert_true(fabs(p.dir - 3 * PI / 24) < 1e-9);
	assert_true(fabs(p.x - (STAGE_W / 2 - 2)) < 1e-9);
	/* The reactor's encoder moves the reactor only. */
	turn(RX_A, RX_B, 2, t);
	n = read_events(ev, 8);
	assert_int_equal(n, 1);
	assert_true(last_pose(ev, n, INPUT_REACTOR, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 1)) < 1e-9);
	assert_int_equal(in.bad, 0);
	close_it();
}

/*
 * With no edge at all, the characters the lines drive are at mid-stage
 * from the start, said at once; buttons alone move nobody.
 */
static void
test_first_pose_at_once(void **state)
{
	struct input_event ev[8];
	struct pollfd pfd;

	(void)state;
	open_only("main-x=MX_A/MX_B,record=BTN_REC");
	pfd.fd = in.ops->fd(&in);
	pfd.events = POLLIN;
	assert_int_equal(poll(&pfd, 1, 500), 1);
	assert_int_equal(read_events(ev, 8), 1);
	assert_int_equal(ev[0].who, INPUT_MAIN);
	close_it();
	open_only(ENCODERS);
	assert_int_equal(first_poses(), 2);
	/* Said once: then quiet until an edge. */
	assert_int_equal(poll(&pfd, 1, 100), 0);
	assert_int_equal(read_events(ev, 8), 0);
	close_it();
	open_only("record=BTN_REC,play=BTN_PLAY");
	assert_int_equal(read_events(ev, 8), 0);
	close_it();
}

/* Far past the edge of the stage: held at the edge. */
static void
test_encoder_clamped(void **state)
{
	struct input_event ev[8];
	struct pm_pose p = { 0, 0, 0 };
	uint64_t t;

	(void)state;
	open_ok("main-x=0/1,scale=4");
	t = turn(MX_A, MX_B, 40, 2000000);
	assert_true(last_pose(ev, read_events(ev, 8), INPUT_MAIN, &p));
	assert_true(fabs(p.x - STAGE_W) < 1e-9);
	/* Coming back starts from the edge, not from beyond it. */
	turn(MX_A, MX_B, -1, t);
	assert_true(last_pose(ev, read_events(ev, 8), INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W - 4)) < 1e-9);
	close_it();
}

/* Both lines changing at once (one timestamp): counted, no step. */
static void
test_invalid_transition(void **state)
{
	struct input_event ev[8];
	struct pm_pose p = { 0, 0, 0 };
	uint64_t t;

	(void)state;
	open_ok(ENCODERS);
	t = turn(MX_A, MX_B, 1, 2000000);	/* 00 -> 01 */
	edge(MX_A, 1, t);			/* 01 -> 10 at once */
	edge(MX_B, 0, t);
	t += 5000;
	edge(MX_A, 0, t);			/* 10 -> 00: +1 */
	assert_true(last_pose(ev, read_events(ev, 8), INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 2 * 0.5)) < 1e-9);
	assert_int_equal(in.bad, 1);
	/* Decoding goes on from where the lines are. */
	turn(MX_A, MX_B, 4, t + 5000);
	assert_true(last_pose(ev, read_events(ev, 8), INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 6 * 0.5)) < 1e-9);
	assert_int_equal(in.bad, 1);
	close_it();
}

/* A contact bouncing within the debounce time gives one edge. */
/* Bounces are dropped and counted in bad (no count could see the kernel's). */
static void
test_bounce_ignored(void **state)
{
	struct input_event ev[8];
	struct pm_pose p = { 0, 0, 0 };

	(void)state;
	open_ok(ENCODERS ",record=BTN_REC");
	/* The program debounces, not the kernel, so that it can count. */
	assert_int_equal(fake.debounce_us, 0);
	/* B rises, bouncing for 1.2 ms: one step forward. */
	edge(MX_B, 1, 2000000);
	edge(MX_B, 0, 2000300);
	edge(MX_B, 1, 2000700);
	edge(MX_B, 0, 2001000);
	edge(MX_B, 1, 2001200);
	/* The record button bounces too: one command. */
	edge(B_REC, 1, 2010000);
	edge(B_REC, 0, 2010400);
	edge(B_REC, 1, 2010900);
	int n = read_events(ev, 8);
	assert_int_equal(n, 2);
	assert_int_equal(ev[0].type, INPUT_COMMAND);
	assert_int_equal(ev[0].command, INPUT_CMD_RECORD);
	assert_true(last_pose(ev, n, INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 0.5)) < 1e-9);
	assert_int_equal(in.bad, 4 + 2);
	/* 2 ms after the last kept edge, edges count again. */
	edge(MX_A, 1, 2002000);			/* 01 -> 11 */
	edge(MX_B, 0, 2002000 + 2000);		/* 11 -> 10 */
	edge(MX_B, 1, 2002000 + 2000 + 2000);	/* 10 -> 11: back */
	edge(MX_B, 0, 2002000 + 2000 + 2500);	/* a bounce: dropped */
	n = read_events(ev, 8);
	assert_true(last_pose(ev, n, INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 1)) < 1e-9);
	assert_int_equal(in.bad, 4 + 2 + 1);
	close_it();
}

/*
 * A burst that ends in a dropped edge leaves the line where the filter
 * did not look: the debounce time after it, the line is read again and
 * the pose follows where it settled, with no further edge.
 */
static void
test_bounce_settles(void **state)
{
	struct input_event ev[8];
	struct pm_pose p = { 0, 0, 0 };
	struct pollfd pfd;
	int n;

	(void)state;
	open_ok(ENCODERS ",record=BTN_REC");
	pfd.fd = in.ops->fd(&in);
	pfd.events = POLLIN;
	/* B rises (a step), falls back within 0.3 ms, and stays. */
	edge(MX_B, 1, 2000000);
	edge(MX_B, 0, 2000300);
	assert_true(last_pose(ev, read_events(ev, 8), INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 0.5)) < 1e-9);
	assert_int_equal(in.bad, 1);
	/* A button's press bounces back to released too. */
	edge(B_REC, 1, 2010000);
	edge(B_REC, 0, 2010400);
	n = read_events(ev, 8);
	assert_int_equal(n, 1);
	assert_int_equal(ev[0].command, INPUT_CMD_RECORD);
	/* 2 ms on, the settled levels: back at the start, no command. */
	assert_int_equal(poll(&pfd, 1, 500), 1);
	n = read_events(ev, 8);
	assert_int_equal(n, 1);
	assert_true(last_pose(ev, n, INPUT_MAIN, &p));
	assert_true(fabs(p.x - STAGE_W / 2) < 1e-9);
	assert_int_equal(in.bad, 2);
	/* Once: then quiet. */
	assert_int_equal(poll(&pfd, 1, 100), 0);
	/* Decoding goes on from there: forward 2. */
	turn(MX_A, MX_B, 2, 2100000);
	assert_true(last_pose(ev, read_events(ev, 8), INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 1)) < 1e-9);
	assert_int_equal(in.bad, 2);
	close_it();
}

/* debounce= reaches the filter (1.6) or the kernel (2.x). */
static void
test_debounce_option(void **state)
{
	struct input_event ev[8];
	struct pm_pose p = { 0, 0, 0 };

	(void)state;
	open_ok("main-x=0/1,debounce=0");
	/* Without debounce every edge counts: 0.1 ms apart. */
	edge(MX_B, 1, 2000000);
	edge(MX_B, 0, 2000100);
	edge(MX_B, 1, 2000200);
	edge(MX_A, 1, 2000300);
	assert_true(last_pose(ev, read_events(ev, 8), INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 1)) < 1e-9);
	close_it();
	fake.value[MX_A] = fake.value[MX_B] = 0;
	open_ok("main-x=0/1,debounce=500");
	/* 0.4 ms after the last kept edge is a bounce. */
	edge(MX_B, 1, 2000000);
	edge(MX_B, 0, 2000400);
	edge(MX_B, 1, 2000800);
	edge(MX_A, 1, 2001400);
	assert_true(last_pose(ev, read_events(ev, 8), INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 1)) < 1e-9);
	assert_int_equal(in.bad, 1);
	close_it();
}

static void
test_joystick_held(void **state)
{
	struct input_event ev[8];
	struct pm_pose p = { 0, 0, 0 };
	struct pollfd pfd;
	int n;

	(void)state;
	open_ok("main-joy=JOY_UP/JOY_DOWN/JOY_LEFT/JOY_RIGHT,main-dir=2/3");
	pfd.fd = in.ops->fd(&in);
	pfd.events = POLLIN;
	/* Held right from 1.0 s, read at 1.0 s: no time, no move. */
	edge(J_RIGHT, 1, 1000000);
	assert_int_equal(poll(&pfd, 1, 0), 1);
	assert_int_equal(read_events(ev, 8), 0);
	/* At 1.25 s: 20 units/s for 0.25 s. */
	fake.clock_ns = 1250000000u;
	n = read_events(ev, 8);
	assert_true(last_pose(ev, n, INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 5)) < 1e-9);
	assert_true(fabs(p.y - STAGE_H / 2) < 1e-9);
	/* While held the descriptor ticks at the rate (40 Hz). */
	assert_int_equal(poll(&pfd, 1, 500), 1);
	/* Up too from 1.5 s; both let go at 2.0 s; read at 3 s. */
	edge(J_UP, 1, 1500000);
	edge(J_RIGHT, 0, 2000000);
	edge(J_UP, 0, 2000000);
	fake.clock_ns = 3000000000u;
	n = read_events(ev, 8);
	assert_true(last_pose(ev, n, INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 20)) < 1e-9);
	assert_true(fabs(p.y - (STAGE_H / 2 + 10)) < 1e-9);
	/* Nothing held: quiet, no more moves. */
	assert_int_equal(poll(&pfd, 1, 100), 0);
	fake.clock_ns = 4000000000u;
	assert_int_equal(read_events(ev, 8), 0);
	/* Held left for 10 s at speed 20: stopped at the stage's edge. */
	edge(J_LEFT, 1, 4000000);
	fake.clock_ns = 14000000000u;
	n = read_events(ev, 8);
	assert_true(last_pose(ev, n, INPUT_MAIN, &p));
	assert_true(fabs(p.x) < 1e-9);
	edge(J_LEFT, 0, 14000000);
	read_events(ev, 8);
	close_it();
}

static void
test_buttons(void **state)
{
	struct input_event ev[8];
	int n;

	(void)state;
	open_ok("record=BTN_REC,play=BTN_PLAY,stop=10");
	edge(B_REC, 1, 2000000);
	edge(B_REC, 0, 2100000);	/* a release is no command */
	edge(B_PLAY, 1, 2200000);
	edge(B_STOP, 1, 2300000);
	edge(B_STOP, 0, 2400000);
	edge(B_PLAY, 0, 2500000);
	n = read_events(ev, 8);
	assert_int_equal(n, 3);
	for (int i = 0; i < n; i++)
		assert_int_equal(ev[i].type, INPUT_COMMAND);
	assert_int_equal(ev[0].command, INPUT_CMD_RECORD);
	assert_int_equal(ev[1].command, INPUT_CMD_PLAY);
	assert_int_equal(ev[2].command, INPUT_CMD_STOP);
	close_it();
}

/* Room for one event a call: nothing is lost, the rest comes next. */
static void
test_small_reads(void **state)
{
	struct input_event ev[1];
	struct pollfd pfd;

	(void)state;
	open_ok(ENCODERS ",record=BTN_REC,play=BTN_PLAY");
	pfd.fd = in.ops->fd(&in);
	pfd.events = POLLIN;
	turn(MX_A, MX_B, 2, 2000000);
	edge(B_REC, 1, 2100000);
	edge(B_PLAY, 1, 2200000);
	assert_int_equal(read_events(ev, 1), 1);
	assert_int_equal(ev[0].type, INPUT_COMMAND);
	assert_int_equal(ev[0].command, INPUT_CMD_RECORD);
	/* Something is left: the descriptor says so. */
	assert_int_equal(poll(&pfd, 1, 500), 1);
	assert_int_equal(read_events(ev, 1), 1);
	assert_int_equal(ev[0].command, INPUT_CMD_PLAY);
	assert_int_equal(read_events(ev, 1), 1);
	assert_int_equal(ev[0].type, INPUT_POSE);
	assert_true(fabs(ev[0].pose.x - (STAGE_W / 2 + 1)) < 1e-9);
	assert_int_equal(read_events(ev, 1), 0);
	close_it();
}

static void
test_active_low(void **state)
{
	(void)state;
	open_ok("record=BTN_REC,active-low");
	assert_true(fake.active_low);
	assert_int_equal(fake.bias, 0);
	close_it();
	open_fails("record=BTN_REC,active-low=maybe", "active-low", NULL);
}

/* bias= asks for the pull resistors in the request. */
static void
test_bias(void **state)
{
#ifdef HAVE_LIBGPIOD_V2
	static const int up = GPIOD_LINE_BIAS_PULL_UP;
	static const int down = GPIOD_LINE_BIAS_PULL_DOWN;
	static const int off = GPIOD_LINE_BIAS_DISABLED;
#else
	static const int up = GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP;
	static const int down = GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_DOWN;
	static const int off = GPIOD_LINE_REQUEST_FLAG_BIAS_DISABLE;
#endif

	(void)state;
	open_ok("record=BTN_REC,bias=pull-up,active-low");
	assert_int_equal(fake.bias, up);
	assert_true(fake.active_low);
	close_it();
	open_ok("record=BTN_REC,bias=pull-down");
	assert_int_equal(fake.bias, down);
	close_it();
	open_ok("record=BTN_REC,bias=disable");
	assert_int_equal(fake.bias, off);
	close_it();
	open_ok("record=BTN_REC,bias=as-is");
	assert_int_equal(fake.bias, 0);
	close_it();
	open_fails("record=BTN_REC,bias=strong", "bias", "strong");
}

/* A line's own bias and polarity win over bias= and active-low. */
static void
test_line_own_settings(void **state)
{
#ifdef HAVE_LIBGPIOD_V2
	static const int up = GPIOD_LINE_BIAS_PULL_UP;
#else
	static const int up = GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP;
#endif
	static const int as_is = 0;	/* as the fake says it */

	(void)state;
	/* KY-040 pucks with their own pull-ups, bare buttons without. */
	open_ok("main-x=MX_A:as-is/MX_B:as-is,record=BTN_REC,"
	    "play=BTN_PLAY:active-high:pull-up,bias=pull-up,active-low");
	assert_int_equal(fake.line_bias[MX_A], as_is);
	assert_int_equal(fake.line_bias[MX_B], as_is);
	assert_int_equal(fake.line_bias[B_REC], up);
	assert_int_equal(fake.line_bias[B_PLAY], up);
	assert_true(fake.line_active_low[MX_A]);
	assert_true(fake.line_active_low[B_REC]);
	assert_false(fake.line_active_low[B_PLAY]);
	close_it();
	open_fails("record=BTN_REC:strong", "record", "'strong'");
	open_fails("record=:pull-up", "record", "no line");
	open_fails("main-x=4:pull-up/5:loud", "main-x B", "'loud'");
}

/* One line twice is found in the options, before the chip is opened. */
static void
test_duplicate_found_first(void **state)
{
	(void)state;
	fake.path = "/dev/gpiochip9";	/* gpiochip0 cannot be opened */
	open_fails("main-x=4/5,record=5", "line 5 is both main-x B and "
	    "record", NULL);
	open_fails("main-x=4/5,record=05:pull-up", "both", "record");
	open_fails("main-joy=A/B/C/A", "line A is both main-joy up and "
	    "main-joy right", NULL);
}

/* chip= by number or label; with names and no chip=, the chip that has them. */
static void
test_chip_found(void **state)
{
	(void)state;
	fake.path = "/dev/gpiochip3";
	fake.label = "pinctrl-bcm2835";
	open_ok("chip=pinctrl-bcm2835,main-x=0/1");
	close_it();
	open_ok("chip=3,main-x=0/1");
	close_it();
	open_fails("chip=pinctrl-rp1,main-x=0/1", "pinctrl-rp1", "no chip "
	    "has that label");
	/* A Raspberry Pi's line names, wherever its header chip is. */
	open_ok("record=BTN_REC,main-x=MX_A/1");
	assert_true(fake.requested[B_REC] && fake.requested[1]);
	close_it();
	/* Offsets alone need a chip: gpiochip0 is the default. */
	open_fails("main-x=0/1", "gpiochip0", NULL);
}

static void
test_missing_chip(void **state)
{
	(void)state;
	open_fails("chip=gpiochip7,main-x=0/1", "gpiochip7", NULL);
	open_fails("chip=/dev/nochip,main-x=0/1", "/dev/nochip", NULL);
	/* A path names the chip itself. */
	open_ok("chip=/dev/gpiochip0,main-x=0/1");
	close_it();
}

static void
test_unknown_line(void **state)
{
	(void)state;
	open_fails("main-x=NOPE/MX_B", "no GPIO chip", "'NOPE' (main-x A)");
	open_fails("chip=gpiochip0,main-x=NOPE/MX_B", "NOPE", "gpiochip0");
	open_fails("main-x=0/99", "99", "gpiochip0");
	open_fails("record=LOUD_BUTTON", "LOUD_BUTTON", "record");
}

static void
test_busy_line(void **state)
{
	(void)state;
	fake.busy[MX_B] = 1;
	open_fails(ENCODERS, "busy", "MX_B");
	open_fails(ENCODERS, "main-x B", NULL);
	fake.busy[MX_B] = 0;
	/* One line for two uses. */
	open_fails("main-x=0/1,record=1", "both", "record");
	open_fails("main-x=0/MX_A", "both", "main-x");
}

static void
test_bad_options(void **state)
{
	(void)state;
	open_fails("main-x=0/1,bogus=3", "unknown option 'bogus'", NULL);
	open_fails("main-x=0/1,scale=-1", "scale", NULL);
	open_fails("main-x=0/1,scale=fast", "scale", "fast");
	open_fails("main-x=0/1,turn=0", "turn", NULL);
	open_fails("main-x=0/1,speed=-3", "speed", NULL);
	open_fails("main-x=0/1,debounce=abc", "debounce", NULL);
	open_fails("main-x=0/1,debounce=2.5", "debounce", NULL);
	open_fails("main-x=0", "main-x", "A/B");
	open_fails("main-x=0/1/2", "main-x", "A/B");
	open_fails("main-x=/1", "main-x", NULL);
	open_fails("main-joy=1/2/3", "main-joy", "UP/DOWN/LEFT/RIGHT");
	open_fails("main-joy=4/5/6/7,main-x=0/1", "main-joy", "main-x");
	open_fails("chip=", "chip", NULL);
	open_fails("", "no lines", NULL);
	open_fails("scale=2", "no lines", NULL);
}

/*
 * After a read of the chip failed: the input ended, said why once, naming
 * the chip and the error, and is quiet from then on.
 */
static void
ended_failed(const char *why)
{
	struct input_event ev[8];
	struct pollfd pfd;
	int n;

	pfd.fd = in.ops->fd(&in);
	pfd.events = POLLIN;
	n = read_events(ev, 8);
	assert_int_equal(n, 1);
	assert_int_equal(ev[0].type, INPUT_END);
	assert_string_equal(in.failed, why);
	assert_int_equal(in.bad, 0);
	assert_int_equal(poll(&pfd, 1, 100), 0);
	assert_int_equal(read_events(ev, 8), 0);
}

/*
 * The chip goes away part-way (unplugged, its driver unbound): a failure,
 * not an end, so a headless run exits 1; the edges before it counted.
 */
static void
test_chip_gone(void **state)
{
	struct input_event ev[8];
	struct pm_pose p = { 0, 0, 0 };

	(void)state;
	/* Its read fails. */
	open_ok(ENCODERS ",record=BTN_REC");
	turn(MX_A, MX_B, 2, 2000000);
	assert_true(last_pose(ev, read_events(ev, 8), INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 1)) < 1e-9);
	fake.read_errno = ENODEV;
	edge(B_REC, 1, 2100000);
	ended_failed("/dev/gpiochip0: read error: No such device");
	close_it();
	/* Its descriptors hang up; the chip as found by a line's name. */
	fake.read_errno = 0;
	fake.path = "/dev/gpiochip2";
	open_ok("main-x=MX_A/MX_B,record=BTN_REC");
	fake_hang_up();
	ended_failed("/dev/gpiochip2: read error: No such device");
	close_it();
}

/* A config file in a temporary directory; its path into path. */
static void
write_config(char *path, size_t len, const char *text)
{
	FILE *f;

	snprintf(path, len, "/tmp/test-gpio-%ld.conf", (long)getpid());
	f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	assert_int_equal(fclose(f), 0);
}

static void
test_config_file(void **state)
{
	struct input_event ev[8];
	struct pm_pose p = { 0, 0, 0 };
	char path[128], opts[256], word[160];

	(void)state;
	write_config(path, sizeof path,
	    "# The puck on the left of the table\n"
	    "chip=gpiochip0\n"
	    "\n"
	    "main-x = MX_A/MX_B   # A on pin 11, B on pin 13\n"
	    "\tmain-dir=2/3\n"
	    "record=BTN_REC\n"
	    "active-low\n"
	    "bias = pull-up\n"
	    "scale=1\n");
	/* The command line wins over the file. */
	snprintf(opts, sizeof opts, "config=%s,scale=2", path);
	open_ok(opts);
	assert_true(fake.requested[MX_A] && fake.requested[MD_B] &&
	    fake.requested[B_REC]);
	assert_true(fake.active_low);
	assert_int_not_equal(fake.bias, 0);
	turn(MX_A, MX_B, 3, 2000000);
	edge(B_REC, 1, 2100000);
	int n = read_events(ev, 8);
	assert_int_equal(n, 2);
	assert_int_equal(ev[0].command, INPUT_CMD_RECORD);
	assert_true(last_pose(ev, n, INPUT_MAIN, &p));
	assert_true(fabs(p.x - (STAGE_W / 2 + 6)) < 1e-9);
	close_it();

	/* A bad line is named by file and line number. */
	write_config(path, sizeof path, "# pucks\nmain-x=0/1\nbogus=1\n");
	snprintf(opts, sizeof opts, "config=%s", path);
	snprintf(word, sizeof word, "%s:3:", path);
	open_fails(opts, word, "unknown option 'bogus'");
	write_config(path, sizeof path, "main-x=0/1,record=2\n");
	snprintf(word, sizeof word, "%s:1:", path);
	open_fails(opts, word, NULL);
	write_config(path, sizeof path, "config=/etc/passwd\n");
	open_fails(opts, word, "config");
	/* Values in the file are checked as on the command line. */
	write_config(path, sizeof path, "main-x=0/1\nspeed=fast\n");
	open_fails(opts, "speed", "fast");
	unlink(path);
	open_fails(opts, path, NULL);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_open_valid, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_encoder_forward_back,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_first_pose_at_once,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_bounce_settles, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_encoder_clamped, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_invalid_transition,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_bounce_ignored, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_debounce_option, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_joystick_held, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_buttons, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_small_reads, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_active_low, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_bias, setup, teardown),
		cmocka_unit_test_setup_teardown(test_line_own_settings, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_duplicate_found_first,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_chip_found, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_missing_chip, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_unknown_line, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_busy_line, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_bad_options, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_config_file, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_chip_gone, setup,
		    teardown),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
