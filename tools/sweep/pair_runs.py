#!/usr/bin/env python3
"""Pair the trials of a candidate run with those of a baseline run from other sweep folders.

`augplan collect --layout online` pairs the rows of one sweep. A candidate configuration is often
flown in a sweep of its own and judged against rows flown earlier, perhaps in several folders
(session 26 of docs/results.md: a candidate on worlds 2027-2046 against two earlier sweeps). This
script reads the long CSVs that `augplan collect DIR --out OUT` writes (OUT/results.csv), takes
each cell's last record of the judging stage, pairs candidate and baseline trials on the swept
`vars.*` keys the two share (and the trial index), and prints each side's successes and failure
causes, per value of --by, and the paired comparison with the two-sided exact McNemar test
(as augplan collect computes it: p = min(1, 2 * P(X <= min(b, c))), X ~ Binomial(b + c, 1/2)).

  tools/sweep/pair_runs.py CANDIDATE.csv BASELINE.csv[:key=value,...] [MORE_BASELINE.csv[:...]]

A ':key=value,...' suffix keeps only that file's cells whose column `key` has `value` (e.g. a
swept option the baseline sweep varied). Baseline files are merged in order; a later file's
trial replaces an earlier one's. Only trials present on both sides are compared. Exit status 2
with a message for a missing file, a missing column or no common trial.
"""
import argparse
import collections
import csv
import math
import sys


def fail(msg):
    print(f"pair_runs.py: {msg}", file=sys.stderr)
    sys.exit(2)


def mcnemar_exact_p(b, c):
    n = b + c
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, i) for i in range(min(b, c) + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def load(spec, stage):
    path, _, filt = spec.partition(":")
    wanted = {}
    for item in filter(None, filt.split(",")):
        key, eq, value = item.partition("=")
        if not eq:
            fail(f"{spec}: filter '{item}': expected key=value")
        wanted[key] = value
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            columns = reader.fieldnames or []
            for need in ["cell", "trial", "stage", "success", *wanted]:
                if need not in columns:
                    fail(f"{path}: no column '{need}' (expected the results.csv of augplan collect)")
            last = {}
            for row in reader:
                if row["stage"] == stage and all(row[k] == v for k, v in wanted.items()):
                    last[row["cell"]] = row  # the cell's last record of that stage
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    return [c for c in columns if c.startswith("vars.")], list(last.values())


def succeeded(row):
    try:
        return float(row["success"]) > 0.5
    except ValueError:
        return False


def describe(name, trials, by):
    fails = collections.Counter(r.get("failure") or "unknown" for r in trials.values() if not succeeded(r))
    causes = ", ".join(f"{k} {v}" for k, v in sorted(fails.items())) or "none"
    lines = [f"{name}: {sum(map(succeeded, trials.values()))}/{len(trials)} successful; failures: {causes}"]
    if by:
        groups = collections.defaultdict(list)
        for r in trials.values():
            groups[r.get(by, "")].append(r)
        for value in sorted(groups):
            g = groups[value]
            lines.append(f"  {by}={value}: {sum(map(succeeded, g))}/{len(g)}")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("candidate", help="results.csv of the candidate (':key=value,...' filters)")
    ap.add_argument("baseline", nargs="+", help="results.csv of the baseline, merged in order")
    ap.add_argument("--stage", default="judge", help="the judging stage whose records count (default judge)")
    ap.add_argument("--by", default=None, help="also count successes per value of this column, e.g. vars.family")
    args = ap.parse_args()

    cand_keys, cand_rows = load(args.candidate, args.stage)
    merged = [load(spec, args.stage) for spec in args.baseline]
    keys = [k for k in cand_keys if all(k in ks for ks, _ in merged)]
    if not keys:
        fail("the candidate and the baseline share no swept vars.* key to pair on")
    ident = lambda r: tuple(r[k] for k in keys) + (r["trial"],)
    cand = {ident(r): r for r in cand_rows}
    base = {}
    for _, rows in merged:
        base.update({ident(r): r for r in rows})
    common = [k for k in cand if k in base]
    if not common:
        fail(f"no trial on both sides (paired on {', '.join(keys)} and trial)")
    cand = {k: cand[k] for k in common}
    base = {k: base[k] for k in common}
    b = sum(1 for k in common if succeeded(cand[k]) and not succeeded(base[k]))
    c = sum(1 for k in common if not succeeded(cand[k]) and succeeded(base[k]))
    both = sum(1 for k in common if succeeded(cand[k]) and succeeded(base[k]))
    print(f"paired on {', '.join(keys)} and trial: {len(common)} trials")
    print("\n".join(describe("candidate", cand, args.by)))
    print("\n".join(describe("baseline", base, args.by)))
    print(f"both {both}, only candidate {b}, only baseline {c}, difference {100.0 * (b - c) / len(common):+.1f} "
          f"points, exact McNemar p = {mcnemar_exact_p(b, c):.4g}")


if __name__ == "__main__":
    main()
