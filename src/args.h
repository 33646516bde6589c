/* SPDX-License-Identifier: ISC */
/*
 * args.h - a command's options as one table that both the parser and
 * --help read, so the two cannot disagree (tmux's cmd_entry is the model).
 *
 * The parser is getopt_long, GNU style: options and operands in any
 * order, "--" ends the options, long names may be shortened while they
 * stay unambiguous.  Every command takes -h/--help and -V/--version.
 *
 * Call order:
 *	cmd_args_start(&p, &entry, argc, argv);
 *	while ((i = cmd_args_next(&p)) >= 0)
 *		switch (i) { ... p.arg is the option's argument ... }
 *	if (i == CMD_ARGS_EXIT)
 *		return p.status;	(help or version printed, or a
 *					 usage error reported)
 *	the operands are p.rest[0 .. p.nrest - 1]
 */
#ifndef ARGS_H
#define ARGS_H

#include <getopt.h>
#include <stdio.h>

/* One option.  A table of them ends with an entry whose name is NULL. */
struct cmd_option {
	const char *name;	/* the long name, without "--" */
	int letter;		/* its short letter, or 0 for none */
	const char *arg;	/* the argument's name, or NULL for a flag */
	const char *help;	/* what it does; a '\n' continues the text on
				   a further line */
};

/* One command: "puppetmaster NAME [OPTIONS] USAGE". */
struct cmd_entry {
	const char *name;	/* NULL for the interface (no command) */
	int (*run)(int argc, char **argv);
	const char *usage;	/* the operands, as "BEHAVIOR INPUT" */
	const char *summary;	/* what it does; '\n' as in help */
	const struct cmd_option *options;	/* NULL for none */
	void (*more_help)(FILE *f);	/* printed after the options, or NULL */
};

#define CMD_OPTIONS_MAX 32	/* options in one table */
#define CMD_ARGS_DONE (-1)	/* no more options */
#define CMD_ARGS_EXIT (-2)	/* the command ends with status p.status */

struct cmd_args {
	const struct cmd_entry *cmd;
	int argc;
	char **argv;
	const char *arg;	/* the argument of the option just returned */
	int status;		/* the exit status, after CMD_ARGS_EXIT */
	char **rest;		/* the operands, after CMD_ARGS_DONE */
	int nrest;
	struct option longopts[CMD_OPTIONS_MAX + 3];
	char shortopts[2 * (CMD_OPTIONS_MAX + 2) + 2];
};

/* Parse argv (argv[0] is the command's name) by cmd's table. */
void cmd_args_start(struct cmd_args *p, const struct cmd_entry *cmd,
    int argc, char **argv);

/*
 * The next option, as its index in cmd->options; or CMD_ARGS_DONE (the
 * operands are then in p->rest); or CMD_ARGS_EXIT: --help or --version
 * was printed on standard output (p->status 0), or a usage error on
 * standard error (p->status 2).
 */
int cmd_args_next(struct cmd_args *p);

/* A command's --help: usage, summary, options, then more_help. */
void cmd_args_help(FILE *f, const struct cmd_entry *cmd);

/* The usage line's part after "puppetmaster": "synth [OPTIONS] ...". */
void cmd_args_usage(FILE *f, const struct cmd_entry *cmd);

/* Each command's usage line and summary, for the top-level --help. */
void cmd_args_list(FILE *f, const struct cmd_entry *const *cmds);

/* The output's width: $COLUMNS if it is a number from 20 on, else 80. */
int cmd_columns(void);

/*
 * Print text at column col of a line, its words wrapped at
 * cmd_columns() (a UTF-8 character a column), each further line, and
 * each after a '\n' in text, indented by indent columns; ends the line.
 * A word longer than a line is not cut.
 */
void cmd_wrap(FILE *f, const char *text, int col, int indent);

/* The same, formatted, from the start of a line. */
void cmd_wrapf(FILE *f, int indent, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
