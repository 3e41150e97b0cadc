#!/usr/bin/env python3
"""Seeds the fuzz corpora (tools/fuzz/corpus/<format>/) from the malformed-input campaign
(tests/malformed/cases_*.py: every file a case writes, good and bad) and the repository's own
valid files. Harnesses that pick a reader by the first byte get that byte prepended. Files are
named by their content hash, so rerunning adds only new inputs. Inputs over 64 KiB are skipped
(libFuzzer runs with -max_len 4096 on top of them).

    python3 tools/fuzz/make_corpus.py
"""
import hashlib
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent.parent
sys.path.insert(0, str(REPO / "tests/malformed"))
import campaign  # noqa: E402

MAX_BYTES = 64 << 10
DATASET_TEXT = {"depth.txt": 0, "rgb.txt": 0, "groundtruth.txt": 1, "camera.yaml": 2,
                "camera-intrinsics.txt": 4}


def target_of(group: str, rel: str):
    """(format, selector byte or None) for a file a campaign case writes, or None."""
    name = pathlib.PurePosixPath(rel).name
    if name in DATASET_TEXT:
        return "dataset_text", DATASET_TEXT[name]
    if name.endswith(".pose.txt"):
        return "dataset_text", 3
    if name.endswith(".log"):
        return "dataset_text", 5
    if name.endswith(".png"):
        return "image", 1 if "depth" in rel else 0
    if name.endswith(".pgm"):
        return "image", 2
    if name.endswith(".ppm"):
        return "image", 3
    if name.endswith(".obj"):
        return "mesh", 0
    if name.endswith(".ply"):
        return "mesh", 1
    if name.endswith(".apmap"):
        return "apmap", None
    if name.endswith(".aprec"):
        return "recording", 1
    if name.endswith((".yaml", ".yml")):
        if group == "sweeps" and name != "p.yaml":
            return "sweep", None
        if group == "datasets" and "card" in name:
            return "model_card", None
        if group == "worlds" and name != "p.yaml":
            return "layout", 0
        if name == "p.yaml":
            return "pipeline", None
    return None


def add(fmt: str, selector, content: bytes, counts: dict) -> None:
    data = (bytes([selector]) if selector is not None else b"") + content
    if len(data) > MAX_BYTES:
        return
    out = HERE / "corpus" / fmt
    out.mkdir(parents=True, exist_ok=True)
    path = out / hashlib.sha1(data).hexdigest()[:16]
    if not path.exists():
        path.write_bytes(data)
        counts[fmt] = counts.get(fmt, 0) + 1


def main() -> int:
    counts: dict = {}
    for case in campaign.load_groups(None):
        for rel, content in case.files.items():
            if rel.endswith("/") or callable(content):
                continue
            t = target_of(case.group, rel)
            if t is None:
                continue
            data = content.replace("{repo}", ".").encode("utf-8") if isinstance(content, str) else content
            add(t[0], t[1], data, counts)
    for layout in sorted((REPO / "configs/worlds").glob("*.yaml")):
        add("layout", 0, layout.read_bytes(), counts)
    for card in sorted((REPO / "models").glob("*.yaml")):
        add("model_card", None, card.read_bytes(), counts)
    for sweep in sorted((REPO / "sweeps").glob("*.yaml")):
        add("sweep", None, sweep.read_bytes(), counts)
    for fmt, n in sorted(counts.items()):
        print(f"{fmt}: {n} new inputs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
