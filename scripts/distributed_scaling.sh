#!/bin/bash
# The measured inputs of the scaling model of one pack over MPI ranks (docs/distributed_scaling.md,
# "Scaling model"): one stress-controlled equilibrium of k^3 mirror tilings of a prepared pack,
# contracted by 1e-4, at the wall pressure of that contraction, on P ranks.
#   bash scripts/distributed_scaling.sh [-b BINARY] [-k "K ..."] [-P "P ..."] [-r "K:P ..."]
# -k and -P: every tiling with every rank count; -r: explicit runs K:P (e.g. "8:1 10:2").
# The pack: PSCREEP_SCALING_PACK (a prepared_pack.h5), or examples/pack_240.prm prepared first
# (240 spheres, seed 1, a few seconds). P = 1 is the serial path (what `pscreep aggregate` runs
# without mpirun). Per run it prints the spheres n, P, wall and CPU (all ranks, s), the peak
# memory of the largest rank (MiB), FIRE and Newton iterations, CG iterations per solve, and per
# FIRE iteration the ghost values, block sums and reductions of rank 0; then a JSON line per run
# in $work/scaling.jsonl.
set -euo pipefail
cd "$(dirname "$0")/.."
binary=build/bin/pscreep
tilings="4 6 8"
ranks="1 2"
runs=""
while getopts "b:k:P:r:" o; do
  case $o in
    b) binary=$OPTARG ;; k) tilings=$OPTARG ;; P) ranks=$OPTARG ;; r) runs=$OPTARG ;;
    *) sed -n 2,13p "$0"; exit 2 ;;
  esac
done
[ -x "$binary" ] || { echo "distributed_scaling: no pscreep binary at $binary (build first)" >&2; exit 2; }
command -v mpirun > /dev/null || { echo "distributed_scaling: no mpirun (scripts/install_dependencies.sh)" >&2; exit 2; }
py=/usr/bin/python3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
work=${PSCREEP_BENCH_DIR:-$(mktemp -d /tmp/pscreep_scaling.XXXXXX)}
mkdir -p "$work"
pack=${PSCREEP_SCALING_PACK:-$work/pack/prepared_pack.h5}
if [ ! -f "$pack" ]; then
  "$binary" aggregate examples/pack_240.prm --set "Compaction/Pressures=0" --set "Output/Write VTP=false" \
    --output "$work/pack" > "$work/pack.log" 2>&1
fi
# The wall pressure after the contraction, printed before the first solve (which a force tolerance
# of 1e9 N ends at once). A tiling keeps the state, but its outer walls are images of the
# original's low walls when k is even and of both when k is odd: so it depends on the parity of k.
probe() {
  local k=$1
  "$binary" aggregate examples/pack_240.prm --set "Pack/Prepared pack file=$pack" --set "Pack/Mirror copies per axis=$k" \
    --set "Compaction/Initial strain=1e-4" --set "Compaction/Pressures=1" --set "Equilibrium/Force tolerance=1e9" \
    --set "Output/Write VTP=false" --output "$work/probe$k" > "$work/probe$k.log" 2>&1 || true
  sed -n 's/.*initial strain 0.0001: wall pressure \([0-9.e+-]*\) Pa.*/\1/p' "$work/probe$k.log"
}
pressure_odd=$(probe 1)
pressure_even=$(probe 2)
[ -n "$pressure_odd" ] && [ -n "$pressure_even" ] || { echo "distributed_scaling: no wall pressure in $work/probe*.log" >&2; exit 1; }
echo "distributed_scaling: binary $binary, pack $pack, wall pressure $pressure_odd Pa (odd k), $pressure_even Pa (even k), work $work"
echo "machine: $(nproc --all) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
if [ -z "$runs" ]; then
  for k in $tilings; do for p in $ranks; do runs="$runs $k:$p"; done; done
fi
for run in $runs; do
  k=${run%:*}
  p=${run#*:}
  name="k${k}_p${p}"
  if [ $((k % 2)) = 0 ]; then pressure=$pressure_even; else pressure=$pressure_odd; fi
  rm -rf "$work/$name" "$work/$name".rss.*
  args=(aggregate examples/pack_240.prm --set "Pack/Prepared pack file=$pack" --set "Pack/Mirror copies per axis=$k"
        --set "Compaction/Initial strain=1e-4" --set "Compaction/Pressures=$pressure" --set "Output/Write VTP=false"
        --set "Equilibrium/Threads=1" --output "$work/$name")
  # Each rank's peak memory from its own /usr/bin/time; the whole run's CPU and wall from the outer one.
  rank_cmd=(bash -c "/usr/bin/time -f %M -o '$work/$name.rss.'\${OMPI_COMM_WORLD_RANK:-0} \"\$@\"" _ "$binary" "${args[@]}")
  if [ "$p" = 1 ]; then launcher=("${rank_cmd[@]}"); else launcher=(mpirun --oversubscribe -np "$p" "${rank_cmd[@]}"); fi
  /usr/bin/time -f "%U %S %e" -o "$work/$name.time" "${launcher[@]}" > "$work/$name.log" 2>&1 ||
    { echo "$name: FAILED (see $work/$name.log)"; tail -3 "$work/$name.log"; exit 1; }
  $py - "$work" "$name" "$p" "$(cut -d' ' -f1-3 /proc/loadavg)" <<'PY'
import glob, json, sys
work, name, ranks, load = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
user, sys_, wall = (float(x) for x in open(f"{work}/{name}.time").read().split())
rss = max(int(open(f).read().split()[-1]) for f in glob.glob(f"{work}/{name}.rss.*")) / 1024.
s = json.load(open(f"{work}/{name}/summary.json"))
row = s["dry_compaction"][-1]
fire, newton = row["relaxation_iterations"], row["equilibrium_iterations"]
out = {"n": s["n_spheres"], "ranks": ranks, "wall": wall, "cpu": user + sys_, "peak_mib_largest_rank": rss,
       "fire": fire, "newton": newton, "load": load, "porosity": row["porosity"]}
if "communication_compaction" in s:
    c = s["communication_compaction"]
    solves = max(1, s["preconditioner_setups_compaction"])
    out.update({"cg_per_preconditioner": s["krylov_iterations_compaction"] / solves,
                "ghosts_rank0": c["ghosts_selected"] / max(1, c["ghost_selections"]),
                "per_fire_iteration": {k: c[k] / max(1, fire) for k in
                                       ("ghost_updates", "ghost_values", "block_gathers", "block_values", "reductions")}})
print(f"{name}: n {out['n']} P {ranks}: wall {wall:.1f} s, CPU {user + sys_:.1f} s, peak {rss:.0f} MiB/rank, "
      f"FIRE {fire}, Newton {newton}, porosity {row['porosity']:.10f}, load {load}"
      + (f", ghosts(rank 0) {out['ghosts_rank0']:.0f}, per FIRE iteration {out['per_fire_iteration']}" if "ghosts_rank0" in out else ""))
open(f"{work}/scaling.jsonl", "a").write(json.dumps(out) + "\n")
PY
done
