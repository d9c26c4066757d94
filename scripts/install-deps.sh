#!/usr/bin/env bash
# Installs every Debian package slopenav needs to build, test and benchmark.
# Idempotent: when everything is present it only checks and returns in about a second.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libembree-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libspdlog-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev
  liboctomap-dev libnanoflann-dev coinor-libipopt-dev
  chromium
  # The ROS 1 adapter (slopenav_node, replay, the simulator over ROS) and its tests' rosmaster.
  libroscpp-dev librosbag-storage-dev libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev
  libnav-msgs-dev libvisualization-msgs-dev libtf2-msgs-dev libros-rosgraph-msgs-dev
  ros-std-msgs ros-geometry-msgs ros-sensor-msgs ros-nav-msgs ros-visualization-msgs ros-tf2-msgs
  ros-rosgraph-msgs ros-actionlib-msgs python3-gencpp python3-genmsg python3-rosmaster
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# The report test drives Chromium from Node.js; the machine's own Node.js is used when present.
command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all Debian packages present"
fi

# The report's browser check drives Debian's Chromium through playwright-core (npm).
web_dir="$(cd "$(dirname "$0")/../web" && pwd)"
if [ ! -f "$web_dir/node_modules/playwright-core/package.json" ]; then
  echo "install-deps: installing the report check's npm packages"
  (cd "$web_dir" && npm ci --no-audit --no-fund --loglevel=error)
fi
