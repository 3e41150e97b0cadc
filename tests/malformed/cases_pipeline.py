"""Malformed pipeline files and command-line overrides (`augplan validate` / `config` / `run`).

tests/framework/pipelines/bad/ holds one file per loader error with its exact message (test
plugins); the cases here use the installed plugins only and add what those do not reach: includes
of odd files, variable expansion, clock and seed limits, encodings, sizes, and the override grammar
(Hydra's `key=value`, `+key`, `++key`, `~key`) on the command line.
"""
import os
import random

from campaign import Case

GOOD_STAGES = """stages:
  world: {type: sim.indoor_world, params: {layout: four_rooms}}
"""

# A source that never ends by itself (one random camera pose per tick) feeding a camera: a run of
# it lasts as long as the clock allows.
ENDLESS = """stages:
  v: {type: sim.random_viewpoints, params: {count: 1000000000}}
"""

# Two connected stages, for the inputs.
CAMERA = """stages:
  v: {type: sim.random_viewpoints, params: {count: 2}}
  cam:
    type: sim.rgbd_camera
    params: {width: 32, height: 24}
    inputs: {world: v.world, pose: v.pose}
"""

INT64_MAX = "9223372036854775807"


def pipeline(name, text, expect, why, argv=None, names="p.yaml", timeout=10.0):
    return Case(name, {"p.yaml": text}, argv or ["validate", "p.yaml"], expect, names=names, why=why,
                timeout=timeout)


def override(name, args, expect, why, base=GOOD_STAGES, command="validate"):
    """A good pipeline and a bad command line: the error must point at the command line."""
    return Case(name, {"p.yaml": base}, [command, "p.yaml"] + args, expect, names="", why=why)


def bomb(levels: int = 9) -> str:
    s = 'vars:\n  a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n'
    prev = "a"
    for n in "bcdefghijk"[:levels - 1]:
        s += f"  {n}: &{n} [" + ",".join(["*" + prev] * 9) + "]\n"
        prev = n
    return s + GOOD_STAGES


def variable_bomb(levels: int = 40) -> str:
    """a1 = a0 a0, a2 = a1 a1, ...: no cycle, but 2^40 bytes once a40 is used."""
    s = "vars:\n  a0: x\n"
    for i in range(1, levels + 1):
        s += f'  a{i}: "${{a{i - 1}}}${{a{i - 1}}}"\n'
    return s + f'stages:\n  world: {{type: sim.indoor_world, params: {{layout: "q${{a{levels}}}"}}}}\n'


def many_stages(n: int = 100_000) -> str:
    lines = ["stages:"] + [f"  s{i}: {{type: sim.indoor_world}}" for i in range(n)]
    lines.append("  last: {type: sim.indoor_world, params: {layuot: x}}")
    return "\n".join(lines) + "\n"


def many_params(n: int = 100_000) -> str:
    lines = ["stages:", "  world:", "    type: sim.indoor_world", "    params:"]
    lines += [f"      p{i}: {i}" for i in range(n)]
    return "\n".join(lines) + "\n"


def binary(n: int = 4096) -> bytes:
    return random.Random(1).randbytes(n)  # the same bytes every run


def fifo(path):
    os.mkfifo(path)  # a reader blocks until a writer comes: there is none


def symlink_to_itself(path):
    os.symlink(path.name, path)


CASES = [
    # ---------------------------------------------------------------- YAML structure (kept)
    pipeline("alias_cycle_in_vars", "vars: {x: &a [*a]}\n" + GOOD_STAGES, ["alias cycle", "p.yaml:1"],
             "a self-referencing alias (used to segfault)"),
    pipeline("alias_cycle_in_mapping", "vars: {x: &a {y: *a}}\n" + GOOD_STAGES, ["alias cycle"],
             "a mapping that contains itself"),
    pipeline("alias_cycle_in_params",
             "stages:\n  world: {type: sim.indoor_world, params: &p {layout: *p}}\n", ["alias cycle"],
             "a stage's params containing themselves"),
    pipeline("alias_bomb_unused", bomb(), ["alias bomb", "1000000 nodes"],
             "billion laughs in an unused variable (used to abort on bad_alloc)"),
    pipeline("nesting_too_deep", "vars: {x: " + "[" * 100 + "]" * 100 + "}\n" + GOOD_STAGES,
             ["deeper than 64"], "100 nested lists"),
    pipeline("nesting_far_too_deep", "vars: {x: " + "[" * 5000 + "]" * 5000 + "}\n" + GOOD_STAGES,
             ["malformed YAML", "p.yaml:1"], "5000 nested lists (yaml-cpp's own depth guard)"),
    Case("override_alias_cycle", {"p.yaml": GOOD_STAGES}, ["validate", "p.yaml", "+vars.x=&a [*a]"],
         ["alias cycle", "command line"], names="", why="the cycle given as an override"),

    # ---------------------------------------------------------------- top level
    pipeline("top_level_list", "- world\n- camera\n", ["must be a mapping", "list"],
             "the file is a YAML list, not a mapping"),
    pipeline("top_level_scalar", "just some text\n", ["must be a mapping", "scalar"],
             "the file is one scalar"),
    pipeline("empty_file", "", ["stages"], "an empty file (no stages)"),
    Case("config_top_level_list", {"p.yaml": "- a\n- b\n"}, ["config", "p.yaml"], ["must be a mapping"],
         names="p.yaml", why="`augplan config` of a list"),
    Case("config_missing_file", {"other.yaml": GOOD_STAGES}, ["config", "p.yaml"], ["not found"],
         names="p.yaml", why="`augplan config` of a file that does not exist"),

    # ---------------------------------------------------------------- includes
    Case("include_self_via_override", {"p.yaml": 'vars: {inc: base}\ninclude: "${inc}.yaml"\n' + GOOD_STAGES,
                                       "base.yaml": "seed: 1\n"},
         ["validate", "p.yaml", "vars.inc=p"], ["include cycle", "p.yaml -> p.yaml"], names="p.yaml",
         why="a variable set on the command line makes the file include itself"),
    Case("include_folder", {"p.yaml": "include: incdir\n" + GOOD_STAGES, "incdir/": ""},
         ["validate", "p.yaml"], ["incdir", "directory"], names="p.yaml",
         why="the include names a folder; the error must say where (p.yaml:1), not only 'incdir'"),
    Case("include_binary_file", {"p.yaml": "include: blob.yaml\n" + GOOD_STAGES, "blob.yaml": binary()},
         ["validate", "p.yaml"], ["UTF-8"], names="blob.yaml",
         why="4 KiB of random bytes included as YAML"),
    Case("include_fifo", {"p.yaml": "include: pipe.yaml\n" + GOOD_STAGES, "pipe.yaml": fifo},
         ["validate", "p.yaml"], ["pipe.yaml", "regular file"], names="p.yaml",
         why="the include is a named pipe nobody writes: reading it blocks forever"),
    Case("include_symlink_loop", {"p.yaml": "include: loop.yaml\n" + GOOD_STAGES, "loop.yaml": symlink_to_itself},
         ["validate", "p.yaml"], ["loop.yaml", "symbolic link"], names="p.yaml",
         why="the include is a symbolic link to itself ('not found' hides why)"),
    pipeline("include_empty_name", 'include: ""\n' + GOOD_STAGES, ["include", "empty"],
             "an empty include file name"),
    Case("include_missing_via_override",
         {"p.yaml": 'vars: {inc: base}\ninclude: "${inc}.yaml"\n' + GOOD_STAGES, "base.yaml": "seed: 1\n"},
         ["validate", "p.yaml", "vars.inc=nothere"], ["nothere.yaml", "vars.inc"], names="",
         why="the override that chose the missing include must be named"),
    Case("include_added_by_override", {"p.yaml": GOOD_STAGES}, ["validate", "p.yaml", "+include=nothere.yaml"],
         ["nothere.yaml"], names="",
         why="+include=... is accepted and then ignored (includes are read before overrides)"),
    Case("include_not_a_mapping", {"p.yaml": "include: inc.yaml\n" + GOOD_STAGES, "inc.yaml": "- a\n- b\n"},
         ["validate", "p.yaml"], ["must be a mapping"], names="inc.yaml", why="an included file that is a list"),

    # ---------------------------------------------------------------- variables
    pipeline("var_cycle_in_text", 'vars: {a: "${b}", b: "${a}"}\n'
             'stages:\n  world: {type: sim.indoor_world, params: {layout: "x${a}"}}\n', ["cycle"],
             "two variables that refer to each other, used inside text"),
    pipeline("var_self_doubling", 'vars: {a: "${a}${a}${a}${a}${a}${a}${a}${a}"}\n'
             'stages:\n  world: {type: sim.indoor_world, params: {layout: "q${a}"}}\n', ["cycle"],
             "a variable made of 8 copies of itself: 8^32 bytes before the cycle guard trips"),
    pipeline("var_expansion_bomb", variable_bomb(), ["variable", "more than"],
             "40 variables each twice the one before: no cycle, 2^40 bytes"),
    pipeline("var_empty_name", 'vars: {a: 1}\nstages:\n  world: {type: sim.indoor_world, params: {layout: "${}"}}\n',
             ["empty variable name"], "'${}' (today: a suggestion to set '+vars.=...')"),
    pipeline("var_unterminated", 'vars: {a: 1}\nstages:\n  world: {type: sim.indoor_world, params: {layout: "${a"}}\n',
             ["unterminated"], "'${a' without '}'"),
    pipeline("var_list_in_text", 'vars: {a: [1, 2]}\nstages:\n  world: {type: sim.indoor_world, params: {layout: "x${a}"}}\n',
             ["'a' is a list"], "a list variable embedded in text"),
    override("var_undefined_in_override", ["world.params.layout=${nope}"], ["command line", "nope"],
             "an override value using an undefined variable"),
    override("vars_not_a_mapping_override", ["++vars=[1, 2]"], ["command line", "vars"],
             "vars replaced by a list on the command line"),

    # ---------------------------------------------------------------- clock
    pipeline("clock_dt_nan", "clock: {dt: .nan}\n" + GOOD_STAGES, ["clock.dt"], "dt is NaN"),
    override("clock_dt_inf_override", ["++clock.dt=.inf"], ["command line", "positive"], "dt = inf"),
    override("clock_dt_negative_override", ["++clock.dt=-1"], ["command line", "positive"], "dt = -1"),
    pipeline("clock_tiny_dt_validate",
             "clock: {dt: 1e-300, duration: 1e300}\n" + ENDLESS, ["clock", "ticks"],
             "1e600 ticks: duration/dt overflows; validate accepts it"),
    pipeline("clock_tiny_dt_run",
             f"clock: {{dt: 1e-300, duration: 1.0, max_ticks: {INT64_MAX}}}\n" + ENDLESS, ["clock", "ticks"],
             "a run of 1e300 ticks must be refused (today: the tick limit overflows and 0 ticks run, exit 0)",
             argv=["run", "p.yaml", "--quiet", "--out", "m.json"]),

    # ---------------------------------------------------------------- seed
    override("seed_negative_override", ["++seed=-1"], ["command line", "non-negative"], "seed -1"),
    pipeline("seed_huge", "seed: 1e30\n" + GOOD_STAGES, ["seed", "integer"], "seed 1e30"),
    override("seed_fraction_override", ["++seed=1.5"], ["command line", "integer"], "seed 1.5"),
    pipeline("seed_string", 'seed: "x"\n' + GOOD_STAGES, ["seed", "integer"], 'seed "x"'),
    override("run_seed_option_negative", ["--seed", "-1", "--quiet"], ["--seed", "non-negative"],
             "`run --seed -1` (today CLI11 prints a 300-digit range)", command="run"),
    override("run_seed_option_overflow", ["--seed", "99999999999999999999", "--quiet", "--out", "m.json"],
             ["--seed", "99999999999999999999"], "a seed past 2^64 is accepted (clamped) by `run --seed`",
             command="run"),
    override("run_ticks_option_overflow", ["--ticks", "99999999999999999999", "--quiet", "--out", "m.json"],
             ["--ticks", "99999999999999999999"], "`run --ticks` past int64 is accepted", command="run"),

    # ---------------------------------------------------------------- unknown keys, wrong types
    override("unknown_top_key_override", ["+descripton=x"], ["command line", "description"],
             "a misspelt top-level key added with '+' becomes a stage; suggest 'description'"),
    override("unknown_clock_key_override", ["+clock.speed=3"], ["command line", "unknown clock key 'speed'"],
             "an unknown clock key added on the command line"),
    override("unknown_stage_key_override", ["++world.colour=red"], ["command line", "unknown stage key 'colour'"],
             "an unknown stage key added on the command line"),
    override("unknown_param_override", ["+world.params.nonexistent=1"], ["command line", "unknown parameter"],
             "an unknown parameter added on the command line"),
    override("unknown_input_key_override", ["cam.inputs.pose={from: v.pose, backedge: true}"],
             ["command line", "did you mean 'back_edge'"], "a long-form input with a misspelt key",
             base=CAMERA),
    override("stage_type_is_list_override", ["v.type=[sim.random_viewpoints]"],
             ["command line", "expected a stage type name"], "a stage type replaced by a list", base=CAMERA),
    override("description_is_map_override", ["++description={a: 1}"], ["command line", "description"],
             "description replaced by a mapping"),
    override("rate_quoted_override", ['++cam.rate="4"'], ["command line", "rate"], "a quoted rate",
             base=CAMERA),

    # ---------------------------------------------------------------- encodings
    pipeline("non_utf8_value", b"stages:\n  world: {type: sim.indoor_world, params: {layout: \"four\xff\xfe_rooms\"}}\n",
             ["UTF-8"], "bytes that are not UTF-8 reach the message as they are"),
    override("non_utf8_override", ["world.params.layout=\udcff\udcfe"], ["command line", "UTF-8"],
             "an override value of bytes FF FE (read as a UTF-16 byte-order mark: the value vanishes, exit 0)"),
    pipeline("nul_byte_in_value", b"stages:\n  world: {type: sim.indoor_world, params: {layout: four\x00_rooms}}\n",
             ["NUL"], "a NUL byte inside a scalar (printed raw today)"),
    pipeline("nul_bytes_at_line_start", b"stages:\n  world: {type: sim.indoor_world}\n\x00\x00junk: [\n",
             ["NUL"], "NUL bytes at the start of a line (today: 'unknown escape character')"),

    # ---------------------------------------------------------------- sizes
    pipeline("scalar_5mb_param", "stages:\n  world: {type: sim.indoor_world, params: {layout: " + "x" * 5_000_000 + "}}\n",
             ["layout"], "a 5 MB layout name: 7 s and 850 MB today (edit distance, the whole value echoed)",
             ),
    pipeline("stages_100k", many_stages(), ["unknown parameter 'layuot'"],
             "100 000 stages, the last with a misspelt parameter: answer fast (9 s today: O(n^2))"),
    pipeline("params_100k_unknown", many_params(), ["unknown parameter 'p0'", "more"],
             "100 000 unknown parameters: answer fast, and do not print 100 000 lines"),

    # ---------------------------------------------------------------- override grammar
    override("override_empty_key", ["=x"], ["command line", "'=x'"], "no key before '='"),
    override("override_double_dot", ["a..b=1"], ["command line", "a..b=1"], "an empty path element"),
    override("override_unclosed_list", ["stages.x.params.y=["], ["command line", "stages.x.params.y=["],
             "an unclosed flow list; the message must quote the override"),
    override("override_yaml_error_argument", ["world.params.layout=a: b: c"], ["argument 1", "world.params.layout"],
             "a malformed value: today the YAML column is printed as the argument number ('argument 5')"),
    override("override_deep_value_argument", ["world.params.layout=" + "[" * 100 + "]" * 100],
             ["argument 1", "deeper than 64"], "a value nested 100 deep: today '(argument 65)'"),
    override("override_delete_missing", ["~missing"], ["command line", "~missing"], "delete a key that is not there"),
    override("override_plusplus_alone", ["++"], ["command line", "'++'"],
             "a lone '++' (CLI11's subcommand terminator) is swallowed and validate succeeds"),
    override("override_triple_plus", ["+++world.params.layout=x"], ["+++world.params.layout=x"],
             "'+++key': today 'stage '+world': stage names are letters...' without the override"),
    override("override_no_value", ["world.params.layout"], ["command line", "key=value"], "no '='"),
    override("override_delete_referenced_stage", ["~v"], ["~v"],
             "deleting a stage others read from: the error must name the override, not only p.yaml",
             base=CAMERA),
    override("config_override_malformed", ["world.params.layout={"], ["command line", "world.params.layout={"],
             "`augplan config` with an unclosed flow mapping", command="config"),

    # ---------------------------------------------------------------- inputs
    override("input_from_missing_stage_override", ["cam.inputs.world=ghost.world"],
             ["command line", "unknown stage 'ghost'"], "an input from a stage that does not exist", base=CAMERA),
    override("input_from_missing_port_override", ["cam.inputs.pose=v.posee"],
             ["command line", "did you mean 'pose'"], "an input from a port that does not exist", base=CAMERA),
    override("input_reference_three_parts", ["cam.inputs.world=v.world.x"], ["command line", "stage.port"],
             "a reference with two dots", base=CAMERA),
    override("input_to_missing_port_override", ["cam.inputs.depth=v.pose"],
             ["command line", "unknown input port 'depth'"], "an input port the camera does not have", base=CAMERA),

    # ---------------------------------------------------------------- run
    Case("run_out_is_folder", {"p.yaml": GOOD_STAGES, "outdir/": ""}, ["run", "p.yaml", "--quiet", "--out", "outdir"],
         ["outdir", "directory"], names="", why="--out names an existing folder"),
]
