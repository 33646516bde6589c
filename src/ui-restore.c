/* SPDX-License-Identifier: ISC */
/*
 * ui-restore.c - put the terminal back when a signal kills the program.
 *
 * endwin() cannot run in a signal handler, so the strings it would send
 * are made beforehand from the terminal's own terminfo (padding done by
 * tputs): mouse off, keypad off, attributes off, the cursor shown, the
 * main screen back.  The handler only write(2)s them, puts the line
 * modes back with tcsetattr(3) and dies of the signal.
 */
#include <curses.h>
#include <signal.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

#include "input.h"
#include "safe-output.h"
#include "ui.h"

/* For tputs(); last, as its macros (lines, columns...) clash with names. */
#include <term.h>

static char restore[512];
static size_t restore_len;
static struct termios saved_tty;
static int have_saved_tty;

/* Signals that end the program at once, without the loop's clean exit. */
static const int fatal_signals[] = {
	SIGQUIT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGSYS,
	SIGALRM, SIGUSR1, SIGUSR2, SIGXCPU, SIGXFSZ,
};

static int
append(int c)
{
	if (restore_len + 1 < sizeof restore)
		restore[restore_len++] = (char)c;
	return c;
}

/* Append terminfo capability cap, if the terminal has it. */
static void
append_cap(const char *cap)
{
	char *s = tigetstr(cap);

	if (s != NULL && s != (char *)-1)
		tputs(s, 1, append);
}

static void
on_fatal(int sig)
{
	safe_output_remove_temps();	/* a take being saved */
	(void)!write(STDOUT_FILENO, restore, restore_len);
	if (have_saved_tty)
		(void)tcsetattr(STDIN_FILENO, TCSANOW, &saved_tty);
	signal(sig, SIG_DFL);
	raise(sig);
}

void
ui_restore_save_tty(void)
{
	have_saved_tty = tcgetattr(STDIN_FILENO, &saved_tty) == 0;
}

void
ui_restore_catch(void)
{
	const char *mouse = input_curses_mouse_off();
	struct sigaction sa;

	restore_len = 0;
	while (*mouse != '\0')
		append(*mouse++);
	append_cap("rmkx");
	append_cap("sgr0");
	append_cap("cnorm");
	append_cap("rmcup");
	append('\r');
	append('\n');

	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_fatal;
	sa.sa_flags = SA_RESETHAND;
	for (size_t i = 0; i < sizeof fatal_signals / sizeof fatal_signals[0];
	    i++)
		sigaction(fatal_signals[i], &sa, NULL);
}
