/*
 * main.c - puppetmaster(1): dispatch to a subcommand.
 */
#include "config.h"

#include <stdio.h>
#include <string.h>

#include "cmd.h"

static const struct command {
	const char *name;
	int (*run)(int, char **);
	const char *summary;
} commands[] = {
	{ "synth", cmd_synth, "synthesise a reaction to an input path" },
	{ "info", cmd_info, "summarise a take file" },
	{ "demo", cmd_demo, "run the bundled behaviour headless and report" },
	{ "bench", cmd_bench, "measure the engine's cost per step" },
	{ "trim", cmd_trim, "take the pauses out of a take" },
	{ NULL, NULL, NULL }
};

static void
usage(FILE *f)
{
	fprintf(f,
	    "Usage: puppetmaster [--ascii] [--no-color] [--takes-dir DIR] "
	    "[BEHAVIOR]\n"
	    "       puppetmaster COMMAND [OPTIONS] [ARGS]\n"
	    "Design how a character reacts to another by showing it.\n"
	    "\n"
	    "Without a command: the terminal interface, on BEHAVIOR or the\n"
	    "bundled default (press ? in it for its keys).\n"
	    "  --ascii          ASCII glyphs only (also under LANG=C, "
	    "TERM=vt100)\n"
	    "  --no-color       no colour (also when NO_COLOR is set)\n"
	    "  --takes-dir DIR  where takes are saved (default\n"
	    "                   $XDG_DATA_HOME/puppetmaster/takes)\n"
	    "\n"
	    "Commands:\n"
	    "  synth [--start X,Y,DIR] [--trace] [-o FILE] BEHAVIOR INPUT\n"
	    "        train on BEHAVIOR and write the reaction to INPUT\n"
	    "  info TAKE\n"
	    "        print a summary of a take file\n"
	    "  demo [BEHAVIOR]\n"
	    "        drive the bundled (or given) behaviour along a bundled\n"
	    "        path, headless, and print what the reactor did\n"
	    "  trim [--idle SECONDS] [--keep SECONDS] [-o FILE] TAKE\n"
	    "        shorten stretches where both characters stand still\n"
	    "  bench [--quick]\n"
	    "        time the engine: cost per step by length of training\n"
	    "        beside the plain search, N reactors per tick, memory\n"
	    "\n"

	    "  -h, --help     show this help\n"
	    "  -V, --version  show the version\n"
	    "\n"
	    "Exit status: 0 done, 1 bad input or failure, 2 usage error.\n"
	    "See puppetmaster(1) and puppetmaster-take(5).\n");
}

int
main(int argc, char **argv)
{
	if (argc < 2)
		return cmd_ui(argc, argv);
	if (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0) {
		usage(stdout);
		return 0;
	}
	if (strcmp(argv[1], "-V") == 0 || strcmp(argv[1], "--version") == 0) {
		printf("puppetmaster %s\n", PACKAGE_VERSION);
		return 0;
	}
	for (const struct command *c = commands; c->name != NULL; c++)
		if (strcmp(argv[1], c->name) == 0)
			return c->run(argc - 1, argv + 1);
	/* Not a command: options and a behaviour for the interface. */
	return cmd_ui(argc, argv);
}
