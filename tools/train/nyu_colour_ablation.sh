#!/bin/sh
# The NYU colour diagnostic of docs/depth-completion.md: pipelines/depth_eval_nyu_colour.yaml once
# with the frame's real (unregistered) colour and once with a constant grey image as the
# completers' colour input. Prints RMSE over all / near (<= 6 m) pixels per method.
# Usage: tools/train/nyu_colour_ablation.sh [build dir]   (needs ../shared/data)
set -e
cd "$(dirname "$0")/../.."
BIN=${1:-build}/bin/augplan
DATA=$(cd ../shared/data/open3d_rgbd_samples/other_formats && pwd)
OUT=out/nyu_colour
rm -rf "$OUT"; mkdir -p "$OUT/grey"
cp "$DATA/NYU_depth.pgm" "$OUT/grey/"
{ printf 'P6\n640 480\n255\n'; head -c 921600 /dev/zero | tr '\0' '\200'; } > "$OUT/grey/NYU_color.ppm"
for colour in real grey; do
  folder=$DATA; [ "$colour" = grey ] && folder=$(cd "$OUT/grey" && pwd)
  "$BIN" run pipelines/depth_eval_nyu_colour.yaml vars.colour_folder="$folder" --output-dir "$OUT/$colour" --quiet --log-level warn
  /usr/bin/python3 - "$OUT/$colour/metrics.json" "$colour" <<'PY'
import json, sys
for r in json.load(open(sys.argv[1]))["records"]:
    v = r["values"]
    if "pixel.rmse" in v:
        print(f"colour {sys.argv[2]:4s} {r['stage']:13s} RMSE {v['pixel.rmse']:.3f} m, near {v['pixel.near.rmse']:.3f} m")
PY
done
