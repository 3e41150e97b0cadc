#!/usr/bin/env bash
# Per-trial overhead of the global-planning pipeline (Table II bottom): N trials as N separate
# `augplan run` processes (what a sweep cell paid until episodes) against one
# `augplan run --episodes N`. Overhead = a trial's wall time minus the time its stages ran
# (timing.json), medians over the trials. Builds a short lidar hall map first (as the CI test).
#   bash tools/bench/episode_bench/episode_bench.sh BUILD_DIR [N=20]
set -euo pipefail
build=$(cd "$1" && pwd)
n=${2:-20}
cd "$(dirname "$0")/../../.."
augplan="$build/bin/augplan"
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
"$augplan" run pipelines/paper/hall_map.yaml vars.sensor=lidar "vars.hall_flight=[[2.0, 2.0, 1.5], [10.0, 2.5, 1.5]]" \
  vars.map_dir="$t/maps" --output-dir "$t/map" --quiet > "$t/map.log" 2>&1 || { cat "$t/map.log"; exit 1; }
args=(pipelines/paper/global_planning.yaml vars.planner=plan.richter vars.radius=0.4 "vars.start=[2.0, 2.0, 1.5]"
      "vars.goal=[10.0, 2.5, 1.5]" vars.rrt_iterations=3000 vars.rrt_time=60.0 vars.map_dir="$t/maps")
seed0=1
for ((k = 0; k < n; ++k)); do
  s=$(date +%s.%N)
  "$augplan" run "${args[@]}" --seed $((seed0 + k)) --output-dir "$t/fresh/$k" --timing "$t/fresh/$k/timing.json" \
    --quiet > /dev/null 2>&1
  e=$(date +%s.%N)
  echo "$s $e" > "$t/fresh/$k/wall"
done
s=$(date +%s.%N)
"$augplan" run "${args[@]}" --episodes "$n" --seed $seed0 --output-dir "$t/ep" > "$t/ep.log" 2>&1
e=$(date +%s.%N)
python3 - "$t" "$n" "$s" "$e" <<'PY'
import json, re, sys, statistics as st
t, n, s, e = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
# Per episode: its wall time (build + construction + run + files) minus its stages' time.
ep_wall = [float(m.group(1)) for m in re.finditer(r"^episode_\d+ \(seed \d+\): \d+ ticks, ([0-9.]+) s wall", open(f"{t}/ep.log").read(), re.M)]
def stages(f):
    return sum(x["total_s"] for x in json.load(open(f))["stages"])
fresh_wall, fresh_over = [], []
for k in range(n):
    a, b = map(float, open(f"{t}/fresh/{k}/wall").read().split())
    fresh_wall.append(b - a)
    fresh_over.append(b - a - stages(f"{t}/fresh/{k}/timing.json"))
ep_stages = [stages(f"{t}/ep/episode_{k:04d}/timing.json") for k in range(n)]
ep_total = e - s
ep_over = [w - x for w, x in zip(ep_wall, ep_stages)]
startup = ep_total - sum(ep_wall)
same = all(
    {k: v for k, v in json.load(open(f"{t}/ep/episode_{i:04d}/metrics.json")).items() if k != "episode"}
    == json.load(open(f"{t}/fresh/{i}/metrics.json")) for i in range(n))
print(f"global planning, {n} trials (RRT* 3000 iterations + Richter, judged), this machine")
print(f"| mode | wall per trial (median) | stages per trial (median) | overhead per trial |")
print(f"| --- | ---: | ---: | ---: |")
print(f"| {n} processes | {1000*st.median(fresh_wall):.0f} ms | {1000*st.median([w-o for w,o in zip(fresh_wall,fresh_over)]):.0f} ms | {1000*st.median(fresh_over):.0f} ms (median) |")
print(f"| --episodes {n} | {1000*st.median(ep_wall):.0f} ms | {1000*st.median(ep_stages):.0f} ms | {1000*st.median(ep_over):.1f} ms (median; max {1000*max(ep_over):.1f} ms) |")
print(f"--episodes {n}: {ep_total:.2f} s in all, of which {startup:.2f} s once (process start, plugins, world, maps); "
      f"{n} processes: {sum(fresh_wall):.2f} s")
print(f"overhead ratio {st.median(fresh_over)/st.median(ep_over):.0f}x; episode metrics identical to fresh runs: {same}")
PY
