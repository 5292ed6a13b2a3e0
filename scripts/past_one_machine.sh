#!/bin/bash
# README "Past one machine": the cost of a short segment of a Table 1-like direct shear (Table 1's
# 993 pairs in its 10 x 10 cm box, then the box's length and width scaled with the square root of
# the count, the load and the plate's mass with its area: the same 50 kPa) on LIGGGHTS (1 rank,
# and 2 for the largest) and on the DEM (1 thread, and 2 for the largest), each a normal
# `shearbox run`: insertion, a pour of 2 ms (154 steps), loading 0.5-1 ms, shear 1 ms (77 steps).
# It prints each run's command, load average, wall time, peak memory, the summary's stage
# steps and wall times, and LIGGGHTS's "Loop time" lines. Usage (from the repository root):
#   bash scripts/past_one_machine.sh [SIZES] > results/bench/past_one_machine_$(date -u +%F).txt
# SIZES, "COUNT:LENGTH_M ...", defaults to "993:0.1 10000:0.3173 100000:1.0" (length = 0.1 m x
# sqrt(count / 993), 1 m for 1e5 as in the README's cluster command); runs go to /tmp/past_one_machine/.
set -euo pipefail
sizes=${1:-"993:0.1 10000:0.3173 100000:1.0"}
largest=${sizes##* }
segment="--set /protocol/packing=pour --set /protocol/pour/duration=0.002 --set /protocol/growth/settle_time=0
  --set /protocol/loading/ramp_duration=0.0005 --set /protocol/loading/min_duration=0.0005
  --set /protocol/loading/max_duration=0.001 --set /protocol/shear_displacement=0.00001
  --set /protocol/average_window=[0,0.00001] --set /output/interval=0.0005"

one_run() {  # BACKEND COUNT:LENGTH OPTIONS...
  local backend=$1 count=${2%%:*} length=${2##*:}
  shift 2
  local area out
  area=$(python3 -c "print(($length / 0.1) ** 2)")
  out=/tmp/past_one_machine/$backend-$count$(echo "$*" | tr -d ' -')
  local scale="--set /particles/count=$count --set /shear_box/length=$length --set /shear_box/width=$length
    --set /protocol/normal_load=$(python3 -c "print(500 * $area)") --set /shear_box/plate_mass=$(python3 -c "print(0.1 * $area)")"
  echo "## $(date -u +%T) load $(cut -d' ' -f1-3 /proc/loadavg): build/shearbox run scenes/table1.json --backend $backend" \
    $segment $scale "$@" --out "$out" --force
  # shellcheck disable=SC2086
  /usr/bin/time -f "wall %e s, max RSS %M kB" nice -n 5 build/shearbox run scenes/table1.json --backend "$backend" \
    $segment $scale "$@" --out "$out" --force 2>&1 | grep -v -e "^liggghts: step" -e "^warning: the contact model" | tail -4
  python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
print("summary: time_step %.6g s, bodies %s, steps %s, wall_time_s %.2f" % (s["time_step"], s.get("bodies"), s.get("steps"), s["wall_time_s"]))
for name, stage in s["stages"].items():
    print("  stage %-8s steps %s wall %.3f s" % (name, stage.get("steps"), stage.get("wall_time_s", 0.0)))
log = out + "/liggghts.log"
if os.path.exists(log):
    for line in open(log):
        if line.startswith("Loop time") and " for 3 steps " not in line:
            print("  " + line.strip())
PY
}

date -u
echo "load average $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) hardware threads"
for size in $sizes; do
  one_run liggghts "$size"
  one_run dem "$size" --threads 1
done
one_run liggghts "$largest" --ranks 2
one_run dem "$largest" --threads 2
date -u
echo "load average $(cut -d' ' -f1-3 /proc/loadavg)"
