#!/usr/bin/env python3
"""Writes plain glTF files (no OBSCURA_* extension) that exercise every core material input, as
equivalents of the Khronos sample assets a new user renders first. Run from anywhere:
    python3 tools/dev/scenegen/generate_pbr_samples.py
Output (deterministic; commit it): tests/data/pbr/*.gltf and tests/data/pbr/textures/*.png
  box_textured_lit.gltf    Khronos BoxTextured as shipped: lit, a base-colour texture, no factors
                           (so glTF's defaults metallic 1, roughness 1 apply)
  metal_rough_spheres.gltf Khronos MetalRoughSpheres: metallic 0..1 across, roughness 0..1 down
  all_textures.gltf        Khronos DamagedHelmet's inputs on a sphere: base colour, metallic-
                           roughness, normal, occlusion and emissive textures, emissive strength
  alpha_modes.gltf         Khronos AlphaBlendModeTest: OPAQUE, MASK and BLEND over a backdrop
  punctual_lights.gltf     KHR_lights_punctual's three kinds (lux and candela) on a floor
tests/lighting/pbr_samples_test.cpp renders each and checks what it must show."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from gltf_builder import GltfBuilder, png_bytes  # noqa: E402
import shapes  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
OUT = os.path.join(ROOT, "tests", "data", "pbr")
TEXTURES = os.path.join(OUT, "textures")
GENERATOR = "obscura generate_pbr_samples.py"


def write_png(name, size, pixel):
    with open(os.path.join(TEXTURES, name), "wb") as f:
        f.write(png_bytes(size, size, pixel))
    return "textures/" + name


def logo(x, y, size=64):
    """A picture with structure at several scales: quadrants of colour, a ring and a bar, so that
    a texture lost in lighting is plain to see (and to a structure comparison)."""
    u, v = (x + 0.5) / size, (y + 0.5) / size
    quadrant = [(220, 40, 40), (40, 160, 60), (40, 70, 200), (230, 200, 40)][(u >= 0.5) + 2 * (v >= 0.5)]
    r = math.hypot(u - 0.5, v - 0.5)
    if 0.28 < r < 0.36 or (abs(v - 0.5) < 0.05 and 0.15 < u < 0.85):
        return (250, 250, 250, 255)
    return quadrant + (255,)


def camera_on(b, eye, target, yfov=0.7):
    b.perspective_camera(eye, target, yfov=yfov, znear=0.1, zfar=100.0)


def box_textured_lit():
    b = GltfBuilder(GENERATOR)
    tex = b.texture(b.image_uri(write_png("logo.png", 64, logo)))
    m = b.material("Texture", base_texture=tex)
    del b.doc["materials"][m]["pbrMetallicRoughness"]["metallicFactor"]  # glTF's default, 1
    del b.doc["materials"][m]["pbrMetallicRoughness"]["roughnessFactor"]  # glTF's default, 1
    del b.doc["materials"][m]["pbrMetallicRoughness"]["baseColorFactor"]
    b.node("Box", b.mesh("Box", shapes.box(1.0), m), rotation=[0.087, 0.17, 0.0, 0.9816])  # the front face nearly faces the camera, as in the sample
    camera_on(b, (0.0, 0.6, 2.6), (0, 0, 0))
    return b


def metal_rough_spheres():
    b = GltfBuilder(GENERATOR)
    sphere = shapes.sphere(0.42, 48, 24)
    for j in range(5):
        for i in range(5):
            m = b.material("metal %.2f rough %.2f" % (i / 4, j / 4), base_color=(0.95, 0.72, 0.45, 1), metallic=i / 4,
                           roughness=j / 4)
            b.node("sphere %d %d" % (i, j), b.mesh("sphere %d %d" % (i, j), sphere, m),
                   translation=[(i - 2) * 1.0, (2 - j) * 1.0, 0])
    b.light("directional", intensity=2.0, rotation=[-0.28, 0.2, 0.0, 0.94])
    camera_on(b, (0.0, 0.0, 7.2), (0, 0, 0), yfov=0.75)
    return b


def all_textures():
    b = GltfBuilder(GENERATOR)
    size = 128

    def cells(x, y):
        return ((x * 8) // size + (y * 8) // size) % 2

    base = write_png("base.png", size, lambda x, y: (200, 120, 60, 255) if cells(x, y) else (70, 110, 170, 255))
    # B = metal, G = rough: the cells alternate polished metal and rough dielectric.
    mr = write_png("metallic_roughness.png", size, lambda x, y: (0, 50, 255, 255) if cells(x, y) else (0, 230, 0, 255))

    def normal(x, y):  # a bump in each cell, tangent space
        cell = size // 8
        u, v = (x % cell + 0.5) / cell - 0.5, (y % cell + 0.5) / cell - 0.5
        nx, ny = -u * 1.2, -v * 1.2
        nz = math.sqrt(max(1 - nx * nx - ny * ny, 0.05))
        return (int(127.5 + 127.5 * nx), int(127.5 + 127.5 * ny), int(127.5 + 127.5 * nz), 255)

    nrm = write_png("normal.png", size, normal)
    occ = write_png("occlusion.png", size, lambda x, y: (60, 60, 60, 255) if (x % (size // 8)) < 3 or (y % (size // 8)) < 3
                    else (255, 255, 255, 255))
    emi = write_png("emissive.png", size, lambda x, y: (255, 200, 80, 255) if math.hypot(
        (x % 32) - 15.5, (y % 32) - 15.5) < 3 else (0, 0, 0, 255))
    m = b.material("helmet-like", base_texture=b.texture(b.image_uri(base)), metallic=1.0, roughness=1.0,
                   emissive=(1.0, 1.0, 1.0), extensions={"KHR_materials_emissive_strength": {"emissiveStrength": 2.0}})
    mat = b.doc["materials"][m]
    mat["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {"index": b.texture(b.image_uri(mr))}
    mat["normalTexture"] = {"index": b.texture(b.image_uri(nrm)), "scale": 1.0}
    mat["occlusionTexture"] = {"index": b.texture(b.image_uri(occ)), "strength": 1.0}
    mat["emissiveTexture"] = {"index": b.texture(b.image_uri(emi))}
    b.node("sphere", b.mesh("sphere", shapes.sphere(1.0, 96, 48), m), rotation=[0.0, 0.38, 0.0, 0.925])
    b.light("directional", intensity=3.0, rotation=[-0.3, 0.3, 0.0, 0.905])
    camera_on(b, (0.0, 0.4, 3.2), (0, 0, 0))
    return b


def alpha_modes():
    b = GltfBuilder(GENERATOR)
    size = 64
    # Alpha rises left to right: 0 at the left edge, 1 at the right.
    ramp = b.texture(b.image_uri(write_png("alpha_ramp.png", size, lambda x, y: (240, 240, 240, int(255 * x / (size - 1))))))
    back = b.material("backdrop", base_color=(0.15, 0.3, 0.75, 1), metallic=0.0, roughness=0.8)
    b.node("backdrop", b.mesh("backdrop", shapes.box(1.0), back), translation=[0, 0, -0.9], scale=[4.2, 2.4, 0.1])
    quad = shapes.plane(1.0, 1)  # in xz; stood up below
    stand = [0.7071068, 0, 0, 0.7071068]
    for i, (mode, cutoff) in enumerate([("OPAQUE", None), ("MASK", 0.5), ("MASK", 0.25), ("BLEND", None)]):
        m = b.material("%s %s" % (mode, cutoff or ""), base_texture=ramp, metallic=0.0, roughness=0.6,
                       alpha_mode=mode, alpha_cutoff=cutoff, double_sided=True)
        b.node(mode, b.mesh(mode + str(i), quad, m), translation=[(i - 1.5) * 1.05, 0, 0], rotation=stand)
    camera_on(b, (0.0, 0.0, 4.6), (0, 0, 0))
    return b


def punctual_lights():
    b = GltfBuilder(GENERATOR)
    floor = b.material("floor", base_color=(0.8, 0.8, 0.8, 1), metallic=0.0, roughness=0.7)
    b.node("floor", b.mesh("floor", shapes.plane(6.0, 24), floor))
    ball = b.material("ball", base_color=(0.9, 0.9, 0.9, 1), metallic=0.0, roughness=0.4)
    b.node("ball", b.mesh("ball", shapes.sphere(0.5, 48, 24), ball), translation=[0, 0.5, 0])
    b.light("point", color=(1.0, 0.4, 0.3), intensity=6.0, translation=[-1.6, 1.0, 0.8])  # candela
    b.light("spot", color=(0.3, 0.6, 1.0), intensity=25.0, translation=[1.5, 2.5, 0.5],
            rotation=[-0.6, 0.25, 0.2, 0.73], spot={"innerConeAngle": 0.25, "outerConeAngle": 0.45})
    b.light("directional", intensity=0.6, rotation=[-0.38, 0.0, 0.0, 0.925])  # lux
    camera_on(b, (0.0, 3.2, 5.0), (0, 0.3, 0))
    return b


def main():
    os.makedirs(TEXTURES, exist_ok=True)
    for name, make in [("box_textured_lit", box_textured_lit), ("metal_rough_spheres", metal_rough_spheres),
                       ("all_textures", all_textures), ("alpha_modes", alpha_modes), ("punctual_lights", punctual_lights)]:
        make().save(os.path.join(OUT, name + ".gltf"))
    print("generate_pbr_samples: 5 files in tests/data/pbr")


if __name__ == "__main__":
    main()
