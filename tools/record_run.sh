#!/usr/bin/env bash
# rosbag record into a run's output folder, which may not exist yet (rosbag does not create
# folders, and soil_dem_node writes its outputs only at the end).
#   record_run.sh OUT_DIR [rosbag record options...]
set -euo pipefail
out=$1
shift
mkdir -p "$out"
exec rosbag record -O "$out/run.bag" "$@"
