/*
 * cmd-ui.c - puppetmaster [OPTIONS] [BEHAVIOR]: the terminal interface.
 */
#include "config.h"

#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "app.h"
#include "cmd.h"
#include "ui.h"

int
cmd_ui(int argc, char **argv)
{
	static const struct option longopts[] = {
		{ "ascii", no_argument, NULL, 'a' },
		{ "no-color", no_argument, NULL, 'C' },
		{ "takes-dir", required_argument, NULL, 'd' },
		{ "reactor", required_argument, NULL, 'r' },
		{ NULL, 0, NULL, 0 }
	};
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
	rc = ui_run(&a, &opt);
	app_finish(&a);
	return rc;
}
