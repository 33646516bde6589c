#!/bin/sh
# SPDX-License-Identifier: ISC
# Every kind of output path, through the real program: a file or a new
# path is replaced atomically, a symbolic link keeps being one, anything
# else (device, FIFO, pipe) is written in place and stays what it was, and
# a temporary file never outlives a signal.  Every special file is made in
# this test's own folder: never point -o at a system path.
. "${TOP_SRCDIR:?}/tests/lib.sh"
ulimit -c 0	# SIGQUIT and SIGXFSZ below would leave cores

"$MAKE_TAKES" follower 5 31 "$TMP/beh.take" || exit 1
"$MAKE_TAKES" path 3 32 "$TMP/in.take" || exit 1
"$MAKE_TAKES" path 1 33 "$TMP/short.take" || exit 1
"$PM" synth "$TMP/beh.take" "$TMP/in.take" >"$TMP/want" || exit 1
"$PM" trim "$TMP/in.take" >"$TMP/want-trim" 2>/dev/null || exit 1

# no_temp: no temporary file anywhere in the folder.
no_temp() {
	! find "$TMP" -name '*.tmp.*' | grep -q .
}

# same FILE: FILE holds what synth writes to standard output.
same() {
	cmp -s "$TMP/want" "$1"
}

# release_reader: wait for the reader of the FIFO, which never gets its
# end if the program failed or the FIFO was replaced.
release_reader() {
	if [ $rc -ne 0 ] || [ ! -p "$TMP/fifo" ]; then
		kill $reader
		wait $reader
		rm -f "$TMP/fifo"
		mkfifo "$TMP/fifo"
	else
		wait $reader
	fi
}

begin char-device-stays-a-device
if ! mknod "$TMP/null" c 1 3 2>/dev/null; then
	echo "[  SKIPPED ] $case_name: cannot mknod here"
else
	run "$PM" synth -o "$TMP/null" "$TMP/beh.take" "$TMP/in.take"
	if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
	elif [ ! -c "$TMP/null" ]; then fail "no longer a character device"
	elif ! no_temp; then fail "temporary file left"
	else ok; fi
	for cmd in "trim -o $TMP/null $TMP/in.take" \
	    "plot -o $TMP/null $TMP/beh.take"; do
		begin "${cmd%% *}-to-char-device"
		# shellcheck disable=SC2086
		run "$PM" $cmd
		if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
		elif [ ! -c "$TMP/null" ]; then
			fail "no longer a character device"
		else ok; fi
	done
fi

begin fifo-gets-the-whole-take
mkfifo "$TMP/fifo"
cat "$TMP/fifo" >"$TMP/got" &
reader=$!
run "$PM" synth -o "$TMP/fifo" "$TMP/beh.take" "$TMP/in.take"
release_reader
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ ! -p "$TMP/fifo" ]; then fail "no longer a FIFO"
elif ! same "$TMP/got"; then fail "reader got $(wc -c <"$TMP/got") bytes"
else ok; fi

begin record-to-fifo
cat "$TMP/fifo" >"$TMP/got" &
reader=$!
run "$PM" --headless --input "script:$TMP/short.take" \
    --record "$TMP/fifo" "$TMP/beh.take"
release_reader
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ ! -p "$TMP/fifo" ]; then fail "no longer a FIFO"
elif ! head -n 1 "$TMP/got" | grep -q '^# puppetmaster take'; then
	fail "reader got: $(head -c 80 "$TMP/got")"
else ok; fi

# /dev/fd/1 rather than /dev/stdout: the same link into /proc, but one a
# broken writer could never replace (nothing can be created in /proc).
begin stdout-path-into-a-pipe
"$PM" synth -o /dev/fd/1 "$TMP/beh.take" "$TMP/in.take" 2>"$TMP/err" |
    cat >"$TMP/got"
if ! same "$TMP/got"; then fail "pipe got $(wc -c <"$TMP/got") bytes: \
$(cat "$TMP/err")"
else ok; fi

begin process-substitution
if ! command -v bash >/dev/null; then
	echo "[  SKIPPED ] $case_name: no bash"
else
	PM="$PM" T="$TMP" bash -c '"$PM" synth -o >(cat >"$T/got") \
	    "$T/beh.take" "$T/in.take"; wait' 2>"$TMP/err"
	# The substituted cat may finish just after bash.
	for i in 1 2 3 4 5 6 7 8 9 10; do
		same "$TMP/got" && break
		sleep 0.2
	done
	if ! same "$TMP/got"; then fail "got $(wc -c <"$TMP/got") bytes: \
$(cat "$TMP/err")"
	else ok; fi
fi

begin symlink-kept-target-replaced
printf 'old\n' >"$TMP/real.take"
chmod 0640 "$TMP/real.take"
ln -s real.take "$TMP/link.take"
run "$PM" synth -o "$TMP/link.take" "$TMP/beh.take" "$TMP/in.take"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ ! -L "$TMP/link.take" ]; then fail "the link was replaced"
elif [ "$(readlink "$TMP/link.take")" != real.take ]; then
	fail "link now points to $(readlink "$TMP/link.take")"
elif ! same "$TMP/real.take"; then fail "target not written"
elif [ "$(stat -c %a "$TMP/real.take")" != 640 ]; then
	fail "target mode now $(stat -c %a "$TMP/real.take")"
elif ! no_temp; then fail "temporary file left"
else ok; fi

begin dangling-symlink-creates-its-target
ln -s sub/made.take "$TMP/dangling.take"
mkdir "$TMP/sub"
run "$PM" trim -o "$TMP/dangling.take" "$TMP/in.take"
if [ $rc -ne 0 ]; then fail "rc $rc: $(cat "$TMP/err")"
elif [ ! -L "$TMP/dangling.take" ]; then fail "the link was replaced"
elif ! cmp -s "$TMP/want-trim" "$TMP/sub/made.take"; then
	fail "target not written"
else ok; fi

begin new-path-and-replaced-file
rm -f "$TMP/new.take"
(umask 027 && "$PM" synth -o "$TMP/new.take" "$TMP/beh.take" \
    "$TMP/in.take") 2>"$TMP/err"
mode=$(stat -c %a "$TMP/new.take" 2>/dev/null)
printf 'old\n' >"$TMP/file.take"
chmod 0604 "$TMP/file.take"
run "$PM" synth -o "$TMP/file.take" "$TMP/beh.take" "$TMP/in.take"
if ! same "$TMP/new.take"; then fail "new file: $(cat "$TMP/err")"
elif [ "$mode" != 640 ]; then fail "new file mode $mode under umask 027"
elif [ $rc -ne 0 ] || ! same "$TMP/file.take"; then
	fail "replaced file: rc $rc: $(cat "$TMP/err")"
elif [ "$(stat -c %a "$TMP/file.take")" != 604 ]; then
	fail "replaced file mode now $(stat -c %a "$TMP/file.take")"
elif ! no_temp; then fail "temporary file left"
else ok; fi

# killed SIG NUMBER: trim -o writes its temporary file first, then blocks
# reading its input, standard input from a FIFO nobody writes to (the
# shell holds it open both ways, so the open does not block; a FIFO
# named as TAKE is refused); SIG then comes while the temporary file
# surely exists.  env puts back the default of signals a shell's
# background job would ignore.
killed() {
	sig=$1 num=$2
	begin "killed-by-$sig-leaves-no-temp"
	printf 'keep me\n' >"$TMP/kill.take"
	rm -f "$TMP/in.fifo"
	mkfifo "$TMP/in.fifo"
	exec 3<>"$TMP/in.fifo"
	env --default-signal="$sig" "$PM" trim -o "$TMP/kill.take" - <&3 \
	    2>"$TMP/err" &
	pid=$!
	exec 3>&-
	for i in $(seq 50); do
		find "$TMP" -name 'kill.take.tmp.*' | grep -q . && break
		sleep 0.1
	done
	if ! find "$TMP" -name 'kill.take.tmp.*' | grep -q .; then
		kill -KILL $pid
		wait $pid
		fail "no temporary file appeared"
		return
	fi
	kill -"$sig" $pid
	wait $pid
	rc=$?
	want=$((128 + num))
	if [ $rc -ne $want ]; then fail "rc $rc, not $want"
	elif ! no_temp; then fail "temporary file left: $(ls "$TMP")"
	elif [ "$(cat "$TMP/kill.take")" != "keep me" ]; then
		fail "the old file changed"
	else ok; fi
}
killed TERM 15
killed INT 2
killed HUP 1
killed QUIT 3
killed PIPE 13

# A file size limit kills the write half-way, with SIGXFSZ.
begin file-size-limit-leaves-no-temp
printf 'keep me\n' >"$TMP/big.take"
(ulimit -f 1 && exec "$PM" synth -o "$TMP/big.take" "$TMP/beh.take" \
    "$TMP/in.take") 2>"$TMP/err"
rc=$?
if [ $rc -eq 0 ]; then fail "the write was not cut (rc 0)"
elif ! no_temp; then fail "temporary file left"
elif [ "$(cat "$TMP/big.take")" != "keep me" ]; then fail "the old file changed"
else ok; fi

# A FIFO nobody reads: killed while it waits, it stays a FIFO.
begin fifo-nobody-reads-killed
"$PM" synth -o "$TMP/fifo" "$TMP/beh.take" "$TMP/in.take" 2>"$TMP/err" &
pid=$!
sleep 0.3
kill -TERM $pid
wait $pid
rc=$?
if [ $rc -ne 143 ]; then fail "rc $rc"
elif [ ! -p "$TMP/fifo" ]; then fail "no longer a FIFO"
elif ! no_temp; then fail "temporary file left"
else ok; fi

# Root writes anywhere: the read-only folder is tried as nobody.
begin read-only-folder-says-which
mkdir "$TMP/ro"
chmod 0555 "$TMP/ro"
if [ "$(id -u)" -ne 0 ]; then
	run "$PM" synth -o "$TMP/ro/out.take" "$TMP/beh.take" "$TMP/in.take"
	as_nobody=yes
elif command -v setpriv >/dev/null && id nobody >/dev/null 2>&1; then
	chmod 0755 "$TMP"
	chmod 0644 "$TMP/beh.take" "$TMP/in.take"
	run setpriv --reuid=nobody --regid=nogroup --clear-groups \
	    "$PM" synth -o "$TMP/ro/out.take" "$TMP/beh.take" "$TMP/in.take"
	as_nobody=yes
else
	as_nobody=
fi
if [ -z "$as_nobody" ]; then
	echo "[  SKIPPED ] $case_name: root without setpriv or nobody"
elif [ $rc -ne 1 ]; then fail "rc $rc"
elif [ "$(wc -l <"$TMP/err")" -ne 1 ] || ! grep -q "^puppetmaster: \
$TMP/ro/out.take: cannot create a temporary file in $TMP/ro: Permission \
denied$" "$TMP/err"; then
	fail "message: $(cat "$TMP/err")"
elif [ -s "$TMP/out" ]; then fail "wrote to stdout"
else ok; fi

finish
