#!/usr/bin/env bash
# make bench: runs the DEM throughput benchmarks. Extended by later issues (LIGGGHTS comparison).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$root/catkin_ws/devel/lib/tillage_sim
mkdir -p "$root/bench/results"
"$bin/tillage_bench" --scene settled_bed --particles 10000 --steps 500 --threads 2 | tee "$root/bench/results/settled_bed_10k.json"
