/* SPDX-License-Identifier: ISC */
/*
 * fuzz-take.c - the take reader, # param: lines and all, under a fuzzer.
 *
 * LLVMFuzzerTestOneInput() reads its bytes as a take through the real
 * reader and checks what every take it accepts must hold: rows, finite
 * poses within the stage's limit, parameters the engine takes, and that
 * it writes and reads back to the same rows.  A break is an abort().
 *
 * With libFuzzer and the sanitizers (clang): make fuzz, then
 *	tests/fuzz-take-libfuzzer -max_total_time=60 CORPUS data/
 * Without (make check): a main() runs the target over the seeds in
 * $TOP_SRCDIR/data and its own, and over a fixed set of mutations of
 * them, so the target is built and run on every check and cannot rot.
 */
#include "config.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "take.h"
#include "take-train.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static long accepted;		/* inputs the reader took */

#define CHECK(c) do {							\
	if (!(c)) {							\
		fprintf(stderr, "fuzz-take: %s:%d: %s\n", __FILE__,	\
		    __LINE__, #c);					\
		abort();						\
	}								\
} while (0)

static void
check_pose(const struct pm_pose *p)
{
	CHECK(isfinite(p->x) && isfinite(p->y) && isfinite(p->dir));
	CHECK(fabs(p->x) <= TAKE_STAGE_MAX && fabs(p->y) <= TAKE_STAGE_MAX);
}

/* What an accepted take holds, and that it reads back as written. */
static void
check_take(const struct take *t)
{
	struct pm_params p;
	struct take back;
	char err[512], *buf = NULL;
	size_t len = 0;
	FILE *f;

	CHECK(t->n > 0 && t->main != NULL);
	for (size_t i = 0; i < t->n; i++) {
		check_pose(&t->main[i]);
		if (t->reactor != NULL)
			check_pose(&t->reactor[i]);
	}
	take_params(t, 0, &p);
	CHECK(pm_params_check(&p) == PM_OK);
	CHECK(take_check(t, err, sizeof err) == 0);

	CHECK((f = open_memstream(&buf, &len)) != NULL);
	CHECK(take_write_stream(f, t) == 0);
	CHECK(fclose(f) == 0);
	CHECK((f = fmemopen(buf, len, "r")) != NULL);
	CHECK(take_read_stream(f, "back", &back, err, sizeof err) == 0);
	fclose(f);
	free(buf);
	CHECK(back.n == t->n && back.nparam == t->nparam);
	CHECK((back.reactor != NULL) == (t->reactor != NULL));
	take_free(&back);
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct take t;
	char err[512];
	FILE *f;
	int rc;

	/* fmemopen() wants a byte; an empty take is one empty line. */
	if (size == 0)
		data = (const uint8_t *)"\n", size = 1;
	if ((f = fmemopen((void *)(uintptr_t)data, size, "r")) == NULL)
		return 0;
	rc = take_read_stream(f, "fuzz", &t, err, sizeof err);
	fclose(f);
	/* One line, naming the stream, whatever the outcome. */
	CHECK(strchr(err, '\n') == NULL);
	if (rc != 0) {
		CHECK(rc == -1 && t.n == 0 && t.main == NULL);
		CHECK(strncmp(err, "fuzz", 4) == 0);
		return 0;
	}
	CHECK(err[0] == '\0' || strncmp(err, "fuzz:", 5) == 0);
	check_take(&t);
	take_free(&t);
	accepted++;
	return 0;
}

#ifndef FUZZ_LIBFUZZER
#define SEED_MAX	8192	/* bytes of a seed file mutated */
#define MUTATIONS	5000

/* Seeds of their own: # param: lines, bounds, a cut last row. */
static const char *const own_seeds[] = {
	"# puppetmaster take v1\n# rate: 40\n# param: smooth 2\n"
	"# param: balance_kmax 50\n# param: balance_k0 3\n"
	"# tuned: 0.1 0.2 25\n"
	"t,main_x,main_y,main_dir,reactor_x,reactor_y,reactor_dir,lost\n"
	"0.000,50,30,0,60,30,3,0\n0.025,50.5,30,0,60,30,3,1\n"
	"0.050,51,30,0,60,30,3,0\n0.075,51.5,30",
	"# param: units -1\n# param: reaction 0\n# stage: 1000000 60\n"
	"t,main_x,main_y,main_dir\n0,-1000000,1000000,1e300\n"
	"0.025,1e6,-1e6,-3\n",
};

/* Tokens a mutation puts in: the format's bytes, words and edges. */
static const char *const tokens[] = {
	",", "\n", "\r\n", "#", ".", "-", "e", " ", ":", "0", "9",
	"# param: ", "balance_k0 ", "balance_kmax ", "smooth ", "units ",
	"window ", "1e9", "1000001", "3.4e38", "-1e-9", "nan", "inf",
	"# rate: ", "# stage: ", "# tuned: ", "reactor_x,", "lost",
};

/* A fixed sequence, so every check runs the same inputs. */
static uint32_t
next(uint32_t *s)
{
	*s ^= *s << 13;
	*s ^= *s >> 17;
	*s ^= *s << 5;
	return *s;
}

/* One to four edits of buf (len bytes, room cap) in place. */
static size_t
mutate(char *buf, size_t len, size_t cap, uint32_t *s)
{
	int edits = 1 + (int)(next(s) % 4);

	while (edits-- > 0 && len > 0) {
		size_t pos = next(s) % len, n;
		const char *tok;

		switch (next(s) % 5) {
		case 0:		/* any byte */
			buf[pos] = (char)(next(s) & 0xff);
			break;
		case 1:		/* a token in */
			tok = tokens[next(s) % (sizeof tokens /
			    sizeof tokens[0])];
			n = strlen(tok);
			if (len + n > cap)
				break;
			memmove(buf + pos + n, buf + pos, len - pos);
			memcpy(buf + pos, tok, n);
			len += n;
			break;
		case 2:		/* a run out */
			n = 1 + next(s) % 16;
			if (n > len - pos)
				n = len - pos;
			memmove(buf + pos, buf + pos + n, len - pos - n);
			len -= n;
			break;
		case 3:		/* a line again */
			n = 1 + next(s) % 64;
			if (n > len - pos)
				n = len - pos;
			if (len + n > cap)
				break;
			memmove(buf + pos + n, buf + pos, len - pos);
			len += n;
			break;
		default:	/* cut short, as a full disk does */
			len = pos;
			break;
		}
	}
	return len;
}

/* The first SEED_MAX bytes of a file; 0 if it cannot be read. */
static size_t
read_seed(const char *path, char *buf)
{
	FILE *f = fopen(path, "r");
	size_t n;

	if (f == NULL)
		return 0;
	n = fread(buf, 1, SEED_MAX, f);
	fclose(f);
	return n;
}

int
main(void)
{
	static const char *const files[] = {
		"stalker.take", "walk.take", "bully.take",
	};
	enum { NFILES = sizeof files / sizeof files[0],
	    NOWN = sizeof own_seeds / sizeof own_seeds[0] };
	static char seed[NFILES + NOWN][SEED_MAX];
	static char buf[SEED_MAX * 2];
	size_t seedlen[NFILES + NOWN], nseed = 0;
	const char *top = getenv("TOP_SRCDIR");
	char path[4096];
	uint32_t s = 0x5eed2026;

	for (size_t i = 0; i < NFILES; i++) {
		snprintf(path, sizeof path, "%s/data/%s", top != NULL ? top :
		    ".", files[i]);
		if ((seedlen[nseed] = read_seed(path, seed[nseed])) == 0) {
			fprintf(stderr, "fuzz-take: %s: cannot read\n", path);
			return 1;
		}
		nseed++;
	}
	for (size_t i = 0; i < NOWN; i++) {
		seedlen[nseed] = strlen(own_seeds[i]);
		memcpy(seed[nseed++], own_seeds[i], strlen(own_seeds[i]));
	}
	for (size_t i = 0; i < nseed; i++)
		LLVMFuzzerTestOneInput((const uint8_t *)seed[i], seedlen[i]);
	for (int m = 0; m < MUTATIONS; m++) {
		size_t k = next(&s) % nseed, len;

		memcpy(buf, seed[k], seedlen[k]);
		len = mutate(buf, seedlen[k], sizeof buf, &s);
		LLVMFuzzerTestOneInput((const uint8_t *)buf, len);
	}
	printf("fuzz-take: %zu seeds and %d mutations read, %ld taken\n",
	    nseed, MUTATIONS, accepted);
	/* Both ways, or the mutations test nothing. */
	return accepted > (long)nseed && accepted < MUTATIONS ? 0 : 1;
}
#endif
