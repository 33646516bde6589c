#!/bin/sh
# SPDX-License-Identifier: ISC
# The tests as a Debian buildd runs them: a HOME that is not there, no
# XDG_* folders, LC_ALL=C.UTF-8, no terminal (a session of its own,
# standard input from /dev/null, no TERM) and umask 077.  Run in a built
# tree.  With no arguments, or make's (TESTS='tests/cli.sh', -j4), it
# runs make check; given a command, that command (CI gives it the
# README's, sh tools/setup.sh test).
#
#	sh tools/buildd-check.sh -j4
#	sh tools/buildd-check.sh sh tools/setup.sh test
if [ $# -eq 0 ] || [ "${1#-}" != "$1" ] || [ "${1#*=}" != "$1" ]; then
	set -- make check "$@"
fi
exec env -u XDG_DATA_HOME -u XDG_CONFIG_HOME -u XDG_CACHE_HOME \
    -u XDG_STATE_HOME -u XDG_RUNTIME_DIR -u TERM -u COLUMNS -u LINES \
    -u LANG -u LANGUAGE HOME=/sbuild-nonexistent LC_ALL=C.UTF-8 \
    setsid -w sh -c 'umask 077 && exec "$@"' sh "$@" </dev/null
