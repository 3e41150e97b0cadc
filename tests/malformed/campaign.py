#!/usr/bin/env python3
"""The malformed-input campaign: hundreds of bad inputs, each fed to the real `augplan` binary.

Every case writes its files into a fresh folder, runs one augplan command there and is judged:

  crash    killed by a signal (segfault, abort, an uncaught exception)
  hang     no answer within the time limit (default 10 s)
  silent   exit status 0: the bad input was accepted
  unclear  an error, but it does not name the file the case is about, or a library's own text
           (std::, yaml-cpp, basic_filebuf, stoll, ...) reaches the user
  message  a clear error, but not the one the case expects (its `expect` substrings)
  ok       a non-zero exit, no signal, within the limit, naming the file and saying what was expected

The cases live in cases_<group>.py beside this file (one group per family of readers); each
module has CASES, a list of Case. known_defects.txt lists the cases that still fail, one
`group/name verdict  # why` per line: such a case passes the run while it fails in exactly that
way, and fails it once it is fixed (so that the list is kept true). Run all groups, or one with --group; --only NAME runs cases whose
name contains NAME; --verbose prints each case's output. Exit status 1 when any case is not ok.

    python3 tests/malformed/campaign.py --augplan build/bin/augplan [--group maps] [--jobs 2]
"""
from __future__ import annotations

import argparse
import concurrent.futures
import dataclasses
import importlib.util
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent.parent

# Texts that mean a library's exception reached the user unexplained.
LIBRARY_LEAKS = ("std::", "basic_filebuf", "stoll", "stoi", "stod", "bad conversion", "yaml-cpp",
                 "bad_alloc", "what():", "terminate called", "Assertion", "OpenCV(", "cv::")


@dataclasses.dataclass
class Case:
    """One malformed input and the command that reads it.

    files:   relative path -> str or bytes (a str ending in '/' as the key makes a folder);
             the text "{repo}" in str contents is replaced by the repository root (for models or
             data the case reuses)
    argv:    the augplan arguments, run in the case's folder (e.g. ["validate", "p.yaml"])
    names:   the file (a path fragment) the error must name; default: the first key of files
    expect:  substrings the output must contain (case-insensitive)
    why:     what is wrong with the input, for the report
    """
    name: str
    files: dict
    argv: list
    expect: list = dataclasses.field(default_factory=list)
    names: str | None = None
    why: str = ""
    timeout: float = 10.0
    group: str = ""


@dataclasses.dataclass
class Verdict:
    case: Case
    kind: str
    seconds: float
    detail: str
    output: str


def load_groups(only_group: str | None) -> list[Case]:
    cases: list[Case] = []
    for path in sorted(HERE.glob("cases_*.py")):
        group = path.stem[len("cases_"):]
        if only_group and group != only_group:
            continue
        spec = importlib.util.spec_from_file_location(path.stem, path)
        module = importlib.util.module_from_spec(spec)
        sys.path.insert(0, str(HERE))
        spec.loader.exec_module(module)
        for c in module.CASES:
            c.group = group
            cases.append(c)
    names = [c.group + "/" + c.name for c in cases]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise SystemExit(f"campaign: duplicate case names: {sorted(dup)}")
    return cases


def write_files(root: pathlib.Path, files: dict) -> None:
    for rel, content in files.items():
        p = root / rel
        if rel.endswith("/"):
            p.mkdir(parents=True, exist_ok=True)
            continue
        p.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(content, str):
            p.write_text(content.replace("{repo}", str(REPO)), encoding="utf-8")
        elif callable(content):
            content(p)
        else:
            p.write_bytes(content)


def judge(case: Case, augplan: str, keep: pathlib.Path | None, timeout_scale: float = 1.0) -> Verdict:
    root = pathlib.Path(tempfile.mkdtemp(prefix="augplan-malformed-"))
    try:
        write_files(root, case.files)
        env = dict(os.environ, AUGPLAN_LOG_LEVEL="warn")
        t0 = time.monotonic()
        try:
            p = subprocess.run([augplan] + case.argv, cwd=root, env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, timeout=case.timeout * timeout_scale)
        except subprocess.TimeoutExpired as e:
            out = (e.stdout or b"").decode("utf-8", "replace")
            return Verdict(case, "hang", time.monotonic() - t0, f"no answer in {case.timeout * timeout_scale:g} s", out)
        seconds = time.monotonic() - t0
        out = p.stdout.decode("utf-8", "replace")
        if p.returncode < 0 or p.returncode >= 128:
            return Verdict(case, "crash", seconds, f"exit status {p.returncode}", out)
        if p.returncode == 0:
            return Verdict(case, "silent", seconds, "exit status 0", out)
        named = case.names if case.names is not None else next(iter(case.files))
        named = named.rstrip("/")
        if named and named not in out:
            return Verdict(case, "unclear", seconds, f"the output does not name '{named}'", out)
        leaks = [t for t in LIBRARY_LEAKS if t in out]
        if leaks:
            return Verdict(case, "unclear", seconds, f"library text reaches the user: {leaks}", out)
        missing = [s for s in case.expect if s.lower() not in out.lower()]
        if missing:
            return Verdict(case, "message", seconds, f"expected {missing}", out)
        return Verdict(case, "ok", seconds, "", out)
    finally:
        if keep is not None:
            dest = keep / case.group / case.name
            shutil.rmtree(dest, ignore_errors=True)
            shutil.copytree(root, dest)
        shutil.rmtree(root, ignore_errors=True)


def load_known_defects() -> dict[str, str]:
    known: dict[str, str] = {}
    path = HERE / "known_defects.txt"
    if not path.exists():
        return known
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        parts = line.split()
        if len(parts) != 2 or parts[1] not in ("crash", "hang", "silent", "unclear", "message"):
            raise SystemExit(f"{path}:{n}: expected 'group/name verdict', got '{line}'")
        known[parts[0]] = parts[1]
    return known


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--augplan", default=str(REPO / "build/bin/augplan"))
    ap.add_argument("--group")
    ap.add_argument("--only")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--verbose", action="store_true")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--timeout-scale", type=float, default=1.0,
                    help="multiply every case's time limit (sanitizer builds run several times slower)")
    ap.add_argument("--keep", help="copy each case's folder here (to reproduce a case by hand)")
    args = ap.parse_args()

    cases = load_groups(args.group)
    if args.only:
        cases = [c for c in cases if args.only in c.name]
    if args.list:
        for c in cases:
            print(f"{c.group}/{c.name}: {c.why}")
        return 0
    if not cases:
        print("campaign: no cases selected", file=sys.stderr)
        return 1
    augplan = str(pathlib.Path(args.augplan).resolve())
    keep = pathlib.Path(args.keep).resolve() if args.keep else None

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        verdicts = list(pool.map(lambda c: judge(c, augplan, keep, args.timeout_scale), cases))

    known = load_known_defects()
    kinds = ["ok", "crash", "hang", "silent", "unclear", "message"]
    by_group: dict[str, dict[str, int]] = {}
    for v in verdicts:
        by_group.setdefault(v.case.group, {k: 0 for k in kinds})[v.kind] += 1
    bad = []
    for v in verdicts:
        listed = known.get(v.case.group + "/" + v.case.name)
        if listed is None and v.kind != "ok":
            bad.append(v)
        elif listed is not None and v.kind != listed:
            v.detail = (f"listed in known_defects.txt as {listed}, now {v.kind}" +
                        (": remove it from the list" if v.kind == "ok" else f" ({v.detail})"))
            bad.append(v)
    for v in verdicts if args.verbose else bad:
        print(f"--- {v.case.group}/{v.case.name} [{v.kind}] {v.detail} ({v.seconds:.2f} s)"
              f"{' - ' + v.case.why if v.case.why else ''}")
        print("    " + "\n    ".join(v.output.strip().splitlines()[-8:]))
    print(f"\n{'group':<12}" + "".join(f"{k:>9}" for k in kinds) + f"{'cases':>9}")
    for g, counts in sorted(by_group.items()):
        print(f"{g:<12}" + "".join(f"{counts[k]:>9}" for k in kinds) + f"{sum(counts.values()):>9}")
    total = {k: sum(c[k] for c in by_group.values()) for k in kinds}
    print(f"{'all':<12}" + "".join(f"{total[k]:>9}" for k in kinds) + f"{len(verdicts):>9}")
    listed_here = sum(1 for v in verdicts if v.case.group + "/" + v.case.name in known)
    print(f"known defects (known_defects.txt): {listed_here}; unexpected results: {len(bad)}")
    slowest = max(verdicts, key=lambda v: v.seconds)
    print(f"slowest case: {slowest.case.group}/{slowest.case.name} {slowest.seconds:.2f} s")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
