#!/bin/sh
# SPDX-License-Identifier: ISC
# Every kind of bad take file, through the real program: exit status 1,
# one line on stderr naming file and line (and column), no crash, and an
# existing output file left as it was.
. "${TOP_SRCDIR:?}/tests/lib.sh"

"$MAKE_TAKES" follower 5 31 "$TMP/beh.take" || exit 1
"$MAKE_TAKES" path 3 32 "$TMP/in.take" || exit 1
H=t,main_x,main_y,main_dir
R1=0.000,50,30,0
R2=0.025,50.5,30,0

# bad NAME WHERE WANT CONTENT: the file NAME.take holding CONTENT (printf
# format) must be refused with "NAME.take:WHERE: " (WHERE is LINE or
# LINE:COLUMN, or empty for none) and a message matching WANT (grep -E).
bad() {
	name=$1 where=${2:+:$2} want=$3
	shift 3
	# shellcheck disable=SC2059
	printf "$@" >"$TMP/$name.take"
	begin "refused-$name"
	printf 'keep me\n' >"$TMP/result.take"
	for cmd in "info $TMP/$name.take" \
	    "synth -o $TMP/result.take $TMP/beh.take $TMP/$name.take" \
	    "synth -o $TMP/result.take $TMP/$name.take $TMP/in.take"; do
		# shellcheck disable=SC2086
		run "$PM" $cmd
		lines=$(wc -l <"$TMP/err")
		if [ $rc -ne 1 ]; then fail "'$cmd': rc $rc"; return
		elif [ "$lines" -ne 1 ]; then
			fail "'$cmd': $lines lines on stderr: $(cat "$TMP/err")"
			return
		elif ! grep -Eq "^puppetmaster: $TMP/$name.take$where: $want" \
		    "$TMP/err"; then
			fail "'$cmd': message '$(cat "$TMP/err")'"
			return
		elif [ "$(cat "$TMP/result.take")" != "keep me" ]; then
			fail "'$cmd': output file changed"
			return
		fi
	done
	if ls "$TMP" | grep -q '\.tmp\.'; then fail "temporary file left"
	else ok; fi
}

bad missing-column 1 "missing column 'main_y'" \
    't,main_x,main_dir\n0,1,2\n'
bad duplicate-column 1:5 "duplicated column 'main_x'" \
    't,main_x,main_y,main_dir,main_x\n0,1,2,3,4\n'
bad half-reactor 1 "missing column 'reactor_dir'" \
    "$H,reactor_x,reactor_y\n$R1,1,2\n"
bad field-count 3 "3 fields, header has 4" \
    "$H\n$R1\n0.025,1,2\n"
bad not-a-number 3:3 "main_y: 'abc' is not a number" \
    "$H\n$R1\n0.025,50,abc,0\n"
bad empty-field 2:4 "main_dir: empty field" \
    "$H\n0.000,50,30,\n"
bad nan 2:2 "main_x: 'nan' is not a finite number" \
    "$H\n0.000,nan,30,0\n"
bad infinity 3:4 "main_dir: 'inf' is not a finite number" \
    "$H\n$R1\n0.025,50,30,inf\n"
bad backwards 4:1 "time 0.000 goes backwards" \
    "$H\n$R1\n$R2\n0.000,50,30,0\n"
bad uneven 3:1 "time 0.100 is not 1/40 s after the previous row" \
    "$H\n$R1\n0.100,50,30,0\n"
bad empty-file "" "empty file" ''
bad comments-only "" "no header row" '# puppetmaster take v1\n# rate: 40\n'
bad header-only 2 "no data rows" "# puppetmaster take v1\n$H\n"
bad binary 3 "binary data, not a take file" \
    "$H\n$R1\n\001\002\003\000\377\n"
bad version 1 "unsupported take version 'v2'" \
    "# puppetmaster take v2\n$H\n$R1\n"
bad rate 1 "rate 0 is out of range" "# rate: 0\n$H\n$R1\n"
bad rate-text 1 "rate 'fast' is not a number" "# rate: fast\n$H\n$R1\n"
bad stage 1 "stage '1e9 60' is out of range" \
    "# stage: 1e9 60\n$H\n$R1\n"
# Beyond what the engine's floats hold (3.4e38 is NaN there), and beyond
# the largest stage.
bad huge-coordinate 3:2 "main_x: '3.4e38' is beyond the stage's limit" \
    "$H\n$R1\n0.025,3.4e38,30,0\n"
bad far-reactor 2:6 "reactor_y: '-1e7' is beyond the stage's limit" \
    "$H,reactor_x,reactor_y,reactor_dir\n0.000,50,30,0,1,-1e7,0\n"
# A range that another parameter sets, checked when the file is read.
bad param-bound 2 "param balance_k0: '500' is not a number from 0 to \
1e\\+09, at most balance_kmax" "# rate: 40\n# param: balance_k0 500\n$H\n$R1\n"
bad param-bound-default 1 "param balance_kmax: leaves balance_k0 at its \
default 1, which is not" "# param: balance_kmax 0.5\n$H\n$R1\n"
long=$(head -c 5000 /dev/zero | tr '\0' '1')
bad long-line 3 "line is longer than 4096 bytes" "$H\n$R1\n0.025,$long,1,1\n"

begin missing-file
run "$PM" info "$TMP/nope.take"
[ $rc -eq 1 ] && grep -q "^puppetmaster: $TMP/nope.take: No such file" \
    "$TMP/err" && ok || fail "rc $rc: $(cat "$TMP/err")"

# A write that cannot happen: a directory that does not exist.
begin unwritable-output
run "$PM" synth -o "$TMP/no/such/dir/out.take" "$TMP/beh.take" "$TMP/in.take"
[ $rc -eq 1 ] && grep -q "out.take: No such file or directory" "$TMP/err" &&
    ok || fail "rc $rc: $(cat "$TMP/err")"

finish
