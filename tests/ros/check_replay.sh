#!/usr/bin/env bash
# Records 8 s of `narrow` as a bag of the real drone's topics (`slopenav sim --rosbag`), replays it
# (`slopenav replay`), and checks what a user would: every output file is there, the LIO found the
# IMU's unit (g), the ATE against the bag's ground truth is within 0.1 m, and the stack sent setpoints.
# Usage: check_replay.sh <slopenav executable> <work folder>
set -euo pipefail
slopenav=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
"$slopenav" sim --scenario narrow --duration 8 --out "$work/sim" --rosbag "$work/narrow.bag" 2>"$work/sim.log"
"$slopenav" replay --bag "$work/narrow.bag" --out "$work/replay" 2>"$work/replay.log" || { cat "$work/replay.log"; exit 1; }
for f in summary.json report.html trajectory.tum trajectory_truth.tum map.ply cloud.ply stack_outputs.bag; do
  [ -s "$work/replay/$f" ] || { echo "replay wrote no $f"; exit 1; }
done
node -e '
  const s = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  const r = s.replay;
  console.log(`replay: ${r.bag_duration_s.toFixed(1)} s at x${r.speed_x_real_time.toFixed(1)} real time, ATE ${s.ate_rmse_m} m, ` +
              `${r.setpoints} setpoints, IMU in ${r.imu_acceleration_unit}, frame to command median ${r.frame_to_command_ms.median} ms`);
  const bad = [];
  if (!(s.ate_rmse_m < 0.1)) bad.push(`ATE ${s.ate_rmse_m} m (at most 0.1)`);
  if (r.imu_acceleration_unit !== "g") bad.push(`IMU unit ${r.imu_acceleration_unit} (the bag has g)`);
  if (!(r.setpoints > 500)) bad.push(`${r.setpoints} setpoints in 8 s (100 Hz)`);
  if (!r.ground_truth) bad.push("ground truth not read");
  if (bad.length) { console.error(bad.join("; ")); process.exit(1); }
' "$work/replay/summary.json"
