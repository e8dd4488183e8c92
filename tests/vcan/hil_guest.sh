#!/bin/sh
# Runs INSIDE the scripts/vcan-vm guest (busybox sh) on real vcan0..vcan2: strider-plant and
# striderd over SocketCAN (strider-scenario --mode hil --bus socketcan), in lockstep, then in
# real time, with can-utils as the independent client on the same buses:
#   - candump -L and strider-candump record every frame of the lockstep run (lockstep/), which
#     is compared bit for bit with the virtual-bus run;
#   - canplayer injects unknown and malformed frames while that run's daemon runs;
#   - canbusload watches the buses during the real-time run.
# Everything lands in $STRIDER_EXPORT (copied back to the host by vcan-vm --export); the
# checks run on the host (tests/vcan/hil_vcan.sh, test_vcan_traffic). The script itself
# fails only when a step could not run at all; what the robot did is for the checks.
# Usage: hil_guest.sh BIN_DIR SOURCE_DIR SCENARIO  (the injector: ... SCENARIO --inject PID)
set -u
bin="$1" src="$2" scenario="$3" out="${STRIDER_EXPORT:?run me with vcan-vm --export}"
ifaces="vcan0 vcan1 vcan2"
# Under qemu TCG on a loaded host the plant's start (MuJoCo loading the model) took over the
# runner's default 60 s: both runs get 300 s to start and 300 s between simulated steps.
now_s() { cut -d' ' -f1 /proc/uptime; }
say() { echo "hil_guest [$(now_s) s]: $*"; }

# The injector: once the daemon is in its walk (vcan0 has carried 3000 frames, about 0.4 s of
# the 3 s schedule), unknown and malformed frames, all 12 from one canplayer (-t: 1 ms apart),
# at SCHED_FIFO 95 like its trigger, above the daemon's threads (90/80/70) and the plant. As
# SCHED_OTHER cansends they were starved by those and in CI went out after the run had ended
# (none counted); 12 cansends at FIFO 95 stalled the lockstep pair ~0.2 s of wall time in one
# cycle (one process start-up each under TCG). Each line of injected.txt:
# KIND IFACE FRAME (cansend syntax; KIND unknown: no node of the CAN map uses the id; malformed: a
# node's feedback id with the wrong format or length).
inject() {  # inject SCENARIO_PID (as "hil_guest.sh ... --inject SCENARIO_PID", under chrt)
  specs="unknown vcan0 123##1.11.22.33.44
unknown vcan2 7F0#DEADBEEF
malformed vcan0 191#0102
malformed vcan2 1B1##1.01.02.03.04.05.06.07.08"
  : >"$out/inject.log"
  for round in 1 2 3; do
    echo "$specs" | while read -r kind iface frame; do echo "(0.000000) $iface $frame" >>"$out/inject.log"; done
  done
  candump -n 3000 vcan0 >/dev/null 2>&1 &
  trigger_pid=$!
  while kill -0 "$trigger_pid" 2>/dev/null; do
    kill -0 "$1" 2>/dev/null || { kill "$trigger_pid"; say "injector: the run ended before vcan0 carried 3000 frames"; return 1; }
    sleep 0.1
  done
  say "injector: vcan0 carried 3000 frames"
  : >"$out/injected.txt"
  canplayer -t -I "$out/inject.log" || { say "injector: canplayer failed"; return 1; }
  for round in 1 2 3; do echo "$specs" >>"$out/injected.txt"; done
  say "injector: sent $(wc -l <"$out/injected.txt") frames"
}
if [ "${4:-}" = "--inject" ]; then
  inject "$5"
  exit $?
fi

# The recorders are SCHED_OTHER beside SCHED_FIFO processes on one vCPU: give their sockets
# room for a long starvation (the kernel drops frames only when a receive queue is full;
# candump -d reports such drops).
echo 16777216 >/proc/sys/net/core/rmem_max
echo 16777216 >/proc/sys/net/core/rmem_default

# The daemon's configuration with a longer lockstep reply timeout (wall clock; 2 s in
# config/striderd.yaml): a TCG stall of more than 2 s made one lockstep cycle incomplete, its
# feedback then arrived stale (6 more rejected frames) and the run diverged from the
# virtual-bus run. Written beside the original so that its relative paths still resolve.
daemon_config="$src/config/striderd_vcan_vm.yaml"
sed 's/^\(  lockstep_reply_timeout_s:\) [0-9.]*/\1 60.0/' "$src/config/striderd.yaml" >"$daemon_config"
grep -q "^  lockstep_reply_timeout_s: 60.0" "$daemon_config" || { say "cannot set lockstep_reply_timeout_s"; exit 1; }

# ---- lockstep run, recorded by candump -L and strider-candump --------------------------
candump -L -d vcan0 vcan1 vcan2 >"$out/candump.log" 2>"$out/candump.err" &
candump_pid=$!
sc_pids=""
for i in $ifaces; do
  "$bin/strider-candump" "socketcan:$i" >"$out/strider-candump-$i.log" 2>"$out/strider-candump-$i.err" &
  sc_pids="$sc_pids $!"
done
for i in $ifaces; do
  n=0
  until grep -q "listening" "$out/strider-candump-$i.err" 2>/dev/null; do
    n=$((n + 1)); [ $n -gt 600 ] && { say "strider-candump on $i did not start"; exit 1; }
    sleep 0.1
  done
done
sleep 1  # candump prints no ready line; it opens its sockets within this

say "lockstep run"
t0=$(now_s)
"$bin/strider-scenario" run "$scenario" --out "$out/lockstep" --mode hil --clock lockstep --bus socketcan:vcan0,vcan1,vcan2 \
  --daemon-config "$daemon_config" --start-timeout 300 --stall-timeout 300 --no-plots >"$out/lockstep.log" 2>&1 &
scenario_pid=$!
chrt -f 95 /bin/sh "$0" "$bin" "$src" "$scenario" --inject "$scenario_pid" >"$out/injector.log" 2>&1 &
inject_pid=$!
wait "$scenario_pid"
echo "lockstep_rc=$?" >"$out/status.txt"
echo "lockstep_wall_s=$(awk -v a="$t0" -v b="$(now_s)" 'BEGIN { print b - a }')" >>"$out/status.txt"
wait "$inject_pid"; echo "inject_rc=$?" >>"$out/status.txt"
# The buses are idle now: let the recorders drain their queues, then stop them.
sleep 2
kill -INT $candump_pid $sc_pids
wait
cat "$out/injector.log"
say "lockstep run done: $(tr '\n' ' ' <"$out/status.txt")"

# ---- real-time run, watched by canbusload -----------------------------------------------
canbusload -t vcan0@1000000 vcan1@1000000 vcan2@1000000 >"$out/canbusload.txt" 2>&1 &
busload_pid=$!
say "real-time run"
t0=$(now_s)
"$bin/strider-scenario" run "$scenario" --out "$out/realtime" --mode hil --clock realtime --bus socketcan:vcan0,vcan1,vcan2 \
  --daemon-config "$daemon_config" --start-timeout 300 --stall-timeout 300 --no-plots >"$out/realtime.log" 2>&1
echo "realtime_rc=$?" >>"$out/status.txt"
echo "realtime_wall_s=$(awk -v a="$t0" -v b="$(now_s)" 'BEGIN { print b - a }')" >>"$out/status.txt"
sleep 1
kill -INT $busload_pid
wait $busload_pid
say "done: $(tr '\n' ' ' <"$out/status.txt")"
for run in lockstep realtime; do
  echo "---- $run: strider-scenario output"; tail -n 30 "$out/$run.log"
  echo "---- $run: daemon timing.json"; cat "$out/$run/daemon/timing.json" 2>/dev/null
done
exit 0
