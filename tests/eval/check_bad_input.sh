#!/usr/bin/env bash
# Bad input to the `slopenav` program: each case must stop with a non-zero exit (not a signal)
# and a message that names the input and what is allowed, before any flight starts.
# Usage: check_bad_input.sh <slopenav executable> <configuration folder> <work folder>
set -uo pipefail
slopenav=$1 config=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
failures=0

# refuses <message part> -- <command...>: a non-zero exit below 128 whose stderr holds the part.
refuses() {
  local part=$1
  shift 2
  local rc=0
  timeout 60 "$slopenav" "$@" >"$work/out.txt" 2>"$work/err.txt" || rc=$?
  if ((rc == 0 || rc >= 124)) || ! grep -qF -- "$part" "$work/err.txt"; then
    echo "FAIL (exit $rc): slopenav $*"
    echo "  expected on stderr: $part"
    sed 's/^/  stderr: /' "$work/err.txt" | tail -5
    failures=$((failures + 1))
  else
    echo "ok: slopenav $* -> $(grep -F -- "$part" "$work/err.txt" | head -1)"
  fi
}

# Numbers: NaN, huge, negative and wrapping values are refused with the allowed range.
for d in nan 1e10 1e308 1e9; do
  refuses "--duration: expected a number in (0, 3600], got '$d'" -- fly --duration "$d" --out "$work/fly"
done
refuses "--duration: expected a number in (0, 3600], got 'nan'" -- sim --duration nan --out "$work/sim"
refuses "--duration-scale: expected a number in [0.01, 1], got 'nan'" -- experiments --duration-scale nan
refuses "--seconds: expected a number in [0.05, 60], got 'nan'" -- bench sim --seconds nan
refuses "--duration: expected a number in [0, 3600], got '-1'" -- campaign --duration -1
refuses "--avoidance-distance: expected a number in (0, 5], got 'nan'" -- fly --avoidance-distance nan
refuses "--seed: expected a seed, a whole number in [0, 2^64 - 1], got '-5'" -- fly --seed -5
refuses "got '99999999999999999999'" -- fly --seed 99999999999999999999
refuses "--seed: expected a seed, a whole number in [0, 2^64 - 1], got '-1'" -- bench plan --seed -1
refuses "--shard: expected i/n with 0 <= i < n <= 10000, got '0/99999999999999'" -- campaign --shard 0/99999999999999
printf '{"scenarios": ["narrow"], "seeds": 1, "duration_s": 1, "shard": "0/99999999999999", "flight_results": []}' \
  >"$work/huge_shard.json"
refuses "has shard '0/99999999999999'" -- campaign --merge "$work/huge_shard.json"

# Outputs: checked before the flight.
touch "$work/a_file"
refuses "--out: cannot write to '': the path is empty" -- fly --out ""
refuses "--out: cannot write to '$work/a_file/sub'" -- fly --out "$work/a_file/sub"
refuses "--markdown: cannot write to '$work/a_file'" -- experiments narrow --markdown "$work/a_file/x.md" --out "$work/exp"
[ -e "$work/exp/experiments.json" ] && { echo "FAIL: experiments flew before checking --markdown"; failures=$((failures + 1)); }
refuses "--out: cannot write to '': the path is empty" -- campaign --out "" --seeds 1
refuses "no scenario 'nope'" -- campaign --scenarios narrow,nope --seeds 1 --duration 1

# A campaign flight that throws (its summary's folder is taken by a file): reported with its seed,
# the other flight kept, a non-zero exit instead of an abort.
mkdir -p "$work/campaign" && touch "$work/campaign/narrow-0"
refuses "campaign: 1 of 2 flights failed" -- campaign --scenarios narrow --seeds 2 --duration 1 --jobs 2 --out "$work/campaign"
node -e '
  const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  const f = j.failed_flights;
  if (j.flights !== 1 || f.length !== 1 || f[0].variant !== 0 || typeof f[0].flight_seed !== "number") {
    console.error("FAIL: campaign JSON: " + JSON.stringify({flights: j.flights, failed_flights: f}));
    process.exit(1);
  }
' "$work/out.txt" || failures=$((failures + 1))
[ -s "$work/campaign/narrow-1/summary.json" ] || { echo "FAIL: the good flight's summary was not written"; failures=$((failures + 1)); }

# Scenario files.
mkdir -p "$work/folder.yaml"
refuses "$work/folder.yaml: not a configuration file (it is a folder)" -- fly --scenario "$work/folder.yaml" --out "$work/fly"
refuses "$work/missing.yaml: scenario file not found" -- fly --scenario "$work/missing.yaml" --out "$work/fly"
cp -r "$config" "$work/config"
printf '{{{ not yaml\n' >"$work/config/scenarios/garbage.yaml"
refuses "scenario 'garbage' cannot be used: $work/config/scenarios/garbage.yaml: not valid YAML" -- \
  --config "$work/config" scenarios
grep -q "^narrow " "$work/out.txt" || { echo "FAIL: the good scenarios were not listed"; failures=$((failures + 1)); }
rm "$work/config/scenarios/"*.yaml
refuses "no scenario files (*.yaml) in this folder" -- --config "$work/config" scenarios

# Where the drone starts and flies: a start inside a box, a waypoint under the ground. A .yml file
# is a scenario file too.
box_start='description: "a start inside a box"
start: {position: [0, 0, 1]}
world:
  terrain: {inclination_deg: 0, roughness_m: 0}
  boxes: [{position: [0, 0], size_m: [1, 1, 2]}]
pilot:
  waypoints: [{p: [3, 0, 1.5]}]'
printf '%s\n' "$box_start" >"$work/box_start.yml"
refuses "box_start.yml: key 'start.position' = (0.00, 0.00, 1.00): inside a box" -- \
  fly --scenario "$work/box_start.yml" --out "$work/box_fly"
[ -e "$work/box_fly/report.html" ] && { echo "FAIL: a report was written for a refused start"; failures=$((failures + 1)); }
printf '%s\n' "${box_start/position: \[0, 0, 1\]/position: [3, 0, 1.5]}" | sed 's/p: \[3, 0, 1.5\]/p: [3, 3, -1]/' \
  >"$work/underground.yaml"
refuses "key 'pilot.waypoints[0].p' = (3.00, 3.00, -1.00): 1.00 m under the ground" -- \
  sim --scenario "$work/underground.yaml" --out "$work/sim"

if ((failures)); then
  echo "$failures bad input case(s) not refused as they should be"
  exit 1
fi
echo "every bad input refused before a flight, with its message"
