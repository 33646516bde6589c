/* SPDX-License-Identifier: ISC */
/*
 * params-manual - print puppetmaster(3)'s list of the engine's
 * parameters from the table in src/engine/params.c, the one place their
 * types, defaults, paper values, ranges and documentation are written;
 * with TUNED, puppetmaster-take(5)'s list of those the tuner walks, from
 * its table in src/engine/tune.c (pm_tune_param()).
 * `make manual-params` puts each between its BEGIN and END marks
 * (PARAMETERS in man/puppetmaster.3.in, TUNED in
 * man/puppetmaster-take.5.in); tests/manuals.sh checks that the pages
 * hold exactly what it prints.
 */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "puppetmaster.h"

/* Print s with roff's escape for '-'. */
static void
roff_puts(const char *s)
{
	for (; *s != '\0'; s++) {
		if (*s == '-')
			putchar('\\');
		putchar(*s);
	}
}

/*
 * The tuned parameters in the tuner's order, "a, b and c", in lines of
 * at most 72 bytes; the last ends in \c, so that the page's text goes on
 * right after it.
 */
static void
tuned_list(void)
{
	const char *name;
	size_t col = 0;

	for (size_t i = 0; (name = pm_tune_param(i)) != NULL; i++) {
		const char *sep = i == 0 ? "" :
		    pm_tune_param(i + 1) == NULL ? " and " : ", ";
		size_t len = strlen(sep) + strlen(name);

		if (col > 0 && col + len > 72) {
			/* Break at the separator's last blank. */
			printf("%.*s\n", (int)strlen(sep) - 1, sep);
			col = 0;
			sep = "";
			len = strlen(name);
		}
		printf("%s", sep);
		roff_puts(name);
		col += len;
	}
	printf("\\c\n");
}

int
main(int argc, char **argv)
{
	const struct pm_param_info *q;
	char head[256];

	if (argc > 1 && strcmp(argv[1], "TUNED") == 0) {
		tuned_list();
		return ferror(stdout) != 0;
	}

	for (size_t i = 0; (q = pm_param_info(i)) != NULL; i++) {
		snprintf(head, sizeof head, "%s, default %g; paper %g, range "
		    "%g to %g%s%s", q->type == PM_PARAM_INT ? "int" : "double",
		    q->def, q->paper, q->min, q->max,
		    q->also != NULL ? ", " : "", q->also != NULL ? q->also : "");
		printf(".TP\n.BR %s \" (", q->name);
		roff_puts(head);
		printf(")\"\n%c", toupper((unsigned char)q->doc[0]));
		roff_puts(q->doc + 1);
		printf(".\n");
	}
	return ferror(stdout) != 0;
}
