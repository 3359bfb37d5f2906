#!/usr/bin/env bash
# The sensing study (issue 25): crash rate of A, B and C against the sensing
# radius, the field of view and the position noise, in Table I's world and
# in a world of 20 obstacles at speed 4 (worlds/sensing/), with C's regret
# against O split into what the sensor hid and what C chose
# (docs/STATISTICS.md, "Regret: sensing and planning"). Three sweeps per world:
#   radius: robot.sensor.radius = 15, 30, 60, 100, 150, 200 (disk)
#   fov:    robot.sensor.type = fov, robot.sensor.fov = 90, 180, 270, 360
#   noise:  robot.sensor.noise.position = 0, 0.5, 1, 1.5, 2 (disk; 0, 1, 2 in dense-fast)
# The fov and noise sweeps hold the radius at the paper's 15 in Table I's
# world and at 60 in dense-fast, where every planner but O crashes in every
# run at 15 and 30, so nothing else could show.
# Then scripts/sensor_study_report.py draws docs/figures/sensing/*.png and
# writes docs/SENSING.md from the sweeps' sweep.csv files.
# usage: scripts/sensor_study.sh DYNAV [RUNS [OUT]]   (defaults: 200 runs, /tmp/dynav-sensing)
set -euo pipefail
cd "$(dirname "$0")/.."
dynav="$(realpath "$1")"
runs="${2:-200}"
out="${3:-/tmp/dynav-sensing}"
mkdir -p "$out"
worlds="${SENSOR_STUDY_WORLDS:-table1 dense-fast}"  # a subset, to redo one
for world in $worlds; do
  case "$world" in
    table1) radius=15 noise=0,0.5,1,1.5,2 ;;
    *) radius=60 noise=0,1,2 ;;
  esac
  sweep() {
    local name="$1"
    shift
    echo "== $world: $name ($(date +%T))"
    "$dynav" sweep "worlds/sensing/$world.yaml" "$@" --runs "$runs" --jobs 2 --quiet --no-plots \
      --out "$out/$world-$name" >/dev/null
  }
  sweep radius --vary robot.sensor.radius=15,30,60,100,150,200
  sweep fov --vary robot.sensor.radius=$radius --vary robot.sensor.type=fov --vary robot.sensor.fov=90,180,270,360
  sweep noise --vary robot.sensor.radius=$radius --vary robot.sensor.noise.position=$noise
done
/usr/bin/python3 scripts/sensor_study_report.py "$out" "$runs"
