"""Malformed sweep files, sweep command lines and sweep folders (`augplan sweep`, `sweep --status`,
`run-cell`, `collect`).

Sweep folders are written by hand in the layout `augplan sweep` leaves (docs/sweeps.md, "Files"):
DIR/sweep.json, DIR/cells.jsonl, DIR/<index>/{DONE|FAILED, metrics.json, ...}. The manifest names
the pipeline by absolute path, so it is written when the case runs (a callable in `files`).
"""
import json
import os

from campaign import Case

GOOD = "stages:\n  world: {type: sim.indoor_world, params: {layout: four_rooms}}\n"
LAYOUTS = ["four_rooms", "industrial_hall"]
GRID_ARG = "world.params.layout=" + ",".join(LAYOUTS)


def sweep_file(name, text, expect, why, extra=(), files=None, timeout=10.0, names="sw.yaml"):
    """`augplan sweep --sweep sw.yaml --out out --dry-run`: the error must name sw.yaml."""
    f = {"p.yaml": GOOD, "sw.yaml": text}
    f.update(files or {})
    return Case(name, f, ["sweep", "--sweep", "sw.yaml", "--out", "out", "--dry-run", *extra], expect,
                names=names, why=why, timeout=timeout)


def sweep_cli(name, args, expect, why, files=None, names="", grid=True, timeout=10.0):
    """`augplan sweep p.yaml [-m GRID_ARG] ARGS`: the error must name the bad argument."""
    f = {"p.yaml": GOOD}
    f.update(files or {})
    argv = ["sweep", "p.yaml"] + (["-m", GRID_ARG] if grid else []) + list(args)
    return Case(name, f, argv, expect, names=names, why=why, timeout=timeout)


# ------------------------------------------------------------------------ sweep folders

def _real_root(path):
    """The case folder (as getcwd() reports it) of a file at DIR/<name> or DIR/<i>/<name>."""
    return os.path.realpath(path.parent.parent)


def manifest(patch=None, pipeline="p.yaml", cells=2):
    def write(path):
        j = {"format": "augplan-sweep-1",
             "pipeline": os.path.join(_real_root(path), pipeline),
             "fixed": [],
             "axes": [{"key": "world.params.layout", "values": LAYOUTS}],
             "trials": 1, "seed": 0, "cells": cells,
             "run": {"threads": 1, "timeout_s": 0.0, "max_ticks": None, "plugin_paths": []},
             "command": "augplan sweep p.yaml -m " + GRID_ARG + " --out s"}
        if patch:
            patch(j)
        path.write_text(json.dumps(j, indent=2) + "\n")
    return write


def cell_lines(n=2):
    out = ""
    for i in range(n):
        layout = LAYOUTS[i % len(LAYOUTS)]
        out += json.dumps({"index": i, "trial": 0, "seed": 0, "values": {"world.params.layout": layout},
                           "overrides": ["world.params.layout=" + layout, "++seed=0"]}) + "\n"
    return out


def done_record(i):
    return json.dumps({"index": i, "trial": 0, "seed": 0, "status": "done", "exit_code": 0, "wall_s": 0.05,
                       "started": "2026-01-01T00:00:00+0000", "finished": "2026-01-01T00:00:00+0000",
                       "host": "h"}, indent=2) + "\n"


METRICS = json.dumps({"augplan_version": "0.1.0", "pipeline": "p.yaml", "seed": 0, "status": "ok", "ticks": 1,
                      "sim_time": 0.1, "stop_reason": "all sources ended",
                      "records": [{"stage": "world", "tick": 0, "time": 0.0, "summary": True,
                                   "values": {"success": 1.0}, "labels": {}}]}) + "\n"


def folder(done=(0, 1), patch=None, pipeline="p.yaml", cells=None, extra=None, with_pipeline=True):
    """A finished (or partly finished) 2-cell sweep in s/; `extra` replaces or adds files."""
    f = {"p.yaml": GOOD} if with_pipeline else {}
    f["s/sweep.json"] = manifest(patch, pipeline)
    f["s/cells.jsonl"] = cell_lines() if cells is None else cells
    for i in range(2):
        f[f"s/{i}/"] = ""
    for i in done:
        f[f"s/{i}/DONE"] = done_record(i)
        f[f"s/{i}/metrics.json"] = METRICS
        f[f"s/{i}/log.txt"] = "ran 1 ticks\n"
    for k, v in (extra or {}).items():
        if v is None:
            f.pop(k, None)
        else:
            f[k] = v
    return f


def state(name, files, argv, expect, why, names):
    return Case(name, files, argv, expect, names=names, why=why)


def _set(key, value):
    def patch(j):
        j[key] = value
    return patch


CASES = [
    # ------------------------------------------------------------------ sweep file: YAML
    sweep_file("alias_cycle_grid", "pipeline: p.yaml\ngrid: &g\n  world.params.layout: *g\n", ["alias cycle"],
               "a grid that contains itself"),
    sweep_file("alias_cycle_overrides", "pipeline: p.yaml\noverrides: &o [*o]\n", ["alias cycle"],
               "an overrides list that contains itself"),
    sweep_file("top_level_list", "- pipeline: p.yaml\n", ["a sweep file is a mapping"], "a list, not a mapping"),
    sweep_file("empty_file", "", ["a sweep file is a mapping"], "an empty sweep file"),
    sweep_file("non_utf8", b"pipeline: p\xff.yaml\n", ["UTF-8"], "a file name that is not UTF-8"),
    sweep_file("duplicate_grid_key", "pipeline: p.yaml\ngrid:\n  world.params.seed: [1, 2]\n  world.params.seed: [3, 4]\n",
               ["duplicate key"], "the same grid key twice"),

    # ------------------------------------------------------------------ sweep file: keys and values
    sweep_file("unknown_top_key", "pipeline: p.yaml\ntrails: 3\n", ["unknown key 'trails'", "trials"],
               "'trails' for 'trials'"),
    sweep_file("unknown_param_in_grid", "pipeline: p.yaml\ngrid:\n  world.params.layuot: [four_rooms, industrial_hall]\n",
               ["layuot", "did you mean 'layout'"],
               "a misspelt grid key: today the error says '<command line> (argument 1)', not sw.yaml"),
    sweep_file("unknown_param_in_overrides", 'pipeline: p.yaml\noverrides: ["world.params.nope=1"]\n',
               ["unknown parameter 'nope'"], "a fixed override the pipeline rejects; the sweep file must be named"),
    sweep_file("grid_value_null", "pipeline: p.yaml\ngrid:\n  world.params.seed:\n", ["no values"],
               "a grid key with no value is swept over 'null' (exit 0)"),
    sweep_file("grid_not_a_mapping", "pipeline: p.yaml\ngrid: [a, b]\n", ["'grid' must map"], "grid is a list"),
    sweep_file("missing_pipeline_key", "grid:\n  world.params.seed: [1, 2]\n", ["missing 'pipeline'"],
               "no pipeline"),
    sweep_file("pipeline_not_found", "pipeline: nothere.yaml\n", ["nothere.yaml", "not found"],
               "the pipeline does not exist"),
    sweep_file("pipeline_is_folder", "pipeline: pdir\n", ["pdir", "directory"],
               "the pipeline is a folder: today the message names the folder but not sw.yaml",
               files={"pdir/": ""}),
    sweep_file("pipeline_is_malformed", "pipeline: bad.yaml\n", ["bad.yaml", "must be a mapping"],
               "the pipeline is a YAML list", files={"bad.yaml": "- a\n"}, names="bad.yaml"),
    sweep_file("trials_zero", "pipeline: p.yaml\ntrials: 0\n", ["'trials' must be at least 1"], "trials 0"),
    sweep_file("trials_int_overflow", "pipeline: p.yaml\ntrials: 3000000000\n", ["trials", "3000000000"],
               "3e9 trials wrap to a negative int ('--trials must be at least 1', no file named)"),
    sweep_file("trials_fraction", "pipeline: p.yaml\ntrials: 2.5\n", ["'trials' must be an integer"], "trials 2.5"),
    sweep_file("seed_negative", "pipeline: p.yaml\nseed: -1\n", ["'seed' must be at least 0"], "seed -1"),
    sweep_file("seed_plus_trials_overflow", "pipeline: p.yaml\nseed: 9223372036854775807\ntrials: 3\n", ["seed"],
               "base seed + trial index overflows: cells get seeds -9223372036854775808, ... (exit 0)"),
    sweep_file("seed_swept", "pipeline: p.yaml\ngrid:\n  seed: [1, 2]\n", ["'seed' cannot be swept"],
               "seed as a grid key: today the message does not name sw.yaml"),

    # ------------------------------------------------------------------ sweep functions
    sweep_file("range_step_zero", "pipeline: p.yaml\ngrid:\n  world.params.seed: range(1, 10, 0)\n",
               ["step must not be 0"], "range with step 0"),
    sweep_file("range_empty", "pipeline: p.yaml\ngrid:\n  world.params.seed: range(10, 1)\n", ["is empty"],
               "range(10, 1)"),
    sweep_file("range_nan", "pipeline: p.yaml\ngrid:\n  world.params.seed: range(0, .nan)\n",
               ["finite number"], "range(0, .nan)"),
    sweep_file("range_four_arguments", "pipeline: p.yaml\ngrid:\n  world.params.seed: range(0, 5, 1, 2)\n",
               ["1 to 3 arguments"], "range with 4 arguments"),
    sweep_file("range_unclosed", "pipeline: p.yaml\ngrid:\n  world.params.seed: range(0, 5\n", ["range(0, 5", "')'"],
               "'range(0, 5' is taken as a plain value and fails per cell, without naming sw.yaml"),
    sweep_file("range_in_flow_list", "pipeline: p.yaml\ngrid:\n  world.params.seed: [range(0, 3), 7]\n", ["range("],
               "a range inside a YAML flow list is split at its comma into 'range(0' and '3)'"),
    sweep_file("range_int64_overflow",
               "pipeline: p.yaml\ngrid:\n  world.params.mesh_scale: range(0, 9223372036854775807, 4611686018427387904)\n",
               ["out of range"], "x += step overflows int64 and the loop never ends (values 0 and 4.6e18 only)",
               timeout=5),
    sweep_file("range_10_to_the_18_values", "pipeline: p.yaml\ngrid:\n  world.params.seed: range(0, 9223372036854775807)\n",
               ["more than 10^7"], "the count is known at once, but 10^7 strings are built first (8 s)", timeout=3),
    sweep_file("range_exactly_1e7_floats",
               "pipeline: p.yaml\ngrid:\n  world.params.clutter_density: range(0.0, 1.0, 0.0000001)\n",
               ["10000000", "cells"], "10^7 values pass the 10^7 check; then 10^7 cells are validated one by one"),
    sweep_file("choice_empty", "pipeline: p.yaml\ngrid:\n  world.params.seed: choice()\n", ["one or more values"],
               "choice()"),
    sweep_file("glob_not_a_variable", "pipeline: p.yaml\ngrid:\n  world.params.layout: glob(four*)\n",
               ["vars.NAME"], "glob on a parameter"),
    sweep_file("glob_no_declared_choices", "pipeline: p.yaml\ngrid:\n  vars.sensor: glob(raw*)\n",
               ["no declared choices"], "glob on a variable no include names"),
    sweep_file("hydra_shuffle", "pipeline: p.yaml\ngrid:\n  world.params.seed: shuffle(1, 2)\n", ["shuffle"],
               "Hydra's shuffle()"),

    # ------------------------------------------------------------------ size
    sweep_file("grid_of_1e6_points",
               "pipeline: p.yaml\ngrid:\n  world.params.seed: range(0, 100)\n"
               "  world.params.clutter_density: range(0.0, 10.0, 0.1)\n"
               "  world.params.thin_rate: range(0.0, 5.0, 0.05)\n",
               ["1000000 cells"], "100 x 100 x 100 grid points: each is validated before anything runs"),
    sweep_file("trials_1e6_dry_run", "pipeline: p.yaml\ntrials: 1000000\n", ["1000000 cells"],
               "a dry run of 10^6 cells creates 10^6 folders; more than 100 000 cells should need a flag"),

    # ------------------------------------------------------------------ command line and backends
    sweep_cli("multirun_unclosed_range", ["-m", "world.params.seed=range(0,3", "--out", "out", "--dry-run"],
              ["argument", "missing ')'"], "an unclosed range on the command line", grid=False),
    sweep_cli("slurm_arg_newline", ["--out", "out", "--backend", "slurm", "--dry-run",
                                    "--slurm-arg=--time=1\ntouch INJECTED"], ["--slurm-arg", "newline"],
              "a newline in --slurm-arg becomes a shell line of the sbatch script"),
    sweep_cli("slurm_arg_array", ["--out", "out", "--backend", "slurm", "--dry-run", "--slurm-arg=--array=0-5"],
              ["--array"], "--slurm-arg=--array=... contradicts the array the sweep writes"),
    sweep_cli("slurm_arg_not_an_option", ["--out", "out", "--backend", "slurm", "--dry-run", "--slurm-arg=partition=x"],
              ["--slurm-arg", "partition=x"], "'#SBATCH partition=x' is not an sbatch option"),
    sweep_cli("cells_per_task_zero", ["--out", "out", "--backend", "slurm", "--dry-run", "--cells-per-task", "0"],
              ["--cells-per-task", "at least 1"], "today CLI11 prints a 300-digit range"),
    sweep_cli("timeout_nan", ["--out", "out", "--dry-run", "--timeout", "nan"], ["--timeout"],
              "NaN passes the check and is stored as null: the folder can no longer be read"),
    sweep_cli("seed_option_overflow", ["--out", "out", "--dry-run", "--seed", "99999999999999999999"], ["--seed"],
              "a base seed past int64 is clamped to 9223372036854775807 (exit 0)"),
    sweep_cli("out_is_a_file", ["--out", "afile", "--dry-run"], ["afile", "not a directory"],
              "--out names a file", files={"afile": "x"}),
    Case("status_wait_nan", folder(done=()), ["sweep", "--status", "s", "--wait", "nan"], ["--wait"], names="",
         why="--wait nan with pending cells polls forever"),
    Case("run_cell_huge_range", folder(done=()), ["run-cell", "s", "--cells", "0-2000000000"],
         ["0-2000000000"], names="", why="2e9 indices are listed (8 GB) before the range is checked"),

    # ------------------------------------------------------------------ sweep folders: cell records
    state("status_corrupt_done", folder(extra={"s/0/DONE": "garbage\n"}), ["sweep", "--status", "s"], ["1 done"],
          "a DONE file that is not a record counts as done", names="0/DONE"),
    state("status_done_is_folder", folder(done=(1,), extra={"s/0/DONE/": ""}), ["sweep", "--status", "s"], ["1 done"],
          "a folder named DONE counts as done", names="0/DONE"),
    state("run_cell_done_is_folder", folder(done=(1,), pipeline="gone.yaml", extra={"s/0/DONE/": ""}),
          ["run-cell", "s", "--cell", "0"], ["FAILED"],
          "run-cell skips a cell whose DONE is a folder ('already done'); run, it fails: gone.yaml is missing",
          names="0/DONE"),
    state("status_cells_truncated", folder(cells=cell_lines(1)), ["sweep", "--status", "s"], ["sweep.json"],
          "sweep.json says 2 cells, cells.jsonl lists 1: status reports 1 cell, all done", names="cells.jsonl"),
    state("run_cell_pipeline_gone", folder(done=(), pipeline="gone.yaml"), ["run-cell", "s", "--cell", "0"],
          ["not found"], "the manifest's pipeline is gone: run-cell only says 'exit code 2 (invalid pipeline)'",
          names="gone.yaml"),

    # ------------------------------------------------------------------ sweep folders: manifest
    state("status_garbage_manifest", folder(extra={"s/sweep.json": "not json {\n"}), ["sweep", "--status", "s"],
          ["line 1"], "sweep.json is not JSON", names="sweep.json"),
    state("collect_garbage_manifest", folder(extra={"s/sweep.json": b"\x00\x01\x02garbage"}), ["collect", "s"],
          ["sweep.json"], "sweep.json is binary", names="sweep.json"),
    state("status_manifest_wrong_type", folder(patch=_set("trials", "two")), ["sweep", "--status", "s"], ["trials"],
          "trials is a string: today '[json.exception.type_error.302] type must be number'", names="sweep.json"),
    state("status_manifest_is_array", folder(extra={"s/sweep.json": "[1, 2, 3]\n"}), ["sweep", "--status", "s"],
          ["not an augplan sweep"], "sweep.json is a JSON array: today 'cannot use value() with array'",
          names="sweep.json"),
    state("status_job_id_injection", folder(patch=_set("slurm_jobs", [{"job_id": "1;touch INJECTED;"}])),
          ["sweep", "--status", "s"], ["job"],
          "a Slurm job id from sweep.json is pasted into a shell command (squeue -j 1;touch INJECTED;)",
          names="sweep.json"),
    state("status_garbage_cells", folder(cells=b"\x00\x01\x02\n"), ["sweep", "--status", "s"],
          ["cells.jsonl:1"], "cells.jsonl is binary", names="cells.jsonl"),

    # ------------------------------------------------------------------ sweep folders: results read by collect
    state("collect_metrics_truncated", folder(extra={"s/0/metrics.json": '{"records": [\n'}), ["collect", "s"],
          ["cell 0"], "a DONE cell's metrics.json is cut short: a warning, exit 0", names="0/metrics.json"),
    state("collect_metrics_is_array", folder(extra={"s/0/metrics.json": "[1, 2]\n"}), ["collect", "s"],
          ["records"], "metrics.json is an array: 'cannot use value() with array', no file named",
          names="0/metrics.json"),
    state("collect_record_wrong_types",
          folder(extra={"s/0/metrics.json": '{"records": [{"stage": "w", "tick": "x", "values": {"a": 1}}]}\n'}),
          ["collect", "s"], ["tick"], "a record's tick is a string: 'type must be number', no file named",
          names="0/metrics.json"),
    state("collect_metrics_is_folder", folder(extra={"s/0/metrics.json": None, "s/0/metrics.json/": ""}),
          ["collect", "s"], ["directory"], "metrics.json is a folder: a parse-error warning, exit 0",
          names="0/metrics.json"),
    state("collect_not_a_sweep", {"s/": "", "s/notes.txt": "x\n"}, ["collect", "s"], ["no sweep.json"],
          "a folder without a manifest", names="s"),
]
