#!/usr/bin/env bash
# Side-by-side run of the dry protocol (preparation + dry isostatic compaction) with pscreep and
# with Yade, from the same loose cloud; prints wall/CPU times, their ratio, and porosity and
# coordination at 40/80/120 MPa of both codes. A benchmark, not a test (see docs/yade_comparison.md).
#
#   bash scripts/yade_compare.sh [--pscreep BIN] [--export BIN] [--sizes "240 4000"] [--seed 1]
#                                [--timeout SECONDS] [--out DIR] [--codes "yade pscreep"]
#                                [--yade-option key=value]...
#
# Defaults: the build tree's build/bin/pscreep and build/bin/pscreep_export_cloud
# (cmake --build build --target pscreep pscreep_export_cloud), sizes 240 and 4000, seed 1,
# timeout 1200 s per code and size, output in yade_compare/. Yade (Debian package `yade`) is
# installed with apt-get if `yade` is not on PATH; it is not a dependency of pscreep.
# --codes runs only some of the codes (the report uses whatever outputs are in DIR).
# Every process runs on one core (yade -j 1, OMP_NUM_THREADS=1), one after the other.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
pscreep="$root/build/bin/pscreep"
export_cloud="$root/build/bin/pscreep_export_cloud"
sizes="240 4000"
seed=1
limit=1200
out="yade_compare"
yade_options=()
codes="yade pscreep"

die() { echo "yade_compare.sh: error: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --pscreep) pscreep="$2"; shift 2 ;;
    --export) export_cloud="$2"; shift 2 ;;
    --sizes) sizes="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --timeout) limit="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --yade-option) yade_options+=("$2"); shift 2 ;;
    --codes) codes="$2"; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done
runs() { [[ " $codes " == *" $1 "* ]]; }
runs pscreep || runs yade || die "--codes must name yade and/or pscreep, not '$codes'"
! runs pscreep || [ -x "$pscreep" ] || die "no pscreep executable at '$pscreep' (build it, or pass --pscreep BIN)"
[ -x "$export_cloud" ] || die "no pscreep_export_cloud at '$export_cloud' (build it, or pass --export BIN)"
[[ "$limit" =~ ^[0-9]+$ ]] || die "--timeout must be a whole number of seconds, not '$limit'"

if runs yade && ! command -v yade > /dev/null; then
  echo "yade_compare.sh: installing the Debian package yade (apt-get install -y yade)" >&2
  if [ "$(id -u)" -eq 0 ]; then sudo_cmd=(); else sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y yade > /dev/null
fi

export OMP_NUM_THREADS=1
mean_radius=40e-6
radius_std=2.7e-6
initial_porosity=0.8
mkdir -p "$out"

# Runs "$@" under the time limit; writes "<exit status> <wall s> <user s> <system s>" to $timing.
timed_run() {
  local timing="$1" log="$2"; shift 2
  local TIMEFORMAT='%R %U %S' status
  { time { timeout "$limit" "$@" > "$log" 2>&1 && status=0 || status=$?; }; } 2> "$timing.tmp"
  echo "$status $(cat "$timing.tmp")" > "$timing"
  rm -f "$timing.tmp"
  [ "$status" -eq 0 ] || echo "yade_compare.sh: '$1' ended with status $status (124: time limit); see $log" >&2
}

for n in $sizes; do
  dir="$out/n$n"
  mkdir -p "$dir"
  echo "== n = $n: loose cloud (seed $seed, porosity $initial_porosity)" >&2
  "$export_cloud" "$n" "$seed" "$mean_radius" "$radius_std" "$initial_porosity" "$dir/cloud.csv"

  if runs yade; then
    echo "== n = $n: Yade (log $dir/yade.log, limit $limit s)" >&2
    timed_run "$dir/yade.time" "$dir/yade.log" \
    yade -n -x -j 1 "$root/scripts/yade_dry_compaction.py" "$dir/cloud.csv" "$dir/yade.json" "${yade_options[@]}"
  fi
  runs pscreep || continue

  echo "== n = $n: pscreep (log $dir/pscreep.log, limit $limit s)" >&2
  cat > "$dir/pscreep.prm" << EOF
# Written by scripts/yade_compare.sh: the cloud of pscreep_export_cloud $n $seed $mean_radius $radius_std $initial_porosity
subsection Aggregate
  set Task = prepare
end
subsection Pack
  set Number of spheres = $n
  set Mean radius = $mean_radius
  set Radius standard deviation = $radius_std
  set Seed = $seed
  set Initial porosity = $initial_porosity
end
subsection Preparation
  set Maximum pressure = 120e6
  set Unload pressure = 1e6
  set Number of cycles = 2
  set Pressure increments = 6
end
subsection Compaction
  set Pressures = 0, 40e6, 80e6, 120e6
end
subsection Output
  set Write VTP = false
end
EOF
  rm -rf "$dir/pscreep_out"
  timed_run "$dir/pscreep.time" "$dir/pscreep.log" "$pscreep" aggregate "$dir/pscreep.prm" --output "$dir/pscreep_out"
done

python3 "$root/scripts/yade_compare_report.py" "$out" $sizes | tee "$out/comparison.md"
