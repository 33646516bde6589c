#!/bin/sh
# SPDX-License-Identifier: ISC
# Bytes per second the interface writes to its terminal while playing,
# with both characters moving: the program runs in an 80x24 tmux pane,
# tmux's pipe-pane counts every byte it writes, and the keys walk the
# main character round a square for about 10 s (the reactor follows).
#
#   sh tools/bandwidth.sh [PUPPETMASTER] [extra options, e.g. --ascii]
#   BW_KEYS=T sh tools/bandwidth.sh     (keys sent first: T = trail on)
#
# Prints the bytes, the program's own elapsed time and frame count (from
# its status line), bytes per second and per frame.
set -eu
pm=${1:-./puppetmaster}
[ $# -gt 0 ] && shift
sock=pm-bw-$$
out=$(mktemp)
takes=$(mktemp -d)
T() { tmux -L "$sock" "$@"; }
trap 'T kill-server 2>/dev/null; rm -rf "$out" "$takes"' EXIT

T -f /dev/null new-session -d -s bw -x 80 -y 24 \
    "env LANG=C.UTF-8 TERM=tmux-256color $pm --takes-dir $takes $*; sleep 30"
sleep 1
[ -n "${BW_KEYS:-}" ] && T send-keys -t bw "$BW_KEYS"
T pipe-pane -t bw "cat >> $out"
sleep 0.2
start=$(wc -c <"$out")
status0=$(T capture-pane -p -t bw | head -n 1)
for lap in 1 2 3; do
	for k in Right Up Left Down; do
		i=0
		while [ $i -lt 25 ]; do
			T send-keys -t bw "$k"
			sleep 0.033
			i=$((i + 1))
		done
	done
done
status1=$(T capture-pane -p -t bw | head -n 1)
end=$(wc -c <"$out")
T pipe-pane -t bw
bytes=$((end - start))
# The program's elapsed seconds, from its status line (to 0.25 s).
t0=$(echo "$status0" | sed -n 's/.* \([0-9.]*\)s .*/\1/p')
t1=$(echo "$status1" | sed -n 's/.* \([0-9.]*\)s .*/\1/p')
awk -v b="$bytes" -v t0="$t0" -v t1="$t1" 'BEGIN {
	d = t1 - t0
	printf "bytes written: %d over %.1f s of play (%d frames at 40 Hz)\n", b, d, d * 40
	printf "bandwidth: %.0f bytes/s, %.1f bytes per frame\n", b / d, b / (d * 40)
}'
