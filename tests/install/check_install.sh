#!/usr/bin/env bash
# Installs the core into a fresh prefix, checks that its exported targets need nothing beyond the
# core's dependencies, then configures, builds and runs a consumer project against it.
# Usage: check_install.sh <cmake> <build tree> <consumer source> <work folder> <C++ compiler>
set -euo pipefail
cmake=$1 build=$2 consumer=$3 work=$4 cxx=$5
rm -rf "$work"
mkdir -p "$work"
"$cmake" --install "$build" --prefix "$work/prefix" >"$work/install.log"
targets=$(cat "$work"/prefix/lib*/cmake/slopenav/slopenavTargets*.cmake)
for forbidden in spdlog embree nlohmann CLI11 octomap ipopt roscpp; do
  if grep -qi "$forbidden" <<<"$targets"; then
    echo "the installed core's targets name $forbidden, which is not a core dependency"
    exit 1
  fi
done
"$cmake" -S "$consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=Release >"$work/configure.log"
"$cmake" --build "$work/build" -j2 >"$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/build/consumer"
