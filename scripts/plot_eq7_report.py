#!/usr/bin/env python3
"""Figures and the HTML page of the eq. 7 error report.

usage: plot_eq7_report.py REPORT_DIR

Reads REPORT_DIR/report.h5 and REPORT_DIR/summary.json (written by `pscreep report`) and
writes rate_error_vs_delta_u.png, rate_error_vs_a.png, trajectories.png and report.html.
"""
import html
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def pct(x):
    return "-" if x is None else f"{100 * x:+.1f}%"


def abs_pct(x):
    return "-" if x is None else f"{100 * x:.1f}%"


def main(report_dir):
    summary = json.load(open(os.path.join(report_dir, "summary.json")))
    with h5py.File(os.path.join(report_dir, "report.h5"), "r") as f:
        cases = list(f["cases"].keys())
        colors = plt.cm.viridis(np.linspace(0, 0.9, max(len(cases), 1)))

        for xname, fname, xlabel in (("delta_u", "rate_error_vs_delta_u.png", r"$\Delta u / R$"),
                                     ("contact_radius", "rate_error_vs_a.png", r"$a / R$")):
            fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
            for ax, law in zip(axes, ("eq7_default", "eq7_calibrated")):
                for c, col in zip(cases, colors):
                    g = f["cases"][c]
                    R = float(g.attrs["grain_radius"])
                    x = g["fem"][xname][:] / R
                    err = g[law]["relative_rate_error"][:]
                    ax.plot(x[1:], 100 * err[1:], color=col, label=c)
                ax.axhline(0, color="k", lw=0.5)
                ax.set_xscale("log")
                ax.set_xlabel(xlabel)
                ax.set_title(law.replace("_", " "))
                ax.grid(alpha=0.3)
            axes[0].set_ylabel("eq. 7 rate / FEM rate - 1  [%]")
            axes[1].legend(fontsize=6, loc="best")
            fig.tight_layout()
            fig.savefig(os.path.join(report_dir, fname), dpi=110)
            plt.close(fig)

        fig, ax = plt.subplots(figsize=(7, 4.5))
        for c, col in zip(cases, colors):
            g = f["cases"][c]
            R = float(g.attrs["grain_radius"])
            ax.loglog(g["fem"]["time"][1:], g["fem"]["delta_u"][1:] / R, color=col, lw=2, label=c + " FEM")
            ax.loglog(g["eq7_default"]["trajectory"]["time"][1:], g["eq7_default"]["trajectory"]["delta_u"][1:] / R,
                      color=col, ls=":")
            ax.loglog(g["eq7_calibrated"]["trajectory"]["time"][1:],
                      g["eq7_calibrated"]["trajectory"]["delta_u"][1:] / R, color=col, ls="--")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(r"$\Delta u / R$")
        ax.set_title("FEM (solid), eq. 7 default (dotted), calibrated (dashed)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(os.path.join(report_dir, "trajectories.png"), dpi=110)
        plt.close(fig)

    rows = []
    for law in ("eq7_default", "eq7_calibrated"):
        m = summary["matrix"][law]
        rows.append(f"<tr><td>{law}</td><td>{abs_pct(m['max_abs_rate_error'])}</td><td>{abs_pct(m['median_abs_rate_error'])}</td>"
                    f"<td>{html.escape(m['worst_rate_case'])}</td><td>{abs_pct(m.get('max_abs_time_error'))}</td>"
                    f"<td>{html.escape(m.get('worst_time_case', '-'))}</td></tr>")
    case_rows = []
    for c in summary["cases"]:
        d, k = c["eq7_default"], c["eq7_calibrated"]
        times = " ".join(f"{pct(e)}/{pct(g)}" for e, g in zip(d["time_error"], k["time_error"]))
        case_rows.append(f"<tr><td>{html.escape(c['id'])}</td><td>{abs_pct(d['max_abs_rate_error'])}</td>"
                         f"<td>{abs_pct(k['max_abs_rate_error'])}</td><td>{abs_pct(k['median_abs_rate_error'])}</td>"
                         f"<td>{times}</td></tr>")
    levels = ", ".join(str(x) for x in summary["delta_u_fractions_of_R"])
    page = f"""<!DOCTYPE html><html><head><meta charset="utf-8"><title>Eq. 7 error report</title>
<style>body{{font-family:sans-serif;max-width:1100px;margin:auto}}table{{border-collapse:collapse}}
td,th{{border:1px solid #aaa;padding:3px 8px;font-size:13px}}</style></head><body>
<h1>Eq. 7 error report</h1>
<p>Relative errors, eq. 7 / FEM - 1 (positive: eq. 7 too fast). Default law: {html.escape(summary.get('default_law', ''))}.
Calibrated law: {html.escape(summary.get('calibrated_law', ''))}.</p>
<h2>Summary over the matrix</h2>
<table><tr><th>law</th><th>max |rate error|</th><th>median |rate error|</th><th>worst case</th>
<th>max |time error|</th><th>worst case (time)</th></tr>{''.join(rows)}</table>
<h2>Per case</h2>
<p>Time errors at Delta u / R = {levels} (default/calibrated).</p>
<table><tr><th>case</th><th>default max</th><th>calibrated max</th><th>calibrated median</th><th>time errors</th></tr>
{''.join(case_rows)}</table>
<h2>Figures</h2>
<img src="rate_error_vs_delta_u.png" width="100%"><img src="rate_error_vs_a.png" width="100%">
<img src="trajectories.png" width="70%">
</body></html>"""
    tmp = os.path.join(report_dir, "report.html.tmp")
    with open(tmp, "w") as out:
        out.write(page)
    os.replace(tmp, os.path.join(report_dir, "report.html"))
    print(f"plot_eq7_report: wrote {report_dir}/report.html and 3 figures")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
