#!/usr/bin/env bash
# The steps of docs/writing-plugins.md, as a new user takes them: installs augplan into a
# temporary prefix, builds the tutorial (two plugins sharing a custom message, and a harness
# test) against it with find_package(augplan), runs the test and the pipeline with the installed
# CLI, and checks that the doc's code is the example's code byte for byte.
set -euo pipefail
build_dir=$1
source_dir=$2
example="$source_dir/docs/examples/circle_plugin"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 "$source_dir/tests/framework/check_doc_snippets.py" \
  "$source_dir/docs/writing-plugins.md" "$source_dir/docs/examples"

cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
# The installed version header is generated from the same project version as the package's
# version file, so the two cannot disagree.
version_file=$(find "$work/prefix" -name augplanConfigVersion.cmake | head -n 1)
package_version=$(sed -n 's/^set(PACKAGE_VERSION "\(.*\)")$/\1/p' "$version_file")
test -n "$package_version"
grep -q "kFrameworkVersion = \"$package_version\";" "$work/prefix/include/augplan/version.hpp" \
  || { echo "installed augplan/version.hpp does not say $package_version"; exit 1; }
cmake -S "$example" -B "$work/build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
for lib in libaugplan_circle.so libaugplan_lap_report.so; do
  test -f "$work/build/$lib"
  test -f "$work/build/$lib.manifest"  # written by augplan_add_plugin with the installed tool
done

# The harness test, through ctest as the doc says.
ctest --test-dir "$work/build" --output-on-failure >"$work/ctest.log" || { cat "$work/ctest.log"; exit 1; }
grep -q "100% tests passed" "$work/ctest.log"

augplan="$work/prefix/bin/augplan"
"$augplan" inspect example.circle_path --plugin-path "$work/build" | grep -q "radius (double, m)"
"$augplan" inspect example.lap_report --plugin-path "$work/build" | grep -q "lap .*example.CircleLap .*required"
"$augplan" validate "$example/pipeline.yaml" --plugin-path "$work/build" >/dev/null
# A custom-message input wired to a Pose output is a located type error (exit 2).
set +e
"$augplan" validate "$example/pipeline.yaml" report.inputs.lap=path.pose --plugin-path "$work/build" \
  >"$work/bad.log" 2>&1
rc=$?
set -e
test "$rc" -eq 2
grep -q "input 'lap' expects example.CircleLap but 'path.pose' carries Pose" "$work/bad.log"

"$augplan" run "$example/pipeline.yaml" --plugin-path "$work/build" --output-dir "$work/out" --quiet
test -f "$work/out/poses.aprec"
python3 - "$work/out/metrics.json" <<'PY'
import json, math, sys
m = json.load(open(sys.argv[1]))
assert m["status"] == "ok" and m["ticks"] == 600, m
summaries = {r["stage"]: r["values"] for r in m["records"] if r.get("summary")}
# 600 ticks of 0.1 s at 0.5 m/s on a 2 m circle: 599 chords of 0.05 m of arc.
expected = 599 * 2 * 2.0 * math.sin(0.05 / 2.0 / 2.0)
assert abs(summaries["length"]["path_length"] - expected) < 1e-9, (summaries, expected)
# A lap is 4 pi s (25.13 s): completed at the first ticks past it and past twice it.
laps = [(r["tick"], r["values"]["lap_s"]) for r in m["records"] if r["stage"] == "report" and not r.get("summary")]
assert [t for t, _ in laps] == [252, 503], laps
assert abs(laps[0][1] - 25.2) < 1e-9 and abs(laps[1][1] - 25.1) < 1e-9, laps
assert summaries["report"]["laps"] == 2 and abs(summaries["report"]["mean_lap_s"] - 25.15) < 1e-9, summaries
print(f"out-of-tree plugin ok: path_length {summaries['length']['path_length']:.6f} m, "
      f"laps at ticks {[t for t, _ in laps]}, mean lap {summaries['report']['mean_lap_s']:.2f} s")
PY
