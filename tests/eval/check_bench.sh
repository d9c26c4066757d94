#!/usr/bin/env bash
# Runs every `slopenav bench` subject on a short workload and checks that its JSON carries the
# figures the issues ask for, each a number (a subject that broke, or lost a field, fails here
# rather than in front of the person reproducing docs/benchmarks.md).
# Usage: check_bench.sh <slopenav executable> <work folder>
set -euo pipefail
slopenav=$1 work=$2
mkdir -p "$work"

check() {  # check <name> <comma-separated fields> -- <command...>
  local name=$1 fields=$2
  shift 3
  local rc=0
  "$@" >"$work/$name.json" 2>"$work/$name.log" || rc=$?
  if ((rc)); then cat "$work/$name.log"; echo "$name: exit $rc"; exit 1; fi
  node -e '
    const [file, fields] = process.argv.slice(1);
    const j = JSON.parse(require("fs").readFileSync(file, "utf8"));
    const bad = fields.split(",").filter((k) => typeof j[k] !== "number" || !Number.isFinite(j[k]));
    if (bad.length) { console.error(file + ": missing or not a finite number: " + bad.join(", ")); process.exit(1); }
  ' "$work/$name.json" "$fields"
  echo "$name: ok"
}

check plan qp_ms_median,qp_ms_p99,qp_iterations_median,qp_oracle_max_rel_obj_err,sfc_ms_median,sfc_ms_p99,sfc_ms_median_all_unknown,path_ms_median,tick_ms_p99 -- \
  "$slopenav" bench plan --json --duration 3 --replays 1 --oracle-every 50
check lio ate_rmse_m,drift_percent,scan_ms_median,scan_ms_p99,odom_rate_hz,kdtree_total_ms,nanoflann_dynamic_total_ms,kdtree_speedup_vs_nanoflann -- \
  "$slopenav" bench lio --json --max-flight-s 3 --skip-static --kdtree-rounds 30 --kdtree-repetitions 1
check map frames,points_per_frame,update_ms_median,update_ms_p99,octomap_update_ms_median,speedup_vs_octomap,bytes_per_cell,share_inflation,share_infinite_points,share_frontiers,map_threads,update_ms_median_one_thread,speedup_of_the_threads,speedup_vs_octomap_one_thread -- \
  "$slopenav" bench map --json --duration 1 --paced --frames-csv "$work/map_frames.csv"
# One CSV row per frame after the header, each with as many fields as the header; and the team of
# threads left the same map as one thread (every cell's log-odds and counters), with the frames paced as in flight.
node -e '
  const [csv, json] = process.argv.slice(1).map((f) => require("fs").readFileSync(f, "utf8"));
  const rows = csv.trim().split("\n").map((r) => r.split(","));
  const { frames, same_map_as_one_thread, paced } = JSON.parse(json);
  if (same_map_as_one_thread !== true || paced !== true) {
    console.error("map.json: same_map_as_one_thread is " + same_map_as_one_thread + ", paced is " + paced);
    process.exit(1);
  }
  const bad = rows.slice(1).filter((r) => r.length !== rows[0].length || r.some((v) => v.trim() === "" || !Number.isFinite(Number(v))));
  if (rows.length !== frames + 1 || bad.length || !rows[0].includes("octomap_update_ms")) {
    console.error("map_frames.csv: " + (rows.length - 1) + " rows for " + frames + " frames, " + bad.length + " bad");
    process.exit(1);
  }
' "$work/map_frames.csv" "$work/map.json"
echo "map frames csv: ok"
check sim lidar_points_per_s,raycast_rays_per_s,realtime_factor,realtime_factor_ceiling_raycast_only,coverage_0_1s,coverage_0_5s,coverage_1s -- \
  "$slopenav" bench sim --json --seconds 0.1 --repeats 1
