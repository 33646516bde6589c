/*
 * cmd-ui.c - puppetmaster [OPTIONS] [BEHAVIOR]: the terminal interface.
 */
#include "config.h"

#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include <stdlib.h>

#include "app.h"
#include "cmd.h"
#include "input.h"
#include "live.h"
#include "ui.h"

static void
list_inputs(void)
{
	printf("Inputs built in (--input NAME[:OPTIONS]):\n");
	for (const struct input_ops *const *b = input_backends; *b != NULL;
	    b++)
		printf("  %-8s %s\n", (*b)->name, (*b)->help);
}

/* A duration in seconds: a finite number above 0. */
static int
parse_seconds(const char *s, double *out)
{
	char *end;

	*out = strtod(s, &end);
	return end != s && *end == '\0' && *out > 0 && *out < 1e7 ? 0 : -1;
}

int
cmd_ui(int argc, char **argv)
{
	static const struct option longopts[] = {
		{ "ascii", no_argument, NULL, 'a' },
		{ "no-color", no_argument, NULL, 'C' },
		{ "takes-dir", required_argument, NULL, 'd' },
		{ "reactor", required_argument, NULL, 'r' },
		{ "input", required_argument, NULL, 'i' },
		{ "list-inputs", no_argument, NULL, 'L' },
		{ "headless", no_argument, NULL, 'H' },
		{ "duration", required_argument, NULL, 'D' },
		{ "record", required_argument, NULL, 'R' },
		{ "hold", required_argument, NULL, 'O' },
		{ "paper", no_argument, NULL, 'p' },
		{ NULL, 0, NULL, 0 }
	};
	struct live_options live = { .ninputs = 0 };
	int headless = 0;
	double hold = 2;
	struct ui_options opt = { 0 };
	const char *dir = NULL, *path, *more[APP_EXTRA_MAX];
	size_t nmore = 0;
	char def[4096], err[512];
	struct store store;
	struct take t;
	struct app a;
	int c, rc;

	opterr = 0;
	optind = 1;
	while ((c = getopt_long(argc, argv, "+:", longopts, NULL)) != -1) {
		switch (c) {
		case 'a':
			opt.ascii = 1;
			break;
		case 'C':
			opt.no_color = 1;
			break;
		case 'd':
			dir = optarg;
			break;
		case 'i':
			if (live.ninputs >= LOOP_INPUTS_MAX - 1)
				return cmd_usage_error("interface", "at most %d "
				    "--input", LOOP_INPUTS_MAX - 1);
			live.inputs[live.ninputs++] = optarg;
			break;
		case 'L':
			list_inputs();
			return 0;
		case 'H':
			headless = 1;
			break;
		case 'D':
			if (parse_seconds(optarg, &live.duration) != 0)
				return cmd_usage_error("interface", "--duration "
				    "wants seconds above 0, not '%s'", optarg);
			break;
		case 'R':
			live.record = optarg;
			break;
		case 'p':
			live.train_flags |= TAKE_TRAIN_PAPER;
			break;
		case 'O':
			if (parse_seconds(optarg, &hold) != 0)
				return cmd_usage_error("interface", "--hold "
				    "wants seconds above 0, not '%s'", optarg);
			break;
		case 'r':
			if (nmore >= APP_EXTRA_MAX)
				return cmd_usage_error("interface", "at most %d "
				    "--reactor", APP_EXTRA_MAX);
			more[nmore++] = optarg;
			break;
		case ':':
			return cmd_usage_error("interface", "option '%s' needs "
			    "an argument", argv[optind - 1]);
		default:
			return cmd_usage_error("interface", "unknown option "
			    "'%s'", argv[optind - 1]);
		}
	}
	if (argc - optind > 1)
		return cmd_usage_error("interface", "wants at most one "
		    "BEHAVIOR, got %d", argc - optind);
	path = optind < argc ? argv[optind] :
	    datadir_path(DEFAULT_BEHAVIOR, def, sizeof def);

	if (headless) {
		if (live.ninputs == 0)
			return cmd_usage_error("interface", "--headless wants "
			    "at least one --input");
		/* No behaviour named: the inputs drive both characters. */
		if (optind >= argc)
			return live_run(&live, NULL);
		if (cmd_load_behavior(path, &t) != 0)
			return 1;
		rc = live_run(&live, &t);
		take_free(&t);
		return rc;
	}
	if (live.duration > 0 || live.record != NULL || live.train_flags)
		return cmd_usage_error("interface", "--duration, --record and "
		    "--paper go with --headless");

	if (store_open(&store, dir, err, sizeof err) != 0) {
		cmd_error("%s", err);
		return 1;
	}
	if (cmd_load_behavior(path, &t) != 0)
		return 1;
	if (app_init(&a, &store, &t, t.name[0] ? t.name : "behaviour") != 0) {
		cmd_error("%s: %s", path, a.message);
		take_free(&t);
		app_finish(&a);
		return 1;
	}
	for (size_t i = 0; i < nmore; i++) {
		struct take m;

		if (cmd_load_behavior(more[i], &m) != 0) {
			app_finish(&a);
			return 1;
		}
		rc = app_add_reactor(&a, &m, m.name[0] ? m.name : more[i]);
		take_free(&m);
		if (rc != 0) {
			cmd_error("%s: %s", more[i], a.message);
			app_finish(&a);
			return 1;
		}
	}
	a.hold = hold;
	rc = ui_run(&a, &opt, live.inputs, live.ninputs);
	app_finish(&a);
	return rc;
}
