/* SPDX-License-Identifier: ISC */
/*
 * test-manual.c - the tables the program runs on against what it tells:
 * every option of every command is in that command's --help and in
 * puppetmaster(1), and every command is in the manual's synopsis; every
 * key of the interface is in the paragraph of its mode in the manual,
 * named by its hint, and in the ? overlay.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "cmd.h"
#include "keys.h"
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

/* A table the parser can take whole: no more options than it holds,
   no name or letter twice, none of help's and version's. */
static void
tables_are_sound(void **state)
{
	const struct cmd_entry *all[64];
	size_t n = 0;

	(void)state;
	all[n++] = &cmd_ui_entry;
	for (const struct cmd_entry *const *c = cmd_table; *c != NULL; c++)
		all[n++] = *c;
	for (size_t e = 0; e < n; e++) {
		const struct cmd_option *o = all[e]->options;
		size_t k = 0;

		for (; o != NULL && o[k].name != NULL; k++) {
			assert_string_not_equal(o[k].name, "help");
			assert_string_not_equal(o[k].name, "version");
			assert_true(o[k].letter != 'h' && o[k].letter != 'V');
			assert_non_null(o[k].help);
			for (size_t j = 0; j < k; j++) {
				assert_string_not_equal(o[j].name, o[k].name);
				assert_true(o[k].letter == 0 ||
				    o[j].letter != o[k].letter);
			}
		}
		assert_true(k <= CMD_OPTIONS_MAX);
	}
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

/*
 * The manual's paragraph on a mode of the keys, in a new string: "" is
 * the one on keys of every mode, up to the first .TP; "PLAY" the one
 * after ".TP\n.B PLAY\n", up to the next .TP or .SS.
 */
static char *
key_paragraph(const char *mode)
{
	char head[64];
	const char *start, *end, *tp, *ss;

	if (mode[0] == '\0') {
		start = strstr(manual, ".SS Modes and keys\n");
		assert_non_null(start);
		end = strstr(start, "\n.TP\n");
	} else {
		snprintf(head, sizeof head, "\n.TP\n.B %s\n", mode);
		start = strstr(manual, head);
		if (start == NULL)
			fail_msg("puppetmaster.1 has no paragraph '%s'", mode);
		start += strlen(head);
		tp = strstr(start, "\n.TP\n");
		ss = strstr(start, "\n.SS ");
		end = tp == NULL || (ss != NULL && ss < tp) ? ss : tp;
	}
	assert_non_null(end);
	return strndup(start, (size_t)(end - start));
}

/* Whether text has word as a token of its own (between blanks and
   quotes, as roff's .B and .BR lines put it). */
static int
has_token(const char *text, const char *word)
{
	size_t n = strlen(word);

	for (const char *s = strstr(text, word); s != NULL;
	    s = strstr(s + 1, word)) {
		int before = s == text || strchr(" \t\n\"", s[-1]) != NULL;
		int after = s[n] == '\0' || strchr(" \t\n\"", s[n]) != NULL;

		if (before && after)
			return 1;
	}
	return 0;
}

/* A key's name as roff spells it: '-' as "\-". */
static const char *
roff_key(int key, char *buf, size_t len)
{
	const char *name = keys_name(key, buf, len);

	return strcmp(name, "-") == 0 ? "\\-" : name;
}

static void
every_key_in_its_paragraph(void **state)
{
	int missing = 0;
	char buf[16];

	(void)state;
	for (const struct key_binding *b = keys_table; b->key != -1; b++) {
		char *para;
		const char *name;

		if (b->key == 0)
			continue;
		para = key_paragraph(keys_mode_manual(b->mode));
		name = roff_key(b->key, buf, sizeof buf);
		if (!has_token(para, name)) {
			print_error("puppetmaster.1's '%s' keys lack %s (%s)\n",
			    keys_mode_manual(b->mode), name,
			    keys_mode_title(b->mode));
			missing++;
		}
		free(para);
	}
	assert_int_equal(missing, 0);
}

/* Whether hint (lower-cased) names key: by its name, or as one of
   "arrows" for an arrow key. */
static int
hint_names(const char *hint, int key)
{
	char buf[16], name[16], low[256], *s;

	snprintf(low, sizeof low, "%s", hint);
	for (s = low; *s != '\0'; s++)
		*s = (char)tolower((unsigned char)*s);
	snprintf(name, sizeof name, "%s", keys_name(key, buf, sizeof buf));
	for (s = name; *s != '\0'; s++)
		*s = (char)tolower((unsigned char)*s);
	if (strstr(low, name) != NULL)
		return 1;
	return (key == KEY_APP_UP || key == KEY_APP_DOWN ||
	    key == KEY_APP_LEFT || key == KEY_APP_RIGHT) &&
	    strstr(low, "arrows") != NULL;
}

/* Each key is named by the hint it is shown under, and no key is bound
   twice in one mode (the second would never be reached). */
static void
every_key_named_by_its_hint(void **state)
{
	const struct key_binding *head = NULL;
	char hint[256];

	(void)state;
	for (const struct key_binding *b = keys_table; b->key != -1; b++) {
		if (b->label != NULL)
			head = b;
		assert_non_null(head);
		assert_int_equal(head->mode, b->mode);
		if (b->key == 0)
			continue;
		snprintf(hint, sizeof hint, "%s %s", head->label, head->help);
		if (!hint_names(hint, b->key))
			fail_msg("'%s' does not name key %d", hint, b->key);
		assert_ptr_equal(keys_find(&b->mode, 1, b->key), b);
	}
}

/* Whether hint runs over consecutive lines of text, broken at a space
   (dropped) or after a '/'. */
static int
wrapped_in(char (*text)[KEYS_LINE_MAX], size_t n, const char *hint)
{
	static char all[128 * KEYS_LINE_MAX];

	all[0] = '\0';
	for (size_t i = 0; i < n; i++) {
		const char *t = text[i] + (strlen(text[i]) > 14 ? 14 : 0);
		size_t l = strlen(all);

		if (l > 0 && all[l - 1] != '/')
			strcat(all, " ");
		strcat(all, t);
	}
	return strstr(all, hint) != NULL;
}

/* The overlay holds every hint, at the smallest width too. */
static void
overlay_holds_every_hint(void **state)
{
	static char text[128][KEYS_LINE_MAX];
	static const int widths[] = { 76, 36 };

	(void)state;
	for (size_t w = 0; w < 2; w++) {
		size_t n = keys_help_text(text, 128, widths[w]);

		assert_true(n > KEYS_NMODES && n < 128);
		for (const struct key_binding *b = keys_table; b->key != -1;
		    b++) {
			char hint[256];
			size_t i;

			if (b->label == NULL)
				continue;
			snprintf(hint, sizeof hint, "%s %s", b->label,
			    b->help);
			for (i = 0; i < n && strstr(text[i], hint) == NULL; i++)
				;
			/* A hint too long for a line goes on over the next. */
			if (i == n && !wrapped_in(text, n, hint))
				fail_msg("overlay at %d columns lacks '%s'",
				    widths[w], hint);
		}
		/* No line is wider: a long hint wraps at its words. */
		for (size_t i = 0; i < n; i++)
			assert_true(strlen(text[i]) <= (size_t)widths[w]);
	}
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(every_option_documented),
		cmocka_unit_test(tables_are_sound),
		cmocka_unit_test(help_and_version_documented),
		cmocka_unit_test(every_command_in_synopsis),
		cmocka_unit_test(undocumented_option_is_found),
		cmocka_unit_test(every_key_in_its_paragraph),
		cmocka_unit_test(every_key_named_by_its_hint),
		cmocka_unit_test(overlay_holds_every_hint),
	};

	return cmocka_run_group_tests(tests, load_manual, free_manual);
}
