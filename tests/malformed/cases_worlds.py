"""Malformed world inputs: layout YAML, OBJ/PLY meshes, world-generator parameters (sim.indoor_world,
sim.random_viewpoints), mission/waypoint coordinates (plan.mission, sim.path_follower, sim.mav) and
camera intrinsics (sim.rgbd_camera).

Every case is a small pipeline `p.yaml` run for two ticks. A file-reader case names the bad file
(`names=`); a parameter case names the pipeline file. Coordinates far outside any indoor world
(1e20 m, 1e30 m) are the inputs that used to reach Embree, whose ray validity assertion aborts the
process (rays with an origin beyond ~1.8e18): the readers should refuse them with a range error.
sim.random_viewpoints is used where the defect only shows once rays are cast from inside the
world's bounds; it reads `file` exactly as sim.indoor_world does.
"""
import struct

from campaign import Case

RUN = ["run", "p.yaml", "--ticks", "2", "--quiet"]

# A closed tetrahedron (outward faces): the good mesh that the bad ones are variations of.
TETRA_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
SHELL = "shell: {min: [-2, -2, 0], max: [2, 2, 2.5]}\n"


def world_pipeline(file: str, extra: str = "", stage: str = "sim.indoor_world") -> str:
    if stage == "sim.random_viewpoints":
        return f"stages:\n  views: {{type: sim.random_viewpoints, params: {{file: {file}, count: 2{extra}}}}}\n"
    return f"stages:\n  world: {{type: {stage}, params: {{file: {file}{extra}}}}}\n"


def layout(name, text, expect, why, extra="", stage="sim.indoor_world", more=None):
    files = {"p.yaml": world_pipeline("layout.yaml", extra, stage), "layout.yaml": text}
    files.update(more or {})
    return Case(name, files, RUN, expect, names="layout.yaml", why=why)


def obj_text(vertices=TETRA_V, faces=TETRA_F) -> str:
    s = "".join(f"v {x} {y} {z}\n" for x, y, z in vertices)
    return s + "".join("f " + " ".join(str(i + 1) for i in f) + "\n" for f in faces)


def mesh(name, filename, content, expect, why, extra="", stage="sim.indoor_world"):
    files = {"p.yaml": world_pipeline(filename, extra, stage), filename: content}
    return Case(name, files, RUN, expect, names=filename, why=why)


def ply_ascii(vertices=TETRA_V, faces=TETRA_F, header_extra="") -> str:
    s = "ply\nformat ascii 1.0\n" + header_extra
    s += f"element vertex {len(vertices)}\nproperty float x\nproperty float y\nproperty float z\n"
    s += f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n"
    s += "".join(f"{x} {y} {z}\n" for x, y, z in vertices)
    return s + "".join(f"{len(f)} " + " ".join(str(i) for i in f) + "\n" for f in faces)


def ply_binary(vertices=TETRA_V, faces=TETRA_F, index_type="int", before="", vertex_count=None) -> bytes:
    """binary_little_endian PLY; `before` is header text inserted before the vertex element."""
    codes = {"int": "<i", "uint": "<I", "float": "<f"}
    n = len(vertices) if vertex_count is None else vertex_count
    head = ("ply\nformat binary_little_endian 1.0\n" + before +
            f"element vertex {n}\nproperty float x\nproperty float y\nproperty float z\n"
            f"element face {len(faces)}\nproperty list uchar {index_type} vertex_indices\nend_header\n")
    body = b"".join(struct.pack("<fff", *v) for v in vertices)
    for f in faces:
        body += struct.pack("<B", len(f)) + b"".join(struct.pack(codes[index_type], i) for i in f)
    return head.encode() + body


def param_case(name, text, expect, why):
    return Case(name, {"p.yaml": text}, RUN, expect, names="p.yaml", why=why)


def generator(name, params, expect, why):
    return param_case(name, f"stages:\n  world: {{type: sim.indoor_world, params: {{{params}}}}}\n", expect, why)


def camera(name, params, expect, why, pose_frame="optical"):
    key = params.split(":")[0]
    size = ", ".join(f"{k}: {v}" for k, v in (("width", 32), ("height", 24)) if k != key)
    text = ("stages:\n"
            "  world: {type: sim.indoor_world, params: {layout: four_rooms}}\n"
            "  flight: {type: sim.path_follower, params: {waypoints: [[-3, -3, 1.2], [-2, -3, 1.2]]}}\n"
            "  camera:\n"
            "    type: sim.rgbd_camera\n"
            f"    inputs: {{world: world.world, pose: flight.{'pose' if pose_frame == 'body' else 'camera_pose'}}}\n"
            f"    params: {{{size}, pose_frame: {pose_frame}, {params}}}\n")
    return param_case(name, text, expect, why)


def mission(name, params, expect, why):
    """plan.mission -> sim.mav -> sim.rgbd_camera: the start reaches the camera's rays."""
    text = ("stages:\n"
            "  world: {type: sim.indoor_world, params: {layout: four_rooms}}\n"
            f"  mission: {{type: plan.mission, params: {{{params}}}}}\n"
            "  mav: {type: sim.mav, inputs: {start: mission.start}}\n"
            "  camera:\n"
            "    type: sim.rgbd_camera\n"
            "    inputs: {world: world.world, pose: mav.camera_pose}\n"
            "    params: {width: 32, height: 24}\n")
    return param_case(name, text, expect, why)


def mission_eval(name, params, expect, why):
    """plan.mission judged online by eval.planning against the world (no camera)."""
    text = ("stages:\n"
            "  world: {type: sim.indoor_world, params: {layout: four_rooms}}\n"
            f"  mission: {{type: plan.mission, params: {{{params}}}}}\n"
            "  mav: {type: sim.mav, inputs: {start: mission.start}}\n"
            "  eval:\n"
            "    type: eval.planning\n"
            "    params: {time_budget: [5, 1], collision_radius: 0.3}\n"
            "    inputs: {goal: mission.goal, start: mission.start, state: mav.state, world: world.world}\n")
    return param_case(name, text, expect, why)


def follower(name, waypoints, expect, why, stage_params=""):
    text = ("stages:\n"
            "  world: {type: sim.indoor_world, params: {layout: four_rooms}}\n"
            f"  flight: {{type: sim.path_follower, params: {{waypoints: {waypoints}{stage_params}}}}}\n"
            "  camera:\n"
            "    type: sim.rgbd_camera\n"
            "    inputs: {world: world.world, pose: flight.camera_pose}\n"
            "    params: {width: 32, height: 24}\n")
    return param_case(name, text, expect, why)


def mav(name, params, expect, why):
    text = ("stages:\n"
            "  world: {type: sim.indoor_world, params: {layout: four_rooms}}\n"
            f"  mav: {{type: sim.mav, params: {{{params}}}}}\n"
            "  camera:\n"
            "    type: sim.rgbd_camera\n"
            "    inputs: {world: world.world, pose: mav.camera_pose}\n"
            "    params: {width: 32, height: 24}\n")
    return param_case(name, text, expect, why)


def box(extra: str) -> str:
    return SHELL + "objects:\n  - {type: box, center: [0, 0, 0.5], size: [0.5, 0.5, 1]" + extra + "}\n"


def mesh_in_layout(mesh_file: str, mesh_content, obj_extra: str = "") -> dict:
    files = {"layout.yaml": SHELL + f"objects:\n  - {{type: mesh, file: {mesh_file}, position: [0, 0]{obj_extra}}}\n"}
    if mesh_content is not None:
        files[mesh_file] = mesh_content
    return files


def layout_mesh(name, mesh_file, mesh_content, expect, why, obj_extra=""):
    files = {"p.yaml": world_pipeline("layout.yaml")}
    files.update(mesh_in_layout(mesh_file, mesh_content, obj_extra))
    return Case(name, files, RUN, expect, names=mesh_file, why=why)


CASES = [
    # ---- layout YAML: huge counts and sizes ---------------------------------------------------
    layout("layout_clutter_count_1e9",
           SHELL + "clutter:\n  - {region: {min: [-1.5, -1.5], max: [1.5, 1.5]}, count: [1e9, 1e9]}\n",
           ["count", "10000"], "clutter count [1e9, 1e9]: a billion rejection-sampled items (hangs); "
           "the scalar form is capped at 10000"),
    layout("layout_clutter_count_1e10",
           SHELL + "clutter:\n  - {region: {min: [-1.5, -1.5], max: [1.5, 1.5]}, count: [1e10, 1e10]}\n",
           ["count", "10000"], "clutter count [1e10, 1e10] overflows int (silently 0 items)"),
    layout("layout_clutter_count_fraction",
           SHELL + "clutter:\n  - {region: {min: [-1.5, -1.5], max: [1.5, 1.5]}, count: 2.5}\n",
           ["count", "integer"], "a fractional item count (silently truncated)"),
    layout("layout_clutter_count_inf",
           SHELL + "clutter:\n  - {region: {min: [-1.5, -1.5], max: [1.5, 1.5]}, count: .inf}\n",
           ["count"], "an infinite item count"),
    layout("layout_clutter_region_1e300",
           "objects:\n  - {type: box, center: [0, 0, 0.5], size: [1, 1, 1]}\n"
           "clutter:\n  - {region: {min: [-1e300, -1e300], max: [1e300, 1e300]}, count: 3}\n",
           ["min", "within 100000 m"], "a clutter region of 1e300 m (no shell to clip it): items land at ~1e299 m",
           stage="sim.random_viewpoints"),
    layout("layout_shelf_width_1e9",
           SHELL + "objects:\n  - {type: shelf, position: [0, 0], size: [1e9, 0.35, 1.8]}\n",
           ["size", "range"], "a shelf 1e9 m wide: its item loop fills it with ~1e10 boxes (hangs)"),
    layout("layout_shelf_negative_size",
           SHELL + "objects:\n  - {type: shelf, position: [0, 0], size: [-1, 0.35, 1.8]}\n",
           ["size", "positive"], "a shelf of negative width"),
    layout("layout_table_negative_size",
           SHELL + "objects:\n  - {type: table, position: [0, 0], size: [1.2, -0.8, 0.75]}\n",
           ["size", "positive"], "a table of negative depth"),
    layout("layout_table_lower_than_top",
           SHELL + "objects:\n  - {type: table, position: [0, 0], size: [1.2, 0.8, 0.01]}\n",
           ["top_thickness"], "a table 1 cm high with a 4 cm top: legs of negative height"),
    layout("layout_shelves_fraction",
           SHELL + "objects:\n  - {type: shelf, position: [0, 0], shelves: 2.5}\n",
           ["shelves", "integer"], "a fractional number of shelf boards (silently truncated)"),
    layout("layout_poster_zero_size",
           SHELL + "objects:\n  - {type: poster, center: [1.99, 0, 1.5], size: [0, 0], facing: -x}\n",
           ["size", "positive"], "a poster of zero width and height"),
    layout("layout_pole_above_ceiling",
           SHELL + "objects:\n  - {type: pole, position: [0, 0, 5]}\n",
           ["height"], "a pole standing above the ceiling: its default height (to the ceiling) is negative"),
    layout("layout_railing_to_1e9",
           SHELL + "objects:\n  - {type: railing, from: [0, 0], to: [1e9, 0], post_spacing: 0.1}\n",
           ["to", "within 100000 m"], "a railing 1e9 m long with posts every 0.1 m: 1e10 posts overflow int"),
    # ---- layout YAML: coordinates far outside any world -------------------------------------
    layout("layout_box_center_1e30", box("").replace("center: [0, 0, 0.5]", "center: [1e30, 1e30, 0.5]"),
           ["center", "within 100000 m"], "a box at 1e30 m: rays cast from inside the bounds abort Embree",
           stage="sim.random_viewpoints"),
    layout("layout_box_size_1e300", box("").replace("size: [0.5, 0.5, 1]", "size: [1e300, 1, 1]"),
           ["size", "range"], "a box 1e300 m long (float infinity in the ray scene)",
           stage="sim.random_viewpoints"),
    layout("layout_shell_1e30", "shell: {min: [-1e30, -1e30, 0], max: [1e30, 1e30, 2.5]}\n",
           ["min", "within 100000 m"], "a shell 2e30 m wide (accepted; the viewpoint sampler then fails without naming the layout)",
           stage="sim.random_viewpoints"),
    layout("layout_wall_to_1e300", SHELL + "walls:\n  - {from: [0, -2], to: [1e300, 2]}\n",
           ["to", "within 100000 m"], "a wall ending at 1e300 m"),
    layout("layout_light_far", SHELL + "lights:\n  - {position: [1e300, 0, 2]}\n",
           ["position", "within 100000 m"], "a light at 1e300 m (the shading divides by its squared distance)"),
    layout("layout_jitter_1e300", box(", jitter: {position: [1e300, 0, 0]}"),
           ["position", "within 100000 m"], "a position jitter of 1e300 m (applied for seed 1)", extra=", seed: 1",
           stage="sim.random_viewpoints"),
    layout("layout_keep_clear_inverted",
           SHELL + "keep_clear:\n  - {min: [1, 1, 1], max: [0, 0, 0]}\n",
           ["keep_clear", "max"], "a keep_clear box with max below min (silently keeps nothing clear)"),
    # ---- layout YAML: structure, keys, types ----------------------------------------------------
    layout("layout_unknown_key", "shel: {min: [-2, -2, 0], max: [2, 2, 2.5]}\n",
           ["'shel'", "did you mean 'shell'"], "a misspelt top-level key"),
    layout("layout_unknown_object_key", box(", sise: [1, 1, 1]"), ["'sise'", "did you mean"],
           "a misspelt object key"),
    layout("layout_shell_not_mapping", "shell: [-2, -2, 0, 2, 2, 2.5]\n", ["shell", "mapping"],
           "shell given as a list"),
    layout("layout_objects_not_list", "objects: {type: box, center: [0, 0, 0.5], size: [1, 1, 1]}\n",
           ["objects", "list"], "objects given as a mapping"),
    layout("layout_size_string", box("").replace("size: [0.5, 0.5, 1]", "size: [wide, 0.5, 1]"),
           ["size", "expected a number"], "a word where a number belongs"),
    layout("layout_unknown_object_type", SHELL + "objects:\n  - {type: sofa, position: [0, 0]}\n",
           ["sofa", "expected one of"], "an object type that does not exist"),
    layout("layout_appearance_loop",
           "appearances: {a: b, b: a}\nshell: {min: [-2, -2, 0], max: [2, 2, 2.5], floor: a}\n",
           ["loop"], "palette entries that refer to each other"),
    layout("layout_empty_file", "", ["mapping"], "an empty layout file"),
    layout("layout_only_comment", "# nothing here\n", ["mapping"], "a layout file with only a comment"),
    layout("layout_no_geometry", "name: empty\n", ["no geometry"], "a layout without shell, walls or objects"),
    layout("layout_malformed_yaml", "shell: {min: [-2, -2, 0], max: [2, 2\n", ["layout.yaml:"],
           "an unterminated flow mapping"),
    layout("layout_alias_cycle", "name: &a [*a]\n" + SHELL, ["alias cycle"],
           "a self-referencing alias in the layout"),
    layout("layout_nesting_too_deep", "description: " + "[" * 100 + "]" * 100 + "\n" + SHELL,
           ["deeper than 64"], "100 nested lists in the layout"),
    Case("layout_non_utf8", {"p.yaml": world_pipeline("layout.yaml"),
                             "layout.yaml": b"name: caf\xe9 \xff\xfe\n" + SHELL.encode()},
         RUN, ["UTF-8"], names="layout.yaml", why="Latin-1 and stray bytes in the layout name"),
    Case("layout_is_directory", {"p.yaml": world_pipeline("layout.yaml"), "layout.yaml/": ""},
         RUN, ["directory"], names="layout.yaml", why="a folder named layout.yaml"),
    Case("layout_binary_file", {"p.yaml": world_pipeline("layout.yaml"),
                                "layout.yaml": bytes(range(256)) * 4},
         RUN, ["layout.yaml"], names="layout.yaml", why="binary data (all byte values) as a layout"),
    # ---- layout YAML: mesh objects --------------------------------------------------------------
    layout_mesh("layout_mesh_missing", "nothing.obj", None, ["does not exist"],
                "a mesh object naming a file that is not there"),
    layout_mesh("layout_mesh_scale_overflow", "m.obj", obj_text([(0, 0, 0), (3e38, 0, 0), (0, 1, 0), (0, 0, 1)]),
                ["within 100000 m"], "a vertex at 3e38 (a finite float) scaled by 10: infinity after the transform",
                obj_extra=", scale: 10"),
    layout_mesh("layout_mesh_solid_open", "m.obj", obj_text(faces=TETRA_F[:3]), ["solid"],
                "solid: true on an open mesh", obj_extra=", solid: true"),
    layout_mesh("layout_mesh_bad_face", "m.obj", obj_text(faces=[(0, 1, 7)]), ["m.obj:5", "out of range"],
                "the mesh object's file has a face index beyond its vertices"),

    # ---- OBJ -----------------------------------------------------------------------------------
    mesh("obj_vertex_1e30", "mesh.obj", obj_text([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1e30, 1e30, 1)]),
         ["vertex", "within 100000 m"], "a vertex at 1e30 m: rays from inside the bounds abort Embree",
         stage="sim.random_viewpoints"),
    mesh("obj_vertex_float_overflow", "mesh.obj", obj_text([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1e39)]),
         ["finite"], "1e39 is a double but infinity as a float"),
    mesh("obj_mesh_scale_overflow", "mesh.obj", obj_text([(0, 0, 0), (3e38, 0, 0), (0, 1, 0), (0, 0, 1)]),
         ["within 100000 m"], "a vertex at 3e38 m times mesh_scale 10: infinity after scaling", extra=", mesh_scale: 10"),
    mesh("obj_vertex_nan", "mesh.obj", obj_text().replace("v 0 0 0", "v nan 0 0", 1), ["mesh.obj:1"],
         "a NaN vertex coordinate"),
    mesh("obj_vertex_two_numbers", "mesh.obj", "v 0 0\n" + obj_text(), ["mesh.obj:1", "three numbers"],
         "a vertex with two coordinates"),
    mesh("obj_vertex_trailing_text", "mesh.obj", obj_text().replace("v 1 0 0", "v 1 0 0.5.5"),
         ["mesh.obj:2"], "a vertex '1 0 0.5.5' (silently read as 0.5)"),
    mesh("obj_face_index_zero", "mesh.obj", obj_text(faces=[(0, 1, 2)]).replace("f 1 2 3", "f 0 1 2"),
         ["mesh.obj:5", "0"], "face indices are 1-based: 0 is invalid"),
    mesh("obj_face_index_beyond", "mesh.obj", obj_text(faces=[(0, 1, 9)]), ["mesh.obj:5", "out of range"],
         "a face naming vertex 10 of 4"),
    mesh("obj_face_negative_beyond", "mesh.obj", obj_text(faces=[(0, 1, 2)]).replace("f 1 2 3", "f -1 -2 -9"),
         ["mesh.obj:5", "out of range"], "a relative index reaching before the first vertex"),
    mesh("obj_face_index_huge", "mesh.obj", obj_text(faces=[(0, 1, 2)]).replace("f 1 2 3", "f 1 2 99999999999"),
         ["mesh.obj:5", "99999999999"], "a face index beyond int"),
    mesh("obj_face_two_vertices", "mesh.obj", obj_text(faces=[(0, 1)]), ["mesh.obj:5", "three"],
         "a face with two vertices"),
    mesh("obj_face_not_integer", "mesh.obj", obj_text(faces=[(0, 1, 2)]).replace("f 1 2 3", "f 1 2 x"),
         ["mesh.obj:5", "'x'"], "a word as a face index"),
    mesh("obj_no_faces", "mesh.obj", obj_text(faces=[]), ["no faces"], "vertices only"),
    mesh("obj_empty", "mesh.obj", "", ["no faces"], "an empty OBJ file"),
    mesh("obj_binary_bytes", "mesh.obj", obj_text().encode().replace(b"v 1 0 0\n", b"v 1 0 0\n\xff\xfe\x00\x01\x02\n"),
         ["mesh.obj:3"], "NUL and non-UTF-8 bytes between the vertices (silently skipped)"),
    Case("obj_is_directory", {"p.yaml": world_pipeline("mesh.obj"), "mesh.obj/": ""}, RUN, ["directory"],
         names="mesh.obj", why="a folder named mesh.obj"),
    mesh("mesh_unknown_extension", "mesh.stl", "solid x\nendsolid x\n", [".stl"],
         "an STL mesh (not supported)"),

    # ---- PLY -----------------------------------------------------------------------------------
    mesh("ply_binary_no_props_huge_count", "mesh.ply",
         ply_binary(before="element junk 1000000000000000000\n"), ["junk"],
         "a binary element with no properties and a count of 1e18: 1e18 empty rows (hangs)"),
    mesh("ply_ascii_vertex_1e30", "mesh.ply", ply_ascii([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1e30, 1e30, 1)]),
         ["vertex", "within 100000 m"], "a vertex at 1e30 m: rays from inside the bounds abort Embree",
         stage="sim.random_viewpoints"),
    mesh("ply_binary_vertex_1e30", "mesh.ply", ply_binary([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1e30, 1e30, 1)]),
         ["vertex", "within 100000 m"], "a binary vertex at 1e30 m", stage="sim.random_viewpoints"),
    mesh("ply_binary_truncated", "mesh.ply", ply_binary()[:-7], ["unexpected end"],
         "binary data cut in the last face"),
    mesh("ply_binary_vertex_nan", "mesh.ply", ply_binary([(0, 0, 0), (1, 0, 0), (0, 1, 0), (float("nan"), 0, 1)]),
         ["finite"], "a NaN float vertex"),
    mesh("ply_binary_face_index_beyond", "mesh.ply", ply_binary(faces=[(0, 1, 7)]), ["out of range"],
         "a face naming vertex 7 of 4"),
    mesh("ply_binary_uint_index_4e9", "mesh.ply", ply_binary(faces=[(0, 1, 4000000000)], index_type="uint"),
         ["4000000000"], "a uint face index beyond int (reported as a different number)"),
    mesh("ply_ascii_face_negative", "mesh.ply", ply_ascii(faces=[(0, 1, -2)]), ["mesh.ply:14", "out of range"],
         "a negative face index"),
    mesh("ply_wrong_magic", "mesh.ply", "plx\n" + ply_ascii()[4:], ["not a PLY"], "'plx' instead of 'ply'"),
    mesh("ply_big_endian", "mesh.ply", ply_ascii().replace("ascii", "binary_big_endian"), ["binary_big_endian"],
         "an unsupported format"),
    mesh("ply_no_format", "mesh.ply", ply_ascii().replace("format ascii 1.0\n", ""), ["format"],
         "no format line"),
    mesh("ply_no_end_header", "mesh.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n",
         ["end_header"], "the header never ends"),
    mesh("ply_empty", "mesh.ply", "", ["not a PLY"], "an empty PLY file"),
    mesh("ply_count_not_number", "mesh.ply", ply_ascii().replace("element vertex 4", "element vertex four"),
         ["mesh.ply:3", "count"], "a word as the vertex count (silently 0)"),
    mesh("ply_count_overflow", "mesh.ply", ply_ascii().replace("element vertex 4", "element vertex 99999999999999999999"),
         ["vertex"], "a vertex count beyond 64 bits"),
    mesh("ply_count_negative", "mesh.ply", ply_ascii().replace("element vertex 4", "element vertex -4"),
         ["mesh.ply:3", "count"], "a negative vertex count"),
    mesh("ply_binary_vertex_count_1e18", "mesh.ply", ply_binary(vertex_count=10**18), ["vertex"],
         "1e18 vertices announced, 4 present"),
    mesh("ply_list_too_long", "mesh.ply", ply_ascii(faces=[(0, 1, 2)]).replace("\n3 0 1 2\n", "\n200 0 1 2\n"),
         ["mesh.ply:14"], "a face announcing 200 indices and giving 3"),
    mesh("ply_unknown_property_type", "mesh.ply", ply_ascii().replace("property float z", "property real z"),
         ["mesh.ply:6", "real"], "an unknown property type"),
    mesh("ply_vertex_lacks_z", "mesh.ply", ply_ascii().replace("property float z\n", ""), ["z"],
         "vertices without z"),
    mesh("ply_face_not_list", "mesh.ply",
         ply_ascii().replace("property list uchar int vertex_indices", "property int vertex_indices"),
         ["vertex_indices"], "vertex_indices as a scalar property"),
    mesh("ply_point_cloud", "mesh.ply",
         "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
         "end_header\n0 0 0\n1 1 1\n", ["face"], "a point cloud, not a mesh"),
    mesh("ply_ascii_missing_value", "mesh.ply", ply_ascii().replace("\n1 0 0\n", "\n1 0\n"), ["mesh.ply:11"],
         "a vertex row with two values"),
    mesh("ply_element_name_non_utf8", "mesh.ply", ply_ascii().encode().replace(b"element vertex", b"element v\xe9rtex"),
         ["vertex element"], "a Latin-1 byte in the vertex element's name"),
    Case("ply_is_directory", {"p.yaml": world_pipeline("mesh.ply"), "mesh.ply/": ""}, RUN, ["directory"],
         names="mesh.ply", why="a folder named mesh.ply"),

    # ---- world generator parameters --------------------------------------------------------------
    generator("gen_width_inf", "generator: office, generator_width: .inf", ["generator_width", "finite"],
              "an infinite footprint"),
    generator("gen_width_below_family", "generator: office, generator_width: 5", ["generator_width", "14"],
              "a footprint below the family's minimum"),
    generator("gen_height_negative", "generator: house, generator_height: -3", ["generator_height"],
              "a negative ceiling height"),
    generator("gen_door_inverted", "generator: office, door_width: [1.5, 0.9]", ["door_width"],
              "door width minimum above maximum"),
    generator("gen_door_nan", "generator: office, door_width: [.nan, 1.2]", ["door_width"], "a NaN door width"),
    generator("gen_door_three", "generator: office, door_width: [1, 1.2, 1.4]", ["door_width", "2"],
              "three door widths"),
    generator("gen_door_too_wide", "generator: apartment, door_width: [4, 5]", ["door_width", "3"],
              "doors wider than the 3 m limit"),
    generator("gen_clutter_density_inf", "generator: house, clutter_density: .inf", ["clutter_density"],
              "infinite clutter"),
    generator("gen_unknown_family", "generator: castle", ["generator", "apartment"], "an unknown family"),
    generator("gen_misspelt_param", "generator: office, generator_widht: 20", ["generator_widht", "generator_width"],
              "a misspelt generator parameter"),
    generator("gen_seed_float", "generator: office, seed: 1.5", ["seed", "integer"], "a fractional seed"),

    # ---- missions and waypoints -----------------------------------------------------------------
    mission("mission_start_1e20", "start: [1e20, 0, 1.2], goal: [1, 0, 1.2]", ["start", "range"],
            "a start 1e20 m away: the camera's rays from it abort Embree"),
    mission("mission_start_inf", "start: [.inf, 0, 1.2], goal: [1, 0, 1.2]", ["start", "finite"],
            "an infinite start coordinate"),
    mission("mission_start_nan", "start: [.nan, 0, 1.2], goal: [1, 0, 1.2]", ["start"], "a NaN start"),
    mission("mission_start_two_numbers", "start: [0, 0], goal: [1, 0, 1.2]", ["start", "3"],
            "a start with two coordinates"),
    mission("mission_waypoints_1e20", "waypoints: [[-3, -3, 1.2], [1e20, 1e20, 1.2]], pair: 1",
            ["waypoints", "range"], "a waypoint at 1e20 m chosen as the start by pair 1"),
    mission("mission_pair_out_of_range", "waypoints: [[-3, -3, 1.2], [3, 3, 1.2]], pair: 5", ["pair", "0..1"],
            "pair 5 of 2 waypoints (2 pairs)"),
    mission_eval("mission_goal_1e20", "start: [-3, -3, 1.2], goal: [1e20, 0, 1.2]", ["goal", "range"],
                 "a goal 1e20 m away, judged against the world (silently a failed trial)"),
    mission_eval("mission_goals_inf", "start: [-3, -3, 1.2], goals: [[1, 0, 1.2], [0, .inf, 1.2]]",
                 ["goals", "finite"], "an infinite goal coordinate"),
    follower("follower_waypoint_1e20", "[[1e20, 0, 1.2], [1e20, 1, 1.2]]", ["waypoints", "range"],
             "a flight starting 1e20 m away: the camera's rays abort Embree"),
    follower("follower_waypoint_inf", "[[-3, -3, 1.2], [.inf, 0, 1.2]]", ["waypoints", "finite"],
             "an infinite waypoint: the direction of travel is NaN"),
    follower("follower_waypoint_nan", "[[-3, -3, 1.2], [.nan, 0, 1.2]]", ["waypoints"], "a NaN waypoint"),
    mav("mav_start_1e20", "start_position: [0, 1e20, 1.2]", ["start_position", "range"],
        "a vehicle hovering 1e20 m away: the camera's rays abort Embree"),

    # ---- camera intrinsics ------------------------------------------------------------------------
    camera("camera_cx_nan", "cx: .nan", ["cx"], "a NaN principal point"),
    camera("camera_cx_1e308", "cx: 1e308", ["cx", "range"], "a principal point at 1e308 px: rays of "
           "infinite direction abort Embree"),
    camera("camera_cy_minus_inf", "cy: -.inf", ["cy", "finite"], "a principal point at -infinity"),
    camera("camera_width_zero", "width: 0", ["width", "range"], "a zero-width image"),
    camera("camera_height_1e9", "height: 1000000000", ["height", "range"], "a 1e9-row image"),
    camera("camera_fx_nan", "fx: .nan", ["fx"], "a NaN focal length"),
    camera("camera_width_float", "width: 32.5", ["width", "integer"], "a fractional width"),
    camera("camera_offset_1e20", "camera_offset: [1e20, 0, 0]", ["camera_offset", "range"],
           "a body-frame camera 1e20 m ahead of the vehicle", pose_frame="body"),
]
