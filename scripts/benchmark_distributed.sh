#!/bin/bash
# One pack over MPI ranks against one rank (docs/distributed.md, docs/performance.md).
#   bash scripts/benchmark_distributed.sh [-r REPEAT] [-b BINARY] [-k COPIES] [-p PRESSURE]
# One stress-controlled equilibrium of the k^3 mirror tiling (default k = 3: 108000 spheres) of a
# prepared 4000-sphere pack (PSCREEP_PACK4000, or prepared first, ~300 s), contracted by 1e-4,
# at its wall pressure; run
#   A: on one rank (the serial path), B: under mpirun -np 2, C: two one-rank runs side by side,
# REPEAT times each, in turn (A B C A B C ...). Prints CPU (user + sys of all processes) and wall
# per run, then the medians, the 2-rank gain wall(A)/wall(B), the side-by-side throughput gain
# 2 wall(A)/wall(C) and their ratio (target >= 0.9), the same for the equilibrium's own wall time
# (from the logs: without the process and MPI start-up), with the Newton, FIRE and CG counts.
set -euo pipefail
cd "$(dirname "$0")/.."
repeat=3
binary=build/bin/pscreep
k=3
pressure=124140  # Pa: the wall pressure of the seed-1 4000-sphere pack after the 1e-4 contraction
while getopts "r:b:k:p:" o; do
  case $o in
    r) repeat=$OPTARG ;; b) binary=$OPTARG ;; k) k=$OPTARG ;; p) pressure=$OPTARG ;;
    *) sed -n 2,11p "$0"; exit 2 ;;
  esac
done
[ -x "$binary" ] || { echo "benchmark_distributed: no pscreep binary at $binary (build first)" >&2; exit 2; }
command -v mpirun > /dev/null || { echo "benchmark_distributed: no mpirun (scripts/install_dependencies.sh)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
work=${PSCREEP_BENCH_DIR:-$(mktemp -d /tmp/pscreep_distributed.XXXXXX)}
mkdir -p "$work"
pack=${PSCREEP_PACK4000:-$work/pack4000/prepared_pack.h5}
if [ ! -f "$pack" ]; then
  echo "benchmark_distributed: preparing the 4000-sphere pack (~300 s)"
  "$binary" aggregate examples/pack_240.prm --set "Pack/Number of spheres=4000" --set "Compaction/Pressures=0" \
    --set "Output/Write VTP=false" --output "$work/pack4000" > "$work/pack4000.log" 2>&1
fi
echo "benchmark_distributed: binary $binary, pack $pack, tiling $k^3, repeat $repeat, work $work"
echo "machine: $(nproc --all) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
args=(aggregate examples/pack_240.prm --set "Pack/Prepared pack file=$pack" --set "Pack/Mirror copies per axis=$k"
      --set "Compaction/Initial strain=1e-4" --set "Compaction/Pressures=$pressure" --set "Output/Write VTP=false"
      --set "Equilibrium/Threads=1")

# timed NAME COMMAND...: one run; appends "NAME cpu wall" to $work/times.txt.
timed() {
  local name=$1
  shift
  /usr/bin/time -f "%U %S %e" -o "$work/$name.time" "$@" > "$work/$name.log" 2>&1 ||
    { echo "$name: FAILED (see $work/$name.log)"; tail -3 "$work/$name.log"; exit 1; }
  read -r user sys wall < "$work/$name.time"
  echo "$name $(python3 -c "print(f'{$user + $sys:.2f}')") $wall" | tee -a "$work/times.txt"
}

# solve_time NAME LOG...: the equilibrium's own wall time, as the program reports it ("compacted
# in X s"; the largest of several logs), without the process and MPI start-up and the output.
solve_time() {
  local name=$1
  shift
  echo "$name $(sed -n 's/.*compacted in \([0-9.e+-]*\) s.*/\1/p' "$@" | sort -g | tail -1)" >> "$work/solve.txt"
}

rm -f "$work/times.txt" "$work/solve.txt"
for r in $(seq 1 "$repeat"); do
  timed one "$binary" "${args[@]}" --output "$work/one"
  solve_time one "$work/one.log"
  timed two mpirun --oversubscribe -np 2 "$binary" "${args[@]}" --output "$work/two"
  solve_time two "$work/two.log"
  timed pair bash -c "'$binary' \"\$@\" --output '$work/pair_a' > '$work/pair_a.log' 2>&1 & \
                      '$binary' \"\$@\" --output '$work/pair_b' > '$work/pair_b.log' 2>&1; wait" _ "${args[@]}"
  solve_time pair "$work/pair_a.log" "$work/pair_b.log"
done
python3 - "$work" <<'PY'
import json, statistics, sys
work = sys.argv[1]
runs = {}
for line in open(f"{work}/times.txt"):
    name, cpu, wall = line.split()
    runs.setdefault(name, []).append((float(cpu), float(wall)))
med = {n: (statistics.median(c for c, _ in v), statistics.median(w for _, w in v)) for n, v in runs.items()}
for n in ("one", "two", "pair"):
    print(f"{n:5s} median cpu {med[n][0]:8.2f} s  wall {med[n][1]:8.2f} s  ({len(runs[n])} runs)")
gain = med["one"][1] / med["two"][1]
side = 2 * med["one"][1] / med["pair"][1]
print(f"2-rank gain {gain:.3f}, side-by-side gain {side:.3f}, ratio {gain / side:.3f} (target >= 0.9)")
solve = {}
for line in open(f"{work}/solve.txt"):
    name, t = line.split()
    solve.setdefault(name, []).append(float(t))
ms = {n: statistics.median(v) for n, v in solve.items()}
print(f"the equilibrium alone (medians of its reported wall time: one {ms['one']:.2f} s, two {ms['two']:.2f} s, "
      f"pair {ms['pair']:.2f} s): 2-rank gain {ms['one'] / ms['two']:.3f}, side-by-side gain "
      f"{2 * ms['one'] / ms['pair']:.3f}, ratio {(ms['one'] / ms['two']) / (2 * ms['one'] / ms['pair']):.3f}")
for n in ("one", "two"):
    s = json.load(open(f"{work}/{n}/summary.json"))
    r = s["dry_compaction"][-1]
    print(f"{n}: {s['n_spheres']} spheres, Newton {r['equilibrium_iterations']}, FIRE {r['relaxation_iterations']}, "
          f"CG {s.get('krylov_iterations_compaction', '-')}, porosity {r['porosity']:.10f}, solver {s['linear_solver']}")
PY
