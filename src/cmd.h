/* SPDX-License-Identifier: ISC */
/*
 * cmd.h - the subcommands of puppetmaster(1).  Each takes the arguments
 * after its name (argv[0] is the subcommand) and returns the exit status:
 * 0 done, 1 bad input or failure (a one-line message already printed),
 * 2 usage error.
 */
#ifndef CMD_H
#define CMD_H

#include <stddef.h>

#include <stdio.h>

#include "args.h"
#include "take.h"

#define EXIT_USAGE 2

/* The commands, each in its cmd-NAME.c; the interface is no command. */
extern const struct cmd_entry cmd_synth_entry, cmd_info_entry,
    cmd_demo_entry, cmd_trim_entry, cmd_bench_entry, cmd_plot_entry, cmd_tune_entry,
    cmd_ui_entry;

/* Every command, NULL-terminated (commands.c). */
extern const struct cmd_entry *const cmd_table[];

/* The command called name, or NULL. */
const struct cmd_entry *cmd_find(const char *name);

/* "synth, info, ...": the commands' names, for messages. */
void cmd_list_names(FILE *f);

/* Print "puppetmaster: " and a formatted message on stderr (cmd.c). */
void cmd_error(const char *fmt, ...)
    __attribute__((format(printf, 1, 2)));

/*
 * A usage error for command cmd (NULL: the interface): the message and
 * a hint, on stderr; returns EXIT_USAGE.
 */
int cmd_usage_error(const char *cmd, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/*
 * The path of a bundled data file: from data/ in the source tree when the
 * program runs from its build tree, else from the installed data
 * directory; $PUPPETMASTER_DATADIR overrides both.  Returns buf.
 */
char *datadir_path(const char *name, char *buf, size_t len);
/*
 * datadir_path(), then datadir_check(): 0 if the file at path is there to
 * read, else -1 and one line saying how to get the bundled takes.
 */
int datadir_find(const char *name, char *buf, size_t len);
int datadir_check(const char *path);

/*
 * Read a take that must be a behaviour (reactor columns present) and
 * with at least a window of rows; prints the error and returns -1.
 */
int cmd_load_behavior(const char *path, struct take *t);

/*
 * Train behaviour t, loaded from path, as take_train_tuned(); a take
 * that asked for tuning and could not have it says why on standard
 * error (it trains on the defaults).
 */
enum pm_error cmd_train(const struct take *t, const char *path,
    unsigned flags, struct pm_behavior **out);

/* Read a take used as the main character's input; -1 on error. */
int cmd_load_input(const char *path, struct take *t);

/*
 * Train on each of the nbeh behaviours and drive the main character
 * along in: fills out (rate, stage and times of in; name of the first
 * behaviour; main of in; the first reactor, and the others as extra
 * reactors; the first's trace columns if trace).  start, if not NULL,
 * places the first reactor.  Several reactors are kept spacing world
 * units apart.  train_flags are take_train()'s (TAKE_TRAIN_PLAIN for the
 * plain search, TAKE_TRAIN_PAPER for the paper's parameters).  Prints the
 * error and returns -1 on failure.
 */
int cmd_synthesize(const struct take *beh, const char *const *beh_path,
    size_t nbeh, const struct take *in, const char *in_path,
    const struct pm_pose *start, int trace, double spacing,
    unsigned train_flags,
    struct take *out);

/* Reactors closer than this are pushed apart, world units. */
#define DEFAULT_SPACING 3.0

/* The bundled default behaviour's file name in the data directory. */
#define DEFAULT_BEHAVIOR "stalker.take"

#endif
