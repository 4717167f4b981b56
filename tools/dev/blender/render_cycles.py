"""Blender (Debian 12's 3.4) side of tools/dev/blender/compare.sh: renders a glTF file with Cycles
on the CPU under Obscura's analytic sky, as an outside answer to the pbr lighting mode.
    blender -b --factory-startup --python render_cycles.py -- SCENE.gltf OUT.hdr WIDTH HEIGHT SAMPLES
What is set, and why (docs/lighting.md, "Checked against an outside renderer: Blender's Cycles"):
- the sky of docs/scene-format.md written into an equirectangular float image in Blender's own
  mapping (u = 0.5 - atan2(Y, X) / 2 pi, v = 0.5 + elevation / pi, Z up; the glTF importer maps
  glTF (x, y, z) to Blender (x, -z, y)), packed, not saved (a saved float image came back
  sRGB-encoded);
- every Principled BSDF with distribution 'GGX' (glTF's BRDF scatters once; Blender's default
  adds multiple scattering);
- one bounce, and objects that neither shadow nor reflect each other: Obscura's image-based
  light has no occlusion between objects;
- the 'Raw' view transform and a Radiance HDR output: linear values as rendered."""
import math
import sys

import numpy

numpy.bool = bool  # the packaged glTF importer still uses numpy.bool, removed in numpy 1.24
import bpy  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
scene_path, out_path, width, height, samples = args[0], args[1], int(args[2]), int(args[3]), int(args[4])
sun = numpy.array([float(v) for v in args[5].split(",")]) if len(args) > 5 else numpy.array([0.4, 0.6, -0.7])
sun = sun / numpy.linalg.norm(sun)

for o in list(bpy.data.objects):
    bpy.data.objects.remove(o, do_unlink=True)
bpy.ops.import_scene.gltf(filepath=scene_path)
scene = bpy.context.scene
cameras = [o for o in scene.objects if o.type == "CAMERA"]
if not cameras:
    sys.exit("render_cycles.py: the scene has no camera")
scene.camera = cameras[0]
cameras[0].data.sensor_fit = "VERTICAL"  # glTF's yfov is the vertical field of view

for mat in bpy.data.materials:
    if mat.node_tree:
        for node in mat.node_tree.nodes:
            if node.type == "BSDF_PRINCIPLED":
                node.distribution = "GGX"
for o in scene.objects:
    if o.type == "MESH":
        o.visible_diffuse = o.visible_glossy = o.visible_shadow = False


def sky(d):
    """The analytic sky (docs/scene-format.md) for unit glTF directions d, shape (..., 3)."""
    Z, H, G = numpy.array([0.10, 0.30, 0.80]), numpy.array([0.70, 0.80, 0.95]), numpy.array([0.30, 0.25, 0.20])
    y = d[..., 1:2]
    up = H + (Z - H) * numpy.sqrt(numpy.clip(y, 0, None))
    down = H + (G - H) * numpy.minimum(1.0, -8.0 * y)
    c = numpy.where(y >= 0, up, down)
    disc = (d @ sun)[..., None] >= math.cos(math.radians(2.0))
    return numpy.where(disc, numpy.array([10.0, 9.5, 8.0]), c)


W, H = 2048, 1024
# Blender image rows start at the bottom; 4 x 4 supersamples a pixel so the sun's edge is box-filtered.
acc = numpy.zeros((H, W, 3))
for a in range(4):
    for b in range(4):
        u = (numpy.arange(W) + (a + 0.5) / 4) / W
        v = (numpy.arange(H) + (b + 0.5) / 4) / H
        phi = (0.5 - u)[None, :] * 2 * math.pi
        el = (v - 0.5)[:, None] * math.pi
        X, Y, Zb = numpy.cos(el) * numpy.cos(phi), numpy.cos(el) * numpy.sin(phi), numpy.sin(el) * numpy.ones_like(phi)
        acc += sky(numpy.stack([X, Zb, -Y], axis=-1))
pixels = numpy.concatenate([acc / 16, numpy.ones((H, W, 1))], axis=-1).astype(numpy.float32)
image = bpy.data.images.new("obscura sky", W, H, float_buffer=True)
image.pixels.foreach_set(pixels.ravel())
image.pack()

world = bpy.data.worlds.new("obscura sky")
world.use_nodes = True
nodes = world.node_tree.nodes
env = nodes.new("ShaderNodeTexEnvironment")
env.image = image
env.interpolation = "Linear"
world.node_tree.links.new(env.outputs["Color"], nodes["Background"].inputs["Color"])
nodes["Background"].inputs["Strength"].default_value = 1.0
scene.world = world

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = samples
scene.cycles.use_denoising = False
scene.cycles.max_bounces = 1
scene.cycles.diffuse_bounces = scene.cycles.glossy_bounces = 1
scene.cycles.transmission_bounces = scene.cycles.transparent_max_bounces = 1
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.resolution_percentage = 100
scene.render.filter_size = 0.01  # one ray position per pixel sample spread as Obscura's pixel centres
scene.view_settings.view_transform = "Raw"
scene.view_settings.look = "None"
scene.render.image_settings.file_format = "HDR"
scene.render.filepath = out_path
bpy.ops.render.render(write_still=True)
