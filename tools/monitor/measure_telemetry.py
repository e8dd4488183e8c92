#!/usr/bin/env python3
"""Measures striderd's telemetry on loopback (docs/telemetry.md, "Measured").

Usage: python3 tools/monitor/measure_telemetry.py [--build DIR] [--phase-s S] [--rounds N]
                                                  [--latency-s S] [--out FILE.json]

Starts strider-plant and striderd on the real-time clock (fresh virtual bus, DDS domain
1 + pid % 200, config/dds/loopback.xml), then, in this one run:
  1. `strider-monitor latency` for --latency-s seconds: strider/state (500 Hz) from
     striderd's dds_write to the monitor's receipt (CLOCK_REALTIME, same host), p50 / p99;
  2. --rounds times, alternately, --phase-s seconds with no monitor and with 3 live
     monitors (`strider-monitor`, output to /dev/null) attached; strider/timing's 1 s windows
     (recorded throughout by a timing-only recorder) give the servo's wakeup latency p99 per
     window, reported per condition as the median and the worst window, with overruns.
Prints a table and writes the numbers as JSON (--out). Not a test: the figures depend on the
machine and its load; the comparison is within one run.
"""

import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--phase-s", type=float, default=5.0)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--latency-s", type=float, default=10.0)
    ap.add_argument("--out", default="")
    a = ap.parse_args()

    bin_dir = os.path.join(a.build, "bin")
    pid = os.getpid()
    domain = 1 + pid % 200
    bus = f"virtual:telemetry_measure_{pid}?bitrate=0"
    work = tempfile.mkdtemp(prefix="strider_measure_")
    dds = ["--dds-domain", str(domain), "--dds-config", os.path.join(ROOT, "config/dds/loopback.xml")]
    logs = []

    def spawn(argv, name, stdout=None):
        log = open(os.path.join(work, name + ".log"), "w")
        logs.append(log)
        return subprocess.Popen(argv, stdout=stdout or log, stderr=log, stdin=subprocess.DEVNULL)

    procs = []
    try:
        procs.append(spawn([os.path.join(bin_dir, "strider-plant"), "--robot", os.path.join(ROOT, "config/robot/strider.yaml"),
                            "--bus", bus, "--clock", "realtime"], "plant"))
        procs.append(spawn([os.path.join(bin_dir, "striderd"), "--config", os.path.join(ROOT, "config/striderd.yaml"),
                            "--bus", bus, "--clock", "realtime", "--dds-domain", str(domain), "--log-dir", work,
                            "--auto-stand"],
                           "striderd"))
        mon = os.path.join(bin_dir, "strider-monitor")
        up = subprocess.run([mon, "--once", "--json", "--timeout", "60"] + dds, capture_output=True, text=True)
        if up.returncode != 0:
            sys.exit(f"measure_telemetry.py: striderd did not publish: {up.stderr.strip()} (logs in {work})")

        timing_file = os.path.join(work, "timing.jsonl")
        rec = spawn([mon, "record", timing_file, "--topics", "timing"] + dds, "record")
        procs.append(rec)

        lat = subprocess.run([mon, "latency", "--duration", str(a.latency_s)] + dds, capture_output=True, text=True)
        if lat.returncode != 0:
            sys.exit(f"measure_telemetry.py: latency: {lat.stderr.strip()}")
        latency = json.loads(lat.stdout)

        # Alternating phases; a window counts for a phase when it lies inside it (wall clock).
        phases = []
        devnull = open(os.devnull, "w")
        for r in range(a.rounds):
            for n in (0, 3):
                viewers = [spawn([mon, "--period", "0.2"] + dds, f"live{r}_{i}", stdout=devnull) for i in range(n)]
                t0 = time.time()
                time.sleep(a.phase_s)
                t1 = time.time()
                for v in viewers:
                    v.send_signal(signal.SIGINT)
                for v in viewers:
                    v.wait(10)
                phases.append((n, t0 + 1.0, t1))  # 1 s for the viewers' discovery
        time.sleep(1.5)
        rec.send_signal(signal.SIGINT)
        rec.wait(10)

        windows = []
        with open(timing_file) as f:
            for line in f:
                m = json.loads(line)
                windows.append((m["t_publish_unix_ns"] * 1e-9, m["window_s"], m["servo"]))
        result = {"state_latency": latency, "servo": {}}
        for n in (0, 3):
            p99, worst, over, cyc = [], [], 0, 0
            for t_end, w, servo in windows:
                if any(k == n and lo <= t_end - w and t_end <= hi for k, lo, hi in phases):
                    p99.append(servo["latency_window_us"]["p99_us"])
                    worst.append(servo["latency_window_us"]["max_us"])
                    cyc += servo["latency_window_us"]["count"]
            result["servo"][str(n)] = {
                "windows": len(p99),
                "p99_us_median": statistics.median(p99) if p99 else None,
                "p99_us_worst_window": max(p99) if p99 else None,
                "max_us": max(worst) if worst else None,
                "cycles": cyc,
            }
        last = windows[-1][2] if windows else {}
        result["servo_overruns_total"] = last.get("overruns")
        result["servo_cycles_total"] = last.get("cycles")
        result["realtime_warning"] = "warning: real-time scheduling not available" in open(
            os.path.join(work, "striderd.log")).read()

        print(f"strider/state publish -> receipt (loopback, {latency['samples']} samples at "
              f"{latency['rate_hz']:.0f} Hz): p50 {latency['p50_us']:.0f} us, p99 {latency['p99_us']:.0f} us, "
              f"max {latency['max_us']:.0f} us, missing {latency['missing_samples']}")
        print("servo wakeup latency per 1 s window    0 monitors   3 monitors")
        s0, s3 = result["servo"]["0"], result["servo"]["3"]
        print(f"  windows                               {s0['windows']:>10}   {s3['windows']:>10}")
        print(f"  p99 median over windows [us]          {s0['p99_us_median']:>10}   {s3['p99_us_median']:>10}")
        print(f"  p99 worst window [us]                 {s0['p99_us_worst_window']:>10}   {s3['p99_us_worst_window']:>10}")
        print(f"  max [us]                              {s0['max_us']:>10}   {s3['max_us']:>10}")
        if result["realtime_warning"]:
            print("  (striderd ran WITHOUT real-time scheduling: see its log)")
        if a.out:
            with open(a.out, "w") as f:
                json.dump(result, f, indent=2)
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
                try:
                    p.wait(10)
                except subprocess.TimeoutExpired:
                    p.kill()
        for log in logs:
            log.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
