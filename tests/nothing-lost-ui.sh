#!/bin/sh
# SPDX-License-Identifier: ISC
# The interface's part of the catalogue of ways a user's work was lost
# (issue 32), in tmux at 80x24 as a person would meet them: each case
# failed on the program before the fix.  See nothing-lost.sh.
. "${TOP_SRCDIR:?}/tests/ui-lib.sh"
export HOME="$TMP/home" XDG_DATA_HOME="$TMP/xdg" LC_ALL=C.UTF-8 TZ=UTC
mkdir -p "$HOME"

# --- review, trim, load and recording names ---

finish
