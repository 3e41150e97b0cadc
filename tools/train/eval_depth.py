#!/usr/bin/python3
"""Runs the depth-completion evaluation pipelines and prints pooled tables (markdown).

  /usr/bin/python3 tools/train/eval_depth.py [--model models/augplan_completion.onnx] [--out out/depth_eval]

Synthetic: pipelines/depth_eval_synthetic.yaml on every layout x held-out world seed (901-903,
never used for training), pooled pixel-weighted over all runs. Real: pipelines/depth_eval_real.yaml
(the validation segments of configs/real_splits.yaml), per source and pooled per shared source
folder (TUM fr1/rpy, 7-Scenes, Open3D samples = its TUM + NYU frames), with the issue's target
(network RMSE >= 10 % below the nearest fill on each source, REL and delta1 not worse).
Generated worlds (--generated validation|test): the same pipeline on the first --generated-worlds
seeds per family of that split of configs/splits.yaml (validation for choosing a model, test for
reporting); --no-named / --no-real skip the other parts.
Metrics: eval.depth's end-of-run pixel.* values (pixel-weighted), RMSE [m] / REL / delta1 [%].
"""
import argparse
import json
import os
import subprocess
import sys

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
FAMILIES = ["apartment", "office", "house", "hall"]
LAYOUTS = ["four_rooms", "industrial_hall", "office_corridor"]
TEST_SEEDS = [901, 902, 903]
METHODS = ["network", "nearest", "ip_basic"]
SETS = ["", "near.", "unobserved.", "unobserved_near.", "textureless.", "textureless_unobserved_near."]


def run(binary, pipeline, out, overrides):
    cmd = [binary, "run", os.path.join(REPO, "pipelines", pipeline), *overrides, "--output-dir", out,
           "--quiet", "--log-level", "warn"]
    subprocess.run(cmd, check=True)
    with open(os.path.join(out, "metrics.json")) as f:
        return json.load(f)["records"]


def summaries(records):
    """{stage: end-of-run values} for eval.depth stages (the record holding pixel.*)."""
    return {r["stage"]: r["values"] for r in records if "pixel.pixels" in r["values"]}


class Pool:
    """Pixel-weighted pooling of pixel.* summaries over runs."""

    def __init__(self):
        self.acc = {}

    def add(self, v):
        for s in SETS:
            n = v.get(f"pixel.{s}pixels", 0.0)
            if not n:
                continue
            a = self.acc.setdefault(s, [0.0] * 7)
            a[0] += n
            a[1] += n * v[f"pixel.{s}rmse"] ** 2
            a[2] += n * v[f"pixel.{s}rel"]
            a[3] += n * v[f"pixel.{s}delta1"]
            a[4] += n * v.get(f"pixel.{s}bias", float("nan"))
            a[5] += n * v.get(f"pixel.{s}too_far_10cm", float("nan"))
            a[6] += n * v.get(f"pixel.{s}too_near_10cm", float("nan"))

    def get(self, s):
        n, se, rel, d1 = self.acc.get(s, [0] * 7)[:4]
        return None if not n else ((se / n) ** 0.5, rel / n, 100 * d1 / n)

    def placement(self, s):
        """(mean signed error m, % placed > 10 cm too far, % > 10 cm too near) of a set, or None."""
        a = self.acc.get(s)
        return None if not a else (a[4] / a[0], 100 * a[5] / a[0], 100 * a[6] / a[0])


class Calibration:
    """Pools eval.depth's calib.bin<k> summaries (count, mean |e|, mean b) over runs."""

    def __init__(self, prefix="pixel.calib."):
        self.prefix, self.bins = prefix, {}

    def add(self, v):
        k = 0
        while f"{self.prefix}bin{k}.count" in v:
            n = v[f"{self.prefix}bin{k}.count"]
            if n:
                a = self.bins.setdefault(k, [0.0, 0.0, 0.0])
                a[0] += n
                a[1] += n * v[f"{self.prefix}bin{k}.mean_abs_error"]
                a[2] += n * v[f"{self.prefix}bin{k}.mean_scale"]
            k += 1

    def rows(self):
        """[(bin, count, mean |e| m, mean b m)] and the count-weighted mean gap |mean |e| - mean b|."""
        out = [(k, int(n), e / n, b / n) for k, (n, e, b) in sorted(self.bins.items())]
        total = sum(r[1] for r in out)
        gap = sum(r[1] * abs(r[2] - r[3]) for r in out) / total if total else float("nan")
        return out, gap


def fmt(t):
    return "—" if t is None else f"{t[0]:.3f} / {t[1]:.3f} / {t[2]:.1f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=os.path.join(REPO, "build", "bin", "augplan"))
    ap.add_argument("--model", default=os.path.join(REPO, "models", "augplan_completion.onnx"))
    ap.add_argument("--out", default=os.path.join(REPO, "out", "depth_eval"))
    ap.add_argument("--views", type=int, default=20)
    ap.add_argument("--generated", choices=["validation", "test"], default=None,
                    help="also evaluate on generated worlds of this split")
    ap.add_argument("--generated-worlds", type=int, default=3, help="worlds per family")
    ap.add_argument("--no-named", action="store_true", help="skip the built-in layouts")
    ap.add_argument("--no-real", action="store_true", help="skip the real frames")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="extra override for the synthetic runs (repeatable), e.g. stages.network.params.downscale=2")
    args = ap.parse_args()
    model = os.path.abspath(args.model)
    rows = []
    synth = {m: Pool() for m in METHODS}
    calib = {"synthetic": Calibration(), "real": Calibration(),
             # The pixels the network predicts: with keep_measured a measured pixel's error is 0
             # against the same sensor whatever b says, so the calibration target uses these.
             "real, unobserved pixels": Calibration("pixel.calib_unobserved."),
             # Pixels on textureless paint (synthetic only: the camera's material labels), where
             # the gradient sparsifier leaves the network the least to go on.
             "synthetic, textureless pixels": Calibration("pixel.calib_textureless.")}
    if args.generated:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        from make_dataset import split_range  # noqa: E402
        first, last = split_range(args.generated)
        gen = {m: Pool() for m in METHODS}
        for family in FAMILIES:
            per_family = {m: Pool() for m in METHODS}
            for seed in range(first, min(last, first + args.generated_worlds - 1) + 1):
                out = os.path.join(args.out, f"generated_{family}_{seed}")
                s = summaries(run(args.binary, "depth_eval_synthetic.yaml", out,
                                  [f"+views.params.generator={family}", f"vars.world_seed={seed}",
                                   f"vars.views={args.views}", f"vars.model={model}", *args.set]))
                calib["synthetic"].add(s["eval_network"])
                calib["synthetic, textureless pixels"].add(s["eval_network"])
                for m in METHODS:
                    gen[m].add(s[f"eval_{m}"])
                    per_family[m].add(s[f"eval_{m}"])
            for m in METHODS:
                rows.append((m, f"generated {family} ({args.generated} seeds {first}-{first + args.generated_worlds - 1})",
                             per_family[m]))
        for m in METHODS:
            rows.append((m, f"generated, all {args.generated} worlds", gen[m]))
    for layout in ([] if args.no_named else LAYOUTS):
        per_layout = {m: Pool() for m in METHODS}
        for seed in TEST_SEEDS:
            out = os.path.join(args.out, f"synthetic_{layout}_{seed}")
            s = summaries(run(args.binary, "depth_eval_synthetic.yaml", out,
                              [f"vars.layout={layout}", f"vars.world_seed={seed}", f"vars.views={args.views}",
                               f"vars.model={model}", *args.set]))
            calib["synthetic"].add(s["eval_network"])
            calib["synthetic, textureless pixels"].add(s["eval_network"])
            for m in METHODS:
                synth[m].add(s[f"eval_{m}"])
                per_layout[m].add(s[f"eval_{m}"])
        for m in METHODS:
            rows.append((m, f"synthetic {layout} (seeds 901-903)", per_layout[m]))
    if not args.no_named:
        for m in METHODS:
            rows.append((m, "synthetic, all held-out worlds", synth[m]))
    s = {} if args.no_real else summaries(run(args.binary, "depth_eval_real.yaml", os.path.join(args.out, "real"),
                                              [f"vars.model={model}"]))
    sources = [("TUM fr1/rpy validation (frames 196-231)", ["fr1"]),
               ("7-Scenes redkitchen validation (frames 25-49)", ["s7"]),
               ("Open3D samples: TUM + NYU raw (2 frames)", ["tum", "nyu"])]
    singles = [("tum", "Open3D TUM (1 frame)"), ("nyu", "Open3D NYU-Depth-v2 raw (1 frame)")]
    targets = []
    for name, prefixes in ([] if args.no_real else sources):
        pools = {m: Pool() for m in METHODS}
        for prefix in prefixes:
            calib["real"].add(s[f"{prefix}_eval_network"])
            calib["real, unobserved pixels"].add(s[f"{prefix}_eval_network"])
            for m in METHODS:
                pools[m].add(s[f"{prefix}_eval_{m}"])
        for m in METHODS:
            rows.append((m, name, pools[m]))
        net, near = pools["network"].get(""), pools["nearest"].get("")
        gain = 1.0 - net[0] / near[0]
        ok = gain >= 0.10 and net[1] <= near[1] and net[2] >= near[2]
        targets.append(f"{name}: RMSE {net[0]:.3f} vs nearest {near[0]:.3f} ({-100 * gain:+.1f} %), REL "
                       f"{net[1]:.3f} vs {near[1]:.3f}, delta1 {net[2]:.1f} vs {near[2]:.1f} -> "
                       f"{'met' if ok else 'NOT met'}")
    for prefix, name in ([] if args.no_real else singles):
        for m in METHODS:
            p = Pool()
            p.add(s[f"{prefix}_eval_{m}"])
            rows.append((m, name, p))
    print("| method | data | all | near (≤ 6 m) | unobserved |")
    print("|---|---|---|---|---|")
    result = []
    for m, name, p in rows:
        print(f"| complete.{m} | {name} | {fmt(p.get(''))} | {fmt(p.get('near.'))} | {fmt(p.get('unobserved.'))} |")
        result.append({"method": m, "data": name, **{(k or "all."): p.get(k) for k in SETS}})
    # Which way the predicted surfaces are wrong where the input had nothing, within 6 m: the
    # surfaces a planner flies past (placed too far = free space where there is an obstacle).
    print("\n| method | data | unobserved ≤ 6 m: bias (m) / > 10 cm too far (%) / > 10 cm too near (%) |")
    print("|---|---|---|")
    for m, name, p in rows:
        b = p.placement("unobserved_near.")
        print(f"| complete.{m} | {name} | {'—' if b is None else f'{b[0]:+.3f} / {b[1]:.1f} / {b[2]:.1f}'} |")
    # The same on textureless paint (synthetic frames: sim.rgbd_camera's material labels).
    print("\n| method | data | textureless: RMSE / REL / delta1 | textureless, unobserved ≤ 6 m: RMSE / REL / delta1 "
          "| the same: bias (m) / > 10 cm too far (%) / > 10 cm too near (%) |")
    print("|---|---|---|---|---|")
    for m, name, p in rows:
        if p.get("textureless.") is None:
            continue
        b = p.placement("textureless_unobserved_near.")
        print(f"| complete.{m} | {name} | {fmt(p.get('textureless.'))} | {fmt(p.get('textureless_unobserved_near.'))} | "
              f"{'—' if b is None else f'{b[0]:+.3f} / {b[1]:.1f} / {b[2]:.1f}'} |")
    if targets:
        print("\ntarget (network RMSE >= 10 % below nearest, REL and delta1 not worse), per real source:")
        for t in targets:
            print("  " + t)
    # Calibration of the network's Laplace scale b: for a calibrated Laplace, mean |e| = mean b per bin.
    calibration = {}
    for name, c in calib.items():
        bins, gap = c.rows()
        if not bins:  # e.g. --no-real: no pixels, so nothing to judge (not "met")
            continue
        calibration[name] = {"bins": bins, "mean_gap": gap}
        total = sum(r[1] for r in bins)
        big = [e / b for k, n, e, b in bins if total and n >= 0.01 * total]
        within = all(1 / 1.3 <= r <= 1.3 for r in big)
        calibration[name]["ratio_range"] = [min(big), max(big)] if big else None
        print(f"\ncalibration, {name}: mean gap {gap:.3f} m; mean |e| / mean b in the bins with >= 1 % "
              f"of the pixels: {min(big) if big else float('nan'):.2f} to {max(big) if big else float('nan'):.2f} "
              f"(target within 1.3x: {'met' if within else 'NOT met'})")
        print("| b bin | pixels | mean abs error (m) | mean b (m) | ratio |")
        print("|---|---|---|---|---|")
        for k, n, e, b in bins:
            print(f"| {k} | {n} | {e:.3f} | {b:.3f} | {e / b:.2f} |")
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump({"rows": result, "calibration": calibration, "real_targets": targets}, f, indent=1)


if __name__ == "__main__":
    main()
