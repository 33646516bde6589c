/* SPDX-License-Identifier: ISC */
/*
 * input-options.c - reading an input spec's "key=value,..." options, for
 * every backend (input.h), and the outputs' (output.h) alike.
 */
#include "config.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input.h"

const char *
input_spec_split(const char *spec, const char *what, char *name,
    size_t len, char *err, size_t errlen)
{
	const char *colon = strchr(spec, ':');
	size_t n = colon != NULL ? (size_t)(colon - spec) : strlen(spec);

	if (n == 0 || n >= len) {
		snprintf(err, errlen, "'%s': not an %s (NAME[:OPTIONS])", spec,
		    what);
		return NULL;
	}
	memcpy(name, spec, n);
	name[n] = '\0';
	return colon != NULL ? colon + 1 : "";
}

/* Walk "k=v,k=v": the next item's key and value spans, or 0 at the end. */
static int
next_item(const char **p, const char **k, size_t *klen, const char **v,
    size_t *vlen)
{
	const char *s = *p, *end, *eq;

	while (*s == ',')
		s++;
	if (*s == '\0')
		return 0;
	end = strchr(s, ',');
	if (end == NULL)
		end = s + strlen(s);
	eq = memchr(s, '=', (size_t)(end - s));
	*k = s;
	*klen = (size_t)((eq != NULL ? eq : end) - s);
	*v = eq != NULL ? eq + 1 : "1";
	*vlen = eq != NULL ? (size_t)(end - eq - 1) : 1;
	*p = end;
	return 1;
}

/* Whether the key of klen bytes at k is in the NULL-terminated list. */
static int
is_known(const char *const *known, const char *k, size_t klen)
{
	for (const char *const *q = known; *q != NULL; q++)
		if (strlen(*q) == klen && strncmp(*q, k, klen) == 0)
			return 1;
	return 0;
}

int
input_option(const char *options, const char *key, char *buf, size_t len)
{
	const char *p = options, *k, *v;
	size_t klen, vlen;
	int found = 0;

	/* The last of a repeated key wins, as on a command line. */
	while (next_item(&p, &k, &klen, &v, &vlen)) {
		if (klen != strlen(key) || strncmp(k, key, klen) != 0)
			continue;
		if (vlen >= len)
			return -1;
		memcpy(buf, v, vlen);
		buf[vlen] = '\0';
		found = 1;
	}
	return found;
}

int
input_options_check(const char *options, const char *const *known,
    char *err, size_t errlen)
{
	const char *p = options, *k, *v;
	size_t klen, vlen;

	while (next_item(&p, &k, &klen, &v, &vlen)) {
		if (!is_known(known, k, klen)) {
			snprintf(err, errlen, "unknown option '%.*s'",
			    (int)klen, k);
			return -1;
		}
	}
	return 0;
}

int
input_options_main(const char *options, const char *const *known,
    const char *key, char *buf, size_t len, char *err, size_t errlen)
{
	const char *p = options, *k, *v;
	size_t klen, vlen;
	char seen[1];
	int found;

	/* A bare first item that is not a flag is the value of key. */
	if (next_item(&p, &k, &klen, &v, &vlen) && k + klen == p &&
	    !is_known(known, k, klen)) {
		if (input_options_check(p, known, err, errlen) != 0)
			return -1;
		if (input_option(p, key, seen, sizeof seen) != 0) {
			snprintf(err, errlen, "%s given twice", key);
			return -1;
		}
		found = klen < len ? 1 : -1;
		if (found == 1) {
			memcpy(buf, k, klen);
			buf[klen] = '\0';
		}
	} else {
		if (input_options_check(options, known, err, errlen) != 0)
			return -1;
		found = input_option(options, key, buf, len);
	}
	if (found < 0)
		snprintf(err, errlen, "%s is too long", key);
	return found;
}

int
input_options_empty(const char *options, char *key, size_t len)
{
	const char *p = options, *k, *v;
	size_t klen, vlen;

	while (next_item(&p, &k, &klen, &v, &vlen))
		if (vlen == 0) {
			snprintf(key, len, "%.*s", (int)klen, k);
			return 1;
		}
	return 0;
}

int
input_options_main_absent(const char *options, const char *const *known,
    const char *key)
{
	char buf[4096], err[256];

	return input_options_main(options, known, key, buf, sizeof buf, err,
	    sizeof err) == 0;
}

int
input_option_string(const char *options, const char *key, const char *def,
    char *buf, size_t len, char *err, size_t errlen)
{
	switch (input_option(options, key, buf, len)) {
	case 1:
		return 0;
	case 0:
		snprintf(buf, len, "%s", def);
		return 0;
	default:
		snprintf(err, errlen, "%s: value too long", key);
		return -1;
	}
}

int
input_option_number(const char *options, const char *key, double def,
    double lo, int lo_in, double hi, double *v, char *err, size_t errlen)
{
	char buf[64], *end = buf;
	int r = input_option(options, key, buf, sizeof buf);

	*v = def;
	if (r == 0)
		return 0;
	errno = 0;
	if (r > 0)
		*v = strtod(buf, &end);
	if (r < 0 || buf[0] == '\0' || *end != '\0' || errno != 0 ||
	    !isfinite(*v) || *v < lo || (*v == lo && !lo_in) || *v > hi) {
		if (hi == HUGE_VAL)
			snprintf(err, errlen, "%s '%s': not a number %s %g", key,
			    r < 0 ? "(too long)" : buf,
			    lo_in ? "of at least" : "above", lo);
		else
			snprintf(err, errlen, "%s '%s': not a number %s %g to "
			    "%g", key, r < 0 ? "(too long)" : buf,
			    lo_in ? "from" : "above", lo, hi);
		*v = def;
		return -1;
	}
	return 0;
}

int
input_parse_long(const char *s, long lo, long hi, long *v)
{
	char *end;

	errno = 0;
	*v = strtol(s, &end, 10);
	if (*s == '\0' || *end != '\0' || errno != 0 || *v < lo || *v > hi)
		return -1;
	return 0;
}
