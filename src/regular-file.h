/* SPDX-License-Identifier: ISC */
/*
 * regular-file.h - open a file to read that must be a regular file: a
 * take, a config.  A FIFO would block the open (and the interface with
 * it) until a writer came; a device may never end.  Both are refused
 * without waiting.
 */
#ifndef REGULAR_FILE_H
#define REGULAR_FILE_H

#include <stdio.h>

/*
 * Open path for reading.  NULL if it cannot be opened or is not a
 * regular file, and *why says so: "not a regular file", or strerror()'s
 * text ("Is a directory" for a directory).
 */
FILE *regular_fopen(const char *path, const char **why);

#endif
