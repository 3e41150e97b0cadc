#!/usr/bin/env bash
# The paper's studies in tiny configurations, through the real tools: `augplan sweep` over the
# pipelines of pipelines/paper/, then `augplan collect --layout ...` must produce each table.
#   bash tests/pipelines/paper_studies.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
cd "$(dirname "$0")/../.."
augplan="$build/bin/augplan"
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
expect() {  # expect FILE TEXT: FILE contains TEXT
  grep -qF -- "$2" "$1" || { cat "$1" >&2; fail "$1 lacks '$2'"; }
}

# Table II (top): 2 waypoint pairs x 2 sensors, 12 s of flight each.
"$augplan" sweep pipelines/paper/online_planning.yaml -m vars.sensor=ground_truth,sparse vars.pair=2,13 \
  vars.max_time=12.0 --out "$t/online" --jobs 2 --progress-interval 60 > "$t/online.log" 2>&1 || { cat "$t/online.log"; fail "online sweep"; }
"$augplan" collect "$t/online" --layout online > /dev/null
expect "$t/online/collect/table_online.md" "| ground_truth |"
expect "$t/online/collect/table_online.md" "| sparse |"
expect "$t/online/collect/table_online.md" "/2 - "
ls "$t"/online/0/flight.csv > /dev/null || fail "no flight.csv in cell 0"

# The online study on generated worlds (a validation seed) and their generated missions, two
# sensors, 40 ticks: the multi-world table sections and the geodesic time budget.
"$augplan" sweep pipelines/paper/online_planning.yaml -m vars.worlds=generated vars.family=house,hall vars.world=2000 \
  vars.sensor=ground_truth,sparse vars.pair=0 --ticks 40 --out "$t/gen" --jobs 2 --progress-interval 60 \
  > "$t/gen.log" 2>&1 || { cat "$t/gen.log"; fail "generated-world online sweep"; }
"$augplan" collect "$t/gen" --layout online > /dev/null
expect "$t/gen/collect/table_online.md" "Paired with ground_truth"
expect "$t/gen/collect/table_online.md" "### family house"
expect "$t/gen/collect/table_online.md" "/1 - "
grep -q '"geodesic_length"' "$t"/gen/0/metrics.json || fail "no geodesic_length in the generated trial's metrics"
grep -q '"time_budget"' "$t"/gen/0/metrics.json || fail "no time_budget in the generated trial's metrics"

# Table III: the first 20 ticks of the four_rooms tour, sparse vs augmented.
"$augplan" sweep pipelines/paper/map_quality.yaml -m vars.sensor=sparse,augmented --ticks 20 \
  --out "$t/mq" --jobs 2 --progress-interval 60 > "$t/mq.log" 2>&1 || { cat "$t/mq.log"; fail "map-quality sweep"; }
"$augplan" collect "$t/mq" --layout map_quality > /dev/null
expect "$t/mq/collect/table_map_quality.md" "| sparse |"
expect "$t/mq/collect/table_map_quality.md" "| augmented |"

# Table II (bottom): a lidar map of an 8 m leg, then RRT* + Richter / loco on it.
"$augplan" sweep pipelines/paper/hall_map.yaml -m vars.sensor=lidar "vars.hall_flight=[[2.0, 2.0, 1.5], [10.0, 2.5, 1.5]]" \
  vars.map_dir="$t/maps" --out "$t/maps_sweep" --progress-interval 60 > "$t/maps.log" 2>&1 || { cat "$t/maps.log"; fail "map sweep"; }
[[ -f "$t/maps/hall_lidar.augmap" ]] || fail "no hall_lidar.augmap"
"$augplan" sweep pipelines/paper/global_planning.yaml -m vars.planner=plan.richter,plan.loco vars.radius=0.4 \
  "vars.start=[2.0, 2.0, 1.5]" "vars.goal=[10.0, 2.5, 1.5]" vars.rrt_iterations=500 vars.rrt_time=60.0 \
  vars.map_dir="$t/maps" --out "$t/global" --jobs 2 --progress-interval 60 > "$t/global.log" 2>&1 || { cat "$t/global.log"; fail "global sweep"; }
"$augplan" collect "$t/global" --layout global --stage judge > /dev/null
expect "$t/global/collect/table_global.md" "plan.richter"
expect "$t/global/collect/table_global.md" "100.0 [21–100] / 0.0 [0–79] /"   # Richter on the open leg, lidar map

# The same studies with the OctoMap backend swapped in by one override (configs/maps/*/octomap.yaml):
# every paper pipeline with a map validates with each backend, and each runs in a tiny configuration.
validate() {  # validate PIPELINE OVERRIDES...
  "$augplan" validate "pipelines/paper/$1.yaml" "${@:2}" > "$t/validate.log" 2>&1 \
    || { cat "$t/validate.log"; fail "$1 does not validate with ${*:2}"; }
}
for p in online_planning map_quality hall_map map_quality_real; do
  for m in tsdf octomap; do validate $p vars.map=$m; done
done
"$augplan" sweep pipelines/paper/online_planning.yaml -m vars.map=octomap vars.sensor=ground_truth,sparse vars.pair=2 \
  vars.max_time=12.0 --out "$t/online_oct" --jobs 2 --progress-interval 60 > "$t/online_oct.log" 2>&1 \
  || { cat "$t/online_oct.log"; fail "online sweep, octomap"; }
"$augplan" collect "$t/online_oct" --layout online > /dev/null
expect "$t/online_oct/collect/table_online.md" "| ground_truth |"
grep -q '"backend": "octomap"' "$t"/online_oct/0/metrics.json || fail "the online trial did not map with octomap"
"$augplan" sweep pipelines/paper/map_quality.yaml -m vars.map=octomap vars.sensor=sparse --ticks 20 \
  --out "$t/mq_oct" --progress-interval 60 > "$t/mq_oct.log" 2>&1 || { cat "$t/mq_oct.log"; fail "map-quality sweep, octomap"; }
"$augplan" collect "$t/mq_oct" --layout map_quality > /dev/null
expect "$t/mq_oct/collect/table_map_quality.md" "| sparse |"
"$augplan" sweep pipelines/paper/hall_map.yaml -m vars.map=octomap vars.sensor=lidar "vars.hall_flight=[[2.0, 2.0, 1.5], [10.0, 2.5, 1.5]]" \
  vars.map_dir="$t/maps" --out "$t/maps_oct" --progress-interval 60 > "$t/maps_oct.log" 2>&1 || { cat "$t/maps_oct.log"; fail "map sweep, octomap"; }
[[ -f "$t/maps/hall_lidar.bt" ]] || fail "no hall_lidar.bt"
for m in tsdf octomap; do validate global_planning vars.map=$m vars.map_dir="$t/maps"; done
"$augplan" sweep pipelines/paper/global_planning.yaml -m vars.map=octomap vars.planner=plan.richter vars.radius=0.4 \
  "vars.start=[2.0, 2.0, 1.5]" "vars.goal=[10.0, 2.5, 1.5]" vars.rrt_iterations=500 vars.rrt_time=60.0 \
  vars.map_dir="$t/maps" --out "$t/global_oct" --progress-interval 60 > "$t/global_oct.log" 2>&1 || { cat "$t/global_oct.log"; fail "global sweep, octomap"; }
"$augplan" collect "$t/global_oct" --layout global --stage judge > /dev/null
expect "$t/global_oct/collect/table_global.md" "100.0 [21–100] / 0.0 [0–79] /"   # Richter on the open leg, lidar .bt map
echo "paper studies: all tables produced"
