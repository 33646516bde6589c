/* SPDX-License-Identifier: ISC */
/*
 * input-options.c - reading an input spec's "key=value,..." options, for
 * every backend (input.h).
 */
#include "config.h"

#include <stdio.h>
#include <string.h>

#include "input.h"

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
		int ok = 0;

		for (const char *const *q = known; *q != NULL && !ok; q++)
			ok = strlen(*q) == klen && strncmp(*q, k, klen) == 0;
		if (!ok) {
			snprintf(err, errlen, "unknown option '%.*s'",
			    (int)klen, k);
			return -1;
		}
	}
	return 0;
}
