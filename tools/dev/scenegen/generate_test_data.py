#!/usr/bin/env python3
"""Writes the glTF files of the loader and robustness tests. Run from anywhere:
    python3 tools/dev/scenegen/generate_test_data.py
Output (deterministic; commit it):
  tests/data/*.gltf, *.glb, *.bin, textures/   files a correct loader must read, with known values
                                               (equivalents of the Khronos sample assets Box,
                                               BoxTextured, BoxInterleaved, BoxVertexColors,
                                               SimpleSparseAccessor, Cameras, TextureSettingsTest)
  tests/data/bad/*                             one bad input per failure class
  tests/data/bad/cases.json                    per bad input: the obscura-render arguments and the
                                               substrings its message must contain (exit code 1)
The values asserted by tests/loader/loader_test.cpp are the ones written here."""
import base64
import copy
import json
import math
import os
import struct
import sys
import zlib

sys.path.insert(0, os.path.dirname(__file__))
from gltf_builder import (ARRAY_BUFFER, BYTE, ELEMENT_ARRAY_BUFFER, FLOAT, SHORT, UBYTE, UINT, USHORT,  # noqa: E402
                          GltfBuilder, look_at_matrix, png_bytes, quat_axis_angle)
import shapes  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
DATA = os.path.join(ROOT, "tests", "data")
BAD = os.path.join(DATA, "bad")
TEXTURES = os.path.join(DATA, "textures")

# Face colours of the vertex-colour box (unlit, so they reach the image unchanged).
FACE_COLORS = [(1, 0, 0), (0, 1, 1), (0, 1, 0), (1, 0, 1), (0, 0, 1), (1, 1, 0)]  # +X -X +Y -Y +Z -Z
QUADRANTS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0)]  # top-left, top-right, bottom-left, bottom-right


def quadrants(x, y, size=8):
    return QUADRANTS[(x >= size // 2) + 2 * (y >= size // 2)] + (255,)


def raw_accessor(b, data, component, count, type_, normalized=False, target=ARRAY_BUFFER, stride=None, view=None,
                 offset=0, minmax=None):
    """An accessor over bytes packed by the caller (any component type, any layout)."""
    if view is None:
        view = b.buffer_view(data, target, stride)
    acc = {"bufferView": view, "componentType": component, "count": count, "type": type_}
    if offset:
        acc["byteOffset"] = offset
    if normalized:
        acc["normalized"] = True
    if minmax:
        acc["min"], acc["max"] = minmax
    b._list("accessors").append(acc)
    return len(b.doc["accessors"]) - 1


def pack(fmt_char, values):
    flat = [c for v in values for c in (v if isinstance(v, (list, tuple)) else [v])]
    return struct.pack("<%d%s" % (len(flat), fmt_char), *flat)


def pad4(data):
    return data + b"\0" * ((4 - len(data) % 4) % 4)


def primitive(b, attributes, indices=None, mode=None, material=None):
    p = {"attributes": attributes}
    if indices is not None:
        p["indices"] = indices
    if mode is not None:
        p["mode"] = mode
    if material is not None:
        p["material"] = material
    return p


def add_mesh(b, name, primitives):
    b._list("meshes").append({"name": name, "primitives": primitives})
    return len(b.doc["meshes"]) - 1


def positions_accessor(b, positions):
    cols = list(zip(*positions))
    return raw_accessor(b, pack("f", positions), FLOAT, len(positions), "VEC3",
                        minmax=([min(c) for c in cols], [max(c) for c in cols]))


def camera_on(b, eye, target, yfov=0.6):
    return b.perspective_camera(eye, target, yfov=yfov, znear=0.1, zfar=50.0)


# ---------------------------------------------------------------------------------------------
# Files a correct loader reads


def box():
    """Khronos Box: one mesh under a root node whose matrix turns Z-up into Y-up."""
    b = GltfBuilder("obscura generate_test_data.py")
    red = b.material("Red", (0.8, 0.0, 0.0, 1.0), roughness=0.5)
    mesh = b.mesh("Mesh", shapes.box(1.0), red)
    child = b.node("Mesh node", mesh, root=False)
    b.node("Z-up root", matrix=[1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1], children=[child])
    camera_on(b, (0.0, 0.0, 3.0), (0, 0, 0))
    return b


def box_textured():
    """Khronos BoxTextured: the box with a texture whose quadrants show the UV origin."""
    b = GltfBuilder("obscura generate_test_data.py")
    tex = b.texture(b.image_uri("textures/quadrants.png"), b.sampler(9728, 9728, 33071, 33071))
    mat = b.material("Quadrants", base_texture=tex, unlit=True)
    b.node("Box", b.mesh("Box", shapes.box(1.0), mat))
    camera_on(b, (0.0, 0.0, 2.5), (0, 0, 0), yfov=0.7)
    return b


def box_interleaved():
    """Khronos BoxInterleaved: POSITION and NORMAL in one buffer view, 24 bytes apart."""
    b = GltfBuilder("obscura generate_test_data.py")
    g = shapes.box(1.0)
    data = b"".join(struct.pack("<6f", *p, *n) for p, n in zip(g["positions"], g["normals"]))
    view = b.buffer_view(data, ARRAY_BUFFER, stride=24)
    cols = list(zip(*g["positions"]))
    pos = raw_accessor(b, None, FLOAT, 24, "VEC3", view=view, minmax=([min(c) for c in cols], [max(c) for c in cols]))
    nrm = raw_accessor(b, None, FLOAT, 24, "VEC3", view=view, offset=12)
    idx = raw_accessor(b, pack("H", g["indices"]), USHORT, 36, "SCALAR", target=ELEMENT_ARRAY_BUFFER)
    mat = b.material("Green", (0.0, 0.8, 0.0, 1.0))
    b.node("Box", add_mesh(b, "Box", [primitive(b, {"POSITION": pos, "NORMAL": nrm}, idx, material=mat)]))
    camera_on(b, (1.5, 1.2, 2.5), (0, 0, 0))
    return b


def box_vertex_colors():
    """Khronos BoxVertexColors: one colour per face (FACE_COLORS), unlit, as float VEC4."""
    b = GltfBuilder("obscura generate_test_data.py")
    g = shapes.box(1.0)
    g["colors"] = [FACE_COLORS[i // 4] + (1.0,) for i in range(24)]
    mat = b.material("Vertex colours", unlit=True)
    b.node("Box", b.mesh("Box", g, mat))
    camera_on(b, (2.2, 1.8, 3.0), (0, 0, 0), yfov=0.6)
    return b


def vertex_colors_formats():
    """COLOR_0 as VEC3/VEC4 of normalized UNSIGNED_BYTE and UNSIGNED_SHORT, and VEC3 float."""
    b = GltfBuilder("obscura generate_test_data.py")
    tri = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    prims = []
    colors = {
        "ubyte_vec3": (pack("B", [(255, 0, 0), (0, 255, 0), (0, 0, 51)]) + b"\0" * 3, UBYTE, "VEC3"),
        "ubyte_vec4": (pack("B", [(255, 0, 0, 255), (0, 255, 0, 128), (0, 0, 51, 0)]), UBYTE, "VEC4"),
        "ushort_vec3": (pack("H", [(65535, 0, 0), (0, 65535, 0), (0, 0, 13107)]) + b"\0\0", USHORT, "VEC3"),
        "ushort_vec4": (pack("H", [(65535, 0, 0, 65535), (0, 65535, 0, 32768), (0, 0, 13107, 0)]), USHORT, "VEC4"),
        "float_vec3": (pack("f", [(1, 0, 0), (0, 1, 0), (0, 0, 0.2)]), FLOAT, "VEC3"),
    }
    for name, (data, comp, type_) in colors.items():
        # VEC3 of 1- and 2-byte components needs a padded stride (glTF 3.6.2.4: 4-byte aligned).
        stride = {(UBYTE, "VEC3"): 4, (USHORT, "VEC3"): 8}.get((comp, type_))
        if stride:
            size = {UBYTE: 1, USHORT: 2}[comp]
            rows = [data[i * 3 * size:(i + 1) * 3 * size] for i in range(3)]
            data = b"".join(r + b"\0" * (stride - 3 * size) for r in rows)
        col = raw_accessor(b, data, comp, 3, type_, normalized=comp != FLOAT, stride=stride)
        prims.append(primitive(b, {"POSITION": positions_accessor(b, tri), "COLOR_0": col}))
    b.node("Colours", add_mesh(b, "Colours", prims))
    return b


def component_types():
    """Every attribute and index component type glTF allows (KHR_mesh_quantization for the
    integer POSITIONs), one primitive each; see tests/loader/loader_test.cpp for the values."""
    b = GltfBuilder("obscura generate_test_data.py")
    b.use_extension("KHR_mesh_quantization", required=True)
    prims = []

    def pos_prim(data, comp, normalized, stride=None):
        acc = raw_accessor(b, data, comp, 3, "VEC3", normalized=normalized, stride=stride)
        prims.append(primitive(b, {"POSITION": acc}))

    def rows(fmt_char, values, stride):
        size = struct.calcsize("<" + fmt_char)
        return b"".join(pack(fmt_char, v) + b"\0" * (stride - 3 * size) for v in values)

    # 0: BYTE normalized (stride 4): -128 clamps to -1 (glTF 3.11: max(c / 127, -1))
    pos_prim(rows("b", [(-127, 0, 127), (-128, 64, 1), (0, 0, 0)], 4), BYTE, True, 4)
    # 1: UNSIGNED_BYTE normalized
    pos_prim(rows("B", [(255, 0, 128), (51, 102, 0), (0, 0, 0)], 4), UBYTE, True, 4)
    # 2: SHORT normalized (stride 8)
    pos_prim(rows("h", [(-32767, 0, 32767), (-32768, 16384, 1), (0, 0, 0)], 8), SHORT, True, 8)
    # 3: UNSIGNED_SHORT normalized
    pos_prim(rows("H", [(65535, 0, 32768), (13107, 0, 0), (0, 0, 0)], 8), USHORT, True, 8)
    # 4: BYTE, not normalized: integer values
    pos_prim(rows("b", [(-5, 0, 7), (100, -100, 1), (0, 0, 0)], 4), BYTE, False, 4)
    # 5: UNSIGNED_BYTE, not normalized
    pos_prim(rows("B", [(200, 0, 3), (1, 2, 0), (0, 0, 0)], 4), UBYTE, False, 4)
    # 6: SHORT, not normalized
    pos_prim(rows("h", [(-1000, 0, 1000), (300, -300, 0), (0, 0, 0)], 8), SHORT, False, 8)
    # 7: UNSIGNED_SHORT, not normalized
    pos_prim(rows("H", [(60000, 0, 2), (1, 0, 0), (0, 0, 0)], 8), USHORT, False, 8)
    # 8..10: indices UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT over one quad (4 vertices)
    quad = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    quad_pos = positions_accessor(b, quad)
    for fmt_char, comp in [("B", UBYTE), ("H", USHORT), ("I", UINT)]:
        idx = raw_accessor(b, pad4(pack(fmt_char, [0, 1, 2, 0, 2, 3])), comp, 6, "SCALAR", target=ELEMENT_ARRAY_BUFFER)
        prims.append(primitive(b, {"POSITION": quad_pos}, idx))
    # 11: TEXCOORD_0 as normalized UNSIGNED_BYTE and 12: normalized UNSIGNED_SHORT, 13: FLOAT
    for data, comp, normalized in [(pack("B", [(0, 255), (255, 0), (51, 102), (0, 0)]), UBYTE, True),
                                   (pack("H", [(0, 65535), (65535, 0), (13107, 26214), (0, 0)]), USHORT, True),
                                   (pack("f", [(0, 1), (1, 0), (0.2, 0.4), (0, 0)]), FLOAT, False)]:
        uv = raw_accessor(b, data, comp, 4, "VEC2", normalized=normalized)
        prims.append(primitive(b, {"POSITION": quad_pos, "TEXCOORD_0": uv}))
    b.node("Component types", add_mesh(b, "Component types", prims))
    return b


def simple_sparse_accessor():
    """Khronos SimpleSparseAccessor: a 7 x 2 vertex strip of quads; a sparse accessor lifts
    vertices 8, 10 and 12 to y = 2 (from 1). A second primitive's POSITION has no bufferView:
    all zeros but the sparse ones."""
    b = GltfBuilder("obscura generate_test_data.py")
    base = [(float(i % 7), float(i // 7), 0.0) for i in range(14)]
    idx = []
    for i in range(6):
        idx += [i, i + 1, i + 7, i + 7, i + 1, i + 8]
    index_acc = raw_accessor(b, pack("H", idx), USHORT, len(idx), "SCALAR", target=ELEMENT_ARRAY_BUFFER)
    pos = positions_accessor(b, base)
    sparse_idx = b.buffer_view(pad4(pack("H", [8, 10, 12])))
    sparse_val = b.buffer_view(pack("f", [(1, 2, 0), (3, 2, 0), (5, 2, 0)]))
    b.doc["accessors"][pos]["sparse"] = {"count": 3, "indices": {"bufferView": sparse_idx, "componentType": USHORT},
                                         "values": {"bufferView": sparse_val}}
    b.doc["accessors"][pos]["max"] = [6.0, 2.0, 0.0]
    # Zeros with sparse values: no bufferView; indices as UNSIGNED_BYTE, values at an offset.
    zero_idx = b.buffer_view(pad4(pack("B", [1, 2])))
    zero_val = b.buffer_view(pack("f", [(9, 9, 9), (1, 0, 0), (0, 1, 0)]))
    b._list("accessors").append({"componentType": FLOAT, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0],
                                 "sparse": {"count": 2, "indices": {"bufferView": zero_idx, "componentType": UBYTE},
                                            "values": {"bufferView": zero_val, "byteOffset": 12}}})
    zeros = len(b.doc["accessors"]) - 1
    mesh = add_mesh(b, "Sparse", [primitive(b, {"POSITION": pos}, index_acc),
                                  primitive(b, {"POSITION": zeros})])
    b.node("Sparse", mesh)
    camera_on(b, (3.0, 1.0, 8.0), (3.0, 1.0, 0.0))
    return b


def strips_and_fans():
    """TRIANGLE_STRIP and TRIANGLE_FAN, indexed and not: quads in the XY plane facing +Z."""
    b = GltfBuilder("obscura generate_test_data.py")
    # strip order: 0 (0,0) 1 (1,0) 2 (0,1) 3 (1,1) 4 (0,2) -> CCW first triangle
    strip = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 2, 0)]
    fan = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (-1, 1, 0)]
    strip_pos, fan_pos = positions_accessor(b, strip), positions_accessor(b, fan)
    strip_idx = raw_accessor(b, pad4(pack("H", [0, 1, 2, 3, 4])), USHORT, 5, "SCALAR", target=ELEMENT_ARRAY_BUFFER)
    fan_idx = raw_accessor(b, pad4(pack("B", [0, 1, 2, 3, 4])), UBYTE, 5, "SCALAR", target=ELEMENT_ARRAY_BUFFER)
    mesh = add_mesh(b, "Strips and fans", [
        primitive(b, {"POSITION": strip_pos}, strip_idx, mode=5),
        primitive(b, {"POSITION": strip_pos}, mode=5),
        primitive(b, {"POSITION": fan_pos}, fan_idx, mode=6),
        primitive(b, {"POSITION": fan_pos}, mode=6),
        primitive(b, {"POSITION": strip_pos}, mode=1),  # LINES: skipped with a warning
    ])
    b.node("Strips and fans", mesh)
    return b


def missing_attributes():
    """0: no NORMAL (flat normals), 1: no TEXCOORD_0, 2: NORMAL with zero-length entries."""
    b = GltfBuilder("obscura generate_test_data.py")
    # a tent: two triangles sharing an edge, at right angles
    tent = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, -1)]
    pos = positions_accessor(b, tent)
    idx = raw_accessor(b, pack("H", [0, 1, 2, 0, 2, 3]), USHORT, 6, "SCALAR", target=ELEMENT_ARRAY_BUFFER)
    normals = raw_accessor(b, pack("f", [(0, 0, 1), (0, 0, 1), (0, 0, 0), (0, 0, 0)]), FLOAT, 4, "VEC3")
    mesh = add_mesh(b, "Missing attributes", [
        primitive(b, {"POSITION": pos}, idx),
        primitive(b, {"POSITION": pos, "NORMAL": normals}, idx),
        primitive(b, {"POSITION": pos, "NORMAL": normals}, idx),
    ])
    b.doc["meshes"][mesh]["primitives"][1]["attributes"]["NORMAL"] = raw_accessor(
        b, pack("f", [(0, 0, 1)] * 4), FLOAT, 4, "VEC3")
    b.node("Tent", mesh)
    return b


def hierarchy():
    """Node hierarchy with TRS and matrix nodes, two root trees, cameras on nodes 1 and 4:
    node 1 (the lowest index) is "the camera" although its tree is listed second."""
    b = GltfBuilder("obscura generate_test_data.py")
    mesh = b.mesh("Box", shapes.box(0.5))
    b.node("grandchild (matrix)", mesh, matrix=[2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 1, 1], root=False)  # 0
    b._list("cameras").append({"type": "orthographic", "orthographic": {"xmag": 3.0, "ymag": 2.0, "znear": 0.5, "zfar": 20}})
    b.node("ortho camera", camera=0, translation=[0, 0, 10], root=False)  # 1
    b.node("child (TRS)", mesh, translation=[0, 1, 0], rotation=quat_axis_angle((0, 0, 1), math.pi / 2),
           scale=[1, 2, 1], root=False, children=[0])  # 2
    b.node("root A", mesh, translation=[1, 2, 3], children=[2])  # 3
    b._list("cameras").append({"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}})
    b.node("perspective camera", camera=1, matrix=look_at_matrix((0, 0, 5), (0, 0, 0)), root=False)  # 4
    b.node("root B", children=[4, 1], rotation=quat_axis_angle((0, 1, 0), math.pi))  # 5
    b.doc["scenes"][0]["nodes"] = [5, 3]
    return b


def cameras():
    """Khronos Cameras: a quad seen by a perspective and an orthographic camera."""
    b = GltfBuilder("obscura generate_test_data.py")
    quad = {"positions": [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], "normals": [(0, 0, 1)] * 4,
            "indices": [0, 1, 2, 0, 2, 3]}
    b.node("Quad", b.mesh("Quad", quad, b.material("White", unlit=True)))
    b._list("cameras").append({"type": "perspective",
                               "perspective": {"aspectRatio": 1.5, "yfov": 0.660593, "znear": 0.01, "zfar": 100}})
    b._list("cameras").append({"type": "orthographic", "orthographic": {"xmag": 1.0, "ymag": 1.0, "znear": 0.01, "zfar": 100}})
    b.node("Perspective", camera=0, translation=[0.5, 0.5, 3.0])
    b.node("Orthographic", camera=1, translation=[0.5, 0.5, 3.0])
    return b


def texture_settings():
    """TextureSettingsTest in spirit: one texture per sampler setting, and KHR_texture_transform."""
    b = GltfBuilder("obscura generate_test_data.py")
    img = b.image_uri("textures/quadrants.png")
    samplers = [b.sampler(9728, 9728, 10497, 10497),   # 0 nearest, repeat
                b.sampler(9729, 9987, 33071, 33648),   # 1 linear/trilinear, clamp / mirrored
                b.sampler(9729, 9984, 33648, 33071)]   # 2 linear / nearest-mipmap-nearest
    b._list("samplers").append({})                     # 3 nothing given: defaults
    textures = [b.texture(img, s) for s in range(4)] + [b.texture(img)]
    # The extension's own examples: the lower left quadrant turned 90 degrees; the T axis flipped.
    ext = {"KHR_texture_transform": {"offset": [0, 1], "rotation": 1.57079632679, "scale": [0.5, 0.5]}}
    b.use_extension("KHR_texture_transform")
    mats = [b.material("sampler %d" % i, base_texture=t) for i, t in enumerate(textures)]
    b.doc["materials"][mats[1]]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = ext
    b.doc["materials"][mats[2]]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
        "KHR_texture_transform": {"offset": [0.0, 1.0], "scale": [1.0, -1.0]}}
    # alpha modes, unlit, double-sided
    mats.append(b.material("unlit", (0.2, 0.4, 0.6, 1.0), unlit=True))
    mats.append(b.material("mask", (1, 1, 1, 0.5), alpha_mode="MASK", alpha_cutoff=0.3))
    mats.append(b.material("mask default cutoff", alpha_mode="MASK"))
    mats.append(b.material("blend", (1, 1, 1, 0.25), alpha_mode="BLEND", double_sided=True))
    mats.append(b.material("opaque", alpha_mode="OPAQUE"))
    quad = shapes.plane(1.0)
    prims_mesh = b.mesh("Quad", quad, mats[0])
    for m in mats[1:]:
        b.doc["meshes"][prims_mesh]["primitives"].append(dict(b.doc["meshes"][prims_mesh]["primitives"][0], material=m))
    b.node("Quads", prims_mesh)
    return b


def write_good(name, b, kind="gltf"):
    path = os.path.join(DATA, name)
    if kind == "glb":
        b.save_glb(path)
    elif kind == "external":
        b.save(path, embed=False)
    else:
        b.save(path)


# ---------------------------------------------------------------------------------------------
# Bad inputs: each entry is (file, bytes or None (already written), expected substrings, extra args)

CASES = []


def triangle(normals=True):
    b = GltfBuilder("obscura generate_test_data.py")
    g = {"positions": [(0, 0, 0), (1, 0, 0), (0, 1, 0)], "indices": [0, 1, 2]}
    if normals:
        g["normals"] = [(0, 0, 1)] * 3
    b.node("Triangle", b.mesh("Triangle", g, b.material("White")))
    return b


def doc_of(b):
    return copy.deepcopy(b.to_json())


def dump(doc):
    """JSON text. JSON has no NaN or Inf: the string "__INF__" becomes 1e300, finite as a double
    but infinite as the float the renderer keeps; "__OVERFLOW__" becomes 1e999, which
    overflows any double parser."""
    return json.dumps(doc, indent=1).replace('"__INF__"', "1e300").replace('"__OVERFLOW__"', "1e999").encode() + b"\n"


def bad(name, content, expect, args=None, stage="load"):
    """stage "load": loadScene (or buildRenderPlan) refuses it; "render": only obscura-render's
    checks before allocation (memory budget, device limits) do."""
    if content is not None:
        mode = "wb"
        with open(os.path.join(BAD, name), mode) as f:
            f.write(content if isinstance(content, bytes) else content.encode())
    CASES.append({"file": name, "expect": expect, "args": args or [], "stage": stage})


def bad_doc(name, mutate, expect, base=None, args=None, stage="load"):
    doc = doc_of(base or triangle())
    mutate(doc)
    bad(name, dump(doc), expect, args, stage)


def buffer_with(doc, data):
    doc["buffers"] = [{"byteLength": len(data), "uri": "data:application/octet-stream;base64," +
                       base64.b64encode(data).decode()}]


def glb_bytes(b):
    path = os.path.join(BAD, "_tmp.glb")
    b.save_glb(path)
    with open(path, "rb") as f:
        data = f.read()
    os.remove(path)
    return data


def write_extension_cases(ok_image):
    """Extensions: refused by name before any other check; used-only ones that change the
    picture refused too; WebP and EXT_mesh_gpu_instancing errors."""
    def requires_first(d):
        # tinygltf would refuse this file first (an index accessor without a bufferView, a
        # KTX2 mimeType): the extension must be the reason given.
        d.update(extensionsUsed=["KHR_texture_basisu"], extensionsRequired=["KHR_texture_basisu"])
        d["accessors"][d["meshes"][0]["primitives"][0]["indices"]].pop("bufferView")
        d["images"] = [{"uri": "texture.ktx2", "mimeType": "image/ktx2"}]
    bad_doc("extension_required_before_other_checks.gltf", requires_first,
            ["extension_required_before_other_checks.gltf", "extensionsRequired[0]", "\"KHR_texture_basisu\" is not supported"])
    bad_doc("extension_used_changes_drawing.gltf", lambda d: d.update(extensionsUsed=["KHR_materials_clearcoat"]),
            ["extension_used_changes_drawing.gltf", "extensionsUsed[0]", "\"KHR_materials_clearcoat\" is not supported",
             "ignoring it would change what is drawn"])
    bad_doc("extension_used_unknown.gltf", lambda d: d.update(extensionsUsed=["VENDOR_unheard_of"]),
            ["extension_used_unknown.gltf", "extensionsUsed[0]", "\"VENDOR_unheard_of\"", "does not know"])
    def basisu_without_fallback(d):
        d.update(extensionsUsed=["KHR_texture_basisu"])
        d["images"] = [{"uri": "texture.ktx2", "mimeType": "image/ktx2"}]
        d["textures"] = [{"extensions": {"KHR_texture_basisu": {"source": 0}}}]
        d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    bad_doc("basisu_without_fallback.gltf", basisu_without_fallback,
            ["basisu_without_fallback.gltf", "textures[0]", "KHR_texture_basisu", "no PNG/JPEG \"source\" to fall back to"])

    # WebP: the 66-byte lossless image of tests/data/compressed/gt_webp_lossless.glb, cut short
    webp = compressed_image("gt_webp_lossless.glb", 0)
    def with_webp(d, data, mime="image/webp", used=True):
        if used:
            d["extensionsUsed"] = ["EXT_texture_webp"]
        d["images"] = [{"uri": "data:%s;base64,%s" % (mime, base64.b64encode(data).decode())}]
        d["samplers"] = [{}]
        d["textures"] = [{"sampler": 0, "extensions": {"EXT_texture_webp": {"source": 0}}}]
        d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    bad_doc("webp_truncated.gltf", lambda d: with_webp(d, webp[:len(webp) - 20]),
            ["webp_truncated.gltf", "images[0]", "cannot decode WebP"])
    bad_doc("webp_without_extension.gltf", lambda d: with_webp(d, webp, used=False),
            ["webp_without_extension.gltf", "images[0].uri", "image/webp"])
    bad_doc("webp_texture_source_missing.gltf", lambda d: with_webp(d, webp) or
            d["textures"][0]["extensions"]["EXT_texture_webp"].update(source=4),
            ["webp_texture_source_missing.gltf", "textures[0].extensions.EXT_texture_webp.source", "image 4 does not exist"])

    # EXT_mesh_gpu_instancing
    def instanced(translations, scales=None, rotations=None, mesh=True):
        def m(d):
            d["extensionsUsed"] = ["EXT_mesh_gpu_instancing"]
            attributes = {}
            for key, values, type_ in (("TRANSLATION", translations, "VEC3"), ("SCALE", scales, "VEC3"),
                                       ("ROTATION", rotations, "VEC4")):
                if values is None:
                    continue
                data = pack("f", values)
                d["buffers"].append({"byteLength": len(data), "uri": "data:application/octet-stream;base64," +
                                     base64.b64encode(data).decode()})
                d["bufferViews"].append({"buffer": len(d["buffers"]) - 1, "byteLength": len(data)})
                d["accessors"].append({"bufferView": len(d["bufferViews"]) - 1, "componentType": FLOAT,
                                       "count": len(values), "type": type_})
                attributes[key] = len(d["accessors"]) - 1
            d["nodes"][0]["extensions"] = {"EXT_mesh_gpu_instancing": {"attributes": attributes}}
            if not mesh:
                d["nodes"][0].pop("mesh")
        return m
    bad_doc("instancing_count_mismatch.gltf", instanced([(0, 0, 0), (1, 0, 0)], scales=[(1, 1, 1)] * 3),
            ["instancing_count_mismatch.gltf", "nodes[0].extensions.EXT_mesh_gpu_instancing.attributes.SCALE",
             "has 3 elements; the other attributes have 2"])
    bad_doc("instancing_without_mesh.gltf", instanced([(0, 0, 0)], mesh=False),
            ["instancing_without_mesh.gltf", "nodes[0].extensions.EXT_mesh_gpu_instancing", "no mesh to instance"])
    bad_doc("instancing_zero_rotation.gltf", instanced([(0, 0, 0)], rotations=[(0, 0, 0, 0)]),
            ["instancing_zero_rotation.gltf", "EXT_mesh_gpu_instancing.attributes.ROTATION", "zero quaternion"])
    bad_doc("instancing_translation_inf.gltf", instanced([(0, 0, 0), (0, 0, float("inf"))]),
            ["instancing_translation_inf.gltf", "EXT_mesh_gpu_instancing.attributes.TRANSLATION", "NaN or Inf"])


COMPRESSED = os.path.join(DATA, "compressed")


def glb_parts(name):
    """The JSON and BIN chunk of tests/data/compressed/NAME (tools/dev/make-compressed-corpus.sh)."""
    with open(os.path.join(COMPRESSED, name), "rb") as f:
        data = f.read()
    json_len = struct.unpack("<I", data[12:16])[0]
    doc = json.loads(data[20:20 + json_len])
    at = 20 + json_len
    at += (4 - at % 4) % 4
    bin_len = struct.unpack("<I", data[at:at + 4])[0]
    return doc, bytearray(data[at + 8:at + 8 + bin_len])


def glb_of(doc, binc):
    js = json.dumps(doc).encode()
    js += b" " * ((4 - len(js) % 4) % 4)
    binc = pad4(bytes(binc))
    return struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(js) + 8 + len(binc)) + struct.pack("<I4s", len(js), b"JSON") + js + \
        struct.pack("<I4s", len(binc), b"BIN\0") + binc


def compressed_image(name, index):
    doc, binc = glb_parts(name)
    view = doc["bufferViews"][doc["images"][index]["bufferView"]]
    return bytes(binc[view.get("byteOffset", 0):view.get("byteOffset", 0) + view["byteLength"]])


def write_compressed_cases():
    """Corrupt Draco and meshopt streams, from the small files of tests/data/compressed: each
    must be refused with a message naming the stream, never crash (the decoded data meets the
    same checks as stored data)."""
    def case(name, source, mutate, expect):
        doc, binc = glb_parts(source)
        mutate(doc, binc)
        bad(name, glb_of(doc, binc), [name] + expect)
    D = "meshes[0].primitives[0].extensions.KHR_draco_mesh_compression"
    draco = "gt_draco_box.glb"  # the Draco stream is bufferViews[0]; accessors 0 indices, 1..3 attributes
    case("draco_truncated.glb", draco, lambda d, b: d["bufferViews"][0].update(byteLength=100), [D, "does not decode"])
    case("draco_bad_magic.glb", draco, lambda d, b: b.__setitem__(slice(0, 5), b"DRACX"), [D, "does not decode"])
    case("draco_vertex_count_mismatch.glb", draco, lambda d, b: d["accessors"][1].update(count=25),
         [D + ".attributes.POSITION", "decodes 24 vertices; accessors[1].count is 25"])
    case("draco_index_count_mismatch.glb", draco, lambda d, b: d["accessors"][0].update(count=39),
         [D, "decodes 12 triangles (36 indices); accessors[0].count is 39"])
    case("draco_attribute_id_missing.glb", draco,
         lambda d, b: d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"].update(POSITION=7),
         [D + ".attributes.POSITION", "no attribute with id 7"])
    case("draco_components_mismatch.glb", draco, lambda d, b: d["accessors"][3].update(type="VEC3"),
         [D + ".attributes.TEXCOORD_0", "has 2 components; accessors[3] has 3"])
    case("draco_mode_lines.glb", draco, lambda d, b: d["meshes"][0]["primitives"][0].update(mode=1), [D, "not 4 (TRIANGLES)"])
    case("draco_bufferview_missing.glb", draco,
         lambda d, b: d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"].update(bufferView=5),
         [D + ".bufferView", "bufferView 5 does not exist"])
    case("draco_huge_count.glb", draco, lambda d, b: [d["accessors"][i].update(count=4000000000) for i in (1, 2, 3)],
         ["meshes[0].primitives[0].attributes", "exceeds the supported 2^28"])

    M = "bufferViews[1].extensions.EXT_meshopt_compression"
    mesh = "gt_meshopt_strips.glb"  # view 0 INDICES, views 1 and 2 ATTRIBUTES (stride 8, 5 elements); buffer 1 the fallback
    def ext(view, **kv):
        return lambda d, b: d["bufferViews"][view]["extensions"]["EXT_meshopt_compression"].update(**kv)
    case("meshopt_truncated.glb", mesh, ext(1, byteLength=20), [M, "does not decode (meshoptimizer error"])
    # Found by the fuzzer: an image in the fallback buffer (tinygltf decodes it from the 4-byte stub).
    case("meshopt_image_in_fallback_buffer.glb", mesh, lambda d, b: d.update(images=[{"bufferView": 1, "mimeType": "image/png"}]),
         ["images[0].bufferView", "meshopt fallback buffer"])
    case("meshopt_bad_header.glb", mesh, lambda d, b: b.__setitem__(12, 0xFF), [M, "does not decode (meshoptimizer error"])
    case("meshopt_count_past_view.glb", mesh, ext(1, count=50), [M, "50 elements of 8 bytes need 400 bytes", "byteLength is 40"])
    case("meshopt_stride_not_multiple_of_4.glb", mesh, ext(1, byteStride=6), [M + ".byteStride", "multiple of 4"])
    case("meshopt_filter_unknown.glb", mesh, ext(1, filter="LINEAR"), [M + ".filter", "expected NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL"])
    case("meshopt_quaternion_stride.glb", mesh, ext(1, filter="QUATERNION", byteStride=4, count=10),
         [M + ".byteStride", "QUATERNION needs 8"])
    case("meshopt_filter_on_indices.glb", mesh, ext(0, filter="OCTAHEDRAL"),
         ["bufferViews[0].extensions.EXT_meshopt_compression.filter", "filters apply to ATTRIBUTES only"])
    case("meshopt_mode_unknown.glb", mesh, ext(1, mode="POINTS"), [M + ".mode", "expected ATTRIBUTES, TRIANGLES or INDICES"])
    case("meshopt_triangles_count.glb", mesh, ext(0, mode="TRIANGLES"),
         ["bufferViews[0].extensions.EXT_meshopt_compression.count", "TRIANGLES needs a multiple of 3"])
    case("meshopt_source_past_buffer.glb", mesh, ext(1, byteOffset=1000), [M, "run past the end of buffers[0]"])
    case("meshopt_source_buffer_missing.glb", mesh, ext(1, buffer=9), [M + ".buffer", "buffer 9 does not exist"])
    case("meshopt_indices_past_vertex_count.glb", mesh, lambda d, b: d["accessors"][1].update(count=3),
         ["meshes[0].primitives[0].indices", "is past the vertex count 3"])
    case("meshopt_plain_view_of_fallback.glb", mesh, lambda d, b: d["bufferViews"][2].pop("extensions"),
         ["bufferViews[2]", "meshopt fallback buffer whose bytes are not stored"])
    case("meshopt_fallback_too_short.glb", mesh, lambda d, b: d["buffers"][1].update(byteLength=30),
         ["bufferViews[1]", "runs past the end of buffers[1]"])


def write_bad():
    # --- the file and its container
    bad("empty.gltf", b"", ["empty.gltf", "the file is empty"])
    bad("malformed_json.gltf", b'{"asset": {"version": "2.0"}, "nodes": [ {"mesh": 0 }\n', ["malformed_json.gltf", "malformed JSON"])
    bad("not_an_object.gltf", b"[1, 2, 3]\n", ["not_an_object.gltf", "not an object"])
    bad("missing_asset.gltf", b'{"scenes": []}\n', ["missing_asset.gltf", "asset.version: missing"])
    bad_doc("asset_version_1.gltf", lambda d: d["asset"].update(version="1.0"), ["asset_version_1.gltf", "expected 2.x"])
    bad("deep_nesting.gltf", ('{"asset": {"version": "2.0", "extras": ' + "[" * 100000 + "]" * 100000 + "}}\n").encode(),
        ["deep_nesting.gltf", "nested deeper than 64"])
    glb = glb_bytes(triangle())
    bad("truncated_header.glb", glb[:8], ["truncated_header.glb", "truncated .glb", "header alone needs 12"])
    bad("wrong_magic.glb", b"glTX" + glb[4:], ["wrong_magic.glb", "magic is 'glTX'"])
    bad("wrong_version.glb", glb[:4] + struct.pack("<I", 1) + glb[8:], ["wrong_version.glb", "container version 1"])
    bad("truncated_bin.glb", glb[:len(glb) - 20], ["truncated_bin.glb", "truncated .glb", "header's length is"])
    bad("length_short.glb", glb[:8] + struct.pack("<I", len(glb) - 8) + glb[12:], ["length_short.glb", "differs from the file size"])
    json_len = struct.unpack("<I", glb[12:16])[0]
    bad("json_chunk_too_long.glb", glb[:12] + struct.pack("<I", len(glb)) + glb[16:],
        ["json_chunk_too_long.glb", "chunk 0 (JSON) declares"])
    bad("json_chunk_type.glb", glb[:16] + b"JSOX" + glb[20:], ["json_chunk_type.glb", "chunk 0 has type 'JSOX'"])
    bin_at = 20 + json_len
    bad("bin_chunk_too_long.glb", glb[:bin_at] + struct.pack("<I", 1 << 30) + glb[bin_at + 4:],
        ["bin_chunk_too_long.glb", "chunk 1", "declares 1073741824 bytes"])
    # BIN chunk shorter than buffers[0].byteLength says
    tb = triangle()
    short_bin = glb_bytes(tb)
    doc = tb.to_json(embed=False)
    doc["buffers"] = [{"byteLength": len(tb.bin) + 64}]
    js = json.dumps(doc).encode()
    js += b" " * ((4 - len(js) % 4) % 4)
    binc = pad4(bytes(tb.bin))
    short_bin = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(js) + 8 + len(binc)) + struct.pack("<I4s", len(js), b"JSON") + js + \
        struct.pack("<I4s", len(binc), b"BIN\0") + binc
    bad("bin_chunk_shorter_than_buffer.glb", short_bin, ["bin_chunk_shorter_than_buffer.glb", "buffer"])

    # --- buffers, views, accessors
    bad_doc("buffer_bytelength_mismatch.gltf", lambda d: d["buffers"][0].update(byteLength=d["buffers"][0]["byteLength"] + 100),
            ["buffer_bytelength_mismatch.gltf", "buffers[0].uri", "the data URI decodes to %d bytes, the buffer's byteLength is %d" %
             (doc_of(triangle())["buffers"][0]["byteLength"], doc_of(triangle())["buffers"][0]["byteLength"] + 100)])

    def corrupt_base64(d, key, at, char):
        uri = d[key][0]["uri"]
        comma = uri.index(",") + 1
        d[key][0]["uri"] = uri[:comma + at] + char + uri[comma + at + 1:]
    bad_doc("buffer_data_uri_bad_character.gltf", lambda d: corrupt_base64(d, "buffers", 17, "*"),
            ["buffer_data_uri_bad_character.gltf", "buffers[0].uri", "'*' at character 17 of the base64 payload"])
    bad_doc("buffer_data_uri_bad_length.gltf", lambda d: d["buffers"][0].update(uri=d["buffers"][0]["uri"].rstrip("=") + "A"),
            ["buffer_data_uri_bad_length.gltf", "buffers[0].uri", "cannot encode whole bytes"])
    bad_doc("bufferview_past_buffer.gltf", lambda d: d["bufferViews"][0].update(byteLength=4096),
            ["bufferview_past_buffer.gltf", "bufferViews[0]", "runs past the end of buffers[0]"])
    bad_doc("accessor_past_bufferview.gltf", lambda d: d["accessors"][0].update(count=1000),
            ["accessor_past_bufferview.gltf", "meshes[0].primitives[0].attributes.POSITION", "accessors[0]", "needs bytes"])
    bad_doc("accessor_offset_huge.gltf", lambda d: d["accessors"][0].update(byteOffset=9223372036854775000),
            ["accessor_offset_huge.gltf", "accessors[0]", "needs bytes"])
    bad_doc("accessor_count_overflow.gltf", lambda d: d["accessors"][0].update(count=4611686018427387904),
            ["accessor_count_overflow.gltf", "POSITION", "memory budget"])
    def zeros_position(d):
        d["accessors"].append({"componentType": FLOAT, "count": 200000000, "type": "VEC3"})
        d["meshes"][0]["primitives"][0] = {"attributes": {"POSITION": len(d["accessors"]) - 1}}
    bad_doc("accessor_count_huge_zeros.gltf", zeros_position, ["accessor_count_huge_zeros.gltf", "POSITION", "memory budget"])
    bad_doc("bufferview_negative_offset.gltf", lambda d: d["bufferViews"][0].update(byteOffset=-4),
            ["bufferview_negative_offset.gltf", "bufferViews[0].byteOffset", "expected a non-negative integer"])
    def overflowing_chain(d):
        d["nodes"] = [{"scale": [1e30, 1e30, 1e30], "children": [1]}, {"scale": [1e30, 1e30, 1e30], "mesh": 0}]
    bad_doc("world_matrix_overflow.gltf", overflowing_chain,
            ["world_matrix_overflow.gltf", "nodes[1] world matrix", "NaN or Inf"])
    bad_doc("byte_stride_too_small.gltf", lambda d: d["bufferViews"][0].update(byteStride=4),
            ["byte_stride_too_small.gltf", "bufferViews[0].byteStride 4"])
    bad_doc("component_type_unknown.gltf", lambda d: d["accessors"][0].update(componentType=5130),
            ["component_type_unknown.gltf", "componentType"])
    bad_doc("accessor_type_unknown.gltf", lambda d: d["accessors"][0].update(type="VEC5"),
            ["accessor_type_unknown.gltf", "type"])
    bad_doc("position_vec2.gltf", lambda d: d["accessors"][0].update(type="VEC2"),
            ["position_vec2.gltf", "POSITION", "has 2 components, expected 3"])
    bad_doc("missing_position.gltf", lambda d: d["meshes"][0]["primitives"][0]["attributes"].pop("POSITION"),
            ["missing_position.gltf", "meshes[0].primitives[0]", "has no POSITION attribute"])
    bad_doc("accessor_missing.gltf", lambda d: d["meshes"][0]["primitives"][0]["attributes"].update(POSITION=99),
            ["accessor_missing.gltf", "POSITION", "accessor 99 does not exist"])
    bad_doc("bufferview_missing.gltf", lambda d: d["accessors"][0].update(bufferView=42),
            ["bufferview_missing.gltf", "bufferView 42 does not exist"])
    bad_doc("normal_count_differs.gltf", lambda d: d["accessors"][1].update(count=2),
            ["normal_count_differs.gltf", "NORMAL", "count differs from POSITION's"])

    def out_of_range_indices(bad_index):
        def m(d):
            data = pack("f", [(0, 0, 0), (1, 0, 0), (0, 1, 0)]) + pad4(pack("H", [0, 1, bad_index]))
            buffer_with(d, data)
            d["bufferViews"] = [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}]
            d["accessors"] = [{"bufferView": 0, "componentType": FLOAT, "count": 3, "type": "VEC3"},
                              {"bufferView": 1, "componentType": USHORT, "count": 3, "type": "SCALAR"}]
            d["meshes"][0]["primitives"][0] = {"attributes": {"POSITION": 0}, "indices": 1}
        return m
    bad_doc("indices_past_vertex_count.gltf", out_of_range_indices(7),
            ["indices_past_vertex_count.gltf", "meshes[0].primitives[0].indices", "index 7 is past the vertex count 3"])
    # The first index out of range, the vertex count itself (an off-by-one check lets it through).
    bad_doc("indices_equal_vertex_count.gltf", out_of_range_indices(3),
            ["indices_equal_vertex_count.gltf", "meshes[0].primitives[0].indices", "index 3 is past the vertex count 3"])
    bad_doc("indices_float.gltf", lambda d: d["accessors"][2].update(componentType=FLOAT),
            ["indices_float.gltf", "indices", "must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"])

    def sparse(count, index_values, index_view_length=None):
        def m(d):
            data = pack("f", [(0, 0, 0), (1, 0, 0), (0, 1, 0)]) + pad4(pack("H", index_values)) + pack("f", [(5, 5, 5)] * len(index_values))
            buffer_with(d, data)
            il = len(index_values) * 2
            d["bufferViews"] = [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                                {"buffer": 0, "byteOffset": 36, "byteLength": index_view_length or il},
                                {"buffer": 0, "byteOffset": 36 + len(pad4(pack("H", index_values))), "byteLength": 12 * len(index_values)}]
            d["accessors"] = [{"bufferView": 0, "componentType": FLOAT, "count": 3, "type": "VEC3",
                               "sparse": {"count": count, "indices": {"bufferView": 1, "componentType": USHORT},
                                          "values": {"bufferView": 2}}}]
            d["meshes"][0]["primitives"][0] = {"attributes": {"POSITION": 0}}
        return m
    bad_doc("sparse_index_past_count.gltf", sparse(1, [3]), ["sparse_index_past_count.gltf", "POSITION", "sparse index 3 is past the accessor's count 3"])
    bad_doc("sparse_count_too_large.gltf", sparse(4, [0, 1, 2, 0]), ["sparse_count_too_large.gltf", "sparse.count 4 is not in 1..3"])
    bad_doc("sparse_indices_past_view.gltf", sparse(2, [0, 1], index_view_length=2),
            ["sparse_indices_past_view.gltf", "sparse.indices", "needs bytes"])

    def nan_in(accessor_index, value, offset=0):
        def m(d):
            data = bytearray(base64.b64decode(d["buffers"][0]["uri"].split(",", 1)[1]))
            view = d["bufferViews"][d["accessors"][accessor_index]["bufferView"]]
            struct.pack_into("<f", data, view["byteOffset"] + offset, value)
            buffer_with(d, bytes(data))
        return m
    bad_doc("nan_position.gltf", nan_in(0, float("nan"), 4), ["nan_position.gltf", "POSITION", "contains NaN or Inf"])
    bad_doc("inf_normal.gltf", nan_in(1, float("inf"), 8), ["inf_normal.gltf", "NORMAL", "contains NaN or Inf"])
    bad_doc("inf_matrix.gltf", lambda d: d["nodes"][0].update(matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, "__INF__", 0, 0, 1]),
            ["inf_matrix.gltf", "nodes[0] transform", "contains NaN or Inf"])
    bad_doc("json_number_overflow.gltf", lambda d: d["nodes"][0].update(translation=[0, "__OVERFLOW__", 0]),
            ["json_number_overflow.gltf", "malformed JSON", "number overflow parsing '1e999'"])
    bad_doc("inf_translation.gltf", lambda d: d["nodes"][0].update(translation=[0, "__INF__", 0]),
            ["inf_translation.gltf", "nodes[0] transform", "contains NaN or Inf"])
    bad_doc("matrix_15_numbers.gltf", lambda d: d["nodes"][0].update(matrix=[1] * 15), ["matrix_15_numbers.gltf", "nodes[0]", "matrix"])
    bad_doc("translation_two_numbers.gltf", lambda d: d["nodes"][0].update(translation=[1, 2]),
            ["translation_two_numbers.gltf", "nodes[0].translation", "expected 3 numbers"])
    bad_doc("rotation_three_numbers.gltf", lambda d: d["nodes"][0].update(rotation=[0, 0, 1]),
            ["rotation_three_numbers.gltf", "nodes[0].rotation", "expected 4 numbers"])
    # Fuzzer reproducers (kept as found; tests/runners/fuzz.sh): a node rotation of 2 numbers read past its array.
    bad("fuzz_crash_9ce201c3.gltf", None, ["fuzz_crash_9ce201c3.gltf", "nodes[", "expected"])
    bad_doc("primitive_mode_unknown.gltf", lambda d: d["meshes"][0]["primitives"][0].update(mode=9),
            ["primitive_mode_unknown.gltf", "meshes[0].primitives[0].mode", "unknown mode 9"])

    # --- samplers, textures, images
    def with_texture(d, image=None, sampler=None):
        d.setdefault("images", []).append(image or {"uri": "../textures/quadrants.png"})
        d.setdefault("samplers", []).append(sampler or {})
        d.setdefault("textures", []).append({"source": 0, "sampler": 0})
        d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    tiny_png = png_bytes(2, 2, lambda x, y: (255, 255, 255, 255))
    png_uri = "data:image/png;base64," + base64.b64encode(tiny_png).decode()
    ok_image = {"uri": png_uri}
    bad_doc("sampler_wrap_unknown.gltf", lambda d: with_texture(d, ok_image, {"wrapS": 1234}), ["sampler_wrap_unknown.gltf", "samplers[0]", "unknown wrap mode 1234"])
    bad_doc("sampler_mag_filter_unknown.gltf", lambda d: with_texture(d, ok_image, {"magFilter": 9984}),
            ["sampler_mag_filter_unknown.gltf", "samplers[0].magFilter", "unknown filter 9984"])
    bad_doc("sampler_min_filter_unknown.gltf", lambda d: with_texture(d, ok_image, {"minFilter": 9800}),
            ["sampler_min_filter_unknown.gltf", "samplers[0].minFilter", "unknown filter 9800"])
    bad_doc("texture_source_missing.gltf", lambda d: with_texture(d, ok_image) or d["textures"][0].update(source=7),
            ["texture_source_missing.gltf", "textures[0].source", "image 7 does not exist"])
    bad_doc("texture_without_source.gltf", lambda d: with_texture(d, ok_image) or d["textures"][0].pop("source"),
            ["texture_without_source.gltf", "textures[0]", "has no source image"])
    bad_doc("material_texture_missing.gltf", lambda d: with_texture(d, ok_image) or
            d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].update(index=3),
            ["material_texture_missing.gltf", "materials[0].pbrMetallicRoughness.baseColorTexture.index", "texture 3 does not exist"])
    corrupt_png = tiny_png[:40] + b"\x13" * 20 + tiny_png[60:]
    bad_doc("image_corrupt_png.gltf", lambda d: with_texture(d, {"uri": "data:image/png;base64," + base64.b64encode(corrupt_png).decode()}),
            ["image_corrupt_png.gltf", "images[0]", "cannot decode"])
    huge = png_bytes(1, 1, lambda x, y: (0, 0, 0, 255))
    ihdr = b"IHDR" + struct.pack(">II", 100000, 100000) + huge[24:29]  # declares 100000 x 100000
    huge = huge[:12] + ihdr + struct.pack(">I", zlib.crc32(ihdr) & 0xFFFFFFFF) + huge[33:]
    bad_doc("image_huge_declared.gltf", lambda d: with_texture(d, {"uri": "data:image/png;base64," + base64.b64encode(huge).decode()}),
            ["image_huge_declared.gltf", "images[0]", "100000x100000 exceeds the limit"])
    gif = b"GIF89a\x01\x00\x01\x00\x80\x00\x00\xff\xff\xff\x00\x00\x00!\xf9\x04\x01\x00\x00\x00\x00,\x00\x00\x00\x00\x01\x00\x01\x00\x00\x02\x02D\x01\x00;"
    bad_doc("image_gif_as_png.gltf", lambda d: with_texture(d, {"uri": "data:image/png;base64," + base64.b64encode(gif).decode()}),
            ["image_gif_as_png.gltf", "images[0]", "not a PNG, JPEG, WebP or Radiance HDR image"])
    bad_doc("image_data_uri_gif.gltf", lambda d: with_texture(d, {"uri": "data:image/gif;base64," + base64.b64encode(gif).decode()}),
            ["image_data_uri_gif.gltf", "images[0].uri", "media type \"image/gif\""])
    bad_doc("image_mime_type_bmp.gltf", lambda d: with_texture(d, {"bufferView": 0, "mimeType": "image/bmp"}),
            ["image_mime_type_bmp.gltf", "images[0].mimeType", "\"image/bmp\""])
    bad_doc("image_bufferview_past_buffer.gltf", lambda d: with_texture(d, {"bufferView": 3, "mimeType": "image/png"}) or
            d["bufferViews"].append({"buffer": 0, "byteOffset": 8, "byteLength": 100000}),
            ["image_bufferview_past_buffer.gltf", "bufferViews[3] (offset 8, length 100000)", "runs past the end of buffers[0]"])
    bad_doc("buffer_data_uri_text.gltf", lambda d: d["buffers"][0].update(uri="data:text/plain;base64,AAAA"),
            ["buffer_data_uri_text.gltf", "buffers[0].uri", "media type \"text/plain\""])
    bad_doc("buffer_data_uri_not_base64.gltf", lambda d: d["buffers"][0].update(uri="data:application/octet-stream,abc"),
            ["buffer_data_uri_not_base64.gltf", "buffers[0].uri", "base64"])
    bad_doc("image_data_uri_bad_character.gltf", lambda d: with_texture(d, {"uri": "data:image/png;base64," + base64.b64encode(
        tiny_png).decode()[:40] + "\n" + base64.b64encode(tiny_png).decode()[40:]}),
            ["image_data_uri_bad_character.gltf", "images[0].uri", "0x0a at character 40 of the base64 payload"])
    bad_doc("image_big_for_budget.gltf", lambda d: with_texture(d, {"uri": "data:image/png;base64," + base64.b64encode(
        png_bytes(1024, 1024, lambda x, y: (0, 0, 0, 255))).decode()}),
            ["image_big_for_budget.gltf", "images[0]", "memory budget"], args=["--memory-budget", "2"])

    # --- URIs: missing files, confinement
    bad_doc("buffer_file_missing.gltf", lambda d: d["buffers"][0].update(uri="missing.bin"),
            ["buffer_file_missing.gltf", "buffers[0].uri", "\"missing.bin\": no such file"])
    bad_doc("image_file_missing.gltf", lambda d: with_texture(d, {"uri": "missing.png"}),
            ["image_file_missing.gltf", "images[0].uri", "\"missing.png\": no such file"])
    bad_doc("uri_is_directory.gltf", lambda d: with_texture(d, {"uri": "."}), ["uri_is_directory.gltf", "images[0].uri", "is not a regular file"])
    bad_doc("uri_dotdot.gltf", lambda d: with_texture(d, {"uri": "../textures/quadrants.png"}),
            ["uri_dotdot.gltf", "images[0].uri", "outside the scene's folder", "--allow-outside"])
    bad_doc("uri_percent_dotdot.gltf", lambda d: with_texture(d, {"uri": "%2e%2e/textures/quadrants.png"}),
            ["uri_percent_dotdot.gltf", "images[0].uri", "outside the scene's folder"])
    bad_doc("uri_absolute.gltf", lambda d: d["buffers"][0].update(uri="/etc/hostname"),
            ["uri_absolute.gltf", "buffers[0].uri", "is an absolute path outside the scene's folder"])
    bad_doc("uri_symlink_out.gltf", lambda d: with_texture(d, {"uri": "escape_link.png"}),
            ["uri_symlink_out.gltf", "images[0].uri", "outside the scene's folder"])
    link = os.path.join(BAD, "escape_link.png")
    if os.path.lexists(link):
        os.remove(link)
    os.symlink("../textures/quadrants.png", link)
    bad_doc("uri_scheme.gltf", lambda d: d["buffers"][0].update(uri="https://example.com/triangle.bin"),
            ["uri_scheme.gltf", "buffers[0].uri", "has a URI scheme"])
    bad("does_not_exist.gltf", None, ["does_not_exist.gltf", "no such file"])

    # --- the node graph, scenes, cameras, lights
    def nodes(*specs):
        def m(d):
            d["nodes"] = [dict(s) for s in specs]
        return m
    bad_doc("node_cycle.gltf", lambda d: nodes({"mesh": 0}, {"mesh": 0, "children": [2]}, {"children": [1]})(d) or d["scenes"][0].update(nodes=[1]),
            ["node_cycle.gltf", "nodes[1]", "is its own ancestor (cycle in the node graph)"])
    bad_doc("node_self_child.gltf", nodes({"mesh": 0, "children": [0]}), ["node_self_child.gltf", "nodes[0].children[0]", "its own child"])
    bad_doc("node_two_parents.gltf", lambda d: nodes({"mesh": 0, "children": [2]}, {"children": [2]}, {"mesh": 0})(d) or
            d["scenes"][0].update(nodes=[0, 1]), ["node_two_parents.gltf", "nodes[2]", "has two parents, nodes[0] and nodes[1]"])
    def unreachable_cycle(d):
        nodes({"mesh": 0}, {"children": [2]}, {"children": [1]})(d)
        d.pop("scenes")
        d.pop("scene")
    bad_doc("node_cycle_unreachable.gltf", unreachable_cycle, ["node_cycle_unreachable.gltf", "cycle in the node graph"])
    bad_doc("node_child_missing.gltf", nodes({"mesh": 0, "children": [9]}), ["node_child_missing.gltf", "nodes[0].children[0]", "node 9 does not exist"])
    bad_doc("scene_node_missing.gltf", lambda d: d["scenes"][0].update(nodes=[5]), ["scene_node_missing.gltf", "scenes[0].nodes[0]", "node 5 does not exist"])
    bad_doc("scene_lists_a_child.gltf", lambda d: nodes({"mesh": 0, "children": [1]}, {"mesh": 0})(d) or d["scenes"][0].update(nodes=[0, 1]),
            ["scene_lists_a_child.gltf", "scenes[0].nodes[1]", "is a child of nodes[0], not a root"])
    bad_doc("default_scene_missing.gltf", lambda d: d.update(scene=4), ["default_scene_missing.gltf", "scene 4 does not exist"])
    bad_doc("node_mesh_missing.gltf", lambda d: d["nodes"][0].update(mesh=4), ["node_mesh_missing.gltf", "nodes[0].mesh", "mesh 4 does not exist"])
    def with_camera(cam, node_extra=None):
        def m(d):
            d["cameras"] = [cam]
            d["nodes"].append(dict({"camera": 0, "translation": [0, 0, 3]}, **(node_extra or {})))
            d["scenes"][0]["nodes"].append(len(d["nodes"]) - 1)
        return m
    bad_doc("camera_yfov_zero.gltf", with_camera({"type": "perspective", "perspective": {"yfov": 0, "znear": 0.1}}),
            ["camera_yfov_zero.gltf", "cameras[0].perspective.yfov", "expected 0 < yfov < pi"])
    bad_doc("camera_zfar_before_znear.gltf", with_camera({"type": "perspective", "perspective": {"yfov": 0.5, "znear": 1, "zfar": 0.5}}),
            ["camera_zfar_before_znear.gltf", "cameras[0].perspective.zfar", "expected zfar > znear"])
    bad_doc("camera_ortho_zero_xmag.gltf", with_camera({"type": "orthographic", "orthographic": {"xmag": 0, "ymag": 1, "znear": 0, "zfar": 10}}),
            ["camera_ortho_zero_xmag.gltf", "cameras[0].orthographic", "xmag and ymag must not be zero"])
    bad_doc("camera_znear_inf.gltf", with_camera({"type": "perspective", "perspective": {"yfov": 0.5, "znear": "__INF__"}}),
            ["camera_znear_inf.gltf", "cameras[0]", "NaN or Inf"])
    bad_doc("camera_type_unknown.gltf", with_camera({"type": "fisheye"}), ["camera_type_unknown.gltf", "camera"])
    bad_doc("camera_singular_node.gltf", with_camera({"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}}, {"scale": [0, 1, 1]}),
            ["camera_singular_node.gltf", "cameras[0]", "not invertible"])
    bad_doc("node_camera_missing.gltf", lambda d: d["nodes"][0].update(camera=3), ["node_camera_missing.gltf", "nodes[0].camera", "camera 3 does not exist"])
    def with_light(light, node_light=0):
        def m(d):
            d.setdefault("extensionsUsed", []).append("KHR_lights_punctual")
            d["extensions"] = {"KHR_lights_punctual": {"lights": [light]}}
            d["nodes"][0]["extensions"] = {"KHR_lights_punctual": {"light": node_light}}
        return m
    bad_doc("light_type_unknown.gltf", with_light({"type": "area"}), ["light_type_unknown.gltf", "light"])
    bad_doc("light_negative_intensity.gltf", with_light({"type": "point", "intensity": -1}),
            ["light_negative_intensity.gltf", "lights[0].intensity", "expected a finite number >= 0"])
    bad_doc("light_missing.gltf", with_light({"type": "point"}, 5),
            ["light_missing.gltf", "nodes[0].extensions.KHR_lights_punctual.light", "light 5 does not exist"])

    # --- materials and extensions
    bad_doc("emissive_inf.gltf", lambda d: d["materials"][0].update(emissiveFactor=[0, "__INF__", 0]),
            ["emissive_inf.gltf", "materials[0].emissiveFactor", "NaN or Inf"])
    bad_doc("alpha_mode_unknown.gltf", lambda d: d["materials"][0].update(alphaMode="ADDITIVE"),
            ["alpha_mode_unknown.gltf", "materials[0].alphaMode", "expected OPAQUE, MASK or BLEND"])
    bad_doc("base_color_inf.gltf", lambda d: d["materials"][0]["pbrMetallicRoughness"].update(baseColorFactor=[1, "__INF__", 1, 1]),
            ["base_color_inf.gltf", "materials[0].pbrMetallicRoughness.baseColorFactor", "NaN or Inf"])
    bad_doc("extension_required_unknown.gltf", lambda d: d.update(extensionsUsed=["KHR_texture_basisu"],
                                                                  extensionsRequired=["KHR_texture_basisu"]),
            ["extension_required_unknown.gltf", "extensionsRequired[0]", "\"KHR_texture_basisu\" is not supported",
             "Debian 12 packages no"])
    write_extension_cases(ok_image)
    bad_doc("texture_transform_inf.gltf", lambda d: with_texture(d, ok_image) or
            d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].update(extensions={"KHR_texture_transform": {"offset": ["__INF__", 0]}}),
            ["texture_transform_inf.gltf", "materials[0].pbrMetallicRoughness.baseColorTexture.extensions.KHR_texture_transform.offset[0]",
             "expected a finite number"])
    bad_doc("texture_transform_offset_number.gltf", lambda d: with_texture(d, ok_image) or
            d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].update(extensions={"KHR_texture_transform": {"offset": 0.5}}),
            ["texture_transform_offset_number.gltf", "KHR_texture_transform.offset", "expected [x, y]"])

    # --- OBSCURA_* fields: every error path of engine/scene/obscura_extensions.cpp
    def material_ext(name, value, textures=False, environment=None):
        def m(d):
            if textures:
                with_texture(d, ok_image)
                d["materials"][0]["pbrMetallicRoughness"].pop("baseColorTexture")
            d["materials"][0]["extensions"] = {name: value}
            d["extensionsUsed"] = [name]
            if environment is not None:
                d["extensions"] = {"OBSCURA_environment": environment}
                d["extensionsUsed"].append("OBSCURA_environment")
        return m
    T = "materials[0].extensions.OBSCURA_texgen"
    tex = {"texture": {"index": 0}}
    texgen_cases = [
        ("texgen_not_object", 3, [T, "expected an object"]),
        ("texgen_unknown_field", dict(tex, colour=1), [T + ".colour", "unknown field"]),
        ("texgen_coord_not_object", dict(tex, s="OBJECT_LINEAR"), [T + ".s", "expected an object"]),
        ("texgen_coord_missing_mode", dict(tex, s={"plane": [1, 0, 0, 0]}), [T + ".s", "missing \"mode\""]),
        ("texgen_mode_not_string", dict(tex, s={"mode": 9217}), [T + ".s.mode", "expected a string"]),
        ("texgen_mode_unknown", dict(tex, s={"mode": "CUBE_MAP"}), [T + ".s.mode", "expected OBJECT_LINEAR", "\"CUBE_MAP\""]),
        # Every error of an extension object in one message (its JSON Schema, docs/extensions/).
        ("texgen_two_errors", dict(tex, bogusField=42, s={"mode": "SPHERE_MAPP"}),
         [T + ".bogusField: unknown field", "2 errors", T + ".s.mode: expected OBJECT_LINEAR", "got \"SPHERE_MAPP\""]),
        ("texgen_sphere_map_on_r", dict(tex, r={"mode": "SPHERE_MAP"}), [T + ".r.mode", "expected OBJECT_LINEAR, EYE_LINEAR, REFLECTION_MAP or NORMAL_MAP", "got \"SPHERE_MAP\""]),
        ("texgen_reflection_map_on_q", dict(tex, q={"mode": "REFLECTION_MAP"}), [T + ".q.mode", "expected OBJECT_LINEAR or EYE_LINEAR", "got \"REFLECTION_MAP\""]),
        ("texgen_plane_three_numbers", dict(tex, s={"mode": "OBJECT_LINEAR", "plane": [1, 0, 0]}), [T + ".s.plane", "expected an array of 4 numbers"]),
        ("texgen_plane_inf", dict(tex, s={"mode": "EYE_LINEAR", "plane": [1, "__INF__", 0, 0]}), [T + ".s.plane[1]", "expected a finite number"]),
        ("texgen_plane_not_number", dict(tex, t={"mode": "OBJECT_LINEAR", "plane": [1, 0, "z", 0]}), [T + ".t.plane[2]", "expected a number"]),
        ("texgen_eye_plane_space_unknown", dict(tex, eyePlaneSpace="object"), [T + ".eyePlaneSpace", "expected \"eye\" or \"world\""]),
        ("texgen_cube_space_unknown", dict(tex, cubeSpace="object"), [T + ".cubeSpace", "expected \"world\" or \"eye\""]),
        ("texgen_texture_matrix_size", dict(tex, textureMatrix=[1, 0, 0, 1]), [T + ".textureMatrix", "expected an array of 16 numbers"]),
        ("texgen_texture_matrix_inf", dict(tex, textureMatrix=[1, 0, 0, 0, 0, "__INF__", 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]),
         [T + ".textureMatrix[5]", "expected a finite number"]),
        ("texgen_no_source", {"s": {"mode": "SPHERE_MAP"}}, [T, "expected exactly one of", "got 0"]),
        ("texgen_two_sources", dict(tex, generated="sphereMap"), [T, "expected exactly one of", "got 2"]),
        ("texgen_texture_without_index", {"texture": {"texCoord": 0}}, [T + ".texture: missing \"index\""]),
        ("texgen_texture_index_negative", {"texture": {"index": -1}}, [T + ".texture.index", "expected an integer in 0.."]),
        ("texgen_texture_index_fraction", {"texture": {"index": 0.5}}, [T + ".texture.index", "expected an integer"]),
        ("texgen_texture_missing", {"texture": {"index": 9}}, [T + ".texture.index", "texture 9 does not exist"]),
        ("texgen_cube_five_faces", {"cubeTexture": {"faces": [0, 0, 0, 0, 0]}}, [T + ".cubeTexture.faces", "expected an array of 6 integers"]),
        ("texgen_cube_face_missing", {"cubeTexture": {"faces": [0, 0, 0, 0, 0, 8]}}, [T + ".cubeTexture.faces[5]", "image 8 does not exist"]),
        ("texgen_cube_sampler_missing", {"cubeTexture": {"faces": [0] * 6, "sampler": 4}}, [T + ".cubeTexture.sampler", "sampler 4 does not exist"]),
        ("texgen_cube_unknown_field", {"cubeTexture": {"faces": [0] * 6, "wrap": 1}}, [T + ".cubeTexture.wrap", "unknown field"]),
        ("texgen_generated_not_string", {"generated": 1}, [T + ".generated", "expected a string"]),
        ("texgen_generated_unknown", {"generated": "torusMap"}, [T + ".generated", "expected \"sphereMap\"", "\"torusMap\""]),
        ("texgen_generated_without_environment", {"generated": "sphereMap", "s": {"mode": "SPHERE_MAP"}, "t": {"mode": "SPHERE_MAP"}},
         ["uses the generated map \"sphereMap\"", "no OBSCURA_environment"]),
        ("texgen_combine_unknown", dict(tex, combine="BLEND"), [T + ".combine", "expected MODULATE, REPLACE, DECAL or ADD"]),
    ]
    for name, value, expect in texgen_cases:
        bad_doc(name + ".gltf", material_ext("OBSCURA_texgen", value, textures=True), [name + ".gltf"] + expect)
    bad_doc("texgen_with_texture_shading.gltf", lambda d: material_ext("OBSCURA_texgen", tex, textures=True)(d) or
            d["materials"][0]["extensions"].update(OBSCURA_texture_shading={}),
            ["texgen_with_texture_shading.gltf", "materials[0].extensions.OBSCURA_texture_shading", "cannot be combined with OBSCURA_texgen"])
    B = "materials[0].extensions.OBSCURA_bump"
    for name, value, expect in [
        ("bump_missing_height_texture", {"scale": 1}, [B + ": missing \"heightTexture\""]),
        ("bump_scale_not_number", {"heightTexture": {"index": 0}, "scale": "high"}, [B + ".scale", "expected a number"]),
        ("bump_height_texture_missing", {"heightTexture": {"index": 9}}, [B + ".heightTexture.index", "texture 9 does not exist"]),
        ("bump_unknown_field", {"heightTexture": {"index": 0}, "depth": 1}, [B + ".depth", "unknown field"]),
    ]:
        bad_doc(name + ".gltf", material_ext("OBSCURA_bump", value, textures=True), [name + ".gltf"] + expect)
    S = "materials[0].extensions.OBSCURA_texture_shading"
    for name, value, expect in [
        ("shading_model_unknown", {"model": "blinn"}, [S + ".model", "expected \"phong\" or \"seeliger\""]),
        ("shading_lut_size_too_big", {"lutSize": 100000}, [S + ".lutSize", "expected an integer in 2..16384"]),
        ("shading_evaluate_unknown", {"evaluate": "pixel"}, [S + ".evaluate", "expected \"vertex\" or \"fragment\""]),
        ("shading_ambient_two_numbers", {"ambient": [0.1, 0.1]}, [S + ".ambient", "expected an array of 3 numbers"]),
        ("shading_diffuse_negative", {"diffuse": [0.5, -0.1, 0.5]}, [S + ".diffuse[1]", "expected a number >= 0"]),
        ("shading_shininess_range", {"shininess": 20000}, [S + ".shininess", "expected a number in 0..10000"]),
        ("shading_combine_not_string", {"combine": 2}, [S + ".combine", "expected a string"]),
    ]:
        bad_doc(name + ".gltf", material_ext("OBSCURA_texture_shading", value), [name + ".gltf"] + expect)
    E = "extensions.OBSCURA_environment"
    sky = {"procedural": "sky"}
    for name, env, expect in [
        ("env_not_object", [], [E, "expected an object"]),
        ("env_no_source", {"sphereMap": {}}, [E + ".sphereMap", "needs \"source\"", "no \"source\""]),
        ("env_cube_map_no_source", {"stripes": {}, "cubeMap": {}}, [E + ".cubeMap", "needs \"source\"", "no \"source\""]),
        ("env_background_environment_no_source", {"phongMap": {}, "background": "environment"}, [E + ".background", "has no \"source\""]),
        ("env_background_three_numbers", {"source": sky, "background": [0, 0, 0]}, [E + ".background", "expected an array of 4 numbers or \"environment\""]),
        ("env_background_unknown_word", {"source": sky, "background": "sky"}, [E + ".background", "expected an array of 4 numbers or \"environment\""]),
        ("env_background_negative", {"source": sky, "background": [0, -1, 0, 1]}, [E + ".background[1]", "expected a number >= 0"]),
        ("env_two_sources", {"source": {"procedural": "sky", "equirect": {"image": 0}}}, [E + ".source", "exactly one of"]),
        ("env_source_unknown", {"source": {"hdri": 0}}, [E + ".source", "expected exactly one of \"equirect\", \"cubeFaces\", \"procedural\", \"scene\" or \"uniform\"", "got 0"]),
        ("env_equirect_without_image", {"source": {"equirect": {}}}, [E + ".source.equirect: missing \"image\""]),
        ("env_equirect_image_missing", {"source": {"equirect": {"image": 9}}}, [E + ".source.equirect.image", "image 9 does not exist"]),
        ("env_cube_faces_count", {"source": {"cubeFaces": [0, 0]}}, [E + ".source.cubeFaces", "expected an array of 6 integers"]),
        ("env_procedural_unknown", {"source": {"procedural": "clouds"}}, [E + ".source.procedural", "expected \"sky\""]),
        ("env_scene_without_node", {"source": {"scene": {}}}, [E + ".source.scene: missing \"node\""]),
        ("env_scene_node_missing", {"source": {"scene": {"node": 9}}}, [E + ".source.scene.node", "node 9 does not exist"]),
        ("env_map_size_too_big", {"source": sky, "sphereMap": {"size": 100000}}, [E + ".sphereMap.size", "expected an integer in 1..16384"]),
        ("env_map_size_zero", {"source": sky, "cubeMap": {"size": 0}}, [E + ".cubeMap.size", "expected an integer in 1..16384"]),
        ("env_map_unknown_field", {"source": sky, "sphereMap": {"size": 64, "mips": 1}}, [E + ".sphereMap.mips", "unknown field"]),
        ("env_phong_shininess_range", {"source": sky, "phongMap": {"shininess": -1}}, [E + ".phongMap.shininess", "expected a number in 0..10000"]),
        ("env_stripes_width_range", {"source": sky, "stripes": {"width": 2}}, [E + ".stripes.width", "expected a number in 0..1"]),
        ("env_samples_range", {"source": sky, "samples": 100}, [E + ".samples", "expected an integer in 1..64"]),
        ("env_format_unknown", {"source": sky, "format": "rgb565"}, [E + ".format", "expected \"rgba8\""]),
        ("env_unknown_field", {"source": sky, "fog": 1}, [E + ".fog", "unknown field"]),
    ]:
        def m(d, env=env):
            with_texture(d, ok_image)
            d["materials"][0]["pbrMetallicRoughness"].pop("baseColorTexture")
            d["extensionsUsed"] = ["OBSCURA_environment"]
            d["extensions"] = {"OBSCURA_environment": env}
        bad_doc(name + ".gltf", m, [name + ".gltf"] + expect)

    # --- resource limits: refused before allocation
    big_cube = {"source": sky, "cubeMap": {"size": 16384}, "format": "rgba32f"}
    bad_doc("map_beyond_budget.gltf", material_ext("OBSCURA_texgen", {"generated": "cubeMap", "s": {"mode": "REFLECTION_MAP"},
                                                                    "t": {"mode": "REFLECTION_MAP"}, "r": {"mode": "REFLECTION_MAP"}},
                                                 environment=big_cube),
            ["map_beyond_budget.gltf", "memory budget", "generated maps"], stage="render")
    CASES.append({"file": "../box.gltf", "expect": ["box.gltf", "output size 20000x16", "outside this device's limit"],
                  "args": ["--width", "20000", "--height", "16", "--memory-budget", "100000"], "stage": "render"})
    CASES.append({"file": "../box.gltf", "expect": ["box.gltf", "memory budget of 4096 MiB", "output target"],
                  "args": ["--width", "65536", "--height", "65536"], "stage": "render"})


def main():
    os.makedirs(TEXTURES, exist_ok=True)
    os.makedirs(BAD, exist_ok=True)
    with open(os.path.join(TEXTURES, "quadrants.png"), "wb") as f:
        f.write(png_bytes(8, 8, quadrants))
    write_good("box.gltf", box())
    write_good("box.glb", box(), "glb")
    write_good("box_external.gltf", box(), "external")
    write_good("box_textured.gltf", box_textured())
    write_good("box_interleaved.gltf", box_interleaved())
    write_good("box_vertex_colors.gltf", box_vertex_colors())
    write_good("vertex_color_formats.gltf", vertex_colors_formats())
    write_good("component_types.gltf", component_types())
    write_good("simple_sparse_accessor.gltf", simple_sparse_accessor())
    write_good("strips_and_fans.gltf", strips_and_fans())
    write_good("missing_attributes.gltf", missing_attributes())
    write_good("hierarchy.gltf", hierarchy())
    write_good("cameras.gltf", cameras())
    write_good("texture_settings.gltf", texture_settings())
    for name in os.listdir(BAD):
        path = os.path.join(BAD, name)
        if name.startswith("fuzz_"):
            continue  # fuzzer reproducers are not generated
        if os.path.islink(path) or os.path.isfile(path):
            os.remove(path)
    write_bad()
    write_compressed_cases()
    with open(os.path.join(BAD, "cases.json"), "w") as f:
        json.dump(CASES, f, indent=1)
        f.write("\n")
    print("generate_test_data: %d bad inputs in tests/data/bad" % len(CASES))


if __name__ == "__main__":
    main()
