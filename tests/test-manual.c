/*
 * test-manual.c - the tables the program runs on against what it tells:
 * every option of every command is in that command's --help and in
 * puppetmaster(1), and every command is in the manual's synopsis.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "testutil.h"

static char *manual;

static int
load_manual(void **state)
{
	/* The page as configure wrote it, in the build tree. */
	const char *top = getenv("TOP_BUILDDIR");
	char path[4096];

	(void)state;
	snprintf(path, sizeof path, "%s/man/puppetmaster.1",
	    top != NULL ? top : ".");
	manual = slurp(path);
	return 0;
}

static int
free_manual(void **state)
{
	(void)state;
	free(manual);
	return 0;
}

/* Whether text holds word, not as part of a longer option name. */
static int
has_word(const char *text, const char *word)
{
	size_t n = strlen(word);

	for (const char *s = strstr(text, word); s != NULL;
	    s = strstr(s + 1, word)) {
		const char *next = s + n;

		/* Not "--no" of "--no-color", nor "\-\-no" of
		   "\-\-no\-color". */
		if (!(*next >= 'a' && *next <= 'z') && *next != '-' &&
		    strncmp(next, "\\-", 2) != 0)
			return 1;
	}
	return 0;
}

/* How groff spells "--name": every '-' as "\-". */
static void
roff_option(char *buf, size_t len, const char *dashes, const char *name)
{
	size_t k = 0;

	for (const char *s = dashes; *s != '\0' && k + 3 < len; s++) {
		buf[k++] = '\\';
		buf[k++] = '-';
	}
	for (const char *s = name; *s != '\0' && k + 3 < len; s++) {
		if (*s == '-')
			buf[k++] = '\\';
		buf[k++] = *s;
	}
	buf[k] = '\0';
}

static char *
help_of(const struct cmd_entry *e)
{
	char *text = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&text, &len);

	assert_non_null(f);
	cmd_args_help(f, e);
	assert_int_equal(fclose(f), 0);
	return text;
}

/* Every option of e, in e's help and the manual; the number missing. */
static int
check_entry(const struct cmd_entry *e)
{
	char *help = help_of(e), word[128];
	int missing = 0;

	for (const struct cmd_option *o = e->options; o != NULL &&
	    o->name != NULL; o++) {
		snprintf(word, sizeof word, "--%s", o->name);
		if (!has_word(help, word)) {
			print_error("%s --help lacks %s\n", e->name ? e->name :
			    "puppetmaster", word);
			missing++;
		}
		roff_option(word, sizeof word, "--", o->name);
		if (!has_word(manual, word)) {
			print_error("puppetmaster.1 lacks %s\n", word);
			missing++;
		}
		if (o->letter != 0) {
			char letter[2] = { (char)o->letter, '\0' };

			roff_option(word, sizeof word, "-", letter);
			if (!has_word(manual, word)) {
				print_error("puppetmaster.1 lacks %s\n", word);
				missing++;
			}
		}
	}
	free(help);
	return missing;
}

static void
every_option_documented(void **state)
{
	int missing = check_entry(&cmd_ui_entry);

	(void)state;
	for (const struct cmd_entry *const *c = cmd_table; *c != NULL; c++)
		missing += check_entry(*c);
	assert_int_equal(missing, 0);
}

/* -h and -V, which every command has, are in the manual too. */
static void
help_and_version_documented(void **state)
{
	(void)state;
	assert_true(has_word(manual, "\\-\\-help"));
	assert_true(has_word(manual, "\\-\\-version"));
	assert_true(has_word(manual, "\\-h"));
	assert_true(has_word(manual, "\\-V"));
}

static void
every_command_in_synopsis(void **state)
{
	char line[128];

	(void)state;
	for (const struct cmd_entry *const *c = cmd_table; *c != NULL; c++) {
		snprintf(line, sizeof line, "\n.B puppetmaster %s\n",
		    (*c)->name);
		if (strstr(manual, line) == NULL)
			fail_msg("puppetmaster.1's synopsis lacks %s",
			    (*c)->name);
	}
}

/* The check finds what is not there: an option nobody documented. */
static void
undocumented_option_is_found(void **state)
{
	static const struct cmd_option opts[] = {
		{ "frobnicate", 'Z', NULL, "what no manual says" },
		{ "paper", 0, NULL, "documented" },
		{ NULL, 0, NULL, NULL }
	};
	static const struct cmd_entry e = { .name = "x", .usage = "",
	    .summary = "a made-up command", .options = opts };

	(void)state;
	/* --frobnicate and -Z are missing from the manual, --paper is
	   there, and --pape is no word of it. */
	assert_int_equal(check_entry(&e), 2);
	assert_false(has_word(manual, "\\-\\-pape"));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(every_option_documented),
		cmocka_unit_test(help_and_version_documented),
		cmocka_unit_test(every_command_in_synopsis),
		cmocka_unit_test(undocumented_option_is_found),
	};

	return cmocka_run_group_tests(tests, load_manual, free_manual);
}
