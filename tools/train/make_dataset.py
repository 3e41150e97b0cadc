#!/usr/bin/python3
"""Generates the depth-completion training set: runs pipelines/make_training_set.yaml once per
(layout, world seed) and packs each run's recordings into one compressed .npz.

Seeds (documented in docs/depth-completion.md; evaluation must never use training seeds):
  train: 1..32 on each of four_rooms, industrial_hall, office_corridor (96 worlds)
         + generated worlds (sim world generator, configs/splits.yaml "train" seeds 1000..):
         --generated N worlds spread evenly over apartment, office, house, hall
  val:   801, 802 on each layout, and the first --generated-val validation seeds (2000..) per
         family (monitoring during training only)
  test:  901..903 on each layout, test seeds 3000.. of generated worlds (held out; only the
         evaluation pipelines use them)
Real frames (--real): the train and calibration segments of TUM fr1/rpy in configs/real_splits.yaml
  (pipelines/make_real_training_set.yaml) -> <out>/train/real_tum_train.npz and
  <out>/calibration/real_tum_calibration.npz; validation segments are never read here.

  /usr/bin/python3 tools/train/make_dataset.py --out out/train_data [--seeds 32 --views 32]
  /usr/bin/python3 tools/train/make_dataset.py --out out/train_real --real
"""
import argparse
import os
import shutil
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from aprec import read_images  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
LAYOUTS = ["four_rooms", "industrial_hall", "office_corridor"]
STREAMS = ["truth", "gradient", "uniform", "raw", "raw_cut",
           "gradient_nearest", "uniform_nearest", "raw_nearest", "raw_cut_nearest"]
# A real frame has no raw-sensor model (its raw depth is the target): gradient and uniform inputs.
REAL_STREAMS = ["truth", "gradient", "uniform", "gradient_nearest", "uniform_nearest"]
REAL_SOURCES = {"tum_fr1_rpy_subset": "tum"}  # sources trained on (configs/real_splits.yaml)
VAL_SEEDS = [801, 802]
TEST_SEEDS = [901, 902, 903]
FAMILIES = ["apartment", "office", "house", "hall"]


def split_range(name):
    """(first, last) seeds of a split in configs/splits.yaml (a two-number list per split)."""
    with open(os.path.join(REPO, "configs", "splits.yaml")) as f:
        for line in f:
            if line.startswith(name + ":"):
                a, b = line.split("[", 1)[1].split("]", 1)[0].split(",")
                return int(a), int(b)
    raise RuntimeError(f"configs/splits.yaml has no '{name}' split")


def train_world(i):
    """(family, seed) of the i-th generated world of the train split: seed first + i, families in
    turn, so every seed is used once and every family gets a quarter of the worlds."""
    first, _ = split_range("train")
    return FAMILIES[i % len(FAMILIES)], first + i


def to_mm(depth):
    """float metres -> uint16 millimetres (0 = invalid; beyond 65.5 m is invalid too)."""
    d = np.nan_to_num(depth, nan=0.0, posinf=0.0, neginf=0.0)
    mm = np.round(d * 1000.0)
    mm[(mm < 0) | (mm > 65535)] = 0
    return mm.astype(np.uint16)


def real_segments(split):
    """{source folder: (first, last)} of one use in configs/real_splits.yaml, for the sources
    trained on (REAL_SOURCES)."""
    import real_splits  # needs python3-yaml; only the real-data path does
    return {src: seg for src, seg in real_splits.segments(split).items() if src in REAL_SOURCES}


def run_world(binary, layout, seed, views, out_npz, tmp, threads):
    """One world: a built-in layout name, "gen:<family>" for a generated world of that seed, or
    "real:<folder>" for the real frames seed..views (first, last index) of that folder."""
    if os.path.exists(tmp):
        shutil.rmtree(tmp)
    common = ["--output-dir", tmp, "--threads", str(threads), "--quiet", "--log-level", "warn"]
    if layout.startswith("real:"):
        cmd = [binary, "run", os.path.join(REPO, "pipelines", "make_real_training_set.yaml"),
               f"vars.folder={layout[5:]}", f"vars.start={seed}", f"vars.frames={views - seed + 1}"] + common
    else:
        cmd = [binary, "run", os.path.join(REPO, "pipelines", "make_training_set.yaml"),
               f"vars.world_seed={seed}", f"vars.views={views}"] + common
    if layout.startswith("gen:"):
        cmd.append(f"+views.params.generator={layout[4:]}")
    elif not layout.startswith("real:"):
        cmd.append(f"vars.layout={layout}")
    for attempt in range(3):  # a plugin being relinked by a concurrent build fails to load: retry
        if subprocess.run(cmd).returncode == 0:
            break
        time.sleep(10)
    else:
        raise RuntimeError("pipeline failed 3 times: " + " ".join(cmd))
    arrays = {}
    _, rgb = read_images(os.path.join(tmp, "rgb.aprec"))
    arrays["rgb"] = np.stack([im for _, im in rgb])  # B, G, R uint8
    # Depth streams in mm; a simulated world also gives each truth pixel's material
    # (augplan::Material, 0-4, as uint8).
    packed = [(s, to_mm) for s in (REAL_STREAMS if layout.startswith("real:") else STREAMS)]
    if not layout.startswith("real:"):
        packed.append(("material", lambda im: im.astype(np.uint8)))
    for s, pack in packed:
        _, ims = read_images(os.path.join(tmp, s + ".aprec"))
        if len(ims) != len(rgb):
            raise RuntimeError(f"{tmp}/{s}.aprec has {len(ims)} frames, rgb has {len(rgb)}")
        arrays[s] = np.stack([pack(im) for _, im in ims])
    np.savez_compressed(out_npz, **arrays)
    shutil.rmtree(tmp)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(REPO, "out", "train_data"))
    ap.add_argument("--binary", default=os.path.join(REPO, "build", "bin", "augplan"))
    ap.add_argument("--seeds", type=int, default=32, help="training seeds 1..N per layout")
    ap.add_argument("--views", type=int, default=32, help="views per training world")
    ap.add_argument("--val-views", type=int, default=16)
    ap.add_argument("--layouts", nargs="+", default=LAYOUTS)
    ap.add_argument("--no-val", action="store_true")
    ap.add_argument("--generated", type=int, default=0,
                    help="generated training worlds (train-split seeds, families in turn)")
    ap.add_argument("--generated-first", type=int, default=0,
                    help="index of the first generated world in the train split (a fresh set: "
                         "skip the worlds an earlier training used)")
    ap.add_argument("--generated-views", type=int, default=8, help="views per generated world")
    ap.add_argument("--generated-val", type=int, default=2, help="validation seeds per family")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--real", action="store_true",
                    help="only the real frames: train + calibration segments of configs/real_splits.yaml")
    ap.add_argument("--real-max-frames", type=int, default=0,
                    help="at most this many frames from the start of each real segment (tests); 0 = all")
    args = ap.parse_args()
    t0 = time.time()
    if args.real:
        cap = (lambda a, b: min(b, a + args.real_max_frames - 1)) if args.real_max_frames else (lambda a, b: b)
        jobs = [(split, "real:" + src, a, cap(a, b)) for split in ("train", "calibration")
                for src, (a, b) in real_segments(split).items()]
        args.seeds = args.generated = 0
        args.no_val = True
    else:
        jobs = []
    jobs += [("train", l, s, args.views) for s in range(1, args.seeds + 1) for l in args.layouts]
    train_first, train_last = split_range("train")
    if args.generated_first < 0 or args.generated_first + args.generated > train_last - train_first + 1:
        raise SystemExit(f"--generated-first {args.generated_first} --generated {args.generated}: the "
                         f"train split has only {train_last - train_first + 1} seeds")
    jobs += [("train", "gen:" + family, seed, args.generated_views)
             for family, seed in map(train_world, range(args.generated_first, args.generated_first + args.generated))]
    if not args.no_val:
        jobs += [("val", l, s, args.val_views) for s in VAL_SEEDS for l in args.layouts]
        val_first, _ = split_range("validation")
        if args.generated:
            jobs += [("val", "gen:" + f, val_first + k, args.generated_views)
                     for k in range(args.generated_val) for f in FAMILIES]
    for split, layout, seed, views in jobs:
        folder = os.path.join(args.out, split)
        os.makedirs(folder, exist_ok=True)
        name = (f"real_{REAL_SOURCES[layout[5:]]}_{split}" if layout.startswith("real:")
                else f"{layout.replace(':', '_')}_{seed:04d}")
        npz = os.path.join(folder, name + ".npz")
        if os.path.exists(npz):
            continue
        run_world(args.binary, layout, seed, views, npz, os.path.join(args.out, "_tmp"), args.threads)
    print(f"{len(jobs)} worlds in {time.time() - t0:.0f} s -> {args.out}")


if __name__ == "__main__":
    main()
