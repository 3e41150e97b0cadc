"""Malformed map files and recordings: .apmap (map.load), OctoMap .bt/.ot (map.octomap_load) and
.aprec (core.replay).

Every bad file is built here from a valid one, byte for byte, from the formats' descriptions:
plugins/maps/include/augplan/maps/map_io.hpp (.apmap), OctoMap's AbstractOcTree / OcTree readers
(.bt: 2 bits per child, .ot: f32 log-odds + child mask per node) and
plugins/core/recording_format.hpp with framework/src/codec.cpp (.aprec). The valid files (GOOD_*)
load and run with exit status 0; every case changes one thing.

Structural faults (header, sizes, trailing bytes) are run through `augplan validate`, which checks
the file's structure; bad voxel values, node data and records only show when the file is read,
so those cases use `augplan run`.
"""
import struct

from campaign import Case

RUN = ["run", "p.yaml", "--ticks", "2", "--quiet"]
VALIDATE = ["validate", "p.yaml"]
NAN = float("nan")
INF = float("inf")

# --------------------------------------------------------------------------------------------
# .apmap (map_io.hpp, version 1, little-endian)
#   char[8] "AUGPMAP\0", u32 version, u32 voxels per side (8), f64 voxel size,
#   f32 truncation, f32 ESDF max distance, f32 min weight, u32 flags, u64 block count
#   per block: i32 x, y, z; u8 has_tsdf; u8 has_esdf;
#     [tsdf] 512 x (f32 distance, f32 weight, u8 b, g, r)
#     [esdf] 512 x f32 distance, 512 x u8 flags, 512 x u8 parent
# --------------------------------------------------------------------------------------------
VOXELS = 512
HEADER_BYTES = 8 + 4 + 4 + 8 + 4 + 4 + 4 + 4 + 8
TSDF_BYTES = VOXELS * 11
ESDF_BYTES = VOXELS * 6
OBSERVED, FIXED, INSIDE = 1, 2, 4
NO_PARENT = 255


def map_header(count, voxel=0.1, trunc=0.3, max_distance=2.0, min_weight=1e-4, flags=0, version=1,
               per_side=8, magic=b"AUGPMAP\0"):
    return magic + struct.pack("<IIdfffIQ", version, per_side, voxel, trunc, max_distance, min_weight,
                               flags, count)


def map_block(x, y, z, tsdf=None, esdf=None, has_tsdf=None, has_esdf=None):
    """tsdf: 512 (distance, weight); esdf: 512 (distance, flags, parent); None: layer absent."""
    ht = (tsdf is not None) if has_tsdf is None else has_tsdf
    he = (esdf is not None) if has_esdf is None else has_esdf
    out = struct.pack("<iiiBB", x, y, z, ht, he)
    if tsdf is not None:
        out += b"".join(struct.pack("<ffBBB", d, w, 0, 0, 0) for d, w in tsdf)
    if esdf is not None:
        out += struct.pack("<512f", *[d for d, _, _ in esdf])
        out += bytes(f for _, f, _ in esdf) + bytes(p for _, _, p in esdf)
    return out


def wall_voxels(bx, vs=0.1, wall_x=12):
    """Voxels of block (bx, 0, 0) of a map with a wall in the plane of global voxel x = wall_x."""
    tsdf, esdf = [], []
    for i in range(VOXELS):
        gx = bx * 8 + i % 8
        d = abs(gx - wall_x) * vs if gx != wall_x else -0.05
        tsdf.append((max(min(d, 0.3), -0.3), 1.0))
        esdf.append((max(d, 0.0), OBSERVED | (FIXED if abs(d) < 0.3 else 0) | (INSIDE if d <= 0 else 0),
                     NO_PARENT))
    return tsdf, esdf


def wall_block(bx, patch=None):
    """Block bx of the wall map; patch(i, tsdf_value, esdf_value) -> (tsdf_value, esdf_value)."""
    tsdf, esdf = wall_voxels(bx)
    if patch:
        for i in range(VOXELS):
            tsdf[i], esdf[i] = patch(i, tsdf[i], esdf[i])
    return map_block(bx, 0, 0, tsdf, esdf)


def apmap(blocks, **header):
    count = header.pop("count", len(blocks))
    return map_header(count, **header) + b"".join(blocks)


# A 2.4 x 0.8 x 0.8 m corridor of three blocks along x, all observed, with a wall filling the
# cross-section at x = 1.2 .. 1.3 m (voxel x = 12, in block 1): no path from x = 0.4 to x = 2.0.
GOOD_BLOCKS = [wall_block(0), wall_block(1), wall_block(2)]
GOOD_APMAP = apmap(GOOD_BLOCKS)


def wall_patched(tsdf=None, esdf=None, flags=None, parent=None, weight=None, only_wall=False):
    """The good map with the voxels of block 1 (only the wall's, with only_wall) changed."""
    def patch(i, t, e):
        if only_wall and i % 8 != 4:
            return t, e
        td, tw = t
        ed, ef, ep = e
        return ((td if tsdf is None else tsdf, tw if weight is None else weight),
                (ed if esdf is None else esdf, ef if flags is None else flags, ep if parent is None else parent))
    return apmap([GOOD_BLOCKS[0], wall_block(1, patch), GOOD_BLOCKS[2]])


LOAD = "stages:\n  map: {type: map.load, params: {file: m.apmap}}\n"
# The map consumed by a planner: on the good map RRT* reports no_path (the wall closes the corridor).
PLAN = LOAD + """  mission: {type: plan.mission, params: {start: [0.4, 0.4, 0.4], goal: [2.0, 0.4, 0.4]}}
  rrt:
    type: plan.rrt_star
    params: {collision_radius: 0.15, time_limit: 1.0, max_iterations: 2000}
    inputs: {goal: mission.goal, start: mission.start, map: map.map}
"""


def apmap_case(name, content, expect, why, argv=RUN, pipeline=LOAD):
    return Case("apmap_" + name, {"p.yaml": pipeline, "m.apmap": content}, argv, expect, names="m.apmap", why=why)


def with_count(n):
    return GOOD_APMAP[:HEADER_BYTES - 8] + struct.pack("<Q", n) + GOOD_APMAP[HEADER_BYTES:]


FREE_TSDF = [(0.3, 1.0)] * VOXELS
FREE_ESDF = [(2.0, OBSERVED, NO_PARENT)] * VOXELS

APMAP_CASES = [
    # --- the file itself
    apmap_case("empty_file", b"", ["truncated", "header"], "an empty file", VALIDATE),
    Case("apmap_folder", {"p.yaml": LOAD, "m.apmap/": ""}, VALIDATE, ["folder"], names="m.apmap",
         why="a folder where the map file should be"),
    apmap_case("yaml_text", "stages: {}\n", ["not an augplan map file"], "a text file, not a map", VALIDATE),
    apmap_case("bad_magic", b"AUGPMAQ\0" + GOOD_APMAP[8:], ["bad magic"], "one byte of the magic changed", VALIDATE),
    apmap_case("recording_magic", b"AUGPREC1" + GOOD_APMAP[8:], ["not an augplan map file"],
               "an .aprec recording's magic", VALIDATE),
    apmap_case("magic_only", b"AUGPMAP\0", ["truncated"], "the magic and nothing else", VALIDATE),
    apmap_case("truncated_header", GOOD_APMAP[:30], ["truncated"], "cut inside the header", VALIDATE),
    apmap_case("header_only_count_3", GOOD_APMAP[:HEADER_BYTES], ["truncated", "block 0"],
               "the header announces 3 blocks, none follow", VALIDATE),
    apmap_case("truncated_in_tsdf", GOOD_APMAP[:HEADER_BYTES + 14 + 1000], ["truncated"],
               "cut inside the first block's TSDF voxels", VALIDATE),
    apmap_case("truncated_in_esdf", GOOD_APMAP[:HEADER_BYTES + 14 + TSDF_BYTES + 100], ["truncated"],
               "cut inside the first block's ESDF voxels", VALIDATE),
    apmap_case("truncated_last_byte", GOOD_APMAP[:-1], ["truncated"], "the last byte missing", VALIDATE),
    apmap_case("trailing_byte", GOOD_APMAP + b"\0", ["unexpected bytes"], "one byte after the last block",
               VALIDATE),
    apmap_case("trailing_block", GOOD_APMAP + GOOD_BLOCKS[0], ["unexpected bytes"],
               "a fourth block the count does not include", VALIDATE),
    # --- the header
    apmap_case("version_2", apmap(GOOD_BLOCKS, version=2), ["version 2"], "a future version", VALIDATE),
    apmap_case("version_0", apmap(GOOD_BLOCKS, version=0), ["version 0"], "version 0", VALIDATE),
    apmap_case("block_side_16", apmap(GOOD_BLOCKS, per_side=16), ["16 voxels per side"],
               "blocks of 16^3 voxels", VALIDATE),
    apmap_case("voxel_size_zero", apmap(GOOD_BLOCKS, voxel=0.0), ["voxel size"], "voxel size 0", VALIDATE),
    apmap_case("voxel_size_negative", apmap(GOOD_BLOCKS, voxel=-0.1), ["voxel size"], "voxel size -0.1",
               VALIDATE),
    apmap_case("voxel_size_nan", apmap(GOOD_BLOCKS, voxel=NAN), ["voxel size"], "voxel size NaN", VALIDATE),
    apmap_case("voxel_size_inf", apmap(GOOD_BLOCKS, voxel=INF), ["voxel size"], "voxel size +inf", VALIDATE),
    apmap_case("voxel_size_denormal", apmap(GOOD_BLOCKS, voxel=5e-324), ["voxel size"],
               "voxel size 5e-324 m: 1/voxel_size is inf, every voxel index overflows int", VALIDATE),
    apmap_case("voxel_size_1e-12", apmap(GOOD_BLOCKS, voxel=1e-12), ["voxel size"],
               "voxel size 1e-12 m: coordinates / voxel_size overflow int voxel indices", VALIDATE),
    apmap_case("truncation_nan", apmap(GOOD_BLOCKS, trunc=NAN), ["truncation"],
               "truncation distance NaN (surface_distance never takes the TSDF)"),
    apmap_case("truncation_negative", apmap(GOOD_BLOCKS, trunc=-0.3), ["truncation"], "truncation -0.3 m"),
    apmap_case("max_distance_nan", apmap(GOOD_BLOCKS, max_distance=NAN), ["max distance"],
               "ESDF max distance NaN"),
    apmap_case("max_distance_negative", apmap(GOOD_BLOCKS, max_distance=-2.0), ["max distance"],
               "ESDF max distance -2 m"),
    apmap_case("min_weight_nan", apmap(GOOD_BLOCKS, min_weight=NAN), ["min weight"],
               "min weight NaN: weight >= NaN is false, so no voxel is ever observed"),
    apmap_case("min_weight_negative", apmap(GOOD_BLOCKS, min_weight=-1.0), ["min weight"],
               "min weight -1: never-observed voxels (weight 0) count as observed"),
    apmap_case("unknown_flags", apmap(GOOD_BLOCKS, flags=0xFFFFFFFE), ["flags"],
               "header flag bits 1..31 set; version 1 defines only bit 0", VALIDATE),
    # --- block count
    apmap_case("block_count_2_40", with_count(1 << 40), ["1099511627776", "truncated"],
               "block count 2^40 (must be refused before anything is allocated)"),
    apmap_case("block_count_max", with_count((1 << 64) - 1), ["truncated"], "block count 2^64 - 1"),
    apmap_case("block_count_one_more", with_count(4), ["truncated", "block 3"], "count 4, 3 blocks follow",
               VALIDATE),
    apmap_case("block_count_one_less", with_count(2), ["unexpected bytes"], "count 2, 3 blocks follow",
               VALIDATE),
    # --- block records
    apmap_case("block_flag_2", apmap([GOOD_BLOCKS[0][:12] + b"\x02\x01" + GOOD_BLOCKS[0][14:]] + GOOD_BLOCKS[1:]),
               ["corrupt block record 0"], "has_tsdf = 2", VALIDATE),
    apmap_case("block_without_layers",
               apmap(GOOD_BLOCKS + [map_block(1000, 1000, 1000)]), ["block", "no"],
               "a block record with neither layer, 800 m away (the writer never writes one; it only "
               "stretches the map's bounds and the planners' sampling box)"),
    apmap_case("duplicate_block",
               apmap(GOOD_BLOCKS + [map_block(1, 0, 0, FREE_TSDF, FREE_ESDF)]), ["duplicate", "block"],
               "block (1, 0, 0) twice; the second, all free, silently replaces the wall "
               "(RRT* then plans through it)", pipeline=PLAN),
    apmap_case("block_index_int_max", apmap(GOOD_BLOCKS + [map_block(2**31 - 1, 0, 0, FREE_TSDF, FREE_ESDF)]),
               ["block index"], "a block at x = 2^31 - 1: its voxel indices and bounds (x + 1) overflow int"),
    apmap_case("block_index_int_min", apmap(GOOD_BLOCKS + [map_block(0, -2**31, 0, FREE_TSDF, FREE_ESDF)]),
               ["block index"], "a block at y = -2^31: voxel index y * 8 overflows int"),
    apmap_case("block_index_2_28", apmap(GOOD_BLOCKS + [map_block(0, 0, 2**28, FREE_TSDF, FREE_ESDF)]),
               ["block index"], "a block at z = 2^28: its first voxel index 2^31 overflows int"),
    # --- voxel values
    apmap_case("esdf_1e30", wall_patched(tsdf=0.3, esdf=1e30), ["ESDF", "1e+30"],
               "ESDF distances of 1e30 m (beyond the 2 m max distance) in the wall's block, TSDF free: "
               "RRT* plans through the wall", pipeline=PLAN),
    apmap_case("esdf_1e30_load_only", wall_patched(esdf=1e30, only_wall=True), ["ESDF", "1e+30"],
               "ESDF distances of 1e30 m at the wall voxels"),
    apmap_case("esdf_nan", wall_patched(esdf=NAN), ["ESDF", "nan"], "ESDF distances NaN"),
    apmap_case("esdf_inf", wall_patched(esdf=-INF, only_wall=True), ["ESDF", "inf"], "ESDF distances -inf"),
    apmap_case("tsdf_nan", wall_patched(tsdf=NAN, esdf=1.0), ["TSDF", "nan"],
               "TSDF distances NaN (NaN <= 0 is false: the wall's voxels read Free; RRT* plans through)",
               pipeline=PLAN),
    apmap_case("tsdf_1e30", wall_patched(tsdf=1e30, only_wall=True), ["TSDF", "truncation"],
               "TSDF distances of 1e30 m, far beyond the 0.3 m truncation"),
    apmap_case("tsdf_weight_nan", wall_patched(weight=NAN), ["weight", "nan"], "TSDF weights NaN"),
    apmap_case("tsdf_weight_negative", wall_patched(weight=-1.0), ["weight"], "TSDF weights -1"),
    apmap_case("esdf_flags_unknown_bits", wall_patched(flags=0xE1), ["ESDF", "flags"],
               "ESDF flags with bits 5..7 set (no meaning in version 1)"),
    apmap_case("esdf_parent_out_of_range", wall_patched(parent=100), ["parent"],
               "ESDF parent direction code 100 (valid: 0..26 and 255)"),
]

# --------------------------------------------------------------------------------------------
# OctoMap .bt / .ot
# --------------------------------------------------------------------------------------------
BT_FIRST = "# Octomap OcTree binary file"
OT_FIRST = "# Octomap OcTree file"


def octo_header(first, size, res="0.1", tree_id="OcTree", extra=""):
    return (f"{first}\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
            f"id {tree_id}\nsize {size}\nres {res}\n{extra}data\n").encode()


def bt_data(leaf_bits=0xAAAA, depth_of_leaves=16):
    """Root -> child 7 -> child 0 ... down to the node above depth `depth_of_leaves`, whose 8
    children are leaves (2 bits each: 1 free, 2 occupied, 3 inner). Returns (bytes, node count)."""
    data = struct.pack("<H", 0xC000)                    # root: child 7 is an inner node
    data += struct.pack("<H", 0x0003) * (depth_of_leaves - 2)  # child 0 inner, depths 1 .. 14
    data += struct.pack("<H", leaf_bits)                # the node at depth 15: 8 leaf children
    return data, 1 + (depth_of_leaves - 1) + 8


def ot_data(leaf_logodds=2.0, inner_logodds=2.0, depth_of_leaves=16):
    """Same tree as bt_data, full format: per node f32 log-odds, u8 child mask."""
    data = struct.pack("<fB", inner_logodds, 0x80)
    data += struct.pack("<fB", inner_logodds, 0x01) * (depth_of_leaves - 2)
    data += struct.pack("<fB", inner_logodds, 0xFF)
    data += struct.pack("<fB", leaf_logodds, 0) * 8
    return data, 1 + (depth_of_leaves - 1) + 8


BT_DATA, BT_NODES = bt_data()
OT_DATA, OT_NODES = ot_data()
GOOD_BT = octo_header(BT_FIRST, BT_NODES) + BT_DATA
GOOD_OT = octo_header(OT_FIRST, OT_NODES) + OT_DATA


def octo_pipeline(file):
    return f"stages:\n  map: {{type: map.octomap_load, params: {{file: {file}}}}}\n"


def bt_case(name, content, expect, why, argv=RUN, file="m.bt"):
    return Case("octomap_" + name, {"p.yaml": octo_pipeline(file), file: content}, argv, expect, names=file,
                why=why)


OCTOMAP_CASES = [
    bt_case("empty_file", b"", ["not an OctoMap file"], "an empty .bt file", VALIDATE),
    Case("octomap_folder", {"p.yaml": octo_pipeline("m.bt"), "m.bt/": ""}, VALIDATE, ["folder"], names="m.bt",
         why="a folder where the .bt file should be (today: 'no such file', which is wrong)"),
    bt_case("bad_first_line", b"# Octomap OcTree binery file\n" + GOOD_BT.split(b"\n", 1)[1],
            ["not an OctoMap file", "first line"], "a misspelt first line", VALIDATE),
    bt_case("apmap_bytes", GOOD_APMAP[:200], ["not an OctoMap file"], "an .apmap file named .bt", VALIDATE),
    bt_case("no_data_line", octo_header(BT_FIRST, BT_NODES).replace(b"data\n", b""), ["no 'data' line"],
            "the header never ends", VALIDATE),
    bt_case("color_octree", octo_header(BT_FIRST, BT_NODES, tree_id="ColorOcTree") + BT_DATA,
            ["ColorOcTree", "OcTree"], "a ColorOcTree", VALIDATE),
    bt_case("res_zero", octo_header(BT_FIRST, BT_NODES, res="0") + BT_DATA, ["res"], "resolution 0", VALIDATE),
    bt_case("res_nan", octo_header(BT_FIRST, BT_NODES, res="nan") + BT_DATA, ["res"], "resolution nan", VALIDATE),
    bt_case("res_negative", octo_header(BT_FIRST, BT_NODES, res="-0.1") + BT_DATA, ["res"], "resolution -0.1",
            VALIDATE),
    bt_case("res_1e300", octo_header(BT_FIRST, BT_NODES, res="1e300") + BT_DATA, ["res", "1e+300"],
            "resolution 1e300 m: every voxel centre (key - 32768) * res is inf or beyond any world", VALIDATE),
    bt_case("res_1e-300", octo_header(BT_FIRST, BT_NODES, res="1e-300") + BT_DATA, ["res", "1e-300"],
            "resolution 1e-300 m: metric -> key conversion overflows", VALIDATE),
    bt_case("size_negative", octo_header(BT_FIRST, -5) + BT_DATA, ["size"], "node count -5", VALIDATE),
    bt_case("size_text", octo_header(BT_FIRST, "many") + BT_DATA, ["size"], "node count 'many'", VALIDATE),
    bt_case("size_mismatch", octo_header(BT_FIRST, 1000) + BT_DATA, ["1000 nodes"],
            "the header says 1000 nodes, the data holds 24"),
    bt_case("size_zero_with_data", octo_header(BT_FIRST, 0) + BT_DATA, ["0 nodes", "24"],
            "the header says 0 nodes (an empty map) but 24 nodes of data follow; they are dropped silently"),
    bt_case("truncated_data", GOOD_BT[:-3], ["ends early"], "node data cut short"),
    bt_case("header_only", octo_header(BT_FIRST, BT_NODES), ["ends early"], "no node data at all"),
    bt_case("trailing_bytes", GOOD_BT + b"\xff" * 64, ["bytes after"],
            "64 bytes after the last node (a second tree? a bad copy?) are ignored silently"),
    bt_case("too_deep", octo_header(BT_FIRST, 25) + bt_data(depth_of_leaves=17)[0], ["maximum tree depth"],
            "inner nodes below depth 16"),
    bt_case("huge_leaf_edt", octo_header(BT_FIRST, 2) + struct.pack("<H", 0x8000), ["too large"],
            "one occupied leaf at depth 1 (a 3.3 km cube): its distance field cannot be computed; the "
            "error must still name the file"),
    bt_case("ot_nan_logodds", octo_header(OT_FIRST, OT_NODES) + ot_data(leaf_logodds=NAN)[0], ["log-odds"],
            "NaN log-odds in the leaves", file="m.ot"),
    bt_case("ot_truncated", GOOD_OT[:-7], ["ends early"], "the .ot node data cut short", file="m.ot"),
    bt_case("ot_trailing_bytes", GOOD_OT + b"\0" * 10, ["bytes after"], "10 bytes after the last node",
            file="m.ot"),
]

# --------------------------------------------------------------------------------------------
# .aprec (recording_format.hpp, codec.cpp)
#   "AUGPREC1", u64 type-name length, type name; records: i64 tick, u64 length, payload
#   Goal payload: f64 stamp, 3 x f64 position, u8 has_yaw, f64 yaw, f64 tolerance, i32 id
# --------------------------------------------------------------------------------------------
def rec_header(type_name=b"Goal", magic=b"AUGPREC1", length=None):
    return magic + struct.pack("<Q", len(type_name) if length is None else length) + type_name


def goal_payload(stamp=0.0, pos=(2.0, 0.4, 0.4), tolerance=1.0, goal_id=0):
    return struct.pack("<d3dBddi", stamp, *pos, 0, 0.0, tolerance, goal_id)


def record(payload, tick=0, length=None):
    return struct.pack("<qQ", tick, len(payload) if length is None else length) + payload


def depth_payload(w, h, c, data=None):
    data = struct.pack(f"<{w * h * c}f", *([1.0] * (w * h * c))) if data is None else data
    return (struct.pack("<d3i", 0.0, w, h, c) + data + b"\0" + struct.pack("<Q", 0) + struct.pack("<Q", 0))


GOOD_APREC = rec_header() + record(goal_payload(0.0)) + record(goal_payload(0.1, goal_id=1), tick=1)
REPLAY = "stages:\n  replay: {type: core.replay, params: {file: r.aprec, timing: ticks}}\n"
REPLAY_STAMPS = "stages:\n  replay: {type: core.replay, params: {file: r.aprec}}\n"


def rec_case(name, content, expect, why, argv=RUN, pipeline=REPLAY):
    return Case("aprec_" + name, {"p.yaml": pipeline, "r.aprec": content}, argv, expect, names="r.aprec", why=why)


APREC_CASES = [
    rec_case("empty_file", b"", ["not an augplan recording"], "an empty file", VALIDATE),
    Case("aprec_folder", {"p.yaml": REPLAY, "r.aprec/": ""}, VALIDATE, ["folder"], names="r.aprec",
         why="a folder where the recording should be (today: 'bad magic')"),
    rec_case("bad_magic", b"AUGPREC2" + GOOD_APREC[8:], ["bad magic"], "magic AUGPREC2", VALIDATE),
    rec_case("map_file", GOOD_APMAP, ["not an augplan recording"], "an .apmap file named .aprec", VALIDATE),
    rec_case("truncated_header", GOOD_APREC[:14], ["truncated", "header"], "cut inside the type-name length",
             VALIDATE),
    rec_case("truncated_type_name", GOOD_APREC[:18], ["truncated", "header"], "cut inside the type name",
             VALIDATE),
    rec_case("type_name_length_2_60", rec_header(length=1 << 60), ["corrupt recording header"],
             "type-name length 2^60", VALIDATE),
    rec_case("type_name_unregistered", rec_header(b"Banana") + record(goal_payload()), ["unknown message type",
             "Banana"], "type name Banana: no such message type", VALIDATE),
    rec_case("type_name_not_recordable", rec_header(b"MapHandle") + record(goal_payload()),
             ["unknown message type", "MapHandle"], "MapHandle: a handle to a live object", VALIDATE),
    rec_case("record_length_2_60", rec_header() + record(goal_payload(), length=1 << 60),
             ["record 0", "payload length", "expected a count"],
             "a record length of 2^60"),
    rec_case("record_length_2_32", rec_header() + record(goal_payload(), length=1 << 32),
             ["record 0", "payload length", "bytes are left"],
             "a record length of 2^32 (passes the 2^32 cap; 4 GiB are allocated before the read fails): "
             "must be refused against the bytes left in the file"),
    rec_case("record_length_too_long", rec_header() + record(goal_payload(), length=54),
             ["payload length", "bytes are left"],
             "record length 54, 53 bytes follow"),
    rec_case("record_length_too_short", rec_header() + record(goal_payload(), length=52) + b"\0",
             ["record"], "record length 52 for a 53-byte Goal"),
    rec_case("truncated_record_header", GOOD_APREC[:-60], ["truncated"], "cut inside the second record's header"),
    rec_case("truncated_payload", GOOD_APREC[:-5], ["record 1", "bytes are left"], "cut inside the second record's payload"),
    rec_case("payload_wrong_type", rec_header(b"Pose") + record(goal_payload()), ["Pose", "truncated"],
             "a Goal payload in a Pose recording"),
    rec_case("depth_image_huge", rec_header(b"DepthImage") + record(depth_payload(1 << 15, 1 << 15, 1, b"")),
             ["image"], "a 32768 x 32768 depth image header with no pixel data"),
    rec_case("depth_image_3_channels", rec_header(b"DepthImage") + record(depth_payload(2, 2, 3)),
             ["channel"], "a depth image with 3 channels (a depth image has 1)"),
    rec_case("goal_nan_position", rec_header() + record(goal_payload(pos=(NAN, 0.4, 0.4))), ["nan"],
             "a goal at x = NaN"),
    rec_case("stamp_nan", rec_header() + record(goal_payload(NAN)) + record(goal_payload(0.1), tick=1),
             ["stamp"], "a record stamped NaN (timing: stamps then emits every packet at once)",
             pipeline=REPLAY_STAMPS),
]

CASES = APMAP_CASES + OCTOMAP_CASES + APREC_CASES
