#!/usr/bin/python3
"""Trains tools/train/model.py on the frames of tools/train/make_dataset.py and exports ONNX.

Recipe (Fehr, Taubner et al. where it fits a CPU budget): residual over the nearest-fill prior
plus a per-pixel Laplace scale b, loss = L1 + Laplace NLL (|e|/b + log b) in metres over pixels
with valid truth; horizontal flip p = 0.5; brightness / contrast / saturation jitter in
[0.6, 1.4]; Adam, weight decay 1e-4, step LR (x0.3 at 60 % and 85 % of the steps); random crops.
Input mix per sample: gradient sparsifier + Kinect noise (the paper), uniform samples, the raw
sensor model, raw cut at 10 m.

  /usr/bin/python3 tools/train/train.py --data out/train_data --minutes 25 --out models
  /usr/bin/python3 tools/train/train.py --data DIR --smoke --steps 30
      (CI: trains on one fixed batch and asserts that its loss falls; exports nothing)
"""
import argparse
import glob
import json
import os
import sys
import time

import numpy as np
import torch
import torch.nn.functional as F

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from model import CompletionNet, count_params  # noqa: E402
import downscale as ds  # noqa: E402
import onnx_weights  # noqa: E402

Z_MAX = 10.0  # m, scale of the depth channels (card z_max)
MEAN = np.array([0.485, 0.456, 0.406], np.float32)  # R, G, B (ImageNet)
STD = np.array([0.229, 0.224, 0.225], np.float32)
INPUTS = {"gradient": 0.5, "uniform": 0.15, "raw": 0.2, "raw_cut": 0.15}
# Real frames (make_dataset.py --real) have no raw-sensor model: the paper's gradient input, and
# uniform samples for robustness.
REAL_INPUTS = {"gradient": 0.7, "uniform": 0.3}
# Colour robustness (issue 16): with COLOUR_SHIFT_PX the colour crop is taken up to that many pixels
# away from the depth crop (colour not registered to depth, as on 7-Scenes and raw NYU); colour
# dropout sets the normalised colour channels to 0 = the card's channel mean, which is what
# complete.network feeds in its colour-free mode (card input.colour_free).
COLOUR_SHIFT_PX = 8
TRUTH_MAX = 30.0  # m: farther truth is not trained on
# Per-pixel loss weight min(1, NEAR_WEIGHT_RANGE / z): full weight up to 3 m, then the error counts
# relative to depth. With plain metres the few far pixels of the 30 m hall dominated the loss and
# the first model learned "beyond the 6 m cut is far" (it pushed a NYU room seen through a door
# from 6-8 m to > 8 m). The weight does not move the NLL's optimum b for a pixel (still E|e|).
NEAR_WEIGHT_RANGE = 3.0
# --far-penalty W: within FAR_PENALTY_RANGE of the camera an over-estimate (the surface predicted
# farther than it is) counts W times in the L1 term. Why: the online study's collisions at
# textureless surfaces (docs/results.md) are surfaces the completion placed too far - free space
# where there is a wall - while one placed too near costs only a detour. Alone, that L1 has its
# optimum at the 1/(1+W) quantile; with the symmetric Laplace NLL beside it, between that and the
# median.
FAR_PENALTY_RANGE = 3.0
# --textureless-weight W: pixels of textureless paint (augplan::Material 2, make_dataset.py's
# `material` stream) that have no input sample count W times in the loss. Why: the gradient
# sparsifier finds no edges on a uniform wall, so the network must extrapolate across it, and that
# is where it is most often too far (docs/depth-completion.md, "textureless") and where the online
# study's augmented collisions sit (docs/results.md). A weight per pixel does not move that pixel's
# optimum of b.
TEXTURELESS = 2
# Where tensors live: the CPU (always works), or a CUDA GPU when one is lent (--device). Set once in
# main(); the data stays in numpy on the host, each batch is copied over.
DEVICE = torch.device("cpu")


def load_split(folder, inputs=INPUTS):
    files = sorted(glob.glob(os.path.join(folder, "*.npz")))
    if not files:
        raise SystemExit(f"no .npz files in {folder} (run tools/train/make_dataset.py)")
    keys = ["rgb", "truth"] + [k for s in inputs for k in (s, s + "_nearest")]
    # Optional streams are loaded only when every file has one (frames made before make_dataset.py
    # recorded the material have none; --textureless-weight then refuses to run).
    optional = ["material"]
    # Shapes and dtypes from the arrays' .npy headers: nothing is decompressed twice.
    counts, shapes, dtypes = [], {}, {}
    for f in files:
        with np.load(f) as z:
            optional = [k for k in optional if k + ".npy" in z.zip.namelist()]
            for k in keys + optional:
                with z.zip.open(k + ".npy") as member:
                    major, _ = np.lib.format.read_magic(member)
                    read = np.lib.format.read_array_header_1_0 if major == 1 else np.lib.format.read_array_header_2_0
                    shape, _, dtype = read(member)
                shapes[k], dtypes[k] = shape[1:], dtype
            counts.append(shape[0])
    keys += optional
    # Preallocated, filled file by file: the set is several GB, a list + concatenate would double it.
    out = {k: np.empty((sum(counts),) + shapes[k], dtypes[k]) for k in keys}
    at = 0
    for f, n in zip(files, counts):
        with np.load(f) as z:
            for k in keys:
                out[k][at:at + n] = z[k]
        at += n
    return out, files


def add_downscaled(data, inputs, f):
    """For --downscale f: each input stream at 1/f as complete.network builds it from the whole
    frame (`<s>_small`: each f x f cell's nearest valid sample; `<s>_small_nearest`: its nearest
    fill). The full-resolution `<s>_nearest` stays: the upsampled residual is added to it."""
    t0 = time.time()
    for s in inputs:
        data[s + "_small"] = ds.pool_nearest_valid(data[s], f)
        data[s + "_small_nearest"] = ds.nearest_fill(data[s + "_small"])
    print(f"downscale {f}: {len(inputs)} input streams of {len(data['truth'])} frames in {time.time() - t0:.0f} s",
          flush=True)


def make_input(bgr, sparse_m, prior_m, colour_kept=None):
    """Network tensor (N, 6, H, W) from BGR uint8 (N, H, W, 3) and metres (N, H, W); samples
    whose colour_kept is False get normalised colour 0 (colour dropout / colour-free mode)."""
    rgb = bgr[..., ::-1].astype(np.float32) / 255.0
    rgb = (rgb - MEAN) / STD
    if colour_kept is not None:
        rgb = rgb * np.asarray(colour_kept, np.float32)[:, None, None, None]
    mask = (sparse_m > 0).astype(np.float32)
    x = np.concatenate([rgb.transpose(0, 3, 1, 2), (sparse_m / Z_MAX)[:, None], mask[:, None],
                        (prior_m / Z_MAX)[:, None]], 1)
    return torch.from_numpy(np.ascontiguousarray(x, dtype=np.float32)).to(DEVICE)


def jitter(bgr, rng):
    """Brightness, contrast, saturation factors uniform in [0.6, 1.4] (float out, 0..255)."""
    x = bgr.astype(np.float32)
    x *= rng.uniform(0.6, 1.4)
    grey = x.mean()
    x = (x - grey) * rng.uniform(0.6, 1.4) + grey
    g = (0.114 * x[..., 0] + 0.587 * x[..., 1] + 0.299 * x[..., 2])[..., None]
    x = (x - g) * rng.uniform(0.6, 1.4) + g
    return np.clip(x, 0, 255)


def blur(x, sigma):
    """Separable Gaussian blur of an (H, W, 3) float image (edge padding), sigma in pixels."""
    r = max(1, int(np.ceil(2.5 * sigma)))
    k = np.exp(-0.5 * (np.arange(-r, r + 1) / sigma) ** 2)
    k /= k.sum()
    p = np.pad(x, ((r, r), (0, 0), (0, 0)), mode="edge")
    x = sum(k[i] * p[i:i + x.shape[0]] for i in range(2 * r + 1))
    p = np.pad(x, ((0, 0), (r, r), (0, 0)), mode="edge")
    return sum(k[i] * p[:, i:i + x.shape[1]] for i in range(2 * r + 1))


def photometric(bgr, rng):
    """Photometric randomization against the synthetic-to-real gap (issue: generalization):
    exposure (gain and gamma), white-balance shift per channel, brightness/contrast/saturation,
    an illumination gradient across the crop (lighting the renderer's point lights do not vary),
    defocus/motion-like blur and sensor noise. Each draw comes from the training seed's rng."""
    x = jitter(bgr, rng) / 255.0
    x = x ** rng.uniform(0.7, 1.4)                                   # exposure curve (gamma)
    x = x * rng.uniform(0.85, 1.15, size=3)                          # white balance, B G R
    if rng.random() < 0.5:                                           # illumination gradient
        h, w = x.shape[:2]
        gy, gx = np.mgrid[0:h, 0:w].astype(np.float32)
        d = rng.normal(size=2)
        d /= np.linalg.norm(d) + 1e-9
        ramp = ((gy / h - 0.5) * d[0] + (gx / w - 0.5) * d[1])[..., None]
        x = x * (1.0 + rng.uniform(-0.6, 0.6) * ramp)
    x = np.clip(x, 0.0, 1.0) * 255.0
    if rng.random() < 0.3:
        x = blur(x, rng.uniform(0.5, 1.5))
    if rng.random() < 0.5:                                           # read + shot noise
        sigma = rng.uniform(1.0, 8.0)
        x = x + rng.normal(size=x.shape).astype(np.float32) * sigma * np.sqrt(np.maximum(x, 1.0) / 128.0)
    return np.clip(x, 0, 255)


def sample_batch(data, rng, batch, crop_h, crop_w, real=None, real_fraction=0.0,
                 colour_dropout=0.0, colour_shift=0.0, downscale=1):
    """A batch of random crops: each sample from the real frames with probability real_fraction
    (else synthetic), its input stream drawn by INPUTS / REAL_INPUTS; with colour_shift its colour
    crop is offset by up to COLOUR_SHIFT_PX, with colour_dropout its colour is dropped.
    Returns the model's inputs (colour, sparse, prior: at 1/downscale of the crop), the truth, the
    colour-kept flags, the full-resolution prior the residual is added to and the mask of
    textureless pixels without input (all False where the frames have no material stream)."""
    f = downscale
    hs, ws = crop_h // f, crop_w // f
    bgr = np.empty((batch, hs, ws, 3), np.float32)
    sp = np.empty((batch, hs, ws), np.float32)
    pr = np.empty_like(sp)
    gt = np.empty((batch, crop_h, crop_w), np.float32)
    pr_full = np.empty_like(gt)
    hidden_tl = np.zeros(gt.shape, bool)
    kept = np.ones(batch, bool)
    streams = {False: (data, list(INPUTS), np.array(list(INPUTS.values()))),
               True: (real, list(REAL_INPUTS), np.array(list(REAL_INPUTS.values())))}
    for i in range(batch):
        d, names, probs = streams[real is not None and rng.random() < real_fraction]
        n, H, W = d["truth"].shape
        fr = rng.integers(n)
        src = names[rng.choice(len(names), p=probs)]
        # At 1/f the crop starts on a cell boundary, so its cells are the whole frame's cells.
        y0, x0 = f * rng.integers((H - crop_h) // f + 1), f * rng.integers((W - crop_w) // f + 1)
        win = (fr, slice(y0, y0 + crop_h), slice(x0, x0 + crop_w))
        small = (fr, slice(y0 // f, y0 // f + hs), slice(x0 // f, x0 // f + ws))
        cy, cx = y0, x0
        if colour_shift > 0 and rng.random() < colour_shift:  # misregistered colour
            cy = int(np.clip(y0 + rng.integers(-COLOUR_SHIFT_PX, COLOUR_SHIFT_PX + 1), 0, H - crop_h))
            cx = int(np.clip(x0 + rng.integers(-COLOUR_SHIFT_PX, COLOUR_SHIFT_PX + 1), 0, W - crop_w))
        colour = d["rgb"][fr, cy:cy + crop_h, cx:cx + crop_w]
        b, t, pf = photometric(colour, rng), d["truth"][win], d[src + "_nearest"][win]
        h = (d["material"][win] == TEXTURELESS) & (d[src][win] == 0) if "material" in d else np.zeros(t.shape, bool)
        if f > 1:
            b = ds.area_mean(b[None], f)[0]
            s, p = d[src + "_small"][small], d[src + "_small_nearest"][small]
        else:
            s, p = d[src][win], pf
        if rng.random() < 0.5:  # horizontal flip (the nearest fill commutes with it)
            b, s, p, t, pf, h = b[:, ::-1], s[:, ::-1], p[:, ::-1], t[:, ::-1], pf[:, ::-1], h[:, ::-1]
        bgr[i], sp[i], pr[i], gt[i], pr_full[i] = b, s * 1e-3, p * 1e-3, t * 1e-3, pf * 1e-3
        hidden_tl[i] = h
        kept[i] = not (colour_dropout > 0 and rng.random() < colour_dropout)
    return bgr, sp, pr, gt, kept, pr_full, hidden_tl


def upsampled(t, f):
    """An (N, C, h, w) model output at f times its size, bilinear with cv::INTER_LINEAR's half-pixel
    centres, as complete.network resizes it (f = 1: unchanged)."""
    return t if f == 1 else F.interpolate(t, scale_factor=f, mode="bilinear", align_corners=False)


def with_prior(prior_m, residual, f):
    """Depth (m): the model's residual (units of Z_MAX, at 1/f) upsampled onto the prior (m)."""
    return torch.from_numpy(np.ascontiguousarray(prior_m, dtype=np.float32)).to(DEVICE)[:, None] + upsampled(residual, f) * Z_MAX


def forward(model, x, prior_m, downscale=1):
    """Depth (m) and b at the resolution of prior_m: with downscale f the model ran at 1/f."""
    residual, b = model(x)
    return with_prior(prior_m, residual, downscale), upsampled(b, downscale)


def loss_fn(pred, b, gt_m, weighting="relative", far_penalty=1.0, textureless=None, textureless_weight=1.0):
    """L1 + Laplace NLL over valid truth; textureless (bool, like gt_m) marks the pixels that
    count textureless_weight times (TEXTURELESS)."""
    gt = torch.from_numpy(gt_m).to(DEVICE)[:, None]
    valid = (gt > 0) & (gt <= TRUTH_MAX)
    signed = (pred - gt)[valid]
    e = signed.abs()
    bb = b[valid]
    z = gt[valid]
    w = (NEAR_WEIGHT_RANGE / z.clamp(min=NEAR_WEIGHT_RANGE)) if weighting == "relative" else torch.ones_like(z)
    if textureless is not None and textureless_weight != 1.0:
        tl = torch.from_numpy(np.ascontiguousarray(textureless)).to(DEVICE)[:, None][valid]
        w = w * (1.0 + (textureless_weight - 1.0) * tl.float())
    w = w / w.mean()
    l1_terms = e
    if far_penalty != 1.0:
        l1_terms = e + (far_penalty - 1.0) * (signed.clamp(min=0) * (z <= FAR_PENALTY_RANGE))
    l1 = (w * l1_terms).mean()
    nll = (w * (e / bb + torch.log(bb))).mean()
    return l1 + nll, e.mean().item()


def train_mode(model, freeze_bn):
    """Training mode; with freeze_bn the BatchNorms keep using (and no longer update) their
    running statistics: required after --init-onnx, whose BatchNorms carry the folded statistics
    (onnx_weights.py), and the usual choice when fine-tuning with batches of 8."""
    model.train()
    if freeze_bn:
        for m in model.modules():
            if isinstance(m, torch.nn.BatchNorm2d):
                m.eval()


def predict_frames(model, bgr, sp_small, pr_small, pr_full, colour_kept, downscale):
    """Depth (m) of whole frames as complete.network computes it: the model's input at 1/downscale
    (sp_small, pr_small: the `*_small` streams; the frames themselves at 1), padded to a multiple of
    16 by repeating the first and last rows and columns, centred; the residual upsampled
    bilinearly and added to the full-resolution prior pr_full."""
    f = downscale
    x = make_input(ds.area_mean(bgr, f) if f > 1 else bgr, sp_small, pr_small, colour_kept)
    h, w = x.shape[2:]
    ph, pw = -h % 16, -w % 16
    x = F.pad(x, (pw // 2, pw - pw // 2, ph // 2, ph - ph // 2), mode="replicate")
    residual, _ = model(x)
    residual = residual[:, :, ph // 2:ph // 2 + h, pw // 2:pw // 2 + w]
    return with_prior(pr_full, residual, f)[:, 0].cpu().numpy()


def evaluate(model, data, max_frames=96, freeze_bn=False, colour=True, downscale=1):
    """Pixel-weighted RMSE / MAE (m) over valid truth <= TRUTH_MAX, full frames, gradient input;
    colour=False evaluates the colour-free mode (normalised colour 0)."""
    model.eval()
    se = ae = cnt = rel = 0.0
    se_prior = ae_prior = rel_prior = 0.0
    se_near = cnt_near = se_prior_near = 0.0
    bias_hidden = cnt_hidden = far_hidden = 0.0  # unobserved pixels with truth <= FAR_PENALTY_RANGE
    bias_tl = cnt_tl = far_tl = 0.0  # the textureless ones among them (frames with a material stream)
    n = len(data["truth"])
    frames = np.unique(np.linspace(0, n - 1, min(max_frames, n)).round().astype(int))  # spread over all worlds
    with torch.no_grad():
        for i in range(0, len(frames), 8):
            sl = frames[i:i + 8]
            sp, pr = data["gradient"][sl] * 1e-3, data["gradient_nearest"][sl] * 1e-3
            gt = data["truth"][sl] * 1e-3
            kept = None if colour else np.zeros(len(sl), bool)
            if downscale > 1:
                sp_in, pr_in = data["gradient_small"][sl] * 1e-3, data["gradient_small_nearest"][sl] * 1e-3
            else:
                sp_in, pr_in = sp, pr
            pred = predict_frames(model, data["rgb"][sl], sp_in, pr_in, pr, kept, downscale)
            pred = np.where(sp > 0, sp, pred)  # keep_measured, as complete.network
            v = (gt > 0) & (gt <= TRUTH_MAX)
            e, ep = (pred - gt)[v], (pr - gt)[v]
            se += float((e ** 2).sum()); ae += float(np.abs(e).sum()); cnt += e.size
            rel += float((np.abs(e) / gt[v]).sum())
            se_prior += float((ep ** 2).sum()); ae_prior += float(np.abs(ep).sum())
            rel_prior += float((np.abs(ep) / gt[v]).sum())
            near = (gt > 0) & (gt <= 6.0)
            se_near += float(((pred - gt)[near] ** 2).sum()); cnt_near += int(near.sum())
            se_prior_near += float(((pr - gt)[near] ** 2).sum())
            hidden = (gt > 0) & (gt <= FAR_PENALTY_RANGE) & (sp <= 0)
            d = (pred - gt)[hidden]
            bias_hidden += float(d.sum()); cnt_hidden += d.size; far_hidden += float((d > 0.1).sum())
            if "material" in data:
                d = (pred - gt)[hidden & (data["material"][sl] == TEXTURELESS)]
                bias_tl += float(d.sum()); cnt_tl += d.size; far_tl += float((d > 0.1).sum())
    train_mode(model, freeze_bn)
    return {"rmse": (se / cnt) ** 0.5, "mae": ae / cnt, "rel": rel / cnt,
            "near_rmse": (se_near / cnt_near) ** 0.5,
            # near (<= 3 m) pixels without input: mean signed error and share placed > 10 cm too far
            "hidden_near_bias": bias_hidden / max(cnt_hidden, 1),
            "hidden_near_too_far": far_hidden / max(cnt_hidden, 1),
            **({"hidden_near_textureless_bias": bias_tl / max(cnt_tl, 1),
                "hidden_near_textureless_too_far": far_tl / max(cnt_tl, 1)} if "material" in data else {}),
            "nearest_rmse": (se_prior / cnt) ** 0.5, "nearest_mae": ae_prior / cnt,
            "nearest_rel": rel_prior / cnt, "nearest_near_rmse": (se_prior_near / cnt_near) ** 0.5}


def draft_card(args, steps):
    """The card of a model fine-tuned from args.init_onnx, drafted from the card next to it: the same
    input and output contract, `model:` naming the new file, a DRAFT description (to be replaced
    with the data, steps and choice), and no `calibration:` block (it was fitted to the old
    weights). None when the start model has no card."""
    from calibrate import replace_block  # noqa: E402 (the card-block editor calibrate.py writes with)
    src = os.path.splitext(args.init_onnx)[0] + ".yaml"
    if not os.path.exists(src):
        return None
    description = ("description: >-\n"
                   f"  DRAFT written by train.py: fine-tuned from {os.path.basename(args.init_onnx)} for {steps} steps\n"
                   f"  (lr {args.lr}, far penalty {args.far_penalty}, textureless weight {args.textureless_weight}, downscale {args.downscale}, seed {args.seed},\n"
                   f"  data {args.data}).\n"
                   "  Replace with the data, steps and choice of this model.\n")
    text = replace_block(open(src).read(), "model: augplan_completion.onnx\n", key="model")
    text = replace_block(text, description, key="description")
    return set_input_downscale(replace_block(text, "", key="calibration"), args.downscale)


def set_input_downscale(card, f):
    """The card text with `input.downscale: f` (the factor the model was trained at), or without
    the key at f = 1 (the default)."""
    lines = [l for l in card.splitlines(keepends=True) if not l.startswith("  downscale:")]
    if f > 1:
        at = next(i for i, l in enumerate(lines) if l.startswith("input:")) + 1
        lines.insert(at, f"  downscale: {f}\n")
    return "".join(lines)


def export_onnx(model, path, width=320, height=240):
    model = model.to("cpu")  # the exported graph is the CPU one whatever trained it
    model.eval()

    class Wrapped(torch.nn.Module):
        def __init__(self, m):
            super().__init__()
            self.m = m

        def forward(self, x):
            return self.m(x)

    x = torch.zeros(1, 6, height, width)
    torch.onnx.export(Wrapped(model), x, path, input_names=["input"], output_names=["depth", "b"],
                      opset_version=11, do_constant_folding=True)  # fixed size: no dynamic axes


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True, help="folder with train/ (and val/) .npz files")
    ap.add_argument("--out", default=None, help="folder for augplan_completion.onnx and train_log.json")
    ap.add_argument("--minutes", type=float, default=25.0, help="training wall-clock budget")
    ap.add_argument("--steps", type=int, default=0, help="fixed step count (overrides --minutes)")
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--crop", type=int, nargs=2, default=[128, 192], metavar=("H", "W"))
    ap.add_argument("--lr", type=float, default=2e-3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--weighting", choices=["relative", "metres"], default="relative",
                    help="per-pixel loss weight: min(1, 3 m / z) (default) or 1 (the first model)")
    ap.add_argument("--far-penalty", type=float, default=1.0,
                    help="L1 weight of an over-estimate at truth <= 3 m (1 = symmetric; see FAR_PENALTY_RANGE)")
    ap.add_argument("--textureless-weight", type=float, default=1.0,
                    help="loss weight of textureless pixels without input (1 = none; needs the data's material "
                         "stream; see TEXTURELESS)")
    ap.add_argument("--smoke", action="store_true", help="CI check: assert the loss decreases, export nothing")
    ap.add_argument("--checkpoint", default=None,
                    help="file the training state is saved to every 500 steps (atomically) and at the end")
    ap.add_argument("--init-onnx", default=None, metavar="ONNX",
                    help="start from the weights of an ONNX model exported by this script (e.g. the shipped "
                         "models/augplan_completion.onnx: fine-tuning); implies --freeze-bn")
    ap.add_argument("--freeze-bn", action="store_true",
                    help="BatchNorms use their running statistics during training (see train_mode)")
    ap.add_argument("--resume", action="store_true",
                    help="continue from --checkpoint: model, optimiser, step, elapsed time and rng; "
                         "--minutes / --steps are then the totals over all runs")
    ap.add_argument("--real", default=None, metavar="DIR",
                    help="real frames of make_dataset.py --real: DIR/train trained on, DIR/calibration monitored")
    ap.add_argument("--real-fraction", type=float, default=0.35, help="share of the samples drawn from --real")
    ap.add_argument("--colour-dropout", type=float, default=0.0,
                    help="probability that a sample's colour is dropped (colour-free mode, card input.colour_free)")
    ap.add_argument("--colour-shift", type=float, default=0.0,
                    help=f"probability that a sample's colour is offset by up to {COLOUR_SHIFT_PX} px (misregistration)")
    ap.add_argument("--downscale", type=int, choices=[1, 2, 4], default=1,
                    help="train for complete.network's `downscale: f` (the model at 1/f of the frame, its residual "
                         "upsampled onto the full-resolution prior; the loss at full resolution); the card gets "
                         "input.downscale")
    ap.add_argument("--device", choices=["cpu", "cuda", "auto"], default="cpu",
                    help="where to train: cpu (default, what CI and the 2-core machine use), cuda, or auto "
                         "(cuda when torch sees a GPU); checkpoints move between devices")
    args = ap.parse_args()
    if not args.far_penalty > 0:
        raise SystemExit(f"--far-penalty {args.far_penalty}: expected > 0 (1 = symmetric)")
    if not args.textureless_weight > 0:
        raise SystemExit(f"--textureless-weight {args.textureless_weight}: expected > 0 (1 = unweighted)")
    if any(c % (16 * args.downscale) for c in args.crop):
        raise SystemExit(f"--crop {args.crop[0]} {args.crop[1]}: expected multiples of {16 * args.downscale} "
                         f"(16 at the model's input, --downscale {args.downscale})")
    global DEVICE
    if args.device == "cuda" and not torch.cuda.is_available():
        raise SystemExit("--device cuda: torch sees no CUDA GPU (use --device cpu or auto)")
    DEVICE = torch.device("cuda" if args.device == "cuda" or (args.device == "auto" and torch.cuda.is_available()) else "cpu")
    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)

    train_dir = os.path.join(args.data, "train")
    data, files = load_split(train_dir if os.path.isdir(train_dir) else args.data)
    if args.textureless_weight != 1.0 and "material" not in data:
        raise SystemExit(f"--textureless-weight {args.textureless_weight}: the frames of {args.data} have no material "
                         "stream (make them again with tools/train/make_dataset.py)")
    val_dir = os.path.join(args.data, "val")
    val = load_split(val_dir)[0] if os.path.isdir(val_dir) and not args.smoke else None
    real = real_monitor = None
    if args.real:
        real, real_files = load_split(os.path.join(args.real, "train"), REAL_INPUTS)
        print(f"real: {len(real_files)} segments, {len(real['truth'])} frames", flush=True)
        mon = os.path.join(args.real, "calibration")
        real_monitor = load_split(mon, REAL_INPUTS)[0] if os.path.isdir(mon) and not args.smoke else None
    if args.downscale > 1:
        add_downscaled(data, INPUTS, args.downscale)
        if val is not None:
            add_downscaled(val, ["gradient"], args.downscale)
        if real is not None:
            add_downscaled(real, REAL_INPUTS, args.downscale)
        if real_monitor is not None:
            add_downscaled(real_monitor, ["gradient"], args.downscale)
    mix = {"real": real, "real_fraction": args.real_fraction if real is not None else 0.0,
           "colour_dropout": args.colour_dropout, "colour_shift": args.colour_shift, "downscale": args.downscale}

    def monitor():  # validation worlds (synthetic) and the real calibration segment, colour and colour-free
        rec = {}
        if val is not None:
            rec["val"] = evaluate(model, val, freeze_bn=freeze_bn, downscale=args.downscale)
        if real_monitor is not None:
            rec["real_calibration"] = evaluate(model, real_monitor, freeze_bn=freeze_bn, downscale=args.downscale)
            if args.colour_dropout > 0:
                rec["real_calibration_colour_free"] = evaluate(model, real_monitor, freeze_bn=freeze_bn, colour=False,
                                                               downscale=args.downscale)
        return rec
    model = CompletionNet()
    freeze_bn = args.freeze_bn or args.init_onnx is not None
    if args.init_onnx:
        n = onnx_weights.load_into(model, args.init_onnx)
        print(f"initialised {n} convolutions from {args.init_onnx}; BatchNorm statistics frozen", flush=True)
    model.to(DEVICE)
    train_mode(model, freeze_bn)
    print(f"{len(files)} worlds, {len(data['truth'])} frames; model {count_params(model)} parameters", flush=True)
    if args.init_onnx and not args.resume and not args.smoke:
        print("monitor at step 0 (the initial model)", json.dumps(monitor()), flush=True)
    opt = torch.optim.Adam(model.parameters(), lr=args.lr, weight_decay=1e-4)

    if args.smoke:  # overfit one fixed batch (random batches are too noisy to compare over a few steps)
        fixed = sample_batch(data, np.random.default_rng(1234), args.batch, *args.crop, **mix)

        def fixed_loss():  # batch-statistics BN, as in the training steps
            with torch.no_grad():
                p, b = forward(model, make_input(*fixed[:3], fixed[4]), fixed[5], args.downscale)
                return loss_fn(p, b, fixed[3])[0].item()

        before = fixed_loss()
    budget = args.minutes * 60.0
    t0 = time.time()
    step, losses, log = 0, [], []
    lr_stage = 0
    if args.resume:
        if not args.checkpoint or not os.path.isfile(args.checkpoint):
            raise SystemExit(f"--resume: no checkpoint file '{args.checkpoint}'")
        ck = torch.load(args.checkpoint, map_location=DEVICE)
        model.load_state_dict(ck["model"])
        opt.load_state_dict(ck["optimizer"])
        step, log, lr_stage = ck["step"], ck["log"], ck["lr_stage"]
        t0 -= ck["elapsed"]  # the budget counts the earlier runs' time
        rng.bit_generator.state = ck["rng"]
        torch.set_rng_state(ck["torch_rng"].cpu())
        print(f"resumed {args.checkpoint} at step {step} ({ck['elapsed'] / 60:.1f} min)", flush=True)

    def save_checkpoint():
        tmp = args.checkpoint + ".tmp"
        torch.save({"model": model.state_dict(), "optimizer": opt.state_dict(), "step": step,
                    "log": log, "lr_stage": lr_stage, "elapsed": time.time() - t0,
                    "rng": rng.bit_generator.state, "torch_rng": torch.get_rng_state()}, tmp)
        os.replace(tmp, args.checkpoint)  # atomic: an interrupted save keeps the previous state

    def progress():
        if args.steps:
            return step / args.steps
        return (time.time() - t0) / budget if budget > 0 else 1.0  # --minutes 0: export only

    while progress() < 1.0:
        # Step LR on the fraction of the budget used (x0.3 at 60 % and 85 %).
        want = int(progress() >= 0.6) + int(progress() >= 0.85)
        if want != lr_stage:
            lr_stage = want
            for g in opt.param_groups:
                g["lr"] = args.lr * 0.3 ** lr_stage
        bgr, sp, pr, gt, kept, pr_full, hidden_tl = fixed if args.smoke else sample_batch(data, rng, args.batch, *args.crop, **mix)
        x = make_input(bgr, sp, pr, kept)
        pred, b = forward(model, x, pr_full, args.downscale)
        loss, l1 = loss_fn(pred, b, gt, args.weighting, args.far_penalty, hidden_tl, args.textureless_weight)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append((loss.item(), l1))
        step += 1
        if step % 100 == 0 or (args.smoke and step % 5 == 0):
            l, a = np.mean(losses[-100:], 0)
            rec = {"step": step, "s": round(time.time() - t0, 1), "loss": float(l), "l1": float(a)}
            if step % 500 == 0:
                rec.update(monitor())
            log.append(rec)
            print(json.dumps(rec), flush=True)
        if args.checkpoint and not args.smoke and step % 500 == 0:
            save_checkpoint()

    elapsed = time.time() - t0
    if args.checkpoint and not args.smoke:
        save_checkpoint()
    if args.smoke:
        after = fixed_loss()
        print(f"smoke: {step} steps in {elapsed:.1f} s; loss on a fixed batch {before:.4f} -> {after:.4f}")
        if not after < before:
            print("FAIL: the training loss did not decrease")
            return 1
        print("PASS: the training loss decreased")
        return 0
    summary = {"device": str(DEVICE), "steps": step, "seconds": round(elapsed, 1), "samples": step * args.batch,
               "frames": int(len(data["truth"])), "worlds": len(files), "batch": args.batch,
               "crop": args.crop, "lr": args.lr, "threads": args.threads, "weighting": args.weighting,
               "far_penalty": args.far_penalty, "textureless_weight": args.textureless_weight, "downscale": args.downscale,
               "parameters": count_params(model), "init_onnx": args.init_onnx, "freeze_bn": freeze_bn,
               "real": args.real and {"frames": int(len(real["truth"])), "fraction": args.real_fraction},
               "colour_dropout": args.colour_dropout, "colour_shift": args.colour_shift,
               "log": log}
    if val is not None:
        summary["val"] = evaluate(model, val, max_frames=len(val["truth"]), freeze_bn=freeze_bn, downscale=args.downscale)
        print("val", json.dumps(summary["val"]))
    if real_monitor is not None:
        summary["real_calibration"] = evaluate(model, real_monitor, max_frames=len(real_monitor["truth"]), freeze_bn=freeze_bn,
                                               downscale=args.downscale)
        print("real calibration segment", json.dumps(summary["real_calibration"]))
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "models")
    os.makedirs(out, exist_ok=True)
    torch.save(model.state_dict(), os.path.join(out, "augplan_completion.pt")) if os.environ.get("KEEP_PT") else None
    export_onnx(model, os.path.join(out, "augplan_completion.onnx"))
    with open(os.path.join(out, "train_log.json"), "w") as f:
        json.dump(summary, f, indent=1)
    card = draft_card(args, step) if args.init_onnx else None
    if card is not None:
        from calibrate import write_atomic  # noqa: E402
        write_atomic(os.path.join(out, "augplan_completion.yaml"), card)
    print(f"trained {step} steps in {elapsed / 60:.1f} min; wrote {out}/augplan_completion.onnx" +
          (" and a draft card augplan_completion.yaml" if card is not None else
           " (no card: copy one from models/ next to it, see tools/train/README.md)"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
