#!/usr/bin/env python3
"""The oedometric 3-D creep beside the isostatic 3-D run and the 1-D chains, at 873 K, 80 MPa,
f_r = 1: runs examples/creep_oedometric_3d_873K_80MPa.prm (walls and periodic cell), the
isostatic example to the same 14 % strain, and both chain examples; then tabulates the times to
1 / 5 / 14 % strain (axial for the 3-D runs, whose isostatic strain is the cube's linear strain)
and the lateral stress ratio K0 = sigma_h / sigma_v, and plots strain and K0 against time.

  scripts/loading_path_comparison.py --work WORK [--pscreep build/bin/pscreep]

Runs already finished in WORK (summary.json present) are reused. Writes WORK/loading_paths.md
(also printed) and, with matplotlib and h5py, WORK/loading_paths.png."""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STRAINS = ("0.01", "0.05", "0.14")
TO_14 = ["--set", "Creep/Stop strain=0.14", "--set", "Creep/Stop porosity=0.05",
         "--set", "Creep/Report strains=0.01, 0.05, 0.14"]
RUNS = (  # label, command, example, extra arguments
    ("3-D oedometric, walls", "aggregate", "creep_oedometric_3d_873K_80MPa.prm", []),
    ("3-D oedometric, periodic cell", "aggregate", "creep_oedometric_3d_873K_80MPa.prm",
     ["--set", "Pack/Boundary=periodic"]),
    ("3-D isostatic, walls", "aggregate", "creep_3d_873K_80MPa_fast.prm", TO_14),
    ("3-D isostatic, periodic cell", "aggregate", "creep_3d_873K_80MPa_fast.prm",
     TO_14 + ["--set", "Pack/Boundary=periodic"]),
    ("1-D oedometric chain", "chain", "chain_oedometric.prm", []),
    ("1-D isostatic chain", "chain", "chain_isostatic.prm", []),
)


def run(pscreep, work, k, command, example, extra):
    out = os.path.join(work, f"run{k}")
    if not os.path.exists(os.path.join(out, "summary.json")):
        args = [pscreep, command, os.path.join(ROOT, "examples", example), "--output", out] + extra
        with open(out + ".log", "w") as log:
            if subprocess.run(args, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT).returncode != 0:
                sys.exit(f"loading_path_comparison.py: {' '.join(args)} failed; see {out}.log")
    with open(os.path.join(out, "summary.json")) as f:
        return out, json.load(f)


def table(results):
    lines = ["| run | t(1 %) [s] | t(5 %) [s] | t(14 %) [s] | K0 at the start | K0 at 14 % |",
             "|---|---|---|---|---|---|"]
    for label, out, s in results:
        t = s["time_at_strain"]
        times = " | ".join(f"{t[e]:.4g}" if t.get(e) else "-" for e in STRAINS)
        k_start, k_end = "-", "-"
        if s.get("loading_path") == "oedometric":
            import h5py
            with h5py.File(os.path.join(out, "results.h5"), "r") as h5:
                k_start = f"{h5['/time_series/K0'][0]:.3f}"
            k_end = f"{s['final']['K0']:.3f}"
        lines.append(f"| {label} | {times} | {k_start} | {k_end} |")
    return "\n".join(lines)


def plot(results, path):
    try:
        import h5py
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("loading_path_comparison.py: no matplotlib/h5py, no plot")
        return
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, out, s in results:
        with h5py.File(os.path.join(out, "results.h5"), "r") as h5:
            g = h5["/time_series"] if "/time_series" in h5 else None
            if g is None or "time" not in g:
                continue
            t, e = g["time"][1:], g["strain"][1:]
            a.loglog(t, e, label=label)
            if s.get("loading_path") == "oedometric":
                b.semilogx(t, g["K0"][1:], label=label)
    a.set_xlabel("t [s]")
    a.set_ylabel("strain (axial; isostatic 3-D: linear)")
    a.legend(fontsize=7)
    b.set_xlabel("t [s]")
    b.set_ylabel("K0 = sigma_h / sigma_v")
    b.set_title("oedometric 3-D creep, sigma_v = 80 MPa", fontsize=9)
    b.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print("wrote", path)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--work", required=True)
    p.add_argument("--pscreep", default=os.path.join(ROOT, "build", "bin", "pscreep"))
    a = p.parse_args()
    os.makedirs(a.work, exist_ok=True)
    results = []
    for k, (label, command, example, extra) in enumerate(RUNS):
        out, s = run(a.pscreep, a.work, k, command, example, extra)
        results.append((label, out, s))
    text = table(results)
    print(text)
    with open(os.path.join(a.work, "loading_paths.md"), "w") as f:
        f.write(text + "\n")
    plot(results, os.path.join(a.work, "loading_paths.png"))


if __name__ == "__main__":
    main()
