#!/bin/sh
# The VM test's cases (tests/kernel), run by guest_init.sh on Debian's kernel:
# each prints "VLPBEGIN name", its output, then "VLPCASE name PASS|FAIL".
# The host turns each into a ctest case (check_case.sh).
VLP=/kt/bin/vlp
IP=/usr/sbin/ip   # iproute2's: busybox's ip has no CAN options
CALIB=/kt/data/calib.toml
D=/kt/data

begin() { NAME=$1; OK=1; echo "VLPBEGIN $NAME"; }
check() {  # check DESCRIPTION COMMAND...: the command must succeed
  what=$1; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; OK=0; fi
}
end() { if [ $OK = 1 ]; then echo "VLPCASE $NAME PASS"; else echo "VLPCASE $NAME FAIL"; fi; }
show() { echo "--- $1"; cat "$1"; echo "---"; }

vcan_up() {
  $IP link del vcan0 2>/dev/null
  $IP link add vcan0 type vcan && $IP link set vcan0 mtu 72 && $IP link set vcan0 up
}

# Waits (at most $2 s) until file $1 has at least $3 lines.
wait_lines() {
  n=0
  while [ "$( { wc -l < "$1"; } 2>/dev/null || echo 0)" -lt "$3" ]; do
    sleep 0.1; n=$((n + 1)); [ $n -ge $(($2 * 10)) ] && return 1
  done
  return 0
}

# Waits until file $1 stops growing for 1 s (at most $2 s).
wait_quiet() {
  last=-1; n=0
  while :; do
    now=$(wc -c < "$1"); [ "$now" = "$last" ] && return 0
    last=$now; sleep 1; n=$((n + 1)); [ $n -ge $2 ] && return 1
  done
}

unstamp() { sed 's/,[^,]*,[^,]*,[^,]*,[^,]*$//' "$1"; }
summary() { grep '^vlp live: .* windows (' "$1" | sed 's/^vlp live: [^:]*: //'; }

# Starts `vlp live --can vcan0 ARGS` in the background (pid in LIVE), once it
# listens (its header line). The runs in the background write stdout, which
# `vlp live` writes through line by line; `--out FILE` appears only when the
# run ends (written beside and renamed, like every command's output file).
start_live() {
  rm -f /tmp/can.csv /tmp/can.err
  $VLP live --can vcan0 --calib $CALIB "$@" >/tmp/can.csv 2>/tmp/can.err &
  LIVE=$!
  wait_lines /tmp/can.csv 30 1 || { echo "vlp live did not start"; show /tmp/can.err; OK=0; }
}

stop_live() {  # stop_live SIGNAL: the exit status in LIVE_RC
  kill -"$1" $LIVE; wait $LIVE; LIVE_RC=$?
}

# A paced canplayer replay over vcan0 gives what `vlp live --candump-file` gives:
# the same fixes, the same summary counts, the same exit status.
replay_case() {
  begin "replay_$1"
  log=$D/$1.log
  $VLP live --candump-file $log --calib $CALIB --out /tmp/file.csv 2>/tmp/file.err; file_rc=$?
  start_live
  canplayer -I $log
  wait_lines /tmp/can.csv 60 "$(wc -l < /tmp/file.csv)"
  stop_live INT
  # Positions equal; the capture stamps (last 4 columns) are the arrival times, which differ.
  unstamp /tmp/file.csv > /tmp/file.pos; unstamp /tmp/can.csv > /tmp/can.pos
  check "fixes equal --candump-file ($(($(wc -l < /tmp/file.csv) - 1)) windows)" cmp /tmp/file.pos /tmp/can.pos
  check "every fix stamped from its arrival" awk -F, 'NR > 1 && $NF != "arrival" { exit 1 }' /tmp/can.csv
  check "exit status $LIVE_RC = $file_rc" [ "$LIVE_RC" = "$file_rc" ]
  summary /tmp/file.err > /tmp/file.sum; summary /tmp/can.err > /tmp/can.sum
  check "summary counts equal" cmp /tmp/file.sum /tmp/can.sum
  [ "$2" ] && check "summary says $2" grep -q "$2" /tmp/can.sum
  [ $OK = 1 ] || { show /tmp/file.err; show /tmp/can.err; diff /tmp/file.pos /tmp/can.pos | head -20; }
  cat /tmp/can.sum
  end
}

gtest_suite() {  # each gtest case a VLPCASE line; a skipped one fails (the kernel has everything)
  bin=$1
  VLP_TEST_VCAN=vcan0 /kt/bin/$bin --gtest_color=no > /tmp/$bin.out 2>&1
  rc=$?
  cat /tmp/$bin.out
  sed -n 's/^\[       OK \] \([^ ]*\).*/VLPCASE gtest.\1 PASS/p; s/^\[  FAILED  \] \([^ ,]*\) (.*/VLPCASE gtest.\1 FAIL/p; s/^\[  SKIPPED \] \([^ ]*\) (.*/VLPCASE gtest.\1 FAIL (skipped)/p' /tmp/$bin.out
  if [ $rc = 0 ] && ! grep -q '^\[  SKIPPED \]' /tmp/$bin.out; then echo "VLPCASE gtest.$bin PASS"; else echo "VLPCASE gtest.$bin FAIL"; fi
}

vcan_up
echo "VLPBEGIN gtest.live_tests"
gtest_suite live_tests
echo "VLPBEGIN gtest.live_board_tests"
gtest_suite live_board_tests

for kind in classic fd; do
  replay_case $kind "0 frames rejected, 0 frames missing"
  replay_case ${kind}_dropped
  replay_case ${kind}_duplicated "1 duplicate frames"
  replay_case ${kind}_foreign "0 frames rejected, 0 frames missing"
  replay_case ${kind}_broken
  replay_case ${kind}_midstream
done

# A real client on the other side: python-can sends what cantools encodes from the DBC.
# vlp live reads those frames off the socket too: the same fixes and counts
# as `vlp live --candump-file` of python-can's own recording of them.
begin python_can_dbc
start_live
PYTHONPATH=/kt/py python3 /kt/guest_python_can.py $D/vlp.dbc $VLP > /tmp/py.out 2>&1; rc=$?
cat /tmp/py.out
check "vlp decode prints what the DBC says" [ $rc = 0 ]
wait_lines /tmp/can.csv 30 13
stop_live INT
$VLP live --candump-file /tmp/python_can.log --calib $CALIB --out /tmp/file.csv 2>/tmp/file.err
unstamp /tmp/file.csv > /tmp/file.pos; unstamp /tmp/can.csv > /tmp/can.pos
check "vlp live --can read the 12 windows python-can sent" [ "$(wc -l < /tmp/can.pos)" = 13 ]
check "the same fixes as the recording's" cmp /tmp/file.pos /tmp/can.pos
summary /tmp/file.err > /tmp/file.sum; summary /tmp/can.err > /tmp/can.sum
check "summary counts equal" cmp /tmp/file.sum /tmp/can.sum
check "nothing rejected or missing" grep -q "0 frames rejected, 0 frames missing" /tmp/can.sum
[ $OK = 1 ] || { show /tmp/file.err; show /tmp/can.err; }
cat /tmp/can.sum
end

begin interface_down
start_live
head -n 200 $D/classic.log > /tmp/part.log
canplayer -I /tmp/part.log
wait_quiet /tmp/can.csv 30
$IP link set vcan0 down
wait $LIVE; LIVE_RC=$?
check "exit status 2 ($LIVE_RC)" [ "$LIVE_RC" = 2 ]
check "stopped: the source failed" grep -q "stopped: the source failed" /tmp/can.err
check "a summary of what arrived" grep -q "vlp live: vcan0: [1-9][0-9]* windows" /tmp/can.err
check "the error names the interface" grep -q "vlp: error: vcan0: interface went down" /tmp/can.err
show /tmp/can.err
end
vcan_up

begin interface_deleted
start_live
canplayer -I /tmp/part.log
wait_quiet /tmp/can.csv 30
$IP link del vcan0
wait $LIVE; LIVE_RC=$?
check "exit status 2 ($LIVE_RC)" [ "$LIVE_RC" = 2 ]
check "a summary of what arrived" grep -q "vlp live: vcan0: [1-9][0-9]* windows" /tmp/can.err
# Deleting an up interface takes it down first: the socket hears NETDEV_DOWN (ENETDOWN) before ENODEV.
check "the error names the interface" grep -Eq "vlp: error: vcan0: interface (went down|was removed)" /tmp/can.err
show /tmp/can.err
end
vcan_up

begin max_windows
rm -f /tmp/can.csv
$VLP live --can vcan0 --calib $CALIB --max-windows 5 >/tmp/can.csv 2>/tmp/can.err &
LIVE=$!
wait_lines /tmp/can.csv 30 1
canplayer -I $D/classic.log
wait $LIVE; LIVE_RC=$?
check "exit status 0" [ "$LIVE_RC" = 0 ]
check "5 windows" [ "$(wc -l < /tmp/can.csv)" = 6 ]
check "stopped: --max-windows reached" grep -q "stopped: --max-windows reached" /tmp/can.err
show /tmp/can.err
end

begin duration
rm -f /tmp/can.csv
$VLP live --can vcan0 --calib $CALIB --duration-s 4 >/tmp/can.csv 2>/tmp/can.err &
LIVE=$!
wait_lines /tmp/can.csv 30 1
canplayer -I $D/classic.log
wait $LIVE; LIVE_RC=$?
check "exit status 0" [ "$LIVE_RC" = 0 ]
check "all 60 windows" [ "$(wc -l < /tmp/can.csv)" = 61 ]
check "stopped: the duration elapsed" grep -q "stopped: --duration.* elapsed" /tmp/can.err
show /tmp/can.err
end

for sig in INT TERM; do
  begin signal_$sig
  start_live
  canplayer -I $D/fd.log
  wait_lines /tmp/can.csv 60 61
  stop_live $sig
  check "exit status 0 ($LIVE_RC)" [ "$LIVE_RC" = 0 ]
  check "stopped: interrupted" grep -q "stopped: interrupted" /tmp/can.err
  check "summary of 60 windows" grep -q "vlp live: vcan0: 60 windows" /tmp/can.err
  show /tmp/can.err
  end
done

# Issue 13 bug 5: a burst overflowing the receive queue lost frames silently.
begin receive_queue_overflow
echo 65536 > /proc/sys/net/core/rmem_default
start_live
echo 4194304 > /proc/sys/net/core/rmem_default
kill -STOP $LIVE
canplayer -t -I $D/burst.log
kill -CONT $LIVE
wait_quiet /tmp/can.csv 60
stop_live INT
sent=$(wc -l < $D/burst.log)
lost=$(sed -n 's/.* \([0-9]*\) frames lost unread by the host.*/\1/p' /tmp/can.err)
received=$(sed -n 's/.* \([0-9]*\) CAN frames received.*/\1/p' /tmp/can.err)
check "exit status 0" [ "$LIVE_RC" = 0 ]
check "the loss is warned" grep -q "frames lost unread (the socket's receive queue was full" /tmp/can.err
check "the summary counts $lost of $sent frames lost" [ "${lost:-0}" -gt 0 ]
check "received $received + lost $lost = sent $sent" [ $((${received:-0} + ${lost:-0})) = "$sent" ]
show /tmp/can.err
end

# vlp board on a gpio-sim chip (configfs), lines read and driven through sysfs.
G=/sys/kernel/config/gpio-sim/vlp
mkdir $G $G/bank0 && echo 32 > $G/bank0/num_lines && echo 1 > $G/live
CHIP=$(cat $G/bank0/chip_name)
LINES=/sys/devices/platform/$(cat $G/dev_name)/$CHIP
echo "gpio-sim chip $CHIP ($LINES)"

# Fixes stamped with the capture time: gpio-sim edges (the epoch line) and
# CAN frames sent together, the frames 3 ms after their window's edge.
stamp_case() {  # stamp_case NAME EXPECTED_KIND [vlp live options]
  begin $1
  kind=$2; shift 2
  rm -f /tmp/stamp.csv
  $VLP live --can vcan0 --calib $CALIB "$@" >/tmp/stamp.csv 2>/tmp/stamp.err &
  LIVE=$!
  wait_lines /tmp/stamp.csv 30 1
  /kt/bin/gpio_sim_probe epochs $LINES/sim_gpio5/pull vcan0 $D/stamp.log 100000 3000 > /tmp/truth.csv; rc=$?
  wait_lines /tmp/stamp.csv 60 31
  kill -INT $LIVE; wait $LIVE
  check "the generator ran" [ $rc = 0 ]
  check "30 windows stamped" [ "$(wc -l < /tmp/stamp.csv)" = 31 ]
  # window -> truth end; the fix's t_host_end_ns is field NF-2, its stamp kind field NF.
  # Judged on the windows whose truth is tight (the edge's write took < 0.5 ms; at least 3: under a
  # loaded TCG host some take longer); the others only within 1 ms + their uncertainty.
  # Under TCG an edge can also reach the listener after its window's frames: that fix
  # is then stamped (and labelled) by arrival, which is right; one of 30 may be.
  # Arrival stamps (no epoch line) cannot be that close: the frames leave 3 ms after their
  # window's end and the stamp takes off only the assumed 1 ms, so every one must lag the truth.
  awk -F, -v kind=$kind 'NR == FNR { if (FNR > 1) { truth[$1] = $2; hw[$1] = $3 / 1e6 } next }
    FNR > 1 { n++; if ($NF != kind) { bad++; next } d = ($(NF-2) - truth[$1]) / 1e6; if (d <= 0) early++; if (d < 0) d = -d; lat += $(NF-1)
              if (hw[$1] < 0.25) { tight++; if (d > max) max = d } else if (d - hw[$1] > loose) loose = d - hw[$1] }
    END { printf "%d fixes, %d not %s; %d with a tight truth: max |t_host_end - truth| %.3f ms; others %.3f ms beyond their uncertainty; %d not after the truth; mean latency %.3f ms\n",
                 n, bad, kind, tight, max, loose, early, lat / (n - bad)
          exit !(n == 30 && bad <= (kind == "epoch") &&
                 (kind == "epoch" ? tight >= 3 && max < 1.0 && loose < 1.0 : early == 0)) }' \
    /tmp/truth.csv /tmp/stamp.csv > /tmp/stamp.out
  rc=$?
  cat /tmp/stamp.out
  if [ $kind = epoch ]; then
    check "stamps (epoch) within 1 ms of the truth" [ $rc = 0 ]
  else
    check "stamps (arrival) all after the truth (the frames' lag, not the capture time)" [ $rc = 0 ]
  fi
  [ $OK = 1 ] || { show /tmp/stamp.err; head -5 /tmp/stamp.csv; head -5 /tmp/truth.csv; }
  end
}
stamp_case capture_stamp_epoch epoch --sync-chip $CHIP --sync-line 5
stamp_case capture_stamp_arrival arrival

begin board_reset_active_low
echo pull-up > $LINES/sim_gpio17/pull
/kt/bin/gpio_sim_probe pulse $LINES/sim_gpio17/value 20000 > /tmp/pulse.out &
PROBE=$!
sleep 0.5
$VLP board reset --chip $CHIP --line 17 --active-low --pulse-ms 100 2>/tmp/board.err; rc=$?
wait $PROBE
pulse=$(sed -n 's/pulse_ms \([0-9]*\).*/\1/p' /tmp/pulse.out)
check "exit status 0" [ $rc = 0 ]
check "held low for 100 ms +- 20 % (measured $(cat /tmp/pulse.out))" [ "${pulse:-0}" -ge 80 -a "${pulse:-0}" -lt 120 ]
check "the line is released high" [ "$(cat $LINES/sim_gpio17/value)" = 1 ]
show /tmp/board.err
end

begin board_sync_period
$VLP board sync --chip $CHIP --line 27 --count 10 --timeout-s 20 > /tmp/sync.csv 2>/tmp/sync.err &
SYNC=$!
wait_lines /tmp/sync.csv 30 1
/kt/bin/gpio_sim_probe edges $LINES/sim_gpio27/pull 20000 10 > /tmp/edges.out
wait $SYNC; rc=$?
driven=$(sed -n 's/period_s //p' /tmp/edges.out)
measured=$(sed -n 's/.*period \([0-9.]*\) ms.*/\1/p' /tmp/sync.err)
check "exit status 0" [ $rc = 0 ]
check "10 pulses" grep -q ": 10 pulses" /tmp/sync.err
check "period $measured ms within 0.5 ms of the $driven s driven" \
  awk -v m="$measured" -v d="$driven" 'BEGIN { e = m - d * 1000; exit !(m != "" && e < 0.5 && e > -0.5) }'
show /tmp/sync.csv; show /tmp/sync.err
end

begin board_busy_line
gpioset --mode=signal $CHIP 17=1 &
HOLD=$!
sleep 0.5
$VLP board reset --chip $CHIP --line 17 2>/tmp/board.err; rc=$?
kill $HOLD; wait $HOLD
check "exit status 2 ($rc)" [ $rc = 2 ]
check "says the line is busy" grep -q "line 17: busy" /tmp/board.err
show /tmp/board.err
end

begin board_missing_line
$VLP board sync --chip $CHIP --line 99 2>/tmp/board.err; rc=$?
$VLP board reset --chip gpiochip9 --line 1 2>>/tmp/board.err; rc2=$?
check "exit status 2 ($rc, $rc2)" [ $rc = 2 -a $rc2 = 2 ]
check "no such line, the chip has 32" grep -q "line 99: no such line (the chip has 32)" /tmp/board.err
check "no such chip" grep -q "gpiochip9: no such GPIO chip" /tmp/board.err
show /tmp/board.err
end
