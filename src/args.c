/* SPDX-License-Identifier: ISC */
/*
 * args.c - options by table: getopt_long's arrays and --help are both
 * made from a command's struct cmd_option list (see args.h).
 */
#include "config.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "errmsg.h"
#include "cmd.h"

/* getopt_long's value for the option at index i; a short letter's is the
   letter itself. */
#define VAL(i) (0x100 + (i))
#define VAL_HELP VAL(CMD_OPTIONS_MAX)
#define VAL_VERSION VAL(CMD_OPTIONS_MAX + 1)

static const struct cmd_option common[] = {
	{ "help", 'h', NULL, "show this help" },
	{ "version", 'V', NULL, "show the version" },
	{ NULL, 0, NULL, NULL }
};

static size_t
count(const struct cmd_option *o)
{
	size_t n = 0;

	while (o != NULL && o[n].name != NULL)
		n++;
	return n;
}

static void
add(struct cmd_args *p, size_t *nl, size_t *ns, const struct cmd_option *o,
    int val)
{
	struct option *l = &p->longopts[(*nl)++];

	l->name = o->name;
	l->has_arg = o->arg != NULL ? required_argument : no_argument;
	l->flag = NULL;
	l->val = val;
	if (o->letter != 0) {
		p->shortopts[(*ns)++] = (char)o->letter;
		if (o->arg != NULL)
			p->shortopts[(*ns)++] = ':';
	}
}

void
cmd_args_start(struct cmd_args *p, const struct cmd_entry *cmd, int argc,
    char **argv)
{
	size_t n = count(cmd->options), nl = 0, ns = 0;

	memset(p, 0, sizeof *p);
	p->cmd = cmd;
	p->argc = argc;
	p->argv = argv;
	/* ':' first: a missing argument is told apart from an unknown
	   option.  No '+': options may follow operands. */
	p->shortopts[ns++] = ':';
	for (size_t i = 0; i < n && i < CMD_OPTIONS_MAX; i++)
		add(p, &nl, &ns, &cmd->options[i], VAL(i));
	add(p, &nl, &ns, &common[0], VAL_HELP);
	add(p, &nl, &ns, &common[1], VAL_VERSION);
	p->shortopts[ns] = '\0';
	memset(&p->longopts[nl], 0, sizeof p->longopts[nl]);
	opterr = 0;
	optind = 0;	/* 0, not 1: glibc starts afresh, forgetting the
			   permutation of a previous parse */
}

/* Which option getopt_long's value val stands for, or NULL. */
static const struct cmd_option *
option_of(const struct cmd_args *p, int val)
{
	size_t n = count(p->cmd->options);

	if (val == VAL_HELP || val == 'h')
		return &common[0];
	if (val == VAL_VERSION || val == 'V')
		return &common[1];
	if (val >= VAL(0) && val < VAL((int)n))
		return &p->cmd->options[val - VAL(0)];
	for (size_t i = 0; i < n && val != 0; i++)
		if (p->cmd->options[i].letter == val)
			return &p->cmd->options[i];
	return NULL;
}

static int
usage_error(struct cmd_args *p, const char *what, const char *name)
{
	const char *cmd = p->cmd->name;

	p->status = cmd_usage_error(cmd, "%s '%s'", what, name);
	return CMD_ARGS_EXIT;
}

int
cmd_args_next(struct cmd_args *p)
{
	const struct cmd_option *o;
	char opt[64] = "";
	int c;

	p->arg = NULL;
	c = getopt_long(p->argc, p->argv, p->shortopts, p->longopts, NULL);
	if (c == -1) {
		p->rest = p->argv + optind;
		p->nrest = p->argc - optind;
		return CMD_ARGS_DONE;
	}
	if (c == ':' || c == '?') {
		o = option_of(p, optopt);
		if (o != NULL && o->letter == optopt)
			snprintf(opt, sizeof opt, "-%c", optopt);
		else if (o != NULL)
			snprintf(opt, sizeof opt, "--%s", o->name);
		else if (optopt != 0)
			snprintf(opt, sizeof opt, "-%c", optopt);
		if (c == ':')
			return usage_error(p, "an argument is missing after",
			    opt);
		if (o != NULL)
			return usage_error(p, "no argument goes with", opt);
		return usage_error(p, "unknown option", optopt != 0 ? opt :
		    p->argv[optind - 1]);
	}
	if (c == VAL_HELP || c == 'h') {
		cmd_args_help(stdout, p->cmd);
		return CMD_ARGS_EXIT;
	}
	if (c == VAL_VERSION || c == 'V') {
		/* As GNU programs say it; the licence is COPYING's. */
		printf("puppetmaster %s\n"
		    "Copyright (c) 2026 the Puppet Master authors.\n"
		    "License ISC: the ISC licence, in the file COPYING.\n"
		    "This is free software: you are free to change and "
		    "redistribute it.\n"
		    "There is NO WARRANTY, to the extent permitted by law.\n",
		    PACKAGE_VERSION);
		if (PM_HOMEPAGE[0] != '\0')
			printf("Home page: %s\n", PM_HOMEPAGE);
		return CMD_ARGS_EXIT;
	}
	o = option_of(p, c);
	p->arg = optarg;
	return (int)(o - p->cmd->options);
}

void
cmd_args_usage(FILE *f, const struct cmd_entry *cmd)
{
	if (cmd->name != NULL)
		fprintf(f, "%s ", cmd->name);
	fprintf(f, "[OPTIONS]%s%s", cmd->usage[0] != '\0' ? " " : "",
	    cmd->usage);
}

int
cmd_columns(void)
{
	const char *c = getenv("COLUMNS");
	char *end;
	long n;

	if (c == NULL || *c == '\0')
		return 80;
	n = strtol(c, &end, 10);
	return *end == '\0' && n >= 20 && n <= 1000 ? (int)n : 80;
}

void
cmd_wrap(FILE *f, const char *text, int col, int indent)
{
	int width = cmd_columns(), first = 1;
	const char *s = text;

	while (*s != '\0') {
		size_t sp = strspn(s, " "), w;

		if (*s == '\n') {
			fprintf(f, "\n%*s", indent, "");
			col = indent;
			first = 1;
			s++;
			continue;
		}
		/* A list without spaces breaks after its commas. */
		w = strcspn(s + sp, " \n,");
		if (s[sp + w] == ',')
			w++;
		/* A word that does not fit goes on the next line. */
		if (!first && col + (int)sp + errmsg_columns(s + sp, w) > width) {
			fprintf(f, "\n%*s", indent, "");
			col = indent;
			s += sp;
			sp = 0;
		}
		fprintf(f, "%.*s", (int)(sp + w), s);
		col += (int)sp + errmsg_columns(s + sp, w);
		s += sp + w;
		first = 0;
	}
	fputc('\n', f);
}

void
cmd_wrapf(FILE *f, int indent, const char *fmt, ...)
{
	char buf[2048];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	cmd_wrap(f, buf, 0, indent);
}

/* Text with '\n' in it at column indent, wrapped, each further line
   indented as much. */
static void
print_lines(FILE *f, const char *text, int indent)
{
	cmd_wrap(f, text, indent, indent);
}

/* "  -o, --output FILE" or "      --trace", as it heads a help line. */
static int
option_head(char *buf, size_t len, const struct cmd_option *o)
{
	char letter[8] = "    ";

	if (o->letter != 0)
		snprintf(letter, sizeof letter, "-%c, ", o->letter);
	return snprintf(buf, len, "  %s--%s%s%s", letter, o->name,
	    o->arg != NULL ? " " : "", o->arg != NULL ? o->arg : "");
}

#define HELP_COLUMN 26	/* where the help text starts */

static void
print_options(FILE *f, const struct cmd_option *o)
{
	char head[128];

	for (; o != NULL && o->name != NULL; o++) {
		if (option_head(head, sizeof head, o) >= HELP_COLUMN - 1)
			fprintf(f, "%s\n%*s", head, HELP_COLUMN, "");
		else
			fprintf(f, "%-*s", HELP_COLUMN, head);
		print_lines(f, o->help, HELP_COLUMN);
	}
}

void
cmd_args_help(FILE *f, const struct cmd_entry *cmd)
{
	fputs("Usage: puppetmaster ", f);
	cmd_args_usage(f, cmd);
	fputc('\n', f);
	print_lines(f, cmd->summary, 0);
	fputs("\nOptions:\n", f);
	print_options(f, cmd->options);
	print_options(f, common);
	if (cmd->more_help != NULL)
		cmd->more_help(f);
}

void
cmd_args_list(FILE *f, const struct cmd_entry *const *cmds)
{
	for (; *cmds != NULL; cmds++) {
		fputs("  puppetmaster ", f);
		cmd_args_usage(f, *cmds);
		fputs("\n        ", f);
		print_lines(f, (*cmds)->summary, 8);
	}
}
