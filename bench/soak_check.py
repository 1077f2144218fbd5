#!/usr/bin/env python3
"""The soak's checks (bench/soak) on a phantom-hmd --stats file:
  bench/soak_check.py STATS WARMUP CHECK_TIME(0|1) RUN_SECONDS [STOPPED(0|1)]
Prints the table row of docs/bench/soak.md; exits 1 when a check fails."""
import json, statistics, sys
stats = json.load(open(sys.argv[1]))
warmup, check_time, seconds = int(sys.argv[2]), sys.argv[3] == "1", int(sys.argv[4])
stopped = sys.argv[5] == "1" if len(sys.argv) > 5 else False
samples = [s for s in stats["samples"] if s["frame"] >= warmup]
if len(samples) < 2:
    sys.exit(f"soak: {len(stats['samples'])} samples, too few after a warm-up of {warmup} frames")
first = samples[0]
rss_growth = max(s["rss_bytes"] for s in samples) - first["rss_bytes"]
alloc_max = max(s["device_allocations"] for s in samples)
bytes_max = max(s["device_bytes"] for s in samples)
# The median of the 100-frame windows' p95 over the first and the last tenth of the samples.
tenth = max(1, len(samples) // 10)
p95_start = statistics.median(s["frame_ms_p95"] for s in samples[:tenth])
p95_end = statistics.median(s["frame_ms_p95"] for s in samples[-tenth:])
p95_ratio = p95_end / p95_start if p95_start > 0 else float("nan")
failures = []
if rss_growth > 1 << 20:
    failures.append(f"RSS grew by {rss_growth} bytes after frame {first['frame']} (limit 1 MiB)")
if alloc_max > first["device_allocations"] or bytes_max > first["device_bytes"]:
    failures.append(f"device allocations rose from {first['device_allocations']} ({first['device_bytes']} bytes) "
                    f"to {alloc_max} ({bytes_max} bytes)")
if check_time and not (abs(p95_ratio - 1.0) <= 0.10):
    failures.append(f"frame time p95 at the end is {p95_ratio:.3f} x the start's (limit 10%)")
print("| frames | size | run s | warm-up | RSS at warm-up | RSS growth after | device allocations (bytes) after warm-up | "
      "p95 start ms | p95 end ms | end/start |")
print(f"| {stats['frames']}{' (stopped)' if stopped else ''} | {stats['width']}x{stats['height']} | {seconds} | {first['frame']} | "
      f"{first['rss_bytes'] / 2**20:.1f} MiB | {rss_growth / 1024:.0f} KiB | {first['device_allocations']} -> max {alloc_max} "
      f"({first['device_bytes']} -> max {bytes_max}) | {p95_start:.1f} | {p95_end:.1f} | {p95_ratio:.3f} |")
for f in failures:
    print("soak: " + f, file=sys.stderr)
sys.exit(1 if failures else 0)
