#!/usr/bin/env python3
"""Figures and the HTML page of `pscreep analyze` (in the spirit of the paper's Figures 3-11).

usage: plot_analysis.py <analysis directory>   (the directory holding analysis.json)

Reads analysis.json and curves/*.csv (written by pscreep analyze) and writes PNG figures and
analysis.html next to them. Needs python3 with numpy and matplotlib
(scripts/install_dependencies.sh installs them).
"""
import csv
import html
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_curve(path):
    """Columns of a curves/<run>.csv by the name before the unit bracket; empty cells None."""
    with open(path) as f:
        rows = list(csv.reader(f))
    names = [h.split(" [")[0] for h in rows[0]]
    cols = {n: [] for n in names}
    for row in rows[1:]:
        for n, v in zip(names, row):
            cols[n].append(float(v) if v else None)
    return cols


def pairs(x, y):
    """(x, y) where both are defined and positive-safe for log axes handled by the caller."""
    xy = [(a, b) for a, b in zip(x, y) if a is not None and b is not None]
    return [a for a, _ in xy], [b for _, b in xy]


def label(run):
    c = run["conditions"]
    return "%s %g K %g MPa f_r=%g r=%g um" % (c["geometry"], c["temperature_K"], c["pressure_Pa"] / 1e6,
                                              c["film_retardation"], c["mean_radius_m"] * 1e6)


def family_label(f):
    fixed = f["fixed"]
    parts = ["%g K" % fixed["temperature_K"] if "temperature_K" in fixed else "",
             "%g MPa" % (fixed["pressure_Pa"] / 1e6) if "pressure_Pa" in fixed else "",
             "r=%g um" % (fixed["mean_radius_m"] * 1e6) if "mean_radius_m" in fixed else ""]
    return "%s f_r=%g %s" % (f["geometry"], f["film_retardation"], " ".join(p for p in parts if p))


def legend(ax, **kw):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(**kw)


def paper(ax, text):
    """The paper's reported value or trend (docs/physics.md cites the paper), written on a panel."""
    title = ax.get_title()
    ax.set_title((title + "\n" if title else "") + "paper: " + text.replace("\n", " "), fontsize=6, color="0.2")


def no_data(ax, why):
    """A panel without data says why, instead of showing empty axes."""
    ax.text(0.5, 0.5, "no data: " + why, transform=ax.transAxes, ha="center", va="center", fontsize=8,
            color="0.4", wrap=True)
    ax.set_xticks([]); ax.set_yticks([])


def reference_runs(analysis):
    """The runs at 873 K, 80 MPa, 40 um by (geometry, f_r), as pscreep analyze chose them."""
    runs = {r["name"]: r for r in analysis["runs"]}
    return {(e["geometry"], e["film_retardation"]): runs[e["run"]]
            for e in analysis.get("paper_comparison", {}).get("reference_runs", []) if e["run"] in runs}


def figure(name, directory, figures, title):
    path = os.path.join(directory, name)
    plt.suptitle(title, fontsize=9)
    plt.tight_layout()
    plt.savefig(path, dpi=110)
    plt.close()
    figures.append((name, title))


def curve_figures(analysis, curves, directory, figures):
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for run in analysis["runs"]:
        c = curves[run["name"]]
        t, e = pairs(c["time"], c["strain"])
        ax[0].plot(t, [100 * v for v in e], lw=1, label=label(run))
        t, e = pairs(c["time"], c["strain_smoothed"])
        ax[1].loglog(t, e, lw=1)
    ax[0].set_xlabel("t (s)"); ax[0].set_ylabel("strain (%)")
    ax[1].set_xlabel("t (s)"); ax[1].set_ylabel("strain")
    legend(ax[0], fontsize=5)
    paper(ax[1], "two power laws: early eps ~ t, late xi < 1\n(0.3 in 3-D to 0.6 in 1-D oedometric)")
    figure("strain_time.png", directory, figures, "Strain against time (linear, log-log)")

    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    for run in analysis["runs"]:
        c = curves[run["name"]]
        t, r = pairs(c["time"], c["strain_rate"])
        ax[0].loglog(t, r, lw=1, label=label(run))
        p, r2 = pairs(c["porosity"], c["strain_rate"])
        if p:
            ax[1].semilogy(p, r2, lw=1)
        ax[2].plot(t, [1 / v for v in r], lw=1)
    ax[0].set_xlabel("t (s)"); ax[0].set_ylabel("d eps/dt (1/s)")
    ax[1].set_xlabel("porosity"); ax[1].set_ylabel("d eps/dt (1/s)"); ax[1].invert_xaxis()
    ax[2].set_xlabel("t (s)"); ax[2].set_ylabel("1/(d eps/dt) (s)")
    legend(ax[0], fontsize=5)
    paper(ax[0], "late rate ~ t^-alpha, alpha about 0.6-0.7")
    paper(ax[1], "eq. 9 (ln rate linear in phi) not supported")
    paper(ax[2], "eq. 11 (1/rate linear in t) not supported")
    if not any(pairs(curves[r["name"]]["porosity"], curves[r["name"]]["strain_rate"])[0] for r in analysis["runs"]):
        no_data(ax[1], "no run records its porosity (chains only)")
    figure("rate.png", directory, figures, "Strain rate against t; against phi (eq. 9: a line); 1/rate against t (eq. 11: a line)")


WHY_NO_FAMILY = {"n": "no two runs differ only in the pressure", "H": "no two runs differ only in the temperature",
                 "m": "no two runs differ only in the grain radius"}
PAPER_TREND = {"n": "n about 0.3 below 1 % strain, about 1 near 15 %",
               "H": "H 43.3 kJ/mol at f_r = 1; 41.5 to 31 kJ/mol at f_r = 0.001",
               "m": "m about 1 at f_r = 1; 1.3 to about 3 at f_r = 0.001"}


def family_figures(analysis, directory, figures):
    runs = {r["name"]: r for r in analysis["runs"]}
    families = analysis["apparent_parameters"]
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    axes = {"n": ax[0], "H": ax[1], "m": ax[2]}
    for f in families:
        q = f["quantity"]
        for level_index, level in enumerate(analysis["strain_levels"]):
            xs, ys = [], []
            for name in f["runs"]:
                rec = runs[name]["at_strain_levels"][level_index]
                if rec["rate_per_s"] is None:
                    continue
                c = runs[name]["conditions"]
                xs.append({"n": c["pressure_Pa"] / 1e6, "H": 1e3 / c["temperature_K"],
                           "m": 2e6 * c["mean_radius_m"]}[q])
                ys.append(rec["rate_per_s"])
            if xs:
                order = sorted(range(len(xs)), key=lambda i: xs[i])
                axes[q].plot([xs[i] for i in order], [ys[i] for i in order], "o-", ms=3,
                             label="%s, %g %%" % (family_label(f), 100 * level))
    for q, a in axes.items():
        if not any(f["quantity"] == q for f in families):
            no_data(a, WHY_NO_FAMILY[q])
            continue
        a.set_yscale("log")
        if q != "H":
            a.set_xscale("log")
        legend(a, fontsize=4)
    ax[0].set_xlabel("p (MPa)"); ax[1].set_xlabel("1000/T (1/K)"); ax[2].set_xlabel("d (um)")
    ax[0].set_ylabel("d eps/dt (1/s)")
    figure("rate_conditions.png", directory, figures, "Rate at the strain levels against p, 1/T and d")

    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    axes = {"n": ax[0], "H": ax[1], "m": ax[2]}
    for f in families:
        pts = [(v["strain"] * 100, v["value"], v.get("uncertainty") or 0.) for v in f["values"] if v["available"]]
        if pts:
            axes[f["quantity"]].errorbar([p[0] for p in pts], [p[1] for p in pts], yerr=[p[2] for p in pts],
                                         marker="o", ms=3, capsize=2,
                                         label=family_label(f))
    for q, a in axes.items():
        a.set_xlabel("strain (%)"); legend(a, fontsize=6)
        paper(a, PAPER_TREND[q])
        if not any(f["quantity"] == q for f in families):
            no_data(a, WHY_NO_FAMILY[q])
    ax[0].set_ylabel("n"); ax[1].set_ylabel("H (kJ/mol)"); ax[2].set_ylabel("m")
    figure("n_H_m.png", directory, figures, "Apparent n, H and m against strain (Figs. 9-11 of the paper)")


def geometry_figure(analysis, curves, directory, figures):
    """Fig. 4 of the paper: 3-D against 1-D at 873 K, 80 MPa, 40 um, both film retardations."""
    ref = reference_runs(analysis)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for k, fr in enumerate((1.0, 0.001)):
        drawn = False
        for g in ("3d", "1d_isostatic", "1d_oedometric"):
            run = ref.get((g, fr))
            if run is None:
                continue
            t, e = pairs(curves[run["name"]]["time"], curves[run["name"]]["strain_smoothed"])
            ax[k].loglog(t, e, lw=1, label=g)
            drawn = True
        ax[k].set_title("f_r = %g" % fr, fontsize=8)
        ax[k].set_xlabel("t (s)"); ax[k].set_ylabel("strain")
        if drawn:
            legend(ax[k], fontsize=6)
            paper(ax[k], "1-D slightly faster: t(14 %%) 3-D / 1-D iso %s" % ("1.14" if fr == 1.0 else "1.19"))
        else:
            no_data(ax[k], "no run at 873 K, 80 MPa, 40 um with f_r = %g" % fr)
    figure("geometry.png", directory, figures, "3-D against 1-D at 873 K, 80 MPa, 40 um (Fig. 4 of the paper)")


def grain_size_figure(analysis, curves, directory, figures):
    """Fig. 5 of the paper: the grain-radius family at 873 K, 80 MPa."""
    fams = [f for f in analysis["apparent_parameters"] if f["quantity"] == "m"]
    fig, ax = plt.subplots(1, 1, figsize=(6, 4))
    runs = {r["name"]: r for r in analysis["runs"]}
    for f in fams:
        for name in sorted(f["runs"], key=lambda n: runs[n]["conditions"]["mean_radius_m"]):
            t, e = pairs(curves[name]["time"], curves[name]["strain_smoothed"])
            ax.loglog(t, e, lw=1, label="%s f_r=%g r=%.3g um" % (f["geometry"], f["film_retardation"],
                                                                 runs[name]["conditions"]["mean_radius_m"] * 1e6))
    ax.set_xlabel("t (s)"); ax.set_ylabel("strain")
    if fams:
        legend(ax, fontsize=5)
        paper(ax, "larger grains creep more slowly; the early-late transition\ncomes later; alpha unchanged")
    else:
        no_data(ax, WHY_NO_FAMILY["m"])
    figure("grain_size.png", directory, figures, "Grain-size scaling (Fig. 5 of the paper)")


def microstructure_figures(analysis, curves, directory, figures):
    with_micro = [r for r in analysis["runs"] if "z_c" in curves[r["name"]]]
    if not with_micro:
        return
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    for run in with_micro:
        c = curves[run["name"]]
        ax[0].plot(*pairs(c["porosity"], c["z_c"]), lw=1, label=label(run))
        e = [None if v is None else 100 * v for v in c["strain"]]
        ax[1].plot(*pairs(e, c["N_over_N0"]), lw=1)
        ax[1].plot(*pairs(e, c["sigma_N_over_N0"]), lw=1, ls="--")
        ax[2].plot(*pairs(e, c["a_over_r"]), lw=1)
    ax[0].set_xlabel("porosity"); ax[0].set_ylabel("z_c (without rattlers)"); ax[0].invert_xaxis()
    ax[1].set_xlabel("strain (%)"); ax[1].set_ylabel("N/N_0 (solid), sigma_N/N_0 (dashed)")
    ax[2].set_xlabel("strain (%)"); ax[2].set_ylabel("mean a/r (grain-grain)")
    legend(ax[0], fontsize=5)
    paper(ax[0], "one z_c(phi) relation for every T, p_c, f_r and pack")
    paper(ax[1], "mean contact force falls by 50 %;\nits standard deviation falls strongly")
    figure("microstructure.png", directory, figures, "Coordination against porosity; force statistics and contact size against strain")


def cell(x, u=None, digits=4):
    if x is None:
        return "n/a"
    s = "%.*g" % (digits, x)
    return s + (" &plusmn; %.2g" % u if u is not None else "")


def table2_rows(table):
    return "".join(
        "<tr><td>%s</td><td>%g</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>"
        % (t["geometry"], t["film_retardation"], cell(t["xi_late"], t["xi_late_uncertainty"], 3),
           cell(t["H0_kJ_per_mol"], t["H0_uncertainty_kJ_per_mol"]), cell(t["H_inf_kJ_per_mol"], t["H_inf_uncertainty_kJ_per_mol"]),
           cell(t["n0"], t["n0_uncertainty"], 3), cell(t["n_inf"], t["n_inf_uncertainty"], 3),
           html.escape("; ".join(t["notes"])))
        for t in table)


TABLE2_HEAD = ("<tr><th>geometry</th><th>f_r</th><th>xi late</th><th>H_0 (kJ/mol)</th><th>H_inf (kJ/mol)</th>"
               "<th>n_0</th><th>n_inf</th><th>notes</th></tr>")


def comparison_html(c):
    """The paper's Table 2, time ratios and Table 1 beside ours (analysis.json paper_comparison)."""
    if not c:
        return ""
    def row(e, first, digits=3, u="paper_uncertainty", ou="our_uncertainty"):
        within = e.get("within_uncertainty")
        mark = "" if within is None else (" (within)" if within else " (outside)")
        return "<tr>%s<td>%s</td><td>%s</td><td>%s%s</td></tr>" % (
            first, cell(e["paper"], e.get(u), digits), cell(e["ours"], e.get(ou), digits),
            cell(e["difference"], None, 2), mark)
    t2 = "".join(row(e, "<td>%s</td><td>%s</td><td>%g</td>" % (e["quantity"], e["geometry"], e["film_retardation"]))
                 for e in c["table2"])
    tr = "".join(row(e, "<td>%s</td>" % html.escape(e["ratio"])) +
                 ("<tr><td colspan=4><i>%s</i></td></tr>" % html.escape(e["note"]) if "note" in e else "")
                 for e in c["time_to_14_percent_ratios"])
    t1 = "".join(row(e, "<td>%s (%s)</td><td>%g</td>" % (e["quantity"], e["unit"], e["pressure_Pa"] / 1e6), 4,
                     "paper_std", "our_std") for e in c["table1"])
    out = ("<h2>Against the paper</h2><p>%s</p><h3>Table 2 (paper's convention: table2_paper)</h3>"
           "<table><tr><th>quantity</th><th>geometry</th><th>f_r</th><th>paper</th><th>ours</th><th>difference</th></tr>"
           "%s</table><h3>Times to 14 %% strain at 873 K, 80 MPa, R = 40 um, as ratios</h3>"
           "<table><tr><th>ratio</th><th>paper</th><th>ours</th><th>difference</th></tr>%s</table>"
           % (html.escape(c["source"]), t2, tr))
    if t1:
        out += ("<h3>Table 1 (dry compaction; &plusmn; standard deviation over the contacts)</h3>"
                "<table><tr><th>quantity</th><th>p_c (MPa)</th><th>paper</th><th>ours</th><th>difference</th></tr>"
                "%s</table>" % t1)
    return out + "<p>%s</p>" % html.escape(" ".join(c.get("notes", [])))


def write_html(analysis, directory, figures):
    rows = table2_rows(analysis["table2"])
    paper_rows = table2_rows(analysis.get("table2_paper", []))
    st = analysis["settings"]
    if st.get("late_window") == "after crossover":
        late = "from %g times the early-late crossover time to the end of each run" % st.get("crossover_factor", 3)
    else:
        late = "over the last %g decade(s) of each run" % st["late_window_decades"]
    classic = "".join(
        "<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>"
        % (html.escape(r["name"]),
           cell(r["classic_law"]["log_rate_vs_porosity"].get("slope")),
           cell(r["classic_law"]["log_rate_vs_porosity"].get("r_squared"), None, 5),
           cell(r["classic_law"]["inverse_rate_vs_time"].get("r_squared"), None, 5))
        for r in analysis["runs"])
    imgs = "".join('<h3>%s</h3><img src="%s" style="max-width:100%%">' % (html.escape(t), n) for n, t in figures)
    skipped = "".join("<li>%s: %s</li>" % (html.escape(s["run"]), html.escape(s["reason"])) for s in analysis["skipped_runs"])
    damaged = "".join("<li>%s: %s</li>" % (html.escape(s["run"]), html.escape(s["reason"]))
                      for s in analysis.get("damaged_runs", []))
    if damaged:
        damaged = ('<div style="border:2px solid #c00;padding:4px 12px"><h2>Damaged runs, left out (--skip-damaged)</h2>'
                   "<ul>%s</ul><p>Every table and figure below is without them.</p></div>" % damaged)
    page = """<!DOCTYPE html><html><head><meta charset="utf-8"><title>pscreep analyze</title>
<style>body{font-family:sans-serif;max-width:1200px;margin:auto} td,th{border:1px solid #999;padding:2px 6px}
table{border-collapse:collapse}</style></head><body>
<h1>Constitutive analysis (%d runs)</h1>
%s
<h2>Table 2: fixed-strain sensitivities (table2)</h2><table>%s%s</table>
<p>H and n from the strain rates at fixed strain: H_0, n_0 at the smallest strain level where available, H_inf,
n_inf at the largest (analysis.json, keys *_strain); xi late %s.</p>
<h2>Table 2 in the paper's convention (table2_paper)</h2><table>%s%s</table>
<p>H_0, n_0 at the fixed strain %g (the early regime); H_inf, n_inf from the prefactor A of the late power law
eps = A t^xi (one xi per family, %s): about xi times the fixed-strain values.</p>
%s
<h2>Classic law (eq. 9: ln rate linear in phi; eq. 11: 1/rate linear in t)</h2>
<table><tr><th>run</th><th>q</th><th>R^2 eq. 9</th><th>R^2 1/rate vs t</th></tr>%s</table>
%s<h2>Figures</h2>%s</body></html>
""" % (len(analysis["runs"]), damaged, TABLE2_HEAD, rows, late, TABLE2_HEAD, paper_rows,
       analysis["settings"].get("paper_early_strain", float("nan")), late,
       comparison_html(analysis.get("paper_comparison")), classic, ("<h2>Skipped runs</h2><ul>%s</ul>" % skipped) if skipped else "", imgs)
    with open(os.path.join(directory, "analysis.html.tmp"), "w") as f:
        f.write(page)
    os.replace(os.path.join(directory, "analysis.html.tmp"), os.path.join(directory, "analysis.html"))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    directory = sys.argv[1]
    with open(os.path.join(directory, "analysis.json")) as f:
        analysis = json.load(f)
    curves = {}
    for run in analysis["runs"]:
        name = run["name"].replace("/", "_").replace("\\", "_") + ".csv"
        curves[run["name"]] = read_curve(os.path.join(directory, "curves", name))
    figures = []
    curve_figures(analysis, curves, directory, figures)
    geometry_figure(analysis, curves, directory, figures)
    grain_size_figure(analysis, curves, directory, figures)
    family_figures(analysis, directory, figures)
    microstructure_figures(analysis, curves, directory, figures)
    write_html(analysis, directory, figures)
    print("plot_analysis.py: %d figures and analysis.html in %s" % (len(figures), directory))


if __name__ == "__main__":
    main()
