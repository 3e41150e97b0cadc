"""Malformed dataset files and depth-completion models (`augplan run p.yaml --ticks 2`).

Readers: dataset.tum (rgb.txt, depth.txt, groundtruth.txt, camera.yaml, 16-bit depth PNG),
dataset.7scenes (frame-NNNNNN.depth.png / .color.png / .pose.txt, camera-intrinsics.txt),
dataset.nyu_raw (P6 colour, little-endian 16-bit P5 disparity), dataset.frames (file lists +
Open3D .log trajectory) and complete.network (ONNX model + YAML model card).

Every case starts from a tiny valid data set (8x6 px frames; 32x24 for the network), written
by the helpers below, and breaks one file. GOOD holds the unbroken versions (each must exit 0;
they are not campaign cases): `python3 tests/malformed/cases_datasets.py --augplan AUGPLAN`
runs them.
"""
import pathlib
import re
import struct
import zlib

from campaign import REPO, Case

RUN = ["run", "p.yaml", "--ticks", "2", "--quiet"]
W, H = 8, 6

# ---------------------------------------------------------------------------------------------
# Tiny image writers (no third-party modules)


def png(w, h, bit_depth, color_type, rows, idat=None):
    """A PNG from raw rows (bytes each, without the filter byte); idat overrides the pixel data."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    raw = b"".join(b"\x00" + r for r in rows)
    ihdr = struct.pack(">IIBBBBB", w, h, bit_depth, color_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", idat if idat is not None else zlib.compress(raw))
            + chunk(b"IEND", b""))


def depth_png(w=W, h=H, value=5000):
    """16-bit grey depth PNG (value in raw units)."""
    return png(w, h, 16, 0, [struct.pack(">H", value) * w for _ in range(h)])


def grey8_png(w=W, h=H, value=100):
    return png(w, h, 8, 0, [bytes([value]) * w for _ in range(h)])


def grey16_png(w=W, h=H, value=30000):
    return depth_png(w, h, value)


def rgb_png(w=W, h=H):
    """8-bit RGB PNG with a gradient."""
    return png(w, h, 8, 2, [b"".join(bytes([(10 * x) % 256, (20 * y) % 256, 128]) for x in range(w))
                            for y in range(h)])


def rgb16_png(w=W, h=H):
    """16-bit RGB: not a depth image."""
    return png(w, h, 16, 2, [struct.pack(">HHH", 1000, 2000, 3000) * w for _ in range(h)])


def pgm16(w=W, h=H, raw=800, little=True, maxval=2047, header=None, data=None):
    """16-bit P5 (NYU: little-endian disparity)."""
    px = struct.pack("<H" if little else ">H", raw) * (w * h)
    return (header if header is not None else f"P5\n{w} {h}\n{maxval}\n".encode()) + (px if data is None else data)


def ppm(w=W, h=H, header=None, data=None, maxval=255):
    px = b"".join(bytes([(10 * x) % 256, (20 * y) % 256, 90]) for y in range(h) for x in range(w))
    return (header if header is not None else f"P6\n{w} {h}\n{maxval}\n".encode()) + (px if data is None else data)


def truncated(b, keep=40):
    return b[:keep]


# ---------------------------------------------------------------------------------------------
# Valid data sets; a case replaces or deletes (None) entries.

def merged(base, over):
    files = dict(base)
    for k, v in over.items():
        if k.endswith("/"):  # a folder where the file was
            files.pop(k.rstrip("/"), None)
        if v is None:
            files.pop(k, None)
        else:
            files[k] = v
    return files


def case(name, base, over, names, expect, why, argv=None, first=None):
    """A case: base files with `over` applied; the bad file's key goes first (campaign default)."""
    files = merged(base, over)
    if first is not None and first in files:  # keep the bad file first, for --keep readers
        files = {first: files[first], **{k: v for k, v in files.items() if k != first}}
    return Case(name, files, argv or RUN, expect, names=names, why=why)


def stage_yaml(type_, params, extra=""):
    return f"stages:\n  src:\n    type: {type_}\n    params: {params}\n{extra}"


# dataset.tum: 2 frames, colour, ground truth, camera.yaml
TUM_P = stage_yaml("dataset.tum", "{folder: seq}")
TUM = {
    "p.yaml": TUM_P,
    "seq/depth.txt": "# depth maps\n1.000000 depth/1.png\n1.033333 depth/2.png\n",
    "seq/rgb.txt": "# colour images\n1.000100 rgb/1.png\n1.033400 rgb/2.png\n",
    "seq/groundtruth.txt": "# timestamp tx ty tz qx qy qz qw\n0.990 0 0 0 0 0 0 1\n1.010 0.01 0 0 0 0 0 1\n"
                           "1.030 0.02 0 0 0 0 0 1\n1.050 0.03 0 0 0 0 0 1\n",
    "seq/camera.yaml": f"width: {W}\nheight: {H}\nfx: 10.0\nfy: 10.0\ncx: 3.5\ncy: 2.5\ndepth_factor: 5000\n",
    "seq/depth/1.png": depth_png(),
    "seq/depth/2.png": depth_png(),
    "seq/rgb/1.png": rgb_png(),
    "seq/rgb/2.png": rgb_png(),
}


def cam_yaml(**kv):
    d = {"width": W, "height": H, "fx": 10.0, "fy": 10.0, "cx": 3.5, "cy": 2.5, "depth_factor": 5000}
    d.update(kv)
    return "".join(f"{k}: {v}\n" for k, v in d.items() if v is not None)


def tum(name, over, names, expect, why, p=None):
    bad = next(iter(over)) if over else None
    if p is not None:
        over = dict(over, **{"p.yaml": p})
    return case(name, TUM, over, names, expect, why, first=bad)


# dataset.7scenes: 2 frames with poses
S7_P = stage_yaml("dataset.7scenes", "{folder: seq}")
POSE_I = "1\t0\t0\t0\r\n0\t1\t0\t0\r\n0\t0\t1\t0\r\n0\t0\t0\t1\r\n"


def pose_text(rows):
    return "".join("\t".join(str(v) for v in r) + "\r\n" for r in rows)


S7 = {
    "p.yaml": S7_P,
    "seq/frame-000000.depth.png": depth_png(value=1500),
    "seq/frame-000000.color.png": rgb_png(),
    "seq/frame-000000.pose.txt": POSE_I,
    "seq/frame-000001.depth.png": depth_png(value=1600),
    "seq/frame-000001.color.png": rgb_png(),
    "seq/frame-000001.pose.txt": pose_text([[1, 0, 0, 0.1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
}


def s7(name, over, names, expect, why, p=None):
    bad = next(iter(over)) if over else None
    if p is not None:
        over = dict(over, **{"p.yaml": p})
    return case(name, S7, over, names, expect, why, first=bad)


# dataset.nyu_raw: file lists d1/d2.pgm + r1/r2.ppm in folder nyu
NYU_P = stage_yaml("dataset.nyu_raw", "{folder: nyu, rgb: [r1.ppm, r2.ppm], depth: [d1.pgm, d2.pgm]}")
NYU = {
    "p.yaml": NYU_P,
    "nyu/d1.pgm": pgm16(),
    "nyu/d2.pgm": pgm16(raw=850),
    "nyu/r1.ppm": ppm(),
    "nyu/r2.ppm": ppm(),
}
NYU_FOLDER_P = stage_yaml("dataset.nyu_raw", "{folder: scene}")
NYU_FOLDER = {
    "p.yaml": NYU_FOLDER_P,
    "scene/d-1294886363.118418-3166311744.pgm": pgm16(),
    "scene/r-1294886363.111060-3164794231.ppm": ppm(),
    "scene/INDEX.txt": "d-1294886363.118418-3166311744.pgm\nr-1294886363.111060-3164794231.ppm\n",
}


def nyu(name, over, names, expect, why, p=None, base=None):
    bad = next(iter(over)) if over else None
    if p is not None:
        over = dict(over, **{"p.yaml": p})
    return case(name, base or NYU, over, names, expect, why, first=bad)


# dataset.frames: two frames and an Open3D trajectory
FR_P = stage_yaml("dataset.frames", "{folder: f, rgb: [c1.png, c2.png], depth: [d1.png, d2.png], "
                  "trajectory: f/traj.log}")


def log_block(i, rows):
    return f"{i} {i} {i + 1}\n" + "".join(" ".join(str(v) for v in r) + "\n" for r in rows)


EYE = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
SHIFT = [[1, 0, 0, 0.05], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
FR = {
    "p.yaml": FR_P,
    "f/d1.png": depth_png(),
    "f/d2.png": depth_png(value=6000),
    "f/c1.png": rgb_png(),
    "f/c2.png": rgb_png(),
    "f/traj.log": log_block(0, EYE) + log_block(1, SHIFT),
}


def fr(name, over, names, expect, why, p=None):
    bad = next(iter(over)) if over else None
    if p is not None:
        over = dict(over, **{"p.yaml": p})
    return case(name, FR, over, names, expect, why, first=bad)


# complete.network fed by dataset.frames (one 32x24 frame; the card's 320x240 model resizes)
MODEL = "{repo}/models/augplan_completion.onnx"
CARD_TEXT = (REPO / "models" / "augplan_completion.yaml").read_text(encoding="utf-8")


def net_yaml(model=MODEL, card=None):
    card_param = f", card: {card}" if card else ""
    return ("stages:\n"
            "  src:\n    type: dataset.frames\n"
            "    params: {folder: f, rgb: [c.png], depth: [d.png], depth_scale: 0.001}\n"
            "  net:\n    type: complete.network\n    inputs: {rgb: src.rgb, depth: src.depth}\n"
            f"    params: {{model: \"{model}\"{card_param}, report_ms: false}}\n")


NET = {
    "p.yaml": net_yaml(card="card.yaml"),
    "card.yaml": CARD_TEXT,
    "f/d.png": depth_png(32, 24, 2000),
    "f/c.png": rgb_png(32, 24),
}


def card_edit(old, new):
    assert old in CARD_TEXT, old
    return CARD_TEXT.replace(old, new, 1)


def net(name, over, names, expect, why):
    bad = next(iter(over)) if over else None
    return case(name, NET, over, names, expect, why, first=bad)


GOOD = [
    Case("good_tum", TUM, RUN),
    Case("good_7scenes", S7, RUN),
    Case("good_nyu_lists", NYU, RUN),
    Case("good_nyu_folder", NYU_FOLDER, RUN),
    Case("good_frames", FR, RUN),
    Case("good_network", NET, RUN),
    Case("good_network_default_card", merged(NET, {"p.yaml": net_yaml(), "card.yaml": None}), RUN),
]

# ---------------------------------------------------------------------------------------------

CASES = [
    # ---- dataset.tum: index files
    tum("tum_depth_txt_one_field", {"seq/depth.txt": "1.000000\n1.033333 depth/2.png\n"}, "depth.txt",
        ["depth.txt:1", "timestamp filename"], "a depth.txt line with only a timestamp"),
    tum("tum_rgb_txt_three_fields", {"seq/rgb.txt": "1.000100 rgb/1.png extra\n1.033400 rgb/2.png\n"}, "rgb.txt",
        ["rgb.txt:1", "timestamp filename"], "an rgb.txt line with a third field"),
    tum("tum_depth_txt_garbage_timestamp", {"seq/depth.txt": "1.0x depth/1.png\n1.033333 depth/2.png\n"},
        "depth.txt", ["depth.txt:1", "timestamp"], "a timestamp with trailing garbage"),
    tum("tum_depth_txt_nan_timestamp", {"seq/depth.txt": "nan depth/1.png\n1.033333 depth/2.png\n"},
        "depth.txt", ["depth.txt:1", "timestamp"], "a NaN timestamp"),
    tum("tum_rgb_txt_overflow_timestamp", {"seq/rgb.txt": "1e400 rgb/1.png\n1.033400 rgb/2.png\n"},
        "rgb.txt", ["rgb.txt:1", "timestamp"], "a timestamp beyond double range"),
    tum("tum_depth_txt_empty", {"seq/depth.txt": ""}, "depth.txt", ["depth.txt", "no depth images"],
        "an empty depth.txt"),
    tum("tum_depth_txt_only_comments", {"seq/depth.txt": "# nothing\n#\n"}, "depth.txt",
        ["depth.txt", "no depth images"], "depth.txt with comments only"),
    tum("tum_depth_txt_missing", {"seq/depth.txt": None}, "depth.txt", ["depth.txt", "missing"],
        "no depth.txt in the folder"),
    tum("tum_depth_txt_is_folder", {"seq/depth.txt/": ""}, "depth.txt", ["depth.txt", "folder"],
        "depth.txt is a folder"),
    tum("tum_rgb_txt_non_utf8", {"seq/rgb.txt": b"1.000100 rgb/\xff\xfe1.png\n1.033400 rgb/2.png\n"},
        "rgb.txt", ["rgb.txt:1", "does not exist"], "a non-UTF-8 file name in rgb.txt"),
    tum("tum_depth_txt_binary_junk", {"seq/depth.txt": bytes(range(256)) * 4}, "depth.txt",
        ["depth.txt:1"], "depth.txt holds binary bytes"),
    tum("tum_listed_depth_missing", {"seq/depth/2.png": None}, "depth/2.png", ["depth.txt:3", "does not exist"],
        "depth.txt lists a file that is not there"),
    tum("tum_listed_rgb_missing", {"seq/rgb/1.png": None}, "rgb/1.png", ["rgb.txt:2", "does not exist"],
        "rgb.txt lists a file that is not there"),
    tum("tum_listed_depth_is_folder", {"seq/depth/1.png/": ""}, "depth/1.png",
        ["folder"], "a listed depth image is a folder"),
    tum("tum_no_rgb_depth_association", {"seq/rgb.txt": "5.0 rgb/1.png\n6.0 rgb/2.png\n"}, "rgb.txt",
        ["max_difference"], "no colour stamp near any depth stamp"),
    # ---- dataset.tum: groundtruth.txt
    tum("tum_gt_too_few_columns", {"seq/groundtruth.txt": "0.990 0 0 0 0 0 1\n"}, "groundtruth.txt",
        ["groundtruth.txt:1", "tx ty tz qx qy qz qw"], "a ground-truth line with 7 fields"),
    tum("tum_gt_nan_quaternion", {"seq/groundtruth.txt": "0.990 0 0 0 nan 0 0 1\n1.05 0 0 0 0 0 0 1\n"},
        "groundtruth.txt", ["groundtruth.txt:1", "nan"], "a NaN quaternion component"),
    tum("tum_gt_zero_quaternion", {"seq/groundtruth.txt": "0.990 0 0 0 0 0 0 0\n1.05 0 0 0 0 0 0 1\n"},
        "groundtruth.txt", ["groundtruth.txt:1", "unit quaternion"], "a zero quaternion"),
    tum("tum_gt_unnormalised_quaternion", {"seq/groundtruth.txt": "0.990 0 0 0 0 0 0 2\n1.05 0 0 0 0 0 0 1\n"},
        "groundtruth.txt", ["groundtruth.txt:1", "unit quaternion"], "a quaternion of norm 2"),
    tum("tum_gt_garbage_timestamp", {"seq/groundtruth.txt": "t0 0 0 0 0 0 0 1\n"}, "groundtruth.txt",
        ["groundtruth.txt:1", "'t0'"], "a ground-truth timestamp that is not a number"),
    tum("tum_gt_translation_1e12", {"seq/groundtruth.txt": "0.990 1e12 0 0 0 0 0 1\n1.05 1e12 0 0 0 0 0 1\n"},
        "groundtruth.txt", ["groundtruth.txt:1", "translation"], "a camera 1e12 m from the origin"),
    # ---- dataset.tum: camera.yaml
    tum("tum_camera_nan_cx", {"seq/camera.yaml": cam_yaml(cx=".nan")}, "camera.yaml", ["camera.yaml", "cx"],
        "a NaN principal point"),
    tum("tum_camera_huge_cy", {"seq/camera.yaml": cam_yaml(cy="1e308")}, "camera.yaml", ["camera.yaml", "cy"],
        "a principal point 1e308 px away"),
    tum("tum_camera_inf_fx", {"seq/camera.yaml": cam_yaml(fx=".inf")}, "camera.yaml", ["camera.yaml", "fx"],
        "an infinite focal length"),
    tum("tum_camera_size_mismatch", {"seq/camera.yaml": cam_yaml(width=640, height=480)}, "camera.yaml",
        ["camera.yaml", "640x480"], "camera.yaml says 640x480 but the images are 8x6"),
    tum("tum_camera_negative_width", {"seq/camera.yaml": cam_yaml(width=-8)}, "camera.yaml",
        ["camera.yaml", "width"], "a negative width"),
    tum("tum_camera_fx_not_number", {"seq/camera.yaml": cam_yaml(fx="abc")}, "camera.yaml",
        ["camera.yaml", "fx"], "fx is a word"),
    tum("tum_camera_missing_fy", {"seq/camera.yaml": cam_yaml(fy=None)}, "camera.yaml",
        ["camera.yaml", "fy"], "no fy key"),
    tum("tum_camera_zero_depth_factor", {"seq/camera.yaml": cam_yaml(depth_factor=0)}, "camera.yaml",
        ["camera.yaml", "depth_factor"], "depth_factor 0"),
    tum("tum_camera_not_yaml", {"seq/camera.yaml": "width: [8\nheight: 6\n"}, "camera.yaml",
        ["camera.yaml", "line"], "camera.yaml is not valid YAML"),
    tum("tum_camera_is_scalar", {"seq/camera.yaml": "42\n"}, "camera.yaml", ["camera.yaml", "mapping"],
        "camera.yaml is a bare number, not a mapping"),
    tum("tum_camera_is_folder", {"seq/camera.yaml/": ""}, "camera.yaml", ["camera.yaml", "folder"],
        "camera.yaml is a folder"),
    tum("tum_camera_duplicate_fx", {"seq/camera.yaml": cam_yaml() + "fx: 500.0\n"}, "camera.yaml",
        ["camera.yaml", "fx"], "fx given twice with different values"),
    # ---- dataset.tum: images
    tum("tum_depth_png_truncated", {"seq/depth/1.png": truncated(depth_png(), 45)}, "depth/1.png",
        ["depth/1.png", "cannot decode"], "a truncated depth PNG"),
    tum("tum_depth_png_8bit", {"seq/depth/1.png": grey8_png()}, "depth/1.png", ["depth/1.png", "16-bit"],
        "an 8-bit depth PNG"),
    tum("tum_depth_png_rgb16", {"seq/depth/1.png": rgb16_png()}, "depth/1.png", ["depth/1.png", "single-channel"],
        "a 16-bit RGB PNG as depth"),
    tum("tum_depth_png_empty", {"seq/depth/1.png": b""}, "depth/1.png", ["depth/1.png", "empty"],
        "a zero-byte depth PNG"),
    tum("tum_depth_png_bad_crc",
        {"seq/depth/1.png": depth_png()[:29] + b"\x00\x00\x00\x00" + depth_png()[33:]}, "depth/1.png",
        ["depth/1.png", "cannot decode"], "a depth PNG whose IHDR CRC is wrong"),
    tum("tum_depth_png_huge_header",
        {"seq/depth/1.png": png(60000, 60000, 16, 0, [], idat=zlib.compress(b"\x00" * 100))}, "depth/1.png",
        ["depth/1.png"], "a PNG header claiming 60000x60000 px with 100 bytes of data"),
    tum("tum_rgb_png_16bit_grey", {"seq/rgb/1.png": grey16_png()}, "rgb/1.png", ["rgb/1.png", "8-bit"],
        "a 16-bit grey PNG listed as colour"),
    tum("tum_rgb_png_size_mismatch", {"seq/rgb/1.png": rgb_png(4, 3)}, "rgb/1.png", ["rgb/1.png", "equal sizes"],
        "colour 4x3 for depth 8x6"),
    tum("tum_frame2_depth_corrupt", {"seq/depth/2.png": b"\x89PNG\r\n\x1a\n" + b"\x00" * 30}, "depth/2.png",
        ["depth/2.png", "cannot decode"], "the second frame (read while running) is corrupt"),
    tum("tum_frame2_depth_other_size", {"seq/depth/2.png": depth_png(4, 3), "seq/rgb/2.png": rgb_png(4, 3)},
        "depth/2.png", ["depth/2.png", "same size"], "the second frame is smaller than the first"),

    # ---- dataset.7scenes
    s7("s7_frame_number_20_digits", {"seq/frame-00000000000000000001.depth.png": depth_png(),
                                     "seq/frame-00000000000000000001.color.png": rgb_png(),
                                     "seq/frame-00000000000000000001.pose.txt": POSE_I,
                                     "seq/frame-99999999999999999999.depth.png": depth_png()},
       "frame-99999999999999999999", ["frame-99999999999999999999.depth.png", "frame number"],
       "a frame number that does not fit in 64 bits"),
    s7("s7_pose_translation_1e12",
       {"seq/frame-000001.pose.txt": pose_text([[1, 0, 0, 1e12], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])},
       "frame-000001.pose.txt", ["frame-000001.pose.txt", "translation"], "a camera 1e12 m away"),
    s7("s7_pose_three_rows", {"seq/frame-000000.pose.txt": "1\t0\t0\t0\r\n0\t1\t0\t0\r\n0\t0\t1\t0\r\n"},
       "frame-000000.pose.txt", ["frame-000000.pose.txt", "16 numbers"], "a 3x4 pose file"),
    s7("s7_pose_17_numbers", {"seq/frame-000000.pose.txt": POSE_I + "7\r\n"}, "frame-000000.pose.txt",
       ["frame-000000.pose.txt", "16 numbers"], "a pose file with one number too many"),
    s7("s7_pose_scaled", {"seq/frame-000000.pose.txt": pose_text([[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0],
                                                                   [0, 0, 0, 1]])},
       "frame-000000.pose.txt", ["frame-000000.pose.txt", "not a rotation"], "a scaled (non-rigid) rotation"),
    s7("s7_pose_reflection", {"seq/frame-000000.pose.txt": pose_text([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 0],
                                                                       [0, 0, 0, 1]])},
       "frame-000000.pose.txt", ["frame-000000.pose.txt", "determinant"], "a reflection (det -1)"),
    s7("s7_pose_sheared", {"seq/frame-000000.pose.txt": pose_text([[1, 0.5, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0],
                                                                    [0, 0, 0, 1]])},
       "frame-000000.pose.txt", ["frame-000000.pose.txt", "not a rotation"], "a sheared matrix"),
    s7("s7_pose_nan", {"seq/frame-000000.pose.txt": POSE_I.replace("1\t0\t0\t0", "nan\t0\t0\t0", 1)},
       "frame-000000.pose.txt", ["frame-000000.pose.txt:1", "nan"], "a NaN in the pose"),
    s7("s7_pose_bad_last_row", {"seq/frame-000000.pose.txt": POSE_I.replace("0\t0\t0\t1", "0\t0\t1\t1")},
       "frame-000000.pose.txt", ["frame-000000.pose.txt", "0 0 0 1"], "last row 0 0 1 1"),
    s7("s7_pose_comma_separated", {"seq/frame-000000.pose.txt": POSE_I.replace("\t", ",")},
       "frame-000000.pose.txt", ["frame-000000.pose.txt:1", "a number"], "commas between the numbers"),
    s7("s7_pose_empty", {"seq/frame-000001.pose.txt": ""}, "frame-000001.pose.txt",
       ["frame-000001.pose.txt", "16 numbers"], "an empty pose file"),
    s7("s7_pose_missing", {"seq/frame-000001.pose.txt": None}, "frame-000001.pose.txt",
       ["frame-000001.pose.txt", "missing"], "a frame without its pose file"),
    s7("s7_pose_is_folder", {"seq/frame-000000.pose.txt/": ""},
       "frame-000000.pose.txt", ["frame-000000.pose.txt", "folder"], "the pose file is a folder"),
    s7("s7_color_missing", {"seq/frame-000001.color.png": None}, "frame-000001.color.png",
       ["frame-000001.color.png", "missing"], "a frame without its colour image"),
    s7("s7_color_truncated", {"seq/frame-000000.color.png": truncated(rgb_png(), 50)}, "frame-000000.color.png",
       ["frame-000000.color.png", "cannot decode"], "a truncated colour PNG"),
    s7("s7_color_16bit_grey", {"seq/frame-000000.color.png": grey16_png()}, "frame-000000.color.png",
       ["frame-000000.color.png", "8-bit"], "a 16-bit grey PNG as the colour image"),
    s7("s7_depth_8bit", {"seq/frame-000000.depth.png": grey8_png()}, "frame-000000.depth.png",
       ["frame-000000.depth.png", "16-bit"], "an 8-bit depth PNG"),
    s7("s7_depth_is_folder", {"seq/frame-000000.depth.png/": ""},
       "frame-000000.depth.png", ["frame-000000.depth.png", "folder"], "the depth image is a folder"),
    s7("s7_depth_not_png", {"seq/frame-000001.depth.png": "this is not an image\n"}, "frame-000001.depth.png",
       ["frame-000001.depth.png", "cannot decode"], "a text file named .depth.png (read while running)"),
    s7("s7_no_depth_frames", {"seq/frame-000000.depth.png": None, "seq/frame-000001.depth.png": None}, "seq",
       ["frame-NNNNNN.depth.png"], "a folder with colour and poses but no depth"),
    s7("s7_intrinsics_eight_numbers", {"seq/camera-intrinsics.txt": "585 0 320\n0 585 240\n0 0\n"},
       "camera-intrinsics.txt", ["camera-intrinsics.txt", "9 numbers"], "a 3x3 K with a number missing"),
    s7("s7_intrinsics_huge_cx", {"seq/camera-intrinsics.txt": "585 0 1e308\n0 585 240\n0 0 1\n"},
       "camera-intrinsics.txt", ["camera-intrinsics.txt", "cx"], "cx = 1e308"),
    s7("s7_intrinsics_zero_focal", {"seq/camera-intrinsics.txt": "0 0 320\n0 585 240\n0 0 1\n"},
       "camera-intrinsics.txt", ["camera-intrinsics.txt", "positive"], "fx = 0"),

    # ---- dataset.nyu_raw
    nyu("nyu_pgm_maxval_0", {"nyu/d1.pgm": pgm16(maxval=0)}, "d1.pgm", ["d1.pgm", "maxval"], "PGM maxval 0"),
    nyu("nyu_pgm_width_1e9", {"nyu/d1.pgm": pgm16(header=b"P5\n1000000000 6\n2047\n")}, "d1.pgm",
        ["d1.pgm", "1000000000"], "PGM width 1e9 with 96 bytes of data"),
    nyu("nyu_pgm_width_11_digits", {"nyu/d1.pgm": pgm16(header=b"P5\n10000000008 6\n2047\n")}, "d1.pgm",
        ["d1.pgm", "width"], "an 11-digit width (the parser stops after 10 digits)"),
    nyu("nyu_pgm_big_size_little_data", {"nyu/d1.pgm": pgm16(header=b"P5\n90000 90000\n2047\n")}, "d1.pgm",
        ["d1.pgm", "truncated"], "90000x90000 declared, 96 bytes given"),
    nyu("nyu_pgm_truncated", {"nyu/d1.pgm": pgm16()[:30]}, "d1.pgm", ["d1.pgm", "truncated"],
        "a PGM cut in the pixel data"),
    nyu("nyu_pgm_8bit", {"nyu/d1.pgm": f"P5\n{W} {H}\n255\n".encode() + b"\x10" * (W * H)}, "d1.pgm",
        ["d1.pgm", "16-bit"], "an 8-bit PGM as disparity"),
    nyu("nyu_pgm_is_ppm", {"nyu/d1.pgm": ppm(maxval=2047, data=b"\x00" * (W * H * 6))}, "d1.pgm",
        ["d1.pgm", "P5"], "a P6 file as disparity"),
    nyu("nyu_pgm_header_words", {"nyu/d1.pgm": b"P5\nwidth height\n2047\n"}, "d1.pgm",
        ["d1.pgm", "header"], "PGM header with words for numbers"),
    nyu("nyu_pgm_no_byte_after_maxval", {"nyu/d1.pgm": b"P5\n8 6\n2047"}, "d1.pgm", ["d1.pgm", "header"],
        "PGM header ends right after maxval"),
    nyu("nyu_pgm_empty", {"nyu/d1.pgm": b""}, "d1.pgm", ["d1.pgm", "empty"], "an empty PGM"),
    nyu("nyu_pgm_missing", {"nyu/d2.pgm": None}, "d2.pgm", ["d2.pgm", "does not exist"], "a listed PGM is absent"),
    nyu("nyu_ppm_truncated", {"nyu/r1.ppm": ppm()[:40]}, "r1.ppm", ["r1.ppm", "params.rgb"],
        "a truncated colour PPM (the error should blame params.rgb)"),
    nyu("nyu_ppm_16bit", {"nyu/r1.ppm": ppm(maxval=65535, data=b"\x01" * (W * H * 6))}, "r1.ppm",
        ["r1.ppm", "params.rgb"], "a 16-bit PPM as colour"),
    nyu("nyu_ppm_garbage_header", {"nyu/r1.ppm": b"P6\n8 x\n255\n" + b"\x00" * 200}, "r1.ppm",
        ["r1.ppm", "params.rgb"], "a colour PPM with a broken header"),
    nyu("nyu_ppm_size_mismatch", {"nyu/r1.ppm": ppm(4, 3)}, "r1.ppm", ["r1.ppm", "equal sizes"],
        "colour 4x3 for disparity 8x6"),
    nyu("nyu_ppm_missing", {"nyu/r2.ppm": None}, "r2.ppm", ["r2.ppm", "does not exist"], "a listed PPM is absent"),
    nyu("nyu_list_length_mismatch", {},
        "p.yaml", ["1 colour", "2 depth"], "one colour file for two depth files",
        p=stage_yaml("dataset.nyu_raw", "{folder: nyu, rgb: [r1.ppm], depth: [d1.pgm, d2.pgm]}")),
    nyu("nyu_folder_no_pair", {"scene/r-1294886363.111060-3164794231.ppm": None,
                               "scene/r-1294886999.000000-3164794231.ppm": ppm()}, "scene",
        ["max_difference"], "no colour frame near the depth frame", base=NYU_FOLDER),
    nyu("nyu_folder_bad_pgm", {"scene/d-1294886363.118418-3166311744.pgm": pgm16()[:20]},
        "d-1294886363.118418-3166311744.pgm", ["truncated"], "the scene's only PGM is truncated", base=NYU_FOLDER),

    # ---- dataset.frames
    fr("frames_log_wrong_count", {"f/traj.log": log_block(0, EYE)}, "traj.log", ["traj.log", "1 poses for 2"],
       "a trajectory with one pose for two depth files"),
    fr("frames_log_nan", {"f/traj.log": log_block(0, EYE) + log_block(1, [[1, 0, 0, "nan"]] + EYE[1:])},
       "traj.log", ["traj.log:7", "nan"], "a NaN translation"),
    fr("frames_log_non_rigid", {"f/traj.log": log_block(0, EYE) + log_block(1, [[3, 0, 0, 0]] + EYE[1:])},
       "traj.log", ["traj.log:7", "not a rotation"], "a scaled rotation"),
    fr("frames_log_bad_last_row", {"f/traj.log": log_block(0, EYE) + log_block(1, EYE[:3] + [[0, 0, 0, 5]])},
       "traj.log", ["traj.log:10", "0 0 0 1"], "the matrix's last row is 0 0 0 5"),
    fr("frames_log_short_block", {"f/traj.log": log_block(0, EYE) + log_block(1, EYE[:3])}, "traj.log",
       ["traj.log", "blocks of 5"], "the second block has only 3 matrix rows"),
    fr("frames_log_row_three_numbers", {"f/traj.log": log_block(0, EYE) + log_block(1, [[1, 0, 0]] + EYE[1:])},
       "traj.log", ["traj.log:7", "4 numbers"], "a matrix row with 3 numbers"),
    fr("frames_log_header_two_fields", {"f/traj.log": "0 0\n" + "".join(" ".join(map(str, r)) + "\n" for r in EYE)
                                        + log_block(1, SHIFT)}, "traj.log", ["traj.log:1", "3 integers"],
       "a block header with two fields"),
    fr("frames_log_header_not_integers", {"f/traj.log": log_block(0, EYE) + log_block(1, SHIFT).replace(
        "1 1 2", "a b c", 1)}, "traj.log", ["traj.log:6", "integer"], "a block header of words"),
    fr("frames_log_translation_1e12", {"f/traj.log": log_block(0, EYE) + log_block(1, [[1, 0, 0, 1e12]] + EYE[1:])},
       "traj.log", ["traj.log:7", "translation"], "a camera 1e12 m away"),
    fr("frames_log_empty", {"f/traj.log": ""}, "traj.log", ["traj.log", "0 poses"], "an empty trajectory"),
    fr("frames_log_is_folder", {"f/traj.log/": ""}, "traj.log", ["traj.log", "folder"], "the trajectory is a folder"),
    fr("frames_log_missing", {"f/traj.log": None}, "traj.log", ["traj.log", "not"], "the trajectory does not exist"),
    fr("frames_list_length_mismatch", {}, "p.yaml", ["1 colour", "2 depth"], "one colour file for two depth files",
       p=stage_yaml("dataset.frames", "{folder: f, rgb: [c1.png], depth: [d1.png, d2.png]}")),
    fr("frames_depth_folder_no_images", {"f/dd/notes.txt": "hello\n"}, "dd", ["dd", "no image files"],
       "a depth list entry that is a folder without images",
       p=stage_yaml("dataset.frames", "{folder: f, depth: [dd]}")),
    fr("frames_depth_missing", {"f/d2.png": None}, "d2.png", ["d2.png", "does not exist"], "a listed depth file is absent"),
    fr("frames_rgb_missing", {"f/c2.png": None}, "c2.png", ["c2.png", "does not exist"], "a listed colour file is absent"),
    fr("frames_depth_8bit", {"f/d1.png": grey8_png()}, "d1.png", ["d1.png", "16-bit"], "an 8-bit depth PNG"),
    fr("frames_depth_text_file", {"f/d1.png": "P5 not really\n"}, "d1.png", ["d1.png"],
       "a text file named .png"),
    fr("frames_rgb_16bit_grey", {"f/c1.png": grey16_png()}, "c1.png", ["c1.png", "8-bit"],
       "a 16-bit grey PNG as colour"),
    fr("frames_rgb_bad_idat", {"f/c1.png": png(W, H, 8, 2, [], idat=b"not zlib data at all")}, "c1.png",
       ["c1.png", "params.rgb"],
       "a colour PNG whose pixel data is not zlib (the error should blame params.rgb)"),

    # ---- complete.network: the model card
    net("net_card_missing", {"card.yaml": None}, "card.yaml", ["card.yaml", "does not exist"], "no card file"),
    net("net_card_is_folder", {"card.yaml/": ""}, "card.yaml", ["card.yaml", "folder"], "the card is a folder"),
    net("net_card_empty", {"card.yaml": ""}, "card.yaml", ["card.yaml", "mapping"], "an empty card"),
    net("net_card_not_yaml", {"card.yaml": "format: [augplan\nz_max: 10\n"}, "card.yaml",
        ["card.yaml", "not valid YAML"], "a card that is not YAML"),
    net("net_card_non_utf8", {"card.yaml": CARD_TEXT.encode().replace(b"augplan depth", b"augplan \xff\xfe depth", 1)
                              .replace(b"format: augplan.depth_completion/1", b"format: augplan.depth_\xe9/1")},
        "card.yaml", ["card.yaml", "invalid UTF-8"], "non-UTF-8 bytes in the card"),
    net("net_card_std_1e-300", {"card.yaml": card_edit("std: 0.229", "std: 1e-300")}, "card.yaml",
        ["card.yaml", "std"], "a channel std so small that the inputs overflow to inf"),
    net("net_card_scale_1e300", {"card.yaml": card_edit("{source: sparse_depth}", "{source: sparse_depth, scale: 1e300}")},
        "card.yaml", ["card.yaml", "scale"], "a channel scale that overflows float"),
    net("net_card_std_zero", {"card.yaml": card_edit("std: 0.229", "std: 0")}, "card.yaml",
        ["input.channels[0].std", "0"], "a channel std of 0"),
    net("net_card_std_nan", {"card.yaml": card_edit("std: 0.229", "std: .nan")}, "card.yaml",
        ["input.channels[0].std", "finite"], "a NaN std"),
    net("net_card_duplicate_key", {"card.yaml": CARD_TEXT + "z_max: 0.001\n"}, "card.yaml",
        ["card.yaml", "z_max"], "z_max given twice"),
    net("net_card_z_max_negative", {"card.yaml": card_edit("z_max: 10.0", "z_max: -10.0")}, "card.yaml",
        ["z_max", "> 0"], "a negative z_max"),
    net("net_card_width_not_multiple", {"card.yaml": card_edit("width: 320", "width: 330")}, "card.yaml",
        ["input.width", "multiple"], "width 330 with multiple_of 16"),
    net("net_card_width_word", {"card.yaml": card_edit("width: 320", "width: wide")}, "card.yaml",
        ["input.width", "integer"], "width is a word"),
    net("net_card_unknown_source", {"card.yaml": card_edit("{source: valid_mask}", "{source: vaild_mask}")},
        "card.yaml", ["input.channels[4].source", "vaild_mask"], "a misspelt channel source"),
    net("net_card_unknown_key", {"card.yaml": card_edit("z_max: 10.0", "z_max: 10.0\nzmax: 10.0")}, "card.yaml",
        ["zmax", "unknown key"], "a misspelt top-level key"),
    net("net_card_wrong_format", {"card.yaml": card_edit("augplan.depth_completion/1", "augplan.depth_completion/2")},
        "card.yaml", ["format", "depth_completion/2"], "an unsupported format version"),
    net("net_card_channels_not_list", {"card.yaml": re.sub(r"  channels:\n(    - .*\n)+", "  channels: 6\n", CARD_TEXT)},
        "card.yaml", ["input.channels", "list"], "channels is a number"),
    net("net_card_five_channels", {"card.yaml": card_edit("    - {source: valid_mask}\n", "")}, "card.yaml",
        ["card.yaml", "dry run"], "five channels for a six-channel model"),
    net("net_card_output_name_wrong", {"card.yaml": card_edit("{name: depth, mode: residual}", "{name: dpeth, mode: residual}")},
        "card.yaml", ["dpeth", "no output named"], "a misspelt output name"),
    net("net_card_residual_without_prior", {"card.yaml": card_edit("    - {source: prior_nearest}\n", "")},
        "card.yaml", ["output.depth.mode", "prior_nearest"], "residual mode without a prior channel"),
    net("net_card_min_scale_zero", {"card.yaml": card_edit("min: 0.005", "min: 0")}, "card.yaml",
        ["output.laplace_scale.min", "> 0"], "a Laplace scale floor of 0"),
    # ---- complete.network: the model file
    net("net_model_missing", {"p.yaml": net_yaml(model="nothere.onnx", card="card.yaml")}, "nothere.onnx",
        ["nothere.onnx", "does not exist"], "the model file does not exist"),
    net("net_model_is_folder", {"m.onnx/": "", "p.yaml": net_yaml(model="m.onnx", card="card.yaml")}, "m.onnx",
        ["m.onnx", "folder"], "the model path is a folder"),
    net("net_model_empty", {"m.onnx": b"", "p.yaml": net_yaml(model="m.onnx", card="card.yaml")}, "m.onnx",
        ["m.onnx", "cannot load"], "a zero-byte model"),
    net("net_model_text", {"m.onnx": "this is not a protobuf\n", "p.yaml": net_yaml(model="m.onnx", card="card.yaml")},
        "m.onnx", ["m.onnx", "cannot load"], "a text file as the model"),
    net("net_model_truncated", {"m.onnx": lambda p: p.write_bytes((REPO / "models/augplan_completion.onnx").read_bytes()[:5000]),
                                "p.yaml": net_yaml(model="m.onnx", card="card.yaml")},
        "m.onnx", ["m.onnx", "cannot load"], "the shipped model cut after 5000 bytes"),
    net("net_default_card_is_folder", {"m.yaml/": "", "m.onnx": lambda p: p.write_bytes(
        (REPO / "models/augplan_completion.onnx").read_bytes()), "p.yaml": net_yaml(model="m.onnx")},
        "m.yaml", ["m.yaml", "folder"], "the model's default card <model>.yaml is a folder"),
]


if __name__ == "__main__":  # check that every GOOD data set passes (exit 0)
    import argparse
    import sys

    import campaign

    ap = argparse.ArgumentParser()
    ap.add_argument("--augplan", default=str(REPO / "build/bin/augplan"))
    args = ap.parse_args()
    bad = 0
    for c in GOOD:
        c.group = "datasets_good"
        v = campaign.judge(c, str(pathlib.Path(args.augplan).resolve()), None)
        ok = v.kind == "silent"  # exit status 0
        bad += not ok
        print(f"{c.name}: {'exit 0' if ok else v.kind + ' ' + v.detail} ({v.seconds:.2f} s)")
        if not ok:
            print("    " + "\n    ".join(v.output.strip().splitlines()[-8:]))
    sys.exit(1 if bad else 0)
