#!/usr/bin/env bash
# `augplan run --episodes N`: each episode's metrics are byte-identical (apart from the
# "episode" field) to a fresh `augplan run --seed` of the same seed, for every paper pipeline
# in a tiny configuration; the world (and maps, network) are built once per process; a failing
# episode is recorded and the next one starts clean.
#   bash tests/pipelines/episodes.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
cd "$(dirname "$0")/../.."
augplan="$build/bin/augplan"
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# same EPISODE_METRICS FRESH_METRICS EPISODE: identical but for "episode" (removed textually,
# so that the comparison is of the bytes written, not of parsed values).
same() {
  grep -q "^  \"episode\": $3,\$" "$1" || fail "$1 lacks \"episode\": $3"
  grep -v "^  \"episode\": $3,\$" "$1" | cmp -s - "$2" || { diff <(grep -v '"episode"' "$1") "$2" | head -20; fail "$1 differs from $2"; }
}

# check NAME EPISODES SEED PIPELINE ARGS...: episodes vs fresh runs of the first and last seeds.
check() {
  local name=$1 n=$2 seed=$3 p=$4
  shift 4
  "$augplan" run "$p" "$@" --episodes "$n" --seed "$seed" --output-dir "$t/$name/ep" > "$t/$name.log" 2>&1 \
    || { cat "$t/$name.log"; fail "$name: episodes"; }
  for k in 0 $((n - 1)); do
    "$augplan" run "$p" "$@" --seed $((seed + k)) --output-dir "$t/$name/fresh$k" --quiet > /dev/null 2>&1 \
      || fail "$name: fresh run of seed $((seed + k))"
    same "$t/$name/ep/episode_000$k/metrics.json" "$t/$name/fresh$k/metrics.json" "$k"
  done
  echo "$name: $n episodes match fresh runs"
}

check main 3 1 pipelines/online_planning.yaml --ticks 24
grep -q "shared resources: .*complete.network built 1, reused [1-9]" "$t/main.log" || { cat "$t/main.log"; fail "the network session was not reused"; }
grep -q "sim.indoor_world built 1, reused [1-9]" "$t/main.log" || { cat "$t/main.log"; fail "the world was built more than once"; }
check online_generated 2 4 pipelines/paper/online_planning.yaml vars.worlds=generated vars.family=office vars.world=2000 \
  vars.sensor=sparse vars.pair=0 --ticks 16
check online_octomap 2 1 pipelines/paper/online_planning.yaml vars.map=octomap vars.pair=2 --ticks 16
check map_quality 2 11 pipelines/paper/map_quality.yaml vars.sensor=sparse --ticks 8
check hall_map 2 5 pipelines/paper/hall_map.yaml vars.sensor=lidar "vars.hall_flight=[[2.0, 2.0, 1.5], [6.0, 2.5, 1.5]]" \
  vars.map_dir="$t/maps"
check global 3 1 pipelines/paper/global_planning.yaml vars.planner=plan.richter vars.radius=0.4 \
  "vars.start=[2.0, 2.0, 1.5]" "vars.goal=[6.0, 2.5, 1.5]" vars.rrt_iterations=300 vars.rrt_time=60.0 vars.map_dir="$t/maps"
grep -q "map.load built 1, reused [1-9]" "$t/global.log" || { cat "$t/global.log"; fail "the map (the sensor's and the ground truth's, the same file) was loaded again per episode"; }
check depth_synthetic 2 1 pipelines/paper/depth_synthetic.yaml --ticks 3

# A failing episode is recorded; the following one is a clean fresh run.
tiny=tests/sweep/pipelines/tiny.yaml
plugins=(--plugin-path "$build/test_plugins/good")
code=0
"$augplan" run $tiny fail.params.when_above=3.3 "${plugins[@]}" --episodes 12 --seed 0 --output-dir "$t/fail" \
  > "$t/fail.log" 2>&1 || code=$?
[[ $code == 1 ]] || { cat "$t/fail.log"; fail "a failing episode must make the command exit 1 (got $code)"; }
nfail=$(grep -l '"status": "failed"' "$t"/fail/episode_*/metrics.json | wc -l)
nok=$(grep -l '"status": "ok"' "$t"/fail/episode_*/metrics.json | wc -l)
(( nfail >= 1 && nok >= 1 && nfail + nok == 12 )) || { cat "$t/fail.log"; fail "expected failed and ok episodes, got $nfail / $nok"; }
for f in "$t"/fail/episode_*/metrics.json; do
  k=$(basename "$(dirname "$f")"); k=$((10#${k#episode_}))
  if grep -q '"status": "failed"' "$f" && (( k + 1 < 12 )); then
    next=$((k + 1))
    "$augplan" run $tiny fail.params.when_above=3.3 "${plugins[@]}" --seed $next --output-dir "$t/fail_fresh$next" \
      --quiet > /dev/null 2>&1 || true
    same "$t/fail/$(printf 'episode_%04d' $next)/metrics.json" "$t/fail_fresh$next/metrics.json" $next
    grep -q "deliberate failure: value above when_above" "$f" || fail "$f does not record the failure"
    echo "failing episode $k recorded; episode $next matches a fresh run"
    break
  fi
done
echo "episodes: all match"
