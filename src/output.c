/* SPDX-License-Identifier: ISC */
/*
 * output.c - the table of outputs and opening one by its spec (their
 * options are parsed by the input layer's parser, input-options.c, with
 * the same wording).
 */
#include "config.h"

#include <stdio.h>
#include <string.h>

#include "input.h"
#include "output.h"

const struct output_ops *const output_backends[] = {
	&output_lines_ops,
#ifdef HAVE_LIBLO
	&output_tuio_ops,
	&output_osc_ops,
#endif
	NULL
};

const struct output_ops *
output_find(const char *name)
{
	for (const struct output_ops *const *b = output_backends; *b != NULL;
	    b++)
		if (strcmp((*b)->name, name) == 0)
			return *b;
	return NULL;
}

int
output_open_spec(struct output *out, const char *spec, double stage_w,
    double stage_h, double rate, char *err, size_t errlen)
{
	const char *options;
	char name[32], why[256];

	memset(out, 0, sizeof *out);
	if ((options = input_spec_split(spec, "output", name, sizeof name,
	    err, errlen)) == NULL)
		return -1;
	if ((out->ops = output_find(name)) == NULL) {
		snprintf(err, errlen, "%s: no such output (puppetmaster "
		    "--list-outputs lists them)", name);
		return -1;
	}
	out->stage_w = stage_w;
	out->stage_h = stage_h;
	out->rate = rate;
	if (out->ops->open(out, options, why, sizeof why) != 0) {
		snprintf(err, errlen, "%s: %s", name, why);
		out->ops = NULL;
		return -1;
	}
	return 0;
}

int
output_spec_writes_stdout(const char *spec)
{
	const struct output_ops *ops;
	const char *options;
	char name[32], err[256];

	if ((options = input_spec_split(spec, "output", name, sizeof name, err,
	    sizeof err)) == NULL || (ops = output_find(name)) == NULL)
		return 0;
	return ops->writes_stdout != NULL && ops->writes_stdout(options);
}

void
outputs_close(struct output *out, int n)
{
	for (int i = 0; i < n; i++) {
		if (out[i].ops != NULL && out[i].ops->close != NULL)
			out[i].ops->close(&out[i]);
		out[i].ops = NULL;
	}
}

void
outputs_list(void)
{
	printf("Outputs built in (--output NAME[:OPTIONS]):\n");
	for (const struct output_ops *const *b = output_backends; *b != NULL;
	    b++)
		printf("  %-8s %s\n", (*b)->name, (*b)->help);
}
