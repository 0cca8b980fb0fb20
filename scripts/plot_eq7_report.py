#!/usr/bin/env python3
"""Figures and the HTML page of the eq. 7 error report.

usage: plot_eq7_report.py REPORT_DIR

Reads REPORT_DIR/report.h5 and REPORT_DIR/summary.json (written by `pscreep report`) and
writes time_error_vs_convergence.png, rate_error_vs_a.png, rate_error_vs_delta_u.png and
report.html. Fitted cases are solid lines, held-out validation cases dashed. One panel and one
table column per law of the report (summary.json "laws": eq7_default, eq7_calibrated and the
compared laws; a report without the list has the first two).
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

DEFAULT_LAWS = ("eq7_default", "eq7_calibrated")


def law_keys(summary):
    return [law["key"] for law in summary["laws"]] if "laws" in summary else list(DEFAULT_LAWS)


def pct(x):
    return "-" if x is None else f"{100 * x:+.1f}%"


def abs_pct(x):
    return "-" if x is None else f"{100 * x:.1f}%"


def groups(f):
    """(group, case id, line style) of every fitted and held-out case."""
    out = []
    for root, style in (("cases", "-"), ("validation_cases", "--")):
        if root in f:
            out += [(f[root][c], c, style) for c in f[root].keys()]
    return out


def time_error(g, law):
    """Along the FEM's convergence: t_model(c) / t_FEM(c) - 1."""
    c_fem, t_fem = g["fem"]["convergence"][:], g["fem"]["time"][:]
    c_mod, t_mod = g[law]["trajectory"]["convergence"][:], g[law]["trajectory"]["time"][:]
    keep = (t_fem > 0) & (c_fem > 0.01 * c_fem[-1]) & (c_fem <= c_mod[-1])
    c_mod = np.maximum.accumulate(c_mod)
    return c_fem[keep], np.interp(c_fem[keep], c_mod, t_mod) / t_fem[keep] - 1


def panels(n):
    """One panel per law, two per row (each with its own y scale: the errors differ by orders of
    magnitude between laws)."""
    cols = min(n, 2)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(11, 4.0 * rows + 1.6), squeeze=False)
    axes = axes.ravel()
    for ax in axes[n:]:
        ax.set_visible(False)
    return fig, axes[:n]


def finish(fig, axes, ylabel, path):
    for ax in axes[::2]:
        ax.set_ylabel(ylabel)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=6, loc="lower center", ncol=4, frameon=False)
    rows = (len(axes) + 1) // 2
    fig.tight_layout(rect=(0, 1.6 / (4.0 * rows + 1.6), 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def figures(f, report_dir, laws):
    cases = groups(f)
    colors = plt.cm.viridis(np.linspace(0, 0.9, max(len(cases), 1)))
    fig, axes = panels(len(laws))
    for ax, law in zip(axes, laws):
        for (g, name, style), col in zip(cases, colors):
            R = float(g.attrs["grain_radius"])
            c, e = time_error(g, law)
            ax.plot(c / R, 100 * e, color=col, ls=style, label=name)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xscale("log")
        ax.set_xlabel("total centre convergence / R")
        ax.set_title(law.replace("_", " "))
        ax.grid(alpha=0.3)
    finish(fig, axes, "time to reach it: model / FEM - 1  [%]", os.path.join(report_dir, "time_error_vs_convergence.png"))

    for xname, fname, xlabel in (("contact_radius", "rate_error_vs_a.png", r"$a / R$"),
                                 ("delta_u", "rate_error_vs_delta_u.png", r"$\Delta u / R$")):
        fig, axes = panels(len(laws))
        for ax, law in zip(axes, laws):
            for (g, name, style), col in zip(cases, colors):
                R = float(g.attrs["grain_radius"])
                x = g["fem"][xname][:] / R
                ax.plot(x[1:], 100 * g[law]["relative_rate_error"][1:], color=col, ls=style, label=name)
            ax.axhline(0, color="k", lw=0.5)
            ax.set_xscale("log")
            ax.set_xlabel(xlabel)
            ax.set_title(law.replace("_", " ") + " (at the FEM's a and N)")
            ax.grid(alpha=0.3)
        finish(fig, axes, "law's rate / FEM rate - 1  [%]", os.path.join(report_dir, fname))


def summary_table(m, laws):
    rows = []
    for law in laws:
        s = m[law]
        rows.append(f"<tr><td>{law}</td><td>{abs_pct(s.get('max_abs_time_error'))}</td>"
                    f"<td>{abs_pct(s.get('median_abs_time_error'))}</td>"
                    f"<td>{html.escape(s.get('worst_time_case', '-'))}</td><td>{abs_pct(s['max_abs_rate_error'])}</td>"
                    f"<td>{abs_pct(s['median_abs_rate_error'])}</td><td>{html.escape(s['worst_rate_case'])}</td></tr>")
    return ("<table><tr><th>law</th><th>max |time error|</th><th>median |time error|</th><th>worst case (time)</th>"
            "<th>max |rate error|</th><th>median |rate error|</th><th>worst case (rate)</th></tr>"
            + "".join(rows) + "</table>")


def per_level_table(m, laws, levels):
    """max / median |time error| over the cases, one column per level, one row per law."""
    if "per_level" not in m[laws[0]]:
        return ""
    head = "".join(f"<th>{x} R</th>" for x in levels)
    rows = []
    for law in laws:
        cells = "".join("<td>-</td>" if p["max_abs_time_error"] is None
                        else f"<td>{abs_pct(p['max_abs_time_error'])} / {abs_pct(p['median_abs_time_error'])}</td>"
                        for p in m[law]["per_level"])
        rows.append(f"<tr><td>{html.escape(law)}</td>{cells}</tr>")
    return (f"<p>|time error| per level, max / median over the cases that reach it</p>"
            f"<table><tr><th>law</th>{head}</tr>{''.join(rows)}</table>")


def case_table(cases, levels, laws):
    head = "".join(f"<th>t_FEM at {x} R [s]</th>" + "".join(f"<th>{html.escape(law)} at {x} R</th>" for law in laws)
                   for x in levels)
    rows = []
    for c in cases:
        cells = ""
        for level, t in enumerate(c["fem_time_to_convergence"]):
            cells += f"<td>{'-' if t is None else f'{t:.4g}'}</td>"
            cells += "".join(f"<td>{pct(c[law]['time_error'][level])}</td>" for law in laws)
        rows.append(f"<tr><td>{html.escape(c['id'])}</td>{cells}</tr>")
    return f"<table><tr><th>case</th>{head}</tr>{''.join(rows)}</table>"


def aggregate_table(check):
    """What the calibration changes for the aggregate: times of the 3-D creep with each law."""
    c, runs = check["conditions"], check["runs"]
    strains, porosities = list(runs[0]["time_at_strain"]), list(runs[0]["time_at_porosity"])
    head = "".join(f"<th>t at strain {e} [s]</th>" for e in strains) + "".join(f"<th>t at porosity {p} [s]</th>" for p in porosities)
    rows = []
    for r in runs:
        times = [r["time_at_strain"][e] for e in strains] + [r["time_at_porosity"][p] for p in porosities]
        cells = "".join(f"<td>{'n/a' if t is None else f'{t:.4g}'}</td>" for t in times)
        v = r.get("rate_law_validity", {})
        outside = f"{v['contacts_outside_at_start']} / {v['contacts_outside_at_end']} of {r['contacts_at_end']}" \
            if "contacts_outside_at_start" in v else "-"
        rows.append(f"<tr><td>{html.escape(r['law'])}</td><td>{r['film_retardation']:g}</td>{cells}<td>{outside}</td></tr>")
    return (f"<h2>What the calibration changes for the aggregate</h2><p>3-D creep of one prepared pack ({c['spheres']} spheres, "
            f"seed {c['seed']}) at {c['temperature']:g} K and {c['confining_pressure'] / 1e6:g} MPa with each law. Contacts "
            f"outside: those whose a or mean stress lie outside the calibrated ranges, at the start / the end.</p>"
            f"<table><tr><th>law</th><th>f_r</th>{head}<th>contacts outside</th></tr>{''.join(rows)}</table>")


def main(report_dir):
    summary = json.load(open(os.path.join(report_dir, "summary.json")))
    laws = law_keys(summary)
    with h5py.File(os.path.join(report_dir, "report.h5"), "r") as f:
        figures(f, report_dir, laws)
    levels = summary["convergence_fractions_of_R"]
    validation = ""
    if "validation" in summary:
        validation = (f"<h2>Summary over the held-out validation cases (never fitted)</h2>"
                      f"{summary_table(summary['validation'], laws)}{per_level_table(summary['validation'], laws, levels)}"
                      f"<h2>Held-out validation cases</h2>{case_table(summary['validation_cases'], levels, laws)}")
    described = "".join(f"<li>{html.escape(law['key'])}: {html.escape(law['rate_law'])}; flat geometry: "
                        f"{html.escape(law['flat_geometry'])}</li>" for law in summary.get("laws", []))
    page = f"""<!DOCTYPE html><html><head><meta charset="utf-8"><title>Eq. 7 error report</title>
<style>body{{font-family:sans-serif;max-width:1200px;margin:auto}}table{{border-collapse:collapse}}
td,th{{border:1px solid #aaa;padding:3px 8px;font-size:13px}}</style></head><body>
<h1>Eq. 7 error report</h1>
<p>The aggregate's one-contact model (rate law + Digby + the flat geometry) against the contact FEM, for each law
on the same cases: relative errors, model / FEM - 1 (a positive time error: the model is late). Default law:
{html.escape(summary.get('default_law', ''))}. Calibrated law: {html.escape(summary.get('calibrated_law', ''))}.</p>
<ul>{described}</ul>
<h2>Summary over the fitted matrix</h2>{summary_table(summary['matrix'], laws)}{per_level_table(summary['matrix'], laws, levels)}
<h2>Fitted cases: time to reach each level of total centre convergence</h2>{case_table(summary['cases'], levels, laws)}
{validation}
{aggregate_table(summary['aggregate_check']) if 'aggregate_check' in summary else ''}
<h2>Figures</h2>
<img src="time_error_vs_convergence.png" width="100%"><img src="rate_error_vs_a.png" width="100%">
<img src="rate_error_vs_delta_u.png" width="100%">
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
