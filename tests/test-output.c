/* SPDX-License-Identifier: ISC */
/*
 * test-output.c - the output layer: the session feeds every output the
 * tick's characters and says one that ends once; the lines output's text
 * on a named pipe, whole ticks or none when it is full, and its end when
 * the reader goes; the tuio output's bundle over loopback, normalised as
 * the tuio input reads it.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include <sys/types.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <netinet/in.h>
#include <arpa/inet.h>

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "output.h"
#include "session.h"

#define PI 3.14159265358979323846

/* A fake output: keeps the last frame, and ends on its third tick. */
static struct output_frame fake_last;
static struct pm_pose fake_reactors[SESSION_REACTORS_MAX];

static int
fake_open(struct output *out, const char *options, char *err, size_t len)
{
	(void)out, (void)options, (void)err, (void)len;
	return 0;
}

static int
fake_write(struct output *out, const struct output_frame *f)
{
	fake_last = *f;
	memcpy(fake_reactors, f->reactor, f->nreactors * sizeof *f->reactor);
	fake_last.reactor = fake_reactors;
	if (out->ticks + 1 < 3)
		return 0;
	snprintf(out->message, sizeof out->message, "gone");
	return -1;
}

static const struct output_ops fake_ops = {
	.name = "fake", .open = fake_open, .write = fake_write,
};

static void
test_session_feeds_and_says_an_end_once(void **state)
{
	struct session s;
	struct output out[2] = { { .ops = &fake_ops }, { .ops = &fake_ops } };
	struct pm_pose m = { 1, 2, 0.5 }, r = { 3, 4, -1 };
	struct pm_pose more[2] = { { 5, 6, 0 }, { 7, 8, 1 } };
	const char *said[5];

	(void)state;
	session_init(&s, 40, 100, 60);
	session_outputs(&s, out, 2);
	session_lost(&s, 1);
	for (int t = 0; t < 5; t++)
		said[t] = session_show(&s, &m, &r, more, 2);
	assert_true(fake_last.main.x == 1 && fake_last.main.dir == 0.5);
	assert_false(fake_last.main_lost);
	assert_true(fake_last.reactor_lost);
	assert_int_equal(fake_last.nreactors, 3);
	assert_true(fake_last.reactor[0].x == 3 && fake_last.reactor[2].y == 8);
	/* Both end on the third tick: each said once, one a tick. */
	assert_null(said[0]);
	assert_null(said[1]);
	assert_string_equal(said[2], "fake: gone");
	assert_string_equal(said[3], "fake: gone");
	assert_ptr_not_equal(said[2], said[3]);
	assert_null(said[4]);
	assert_int_equal(out[0].ticks, 2);
	/* No reactor shown: none sent. */
	out[0] = (struct output){ .ops = &fake_ops };
	session_outputs(&s, out, 1);
	(void)session_show(&s, &m, NULL, NULL, 0);
	assert_int_equal(fake_last.nreactors, 0);
	session_finish(&s);
}

static char dir[] = "/tmp/test-output.XXXXXX";
static char fifo[sizeof dir + 16];

static int
make_fifo(void **state)
{
	(void)state;
	if (mkdtemp(dir) == NULL)
		return -1;
	snprintf(fifo, sizeof fifo, "%s/fifo", dir);
	signal(SIGPIPE, SIG_IGN);	/* as loop_catch_stop() does */
	return mkfifo(fifo, 0600);
}

static int
remove_fifo(void **state)
{
	(void)state;
	unlink(fifo);
	return rmdir(dir);
}

static void
test_lines_text_full_pipe_and_reader_gone(void **state)
{
	struct output out;
	struct pm_pose r = { 3.25, 4.5, -1 };
	struct output_frame f = { .main = { 1, 2.5, 0.5 }, .reactor = &r,
	    .nreactors = 1 };
	char err[256], buf[65536], spec[sizeof fifo + 8];
	ssize_t n;
	long ticks;
	int rd;

	(void)state;
	snprintf(spec, sizeof spec, "lines:%s", fifo);
	/* Nobody reads it yet: refused at once, not waited for. */
	assert_int_equal(output_open_spec(&out, spec, 100, 60, 40, err,
	    sizeof err), -1);
	assert_non_null(strstr(err, "lines: "));
	assert_non_null(strstr(err, "nobody reads it"));
	assert_true((rd = open(fifo, O_RDONLY | O_NONBLOCK)) >= 0);
	assert_int_equal(output_open_spec(&out, spec, 100, 60, 40, err,
	    sizeof err), 0);
	assert_int_equal(out.ops->write(&out, &f), 0);
	f.main_lost = 1;
	assert_int_equal(out.ops->write(&out, &f), 0);
	n = read(rd, buf, sizeof buf - 1);
	assert_true(n > 0);
	buf[n] = '\0';
	assert_string_equal(buf, "main 1.0000 2.5000 0.50000\n"
	    "reactor 3.2500 4.5000 -1.00000\n"
	    "main lost\n"
	    "reactor 3.2500 4.5000 -1.00000\n");
	/* Full: ticks dropped and counted at once, the rest whole. */
	f.main_lost = 0;
	for (ticks = 0; out.drops < 10 && ticks < 100000; ticks++)
		assert_int_equal(out.ops->write(&out, &f), 0);
	assert_int_equal(out.drops, 10);
	for (long lines = 0; (n = read(rd, buf, sizeof buf)) > 0;) {
		for (ssize_t i = 0; i < n; i++)
			lines += buf[i] == '\n';
		if (n < (ssize_t)sizeof buf)
			assert_true(lines % 2 == 0 && buf[n - 1] == '\n');
	}
	/* The reader gone: the output ends, saying so. */
	close(rd);
	assert_int_equal(out.ops->write(&out, &f), -1);
	assert_non_null(strstr(out.message, "the reader went"));
	outputs_close(&out, 1);
}

static void
test_lines_refuses_a_file(void **state)
{
	struct output out;
	char err[256], spec[sizeof dir + 32], path[sizeof dir + 16];
	FILE *fp;

	(void)state;
	snprintf(path, sizeof path, "%s/kept", dir);
	assert_non_null(fp = fopen(path, "w"));
	fputs("kept\n", fp);
	fclose(fp);
	snprintf(spec, sizeof spec, "lines:path=%s", path);
	assert_int_equal(output_open_spec(&out, spec, 100, 60, 40, err,
	    sizeof err), -1);
	assert_non_null(strstr(err, "not a named pipe"));
	/* The lines input's keep is no output's option. */
	assert_int_equal(output_open_spec(&out, "lines:path=x,keep", 100, 60,
	    40, err, sizeof err), -1);
	assert_string_equal(err, "lines: unknown option 'keep'");
	assert_int_equal(output_open_spec(&out, "", 100, 60, 40, err,
	    sizeof err), -1);
	assert_string_equal(err, "'': not an output (NAME[:OPTIONS])");
	unlink(path);
}

#ifdef HAVE_LIBLO
#include <lo/lo.h>

static uint32_t
be32(const unsigned char *p)
{
	return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 |
	    (uint32_t)p[2] << 8 | (uint32_t)p[3];
}

/* The bundle's messages in buf, each "cmd args" into text. */
static void
bundle_text(unsigned char *buf, size_t n, char *text, size_t len)
{
	size_t off = 16, used = 0;

	assert_true(n > 16 && memcmp(buf, "#bundle", 8) == 0);
	text[0] = '\0';
	while (off < n) {
		uint32_t el = be32(buf + off);
		int result = 0;
		lo_message m = lo_message_deserialise(buf + off + 4, el,
		    &result);
		lo_arg **a;
		const char *types;

		assert_non_null(m);
		assert_string_equal((char *)buf + off + 4, "/tuio/2Dobj");
		a = lo_message_get_argv(m);
		types = lo_message_get_types(m);
		/* liblo's arguments need not be aligned: copied out. */
		used += (size_t)snprintf(text + used, len - used, "%s",
		    (const char *)a[0]);
		for (int i = 1; types[i] != '\0'; i++) {
			int32_t v;
			float f;

			memcpy(&v, a[i], sizeof v);
			memcpy(&f, a[i], sizeof f);
			if (types[i] == 'i')
				used += (size_t)snprintf(text + used, len - used,
				    " %d", (int)v);
			else if (types[i] == 'f')
				used += (size_t)snprintf(text + used, len - used,
				    " %.4f", (double)f);
			else
				used += (size_t)snprintf(text + used, len - used,
				    " %s", (const char *)a[i]);
		}
		used += (size_t)snprintf(text + used, len - used, ";");
		lo_message_free(m);
		off += 4 + el;
	}
}

static void
test_tuio_bundle_normalised(void **state)
{
	struct sockaddr_in a = { .sin_family = AF_INET };
	socklen_t alen = sizeof a;
	struct output out;
	struct pm_pose r[2] = { { 50, 60, 0 }, { 100, 0, PI } };
	struct output_frame f = { .main = { 25, 15, PI / 2 }, .reactor = r,
	    .nreactors = 2 };
	unsigned char buf[4096];
	char err[256], spec[64], text[2048];
	struct pollfd p;
	ssize_t n;
	int s;

	(void)state;
	a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
	assert_true((s = socket(AF_INET, SOCK_DGRAM, 0)) >= 0);
	assert_int_equal(bind(s, (struct sockaddr *)&a, sizeof a), 0);
	assert_int_equal(getsockname(s, (struct sockaddr *)&a, &alen), 0);
	snprintf(spec, sizeof spec, "tuio:port=%d,source=lab",
	    ntohs(a.sin_port));
	assert_int_equal(output_open_spec(&out, spec, 100, 60, 40, err,
	    sizeof err), 0);
	for (int tick = 1; tick <= 2; tick++) {
		f.reactor_lost = tick == 2;
		assert_int_equal(out.ops->write(&out, &f), 0);
		p = (struct pollfd){ .fd = s, .events = POLLIN };
		assert_int_equal(poll(&p, 1, 5000), 1);
		n = recv(s, buf, sizeof buf, 0);
		bundle_text(buf, (size_t)n, text, sizeof text);
		/* y down, the angle clockwise in [0, 2 pi). */
		if (tick == 1)
			assert_string_equal(text, "source lab;alive 1 2 3;"
			    "set 1 0 0.2500 0.7500 4.7124 0.0000 0.0000 0.0000 "
			    "0.0000 0.0000;"
			    "set 2 1 0.5000 0.0000 0.0000 0.0000 0.0000 0.0000 "
			    "0.0000 0.0000;"
			    "set 3 2 1.0000 1.0000 3.1416 0.0000 0.0000 0.0000 "
			    "0.0000 0.0000;fseq 1;");
		else
			/* The reactor lost: out of alive, no set. */
			assert_string_equal(text, "source lab;alive 1 3;"
			    "set 1 0 0.2500 0.7500 4.7124 0.0000 0.0000 0.0000 "
			    "0.0000 0.0000;"
			    "set 3 2 1.0000 1.0000 3.1416 0.0000 0.0000 0.0000 "
			    "0.0000 0.0000;fseq 2;");
	}
	assert_int_equal(out.drops, 0);
	outputs_close(&out, 1);
	close(s);
}
#endif

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_session_feeds_and_says_an_end_once),
		cmocka_unit_test(test_lines_text_full_pipe_and_reader_gone),
		cmocka_unit_test(test_lines_refuses_a_file),
#ifdef HAVE_LIBLO
		cmocka_unit_test(test_tuio_bundle_normalised),
#endif
	};

	return cmocka_run_group_tests(tests, make_fifo, remove_fifo);
}
