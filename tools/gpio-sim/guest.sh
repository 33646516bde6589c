#!/bin/sh
# SPDX-License-Identifier: ISC
# The guest's /init (tools/gpio-sim-check.sh packs it): make a gpio-sim
# chip through configfs, run the real program headless on it for each
# case while lines are driven through the simulator's sysfs "pull", and
# print "PASS LABEL CASE" or "FAIL LABEL CASE: why" on the console.
/bin/busybox mkdir -p /usr/bin /sbin /usr/sbin
/bin/busybox --install -s
export PATH=/bin:/sbin:/usr/bin:/usr/sbin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
mount -t configfs configfs /sys/kernel/config
export HOME=/tmp/home XDG_CONFIG_HOME=/tmp/home/.config \
	XDG_DATA_HOME=/tmp/home/.local/share LC_ALL=C TZ=UTC TERM=dumb
mkdir -p "$HOME"
LABEL=$(cat /label)

# A chip of 16 lines, each case on lines of its own.
cfg=/sys/kernel/config/gpio-sim/pm
mkdir "$cfg" "$cfg/bank0"
echo 16 >"$cfg/bank0/num_lines"
echo pm-sim >"$cfg/bank0/label"
echo 1 >"$cfg/live"
SIM=/sys/devices/platform/$(cat "$cfg/dev_name")/$(cat "$cfg/bank0/chip_name")
CHIP=$(cat "$cfg/bank0/chip_name")
echo "gpio-sim: $CHIP at $SIM ($(ls /dev | grep gpiochip))"

pass=0 fail=0
# ok CASE: with the program's summary, if it ran.
ok() {
	echo "PASS $LABEL $1"
	grep -h ' rows (' "/tmp/$name.err" 2>/dev/null | sed 's/^/  /'
	pass=$((pass + 1))
}
# bad CASE WHY: with the last thing the program said.
bad() {
	echo "FAIL $LABEL $1: $2 [$(tail -n 1 "/tmp/$name.err" 2>/dev/null)]"
	fail=$((fail + 1))
}

# pull LINE up|down: the simulated outside world drives the line.
pull() { echo "pull-$2" >"$SIM/sim_gpio$1/pull"; }

# start NAME OPTIONS: the program in the background, recording to
# /tmp/NAME/rec.take; returns once it holds its lines (the recording's
# temporary file is there) or has ended.
start() {
	name=$1
	mkdir -p "/tmp/$name"
	puppetmaster --headless --duration 120 --input "gpio:chip=$CHIP,$2" \
		--record "/tmp/$name/rec.take" 2>"/tmp/$name.err" &
	pid=$!
	i=0
	while [ -z "$(ls -A "/tmp/$name")" ] && kill -0 "$pid" 2>/dev/null &&
	    [ $i -lt 400 ]; do
		usleep 50000
		i=$((i + 1))
	done
}

# stop: SIGINT, as a user would; the summary is in /tmp/NAME.err.
stop() {
	kill -INT "$pid" 2>/dev/null
	wait "$pid"
}

# value first|last COLUMN: the first or last row's value in the recording.
value() {
	awk -F, -v which="$1" -v col="$2" '/^#/ { next }
	!h { for (i = 1; i <= NF; i++) if ($i == col) c = i; h = 1; next }
	{ v = $c; if (which == "first") { print v; done = 1; exit } }
	END { if (!done) print v }' "/tmp/$name/rec.take" 2>/dev/null
}
rows() { grep -vc '^#' "/tmp/$name/rec.take" 2>/dev/null; }
# What the summary says: "N bad input(s)", "N command(s)".
bad_inputs() { sed -n 's/.* \([0-9]*\) bad inputs\{0,1\} ignored.*/\1/p' "/tmp/$name.err"; }
commands() { sed -n 's/.* \([0-9]*\) commands\{0,1\}.*/\1/p' "/tmp/$name.err"; }
# near A B: whether two numbers agree to 1e-3.
near() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a - b < 1e-3 && b - a < 1e-3) }'; }

# An encoder's Gray sequence forward, A/B = 00 01 11 10: n edges.
turn() {
	a=$1 b=$2 n=$3 k=0
	while [ $k -lt "$n" ]; do
		case $((k % 4)) in
		0) pull "$b" up ;;
		1) pull "$a" up ;;
		2) pull "$b" down ;;
		3) pull "$a" down ;;
		esac
		usleep 20000
		k=$((k + 1))
	done
}

# refused NAME OPTIONS WORD: the program exits non-zero at once with one
# line on standard error holding WORD.
refused() {
	name=$1
	puppetmaster --headless --duration 5 --input "gpio:$2" \
		--record "/tmp/$1.take" 2>"/tmp/$1.err"
	rc=$?
	n=$(wc -l <"/tmp/$1.err")
	if [ $rc -ne 0 ] && [ "$n" -eq 1 ] && grep -q "$3" "/tmp/$1.err"; then
		ok "$1"
		echo "  said: $(cat "/tmp/$1.err") (exit $rc)"
	else
		bad "$1" "exit $rc, $n lines"
	fi
}

for l in 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14; do
	pull $l down
done

# 20 edges of the x encoder: 20 steps of 0.5 from mid-stage (50).
start encoder-20-edges "main-x=0/1"
turn 0 1 20
usleep 300000
stop
x=$(value last main_x)
near "$x" 60 && ok encoder-20-edges || bad encoder-20-edges "main_x $x, not 60"

# 6 edges of the heading encoder: 6 turns of pi/24.
start heading-6-edges "main-x=0/1,main-dir=2/3"
turn 2 3 6
usleep 300000
stop
d=$(value last main_dir)
near "$d" 0.785398 && ok heading-6-edges ||
	bad heading-6-edges "main_dir $d, not 0.7854 (6 pi/24)"

# No edge at all: the main character is at mid-stage from the start.
start still-at-mid-stage "main-x=6/7"
sleep 1
stop
n=$(rows) x=$(value first main_x) y=$(value first main_y)
if [ "${n:-0}" -ge 10 ] && near "$x" 50 && near "$y" 30; then
	ok still-at-mid-stage
	echo "  $((n - 1)) rows, the first at $x $y"
else
	bad still-at-mid-stage "rows ${n:-none}, first at '$x' '$y'"
fi

# A step forward whose line falls back within the debounce time and
# stays there: once the debounce time passed, back at 50.  (20 ms
# apart, so that the kernel reads the line between the two: it gives an
# edge the level it reads then.)
start bounce-settles "main-x=4/5,debounce=200000"
pull 5 up
usleep 20000
pull 5 down
sleep 1
stop
x=$(value last main_x)
near "$x" 50 && ok bounce-settles || bad bounce-settles "main_x $x, not 50 (the line settled at 0)"

# 6 presses of the record button: 6 commands.
# (Each button case has an encoder on lines 13/14 too, still: buttons
# alone move nobody, and a recording without a main character is not
# written.)
start buttons-6-presses "main-x=13/14,record=8"
k=0
while [ $k -lt 6 ]; do
	pull 8 up; usleep 30000; pull 8 down; usleep 30000
	k=$((k + 1))
done
usleep 200000
stop
c=$(commands)
[ "$c" = 6 ] && ok buttons-6-presses || bad buttons-6-presses "$c commands, not 6"

# A press bouncing 4 times within the debounce time: 4 bounces, 1 press.
# (10 ms apart: changes closer than the kernel's interrupt work can be
# one edge.)
start bounce-burst-one-press "main-x=13/14,record=9,debounce=200000"
for v in up down up down up; do
	pull 9 $v
	usleep 10000
done
sleep 1
stop
c=$(commands) b=$(bad_inputs)
if [ "$c" = 1 ] && [ "$b" = 4 ]; then
	ok bounce-burst-one-press
else
	bad bounce-burst-one-press "$c commands, $b bounces (not 1 and 4)"
fi

# The line's bias is the kernel's: pull-up on request lifts the line, and
# active-low makes a press (pulled down) the active level.
start pull-up-active-low "main-x=13/14,record=10:pull-up:active-low"
p=$(cat "$SIM/sim_gpio10/pull") v=$(cat "$SIM/sim_gpio10/value")
pull 10 down
usleep 200000
stop
c=$(commands)
if [ "$p" = pull-up ] && [ "$v" = 1 ] && [ "$c" = 1 ]; then
	ok pull-up-active-low
else
	bad pull-up-active-low "pull '$p', value '$v' once requested; $c commands for one held press"
fi

# A line another program holds, one the chip does not have, a chip that
# is not there.
start busy-holder "main-x=11/12"
refused busy-line-refused "chip=$CHIP,main-x=11/12" busy
stop
refused missing-line-refused "chip=$CHIP,main-x=40/41" "no line 40"
refused missing-chip-refused "chip=gpiochip9,main-x=0/1" gpiochip9

echo "GUEST $LABEL: $pass passed, $fail failed"
sync
reboot -f
