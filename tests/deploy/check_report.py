#!/usr/bin/env python3
"""Checks a `striderd --check --json` report against its exit status and the expectations of
tests/deploy/test_install.sh: every probe present, each a pass / warn / fail with a reason,
"ok" true exactly when no required item failed, exit status 0 if ok else 1.

usage: check_report.py REPORT.json EXIT_STATUS CAN_PREFIX [LATENCY_SAMPLES]
  CAN_PREFIX: what every can:* item's uri starts with (socketcan:can or virtual:)
"""
import json
import sys

path, status, can_prefix = sys.argv[1], int(sys.argv[2]), sys.argv[3]
samples = int(sys.argv[4]) if len(sys.argv) > 4 else None
with open(path) as f:
    r = json.load(f)
errors = []
names = [i["name"] for i in r["items"]]
want = ["config", "kernel", "sched_fifo", "rt_group_sched", "mlockall", "cpu_isolation",
        "can:left_leg", "can:right_leg", "can:body"] + (["latency"] if samples else [])
if names != want:
    errors.append(f"items {names}, expected {want}")
for i in r["items"]:
    if i["status"] not in ("pass", "warn", "fail") or not i["reason"]:
        errors.append(f"{i['name']}: status {i['status']!r} reason {i['reason']!r}")
    if i["name"].startswith("can:"):
        if not i["uri"].startswith(can_prefix):
            errors.append(f"{i['name']}: uri {i['uri']}, expected {can_prefix}...")
        if can_prefix.startswith("virtual:") and i["status"] != "pass":
            errors.append(f"{i['name']}: the virtual bus should pass: {i['reason']}")
ok = not any(i["required"] and i["status"] == "fail" for i in r["items"])
if r["ok"] != ok:
    errors.append(f"ok {r['ok']} but the required items say {ok}")
if status != (0 if ok else 1):
    errors.append(f"exit status {status} with ok = {ok}")
if samples:
    lat = next(i for i in r["items"] if i["name"] == "latency")
    if lat["samples"] != samples or sum(c for _, c in lat["histogram_us"]) + lat["overflow"] != samples:
        errors.append(f"latency: {lat['samples']} samples, histogram {lat['histogram_us'][:5]}..., expected {samples}")
    if not lat["min_us"] <= lat["p50_us"] <= lat["p99_us"] <= lat["max_us"] + 1:
        errors.append(f"latency percentiles out of order: {lat}")
for e in errors:
    print("check_report.py:", path, ":", e, file=sys.stderr)
print(f"{path}: ok={r['ok']} exit={status} " + ", ".join(f"{i['name']}={i['status']}" for i in r["items"]))
sys.exit(1 if errors else 0)
