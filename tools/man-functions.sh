#!/bin/sh
# SPDX-License-Identifier: ISC
# man-functions.sh HEADER OUTDIR VERSION DATE - a manual page per
# function of puppetmaster.h, made from the header's own comments (the
# one source: what a declaration's comment says is what its page says).
#
#	sh tools/man-functions.sh src/engine/puppetmaster.h man/functions \
#	    0.7.90 2026-12-24
#	sh tools/man-functions.sh --list src/engine/puppetmaster.h
#
# A paragraph of the header (lines between blank lines) that declares
# functions gets one page, under its first function's name, with the
# declarations as SYNOPSIS and the comments as DESCRIPTION; the other
# functions it declares are links to it.  A paragraph
# without a comment of its own takes the paragraphs before it back to
# one that opens with a comment (pm_tune() and its report's struct).
# Every page ends with the header's Threads, Language and Lifetimes
# paragraphs.  --list prints the pages' file names only.
set -eu

list=no
if [ "${1:-}" = --list ]; then
	list=yes
	shift
	header=${1:?usage: man-functions.sh --list HEADER}
	out= version= date=
else
	[ $# -eq 4 ] || { echo "usage: man-functions.sh HEADER OUTDIR VERSION DATE" >&2; exit 2; }
	header=$1 out=$2 version=$3 date=$4
	mkdir -p "$out"
fi

awk -v list="$list" -v out="$out" -v version="$version" -v date="$date" '
# roff: a backslash printed, a line that would start a request kept text.
function esc(s) {
	gsub(/\\/, "\\e", s)
	gsub(/-/, "\\-", s)
	if (s ~ /^[.\047]/)
		s = "\\&" s
	return s
}
# Print text in lines of at most 72 bytes (roff joins them again).
function wrap(s, f,    n, w, i, l) {
	n = split(s, w, " ")
	l = ""
	for (i = 1; i <= n; i++) {
		if (l != "" && length(l) + 1 + length(w[i]) > 72) {
			print l >f
			l = w[i]
		} else
			l = l (l == "" ? "" : " ") w[i]
	}
	if (l != "")
		print l >f
}
# The text of a comment line: without /*, */ and the leading " * ".
function comment_text(s) {
	sub(/^[ \t]*\/\*+[ \t]?/, "", s)
	sub(/[ \t]*\*\/[ \t]*$/, "", s)
	sub(/^ \*[ \t]?/, "", s)
	sub(/^   /, "", s)
	return s
}
# Emit comment lines as roff: blank lines part paragraphs, tab-indented
# lines (code in a comment) stay as they are.
function emit_text(n, lines, f,    i, s, nf) {
	nf = 0
	for (i = 1; i <= n; i++) {
		s = lines[i]
		if (s ~ /^[ \t]*$/) {
			if (nf) { print ".fi" >f; nf = 0 }
			print ".PP" >f
		} else if (s ~ /^\t/) {
			if (!nf) { print ".nf" >f; nf = 1 }
			print esc(s) >f
		} else {
			if (nf) { print ".fi" >f; nf = 0 }
			print esc(s) >f
		}
	}
	if (nf)
		print ".fi" >f
}
function funcs_of(p,    i, name, n) {
	n = 0
	for (i = pstart[p]; i <= pend[p]; i++) {
		name = ""
		if (line[i] ~ /^#define pm_[a-z0-9_]*\(/) {
			name = line[i]
			sub(/^#define /, "", name)
		} else if (line[i] ~ /^[a-z].*[ *]pm_[a-z0-9_]*\(/) {
			name = line[i]
			sub(/\(.*/, "", name)
			sub(/.*[ *]/, "", name)
		} else
			continue
		sub(/\(.*/, "", name)
		fn[p, ++n] = name
	}
	nfn[p] = n
}
# Split the comment and the code of lines a..b.
function split_chunk(a, b,    i, incomment) {
	nc = 0; ncode = 0; incomment = 0
	for (i = a; i <= b; i++) {
		if (!incomment && line[i] ~ /^\/\*/) {
			incomment = line[i] !~ /\*\//
			if (nc > 0)
				ctext[++nc] = ""
			if (comment_text(line[i]) != "")
				ctext[++nc] = comment_text(line[i])
			continue
		}
		if (incomment) {
			if (line[i] ~ /\*\//)
				incomment = 0
			s = comment_text(line[i])
			if (!(incomment == 0 && s == ""))
				ctext[++nc] = s
			continue
		}
		if (line[i] ~ /^[ \t]*$/) {
			if (ncode > 0)
				code[++ncode] = ""
		} else
			code[++ncode] = line[i]
	}
}
# The first sentence of the description, for NAME.
function summary(    s, i) {
	s = ""
	for (i = 1; i <= nc && ctext[i] != ""; i++)
		s = s (s == "" ? "" : " ") ctext[i]
	if (match(s, /(, e\.g\.|[.;] )/))
		s = substr(s, 1, RSTART - 1)
	sub(/[.:;]$/, "", s)
	return s
}
{ line[NR] = $0 }
END {
	# The declarations: between extern "C" and its end.
	for (i = 1; i <= NR; i++)
		if (line[i] ~ /^extern "C"/) { first = i + 2; break }
	for (i = NR; i > first; i--)
		if (line[i] ~ /^#ifdef __cplusplus/) { last = i - 1; break }
	# The top comment: the paragraphs every page ends with.
	nt = 0; cur = ""
	for (top = 1; top < NR && line[top] != "/*"; top++)
		;
	for (i = top + 1; i < NR && line[i] !~ /\*\/$/; i++) {
		s = comment_text(line[i])
		if (s ~ /^(Threads|Language|Lifetimes): /) {
			cur = s; sub(/:.*/, "", cur)
			order[++nt] = cur
			sub(/^[A-Za-z]*: /, "", s)
			tail[cur] = toupper(substr(s, 1, 1)) substr(s, 2)
		} else if (s == "")
			cur = ""
		else if (cur != "")
			tail[cur] = tail[cur] " " s
	}
	# Paragraphs at the top level (a struct body may hold blank lines).
	np = 0; depth = 0; open = 0
	for (i = first; i <= last; i++) {
		if (line[i] ~ /^[ \t]*$/ && depth == 0) {
			if (open) { pend[np] = i - 1; open = 0 }
			continue
		}
		if (!open) { pstart[++np] = i; open = 1 }
		t = line[i]; gsub(/\/\*.*\*\//, "", t)
		depth += gsub(/\{/, "{", t) - gsub(/\}/, "}", t)
	}
	if (open)
		pend[np] = last
	for (p = 1; p <= np; p++)
		funcs_of(p)
	for (p = 1; p <= np; p++) {
		if (nfn[p] == 0)
			continue
		a = p
		while (a > 1 && line[pstart[a]] !~ /^\/\*/ && nfn[a - 1] == 0)
			a--
		main = fn[p, 1]
		f = out "/" main ".3"
		if (list == "yes") {
			for (k = 1; k <= nfn[p]; k++)
				print fn[p, k] ".3"
			continue
		}
		split_chunk(pstart[a], pend[p])
		names = ""
		for (k = 1; k <= nfn[p]; k++)
			names = names (k > 1 ? ", " : "") esc(fn[p, k])
		up = toupper(main)
		print ".\\\" SPDX-License-Identifier: ISC" >f
		print ".\\\" Made by tools/man-functions.sh from puppetmaster.h: edit that." >f
		print ".TH " esc(up) " 3 " date " \"puppetmaster " version "\" \"Library Functions Manual\"" >f
		print ".SH NAME" >f
		wrap(names " \\- " esc(summary()), f)
		print ".SH LIBRARY" >f
		print "libpuppetmaster" >f
		print ".RB ( \\-lpuppetmaster ;" >f
		print ".B pkg\\-config \\-\\-cflags \\-\\-libs puppetmaster" >f
		print "gives the flags)" >f
		print ".SH SYNOPSIS" >f
		print ".nf" >f
		print ".B #include <puppetmaster.h>" >f
		print ".PP" >f
		while (ncode > 0 && code[ncode] == "")
			ncode--
		for (k = 1; k <= ncode; k++)
			print (code[k] == "" ? "" : esc(code[k])) >f
		print ".fi" >f
		print ".SH DESCRIPTION" >f
		emit_text(nc, ctext, f)
		for (k = 1; k <= nt; k++) {
			print ".SS " order[k] >f
			wrap(esc(tail[order[k]]), f)
		}
		print ".SH SEE ALSO" >f
		print ".BR puppetmaster (3)" >f
		close(f)
		for (k = 2; k <= nfn[p]; k++)
			print fn[p, k] " " main
	}
}' "$header" | while read -r name main; do
	if [ "$list" = yes ]; then echo "$name"
	else ln -sf "$main.3" "$out/$name.3"; fi
done
