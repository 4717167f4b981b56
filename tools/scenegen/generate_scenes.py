#!/usr/bin/env python3
"""Writes every scene in scenes/ (and its textures). Run from anywhere:
    python3 tools/scenegen/generate_scenes.py
The output is deterministic; commit the regenerated files."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from gltf_builder import GltfBuilder, png_bytes, quat_axis_angle  # noqa: E402
import shapes  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCENES = os.path.join(ROOT, "scenes")
TEXTURES = os.path.join(SCENES, "textures")


def write_textures():
    os.makedirs(TEXTURES, exist_ok=True)
    def checker(x, y):
        c = 230 if ((x // 32) + (y // 32)) % 2 == 0 else 40
        return (c, c, c, 255)
    # The UV test grid: coloured quadrants make orientation and texture origin visible
    # (red at UV (0,0), the image's top-left).
    def uvgrid(x, y):
        quad = (x >= 128) + 2 * (y >= 128)
        base = [(220, 60, 50), (60, 180, 70), (50, 90, 220), (230, 200, 40)][quad]
        line = (x % 32 == 0) or (y % 32 == 0)
        return (255, 255, 255, 255) if line else base + (255,)
    def brick(x, y):
        row = y // 16
        off = 16 if row % 2 else 0
        mortar = (y % 16 < 2) or ((x + off) % 32 < 2)
        return (200, 200, 190, 255) if mortar else (160, 60, 40, 255)
    def projector(x, y):
        # A slide for projective texturing: a ring and a cross, black border.
        u, v = (x + 0.5) / 128 - 1, (y + 0.5) / 128 - 1
        r = math.hypot(u, v)
        if max(abs(u), abs(v)) > 0.94:
            return (0, 0, 0, 255)
        if abs(r - 0.6) < 0.08 or abs(u) < 0.05 or abs(v) < 0.05:
            return (255, 230, 80, 255)
        return (40, 60, 160, 255)
    for name, f, size in [("checker.png", checker, 256), ("uvgrid.png", uvgrid, 256), ("brick.png", brick, 256),
                          ("projector.png", projector, 256)]:
        with open(os.path.join(TEXTURES, name), "wb") as out:
            out.write(png_bytes(size, size, f))


def showcase():
    b = GltfBuilder()
    checker = b.texture(b.image_uri("textures/checker.png"), b.sampler())
    uvgrid = b.texture(b.image_uri("textures/uvgrid.png"), b.sampler())
    ground = b.material("ground", (0.8, 0.8, 0.8, 1), roughness=0.9, base_texture=checker)
    red = b.material("red plastic", (0.8, 0.1, 0.08, 1), roughness=0.3)
    gold = b.material("gold", (1.0, 0.76, 0.33, 1), metallic=1.0, roughness=0.35)
    grid = b.material("uv grid", roughness=0.6, base_texture=uvgrid)
    b.node("ground", b.mesh("ground", shapes.plane(8, 1, uv_scale=4), ground))
    b.node("sphere", b.mesh("sphere", shapes.sphere(0.7), red), translation=(-1.6, 0.7, 0))
    b.node("torus", b.mesh("torus", shapes.torus(0.6, 0.22), gold), translation=(0.2, 0.6, 0.3),
           rotation=quat_axis_angle((1, 0, 0), 1.1))
    b.node("box", b.mesh("box", shapes.box(1.0), grid), translation=(1.8, 0.5, -0.2),
           rotation=quat_axis_angle((0, 1, 0), 0.5))
    b.light("directional", (1, 0.97, 0.9), 2.5, rotation=quat_axis_angle((1, -1, 0), 0.9))
    b.light("point", (0.6, 0.7, 1.0), 6.0, translation=(-2, 2.5, 2.5))
    b.perspective_camera((0.5, 3.2, 6.5), (0.1, 0.4, 0), yfov=0.65)
    b.save(os.path.join(SCENES, "showcase.gltf"))


def main():
    os.makedirs(SCENES, exist_ok=True)
    write_textures()
    showcase()


if __name__ == "__main__":
    main()
