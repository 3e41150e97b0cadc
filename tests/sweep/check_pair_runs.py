#!/usr/bin/env python3
"""tools/sweep/pair_runs.py on hand-made results.csv files: pairing on the shared vars.* keys and
the trial, the last judge record per cell, filters, merged baselines, and the exact McNemar p
against hand-computed values; bad input exits 2 with a message naming the file."""
import csv
import os
import subprocess
import sys
import tempfile

TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "sweep", "pair_runs.py")


def write(path, keys, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["cell", "trial", "seed", *keys, "status", "stage", "tick", "success", "failure"])
        for r in rows:
            w.writerow(r)


def run(*args):
    p = subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def expect(cond, what, out=""):
    if not cond:
        print(f"FAILED: {what}\n{out}")
        sys.exit(1)


with tempfile.TemporaryDirectory() as d:
    cand, base1, base2 = (os.path.join(d, n) for n in ("cand.csv", "base1.csv", "base2.csv"))
    keys = ["vars.world", "vars.pair"]
    # Candidate: 10 trials (worlds 1-2 x pairs 0-4); a first planner record and an early judge
    # record per cell that must not count (the last judge record does); trial 1-4 fails.
    rows, cell = [], 0
    for world in (1, 2):
        for pair in range(5):
            fail = world == 1 and pair in (1, 2, 3, 4)
            rows.append([cell, 0, 7, world, pair, "done", "planner", 1, "", ""])
            rows.append([cell, 0, 7, world, pair, "done", "judge", 2, "1", ""])  # superseded
            rows.append([cell, 0, 7, world, pair, "done", "judge", 9, "0" if fail else "1", "timeout" if fail else ""])
            cell += 1
    write(cand, keys, rows)
    # Baseline, two files: world 1 in base1 (all successful but pair 0), world 2 in base2 with a
    # swept option whose value 1 is the one to pair with; value 0 fails everything.
    write(base1, keys, [[w * 5 + p, 0, 7, 1, p, "done", "judge", 9, "0" if p == 0 else "1", "collision_world" if p == 0 else ""]
                        for w, p in [(0, q) for q in range(5)]])
    rows = []
    for k, option in enumerate(("0", "1")):
        for p in range(5):
            ok = option == "1" and p != 4
            rows.append([10 * k + p, 0, 7, 2, p, "done", "judge", 9, "1" if ok else "0", "" if ok else "timeout"])
    with open(base2, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["cell", "trial", "seed", "vars.world", "vars.pair", "planner.params.k", "status", "stage", "tick",
                    "success", "failure"])
        for r in rows:
            w.writerow(r[:5] + [("0", "1")[r[0] // 10]] + r[5:])

    rc, out, err = run(cand, base1, base2 + ":planner.params.k=1", "--by", "vars.world")
    expect(rc == 0, "runs", out + err)
    expect("paired on vars.world, vars.pair and trial: 10 trials" in out, "pairs 10 trials", out)
    expect("candidate: 6/10 successful; failures: timeout 4" in out, "candidate counts (last judge record)", out)
    expect("baseline: 8/10 successful; failures: collision_world 1, timeout 1" in out, "baseline counts, filtered", out)
    expect("  vars.world=1: 1/5" in out and "  vars.world=2: 4/5" in out, "per world", out)
    # Only candidate: world 1 pair 0 and world 2 pair 4 (b = 2); only baseline: world 1 pairs 1-4
    # (c = 4). n = 6: P(X <= 2) = (1 + 6 + 15) / 64 = 0.34375, p = 0.6875.
    expect("both 4, only candidate 2, only baseline 4, difference -20.0 points, exact McNemar p = 0.6875" in out,
           "McNemar", out)
    # Without the filter, base2's option-1 rows (later in the file) replace option 0's: same trials.
    rc, out, _ = run(cand, base1, base2)
    expect("only candidate 2, only baseline 4" in out, "a later row replaces an earlier one", out)
    # Filtered to option 0, every world-2 baseline trial failed: only candidate = world 1 pair 0
    # and world 2 pairs 0-4 (b = 6), only baseline = world 1 pairs 1-4 (c = 4). n = 10:
    # P(X <= 4) = (1 + 10 + 45 + 120 + 210) / 1024, p = 772 / 1024 = 0.7539.
    rc, out, _ = run(cand, base1, base2 + ":planner.params.k=0")
    expect("both 0, only candidate 6, only baseline 4, difference +20.0 points, exact McNemar p = 0.7539" in out,
           "filter value 0", out)
    # One-sided: b = 0, c = 6 of a 6-trial comparison: p = 2 / 64 = 0.03125.
    write(os.path.join(d, "all_fail.csv"), keys, [[p, 0, 7, 1, p, "done", "judge", 9, "0", "timeout"] for p in range(6)])
    write(os.path.join(d, "all_ok.csv"), keys, [[p, 0, 7, 1, p, "done", "judge", 9, "1", ""] for p in range(6)])
    rc, out, _ = run(os.path.join(d, "all_fail.csv"), os.path.join(d, "all_ok.csv"))
    expect("both 0, only candidate 0, only baseline 6, difference -100.0 points, exact McNemar p = 0.03125" in out,
           "p for 0 vs 6", out)
    # Bad input: located messages, exit 2.
    rc, _, err = run(os.path.join(d, "missing.csv"), base1)
    expect(rc == 2 and "missing.csv" in err, "a missing file", err)
    rc, _, err = run(cand, base2 + ":no.such.key=1")
    expect(rc == 2 and "no column 'no.such.key'" in err, "a filter on a missing column", err)
    rc, _, err = run(cand, base2 + ":k")
    expect(rc == 2 and "expected key=value" in err, "a malformed filter", err)
    other = os.path.join(d, "other.csv")
    write(other, ["vars.world", "vars.pair"], [[0, 0, 7, 9, 9, "done", "judge", 9, "1", ""]])
    rc, _, err = run(cand, other)
    expect(rc == 2 and "no trial on both sides" in err, "no common trial", err)
print("ok: pairing, filters, merging, McNemar p and errors")
