#!/usr/bin/python3
"""The real-data split of configs/real_splits.yaml is kept (issue 16): segments of one source are
ordered, disjoint and separated by a gap; the evaluation pipeline reads exactly the validation
segments, the calibration pipeline exactly the calibration segments, and the training-set tool
reads only train and calibration segments (never validation).
Usage: check_real_splits.py <repository root>"""
import os
import re
import sys

import yaml

root = sys.argv[1]
GAP = 5  # frames at least between two segments of one source (0.5 s of fr1/rpy)
with open(os.path.join(root, "configs", "real_splits.yaml")) as f:
    splits = yaml.safe_load(f)
errors = []
for source, uses in splits.items():
    segs = sorted((tuple(v), k) for k, v in uses.items() if all(isinstance(x, int) for x in v))
    for (a, k) in segs:
        if not a[0] <= a[1]:
            errors.append(f"{source}.{k}: first {a[0]} > last {a[1]}")
    for (a, k), (b, l) in zip(segs, segs[1:]):
        if b[0] - a[1] <= GAP:
            errors.append(f"{source}: {k} {list(a)} and {l} {list(b)} are less than {GAP} frames apart")


def reader_segments(pipeline):
    """{folder name: (start, last)} of every dataset stage with start/max_frames in a pipeline."""
    with open(os.path.join(root, "pipelines", pipeline)) as f:
        doc = yaml.safe_load(f)
    defaults = doc.get("vars", {}) or {}

    def value(v):  # a "${name}" parameter takes the pipeline's default for that variable
        m = re.fullmatch(r"\$\{(\w+)\}", str(v))
        return int(defaults[m.group(1)]) if m else int(v)

    out = {}
    for name, st in doc.get("stages", {}).items():
        p = st.get("params", {}) if isinstance(st, dict) else {}
        if str(st.get("type", "")).startswith("dataset.") and "start" in p:
            folder = re.sub(r".*/", "", str(p["folder"]).replace("${data}/", ""))
            start = value(p["start"])
            out[folder] = (start, start + value(p["max_frames"]) - 1)
    return out


def expect(pipeline, use):
    got = reader_segments(pipeline)
    for source, uses in splits.items():
        if use in uses and all(isinstance(x, int) for x in uses[use]):
            want = tuple(uses[use])
            if got.get(source) != want:
                errors.append(f"pipelines/{pipeline}: {source} reads {got.get(source)}, the {use} segment is {list(want)}")


expect("depth_eval_real.yaml", "validation")
if os.path.exists(os.path.join(root, "pipelines", "depth_calibration_real.yaml")):
    expect("depth_calibration_real.yaml", "calibration")
sys.path.insert(0, os.path.join(root, "tools", "train"))
import make_dataset  # noqa: E402
for use in ("train", "calibration"):
    for source, seg in make_dataset.real_segments(use).items():
        val = splits[source].get("validation")
        if val and not (seg[1] < val[0] or seg[0] > val[1]):
            errors.append(f"make_dataset.py --real reads {source} {use} {list(seg)}, overlapping validation {val}")
for e in errors:
    print("FAIL:", e)
if errors:
    sys.exit(1)
print(f"PASS: {sum(len(u) for u in splits.values())} segments of {len(splits)} sources kept by the pipelines and tools")
