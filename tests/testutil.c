/* SPDX-License-Identifier: ISC */
/*
 * testutil.c - helpers the cmocka tests share (testutil.h).
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "testutil.h"

#include <sys/stat.h>
#include <sys/types.h>

#include <dirent.h>
#include <errno.h>
#include <locale.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <setjmp.h>
#include <cmocka.h>

int
make_temp_dir(char *dir, size_t size, const char *name)
{
	int n = snprintf(dir, size, "/tmp/%s.XXXXXX", name);

	if (n < 0 || (size_t)n >= size) {
		errno = ENAMETOOLONG;
		return -1;
	}
	return mkdtemp(dir) == NULL ? -1 : 0;
}

int
remove_tree(const char *path)
{
	struct stat st;
	struct dirent *de;
	DIR *d;
	char sub[1024];
	int n, rc = 0;

	if (lstat(path, &st) != 0)
		return errno == ENOENT || errno == ENOTDIR ? 0 : -1;
	if (S_ISDIR(st.st_mode) && (d = opendir(path)) != NULL) {
		while ((de = readdir(d)) != NULL) {
			if (strcmp(de->d_name, ".") == 0 ||
			    strcmp(de->d_name, "..") == 0)
				continue;
			n = snprintf(sub, sizeof sub, "%s/%s", path,
			    de->d_name);
			if (n < 0 || (size_t)n >= sizeof sub)
				rc = -1;	/* not some other, shorter path */
			else if (remove_tree(sub) != 0)
				rc = -1;
		}
		closedir(d);
		if (rmdir(path) != 0)
			rc = -1;
	} else if (unlink(path) != 0)
		rc = -1;
	return rc;
}

void
write_file(const char *path, const char *data, size_t len)
{
	FILE *f = fopen(path, "wb");

	assert_non_null(f);
	assert_int_equal(fwrite(data, 1, len, f), len);
	assert_int_equal(fclose(f), 0);
}

void
write_text(const char *path, const char *text)
{
	write_file(path, text, strlen(text));
}

char *
slurp(const char *path)
{
	FILE *f = fopen(path, "rb");
	char *buf;
	size_t n;

	assert_non_null(f);
	buf = malloc(1 << 20);
	assert_non_null(buf);
	n = fread(buf, 1, (1 << 20) - 1, f);
	buf[n] = '\0';
	fclose(f);
	return buf;
}

int
entries(const char *dir)
{
	struct dirent *de;
	DIR *d = opendir(dir);
	int n = 0;

	assert_non_null(d);
	while ((de = readdir(d)) != NULL) {
		if (strcmp(de->d_name, ".") != 0 &&
		    strcmp(de->d_name, "..") != 0)
			n++;
	}
	closedir(d);
	return n;
}

double
lcg(uint64_t *s, double lo, double hi)
{
	*s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
	return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

char *
use_comma_locale(void)
{
	static const char *const names[] = { "de_DE.UTF-8", "de_DE.utf8",
	    "fr_FR.UTF-8", "nl_NL.UTF-8", NULL };
	char *saved;
	int i;

	saved = setlocale(LC_NUMERIC, NULL);
	assert_non_null(saved);
	saved = strdup(saved);
	for (i = 0; names[i] != NULL; i++) {
		if (setlocale(LC_NUMERIC, names[i]) != NULL)
			break;
	}
	if (names[i] == NULL) {
		free(saved);
		saved = NULL;
		skip();		/* none installed: does not return */
	}
	return saved;
}

void
restore_locale(char *saved)
{
	setlocale(LC_NUMERIC, saved);
	free(saved);
}
