#!/usr/bin/env bash
# Installs the dependencies, builds, and flies the default scenario; the report lands in out/fly.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
./build/bin/slopenav fly --out out/fly "$@"
echo "open out/fly/report.html"
