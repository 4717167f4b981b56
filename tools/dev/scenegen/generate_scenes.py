#!/usr/bin/env python3
"""Writes every scene in scenes/ (and its textures). Run from anywhere:
    python3 tools/dev/scenegen/generate_scenes.py
The output is deterministic; commit the regenerated files."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from gltf_builder import GltfBuilder, png_bytes, quat_axis_angle  # noqa: E402
import shapes  # noqa: E402
from scene_env_mirror import scene_env_mirror  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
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


def room_faces():
    """Six 128x128 cube faces of a coloured room, so reflections show their orientation:
    +X red, -X cyan, +Y pale sky, -Y dark checker floor, +Z green, -Z blue, grid lines every 16."""
    colors = {"px": (200, 50, 40), "nx": (40, 190, 200), "py": (200, 220, 250), "ny": (60, 50, 40),
              "pz": (50, 170, 60), "nz": (40, 70, 200)}
    names = []
    for face, c in colors.items():
        def pixel(x, y, c=c, face=face):
            if x % 16 == 0 or y % 16 == 0:
                return (250, 250, 250, 255)
            if face == "ny" and ((x // 16) + (y // 16)) % 2:
                return (120, 110, 100, 255)
            # a marker in the face's top-left quarter shows which way is up
            if 16 < x < 48 and 16 < y < 48:
                return (20, 20, 20, 255)
            return c + (255,)
        name = "room_%s.png" % face
        with open(os.path.join(TEXTURES, name), "wb") as out:
            out.write(png_bytes(128, 128, pixel))
        names.append("textures/" + name)
    return names


def texgen(mode_s=None, mode_t=None, mode_r=None, mode_q=None, **fields):
    ext = dict(fields)
    for name, mode in (("s", mode_s), ("t", mode_t), ("r", mode_r), ("q", mode_q)):
        if mode is not None:
            ext[name] = mode if isinstance(mode, dict) else {"mode": mode}
    return {"OBSCURA_texgen": ext}


def contour_torus():
    """Contouring (Haeberli-Segal): object-linear s = distance from the plane y = 0, in stripes."""
    b = GltfBuilder()
    b.environment({"source": {"procedural": "sky"}, "stripes": {"size": 256, "width": 0.25}})
    ext = texgen({"mode": "OBJECT_LINEAR", "plane": [0, 6, 0, 0]}, {"mode": "OBJECT_LINEAR", "plane": [0, 0, 0, 0.5]},
                 generated="stripes", combine="MODULATE")
    m = b.material("contoured", (0.9, 0.75, 0.5, 1), roughness=0.4, extensions=ext)
    b.node("torus", b.mesh("torus", shapes.torus(1.0, 0.4, 128, 64), m), rotation=quat_axis_angle((1, 0, 0), 0.5))
    b.node("teapot", b.mesh("teapot", shapes.teapot_body(), m), translation=(0, 0.0, 0), scale=(0.45, 0.45, 0.45))
    b.light("directional", (1, 1, 1), 2.0, rotation=quat_axis_angle((1, -0.6, 0), 0.8))
    b.perspective_camera((0, 1.8, 3.6), (0, 0, 0), yfov=0.75)
    b.save(os.path.join(SCENES, "texgen_object_linear_contours.gltf"))


def eye_linear_projection():
    """Eye-linear texgen with world-fixed planes: the brick texture stays put in the world while the
    objects move through it (planes given as if glTexGen ran with the camera's view matrix loaded)."""
    b = GltfBuilder()
    brick = b.texture(b.image_uri("textures/brick.png"), b.sampler())
    ext = texgen({"mode": "EYE_LINEAR", "plane": [0.5, 0, 0, 0.5]}, {"mode": "EYE_LINEAR", "plane": [0, -0.5, 0, 0.5]},
                 eyePlaneSpace="world", texture={"index": brick})
    m = b.material("projected brick", (1, 1, 1, 1), roughness=0.6, extensions=ext)
    b.node("teapot", b.mesh("teapot", shapes.teapot_body(), m), translation=(-0.9, 0.75, 0))
    b.node("sphere", b.mesh("sphere", shapes.sphere(0.6), m), translation=(1.0, 0.6, 0.2))
    b.node("floor", b.mesh("floor", shapes.plane(5, 1), m))
    b.light("directional", (1, 1, 1), 2.0, rotation=quat_axis_angle((1, -0.5, 0), 0.9))
    b.perspective_camera((0.3, 2.2, 4.2), (0, 0.5, 0), yfov=0.7, aspect=16 / 9)
    b.save(os.path.join(SCENES, "texgen_eye_linear_world.gltf"))


def sphere_map_teapot():
    """SPHERE_MAP chrome: the generated sphere map of the analytic sky on a teapot-like body."""
    b = GltfBuilder()
    b.environment({"source": {"procedural": "sky"}, "sphereMap": {"size": 512}, "samples": 2})
    ext = texgen("SPHERE_MAP", "SPHERE_MAP", generated="sphereMap", combine="REPLACE")
    chrome = b.material("chrome", (1, 1, 1, 1), metallic=1.0, roughness=0.1, extensions=ext)
    b.node("teapot", b.mesh("teapot", shapes.teapot_body(), chrome))
    b.perspective_camera((0, 0.9, 3.0), (0, 0.05, 0), yfov=0.7)
    b.save(os.path.join(SCENES, "texgen_sphere_map_chrome.gltf"))


def cube_map_sphere():
    """REFLECTION_MAP (s,t,r) into a cube texture from six images: a mirror ball in a coloured room."""
    b = GltfBuilder()
    faces = [b.image_uri(uri) for uri in room_faces()]
    ext = texgen("REFLECTION_MAP", "REFLECTION_MAP", "REFLECTION_MAP", cubeTexture={"faces": faces}, combine="REPLACE")
    mirror = b.material("mirror", (1, 1, 1, 1), metallic=1.0, roughness=0.05, extensions=ext)
    ext_n = texgen("NORMAL_MAP", "NORMAL_MAP", "NORMAL_MAP", cubeTexture={"faces": faces}, combine="REPLACE")
    normals = b.material("normal-mapped", (1, 1, 1, 1), extensions=ext_n)
    b.node("mirror ball", b.mesh("sphere", shapes.sphere(0.8), mirror), translation=(-0.9, 0, 0))
    b.node("normal ball", b.mesh("sphere", shapes.sphere(0.8), normals), translation=(0.9, 0, 0))
    b.perspective_camera((0, 0.4, 3.6), (0, 0, 0), yfov=0.7, aspect=16 / 9)
    b.save(os.path.join(SCENES, "texgen_cube_reflection_normal.gltf"))


def projective_texture():
    """Projective texturing: s,t,r,q = the object position (object-linear identity planes), then the
    texture matrix = bias * projector projection * projector view; the divide by q does the rest."""
    b = GltfBuilder()
    slide = b.texture(b.image_uri("textures/projector.png"), b.sampler(9729, 9729, 33071, 33071))
    # Projector at (2, 3, 2) looking at the origin, 40-degree frustum: matrix computed here (column-major).
    eye, target = (2.0, 3.0, 2.0), (0.0, 0.3, 0.0)
    f = [t - e for t, e in zip(target, eye)]
    fl = math.sqrt(sum(c * c for c in f)); f = [c / fl for c in f]
    up = (0, 1, 0)
    sx = [f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]]
    sl = math.sqrt(sum(c * c for c in sx)); sx = [c / sl for c in sx]
    ux = [sx[1] * f[2] - sx[2] * f[1], sx[2] * f[0] - sx[0] * f[2], sx[0] * f[1] - sx[1] * f[0]]
    view = [[sx[0], ux[0], -f[0], 0], [sx[1], ux[1], -f[1], 0], [sx[2], ux[2], -f[2], 0],
            [-sum(a * b_ for a, b_ in zip(sx, eye)), -sum(a * b_ for a, b_ in zip(ux, eye)), sum(a * b_ for a, b_ in zip(f, eye)), 1]]
    fov = math.radians(40); cot = 1 / math.tan(fov / 2); n, fr = 0.5, 20.0
    proj = [[cot, 0, 0, 0], [0, cot, 0, 0], [0, 0, (fr + n) / (n - fr), -1], [0, 0, 2 * fr * n / (n - fr), 0]]
    bias = [[0.5, 0, 0, 0], [0, -0.5, 0, 0], [0, 0, 0.5, 0], [0.5, 0.5, 0.5, 1]]  # t flipped: image row 0 at the top
    def mul(a, bm):  # column-major 4x4: (a*b)[c][r] = sum_k a[k][r] * b[c][k]
        return [[sum(a[k][r] * bm[c][k] for k in range(4)) for r in range(4)] for c in range(4)]
    tm = mul(bias, mul(proj, view))
    ext = texgen({"mode": "OBJECT_LINEAR", "plane": [1, 0, 0, 0]}, {"mode": "OBJECT_LINEAR", "plane": [0, 1, 0, 0]},
                 {"mode": "OBJECT_LINEAR", "plane": [0, 0, 1, 0]}, {"mode": "OBJECT_LINEAR", "plane": [0, 0, 0, 1]},
                 textureMatrix=[v for col in tm for v in col], texture={"index": slide}, combine="MODULATE")
    m = b.material("projected", (0.9, 0.9, 0.9, 1), roughness=0.7, extensions=ext)
    b.node("floor", b.mesh("floor", shapes.plane(6, 8), m))
    b.node("box", b.mesh("box", shapes.box(1.0), m), translation=(0, 0.5, 0))
    b.node("sphere", b.mesh("sphere", shapes.sphere(0.45), m), translation=(-1.2, 0.45, 0.6))
    b.light("directional", (1, 1, 1), 2.0, rotation=quat_axis_angle((1, 0.3, 0), -0.9))
    b.perspective_camera((-2.5, 3.2, 4.0), (0, 0.3, 0), yfov=0.7)
    b.save(os.path.join(SCENES, "texgen_projective.gltf"))


def texture_environment_modes():
    """GL texture environment: MODULATE, REPLACE, DECAL, ADD of the same texture over a lit red material."""
    b = GltfBuilder()
    grid = b.texture(b.image_uri("textures/uvgrid.png"), b.sampler())
    for i, mode in enumerate(["MODULATE", "REPLACE", "DECAL", "ADD"]):
        ext = texgen({"mode": "OBJECT_LINEAR", "plane": [0.5, 0, 0, 0.5]}, {"mode": "OBJECT_LINEAR", "plane": [0, -0.5, 0, 0.5]},
                     texture={"index": grid}, combine=mode)
        m = b.material(mode.lower(), (0.8, 0.2, 0.15, 1), roughness=0.4, extensions=ext)
        b.node(mode.lower(), b.mesh("sphere " + mode, shapes.sphere(0.8, 48, 24), m),
               translation=(-0.9 + 1.8 * (i % 2), 0.9 - 1.8 * (i // 2), 0))
    b.light("directional", (1, 1, 1), 2.2, rotation=quat_axis_angle((1, -1, 0), 0.7))
    b.perspective_camera((0, 0.3, 6.5), (0, 0, 0), yfov=0.65)
    b.save(os.path.join(SCENES, "texgen_texture_environment.gltf"))


def height_textures():
    """Grey height maps (linear data): raised round studs, and a sinusoidal ripple."""
    def studs(x, y):
        cx, cy = (x % 32) - 15.5, (y % 32) - 15.5
        r = math.hypot(cx, cy) / 12.0
        h = math.sqrt(max(0.0, 1 - r * r))  # hemispherical stud, raised
        v = int(round(255 * h))
        return (v, v, v, 255)
    def ripple(x, y):
        v = int(round(127.5 + 127.5 * math.sin(2 * math.pi * x / 64) * math.sin(2 * math.pi * y / 64)))
        return (v, v, v, 255)
    for name, f in [("height_studs.png", studs), ("height_ripple.png", ripple)]:
        with open(os.path.join(TEXTURES, name), "wb") as out:
            out.write(png_bytes(256, 256, f))


def bump_mapping():
    """Blinn bump mapping: studs raised out of a plane and a sphere, lit from the upper left at a
    low angle so that raised bumps are bright on the light's side and shadowed on the other."""
    b = GltfBuilder()
    studs = b.texture(b.image_uri("textures/height_studs.png"), b.sampler())
    bumped = b.material("studded", (0.75, 0.7, 0.65, 1), roughness=0.45,
                        extensions={"OBSCURA_bump": {"heightTexture": {"index": studs}, "scale": 0.02}})
    b.node("plate", b.mesh("plate", shapes.plane(2.4, 1, uv_scale=2), bumped), translation=(-1.3, 0, 0),
           rotation=quat_axis_angle((1, 0, 0), 1.2))
    b.node("ball", b.mesh("ball", shapes.sphere(0.9, 96, 48), bumped), translation=(1.2, 0, 0))
    b.light("directional", (1, 1, 1), 2.5, rotation=quat_axis_angle((-0.3, -1, 0.0), 1.1))
    b.perspective_camera((0, 0.6, 4.2), (0, 0, 0), yfov=0.75, aspect=16 / 9)
    b.save(os.path.join(SCENES, "effect_bump_mapping.gltf"))


def texture_shading():
    """Texture shading (s = N.L, t = V.R looked up in a Phong table): a coarse sphere per vertex
    (Gouraud-interpolated texture coordinates, as in the original) beside the same per pixel."""
    b = GltfBuilder()
    coarse = shapes.sphere(0.9, 16, 8)
    for i, evaluate in enumerate(["vertex", "fragment"]):
        ext = {"OBSCURA_texture_shading": {"model": "phong", "evaluate": evaluate, "lutSize": 256,
                                           "ambient": [0.08, 0.06, 0.06], "diffuse": [0.75, 0.3, 0.25],
                                           "specular": [0.9, 0.9, 0.9], "shininess": 40}}
        m = b.material("texture shading " + evaluate, extensions=ext)
        b.node(evaluate, b.mesh("coarse sphere " + evaluate, coarse, m), translation=(-1.0 + 2.0 * i, 0, 0))
    b.light("point", (1, 1, 1), 30.0, translation=(1.5, 2.5, 3.0))
    b.perspective_camera((0, 0, 4.5), (0, 0, 0), yfov=0.6, aspect=16 / 9)
    b.save(os.path.join(SCENES, "effect_texture_shading.gltf"))


def gouraud_lighting():
    """Both of the seed's Gouraud techniques side by side: texture shading evaluated per vertex
    (left) and plain glTF materials that --lighting gl lights per vertex as OpenGL 2.1 does
    (middle: plastic; right: textured, the texture modulating after lighting), over a coarse
    floor near the point light. With the default --lighting fragment the plain ones are lit per
    pixel instead, and only the left sphere stays Gouraud."""
    b = GltfBuilder()
    checker = b.texture(b.image_uri("textures/checker.png"), b.sampler())
    coarse = shapes.sphere(0.7, 16, 8)
    shaded = b.material("texture shading per vertex", extensions={"OBSCURA_texture_shading": {
        "model": "phong", "evaluate": "vertex", "lutSize": 256, "ambient": [0.08, 0.06, 0.06],
        "diffuse": [0.75, 0.3, 0.25], "specular": [0.9, 0.9, 0.9], "shininess": 40}})
    plastic = b.material("plastic", (0.75, 0.3, 0.25, 1), metallic=0.2, roughness=0.45)
    textured = b.material("textured", (1, 1, 1, 1), roughness=0.5, base_texture=checker)
    floor = b.material("floor", (0.45, 0.45, 0.5, 1), roughness=0.8)
    b.node("texture-shaded", b.mesh("coarse sphere shaded", coarse, shaded), translation=(-1.6, 0, 0))
    b.node("plastic", b.mesh("coarse sphere plastic", coarse, plastic), translation=(0, 0, 0))
    b.node("textured", b.mesh("coarse sphere textured", coarse, textured), translation=(1.6, 0, 0))
    b.node("floor", b.mesh("coarse floor", shapes.plane(6, 6, y=-0.7, uv_scale=2), floor))
    b.light("point", (1, 1, 1), 10.0, translation=(1.2, 2.2, 2.8))
    b.perspective_camera((0, 1.7, 7.0), (0, -0.25, 0), yfov=0.65)
    b.save(os.path.join(SCENES, "effect_gouraud_lighting.gltf"))


def skin_shading():
    """Seeliger skin, C = s / (s + t) with s = N.L, t = N.V, beside a Lambertian sphere."""
    b = GltfBuilder()
    seeliger = b.material("seeliger skin", extensions={"OBSCURA_texture_shading": {
        "model": "seeliger", "evaluate": "fragment", "ambient": [0.05, 0.03, 0.03], "diffuse": [0.9, 0.6, 0.5]}})
    lambert = b.material("lambertian", (0.9, 0.6, 0.5, 1), roughness=1.0)
    body = shapes.teapot_body()
    b.node("seeliger", b.mesh("body seeliger", body, seeliger), translation=(-1.05, 0, 0))
    b.node("lambert", b.mesh("body lambert", body, lambert), translation=(1.05, 0, 0))
    b.light("directional", (1, 1, 1), 1.0, rotation=quat_axis_angle((-0.2, 1, 0), 0.9))
    b.perspective_camera((0, 0.5, 4.6), (0, 0, 0), yfov=0.6, aspect=16 / 9)
    b.save(os.path.join(SCENES, "effect_skin_seeliger.gltf"))


def phong_map():
    """Phong map: the highlight of the light pre-rendered into a sphere map (compute), looked up
    with sphere-map texgen per vertex and added to the diffuse colour: the highlight is
    interpolated through face interiors, not limited to vertices."""
    b = GltfBuilder()
    b.environment({"source": {"procedural": "sky"}, "phongMap": {"size": 256, "shininess": 60, "specular": [1, 1, 1]}})
    ext = texgen("SPHERE_MAP", "SPHERE_MAP", generated="phongMap", combine="ADD")
    m = b.material("phong-mapped", (0.2, 0.35, 0.8, 1), roughness=1.0, extensions=ext)
    b.node("teapot", b.mesh("teapot", shapes.teapot_body(), m), translation=(-1.05, 0, 0))
    b.node("coarse ball", b.mesh("coarse ball", shapes.sphere(0.8, 12, 6), m), translation=(1.05, 0, 0))
    b.light("directional", (1, 1, 1), 1.2, rotation=quat_axis_angle((1, -1, 0), 0.5))
    b.perspective_camera((0, 0.4, 4.6), (0, 0, 0), yfov=0.6, aspect=16 / 9)
    b.save(os.path.join(SCENES, "effect_phong_map.gltf"))


def environment_maps():
    """Sphere-map and cube-map reflection of the same analytic sky on the same object, side by
    side: the sphere map's distortion and sampling loss near its rim show on the left one's edges."""
    b = GltfBuilder()
    b.environment({"source": {"procedural": "sky"}, "sphereMap": {"size": 512}, "cubeMap": {"size": 256},
                   "samples": 2, "format": "rgba16f"})
    sphere_ext = texgen("SPHERE_MAP", "SPHERE_MAP", generated="sphereMap", combine="REPLACE")
    cube_ext = texgen("REFLECTION_MAP", "REFLECTION_MAP", "REFLECTION_MAP", generated="cubeMap", combine="REPLACE")
    sm = b.material("sphere-mapped", extensions=sphere_ext)
    cm = b.material("cube-mapped", extensions=cube_ext)
    body = shapes.teapot_body()
    b.node("sphere-mapped teapot", b.mesh("teapot sphere map", body, sm), translation=(-1.05, 0, 0))
    b.node("cube-mapped teapot", b.mesh("teapot cube map", body, cm), translation=(1.05, 0, 0))
    b.perspective_camera((0, 0.7, 4.6), (0, 0, 0), yfov=0.6, aspect=16 / 9)
    b.save(os.path.join(SCENES, "effect_environment_maps.gltf"))


def sphere_cube_rim():
    """Two mirror balls in the coloured room: the left reflects a sphere map built from the six
    room faces, the right the cube of the same faces. Towards the left ball's silhouette the
    sphere map's rim (the directions behind the ball, squeezed into a thin ring) smears the grid
    lines; the cube map keeps them sharp to the edge."""
    b = GltfBuilder()
    faces = [b.image_uri(uri) for uri in room_faces()]
    b.environment({"source": {"cubeFaces": faces}, "sphereMap": {"size": 256}})
    sphere_ext = texgen("SPHERE_MAP", "SPHERE_MAP", generated="sphereMap", combine="REPLACE")
    cube_ext = texgen("REFLECTION_MAP", "REFLECTION_MAP", "REFLECTION_MAP", cubeTexture={"faces": faces}, combine="REPLACE")
    sm = b.material("sphere-mapped mirror", (1, 1, 1, 1), metallic=1.0, roughness=0.05, extensions=sphere_ext)
    cm = b.material("cube-mapped mirror", (1, 1, 1, 1), metallic=1.0, roughness=0.05, extensions=cube_ext)
    b.node("sphere-mapped ball", b.mesh("sphere sphere map", shapes.sphere(0.8), sm), translation=(-0.9, 0, 0))
    b.node("cube-mapped ball", b.mesh("sphere cube map", shapes.sphere(0.8), cm), translation=(0.9, 0, 0))
    b.perspective_camera((0, 0.4, 3.6), (0, 0, 0), yfov=0.7, aspect=16 / 9)
    b.save(os.path.join(SCENES, "effect_sphere_cube_rim.gltf"))


def plain_gltf():
    """A plain glTF scene (no OBSCURA_* extension): it must render as any glTF viewer renders it,
    and pay nothing for the effects it does not use."""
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
    b.perspective_camera((0.5, 4.0, 8.5), (0.1, 0.4, 0), yfov=0.65)
    b.save(os.path.join(SCENES, "gltf_plain.gltf"))


def showcase():
    """Every technique in one picture: sphere-mapped chrome, a bumpy cube-mapped mirror
    (bump + environment map), contour lines over a lit torus, texture shading, Seeliger skin and
    a Phong-mapped ball, on a textured floor under the analytic sky."""
    b = GltfBuilder()
    b.environment({"source": {"procedural": "sky"}, "sphereMap": {"size": 512}, "cubeMap": {"size": 256},
                   "phongMap": {"size": 256, "shininess": 80}, "stripes": {"size": 256, "width": 0.2}, "samples": 2})
    checker = b.texture(b.image_uri("textures/checker.png"), b.sampler())
    studs = b.texture(b.image_uri("textures/height_ripple.png"), b.sampler())
    ground = b.material("floor", (0.8, 0.8, 0.8, 1), roughness=0.9, base_texture=checker)
    chrome = b.material("sphere-mapped chrome", extensions=texgen("SPHERE_MAP", "SPHERE_MAP", generated="sphereMap",
                                                                   combine="REPLACE"))
    bumpy = b.material("bumpy cube-mapped mirror", extensions=dict(
        texgen("REFLECTION_MAP", "REFLECTION_MAP", "REFLECTION_MAP", generated="cubeMap", combine="REPLACE"),
        OBSCURA_bump={"heightTexture": {"index": studs}, "scale": 0.04}))
    contours = b.material("contoured gold", (1.0, 0.76, 0.33, 1), metallic=0.6, roughness=0.4, extensions=texgen(
        {"mode": "OBJECT_LINEAR", "plane": [0, 8, 0, 0]}, {"mode": "OBJECT_LINEAR", "plane": [0, 0, 0, 0.5]},
        generated="stripes"))
    shaded = b.material("texture-shaded", extensions={"OBSCURA_texture_shading": {
        "model": "phong", "evaluate": "fragment", "ambient": [0.05, 0.08, 0.05], "diffuse": [0.3, 0.7, 0.35],
        "specular": [0.8, 0.8, 0.8], "shininess": 50}})
    skin = b.material("seeliger skin", extensions={"OBSCURA_texture_shading": {
        "model": "seeliger", "evaluate": "fragment", "ambient": [0.05, 0.03, 0.03], "diffuse": [0.95, 0.62, 0.52]}})
    phong = b.material("phong-mapped", (0.15, 0.25, 0.7, 1), roughness=1.0,
                       extensions=texgen("SPHERE_MAP", "SPHERE_MAP", generated="phongMap", combine="ADD"))
    b.node("floor", b.mesh("floor", shapes.plane(24, 1, uv_scale=12), ground))
    b.node("chrome teapot", b.mesh("teapot", shapes.teapot_body(), chrome), translation=(-2.6, 0.75, 0.4))
    b.node("bumpy mirror", b.mesh("mirror ball", shapes.sphere(0.75, 96, 48), bumpy), translation=(2.6, 0.75, 0.4))
    b.node("contoured torus", b.mesh("torus", shapes.torus(0.7, 0.28), contours), translation=(0.0, 0.5, 0.9),
           rotation=quat_axis_angle((1, 0, 0), 0.35))
    b.node("texture-shaded ball", b.mesh("shaded ball", shapes.sphere(0.55), shaded), translation=(-1.5, 0.55, -1.9))
    b.node("skin", b.mesh("skin teapot", shapes.teapot_body(), skin), translation=(1.5, 0.6, -2.0),
           scale=(0.8, 0.8, 0.8))
    b.node("phong-mapped ball", b.mesh("phong ball", shapes.sphere(0.45, 24, 12), phong), translation=(0.0, 0.45, -3.2))
    b.light("directional", (1, 0.97, 0.9), 2.5, rotation=quat_axis_angle((1, -0.4, 0), 0.8))
    b.perspective_camera((0.0, 4.2, 9.0), (0.0, 0.3, -0.9), yfov=0.55, aspect=16 / 9)
    b.save(os.path.join(SCENES, "showcase.gltf"))


def main():
    os.makedirs(SCENES, exist_ok=True)
    write_textures()
    showcase()
    plain_gltf()
    contour_torus()
    eye_linear_projection()
    sphere_map_teapot()
    cube_map_sphere()
    projective_texture()
    texture_environment_modes()
    height_textures()
    bump_mapping()
    texture_shading()
    gouraud_lighting()
    skin_shading()
    phong_map()
    environment_maps()
    sphere_cube_rim()
    scene_env_mirror()


if __name__ == "__main__":
    main()
