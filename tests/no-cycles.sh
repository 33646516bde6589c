#!/bin/sh
# SPDX-License-Identifier: ISC
# No circles among the source files: which file calls which is read from
# the built objects (nm: U is a call out, T/D/B/R a definition), and
# tsort(1) must find an order in which every file only calls those after
# it.  main.c, the commands and the interface call down into cmd.c, the
# take files and the engine, never back up.
. "$TOP_SRCDIR/tests/lib.sh"

begin no-circles
cd "$TOP_BUILDDIR" || exit 1
objs=".libs/libpmengine.a libpmcore.a libpmui.a src/puppetmaster-main.o"
for o in $objs; do
	[ -e "$o" ] || { fail "$o not built"; finish; }
done
# "file symbol kind" for every symbol, file named by its source.
nm -A $objs 2>/dev/null | awk '
{
	# ARCHIVE:MEMBER.o:VALUE or OBJECT.o:VALUE, then kind and symbol.
	n = split($1, part, ":"); f = part[n - 1]
	sub(/^.*\//, "", f); sub(/^(lib[a-z]+_l?a|puppetmaster)-/, "", f)
	sub(/\.o$/, "", f)
	kind = $2; sym = $3
	if (kind ~ /^[TDBR]$/) def[sym] = f
	else if (kind == "U") { nu++; uf[nu] = f; us[nu] = sym }
}
END {
	for (i = 1; i <= nu; i++)
		if ((us[i] in def) && def[us[i]] != uf[i])
			print uf[i], def[us[i]]
}' | sort -u > "$TMP/calls"
if ! grep -q '^main cmd-ui$' "$TMP/calls"; then
	fail "nm output not understood: no call from main.c into cmd-ui.c"
elif ! tsort "$TMP/calls" >/dev/null 2>"$TMP/loop"; then
	fail "source files call each other in a circle: $(grep -v 'input contains' "$TMP/loop" | sed 's/^tsort: //' | tr '\n' ' ')"
else
	echo "$(wc -l <"$TMP/calls") calls between files, no circle"
	ok
fi
finish
