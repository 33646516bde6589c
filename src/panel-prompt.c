/* SPDX-License-Identifier: ISC */
/*
 * panel-prompt.c - the prompt's state and line (see panel-prompt.h).
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "panel-prompt.h"
#include "app.h"

void
prompt_panel_start(struct prompt_panel *p, enum prompt_for what,
    const char *initial)
{
	p->what = what;
	p->ask[0] = '\0';
	line_edit_start(&p->edit, initial, what == PROMPT_LOAD ? &p->paths :
	    what == PROMPT_SAVE || what == PROMPT_RENAME ? &p->names : NULL);
}

void
prompt_panel_ask(struct prompt_panel *p, enum prompt_for what,
    const char *fmt, ...)
{
	va_list ap;

	prompt_panel_start(p, what, "");
	va_start(ap, fmt);
	vsnprintf(p->ask, sizeof p->ask, fmt, ap);
	va_end(ap);
}

int
prompt_panel_confirms(const struct prompt_panel *p)
{
	return p->what == PROMPT_DELETE || p->what == PROMPT_TRIM;
}

int
prompt_panel_edit(struct prompt_panel *p, int key)
{
	return line_edit_key(&p->edit, key);
}

enum prompt_for
prompt_panel_answer(struct prompt_panel *p, char *text, size_t len)
{
	enum prompt_for what = p->what;
	size_t n;

	p->what = PROMPT_NONE;
	line_edit_done(&p->edit);
	if (what == PROMPT_LOAD)
		line_edit_expand(p->edit.buf, text, len);
	else
		snprintf(text, len, "%s", p->edit.buf);
	n = strlen(text);
	if ((what == PROMPT_SAVE || what == PROMPT_RENAME) && n > 5 &&
	    strcmp(text + n - 5, ".take") == 0)
		text[n - 5] = '\0';
	return what;
}

void
prompt_panel_cancel(struct prompt_panel *p)
{
	p->what = PROMPT_NONE;
}

enum panel_result
prompt_key(struct app *a, int key)
{
	(void)prompt_panel_edit(&a->prompt, key);
	return PANEL_HANDLED;
}
