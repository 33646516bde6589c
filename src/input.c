/* SPDX-License-Identifier: ISC */
/*
 * input.c - the table of input backends and opening one by its spec
 * (the backends' shared option parsing is in input-options.c, so the
 * backends never call back into the file that lists them).
 */
#include "config.h"

#include <stdio.h>
#include <string.h>

#include "input.h"

const struct input_ops *const input_backends[] = {
#ifdef HAVE_INTERFACE
	&input_curses_ops,
#endif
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
	const char *options;
	char name[32], why[256];

	memset(in, 0, sizeof *in);
	if ((options = input_spec_split(spec, "input", name, sizeof name, err,
	    errlen)) == NULL)
		return -1;
	if ((in->ops = input_find(name)) == NULL) {
		snprintf(err, errlen, "%s: no such input (puppetmaster "
		    "--list-inputs lists them)", name);
		return -1;
	}
	in->stage_w = stage_w;
	in->stage_h = stage_h;
	in->rate = rate;
	if (in->ops->open(in, options, why, sizeof why) != 0) {
		snprintf(err, errlen, "%s: %s", name, why);
		return -1;
	}
	return 0;
}

enum input_source
input_spec_source(const char *spec)
{
	const struct input_ops *ops;
	const char *options;
	char name[32], err[256];

	if ((options = input_spec_split(spec, "input", name, sizeof name, err,
	    sizeof err)) == NULL || (ops = input_find(name)) == NULL)
		return INPUT_ELSEWHERE;
	if (ops->terminal)
		return INPUT_TERMINAL;
	if (ops->reads_stdin != NULL && ops->reads_stdin(options))
		return INPUT_STDIN;
	return INPUT_ELSEWHERE;
}
