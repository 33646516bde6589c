#!/bin/sh
# SPDX-License-Identifier: ISC
# fidelity-panel.sh - tell a change of the engine's fidelity from noise.
#
#   tools/fidelity-panel.sh run [-n SETS] [-b BASE] OUT FIDELITY [ARGS...]
#   tools/fidelity-panel.sh compare A B
#   tools/fidelity-panel.sh floor PANEL
#
# A set of the fidelity benchmark's paths moves its sum of the seven
# kinds' scores by 0.05 or so from seed to seed, so a change that lowers
# the mean of a few sets by 2% may be nothing.  `run` plays FIDELITY
# (tests/fidelity, with ARGS: --set NAME=VALUE, --tune N...) on a panel
# of evaluation sets no choice has seen: SETS seeds (20) from BASE (2000)
# in steps of 100 by this hand's puppeteers, and half as many by each of
# the other two hands (--style 1 and 2), and writes one line per set and
# kind, "SET KIND SCORE NAMED/PATHS AGAIN LAG R AGAIN_LAG AGAIN_R" (NAMED:
# the paths the benchmark's classifier named right; AGAIN: the puppeteer
# again's score, a second take of the same puppeteer; LAG and R: the
# shift in ms that best aligns the reaction's distance to the main
# character with its puppeteer's, and their correlation there; then the
# puppeteer again's; then JERK, the engine's path jerk over its
# puppeteer's, FLIGHT and PUPP_FLIGHT, the % of approaches the engine
# and the puppeteer flee, and KEEP, the % of steps nearer than the
# demonstrated distance against an approaching main character, "-" for
# a kind that does not keep away), to OUT.  `compare` pairs two such panels set
# by set: the mean sums, how many sets B scores lower on, the two-sided
# sign test's p of that, the paired t of the change, and the same per
# hand and per kind, with the paths each kind was named right on.  Choose on one panel (BASE 2000) and confirm on another
# (BASE 4000): a change chosen on a panel has seen it.  `floor` puts a
# panel's engine beside the puppeteer again, kind by kind: a goal below
# what a second take scores asks more than the demonstrator gives; and
# the same of the lag, which means something only where it correlates.
set -u
prog=fidelity-panel

die() {
	echo "$prog: $*" >&2
	exit 1
}

usage() {
	echo "usage: $prog run [-n SETS] [-b BASE] OUT FIDELITY [ARGS...]" \
	    "| $prog compare A B | $prog floor PANEL" >&2
	exit 2
}

is_count() {
	case $1 in '' | *[!0-9]*) return 1 ;; esac
	[ "$1" -ge "$2" ]
}

# One set: FIDELITY's scores and lags, as the lines of a panel.
one_set() {
	name=$1 style=$2 seed=$3 dir=$4
	shift 4
	"$@" --style "$style" --only evaluation --evaluation-seed "$seed" \
	    >"$dir/$name.out" 2>"$dir/$name.err"
	echo $? >"$dir/$name.rc"
	# The lag (ms) and its correlation, the engine's and the again's,
	# are in the table of the start; the scores in the summary after it.
	# The flight shares (engine, puppeteer) and the keep-away share
	# against an approach ("-" where not checked) in the flight table;
	# a benchmark from before it had one gives the 9 fields alone.
	awk -v set="$name" '/^the start /{ t = 1; next }
	    t && /^  kind /{ next }
	    t && /^  [a-z]+ +[0-9]/{ lag[$1] = $7 " " $8 " " $9 " " $10 }
	    t && /^$/{ t = 0 }
	    /^flight /{ f = 1; next }
	    f && /^  kind /{ next }
	    f && /^  [a-z]+ +[0-9]/{ sub(/%/, "", $2); sub(/%/, "", $3)
		sub(/%/, "", $9); fl[$1] = $2 " " $3 " " $9 }
	    f && /^$/{ f = 0 }
	    /^summary, /{ s = 1; next }
	    s && /^  [a-z]+ +[0-9]/{ x = ($1 in fl) ? " " $5 " " fl[$1] : ""
		print set, $1, $2, $(NF - 1), $3, lag[$1] x }' \
	    "$dir/$name.out" >"$dir/$name.rows"
}

run_panel() {
	sets=20 base=2000
	while [ $# -gt 0 ]; do
		case $1 in
		-n) [ $# -ge 2 ] || usage; sets=$2; shift 2 ;;
		-b) [ $# -ge 2 ] || usage; base=$2; shift 2 ;;
		-*) usage ;;
		*) break ;;
		esac
	done
	[ $# -ge 2 ] || usage
	is_count "$sets" 2 || die "-n $sets: want a whole number of sets, 2 or more"
	is_count "$base" 1 || die "-b $base: want a seed, 1 or more"
	out=$1
	shift
	[ -x "$1" ] || die "$1: not an executable fidelity benchmark"
	# Before the minutes of work, not after them.
	outdir=$(dirname "$out")
	[ -d "$outdir" ] && [ -w "$outdir" ] || die "$out: cannot write"
	dir=$(mktemp -d "${TMPDIR:-/tmp}/$prog.XXXXXX") || exit 1
	trap 'rm -rf "$dir"' EXIT
	jobs=$(nproc 2>/dev/null || echo 2)
	list=
	i=0
	while [ "$i" -lt "$sets" ]; do
		list="$list 0:$((base + 100 * i))"
		i=$((i + 1))
	done
	for style in 1 2; do
		i=0
		while [ "$i" -lt $((sets / 2)) ]; do
			list="$list $style:$((base + 100 * i))"
			i=$((i + 1))
		done
	done
	n=0
	for s in $list; do
		one_set "s${s%%:*}-${s#*:}" "${s%%:*}" "${s#*:}" "$dir" "$@" &
		n=$((n + 1))
		[ $((n % jobs)) -eq 0 ] && wait
	done
	wait
	for s in $list; do
		name="s${s%%:*}-${s#*:}"
		rc=$(cat "$dir/$name.rc")
		[ "$rc" -eq 0 ] ||
		    die "set $name: $1 failed (status $rc): $(head -n 1 "$dir/$name.err")"
		[ "$(wc -l <"$dir/$name.rows")" -gt 0 ] ||
		    die "set $name: $1 printed no summary"
		cat "$dir/$name.rows"
	done >"$dir/panel"
	# Whole or not at all: an OUT already there is not half overwritten.
	if ! cp "$dir/panel" "$out.$$" 2>/dev/null ||
	    ! mv "$out.$$" "$out" 2>/dev/null; then
		rm -f "$out.$$"
		die "$out: cannot write"
	fi
	echo "$prog: $n sets, $(wc -l <"$out") scores in $out"
}

# The panels' lines, read by compare and floor: score[file, set, kind],
# named[] and paths[] of it, again[], lag[], r[], again_lag[] and
# again_r[] (or none, in a panel from before they were kept), sum[file,
# set], sets[file, set], and the kinds in their order, kind[1..nk].  A
# bad line stops it, named.
# The awk program is meant to be in single quotes.
# shellcheck disable=SC2016
read_panels='
	function bad(msg) { printf "%s: %s:%d: %s\n", prog, FILENAME, FNR,
	    msg > "/dev/stderr"; failed = 1; exit 1 }
	FNR == 1 { file++ }
	{
		if ((NF != 4 && NF != 9 && NF != 13) || $3 !~ /^[0-9.]+$/ ||
		    $4 !~ /^[0-9]+\/[0-9]+$/ || (NF >= 9 &&
		    ($5 !~ /^[0-9.]+$/ || $6 !~ /^-?[0-9]+$/ ||
		    $7 !~ /^-?[0-9.]+$/ || $8 !~ /^-?[0-9]+$/ ||
		    $9 !~ /^-?[0-9.]+$/)) || (NF == 13 &&
		    ($10 !~ /^[0-9.]+$/ || $11 !~ /^[0-9]+$/ ||
		    $12 !~ /^[0-9]+$/ || $13 !~ /^([0-9.]+|-)$/)))
			bad("not \"SET KIND SCORE NAMED/PATHS" \
			    " [AGAIN LAG R AGAIN_LAG AGAIN_R" \
			    " [JERK FLIGHT PUPP_FLIGHT KEEP]]\"")
		if ((file, $1, $2) in score)
			bad("set " $1 " kind " $2 " twice")
		score[file, $1, $2] = $3 + 0
		split($4, part, "/")
		named[file, $1, $2] = part[1] + 0
		paths[file, $1, $2] = part[2] + 0
		if (NF >= 9) {
			again[file, $1, $2] = $5 + 0
			lag[file, $1, $2] = $6 + 0
			r[file, $1, $2] = $7 + 0
			again_lag[file, $1, $2] = $8 + 0
			again_r[file, $1, $2] = $9 + 0
		}
		if (NF == 13) {
			jerk[file, $1, $2] = $10 + 0
			flight[file, $1, $2] = $11 + 0
			pflight[file, $1, $2] = $12 + 0
			if ($13 != "-")
				keep[file, $1, $2] = $13 + 0
		}
		sum[file, $1] += $3
		sets[file, $1] = 1
		if (file == 1 && !($2 in kseen)) { kseen[$2] = 1; kind[++nk] = $2 }
	}
'

# Each of the panels named is there to read and not empty.
readable() {
	for f in "$@"; do
		[ -r "$f" ] || die "$f: cannot read"
		[ -s "$f" ] || die "$f: empty"
	done
}

compare() {
	[ $# -eq 2 ] || usage
	readable "$1" "$2"
	awk -v prog="$prog" "$read_panels"'
	# Two-sided sign test: p of w or fewer (or more) of n, at p = 1/2.
	function sign_p(w, n,   k, i, c, p) {
		k = w < n - w ? w : n - w
		c = 0.5 ^ n
		p = 0
		for (i = 0; i <= k; i++) {
			p += c
			c = c * (n - i) / (i + 1)
		}
		p *= 2
		return p > 1 ? 1 : p
	}
	# One line: the mean sums of the sets whose name starts with pre.
	function line(label, pre,   s, n, a, b, d, dd, lower, higher, md, sd, t,
	    pct, ts) {
		n = a = b = dd = lower = higher = 0
		for (s in common) {
			if (index(s, pre) != 1)
				continue
			n++
			a += sum[1, s]
			b += sum[2, s]
			d[n] = sum[2, s] - sum[1, s]
			if (d[n] < 0) lower++
			else if (d[n] > 0) higher++
		}
		if (n == 0)
			return
		md = (b - a) / n
		for (s = 1; s <= n; s++)
			dd += (d[s] - md) ^ 2
		sd = n > 1 ? sqrt(dd / (n - 1)) : 0
		t = sd > 0 ? md / (sd / sqrt(n)) : 0
		pct = a > 0 ? 100 * (b - a) / a : 0
		ts = n > 1 ? sprintf("%+.2f", t) : "-"
		printf "%-8s %3d sets  A %.3f  B %.3f  %+5.1f%%  B lower on %d, " \
		    "higher on %d  sign p %.3f  paired t %s\n", label, n,
		    a / n, b / n, pct, lower, higher,
		    sign_p(lower, lower + higher), ts
	}
	END {
		if (failed)
			exit 1
		ncommon = 0
		for (k in sets) {
			split(k, part, SUBSEP)
			if (part[1] == 1 && ((2, part[2]) in sets)) {
				common[part[2]] = 1
				ncommon++
			}
		}
		if (ncommon == 0) {
			printf "%s: %s and %s have no set in common\n", prog,
			    ARGV[1], ARGV[2] > "/dev/stderr"
			exit 1
		}
		line("all", "")
		for (h = 0; h <= 2; h++)
			line("hand " h, "s" h "-")
		printf "per kind (A, B, sets B is lower on; paths named right," \
		    " A and B):\n"
		for (i = 1; i <= nk; i++) {
			a = b = lower = n = na = nb = pa = pb = 0
			for (s in common) {
				if (!((1, s, kind[i]) in score) ||
				    !((2, s, kind[i]) in score))
					continue
				n++
				a += score[1, s, kind[i]]
				b += score[2, s, kind[i]]
				lower += score[2, s, kind[i]] < score[1, s, kind[i]]
				na += named[1, s, kind[i]]
				nb += named[2, s, kind[i]]
				pa += paths[1, s, kind[i]]
				pb += paths[2, s, kind[i]]
			}
			if (n > 0)
				printf "  %-9s %.3f %.3f %d/%d  named %d/%d %d/%d\n",
				    kind[i], a / n, b / n, lower, n, na, pa, nb, pb
		}
	}' "$1" "$2"
}

# One panel's engine beside the puppeteer again, kind by kind: the mean
# scores, the engine's as times the again's, and the sets the engine
# scores at or below the again on; then the median size of the lag, the
# sets it is under 100 ms on (the issue's bound), and the mean
# correlation it was read at, each the engine's and the again's; and,
# for a panel that kept them, the mean and worst path jerk over the
# puppeteer's, the mean flight shares and the keep-away share.
floor() {
	[ $# -eq 1 ] || usage
	readable "$1"
	awk -v prog="$prog" "$read_panels"'
	# The median of v[1..n], sorted in place.
	function median(v, n,   i, j, x) {
		for (i = 2; i <= n; i++) {
			x = v[i]
			for (j = i - 1; j >= 1 && v[j] > x; j--)
				v[j + 1] = v[j]
			v[j + 1] = x
		}
		return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
	}
	function abs(x) { return x < 0 ? -x : x }
	END {
		if (failed)
			exit 1
		printf "%-9s %4s %7s %7s %6s  %s\n", "kind", "sets", "engine",
		    "again", "times", "sets at or below the again"
		for (i = 1; i <= nk; i++) {
			n = e = a = below = under = again_under = sr = sar = 0
			split("", el)
			split("", al)
			for (k in score) {
				split(k, part, SUBSEP)
				if (part[3] != kind[i])
					continue
				if (!(k in again)) {
					printf "%s: %s: no puppeteer again" \
					    " (a panel from before it was kept)\n",
					    prog, ARGV[1] > "/dev/stderr"
					exit 1
				}
				n++
				e += score[k]
				a += again[k]
				below += score[k] <= again[k]
				el[n] = abs(lag[k])
				al[n] = abs(again_lag[k])
				under += el[n] < 100
				again_under += al[n] < 100
				sr += r[k]
				sar += again_r[k]
				if (k in jerk) {
					nj++
					sj += jerk[k]
					wj = jerk[k] > wj ? jerk[k] : wj
					sf += flight[k]
					spf += pflight[k]
					if (k in keep) {
						nk2++
						sk += keep[k]
					}
				}
			}
			jl[i] = sprintf("%-9s %4d %6.2f %6.2f %5.0f%% %5.0f%% %6s",
			    kind[i], n, sj / (n ? n : 1), wj, sf / (n ? n : 1),
			    spf / (n ? n : 1),
			    nk2 ? sprintf("%5.1f%%", sk / nk2) : "-")
			sj = wj = sf = spf = sk = nk2 = 0
			printf "%-9s %4d %7.3f %7.3f %6.2f  %d\n", kind[i], n,
			    e / n, a / n, (a > 0 ? e / a : 0), below
			te += e / n
			ta += a / n
			lags[i] = sprintf("%-9s %4d %6.0f %6.0f   %7s %7s   " \
			    "%5.2f %5.2f", kind[i], n, median(el, n),
			    median(al, n), under "/" n, again_under "/" n,
			    sr / n, sar / n)
		}
		printf "%-9s %4s %7.3f %7.3f %6.2f\n", "sum", "", te, ta,
		    (ta > 0 ? te / ta : 0)
		printf "\n%-9s %4s %13s %17s %11s\n", "lag", "sets",
		    "median ms", "under 100 ms", "mean r"
		for (i = 1; i <= nk; i++)
			print lags[i]
		if (!nj)
			exit 0
		printf "\n%-9s %4s %6s %6s %6s %6s %6s\n", "kind", "sets",
		    "jerk", "worst", "flight", "pupp", "keep"
		for (i = 1; i <= nk; i++)
			print jl[i]
	}' "$1"
}

[ $# -ge 1 ] || usage
cmd=$1
shift
case $cmd in
run) run_panel "$@" ;;
compare) compare "$@" ;;
floor) floor "$@" ;;
*) usage ;;
esac
