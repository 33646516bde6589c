/*
 * input.c - the table of input backends.
 */
#include <string.h>

#include "input.h"

const struct input_ops *const input_backends[] = {
	&input_curses_ops,
	NULL
};

const struct input_ops *
input_find(const char *name)
{
	for (const struct input_ops *const *b = input_backends; *b != NULL;
	    b++)
		if (strcmp((*b)->name, name) == 0)
			return *b;
	return NULL;
}
