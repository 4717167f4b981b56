#!/usr/bin/env python3
"""Writes the minimal complete example of each extension, docs/extensions/OBSCURA_*/example.gltf
(each one file: buffers and images embedded). Run from anywhere:
    python3 tools/dev/scenegen/generate_extension_examples.py
The output is deterministic; commit the regenerated files."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from gltf_builder import GltfBuilder, png_bytes, quat_axis_angle  # noqa: E402
import shapes  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
EXTENSIONS = os.path.join(ROOT, "docs", "extensions")


def save(b, name):
    b.save(os.path.join(EXTENSIONS, name, "example.gltf"))


def checker(x, y, size=8, cells=2):
    on = (x * cells // size + y * cells // size) % 2
    return (230, 120, 40, 255) if on else (245, 245, 235, 255)


def texgen_example():
    """OBJECT_LINEAR s and t: a checker texture laid on a sphere by its object-space x and y."""
    b = GltfBuilder("obscura tools/dev/scenegen/generate_extension_examples.py")
    tex = b.texture(b.image_embedded(png_bytes(8, 8, checker)), b.sampler())
    ext = {"OBSCURA_texgen": {"s": {"mode": "OBJECT_LINEAR", "plane": [1, 0, 0, 0]},
                              "t": {"mode": "OBJECT_LINEAR", "plane": [0, 1, 0, 0]},
                              "texture": {"index": tex}}}
    m = b.material("object-linear checker", roughness=0.5, extensions=ext)
    b.node("sphere", b.mesh("sphere", shapes.sphere(1.0, 32, 16), m))
    b.light("directional", (1, 1, 1), 2.0, rotation=quat_axis_angle((1, -0.6, 0), 0.8))
    b.perspective_camera((0, 0.5, 3.2), (0, 0, 0), yfov=0.8)
    save(b, "OBSCURA_texgen")


def bump_example():
    """A height map of round bumps on a square, lit from the upper left at a low angle so that the
    bumps are bright on the light's side and shadowed on the other."""
    b = GltfBuilder("obscura tools/dev/scenegen/generate_extension_examples.py")

    def bumps(x, y, size=64, cells=4):
        cx = (x + 0.5) / size * cells % 1 - 0.5
        cy = (y + 0.5) / size * cells % 1 - 0.5
        h = max(0.0, 1 - 4 * (cx * cx + cy * cy))
        v = int(round(255 * math.sqrt(h)))
        return (v, v, v, 255)
    height = b.texture(b.image_embedded(png_bytes(64, 64, bumps)), b.sampler())
    ext = {"OBSCURA_bump": {"heightTexture": {"index": height}, "scale": 0.05}}
    m = b.material("bumpy", (0.8, 0.8, 0.85, 1), roughness=0.4, extensions=ext)
    b.node("square", b.mesh("square", shapes.plane(2.0, 1), m), rotation=quat_axis_angle((1, 0, 0), 1.2))
    b.light("directional", (1, 1, 1), 1.0, rotation=quat_axis_angle((-0.3, -1, 0.0), 1.1))
    b.perspective_camera((0, 0.4, 3.2), (0, 0, 0), yfov=0.8)
    save(b, "OBSCURA_bump")


def texture_shading_example():
    """The Phong table lighting a sphere per pixel, with a point light."""
    b = GltfBuilder("obscura tools/dev/scenegen/generate_extension_examples.py")
    ext = {"OBSCURA_texture_shading": {"model": "phong", "evaluate": "fragment", "lutSize": 256,
                                       "ambient": [0.08, 0.06, 0.06], "diffuse": [0.75, 0.3, 0.25],
                                       "specular": [0.9, 0.9, 0.9], "shininess": 40}}
    m = b.material("texture-shaded", extensions=ext)
    b.node("sphere", b.mesh("sphere", shapes.sphere(1.0, 32, 16), m))
    b.light("point", (1, 1, 1), 30.0, translation=(1.5, 2.5, 3.0))
    b.perspective_camera((0, 0, 3.4), (0, 0, 0), yfov=0.8)
    save(b, "OBSCURA_texture_shading")


def environment_example():
    """The analytic sky as environment: a chrome sphere by its generated sphere map, in front of
    the sky as background."""
    b = GltfBuilder("obscura tools/dev/scenegen/generate_extension_examples.py")
    b.environment({"source": {"procedural": "sky"}, "sphereMap": {"size": 256}, "background": "environment"})
    ext = {"OBSCURA_texgen": {"s": {"mode": "SPHERE_MAP"}, "t": {"mode": "SPHERE_MAP"},
                              "generated": "sphereMap", "combine": "REPLACE"}}
    m = b.material("chrome", metallic=1.0, roughness=0.1, extensions=ext)
    b.node("sphere", b.mesh("sphere", shapes.sphere(1.0, 32, 16), m))
    b.perspective_camera((0, 0.3, 3.2), (0, 0, 0), yfov=0.8)
    save(b, "OBSCURA_environment")


def main():
    texgen_example()
    bump_example()
    texture_shading_example()
    environment_example()


if __name__ == "__main__":
    main()
