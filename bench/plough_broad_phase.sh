#!/usr/bin/env bash
# Tool broad phase on the plough scene (issue 4): the in-situ plough quick pass (26 000 spheres,
# 1285-triangle body) with Bullet's BVH and with our uniform grid, alternating, three runs each on
# the same cached bed; prints the median tool time and pass wall time of each as JSON.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/catkin_ws/devel/lib/tillage_sim
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for bp in bullet_bvh grid; do
  sed "s|^machine:|machine:\n  broad_phase: $bp|" "$root/config/scenarios/in_situ_plough.yaml" > "$root/config/scenarios/.bench_$bp.yaml"
done
trap 'rm -rf "$work" "$root"/config/scenarios/.bench_*.yaml' EXIT
for rep in 1 2 3; do
  for bp in bullet_bvh grid; do
    "$bin/tillage_run" "$root/config/scenarios/.bench_$bp.yaml" --profile quick --quiet --threads 2 \
      --bed-cache "$root/results/bed_cache" --out "$work/$bp-$rep" >/dev/null
  done
done
/usr/bin/python3 - "$work" <<'PY'
import json, statistics, sys, glob
out = {}
for bp in ("bullet_bvh", "grid"):
    runs = [json.load(open(f))["metrics"] for f in sorted(glob.glob(f"{sys.argv[1]}/{bp}-*/metrics.json"))]
    tool = [r["tool_time_s"] for r in runs]; wall = [r["wall_time_s"] for r in runs]
    out[bp] = {"tool_time_s": tool, "wall_time_s": wall, "median_tool_time_s": statistics.median(tool),
               "median_wall_time_s": statistics.median(wall),
               "median_tool_share_pct": 100 * statistics.median(t / w for t, w in zip(tool, wall)),
               "draft_force_N_mean": [r["draft_force_N_mean"] for r in runs]}
print(json.dumps(out, indent=2))
PY
