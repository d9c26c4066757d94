#!/usr/bin/env bash
# Software in the loop over ROS 1: starts its own rosmaster on a free loopback port, then
# slopenav_node and the simulator node on it, flies 10 s of `narrow`, and checks no collision and
# d_min >= the drone's size. Every process it started is stopped by its id at the end.
# Usage: check_sitl.sh <slopenav_node> <slopenav_sim_node> <config folder> <python3> <work folder>
set -euo pipefail
node_exe=$1 sim_exe=$2 config=$3 python=$4 work=$5
rm -rf "$work"
mkdir -p "$work"
port=$("$python" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$work/ros_home ROS_LOG_DIR=$work/log
pids=()
stop() {  # stop <pid>: SIGINT (a ROS node's clean shutdown), SIGKILL after 5 s
  kill -INT "$1" 2>/dev/null || return 0
  for _ in $(seq 50); do kill -0 "$1" 2>/dev/null || return 0; sleep 0.1; done
  kill -KILL "$1" 2>/dev/null || true
}
cleanup() { for p in "${pids[@]}"; do stop "$p"; done; }
trap cleanup EXIT

rosmaster --core -p "$port" >"$work/master.log" 2>&1 &
pids+=($!)
master() { "$python" -c "import sys, xmlrpc.client as x; print(getattr(x.ServerProxy('$ROS_MASTER_URI'), sys.argv[1])(*sys.argv[2:]))" "$@"; }
for _ in $(seq 100); do master getPid /check >/dev/null 2>&1 && break; sleep 0.1; done
"$python" -c "import xmlrpc.client as x; x.ServerProxy('$ROS_MASTER_URI').setParam('/check', '/use_sim_time', True)"

"$node_exe" _config_dir:="$config" _stats_file:="$work/node_stats.json" >"$work/node.log" 2>&1 &
node_pid=$!
pids+=($node_pid)
"$sim_exe" _config_dir:="$config" _scenario:=narrow _duration_s:=10 _summary:="$work/sitl.json" >"$work/sim.log" 2>&1 ||
  { cat "$work/sim.log" "$work/node.log"; exit 1; }
stop "$node_pid"
cat "$work/sitl.json"
[ -f "$work/node_stats.json" ] && cat "$work/node_stats.json"
"$python" - "$work/sitl.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
bad = []
if s["collisions"] != 0: bad.append(f"{s['collisions']} collision(s)")
if s["d_min_m"] is None or s["d_min_m"] < s["drone_size_m"]: bad.append(f"d_min {s['d_min_m']} m < the drone's {s['drone_size_m']} m")
if s["flight_time_s"] < 9.99: bad.append(f"flew {s['flight_time_s']} s of 10")
if s["offboard_s"] < 5.0: bad.append(f"the stack flew only {s['offboard_s']} s in OFFBOARD")
print("1 passed, 0 failed" if not bad else "0 passed, 1 failed: " + "; ".join(bad))
sys.exit(1 if bad else 0)
PY
