#!/usr/bin/env bash
# Performance of the aggregate model against its targets (docs/performance.md), through the
# pscreep command line as a user runs it. Each case is run REPEAT times; the script prints
# per case the CPU time (user + sys), wall time and peak memory of every run (from
# /usr/bin/time), the equilibrium iterations from summary.json, and the ratio of the best CPU
# time to the target. The machine is shared: compare CPU times, and repeat.
#
#   bash scripts/benchmark_aggregate.sh [-r REPEAT] [-t THREADS] [-b BINARY] [-l SOLVER] [CASE ...]
# cases (default: the fast ones, prep240 creep240_fast compact4000):
#   prep240        240 spheres: preparation + dry compaction to 120 MPa (examples/pack_240.prm)   target 0.5 s
#   creep240_fast  240 spheres: 3-D creep to phi = 0.15, 873 K, 80 MPa, f_r = 1, saved pack       target 10 s
#   creep240_slow  the same with f_r = 1e-3                                                        target 20 s
#   compact4000    4000 spheres: loose cloud to dry compaction at 80 MPa                          target 15 s
#   prep10k        1e4 spheres: preparation + compaction to 120 MPa                                target 60 s
#   creep10k       1e4 spheres: 3-D creep to phi = 0.15, 873 K, 80 MPa, f_r = 1, from the prepared
#                  pack PSCREEP_PACK10K (a prepared_pack.h5 of prep10k; prepared first if unset,
#                  ~30 min CPU)                                                                    target 600 s
#   equilibrium1e5 108000 spheres: the 3^3 mirror tiling of a prepared 4000-sphere pack, contracted
#                  affinely by 1e-4, then one stress-controlled equilibrium at its wall pressure  target 60 s
#   equilibrium32k the same with the 2^3 tiling (32000 spheres), for scaling                      no target
#                  (both load PSCREEP_PACK4000, a prepared_pack.h5 of examples/pack_240.prm with
#                  4000 spheres, or prepare it first, ~300 s; -l SOLVER sets 'Equilibrium/Linear solver')
#   scaling        preparation + compaction at n = 240, 1000, 4000, 10000 (and more with -n LIST), then
#                  the scaling table (Markdown) and the fitted exponent of CPU time against n
#                  (scripts/scaling_table.py WORK/runs.txt reprints it from an earlier work directory)
set -euo pipefail
cd "$(dirname "$0")/.."
repeat=1
threads=1
binary=build/bin/pscreep
sizes="240 1000 4000 10000"
solver=auto
while getopts "r:t:b:n:l:" o; do
  case $o in
    r) repeat=$OPTARG ;; t) threads=$OPTARG ;; b) binary=$OPTARG ;; n) sizes=$OPTARG ;; l) solver=$OPTARG ;;
    *) sed -n 2,26p "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
cases=${*:-prep240 creep240_fast compact4000}
[ -x "$binary" ] || { echo "benchmark_aggregate: no pscreep binary at $binary (build first: bash scripts/build.sh)" >&2; exit 2; }
work=${PSCREEP_BENCH_DIR:-$(mktemp -d /tmp/pscreep_bench.XXXXXX)}
mkdir -p "$work"
echo "benchmark_aggregate: binary $binary, threads $threads, repeat $repeat, work directory $work"
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
# CHOLMOD's supernodes run on whichever BLAS libblas.so.3 is: the reference BLAS (Debian's
# /usr/lib/x86_64-linux-gnu/blas/) is about 2x slower at 1e4 spheres than OpenBLAS.
blas=$(ldd "$binary" | awk '$1 == "libblas.so.3" { print $3 }')
echo "BLAS: ${blas:-none} -> $( [ -n "$blas" ] && readlink -f "$blas")"
"$binary" --version 2> /dev/null || true  # the source version and the libraries (older binaries: nothing)

# run NAME TARGET_S ARGS...: runs pscreep ARGS with --output $work/NAME.k and reports.
run() {
  local name=$1 target=$2
  shift 2
  local best=""
  for k in $(seq 1 "$repeat"); do
    local out=$work/$name.$k
    rm -rf "$out"
    /usr/bin/time -f "%U %S %e %M" -o "$work/$name.time" \
      "$binary" aggregate "$@" --set "Equilibrium/Threads=$threads" --set "Equilibrium/Linear solver=$solver" --set "Output/Write VTP=false" \
      --output "$out" > "$work/$name.log" 2>&1 || { echo "$name: FAILED (see $work/$name.log)"; tail -3 "$work/$name.log"; return; }
    read -r user sys wall rss < "$work/$name.time"
    local cpu
    cpu=$(python3 -c "print(f'{$user + $sys:.2f}')")
    local its
    its=$(python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
def g(*keys):
    d = s
    for k in keys:
        if not isinstance(d, dict) or k not in d: return None
        d = d[k]
    return d
parts = []
for label, keys in (("Newton prep", ("preparation", "equilibrium_iterations")), ("FIRE prep", ("preparation", "relaxation_iterations")),
                    ("Newton compaction", ("equilibrium_iterations_compaction",)),
                    ("FIRE compaction", ("relaxation_iterations_compaction",)), ("solver", ("linear_solver",)), ("steps", ("steps",)),
                    ("rejected", ("rejected_steps",)), ("Newton creep", ("equilibrium_iterations",))):
    v = g(*keys)
    if v is not None: parts.append(f"{label} {v}")
print(", ".join(parts))
PY
)
    printf "%-14s run %d: cpu %8s s  wall %8s s  peak %6.0f MiB  | %s\n" "$name" "$k" "$cpu" "$wall" "$(python3 -c "print($rss / 1024)")" "$its"
    echo "$name $k $cpu $wall $rss $out" >> "$work/runs.txt"
    if [ -z "$best" ] || python3 -c "import sys; sys.exit(0 if $cpu < $best else 1)"; then best=$cpu; fi
  done
  if [ "$target" = "-" ]; then
    printf "%-14s best cpu %s s\n" "$name" "$best"
  else
    printf "%-14s best cpu %s s, target %s s: ratio %s\n" "$name" "$best" "$target" "$(python3 -c "print(f'{$best / $target:.2f}')")"
  fi
}

prepared() {  # the saved default pack for the creep cases
  if [ ! -f "$work/pack240/prepared_pack.h5" ]; then
    "$binary" aggregate examples/pack_240.prm --set "Output/Write VTP=false" --output "$work/pack240" > /dev/null 2>&1
  fi
  echo "$work/pack240/prepared_pack.h5"
}

pack4000() {  # the prepared 4000-sphere pack that the mirror tilings copy
  if [ -n "${PSCREEP_PACK4000:-}" ]; then echo "$PSCREEP_PACK4000"; return; fi
  if [ ! -f "$work/pack4000/prepared_pack.h5" ]; then
    "$binary" aggregate examples/pack_240.prm --set "Pack/Number of spheres=4000" --set "Compaction/Pressures=0" \
      --set "Output/Write VTP=false" --output "$work/pack4000" > /dev/null 2>&1
  fi
  echo "$work/pack4000/prepared_pack.h5"
}
pack10k() {  # the prepared 1e4-sphere pack (dry compacted, seed 1) for creep10k
  if [ -n "${PSCREEP_PACK10K:-}" ]; then echo "$PSCREEP_PACK10K"; return; fi
  if [ ! -f "$work/pack10k/prepared_pack.h5" ]; then
    "$binary" aggregate examples/pack_240.prm --set "Pack/Number of spheres=10000" --set "Compaction/Pressures=0" \
      --set "Output/Write VTP=false" --output "$work/pack10k" > /dev/null 2>&1
  fi
  echo "$work/pack10k/prepared_pack.h5"
}
# The wall pressure of the prepared 4000-sphere pack (seed 1), and so of each of its mirror
# tilings, right after an affine isotropic contraction by 1e-4 (printed by the run).
tile_pressure=124140

for c in $cases; do
  case $c in
    prep240) run prep240 0.5 examples/pack_240.prm ;;
    creep240_fast) run creep240_fast 10 examples/creep_3d_873K_80MPa_fast.prm --set "Pack/Prepared pack file=$(prepared)" --set "Creep/Checkpoint interval=0" ;;
    creep240_slow) run creep240_slow 20 examples/creep_3d_873K_80MPa_slow.prm --set "Pack/Prepared pack file=$(prepared)" --set "Creep/Checkpoint interval=0" ;;
    compact4000) run compact4000 15 examples/pack_240.prm --set "Pack/Number of spheres=4000" --set "Compaction/Pressures=0, 80e6" ;;
    prep10k) run prep10k 60 examples/pack_240.prm --set "Pack/Number of spheres=10000" ;;
    creep10k) run creep10k 600 examples/creep_3d_873K_80MPa_fast.prm --set "Pack/Prepared pack file=$(pack10k)" \
      --set "Creep/Checkpoint interval=0" ;;
    equilibrium1e5|equilibrium32k)
      k=3; target=60; [ "$c" = equilibrium32k ] && { k=2; target=-; }
      run "$c" "$target" examples/pack_240.prm --set "Pack/Prepared pack file=$(pack4000)" \
        --set "Pack/Mirror copies per axis=$k" --set "Compaction/Initial strain=1e-4" --set "Compaction/Pressures=$tile_pressure" ;;
    scaling)
      for n in $sizes; do run "scaling_$n" - examples/pack_240.prm --set "Pack/Number of spheres=$n"; done
      python3 scripts/scaling_table.py "$work/runs.txt" ;;
    *) echo "benchmark_aggregate: unknown case '$c'" >&2; exit 2 ;;
  esac
done
