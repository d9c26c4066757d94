#!/usr/bin/env bash
# Flies a short assisted flight, then opens its report in headless Chromium.
# Usage: check_report.sh <slopenav executable> <web folder> <work folder>
set -euo pipefail
slopenav=$1 web=$2 work=$3
rm -rf "$work"
"$slopenav" fly --scenario narrow --duration 12 --out "$work" 2>"$work.log" || { cat "$work.log"; exit 1; }
for f in summary.json report.html trajectory.tum trajectory_truth.tum map.ply cloud.ply; do
  [ -s "$work/$f" ] || { echo "missing output $f"; exit 1; }
done
node "$web/test/check_report.mjs" "$work/report.html" "$work/report.png"
