/* SPDX-License-Identifier: ISC */
/*
 * test-store.c - the takes directory: where it is, listing, save,
 * rename, delete, and the names and paths it refuses.
 *
 * Each test gets its own directory under /tmp and points XDG_DATA_HOME
 * and HOME into it, so no test touches the real takes.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "store.h"
#include "testutil.h"

#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pwd.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <setjmp.h>
#include <cmocka.h>

struct fx {
	char dir[64];
	char xdg[128], home[128];
	char path[1024];
	char err[1024];
	char want[2 * PATH_MAX];	/* an expected message */
	struct store s;		/* opened by setup in $XDG_DATA_HOME */
};

static int
setup(void **state)
{
	struct fx *fx = calloc(1, sizeof *fx);

	if (fx == NULL)
		return -1;
	if (make_temp_dir(fx->dir, sizeof fx->dir, "test-store") != 0) {
		free(fx);
		return -1;
	}
	snprintf(fx->xdg, sizeof fx->xdg, "%s/xdg", fx->dir);
	snprintf(fx->home, sizeof fx->home, "%s/home", fx->dir);
	if (setenv("XDG_DATA_HOME", fx->xdg, 1) != 0 ||
	    setenv("HOME", fx->home, 1) != 0 ||
	    store_open(&fx->s, NULL, fx->err, sizeof fx->err) != 0) {
		free(fx);
		return -1;
	}
	*state = fx;
	return 0;
}

static int
teardown(void **state)
{
	struct fx *fx = *state;

	remove_tree(fx->dir);
	free(fx);
	return 0;
}

static int
is_dir(const char *path)
{
	struct stat st;

	return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* A take of n rows, reactor or not, marked by seed. */
static void
make_take(struct take *t, size_t n, int with_reactor, double seed)
{
	size_t i;

	take_init(t);
	assert_int_equal(take_alloc(t, n, with_reactor), 0);
	for (i = 0; i < n; i++) {
		t->main[i].x = seed + 0.25 * (double)i;
		t->main[i].y = seed;
		t->main[i].dir = 0.5;
		if (with_reactor) {
			t->reactor[i].x = seed - 0.5 * (double)i;
			t->reactor[i].y = 1;
			t->reactor[i].dir = -0.5;
		}
	}
}

static void
save(struct fx *fx, const char *name, size_t n, int with_reactor,
    double seed)
{
	struct take t;

	make_take(&t, n, with_reactor, seed);
	if (store_save(&fx->s, name, &t, 0, fx->err, sizeof fx->err) != 0)
		fail_msg("%s", fx->err);
	take_free(&t);
}

/* --- where the directory is --- */

static void
open_xdg_creates(void **state)
{
	struct fx *fx = *state;
	struct stat st;
	mode_t mask;

	/* setup() opened it from $XDG_DATA_HOME, which did not exist. */
	snprintf(fx->want, sizeof fx->want, "%s/puppetmaster/takes",
	    fx->xdg);
	assert_string_equal(fx->s.dir, fx->want);
	assert_true(is_dir(fx->want));
	mask = umask(0);
	umask(mask);
	assert_int_equal(stat(fx->want, &st), 0);
	assert_int_equal(st.st_mode & 0777, 0755 & ~mask);
	snprintf(fx->want, sizeof fx->want, "%s/puppetmaster", fx->xdg);
	assert_int_equal(stat(fx->want, &st), 0);
	assert_int_equal(st.st_mode & 0777, 0755 & ~mask);

	/* Again: it exists, fine. */
	assert_int_equal(store_open(&fx->s, NULL, fx->err, sizeof fx->err),
	    0);
	assert_int_equal(entries(fx->s.dir), 0);
}

/*
 * The password entry, as getpwuid() gives it (test-store links with
 * --wrap=getpwuid): a home of the test's own, or none.
 */
static const char *fake_pw_dir;

struct passwd *__wrap_getpwuid(uid_t uid);

struct passwd *
__wrap_getpwuid(uid_t uid)
{
	static struct passwd pw;

	if (fake_pw_dir == NULL)
		return NULL;
	memset(&pw, 0, sizeof pw);
	pw.pw_name = (char *)"tester";
	pw.pw_uid = uid;
	pw.pw_dir = (char *)fake_pw_dir;
	return &pw;
}

static void
open_home_default(void **state)
{
	struct fx *fx = *state;
	struct store s;

	assert_int_equal(unsetenv("XDG_DATA_HOME"), 0);
	assert_int_equal(mkdir(fx->home, 0755), 0);
	assert_int_equal(store_open(&s, NULL, fx->err, sizeof fx->err), 0);
	snprintf(fx->want, sizeof fx->want,
	    "%s/.local/share/puppetmaster/takes", fx->home);
	assert_string_equal(s.dir, fx->want);
	assert_true(is_dir(fx->want));

	/* Empty or relative XDG_DATA_HOME is ignored, as the spec says. */
	assert_int_equal(setenv("XDG_DATA_HOME", "", 1), 0);
	assert_int_equal(store_open(&s, NULL, fx->err, sizeof fx->err), 0);
	assert_string_equal(s.dir, fx->want);
	assert_int_equal(setenv("XDG_DATA_HOME", "rel/ative", 1), 0);
	assert_int_equal(store_open(&s, NULL, fx->err, sizeof fx->err), 0);
	assert_string_equal(s.dir, fx->want);

	/* A home that is not there is not made: a typo, or unmounted. */
	snprintf(fx->path, sizeof fx->path, "%s/gone", fx->dir);
	assert_int_equal(setenv("HOME", fx->path, 1), 0);
	assert_int_equal(unsetenv("XDG_DATA_HOME"), 0);
	assert_int_equal(store_open(&s, NULL, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "cannot keep takes in %s ($HOME): "
	    "%s (give a directory with --takes-dir)", fx->path,
	    strerror(ENOENT));
	assert_string_equal(fx->err, fx->want);
	assert_false(is_dir(fx->path));
}

/* Without HOME, the password entry's home; still never made. */
static void
open_home_from_password_entry(void **state)
{
	struct fx *fx = *state;
	struct store s;

	assert_int_equal(unsetenv("XDG_DATA_HOME"), 0);
	assert_int_equal(unsetenv("HOME"), 0);
	assert_int_equal(mkdir(fx->home, 0755), 0);
	fake_pw_dir = fx->home;
	assert_int_equal(store_open(&s, NULL, fx->err, sizeof fx->err), 0);
	snprintf(fx->want, sizeof fx->want,
	    "%s/.local/share/puppetmaster/takes", fx->home);
	assert_string_equal(s.dir, fx->want);
	assert_true(is_dir(fx->want));

	/* An empty HOME is no HOME. */
	assert_int_equal(setenv("HOME", "", 1), 0);
	assert_int_equal(store_open(&s, NULL, fx->err, sizeof fx->err), 0);
	assert_string_equal(s.dir, fx->want);

	snprintf(fx->path, sizeof fx->path, "%s/nonexistent", fx->dir);
	fake_pw_dir = fx->path;
	assert_int_equal(store_open(&s, NULL, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "cannot keep takes in %s (the "
	    "home directory of the password entry): %s (give a directory "
	    "with --takes-dir)", fx->path, strerror(ENOENT));
	assert_string_equal(fx->err, fx->want);
	assert_false(is_dir(fx->path));

	fake_pw_dir = NULL;
	assert_int_equal(store_open(&s, NULL, fx->err, sizeof fx->err), -1);
	assert_string_equal(fx->err, "cannot find the takes directory: "
	    "neither XDG_DATA_HOME nor HOME is set, and the password entry "
	    "gives no home");
}

static void
open_given_dir(void **state)
{
	struct fx *fx = *state;
	struct store s;

	snprintf(fx->path, sizeof fx->path, "%s/a/b/c//", fx->dir);
	assert_int_equal(store_open(&s, fx->path, fx->err, sizeof fx->err),
	    0);
	snprintf(fx->want, sizeof fx->want, "%s/a/b/c", fx->dir);
	assert_string_equal(s.dir, fx->want);
	assert_true(is_dir(fx->want));
	store_path(&s, "x", fx->path, sizeof fx->path);
	snprintf(fx->want, sizeof fx->want, "%s/a/b/c/x.take", fx->dir);
	assert_string_equal(fx->path, fx->want);

	/* A path that cannot fit is cut to nothing, not to another file. */
	assert_string_equal(store_path(&s, "x", fx->path, 8), "");

	assert_int_equal(store_open(&s, "", fx->err, sizeof fx->err), -1);
	assert_string_equal(fx->err, "the takes directory path is empty");
}

static void
open_not_a_directory(void **state)
{
	struct fx *fx = *state;
	struct store s;
	char file[256];

	snprintf(file, sizeof file, "%s/plain", fx->dir);
	write_text(file, "not a directory\n");
	assert_int_equal(store_open(&s, file, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s: not a directory, cannot "
	    "hold takes", file);
	assert_string_equal(fx->err, fx->want);

	/* A file on the way names the file at fault. */
	snprintf(fx->path, sizeof fx->path, "%s/sub/takes", file);
	assert_int_equal(store_open(&s, fx->path, fx->err, sizeof fx->err),
	    -1);
	snprintf(fx->want, sizeof fx->want, "%s: cannot create the takes "
	    "directory: %s: %s", fx->path, file, strerror(ENOTDIR));
	assert_string_equal(fx->err, fx->want);

	/* $XDG_DATA_HOME itself a file. */
	assert_int_equal(setenv("XDG_DATA_HOME", file, 1), 0);
	assert_int_equal(store_open(&s, NULL, fx->err, sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s/puppetmaster/takes: cannot "
	    "create the takes directory: %s: %s", file, file,
	    strerror(ENOTDIR));
	assert_string_equal(fx->err, fx->want);
	assert_null(strchr(fx->err, '\n'));
}

/* Where the directory cannot be made; as root, tried as nobody. */
static void
open_unwritable(void **state)
{
	struct fx *fx = *state;
	struct store s;
	char ro[256];
	pid_t pid;
	int status;

	snprintf(ro, sizeof ro, "%s/ro", fx->dir);
	assert_int_equal(mkdir(ro, 0555), 0);
	snprintf(fx->path, sizeof fx->path, "%s/takes", ro);
	snprintf(fx->want, sizeof fx->want, "%s: cannot create the takes "
	    "directory: %s", fx->path, strerror(EACCES));
	if (geteuid() != 0) {
		assert_int_equal(store_open(&s, fx->path, fx->err,
		    sizeof fx->err), -1);
		assert_string_equal(fx->err, fx->want);
		return;
	}
	/* Root writes anywhere: a child that gives that up. */
	assert_int_equal(chmod(fx->dir, 0755), 0);
	fflush(NULL);
	pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		if (setgid(65534) != 0 || setuid(65534) != 0)
			_exit(77);
		if (store_open(&s, fx->path, fx->err, sizeof fx->err) != -1)
			_exit(1);
		_exit(strcmp(fx->err, fx->want) == 0 ? 0 : 2);
	}
	assert_int_equal(waitpid(pid, &status, 0), pid);
	assert_true(WIFEXITED(status));
	if (WEXITSTATUS(status) == 77)
		skip();
	assert_int_equal(WEXITSTATUS(status), 0);
}

/* --- listing --- */

static void
list_sorted(void **state)
{
	struct fx *fx = *state;
	struct store_entry *v;
	size_t n;
	char sub[PATH_MAX + 200];

	assert_int_equal(store_list(&fx->s, &v, &n, fx->err, sizeof fx->err),
	    0);
	assert_int_equal(n, 0);
	free(v);

	save(fx, "b", 3, 1, 1);
	save(fx, "a", 5, 0, 2);
	save(fx, "C", 2, 1, 3);
	save(fx, "a.2", 7, 1, 4);
	snprintf(sub, sizeof sub, "%s/broken.take", fx->s.dir);
	write_text(sub, "hello\n");
	/* Not takes: another suffix, hidden, a directory. */
	snprintf(sub, sizeof sub, "%s/notes.txt", fx->s.dir);
	write_text(sub, "t,main_x,main_y,main_dir\n0,0,0,0\n");
	snprintf(sub, sizeof sub, "%s/.hidden.take", fx->s.dir);
	write_text(sub, "t,main_x,main_y,main_dir\n0,0,0,0\n");
	snprintf(sub, sizeof sub, "%s/.take", fx->s.dir);
	write_text(sub, "t,main_x,main_y,main_dir\n0,0,0,0\n");
	snprintf(sub, sizeof sub, "%s/dir.take", fx->s.dir);
	assert_int_equal(mkdir(sub, 0755), 0);
	/* A take put there by hand under a name the store cannot use. */
	snprintf(sub, sizeof sub, "%s/my take.take", fx->s.dir);
	write_text(sub, "t,main_x,main_y,main_dir\n0,0,0,0\n");

	assert_int_equal(store_list(&fx->s, &v, &n, fx->err, sizeof fx->err),
	    0);
	assert_int_equal(n, 6);
	/* strcmp order: capitals first. */
	assert_string_equal(v[0].name, "C");
	assert_string_equal(v[1].name, "a");
	assert_string_equal(v[2].name, "a.2");
	assert_string_equal(v[3].name, "b");
	assert_string_equal(v[4].name, "broken");
	assert_string_equal(v[5].name, "my take");

	assert_int_equal(v[0].rows, 2);
	assert_int_equal(v[0].behaviour, 1);
	assert_int_equal(v[1].rows, 5);
	assert_int_equal(v[1].behaviour, 0);
	assert_int_equal(v[2].rows, 7);
	assert_int_equal(v[3].rows, 3);
	assert_int_equal(v[3].behaviour, 1);
	assert_int_equal(v[0].broken + v[1].broken + v[2].broken +
	    v[3].broken, 0);
	assert_string_equal(v[1].error, "");
	store_path(&fx->s, "a.2", fx->want, sizeof fx->want);
	assert_string_equal(v[2].path, fx->want);
	assert_true(v[2].mtime > 0);

	/* Broken: the reader's message, the directory left out. */
	assert_int_equal(v[4].broken, 1);
	assert_int_equal(v[4].rows, 0);
	assert_int_equal(v[4].behaviour, 0);
	assert_int_equal(strncmp(v[4].error, "broken.take:1: missing column "
	    "'t'", 32), 0);
	assert_int_equal(v[5].broken, 1);
	assert_string_equal(v[5].error, "my take.take: not a take name; "
	    "rename the file (letters, digits, '-', '_', '.')");
	free(v);
}

/* A file name too long for a take name is listed, but cannot be used. */
static void
list_long_file_name(void **state)
{
	struct fx *fx = *state;
	struct store_entry *v;
	size_t n;
	char name[100], sub[PATH_MAX + 200];

	memset(name, 'x', 80);
	name[80] = '\0';
	snprintf(sub, sizeof sub, "%s/%s.take", fx->s.dir, name);
	write_text(sub, "t,main_x,main_y,main_dir\n0,0,0,0\n");
	assert_int_equal(store_list(&fx->s, &v, &n, fx->err, sizeof fx->err),
	    0);
	assert_int_equal(n, 1);
	assert_int_equal(v[0].broken, 1);
	assert_int_equal(strlen(v[0].name), STORE_NAME_MAX - 1);
	assert_int_equal(v[0].name[STORE_NAME_MAX - 2], '~');
	assert_false(store_name_ok(v[0].name));
	assert_string_equal(v[0].path, sub);
	free(v);
}

static void
list_gone_dir(void **state)
{
	struct fx *fx = *state;
	struct store_entry *v = (struct store_entry *)fx;
	size_t n = 7;

	assert_int_equal(rmdir(fx->s.dir), 0);
	assert_int_equal(store_list(&fx->s, &v, &n, fx->err, sizeof fx->err),
	    -1);
	assert_null(v);
	assert_int_equal(n, 0);
	snprintf(fx->want, sizeof fx->want, "%s: %s", fx->s.dir,
	    strerror(ENOENT));
	assert_string_equal(fx->err, fx->want);
}

/* --- save, load, rename, delete --- */

static void
save_load_replace(void **state)
{
	struct fx *fx = *state;
	struct take t, back;
	char *before, *after;

	make_take(&t, 4, 1, 10);
	snprintf(t.name, sizeof t.name, "something else");
	assert_int_equal(store_save(&fx->s, "first", &t, 0, fx->err,
	    sizeof fx->err), 0);
	/* The caller's take is not changed. */
	assert_string_equal(t.name, "something else");
	assert_int_equal(store_load(&fx->s, "first", &back, fx->err,
	    sizeof fx->err), 0);
	assert_string_equal(back.name, "first");
	assert_int_equal(back.n, 4);
	assert_true(back.main[3].x == 10.75);
	assert_true(back.reactor[3].x == 8.5);
	take_free(&back);
	assert_int_equal(entries(fx->s.dir), 1);

	/* Not replaced without asking; the file stays as it was. */
	store_path(&fx->s, "first", fx->path, sizeof fx->path);
	before = slurp(fx->path);
	take_free(&t);
	make_take(&t, 2, 0, 20);
	assert_int_equal(store_save(&fx->s, "first", &t, 0, fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, "take 'first' already exists");
	after = slurp(fx->path);
	assert_string_equal(before, after);
	free(after);
	assert_int_equal(entries(fx->s.dir), 1);

	/* Replaced when asked. */
	assert_int_equal(store_save(&fx->s, "first", &t, 1, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(store_load(&fx->s, "first", &back, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(back.n, 2);
	assert_null(back.reactor);
	assert_string_equal(back.name, "first");
	take_free(&back);
	assert_int_equal(entries(fx->s.dir), 1);
	free(before);
	take_free(&t);

	/* Loading what is not there. */
	assert_int_equal(store_load(&fx->s, "ghost", &back, fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, "take 'ghost' does not exist");
	assert_int_equal(back.n, 0);
	assert_null(back.main);
}

/* A dangling link holds the name too: no save through it. */
static void
save_over_dangling_link(void **state)
{
	struct fx *fx = *state;
	struct take t;
	char target[256];

	store_path(&fx->s, "link", fx->path, sizeof fx->path);
	snprintf(target, sizeof target, "%s/elsewhere.take", fx->dir);
	assert_int_equal(symlink(target, fx->path), 0);
	make_take(&t, 2, 0, 1);
	assert_int_equal(store_save(&fx->s, "link", &t, 0, fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, "take 'link' already exists");
	assert_int_equal(access(target, F_OK), -1);
	take_free(&t);
}

static void
save_refuses_bad_take(void **state)
{
	struct fx *fx = *state;
	struct take t;

	make_take(&t, 2, 0, 1);
	t.rate = 0;
	assert_int_equal(store_save(&fx->s, "bad", &t, 0, fx->err,
	    sizeof fx->err), -1);
	assert_non_null(strstr(fx->err, "not written: rate 0 is out of "
	    "range"));
	/* Nothing left: no file, no temporary. */
	assert_int_equal(entries(fx->s.dir), 0);
	take_free(&t);
}

static void
rename_take(void **state)
{
	struct fx *fx = *state;
	struct take a, b;

	save(fx, "old", 6, 1, 5);
	assert_int_equal(store_load(&fx->s, "old", &a, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(store_rename(&fx->s, "old", "new", fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(store_load(&fx->s, "old", &b, fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, "take 'old' does not exist");
	assert_int_equal(store_load(&fx->s, "new", &b, fx->err,
	    sizeof fx->err), 0);
	assert_string_equal(b.name, "new");
	assert_int_equal(b.n, a.n);
	assert_memory_equal(b.main, a.main, a.n * sizeof *a.main);
	assert_memory_equal(b.reactor, a.reactor, a.n * sizeof *a.reactor);
	assert_true(b.rate == a.rate);
	take_free(&a);
	take_free(&b);
	assert_int_equal(entries(fx->s.dir), 1);

	/* Onto an existing take: refused, both untouched. */
	save(fx, "other", 2, 0, 9);
	assert_int_equal(store_rename(&fx->s, "new", "other", fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, "take 'other' already exists");
	assert_int_equal(store_load(&fx->s, "other", &b, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(b.n, 2);
	take_free(&b);
	assert_int_equal(store_load(&fx->s, "new", &b, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(b.n, 6);
	take_free(&b);
	assert_int_equal(store_rename(&fx->s, "new", "new", fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, "take 'new' already exists");

	assert_int_equal(store_rename(&fx->s, "ghost", "spirit", fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, "take 'ghost' does not exist");
	assert_int_equal(entries(fx->s.dir), 2);
}

/* A take that does not parse cannot be renamed: its name is inside. */
static void
rename_broken(void **state)
{
	struct fx *fx = *state;

	store_path(&fx->s, "junk", fx->path, sizeof fx->path);
	write_text(fx->path, "hello\n");
	assert_int_equal(store_rename(&fx->s, "junk", "fine", fx->err,
	    sizeof fx->err), -1);
	snprintf(fx->want, sizeof fx->want, "%s:1: missing column 't'",
	    fx->path);
	assert_int_equal(strncmp(fx->err, fx->want, strlen(fx->want)), 0);
	assert_int_equal(access(fx->path, F_OK), 0);
	assert_int_equal(entries(fx->s.dir), 1);
}

static void
delete_take(void **state)
{
	struct fx *fx = *state;
	struct store_entry *v;
	size_t n;

	save(fx, "doomed", 2, 0, 1);
	save(fx, "kept", 2, 0, 1);
	assert_int_equal(store_delete(&fx->s, "doomed", fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(store_list(&fx->s, &v, &n, fx->err, sizeof fx->err),
	    0);
	assert_int_equal(n, 1);
	assert_string_equal(v[0].name, "kept");
	free(v);
	assert_int_equal(store_delete(&fx->s, "doomed", fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, "take 'doomed' does not exist");
}

/*
 * A free name is free of anything at its path, a dangling link too, and
 * of the name with also appended; a long stem is cut to leave room.
 */
static void
free_name_skips_everything_there(void **state)
{
	struct fx *fx = *state;
	char name[STORE_NAME_MAX], link[PATH_MAX], stem[STORE_NAME_MAX + 8];

	assert_int_equal(store_free_name(&fx->s, "rec", "-path", name,
	    fx->err, sizeof fx->err), 0);
	assert_string_equal(name, "rec");
	save(fx, "rec", 2, 0, 1);
	store_path(&fx->s, "rec-2", link, sizeof link);
	assert_int_equal(symlink("/nonexistent/rec-2", link), 0);
	save(fx, "rec-3-path", 2, 0, 1);
	assert_int_equal(store_free_name(&fx->s, "rec", "-path", name,
	    fx->err, sizeof fx->err), 0);
	assert_string_equal(name, "rec-4");
	/* Without also, rec-3's own path file does not take it. */
	assert_int_equal(store_free_name(&fx->s, "rec", NULL, name, fx->err,
	    sizeof fx->err), 0);
	assert_string_equal(name, "rec-3");
	memset(stem, 'a', sizeof stem - 1);
	stem[sizeof stem - 1] = '\0';
	assert_int_equal(store_free_name(&fx->s, stem, "-path", name, fx->err,
	    sizeof fx->err), 0);
	assert_true(strlen(name) + strlen("-999-path") < STORE_NAME_MAX);
	assert_true(store_name_ok(name));
}

/* A FIFO named like a take is not listed, and the list does not wait. */
static void
list_skips_fifo(void **state)
{
	struct fx *fx = *state;
	struct store_entry *v;
	size_t n;

	save(fx, "real", 2, 0, 1);
	store_path(&fx->s, "pipe", fx->path, sizeof fx->path);
	assert_int_equal(mkfifo(fx->path, 0600), 0);
	assert_int_equal(store_list(&fx->s, &v, &n, fx->err, sizeof fx->err),
	    0);
	assert_int_equal(n, 1);
	assert_string_equal(v[0].name, "real");
	free(v);
}

/* --- names --- */

static void
names(void **state)
{
	char name[100];

	(void)state;
	assert_true(store_name_ok("a"));
	assert_true(store_name_ok("stalker"));
	assert_true(store_name_ok("rec-20240102-030405"));
	assert_true(store_name_ok("Shy_cat.v2"));
	assert_true(store_name_ok("a.."));
	memset(name, 'n', 63);
	name[63] = '\0';
	assert_true(store_name_ok(name));

	name[63] = 'n';
	name[64] = '\0';
	assert_false(store_name_ok(name));
	assert_false(store_name_ok(NULL));
	assert_false(store_name_ok(""));
	assert_false(store_name_ok("."));
	assert_false(store_name_ok(".."));
	assert_false(store_name_ok(".hidden"));
	assert_false(store_name_ok("a/b"));
	assert_false(store_name_ok("/abs"));
	assert_false(store_name_ok("../up"));
	assert_false(store_name_ok("with space"));
	assert_false(store_name_ok("tab\there"));
	assert_false(store_name_ok("new\nline"));
	assert_false(store_name_ok("del\x7f"));
	assert_false(store_name_ok("caf\xc3\xa9"));
	assert_false(store_name_ok("a\\b"));
	assert_false(store_name_ok("star*"));
}

#define BAD_NAME(q) "'" q "' is not a take name: use up to 63 letters, " \
	"digits, '-', '_' and '.', not starting with '.'"

static void
bad_names_refused(void **state)
{
	struct fx *fx = *state;
	struct take t;
	char name[100];

	make_take(&t, 2, 0, 1);
	assert_int_equal(store_save(&fx->s, "a/b", &t, 0, fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, BAD_NAME("a/b"));
	assert_int_equal(store_save(&fx->s, "..", &t, 1, fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, BAD_NAME(".."));
	assert_int_equal(store_save(&fx->s, "", &t, 0, fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, "a take needs a name");
	/* Control characters shown as '?': the message stays one line. */
	assert_int_equal(store_save(&fx->s, "two\nlines", &t, 0, fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, BAD_NAME("two?lines"));
	/* A long name is quoted short. */
	memset(name, 'n', 64);
	name[64] = '\0';
	assert_int_equal(store_save(&fx->s, name, &t, 0, fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err,
	    BAD_NAME("nnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnn..."));
	assert_int_equal(entries(fx->s.dir), 0);

	take_free(&t);
	save(fx, "good", 2, 0, 1);
	assert_int_equal(store_load(&fx->s, "../good", &t, fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, BAD_NAME("../good"));
	assert_int_equal(store_rename(&fx->s, "good", "with space", fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, BAD_NAME("with space"));
	assert_int_equal(store_rename(&fx->s, "go od", "good2", fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, BAD_NAME("go od"));
	assert_int_equal(store_delete(&fx->s, ".good", fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, BAD_NAME(".good"));
	assert_int_equal(entries(fx->s.dir), 1);
	take_free(&t);
}

/* --- the listing as a cache --- */

/* Overwrite path in place, same size and inode, and keep its mtime. */
static void
scribble_keeping_mtime(const char *path, const struct timespec *mtim)
{
	struct timespec ts[2];
	struct stat st;
	FILE *f;

	assert_int_equal(stat(path, &st), 0);
	f = fopen(path, "r+");
	assert_non_null(f);
	for (off_t i = 0; i < st.st_size; i++)
		fputc(i % 10 == 9 ? '\n' : 'z', f);
	assert_int_equal(fclose(f), 0);
	ts[0] = st.st_atim;
	ts[1] = *mtim;
	assert_int_equal(utimensat(AT_FDCWD, path, ts, 0), 0);
}

/* Files unchanged are not read again; changed, new and gone ones are. */
static void
relist_reads_only_changes(void **state)
{
	struct fx *fx = *state;
	struct store_entry *v = NULL;
	struct timespec ts;
	struct stat st;
	size_t n = 0;

	save(fx, "a", 5, 1, 1);
	save(fx, "b", 7, 0, 2);
	save(fx, "c", 3, 0, 3);
	assert_int_equal(store_relist(&fx->s, &v, &n, INFINITY, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(n, 3);
	assert_int_equal(v[0].rows, 5);
	assert_true(fabs(v[0].seconds - 5 / 40.0) < 1e-12);
	assert_int_equal(v[0].pending + v[1].pending + v[2].pending, 0);

	/*
	 * "a" turned to rubbish behind the store's back, but with the same
	 * size, inode and mtime: the listing keeps what it read, which
	 * shows it was not read again.
	 */
	store_path(&fx->s, "a", fx->path, sizeof fx->path);
	assert_int_equal(stat(fx->path, &st), 0);
	scribble_keeping_mtime(fx->path, &st.st_mtim);
	assert_int_equal(store_delete(&fx->s, "c", fx->err, sizeof fx->err),
	    0);
	save(fx, "d", 9, 1, 4);
	assert_int_equal(store_relist(&fx->s, &v, &n, INFINITY, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(n, 3);
	assert_string_equal(v[0].name, "a");
	assert_int_equal(v[0].rows, 5);
	assert_int_equal(v[0].broken, 0);
	assert_string_equal(v[1].name, "b");
	assert_int_equal(v[1].rows, 7);
	assert_string_equal(v[2].name, "d");
	assert_int_equal(v[2].rows, 9);
	assert_int_equal(v[2].behaviour, 1);

	/* Its mtime moves by a nanosecond: now it is read, and broken. */
	ts = st.st_mtim;
	ts.tv_nsec = (ts.tv_nsec + 1) % 1000000000L;
	scribble_keeping_mtime(fx->path, &ts);
	assert_int_equal(store_relist(&fx->s, &v, &n, INFINITY, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(v[0].broken, 1);
	assert_int_equal(v[0].rows, 0);
	assert_int_equal(strncmp(v[0].error, "a.take:1:", 9), 0);

	/* A take saved anew under the same name: a new inode. */
	assert_int_equal(unlink(fx->path), 0);
	save(fx, "a", 6, 0, 5);
	assert_int_equal(store_relist(&fx->s, &v, &n, INFINITY, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(v[0].broken, 0);
	assert_int_equal(v[0].rows, 6);
	free(v);
}

/* Out of time, files are listed pending; store_fill() reads them. */
static void
relist_budget_and_fill(void **state)
{
	struct fx *fx = *state;
	struct store_entry *v = NULL;
	size_t n = 0;

	save(fx, "a", 5, 1, 1);
	save(fx, "b", 7, 0, 2);
	save(fx, "c", 3, 1, 3);
	assert_int_equal(store_relist(&fx->s, &v, &n, 0, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(n, 3);
	for (size_t i = 0; i < n; i++) {
		assert_int_equal(v[i].pending, 1);
		assert_int_equal(v[i].rows, 0);
		assert_int_equal(v[i].broken, 0);
		assert_true(v[i].mtime > 0);
	}
	/* At least one each call, however short the time. */
	assert_int_equal(store_fill(&fx->s, v, n, 0), 2);
	assert_int_equal(v[0].pending, 0);
	assert_int_equal(v[0].rows, 5);
	assert_int_equal(store_fill(&fx->s, v, n, INFINITY), 0);
	assert_int_equal(v[1].rows, 7);
	assert_int_equal(v[2].rows, 3);
	assert_int_equal(v[2].behaviour, 1);

	/* Filled entries are a cache like any other. */
	assert_int_equal(store_relist(&fx->s, &v, &n, 0, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(v[0].pending + v[1].pending + v[2].pending, 0);
	assert_int_equal(v[1].rows, 7);
	free(v);
}

/* A listed file whose name is no take name: renamed to one, deleted. */
static void
bad_name_entries_renamed_and_deleted(void **state)
{
	struct fx *fx = *state;
	struct store_entry *v = NULL, outside;
	char sub[PATH_MAX + 200], longname[100];
	struct take t;
	size_t n = 0;

	save(fx, "src", 4, 1, 1);
	store_path(&fx->s, "src", fx->path, sizeof fx->path);
	snprintf(sub, sizeof sub, "%s/my take.take", fx->s.dir);
	assert_int_equal(rename(fx->path, sub), 0);
	memset(longname, 'x', 80);
	longname[80] = '\0';
	snprintf(sub, sizeof sub, "%s/%s.take", fx->s.dir, longname);
	write_text(sub, "t,main_x,main_y,main_dir\n0,0,0,0\n");
	assert_int_equal(store_list(&fx->s, &v, &n, fx->err, sizeof fx->err),
	    0);
	assert_int_equal(n, 2);
	assert_string_equal(v[0].name, "my take");
	assert_int_equal(v[0].badname, 1);
	assert_int_equal(v[0].broken, 1);
	/* Read all the same, so the list can say what it is. */
	assert_int_equal(v[0].rows, 4);
	assert_int_equal(v[0].behaviour, 1);
	assert_int_equal(v[1].badname, 1);

	/* Not to another bad name, nor over a take. */
	assert_int_equal(store_rename_entry(&fx->s, &v[0], "still bad",
	    fx->err, sizeof fx->err), -1);
	assert_string_equal(fx->err, BAD_NAME("still bad"));
	save(fx, "taken", 2, 0, 2);
	assert_int_equal(store_rename_entry(&fx->s, &v[0], "taken", fx->err,
	    sizeof fx->err), -1);
	assert_string_equal(fx->err, "take 'taken' already exists");

	assert_int_equal(store_rename_entry(&fx->s, &v[0], "mine", fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(access(v[0].path, F_OK), -1);
	assert_int_equal(store_load(&fx->s, "mine", &t, fx->err,
	    sizeof fx->err), 0);
	assert_string_equal(t.name, "mine");
	assert_int_equal(t.n, 4);
	take_free(&t);

	assert_int_equal(store_delete_entry(&fx->s, &v[1], fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(access(v[1].path, F_OK), -1);
	assert_int_equal(store_delete_entry(&fx->s, &v[1], fx->err,
	    sizeof fx->err), -1);

	/* Only files of the store itself. */
	memset(&outside, 0, sizeof outside);
	snprintf(outside.path, sizeof outside.path, "%s/elsewhere.take",
	    fx->dir);
	write_text(outside.path, "t,main_x,main_y,main_dir\n0,0,0,0\n");
	assert_int_equal(store_delete_entry(&fx->s, &outside, fx->err,
	    sizeof fx->err), -1);
	assert_int_equal(access(outside.path, F_OK), 0);
	free(v);
}

/*
 * The list counts rows by their lines and checks the header and first
 * rows: comments, blank lines, CRLF, a byte order mark and lines that
 * cross the reader's buffers all count as take_read() counts them.
 */
static void
list_counts_rows_by_lines(void **state)
{
	struct fx *fx = *state;
	struct store_entry *v;
	struct take t;
	char sub[PATH_MAX + 200];
	size_t n, len = 0;
	char *text = malloc(200000);

	assert_non_null(text);
	len += (size_t)sprintf(text + len, "\xef\xbb\xbf# puppetmaster take "
	    "v1\r\n# rate: 20\r\n\r\n  t,main_x,main_y,main_dir\r\n");
	for (int i = 0; i < 3000; i++) {
		len += (size_t)sprintf(text + len, "%s%.3f,%d.123456789,1,0\r\n",
		    i % 7 == 0 ? "  " : "", i / 20.0, i % 50);
		if (i % 500 == 0)
			len += (size_t)sprintf(text + len, "# a note\r\n\t\r\n");
	}
	snprintf(sub, sizeof sub, "%s/long.take", fx->s.dir);
	write_file(sub, text, len);
	/* Fine at the start, a fault far in: the list cannot tell. */
	len = (size_t)sprintf(text, "t,main_x,main_y,main_dir\n");
	for (int i = 0; i < 2000; i++)
		len += (size_t)sprintf(text + len, "%.3f,1,1,%s\n", i / 40.0,
		    i == 1500 ? "x" : "0");
	snprintf(sub, sizeof sub, "%s/late.take", fx->s.dir);
	write_file(sub, text, len);
	snprintf(sub, sizeof sub, "%s/empty.take", fx->s.dir);
	write_file(sub, "", 0);
	snprintf(sub, sizeof sub, "%s/header.take", fx->s.dir);
	write_text(sub, "t,main_x,main_y,main_dir");
	free(text);

	assert_int_equal(store_list(&fx->s, &v, &n, fx->err, sizeof fx->err),
	    0);
	assert_int_equal(n, 4);
	assert_string_equal(v[0].name, "empty");
	assert_int_equal(v[0].broken, 1);
	assert_string_equal(v[0].error, "empty.take: empty file, no header "
	    "row");
	assert_string_equal(v[1].name, "header");
	assert_int_equal(v[1].broken, 1);
	assert_string_equal(v[1].error, "header.take:1: no data rows");
	assert_string_equal(v[2].name, "late");
	assert_int_equal(v[2].broken, 0);
	assert_int_equal(v[2].rows, 2000);
	assert_string_equal(v[3].name, "long");
	assert_int_equal(v[3].broken, 0);
	assert_int_equal(store_load(&fx->s, "long", &t, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(v[3].rows, t.n);
	assert_int_equal(v[3].rows, 3000);
	assert_true(fabs(v[3].seconds - 150) < 1e-9);
	take_free(&t);
	/* Loading it finds the fault. */
	assert_int_equal(store_load(&fx->s, "late", &t, fx->err,
	    sizeof fx->err), -1);
	assert_non_null(strstr(fx->err, "late.take:1502:"));
	free(v);
}

#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)

/*
 * The bundled behaviours list after the user's takes, marked, and load;
 * they are never renamed or deleted.  The takes folder given as the
 * bundled one is not listed twice.
 */
static void
bundled_listed_read_only(void **state)
{
	struct fx *fx = *state;
	struct store b;
	struct store_entry *e = NULL;
	struct take t;
	size_t n = 0;

	snprintf(fx->path, sizeof fx->path, "%s/bundled", fx->dir);
	assert_int_equal(store_open(&b, fx->path, fx->err, sizeof fx->err), 0);
	make_take(&t, 50, 1, 3);
	assert_int_equal(store_save(&b, "aaa", &t, 0, fx->err,
	    sizeof fx->err), 0);
	take_free(&t);
	save(fx, "zzz", 50, 1, 1);
	store_bundle(&fx->s, fx->path);
	assert_int_equal(store_list(&fx->s, &e, &n, fx->err, sizeof fx->err),
	    0);
	assert_int_equal(n, 2);
	assert_string_equal(e[0].name, "zzz");
	assert_false(e[0].bundled);
	assert_string_equal(e[1].name, "aaa");
	assert_true(e[1].bundled && e[1].behaviour && e[1].rows == 50);
	assert_int_equal(store_load_entry(&fx->s, &e[1], &t, fx->err,
	    sizeof fx->err), 0);
	assert_int_equal(t.n, 50);
	take_free(&t);
	assert_int_equal(store_delete_entry(&fx->s, &e[1], fx->err,
	    sizeof fx->err), -1);
	assert_non_null(strstr(fx->err, "aaa is bundled, read-only, not "
	    "deleted"));
	assert_int_equal(store_rename_entry(&fx->s, &e[1], "bbb", fx->err,
	    sizeof fx->err), -1);
	assert_non_null(strstr(fx->err, "not renamed"));
	assert_int_equal(entries(fx->path), 1);
	free(e);
	store_bundle(&fx->s, fx->s.dir);
	e = NULL;
	assert_int_equal(store_list(&fx->s, &e, &n, fx->err, sizeof fx->err),
	    0);
	assert_int_equal(n, 1);
	free(e);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		T(open_xdg_creates),
		T(bundled_listed_read_only),
		T(open_home_default),
		T(open_home_from_password_entry),
		T(open_given_dir),
		T(open_not_a_directory),
		T(open_unwritable),
		T(list_sorted),
		T(list_long_file_name),
		T(list_gone_dir),
		T(save_load_replace),
		T(save_over_dangling_link),
		T(save_refuses_bad_take),
		T(rename_take),
		T(rename_broken),
		T(delete_take),
		T(free_name_skips_everything_there),
		T(list_skips_fifo),
		T(names),
		T(bad_names_refused),
		T(relist_reads_only_changes),
		T(relist_budget_and_fill),
		T(list_counts_rows_by_lines),
		T(bad_name_entries_renamed_and_deleted),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
