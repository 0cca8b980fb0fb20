#!/usr/bin/env bash
# Set-up and the main job: installs the Debian packages, builds, and runs the default example.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
bash scripts/build.sh
echo "== pscreep chain examples/chain_oedometric.prm"
./build/bin/pscreep chain examples/chain_oedometric.prm --output output-chain_oedometric
echo "== results: output-chain_oedometric/{summary.json,results.h5,parameters.prm}"
python3 - <<'PY'
import json
s = json.load(open("output-chain_oedometric/summary.json"))
print("time to strain [s]:", {k: round(v) if v else v for k, v in s["time_at_strain"].items()})
PY
