#!/usr/bin/env bash
# Set-up and the main job: installs the Debian packages, builds pscreep, and runs a miniature of
# the whole workflow (a few minutes on 2 cores after the build):
#   1. calibrate: the form and geometry of the shipped law (eq. 7 with the stress shape and the
#      nonlinear film, on the effective flat) against the contact FEM on a small matrix (4
#      evolutions to Delta u = 0.02 R: 2 forces, 2 film retardations), and its error report;
#   2. study: prepare the default 240-sphere pack, creep it (3-D) and 10-grain chains at two
#      temperatures and two pressures with the shipped calibrated quartz law
#      (examples/calibrated/quartz_extended.json: eq. 7 with the stress shape and the nonlinear
#      film on the effective flat, fitted by examples/calibration_quartz.prm), kept inside that
#      law's calibrated range; then the constitutive analysis (n, H, xi).
# The small calibration of step 1 shows the calibration and its report; it covers too little
# (one radius, one temperature, Delta u <= 0.02 R) to drive the creep runs, which is why step 2
# uses the shipped law.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
bash scripts/build.sh pscreep
P=./build/bin/pscreep
out=output-quickstart
law=examples/calibrated/quartz_extended.json
echo "== 1. pscreep calibrate (small matrix) and the eq. 7 error report"
$P calibrate examples/calibration_quartz.prm --output $out/calibration --overwrite \
   --set "Calibration/Contact families=grain-grain" --set "Calibration/Temperatures=873" \
   --set "Time stepping/Stop Delta u=0.02" --set "Report/Convergence levels=0.005, 0.01, 0.02" \
   --set "Calibration/Design=full factorial" --set "Calibration/Grain radii=40e-6" --set "Calibration/Forces=0.2, 0.5" \
   --set "Calibration/Initial flat fractions=0" --set "Calibration/Film retardations=1, 1e-3" --set "Report/Compared laws=" \
   --set "Calibration/Rate law=eq7 stress shape nonlinear film" --set "Flat geometry/Model=effective flat" \
   --set "Flat geometry/Prepared flat share=0.5"
$P report $out/calibration --output $out/report --overwrite
echo "== 2. pscreep study with the shipped calibrated law ($law)"
$P study examples/study_quickstart.prm --output $out/study --overwrite --set "Rate law/Model=eq7 stress shape nonlinear film" \
   --set "Rate law/Coefficients file=$law" --set "Rate law/Validity check=refuse"
/usr/bin/env python3 - "$out" "$law" <<'PY'
import json, os, sys
out, law_file = sys.argv[1], sys.argv[2]
law = json.load(open(f"{out}/calibration/calibrated_law.json"))
c, e = law["coefficients"], law["standard_errors"]
print(f"small calibration (the shipped law's form and geometry): alpha = {c['alpha']:.4g} +- {e['alpha']:.2g}, "
      f"beta = {c['beta']:.4g} +- {e['beta']:.2g}, Hertz shape factor = {c['hertz_shape_factor']:.4g}")
rep = json.load(open(f"{out}/report/summary.json"))
errs = [abs(x) for case in rep["cases"] for x in case["eq7_calibrated"]["time_error"] if x is not None]
print(f"  its time errors on its {len(rep['cases'])} cases: at most {max(errs):.1%} (report: {out}/report/report.html)")
shipped = json.load(open(law_file))["coefficients"]
print(f"shipped law ({law_file}): alpha = {shipped['alpha']:.4g}, beta = {shipped['beta']:.4g}, "
      f"Hertz shape factor = {shipped['hertz_shape_factor']:.4g}")
for run in sorted(os.listdir(f"{out}/study")):
    summary = f"{out}/study/{run}/summary.json"
    if run in ("pack", "analyze") or not os.path.isfile(summary):
        continue
    s = json.load(open(summary))
    times = ", ".join(f"{float(k):.0%}: {v:.3g} s" for k, v in sorted(s.get("time_at_strain", {}).items()) if v is not None)
    v = s.get("rate_law_validity", {})
    if "contacts_outside_at_start" in v:  # 3-D: contacts at the start / the end of the creep
        outside = f"; contacts outside the law's a/stress ranges at start/end: {v['contacts_outside_at_start']}/{v['contacts_outside_at_end']}"
    elif "recorded_contact_states_outside" in v:  # chains: recorded contact states
        outside = f"; recorded contact states outside the law's a/stress ranges: {v['recorded_contact_states_outside']}"
    else:
        outside = ""
    print(f"{run}: time to strain {times}{outside}")
analysis = json.load(open(f"{out}/study/analyze/analysis.json"))
c = analysis.get("paper_comparison", {})
def pm(x, u):
    return "n/a" if x is None else f"{x:.3g}" + (f" +- {u:.2g}" if u is not None else "")
print("against the paper (Table 2 in its convention; this small study stops at 5 % strain, so its values do not "
      "compare: examples/study_paper.prm does, docs/study.md):")
for e in c.get("table2", []):
    if e["ours"] is not None:
        print(f"  {e['quantity']} {e['geometry']} f_r={e['film_retardation']:g}: paper {pm(e['paper'], e['paper_uncertainty'])}, "
              f"ours {pm(e['ours'], e['our_uncertainty'])}")
for e in c.get("time_to_14_percent_ratios", []):
    if e["ours"] is not None:
        print(f"  t(14 %) {e['ratio']}: paper {e['paper']:.3g}, ours {e['ours']:.3g}")
print(f"eq. 7 error report: {out}/report/report.html")
print(f"study analysis (Table 2, n, H, xi, figures): {out}/study/analyze/analysis.html")
PY
