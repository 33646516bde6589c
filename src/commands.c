/* SPDX-License-Identifier: ISC */
/*
 * commands.c - the commands of puppetmaster(1): one line each.  Each
 * command's name, function, usage, summary and options are its
 * struct cmd_entry, in its own cmd-*.c.
 */
#include "config.h"

#include <string.h>

#include "cmd.h"

const struct cmd_entry *const cmd_table[] = {
	&cmd_synth_entry,
	&cmd_info_entry,
	&cmd_demo_entry,
	&cmd_trim_entry,
	&cmd_tune_entry,
	&cmd_bench_entry,
	&cmd_plot_entry,
	NULL
};

const struct cmd_entry *
cmd_find(const char *name)
{
	for (const struct cmd_entry *const *c = cmd_table; *c != NULL; c++)
		if (strcmp((*c)->name, name) == 0)
			return *c;
	return NULL;
}

void
cmd_list_names(FILE *f)
{
	for (const struct cmd_entry *const *c = cmd_table; *c != NULL; c++)
		fprintf(f, "%s%s", c == cmd_table ? "" : ", ", (*c)->name);
}
