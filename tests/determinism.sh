#!/bin/sh
# SPDX-License-Identifier: ISC
# The same behaviour and input give byte-identical output on every run.
. "${TOP_SRCDIR:?}/tests/lib.sh"

for kind in follower avoider circler; do
	"$MAKE_TAKES" "$kind" 40 21 "$TMP/$kind.take" || exit 1
	"$MAKE_TAKES" "$kind" 25 22 "$TMP/$kind-other.take" || exit 1
	input_of "$TMP/$kind-other.take" "$TMP/$kind-in.take"

	begin "deterministic-$kind"
	"$PM" synth --trace "$TMP/$kind.take" "$TMP/$kind-in.take" >"$TMP/a" &&
	"$PM" synth --trace "$TMP/$kind.take" "$TMP/$kind-in.take" >"$TMP/b" &&
	"$PM" synth --trace -o "$TMP/c" "$TMP/$kind.take" "$TMP/$kind-in.take"
	if [ $? -ne 0 ]; then fail "synth failed"
	elif ! cmp -s "$TMP/a" "$TMP/b" || ! cmp -s "$TMP/a" "$TMP/c"; then
		fail "outputs differ"
	elif [ "$(grep -vc '^#' "$TMP/a")" -lt 1000 ]; then fail "short output"
	else ok; fi
done

# The plain search (every window summed afresh) gives the same output.
begin plain-search-same-output
"$PM" synth --trace "$TMP/circler.take" "$TMP/circler-in.take" >"$TMP/a" &&
"$PM" synth --trace --plain-search "$TMP/circler.take" "$TMP/circler-in.take" \
    >"$TMP/b"
if [ $? -ne 0 ]; then fail "synth failed"
elif ! cmp -s "$TMP/a" "$TMP/b"; then fail "outputs differ"
else ok; fi

# The paper's parameters (--paper) make another reaction, the same with
# either search and on every run.
begin paper-parameters
"$PM" synth --trace --paper "$TMP/follower.take" "$TMP/follower-in.take" \
    >"$TMP/a" &&
"$PM" synth --trace --paper --plain-search "$TMP/follower.take" \
    "$TMP/follower-in.take" >"$TMP/b" &&
"$PM" synth --trace "$TMP/follower.take" "$TMP/follower-in.take" >"$TMP/c"
if [ $? -ne 0 ]; then fail "synth failed"
elif ! cmp -s "$TMP/a" "$TMP/b"; then fail "plain search differs"
elif cmp -s "$TMP/a" "$TMP/c"; then fail "same as the defaults"
else ok; fi

finish
