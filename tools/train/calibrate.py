#!/usr/bin/python3
"""Fits the calibration of a depth-completion network's Laplace scale b and writes it into the
model card (docs/depth-completion.md, "Calibration").

  /usr/bin/python3 tools/train/calibrate.py [--card models/augplan_completion.yaml]
      [--binary build/bin/augplan] [--pipeline pipelines/depth_calibration_real.yaml] [--check]

Runs the pipeline (default: the calibration segments of configs/real_splits.yaml — TUM fr1/rpy and
7-Scenes redkitchen — through sparsify.gradient and complete.network with calibration: none, i.e.
the raw b) with `augplan run ... --output-dir D`, pools the calibration bins of every eval.depth
stage of D/metrics.json (end-of-run pixel.calib_unobserved.bin<k>.{count, mean_abs_error,
mean_scale}: sums = count x mean), and fits per bin holding >= --min-fraction of the pixels
  scale_k = mean|e|_k / mean b_k   at the centre b_k = the bin's mean raw b,
so that b_out = b * scale(b) (piecewise-linear in log b between the centres, constant outside; the
stage applies it) has mean |e| = mean b in each bin, as a Laplace should. Only the card's
`calibration:` block is rewritten (added at the end when it has none); every other byte of the
file stays as it was; the write is atomic (temporary file + rename). --dry-run prints the block
instead. Unobserved pixels (not in the sparse input) by default: at measured pixels the output is
the measurement, whose error against the same sensor's depth is 0 whatever b says.

For a network of SIMULATED sensors, `--generated FIRST LAST` fits on generated worlds instead:
pipelines/depth_eval_synthetic.yaml on the train-split seeds FIRST..LAST (families in turn, as
make_dataset.py; `--views` each), pooled. Give seeds the network was not trained on (the split's
seeds are used in order by make_dataset.py, so the last ones are free); validation and test seeds
are refused.
"""
import argparse
import datetime
import json
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from real_splits import SPLITS, segments as split_segments  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEFAULT_PIPELINE = os.path.join(REPO, "pipelines", "depth_calibration_real.yaml")
# Source folder in configs/real_splits.yaml -> the default pipeline's variables for its segment.
SEGMENT_VARS = {"tum_fr1_rpy_subset": "tum", "7scenes_redkitchen_50": "s7"}


def card_model(card):
    """The model file a card names (its top-level `model:`, default <card stem>.onnx), absolute."""
    name = os.path.splitext(os.path.basename(card))[0] + ".onnx"
    with open(card) as f:
        for line in f:
            m = re.match(r"model:\s*(\S+)\s*(#.*)?$", line.rstrip("\r\n"))
            if m:
                name = m.group(1).strip("\"'")
                break
    return os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(card)), name))


def run_pipeline(binary, pipeline, out, overrides):
    cmd = [binary, "run", pipeline, *overrides, "--output-dir", out, "--quiet", "--log-level", "warn"]
    print("running:", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)
    with open(os.path.join(out, "metrics.json")) as f:
        doc = json.load(f)
    if doc.get("status") != "ok":
        sys.exit(f"{out}/metrics.json: run status {doc.get('status')!r}: {doc.get('error', '')}")
    return doc["records"]


def pooled_bins(records, prefix):
    """Per-bin sums (count, sum |e|, sum b) over every eval.depth stage: from the end-of-run
    records (pixel.<prefix>bin<k>.*), or summed over the per-frame records of a stage without one."""
    def bins_of(values, p):
        k, rows = 0, []
        while f"{p}bin{k}.count" in values:
            c = values[f"{p}bin{k}.count"] or 0.0
            e = values[f"{p}bin{k}.mean_abs_error"]
            b = values[f"{p}bin{k}.mean_scale"]
            rows.append((c, c * e if c else 0.0, c * b if c else 0.0))
            k += 1
        return np.array(rows, dtype=float).reshape(-1, 3)

    summary = {r["stage"]: bins_of(r["values"], "pixel." + prefix) for r in records if r.get("summary")}
    summary = {s: v for s, v in summary.items() if len(v)}
    per_frame = {}
    for r in records:
        if r.get("summary") or r["stage"] in summary:
            continue
        v = bins_of(r["values"], prefix)
        if len(v):
            per_frame[r["stage"]] = per_frame.get(r["stage"], 0) + v
    stages = {**summary, **per_frame}
    if not stages:
        sys.exit(f"no eval.depth calibration bins ({prefix}bin<k>.*) in the run: does its network output a "
                 "Laplace scale, and is eval.depth's use_confidence on?")
    sizes = {len(v) for v in stages.values()}
    if len(sizes) != 1:
        sys.exit(f"the eval stages use different bin counts ({sorted(sizes)}); give them the same bins")
    return sum(stages.values()), sorted(stages)


SYNTHETIC_PIPELINE = os.path.join(REPO, "pipelines", "depth_eval_synthetic.yaml")


def generated_runs(first, last, views):
    """The overrides of each synthetic calibration run (one world); seeds must be train seeds, and
    get their family as in make_dataset.py."""
    from make_dataset import split_range, train_world  # noqa: E402
    lo, hi = split_range("train")
    if not lo <= first <= last <= hi:
        sys.exit(f"--generated {first} {last}: expected train-split seeds within {lo}-{hi} (configs/splits.yaml)")
    if views < 1:
        sys.exit(f"--views {views}: expected at least 1")
    worlds = [train_world(s - lo) for s in range(first, last + 1)]
    return [[f"+views.params.generator={family}", f"vars.world_seed={seed}", f"vars.views={views}"]
            for family, seed in worlds]


def gaps(sums, scale=None):
    """ECE (count-weighted |mean|e| - mean b|, m) and max mean|e|/mean b over bins with >= 1 %."""
    c, e, b = sums.T
    if scale is not None:
        b = b * scale
    n = c.sum()
    ece = np.abs(e - b).sum() / n
    big = (c >= 0.01 * n) & (b > 0)
    return ece, (e[big] / b[big]).max() if big.any() else float("nan")


def fit(sums, min_fraction):
    """Centres, factors and the used-bin mask."""
    c, e, b = sums.T
    used = (c >= min_fraction * c.sum()) & (c > 0) & (e > 0) & (b > 0)
    centre = np.divide(b, c, out=np.zeros_like(b), where=c > 0)
    factor = np.divide(e, b, out=np.zeros_like(e), where=b > 0)
    return centre, factor, used


def number(v):
    return f"{v:.5g}"


def calibration_block(fitted_on, centres, factors, newline):
    lines = ["calibration:",
             "  fitted_on: " + json.dumps(fitted_on),
             "  b: [" + ", ".join(number(v) for v in centres) + "]",
             "  scale: [" + ", ".join(number(v) for v in factors) + "]"]
    return newline.join(lines) + newline


def replace_block(text, block, key="calibration"):
    """`text` with its top-level `key:` block (that line and the indented lines after it)
    replaced by `block` ("" removes it), or with `block` appended when it has none."""
    lines = text.splitlines(keepends=True)
    start = next((i for i, l in enumerate(lines) if re.match(rf"{key}\s*:", l)), None)
    if start is None:
        newline = "\r\n" if "\r\n" in text else "\n"
        return text + ("" if text == "" or text.endswith("\n") else newline) + block
    end = start + 1
    while end < len(lines) and (lines[end][:1] in (" ", "\t") or lines[end].strip() == ""):
        end += 1
    while end > start + 1 and lines[end - 1].strip() == "":  # blank lines after it stay
        end -= 1
    return "".join(lines[:start]) + block + "".join(lines[end:])


def write_atomic(path, text):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(path) + ".")
    try:
        with os.fdopen(fd, "w", newline="") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, os.stat(path).st_mode & 0o7777 if os.path.exists(path) else 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def print_table(sums, centre, factor, used):
    c = sums[:, 0]
    n = c.sum()
    print(f"\n| bin | pixels | share | mean b [m] | mean abs error [m] | ratio | used |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: | :---: |")
    for k in range(len(c)):
        if c[k] == 0:
            print(f"| {k} | 0 | 0 % | - | - | - | no |")
            continue
        mean_e = sums[k, 1] / c[k]
        print(f"| {k} | {int(c[k])} | {100 * c[k] / n:.2f} % | {centre[k]:.4f} | {mean_e:.4f} | "
              f"{factor[k]:.3f} | {'yes' if used[k] else 'no'} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--card", default=os.path.join(REPO, "models", "augplan_completion.yaml"),
                    help="model card to calibrate (its calibration block is rewritten)")
    ap.add_argument("--model", help="ONNX model (default: the one the card names)")
    ap.add_argument("--binary", default=os.path.join(REPO, "build", "bin", "augplan"), help="augplan executable")
    ap.add_argument("--pipeline", default=None,
                    help="pipeline to run; it must take vars model, card and calibration (none / card) "
                         "(default: pipelines/depth_calibration_real.yaml)")
    ap.add_argument("--splits", default=SPLITS,
                    help="real_splits.yaml whose calibration segments set the default pipeline's frames")
    ap.add_argument("--output-dir", default=os.path.join(REPO, "out", "calibration"), help="run folder")
    ap.add_argument("--pixels", choices=["unobserved", "all"], default="unobserved",
                    help="pixels to fit on: unobserved (not in the sparse input; default) or all")
    ap.add_argument("--min-fraction", type=float, default=0.005, help="bins with fewer pixels are not fitted")
    ap.add_argument("--fitted-on", help="text for calibration.fitted_on (default: the segments and the date)")
    ap.add_argument("--generated", type=int, nargs=2, metavar=("FIRST", "LAST"),
                    help="fit on generated train-split worlds FIRST..LAST (simulated sensors) instead of the real segments")
    ap.add_argument("--views", type=int, default=10, help="views per generated world (--generated)")
    ap.add_argument("--dry-run", action="store_true", help="print the block, leave the card alone")
    ap.add_argument("--check", action="store_true", help="after writing, run again with the calibration applied")
    a = ap.parse_args()

    card = os.path.abspath(a.card)
    if not os.path.isfile(card):
        sys.exit(f"card '{a.card}' not found")
    if not os.access(a.binary, os.X_OK):
        sys.exit(f"augplan binary '{a.binary}' not found (build it, or give --binary)")
    model = os.path.abspath(a.model) if a.model else card_model(card)
    prefix = "calib_unobserved." if a.pixels == "unobserved" else "calib."
    described = []
    if a.generated:
        # One run per world; the network stage of depth_eval_synthetic.yaml is told the card and
        # the calibration mode directly.
        if a.pipeline is not None:
            sys.exit("--generated runs pipelines/depth_eval_synthetic.yaml; give no --pipeline with it")
        a.pipeline = SYNTHETIC_PIPELINE
        runs = generated_runs(a.generated[0], a.generated[1], a.views)
        overrides = [f"vars.model={model}", f"network.params.card={card}"]
        mode = lambda m: [f"network.params.calibration={m}"]  # noqa: E731
        described.append(f"generated train-split worlds {a.generated[0]}-{a.generated[1]} x {a.views} views")
    else:
        a.pipeline = a.pipeline or DEFAULT_PIPELINE
        with open(a.pipeline) as f:
            pipeline_text = f.read()
        segments = split_segments("calibration", a.splits)
        if not segments:
            sys.exit(f"{a.splits}: no calibration segments")
        overrides = [f"vars.model={model}", f"vars.card={card}"]
        for source, (first, last) in sorted(segments.items()):
            var = SEGMENT_VARS.get(source)
            if var and f"${{{var}_start}}" in pipeline_text:  # the pipeline plays this source
                overrides += [f"vars.{var}_start={first}", f"vars.{var}_frames={last - first + 1}"]
                described.append(f"{source} frames {first}-{last}")
        runs = [[]]
        mode = lambda m: [f"vars.calibration={m}"]  # noqa: E731

    def run_all(folder, m):
        """Records of every run, and the pooled bins."""
        all_records, total, stages = [], None, []
        for k, extra in enumerate(runs):
            out = os.path.join(a.output_dir, folder, str(k)) if len(runs) > 1 else os.path.join(a.output_dir, folder)
            records = run_pipeline(a.binary, a.pipeline, out, overrides + extra + mode(m))
            if a.generated:  # only the network's evaluation (the others have no Laplace scale)
                records = [r for r in records if r["stage"] == "eval_network"]
            sums_k, stages_k = pooled_bins(records, prefix)
            total = sums_k if total is None else total + sums_k
            stages = sorted(set(stages) | set(stages_k))
            all_records += records
        return all_records, total, stages

    records, sums, stages = run_all("raw", "none")
    centre, factor, used = fit(sums, a.min_fraction)
    if not used.any():
        sys.exit("no bin holds enough pixels to fit")
    print(f"pooled {int(sums[:, 0].sum())} {a.pixels} pixels of {', '.join(stages)}")
    print_table(sums, centre, factor, used)
    ece, ratio = gaps(sums)
    print(f"\nraw b: ece {ece:.4f} m, ratio_max {ratio:.3f}")

    pipeline_name = os.path.relpath(os.path.abspath(a.pipeline), REPO)
    fitted_on = a.fitted_on or (
        f"{'; '.join(described) or pipeline_name} ({pipeline_name}; {a.pixels} pixels, "
        f"{int(sums[:, 0].sum())} px), {datetime.date.today().isoformat()}")
    with open(card, newline="") as f:
        text = f.read()
    block = calibration_block(fitted_on, centre[used], factor[used], "\r\n" if "\r\n" in text else "\n")
    print("\n" + block, end="")
    if a.dry_run:
        return
    write_atomic(card, replace_block(text, block))
    print(f"wrote the calibration block of {os.path.relpath(card, REPO) if card.startswith(REPO) else card}")

    if a.check:
        checked, after, _ = run_all("calibrated", "card")
        ece2, ratio2 = gaps(after)
        print(f"calibrated b: ece {ece2:.4f} m, ratio_max {ratio2:.3f} (raw: {ece:.4f} m, {ratio:.3f})")
        for r in [] if a.generated else checked:
            if r.get("summary") and f"pixel.{prefix}interval_ece" in r["values"]:
                before = next(x for x in records if x.get("summary") and x["stage"] == r["stage"])
                print(f"  {r['stage']}: interval_ece {before['values'][f'pixel.{prefix}interval_ece']:.4f} -> "
                      f"{r['values'][f'pixel.{prefix}interval_ece']:.4f}")


if __name__ == "__main__":
    main()
