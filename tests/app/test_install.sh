#!/usr/bin/env bash
# cmake --install into a temporary prefix, move the installed tree elsewhere, and run a tiny
# calibration and its report from there: pscreep must find what it runs (the plotting script)
# relative to itself, with the build and source trees out of its way.
# usage: test_install.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/pscreep-install.XXXXXX")
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
mv "$work/prefix" "$work/moved"  # the tree no longer sits where it was installed
pscreep=$work/moved/bin/pscreep
test -x "$work/moved/share/pscreep/plot_eq7_report.py"
cd "$work"
# Two tiny FEM cases (fast and slow film), a short evolution, a coarse mesh.
"$pscreep" calibrate "$work/moved/share/pscreep/examples/calibration_quartz.prm" \
  --set "Calibration/Contact families=grain-grain" --set "Calibration/Temperatures=873" \
  --set "Calibration/Samples per case=8" --set "Time stepping/Stop Delta u=0.002" \
  --set "Report/Convergence levels=0.001, 0.002" --set "Mesh/Elements per contact radius=12" \
  --set "Calibration/Design=full factorial" --set "Calibration/Grain radii=40e-6" --set "Calibration/Forces=0.5" \
  --set "Calibration/Initial flat fractions=0" --set "Calibration/Film retardations=1, 1e-3" --set "Report/Compared laws=" \
  --output cal 2> calibrate.log || { cat calibrate.log; exit 1; }
test -f cal/calibrated_law.json
"$pscreep" report cal --output rep 2> report.log || { cat report.log; exit 1; }
for f in report.md summary.json report.html rate_error_vs_a.png rate_error_vs_delta_u.png time_error_vs_convergence.png; do
  test -s "rep/$f" || { echo "missing rep/$f"; cat report.log; exit 1; }
done
if grep -q warning report.log; then cat report.log; exit 1; fi
# A run directory whose name holds a quote: the plotting script is started through the shell.
"$pscreep" report cal --output "rep'quoted" 2> report_quoted.log || { cat report_quoted.log; exit 1; }
test -s "rep'quoted/report.html" || { echo "no report.html for a directory name with a quote"; cat report_quoted.log; exit 1; }
echo "installed pscreep ran calibrate and report from $work/moved"
