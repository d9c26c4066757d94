#!/usr/bin/env bash
# `slopenav sim` twice with the same seed must write the same bytes in every file; another seed
# must change the recorded sensors (noise, the pilot's erratic input) but not the world.
# Usage: check_sim_determinism.sh <slopenav executable> <work folder>
set -euo pipefail
slopenav=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
record() {  # record <folder> <seed>
  "$slopenav" sim --scenario dynamic --duration 1.5 --seed "$2" --out "$work/$1" 2>"$work/$1.log" ||
    { cat "$work/$1.log"; exit 1; }
}
record a 7
record b 7
record c 8
files=(trajectory_truth.tum imu.csv lidar.bin joystick.csv world.ply summary.json)
for f in "${files[@]}"; do
  [ -s "$work/a/$f" ] || { echo "missing output $f"; exit 1; }
  cmp "$work/a/$f" "$work/b/$f" || { echo "same seed, different $f"; exit 1; }
done
for f in imu.csv lidar.bin; do
  if cmp -s "$work/a/$f" "$work/c/$f"; then echo "seeds 7 and 8 gave the same $f"; exit 1; fi
done
cmp "$work/a/world.ply" "$work/c/world.ply" || { echo "the flight's seed changed the scenario's world"; exit 1; }
echo "same seed: ${#files[@]} files byte-identical; another seed: other sensor noise"
