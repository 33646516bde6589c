#!/bin/sh
# SPDX-License-Identifier: ISC
# Run one test under a time limit, so a hang fails instead of stalling
# make check.  Exit codes pass through (0 pass, 77 skip, else fail).
limit=${TEST_TIMEOUT:-300}
case $1 in
*.sh) set -- sh "$@" ;;
esac
timeout --kill-after=10 "$limit" "$@"
rc=$?
if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
	echo "$*: timed out after ${limit}s" >&2
	exit 1
fi
exit "$rc"
