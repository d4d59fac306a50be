#!/usr/bin/env bash
# make bench: DEM throughput against LIGGGHTS on the settled-bed scene (same machine, same run),
# at 50 000 particles and 2 threads / 2 MPI ranks, then the scaling of our core from 10 000 to
# 200 000 particles. Results also go to bench/results/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/catkin_ws/devel/lib/tillage_sim
mkdir -p "$root/bench/results"
echo "== settled bed, tillage_sim vs LIGGGHTS 3.8 (2 threads vs 2 MPI ranks)"
bash "$root/bench/liggghts/run_compare.sh" 50000 | tee "$root/bench/results/compare_50k.json"
echo "== tool pass, tillage_sim vs LIGGGHTS 3.8 on the same bed and blade (2 threads vs 2 MPI ranks)"
bash "$root/bench/liggghts/run_tool_pass.sh" 50000 | tee "$root/bench/results/compare_tool_pass_50k.json"
echo "== tool pass: 0.3 m blade 100 mm deep at 1.6 m/s, 50 000 spheres; Bullet BVH vs our grid"
"$bin/tillage_bench" --scene tool_pass --particles 50000 --steps 1000 --threads 2 | tee "$root/bench/results/tool_pass_50k.json"
echo "== tool broad phase on the plough pass (quick profile): Bullet BVH vs our grid, medians of 3"
bash "$root/bench/plough_broad_phase.sh" | tee "$root/bench/results/plough_broad_phase.json"
echo "== trimmed scenes against everything switched on (quick profiles, 2000 steps of the run part)"
for sc in in_situ_plough subsoiler_roller; do
  "$bin/tillage_bench" --scene trimming --scenario "$root/config/scenarios/$sc.yaml" --profile quick --steps 2000 \
    --threads 2 --bed-cache "$root/results/bed_cache"
done | tee "$root/bench/results/trimming.json"
echo "== beds: each tillage scenario's standard bed prepared from nothing, stage by stage (target <= 180 s)"
# plough_draft_control has no standard profile: its base is the run.
for sc in in_situ_plough:standard plough_draft_control: subsoiler_roller:standard strip_tiller:standard \
          strip_rotor:standard disc_cultivator:standard single_tooth_crushing:standard; do
  "$bin/tillage_bench" --scene bed_preparation --scenario "$root/config/scenarios/${sc%%:*}.yaml" --profile "${sc#*:}" --threads 2
done | tee "$root/bench/results/beds.json"
echo "== scaling of tillage_sim, 2 threads"
for n in 10000 50000 200000; do
  "$bin/tillage_bench" --scene settled_bed --particles "$n" --steps 500 --threads 2
done | tee "$root/bench/results/scaling.json"
