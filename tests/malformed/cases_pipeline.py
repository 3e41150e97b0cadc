"""Malformed pipeline files and command-line overrides (`augplan validate` / `augplan run`)."""
from campaign import Case

GOOD_STAGES = """stages:
  world: {type: sim.indoor_world, params: {layout: four_rooms}}
"""


def pipeline(name, text, expect, why, argv=None, names="p.yaml"):
    return Case(name, {"p.yaml": text}, argv or ["validate", "p.yaml"], expect, names=names, why=why)


def bomb(levels: int = 9) -> str:
    s = 'vars:\n  a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n'
    prev = "a"
    for n in "bcdefghijk"[:levels - 1]:
        s += f"  {n}: &{n} [" + ",".join(["*" + prev] * 9) + "]\n"
        prev = n
    return s + GOOD_STAGES


CASES = [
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
]
