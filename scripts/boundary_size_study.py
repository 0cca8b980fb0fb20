#!/usr/bin/env python3
"""Does a pack represent the bulk? Prepares and dry-compacts packs of n spheres (the protocol of
examples/pack_240.prm) in a walled box and in a periodic cell, several seeds each, and tabulates
porosity, coordination Z and mean contact force N at 40 / 80 / 120 MPa as mean +- std over the
seeds, with the first n from which each stays within the seed spread of its largest-n value
(the spread of the difference, sqrt(std_n^2 + std_large^2)).

  scripts/boundary_size_study.py --work WORK [--sizes 250,500,1000,2000,4000,10000] [--seeds 5]
                                 [--boundaries walls,periodic] [--jobs 1] [--pscreep build/bin/pscreep]

Runs already finished in WORK (summary.json present) are reused, so an interrupted study resumes.
Writes WORK/boundary_size_table.md (also printed), WORK/boundary_size.csv and, with matplotlib,
WORK/boundary_size.png. One thread per run (Equilibrium/Threads = 1); --jobs runs side by side."""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PRESSURES = (40e6, 80e6, 120e6)
QUANTITIES = (("porosity", "porosity", "{:.4f}"), ("Z", "coordination", "{:.3f}"), ("N (N)", "N_mean", "{:.4f}"))


def run_one(pscreep, work, boundary, n, seed):
    out = os.path.join(work, f"{boundary}_{n}_{seed}")
    if os.path.exists(os.path.join(out, "summary.json")):
        return out, float(open(out + ".cpu").read()) if os.path.exists(out + ".cpu") else 0.0
    cmd = [pscreep, "aggregate", os.path.join(ROOT, "examples", "pack_240.prm"), "-o", out,
           "--set", f"Pack/Number of spheres={n}", "--set", f"Pack/Seed={seed}",
           "--set", f"Pack/Boundary={boundary}", "--set", "Output/Write VTP=false",
           "--set", "Equilibrium/Threads=1"]
    with open(out + ".log", "w") as log:
        child = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(child.pid, 0)  # this child's own CPU time, also with --jobs > 1
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({status}); see {out}.log")
    cpu = usage.ru_utime + usage.ru_stime
    open(out + ".cpu", "w").write(f"{cpu!r}\n")  # kept for the table when the run is reused
    return out, cpu


def records(out):
    s = json.load(open(os.path.join(out, "summary.json")))
    rows = {}
    for r in s["dry_compaction"]:
        for p in PRESSURES:
            if abs(r["target_pressure"] - p) < 1e-3 * p:
                rows[p] = {"porosity": r["porosity"], "coordination": r["coordination"], "N_mean": r["N"]["mean"]}
    missing = [p for p in PRESSURES if p not in rows]
    if missing:
        sys.exit(f"boundary_size_study: {out}/summary.json has no compaction record at {missing} Pa")
    return rows


def mean_std(values):
    m = sum(values) / len(values)
    s = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1)) if len(values) > 1 else 0.0
    return m, s


def converged_from(sizes, stats):
    """The smallest n from which every larger n's mean is within the seed spread of its difference
    from the largest n's mean (|m_n - m_large| <= sqrt(std_n^2 + std_large^2)); None if only the
    largest n is."""
    m_large, s_large = stats[sizes[-1]]
    first = None
    for n in reversed(sizes[:-1]):
        m, s = stats[n]
        if abs(m - m_large) <= math.hypot(s, s_large):
            first = n
        else:
            break
    return first


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--work", required=True)
    ap.add_argument("--sizes", default="250,500,1000,2000,4000,10000")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--boundaries", default="walls,periodic")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--pscreep", default=os.path.join(ROOT, "build", "bin", "pscreep"))
    a = ap.parse_args()
    sizes = sorted(int(x) for x in a.sizes.split(","))
    boundaries = a.boundaries.split(",")
    if a.seeds < 2:
        sys.exit("boundary_size_study: --seeds must be >= 2 (the table reports a standard deviation)")
    os.makedirs(a.work, exist_ok=True)
    cases = [(b, n, seed) for n in sizes for b in boundaries for seed in range(1, a.seeds + 1)]
    cpu = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {pool.submit(run_one, a.pscreep, a.work, *c): c for c in cases}
        for done, f in enumerate(concurrent.futures.as_completed(futures), 1):
            c = futures[f]
            out, seconds = f.result()
            cpu[c] = seconds
            print(f"boundary_size_study: {done}/{len(cases)} {c[0]} n = {c[1]} seed {c[2]}"
                  f" ({seconds:.1f} s CPU)", file=sys.stderr, flush=True)

    data = {c: records(os.path.join(a.work, f"{c[0]}_{c[1]}_{c[2]}")) for c in cases}
    stats = {}  # (boundary, p, key) -> {n: (mean, std)}
    for b in boundaries:
        for p in PRESSURES:
            for _, key, _ in QUANTITIES:
                stats[(b, p, key)] = {n: mean_std([data[(b, n, s)][p][key] for s in range(1, a.seeds + 1)])
                                      for n in sizes}
    with open(os.path.join(a.work, "boundary_size.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["boundary", "n", "pressure_Pa", "quantity", "mean", "std", "seeds"])
        for (b, p, key), by_n in stats.items():
            for n, (m, s) in by_n.items():
                w.writerow([b, n, p, key, repr(m), repr(s), a.seeds])

    lines = [f"Mean +- std over {a.seeds} seeds (examples/pack_240.prm protocol; Z counts wall contacts in a box)", ""]
    for b in boundaries:
        lines.append(f"**{b}**")
        lines.append("")
        header = "| n | " + " | ".join(f"{label} {p / 1e6:.0f} MPa" for label, _, _ in QUANTITIES for p in PRESSURES) + " |"
        lines += [header, "|" + "---|" * (1 + len(QUANTITIES) * len(PRESSURES))]
        for n in sizes:
            cells = []
            for label, key, fmt in QUANTITIES:
                for p in PRESSURES:
                    m, s = stats[(b, p, key)][n]
                    cells.append(f"{fmt.format(m)} +- {fmt.format(s)}")
            lines.append(f"| {n} | " + " | ".join(cells) + " |")
        lines.append("")
    lines.append(f"Smallest n from which the mean stays within the seed spread (sqrt(std_n^2 + std_large^2)) "
                 f"of the n = {sizes[-1]} value:")
    lines.append("")
    lines += ["| quantity | " + " | ".join(f"{b} {p / 1e6:.0f} MPa" for b in boundaries for p in PRESSURES) + " |",
              "|" + "---|" * (1 + len(boundaries) * len(PRESSURES))]
    for label, key, _ in QUANTITIES:
        cells = []
        for b in boundaries:
            for p in PRESSURES:
                first = converged_from(sizes, stats[(b, p, key)])
                cells.append(str(first) if first else f"only {sizes[-1]}")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("CPU per run (s, user + system, mean over seeds): " + ", ".join(
        f"{b} {n}: {sum(cpu[(b, n, s)] for s in range(1, a.seeds + 1)) / a.seeds:.1f}"
        for n in sizes for b in boundaries if all(cpu[(b, n, s)] > 0 for s in range(1, a.seeds + 1))))
    text = "\n".join(lines) + "\n"
    open(os.path.join(a.work, "boundary_size_table.md"), "w").write(text)
    print(text)

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("boundary_size_study: no matplotlib, no plot", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, len(QUANTITIES), figsize=(4.2 * len(QUANTITIES), 3.6))
    for ax, (label, key, _) in zip(axes, QUANTITIES):
        for b, marker in zip(boundaries, "os^"):
            for p, colour in zip(PRESSURES, ("tab:blue", "tab:orange", "tab:green")):
                m = [stats[(b, p, key)][n][0] for n in sizes]
                s = [stats[(b, p, key)][n][1] for n in sizes]
                ax.errorbar(sizes, m, yerr=s, marker=marker, color=colour, capsize=3,
                            linestyle="-" if b == "periodic" else "--", label=f"{b} {p / 1e6:.0f} MPa")
        ax.set_xscale("log")
        ax.set_xlabel("spheres n")
        ax.set_ylabel(label)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"walled box (dashed) against periodic cell (solid), mean +- std of {a.seeds} seeds")
    fig.tight_layout()
    fig.savefig(os.path.join(a.work, "boundary_size.png"), dpi=120)


if __name__ == "__main__":
    main()
