"""The comparison table of scripts/yade_compare.sh (markdown on stdout).

    python3 scripts/yade_compare_report.py OUT_DIR N [N ...]

Reads OUT_DIR/n<N>/{yade.json, yade.time, pscreep.time, pscreep.log, pscreep_out/summary.json};
a run that timed out is reported with the stages it finished (from its partial output).
"""
import json
import os
import re
import sys

PRESSURES = (40e6, 80e6, 120e6)


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def read_time(path):
    """(exit status, wall s, cpu s) of timed_run in yade_compare.sh."""
    try:
        status, wall, user, system = open(path).read().split()
        return int(status), float(wall), float(user) + float(system)
    except (OSError, ValueError):
        return None, None, None


def pscreep_stages(n_dir):
    """Preparation path and compaction records of pscreep: summary.json, else the log lines."""
    summary = read_json(os.path.join(n_dir, "pscreep_out", "summary.json"))
    if summary:
        return summary["preparation"]["path"], summary["dry_compaction"], summary
    path, table = [], []
    try:
        log = open(os.path.join(n_dir, "pscreep.log")).read()
    except OSError:
        return path, table, None
    for m in re.finditer(r"preparation (\w+(?: \d+)?): p = (\S+) Pa, porosity (\S+), (\d+) contacts", log):
        path.append({"stage": m.group(1), "pressure": float(m.group(2)), "porosity": float(m.group(3)),
                     "contacts": int(m.group(4))})
    for m in re.finditer(r"dry compaction p_c = (\S+) Pa: porosity (\S+), Z = (\S+),", log):
        table.append({"target_pressure": float(m.group(1)), "porosity": float(m.group(2)),
                      "coordination": float(m.group(3))})
    return path, table, None


def last_yade_step(n_dir):
    """Time steps done by a Yade run that was stopped: its last progress line."""
    try:
        steps = re.findall(r"^  step (\d+)", open(os.path.join(n_dir, "yade.log")).read(), re.M)
    except OSError:
        return None
    return int(steps[-1]) if steps else None


def fmt(x, spec):
    return "-" if x is None else format(x, spec)


def status_text(status, wall, stages_done, stages_total, limit_hint):
    if status is None:
        return "not run"
    if status == 0:
        return "completed"
    if status == 124:
        return "timed out after %.0f s (%d of %d stages done)" % (wall, stages_done, stages_total)
    return "failed (exit status %d)" % status


def report(out, n):
    d = os.path.join(out, "n%s" % n)
    yade = read_json(os.path.join(d, "yade.json")) or {"stages": [], "settings": {}}
    y_status, y_wall, y_cpu = read_time(os.path.join(d, "yade.time"))
    p_status, p_wall, p_cpu = read_time(os.path.join(d, "pscreep.time"))
    p_path, p_table, p_summary = pscreep_stages(d)
    y_stages = yade["stages"]
    y_steps = yade.get("steps") if yade.get("complete") else last_yade_step(d)
    total = 1 + 2 * 12 + len(PRESSURES)
    print("## n = %s spheres\n" % n)
    print("| | pscreep | Yade | Yade / pscreep |")
    print("|---|---|---|---|")
    ratio = lambda a, b: "-" if a is None or b in (None, 0) else "%.2f" % (a / b)
    print("| process wall time (s) | %s | %s | %s |" % (fmt(p_wall, ".1f"), fmt(y_wall, ".1f"), ratio(y_wall, p_wall)))
    print("| process CPU time, user + sys (s) | %s | %s | %s |" % (fmt(p_cpu, ".1f"), fmt(y_cpu, ".1f"), ratio(y_cpu, p_cpu)))
    p_solver = (p_summary["seconds"]["preparation"] + p_summary["seconds"]["compaction"]) if p_summary else None
    y_solver = yade["seconds"]["wall"] if yade.get("complete") else None
    print("| solver wall time, without start-up (s) | %s | %s | %s |"
          % (fmt(p_solver, ".1f"), fmt(y_solver, ".1f"), ratio(y_solver, p_solver)))
    print("| status | %s | %s | |" % (status_text(p_status, p_wall, len(p_path) + len(p_table), total + 1, None),
                                      status_text(y_status, y_wall, len(y_stages), total, None)))
    print("| work | %s Newton iterations | %s time steps | |" % (
        (p_summary["preparation"]["equilibrium_iterations"] + p_summary["equilibrium_iterations_compaction"])
        if p_summary else "-", y_steps if y_steps is not None else "-"))
    print()
    print("Dry compaction (pscreep: `Compaction/Pressures` after the flats are assigned; Yade: Hertz loading after the same two cycles)\n")
    print("| p_c (MPa) | porosity pscreep | porosity Yade | Yade - pscreep | Z pscreep | Z Yade | Z w/o rattlers pscreep | Z w/o rattlers Yade |")
    print("|---|---|---|---|---|---|---|---|")
    y_comp = [s for s in y_stages if s["stage"] == "compaction"]
    for p in PRESSURES:
        ps = next((r for r in p_table if abs(r["target_pressure"] - p) < 1.), None)
        ys = next((s for s in y_comp if abs(s["target_pressure"] - p) < 1.), None)
        g = lambda r, k: None if r is None else r.get(k)
        diff = None if ps is None or ys is None else ys["porosity"] - ps["porosity"]
        print("| %.0f | %s | %s | %s | %s | %s | %s | %s |" % (
            p / 1e6, fmt(g(ps, "porosity"), ".4f"), fmt(g(ys, "porosity"), ".4f"), fmt(diff, "+.4f"),
            fmt(g(ps, "coordination"), ".3f"), fmt(g(ys, "coordination"), ".3f"),
            fmt(g(ps, "coordination_without_rattlers"), ".3f"), fmt(g(ys, "coordination_without_rattlers"), ".3f")))
    print()
    print("Preparation path, Hertz contacts in both codes (same stages and pressures)\n")
    print("| stage | p (MPa) | porosity pscreep | porosity Yade | contacts pscreep | contacts Yade |")
    print("|---|---|---|---|---|---|")
    y_prep = [s for s in y_stages if s["stage"] != "compaction"]
    for k in range(max(len(p_path), len(y_prep))):
        ps = p_path[k] if k < len(p_path) else None
        ys = y_prep[k] if k < len(y_prep) else None
        label = (ps or ys)["stage"]
        p = (ys["target_pressure"] if ys else ps["pressure"]) / 1e6
        print("| %s | %.2f | %s | %s | %s | %s |" % (
            label, p, fmt(ps and ps["porosity"], ".4f"), fmt(ys and ys["porosity"], ".4f"),
            ps["contacts"] if ps else "-", ys["contacts"] if ys else "-"))
    print()
    s = yade.get("settings", {})
    if s:
        print("Yade settings: damping %s, density scaling %s (GlobalStiffnessTimeStepper, time step %.3g s = %s x PWaveTimeStep %.3g s), "
              "unbalancedForce < %g and every wall stress within %g of the target at each stage, wall speed <= %s m/s, "
              "%s thread(s); wall Poisson ratio %.4f (rigid-flat Hertz law, checked: relative error %s)\n"
              % (s["damping"], "on" if s["density_scaling"] else "off", s["time_step_start"], s["safety"],
                 s["pwave_time_step"], s["unbalanced"], s["stress_tol"], s["wall_speed"], s["threads"],
                 s["wall_poisson_ratio"], yade.get("contact_law_check_relative_error")))


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: yade_compare_report.py OUT_DIR N [N ...]")
    print("# pscreep vs Yade: dry preparation + compaction (scripts/yade_compare.sh)\n")
    print("Same loose cloud (pscreep_export_cloud), same frictionless Hertz law, same protocol in both codes:\n"
          "jamming at 0.1 MPa, 2 preload cycles 1 -> 120 -> 1 MPa (6 equilibrium steps per branch), then\n"
          "40, 80, 120 MPa. pscreep gives its contacts flats at the end of the cycles (Digby contacts, stress-free\n"
          "pack) before the compaction; Yade has no flats, so its compaction is a third Hertz loading.\n"
          "Times are of one process on one core; see docs/yade_comparison.md for the fairness notes.\n")
    for n in sys.argv[2:]:
        report(sys.argv[1], n)


main()
