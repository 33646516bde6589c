/* SPDX-License-Identifier: ISC */
/*
 * line-edit.c - the prompts' one-line editor (see line-edit.h).  The
 * text is bytes; the cursor never stops inside a UTF-8 character.
 */
#include <dirent.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "keys.h"
#include "line-edit.h"

static int
continuation(char c)
{
	return ((unsigned char)c & 0xc0) == 0x80;
}

/* Replace the whole text with s, the cursor at its end. */
static void
set_text(struct line_edit *e, const char *s)
{
	snprintf(e->buf, sizeof e->buf, "%s", s);
	e->len = strlen(e->buf);
	e->cur = e->len;
}

void
line_edit_start(struct line_edit *e, const char *initial,
    struct line_history *h)
{
	memset(e, 0, sizeof *e);
	set_text(e, initial);
	e->selected = e->len > 0;
	e->history = h;
	e->at = h != NULL ? h->n : 0;
}

/* Remove the bytes [from, to) and leave the cursor at from. */
static void
cut(struct line_edit *e, size_t from, size_t to)
{
	memmove(e->buf + from, e->buf + to, e->len - to + 1);
	e->len -= to - from;
	e->cur = from;
}

static void
insert(struct line_edit *e, char c)
{
	if (e->len + 1 >= sizeof e->buf)
		return;
	memmove(e->buf + e->cur + 1, e->buf + e->cur, e->len - e->cur + 1);
	e->buf[e->cur++] = c;
	e->len++;
}

static size_t
prev_char(const struct line_edit *e, size_t i)
{
	while (i > 0 && continuation(e->buf[--i]))
		;
	return i;
}

static size_t
next_char(const struct line_edit *e, size_t i)
{
	if (i < e->len)
		i++;
	while (i < e->len && continuation(e->buf[i]))
		i++;
	return i;
}

/* Where the word before the cursor starts: a path's parts are words. */
static size_t
word_start(const struct line_edit *e)
{
	size_t i = e->cur;

	while (i > 0 && (e->buf[i - 1] == ' ' || e->buf[i - 1] == '/'))
		i--;
	while (i > 0 && e->buf[i - 1] != ' ' && e->buf[i - 1] != '/')
		i--;
	return i;
}

/* Up (by -1) or Down (+1) the history; the new line is kept aside. */
static void
history_move(struct line_edit *e, int by)
{
	struct line_history *h = e->history;
	int to = e->at + by;

	if (h == NULL || to < 0 || to > h->n)
		return;
	if (e->at == h->n)
		snprintf(e->draft, sizeof e->draft, "%s", e->buf);
	e->at = to;
	set_text(e, to == h->n ? e->draft : h->line[to]);
}

int
line_edit_key(struct line_edit *e, int key)
{
	int was = e->selected;

	e->selected = 0;
	switch (key) {
	case KEY_APP_LEFT:
		e->cur = prev_char(e, e->cur);
		break;
	case KEY_APP_RIGHT:
		e->cur = next_char(e, e->cur);
		break;
	case KEY_APP_HOME:
	case KEY_CTRL('a'):
		e->cur = 0;
		break;
	case KEY_APP_END:
	case KEY_CTRL('e'):
		e->cur = e->len;
		break;
	case KEY_APP_BACKSPACE:
		if (was)
			cut(e, 0, e->len);	/* the selection goes */
		else
			cut(e, prev_char(e, e->cur), e->cur);
		break;
	case KEY_APP_DELETE:
		if (was)
			cut(e, 0, e->len);
		else
			cut(e, e->cur, next_char(e, e->cur));
		break;
	case KEY_CTRL('u'):
		cut(e, 0, e->cur);
		break;
	case KEY_CTRL('w'):
		cut(e, word_start(e), e->cur);
		break;
	case KEY_CTRL('k'):
		cut(e, e->cur, e->len);
		break;
	case KEY_APP_UP:
		history_move(e, -1);
		break;
	case KEY_APP_DOWN:
		history_move(e, 1);
		break;
	case KEY_APP_TAB:
		line_edit_complete(e);
		break;
	default:
		/* Typed: printable ASCII and UTF-8's bytes. */
		if (key < 0x20 || key == 0x7f || key > 0xff) {
			e->selected = was;
			return 0;
		}
		if (was)
			cut(e, 0, e->len);
		insert(e, (char)key);
		break;
	}
	return 1;
}

void
line_edit_done(struct line_edit *e)
{
	struct line_history *h = e->history;

	if (h == NULL || e->len == 0 ||
	    (h->n > 0 && strcmp(h->line[h->n - 1], e->buf) == 0))
		return;
	if (h->n == LINE_HISTORY_MAX) {
		memmove(h->line[0], h->line[1], sizeof h->line[0] *
		    (LINE_HISTORY_MAX - 1));
		h->n--;
	}
	snprintf(h->line[h->n++], sizeof h->line[0], "%s", e->buf);
}

void
line_edit_expand(const char *text, char *out, size_t len)
{
	const char *home = getenv("HOME");

	if (text[0] == '~' && (text[1] == '/' || text[1] == '\0') &&
	    home != NULL && home[0] != '\0')
		snprintf(out, len, "%s%s", home, text + 1);
	else
		snprintf(out, len, "%s", text);
}

int
line_edit_complete(struct line_edit *e)
{
	char path[LINE_EDIT_MAX * 2], dir[LINE_EDIT_MAX * 2], full[PATH_MAX];
	char common[LINE_EDIT_MAX] = "", *slash;
	const char *base;
	size_t blen, tail;
	struct dirent *d;
	struct stat st;
	int n = 0, one_dir = 0;
	DIR *dp;

	/* The path before the cursor, ~ made the home. */
	snprintf(dir, sizeof dir, "%.*s", (int)e->cur, e->buf);
	line_edit_expand(dir, path, sizeof path);
	slash = strrchr(path, '/');
	if (slash == NULL) {
		snprintf(dir, sizeof dir, ".");
		base = path;
	} else {
		snprintf(dir, sizeof dir, "%.*s", slash == path ? 1 :
		    (int)(slash - path), path);
		base = slash + 1;
	}
	blen = strlen(base);
	if ((dp = opendir(dir)) == NULL)
		return 0;
	while ((d = readdir(dp)) != NULL) {
		size_t k;

		if (strncmp(d->d_name, base, blen) != 0 ||
		    strcmp(d->d_name, ".") == 0 || strcmp(d->d_name, "..") == 0 ||
		    (d->d_name[0] == '.' && base[0] != '.'))
			continue;
		if (n++ == 0) {
			snprintf(common, sizeof common, "%s", d->d_name);
			snprintf(full, sizeof full, "%s/%s", dir, d->d_name);
			one_dir = stat(full, &st) == 0 && S_ISDIR(st.st_mode);
			continue;
		}
		for (k = 0; common[k] != '\0' && common[k] == d->d_name[k]; k++)
			;
		common[k] = '\0';
	}
	closedir(dp);
	if (n == 0)
		return 0;
	/* What the matches add, typed in at the cursor (the ~ kept). */
	for (tail = blen; common[tail] != '\0'; tail++)
		insert(e, common[tail]);
	if (n == 1 && one_dir)
		insert(e, '/');
	return n;
}
