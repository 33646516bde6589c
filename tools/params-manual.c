/* SPDX-License-Identifier: ISC */
/*
 * params-manual - print puppetmaster(3)'s list of the engine's
 * parameters from the table in src/engine/params.c, the one place their
 * types, defaults, paper values, ranges and documentation are written.
 * `make manual-params` puts its output between the BEGIN and END
 * PARAMETERS marks of man/puppetmaster.3.in; tests/manuals.sh checks
 * that the page holds exactly what it prints.
 */
#include <ctype.h>
#include <stdio.h>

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

int
main(void)
{
	const struct pm_param_info *q;
	char head[256];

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
