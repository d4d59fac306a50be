#!/usr/bin/env bash
# Runs tillage_bench and LIGGGHTS on the same settled-bed scene, same machine, same run, and
# prints both throughputs and their ratio as one JSON line per size.
#   run_compare.sh [particles...]   (default: 50000; threads/ranks T from $THREADS, default 2)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bench=$root/catkin_ws/devel/lib/tillage_sim/tillage_bench
threads=${THREADS:-2}
steps=${STEPS:-1000}
settle=${SETTLE:-5000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(50000)
for n in "${sizes[@]}"; do
  layers=$(( (n + 989) / 990 ))
  n=$(( layers * 990 ))  # whole lattice layers, so both codes get the same count
  top=$(python3 -c "print(0.011 * $layers)")
  height=$(python3 -c "print(0.011 * $layers + 0.05)")
  ours=$("$bench" --scene settled_bed --particles "$n" --steps "$steps" --threads "$threads")
  (cd "$work" && mpirun --allow-run-as-root --oversubscribe -np "$threads" liggghts -echo none -log none \
      -var height "$height" -var top "$top" -var settle "$settle" -var steps "$steps" \
      -in "$root/bench/liggghts/settled_bed.in" > liggghts.out 2>&1) || { tail -20 "$work/liggghts.out" >&2; exit 1; }
  # The last "Loop time" line is the timed run.
  loop=$(grep "Loop time of" "$work/liggghts.out" | tail -1)
  python3 - "$ours" "$loop" <<'PY'
import json, re, sys
ours = json.loads(sys.argv[1])
m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", sys.argv[2])
wall, procs, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
lig = atoms * steps / wall
print(json.dumps({
    "particles": ours["particles"], "threads": ours["threads"],
    "tillage_particle_steps_per_second": ours["particle_steps_per_second"],
    "tillage_peak_rss_bytes_per_particle": ours["peak_rss_bytes_per_particle"],
    "liggghts_atoms": atoms, "liggghts_ranks": procs, "liggghts_particle_steps_per_second": lig,
    "ratio_tillage_over_liggghts": ours["particle_steps_per_second"] / lig}))
PY
done
