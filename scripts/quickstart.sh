#!/usr/bin/env bash
# Set-up and the main job: installs the Debian packages, builds, and runs the workflow end to
# end on a small default (a few minutes on 2 cores):
#   1. calibration of eq. 7 against the contact FEM (4 evolutions to Delta u = 0.02 R),
#   2. a 1-D chain creep run with the calibrated law,
#   3. the eq. 7 error report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
bash scripts/build.sh
P=./build/bin/pscreep
echo "== 1. pscreep calibrate (small matrix)"
$P calibrate examples/calibration_quartz.prm --output output-quickstart/calibration \
   --set "Calibration/Contact families=grain-grain" --set "Calibration/Temperatures=873" \
   --set "Time stepping/Stop Delta u=0.02" --set "Report/Convergence levels=0.005, 0.01, 0.02"
echo "== 2. pscreep chain with the calibrated law"
$P chain examples/chain_oedometric.prm --output output-quickstart/chain_calibrated \
   --set "Rate law/Coefficients file=output-quickstart/calibration/calibrated_law.json"
$P chain examples/chain_oedometric.prm --output output-quickstart/chain_default
echo "== 3. the eq. 7 error report"
$P report output-quickstart/calibration --output output-quickstart/report
/usr/bin/env python3 - <<'PY'
import json
law = json.load(open("output-quickstart/calibration/calibrated_law.json"))
c, e = law["coefficients"], law["standard_errors"]
print(f"calibrated eq. 7: alpha = {c['alpha']:.4g} +- {e['alpha']:.2g}, beta = {c['beta']:.4g} +- {e['beta']:.2g}")
for name in ("chain_default", "chain_calibrated"):
    s = json.load(open(f"output-quickstart/{name}/summary.json"))
    print(f"{name}: time to 14% strain = {s['time_at_strain']['0.14']:.4g} s")
print("eq. 7 error report: output-quickstart/report/report.html (tables also in report.md)")
PY
