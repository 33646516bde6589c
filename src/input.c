/*
 * input.c - the table of input backends, and what they share: opening by
 * spec and reading "key=value" options.
 */
#include "config.h"

#include <stdio.h>
#include <string.h>

#include "input.h"

const struct input_ops *const input_backends[] = {
	&input_curses_ops,
	&input_script_ops,
	&input_lines_ops,
#ifdef HAVE_INPUT_TUIO
	&input_tuio_ops,
#endif
#ifdef HAVE_INPUT_GPIO
	&input_gpio_ops,
#endif
	NULL
};

const struct input_ops *
input_find(const char *name)
{
	for (const struct input_ops *const *b = input_backends; *b != NULL;
	    b++)
		if (strcmp((*b)->name, name) == 0)
			return *b;
	return NULL;
}

int
input_open_spec(struct input *in, const char *spec, double stage_w,
    double stage_h, double rate, char *err, size_t errlen)
{
	const char *colon = strchr(spec, ':');
	size_t n = colon != NULL ? (size_t)(colon - spec) : strlen(spec);
	char name[32], why[256];

	memset(in, 0, sizeof *in);
	if (n == 0 || n >= sizeof name) {
		snprintf(err, errlen, "'%s': not an input (NAME[:OPTIONS])",
		    spec);
		return -1;
	}
	memcpy(name, spec, n);
	name[n] = '\0';
	if ((in->ops = input_find(name)) == NULL) {
		snprintf(err, errlen, "%s: no such input (puppetmaster "
		    "--list-inputs lists them)", name);
		return -1;
	}
	in->stage_w = stage_w;
	in->stage_h = stage_h;
	in->rate = rate;
	if (in->ops->open(in, colon != NULL ? colon + 1 : "", why,
	    sizeof why) != 0) {
		snprintf(err, errlen, "%s: %s", name, why);
		return -1;
	}
	return 0;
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
