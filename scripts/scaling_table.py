#!/usr/bin/env python3
"""The scaling table of the aggregate model (docs/performance.md) from the runs that
scripts/benchmark_aggregate.sh recorded in WORK/runs.txt (lines: name repeat cpu_s wall_s
peak_KiB output_dir; the cases scaling_<n>). Per n: the best CPU time over repeats, its wall
time and peak memory, the Newton and FIRE iterations of the preparation and compaction, and
the exponent of CPU time against n fitted by least squares in log-log."""
import json
import math
import sys


def main(path):
    best = {}
    for line in open(path):
        name, _, cpu, wall, rss, out = line.split()
        if not name.startswith("scaling_"):
            continue
        n = int(name[len("scaling_"):])
        if n not in best or float(cpu) < best[n][0]:
            best[n] = (float(cpu), float(wall), float(rss) / 1024.0, out)
    if not best:
        sys.exit(f"scaling_table: no scaling_<n> runs in {path}")
    print("| n | CPU (s) | wall (s) | peak memory (MiB) | Newton iterations | FIRE iterations | porosity at 40 / 80 / 120 MPa |")
    print("|---|---|---|---|---|---|---|")
    for n in sorted(best):
        cpu, wall, mib, out = best[n]
        s = json.load(open(f"{out}/summary.json"))
        prep = s["preparation"]
        newton = prep["equilibrium_iterations"] + s.get("equilibrium_iterations_compaction", 0)
        phi = " / ".join(f"{r['porosity']:.4f}" for r in s["dry_compaction"] if r["target_pressure"] > 0)
        print(f"| {n} | {cpu:.1f} | {wall:.1f} | {mib:.0f} | {newton} | {prep['relaxation_iterations']} | {phi} |")
    if len(best) >= 2:
        xs = [math.log(n) for n in sorted(best)]
        ys = [math.log(best[n][0]) for n in sorted(best)]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        print(f"\nCPU time ~ n^{slope:.2f} (least squares over n = {', '.join(map(str, sorted(best)))})")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: scaling_table.py WORK/runs.txt")
    main(sys.argv[1])
