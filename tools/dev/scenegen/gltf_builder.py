"""A small glTF 2.0 writer for the scenes in scenes/ and the test files in tests/data/.

Pure Python (no third-party modules), deterministic output, so regenerated scenes diff cleanly.
"""
import base64
import json
import math
import struct
import zlib

FLOAT, UBYTE, USHORT, UINT, BYTE, SHORT = 5126, 5121, 5123, 5125, 5120, 5122
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
COMPONENT_FORMAT = {FLOAT: "f", UBYTE: "B", USHORT: "H", UINT: "I", BYTE: "b", SHORT: "h"}
COMPONENT_SIZE = {FLOAT: 4, UBYTE: 1, USHORT: 2, UINT: 4, BYTE: 1, SHORT: 2}
TYPE_COUNT = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def png_bytes(width, height, pixel):
    """PNG (RGBA8) of pixel(x, y) -> (r, g, b, a) in 0..255; row 0 is the top."""
    raw = bytearray()
    for y in range(height):
        raw.append(0)
        for x in range(width):
            raw.extend(bytes(pixel(x, y)))
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")


def fmt(v):
    """Round floats so output is stable and compact."""
    if isinstance(v, float):
        r = round(v, 6)
        return 0.0 if r == 0 else r
    if isinstance(v, list):
        return [fmt(x) for x in v]
    if isinstance(v, dict):  # accessor bounds must stay exact
        return {k: (x if k in ("min", "max") else fmt(x)) for k, x in v.items()}
    return v


class GltfBuilder:
    def __init__(self, generator="obscura tools/scenegen"):
        self.doc = {"asset": {"version": "2.0", "generator": generator}, "scenes": [{"nodes": []}], "scene": 0}
        self.bin = bytearray()

    def _list(self, key):
        return self.doc.setdefault(key, [])

    def use_extension(self, name, required=False):
        used = self._list("extensionsUsed")
        if name not in used:
            used.append(name)
        if required:
            req = self._list("extensionsRequired")
            if name not in req:
                req.append(name)

    def buffer_view(self, data, target=None, stride=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target:
            view["target"] = target
        if stride:
            view["byteStride"] = stride
        self.bin.extend(data)
        self._list("bufferViews").append(view)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, values, type_, component=FLOAT, target=ARRAY_BUFFER, normalized=False, minmax=False):
        n = TYPE_COUNT[type_]
        flat = [c for v in values for c in (v if n > 1 else [v])]
        data = struct.pack("<%d%s" % (len(flat), COMPONENT_FORMAT[component]), *flat)
        view = self.buffer_view(data, target)
        acc = {"bufferView": view, "componentType": component, "count": len(values), "type": type_}
        if normalized:
            acc["normalized"] = True
        if minmax:  # from the stored float32 values, as the validator checks them
            stored = struct.unpack("<%d%s" % (len(flat), COMPONENT_FORMAT[component]), data)
            cols = [stored[k::n] for k in range(n)]
            acc["min"] = [min(c) for c in cols]
            acc["max"] = [max(c) for c in cols]
        self._list("accessors").append(acc)
        return len(self.doc["accessors"]) - 1

    def mesh(self, name, geometry, material=None, extra_attributes=None):
        """geometry: dict with positions, normals, uvs (optional), indices, colors (optional)."""
        attrs = {"POSITION": self.accessor(geometry["positions"], "VEC3", minmax=True)}
        if geometry.get("normals") is not None:
            attrs["NORMAL"] = self.accessor(geometry["normals"], "VEC3")
        if geometry.get("uvs") is not None:
            attrs["TEXCOORD_0"] = self.accessor(geometry["uvs"], "VEC2")
        if geometry.get("colors") is not None:
            attrs["COLOR_0"] = self.accessor(geometry["colors"], "VEC4")
        if extra_attributes:
            attrs.update(extra_attributes)
        prim = {"attributes": attrs}
        idx = geometry.get("indices")
        if idx is not None:
            comp = USHORT if max(idx) < 65536 else UINT
            prim["indices"] = self.accessor(idx, "SCALAR", comp, ELEMENT_ARRAY_BUFFER)
        if material is not None:
            prim["material"] = material
        if geometry.get("mode") is not None:
            prim["mode"] = geometry["mode"]
        self._list("meshes").append({"name": name, "primitives": [prim]})
        return len(self.doc["meshes"]) - 1

    def material(self, name, base_color=(1, 1, 1, 1), metallic=0.0, roughness=0.5, base_texture=None,
                 extensions=None, double_sided=False, alpha_mode=None, alpha_cutoff=None, unlit=False, emissive=None):
        m = {"name": name, "pbrMetallicRoughness": {"baseColorFactor": list(base_color), "metallicFactor": metallic,
                                                    "roughnessFactor": roughness}}
        if base_texture is not None:
            m["pbrMetallicRoughness"]["baseColorTexture"] = {"index": base_texture}
        if double_sided:
            m["doubleSided"] = True
        if alpha_mode:
            m["alphaMode"] = alpha_mode
        if alpha_cutoff is not None:
            m["alphaCutoff"] = alpha_cutoff
        if emissive:
            m["emissiveFactor"] = list(emissive)
        ext = dict(extensions or {})
        if unlit:
            ext["KHR_materials_unlit"] = {}
        for k in ext:
            self.use_extension(k)
        if ext:
            m["extensions"] = ext
        self._list("materials").append(m)
        return len(self.doc["materials"]) - 1

    def image_uri(self, uri, name=None):
        img = {"uri": uri}
        if name:
            img["name"] = name
        self._list("images").append(img)
        return len(self.doc["images"]) - 1

    def image_embedded(self, png, name=None):
        view = self.buffer_view(png)
        img = {"bufferView": view, "mimeType": "image/png"}
        if name:
            img["name"] = name
        self._list("images").append(img)
        return len(self.doc["images"]) - 1

    def sampler(self, mag=9729, min_=9987, wrap_s=10497, wrap_t=10497):
        self._list("samplers").append({"magFilter": mag, "minFilter": min_, "wrapS": wrap_s, "wrapT": wrap_t})
        return len(self.doc["samplers"]) - 1

    def texture(self, image, sampler=None):
        t = {"source": image}
        if sampler is not None:
            t["sampler"] = sampler
        self._list("textures").append(t)
        return len(self.doc["textures"]) - 1

    def node(self, name=None, mesh=None, translation=None, rotation=None, scale=None, matrix=None, root=True,
             camera=None, extensions=None, children=None):
        n = {}
        if name:
            n["name"] = name
        if mesh is not None:
            n["mesh"] = mesh
        if camera is not None:
            n["camera"] = camera
        if translation:
            n["translation"] = list(translation)
        if rotation:
            n["rotation"] = list(rotation)
        if scale:
            n["scale"] = list(scale)
        if matrix:
            n["matrix"] = list(matrix)
        if extensions:
            n["extensions"] = extensions
        if children:
            n["children"] = children
        self._list("nodes").append(n)
        index = len(self.doc["nodes"]) - 1
        if root:
            self.doc["scenes"][0]["nodes"].append(index)
        return index

    def perspective_camera(self, eye, target, yfov=0.7, znear=0.1, zfar=100.0, name="camera", aspect=None):
        """aspect: the width / height the view is framed for (glTF aspectRatio); renderers give
        the output that shape when its size is not given in full."""
        perspective = {"yfov": yfov, "znear": znear, "zfar": zfar}
        if aspect is not None:
            perspective["aspectRatio"] = aspect
        self._list("cameras").append({"type": "perspective", "perspective": perspective})
        cam = len(self.doc["cameras"]) - 1
        return self.node(name, camera=cam, matrix=look_at_matrix(eye, target))

    def light(self, kind, color=(1, 1, 1), intensity=1.0, translation=None, rotation=None, spot=None, name=None):
        self.use_extension("KHR_lights_punctual")
        lights = self.doc.setdefault("extensions", {}).setdefault("KHR_lights_punctual", {"lights": []})["lights"]
        l = {"type": kind, "color": list(color), "intensity": intensity}
        if spot:
            l["spot"] = spot
        lights.append(l)
        return self.node(name or kind + " light", translation=translation, rotation=rotation,
                         extensions={"KHR_lights_punctual": {"light": len(lights) - 1}})

    def environment(self, env):
        self.use_extension("OBSCURA_environment")
        self.doc.setdefault("extensions", {})["OBSCURA_environment"] = env

    def to_json(self, embed=True, bin_uri=None):
        doc = json.loads(json.dumps(self.doc))
        if self.bin:
            if embed:
                uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.bin)).decode()
            else:
                uri = bin_uri
            doc["buffers"] = [{"byteLength": len(self.bin), "uri": uri}]
        return fmt(doc)

    def save(self, path, embed=True):
        bin_uri = None
        if not embed:
            bin_uri = path.rsplit("/", 1)[-1].rsplit(".", 1)[0] + ".bin"
            with open(path.rsplit("/", 1)[0] + "/" + bin_uri if "/" in path else bin_uri, "wb") as f:
                f.write(bytes(self.bin))
        with open(path, "w") as f:
            json.dump(self.to_json(embed, bin_uri), f, indent=1)
            f.write("\n")

    def save_glb(self, path):
        doc = self.to_json(embed=False)
        doc["buffers"] = [{"byteLength": len(self.bin)}]
        js = json.dumps(doc).encode()
        js += b" " * ((4 - len(js) % 4) % 4)
        bin_ = bytes(self.bin) + b"\0" * ((4 - len(self.bin) % 4) % 4)
        total = 12 + 8 + len(js) + 8 + len(bin_)
        with open(path, "wb") as f:
            f.write(struct.pack("<4sII", b"glTF", 2, total))
            f.write(struct.pack("<I4s", len(js), b"JSON") + js)
            f.write(struct.pack("<I4s", len(bin_), b"BIN\0") + bin_)


def look_at_matrix(eye, target, up=(0, 1, 0)):
    """Camera-to-world matrix (column-major) of a camera at eye looking at target."""
    f = [t - e for t, e in zip(target, eye)]
    fl = math.sqrt(sum(c * c for c in f))
    f = [c / fl for c in f]
    z = [-c for c in f]
    x = cross(up, z)
    xl = math.sqrt(sum(c * c for c in x))
    x = [c / xl for c in x]
    y = cross(z, x)
    return x + [0] + y + [0] + z + [0] + list(eye) + [1]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def quat_axis_angle(axis, angle):
    l = math.sqrt(sum(c * c for c in axis))
    s = math.sin(angle / 2) / l
    return [axis[0] * s, axis[1] * s, axis[2] * s, math.cos(angle / 2)]
