/*
 * main.c - puppetmaster(1): dispatch to a subcommand.
 */
#include "config.h"

#include <stdarg.h>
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
	{ NULL, NULL, NULL }
};

static void
usage(FILE *f)
{
	fprintf(f,
	    "Usage: puppetmaster [COMMAND] [OPTIONS] [ARGS]\n"
	    "Design how a character reacts to another by showing it.\n"
	    "\n"
	    "Commands:\n"
	    "  synth [--start X,Y,DIR] [--trace] [-o FILE] BEHAVIOR INPUT\n"
	    "        train on BEHAVIOR and write the reaction to INPUT\n"
	    "  info TAKE\n"
	    "        print a summary of a take file\n"
	    "  demo [BEHAVIOR]\n"
	    "        drive the bundled (or given) behaviour along a bundled\n"
	    "        path, headless, and print what the reactor did\n"
	    "\n"
	    "With no command, puppetmaster runs the demo (the terminal\n"
	    "interface is not built yet).\n"
	    "\n"
	    "  -h, --help     show this help\n"
	    "  -V, --version  show the version\n"
	    "\n"
	    "Exit status: 0 done, 1 bad input or failure, 2 usage error.\n"
	    "See puppetmaster(1) and puppetmaster-take(5).\n");
}

void
cmd_error(const char *fmt, ...)
{
	va_list ap;

	fputs("puppetmaster: ", stderr);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
}

int
cmd_usage_error(const char *cmd, const char *fmt, ...)
{
	va_list ap;

	fprintf(stderr, "puppetmaster %s: ", cmd);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, "\nTry 'puppetmaster --help'.\n");
	return EXIT_USAGE;
}

int
main(int argc, char **argv)
{
	if (argc < 2) {
		char *demo[] = { "demo", NULL };

		return cmd_demo(1, demo);
	}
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
	fprintf(stderr, "puppetmaster: unknown command '%s'\n"
	    "Try 'puppetmaster --help'.\n", argv[1]);
	return EXIT_USAGE;
}
