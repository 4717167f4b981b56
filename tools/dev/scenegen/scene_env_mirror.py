"""scenes/scene_env_mirror.gltf: the scene as its own environment. Three mirror balls
side by side among coloured objects: left, a sphere map; middle, a cube map (the environment's
node: the scene is rendered into the cube from its centre); right, the reflection ray traced
per pixel (the truth, with parallax). Run directly or from generate_scenes.py."""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from gltf_builder import GltfBuilder, quat_axis_angle  # noqa: E402
import shapes  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
SCENES = os.path.join(ROOT, "scenes")


def scene_env_mirror(path=os.path.join(SCENES, "scene_env_mirror.gltf")):
    b = GltfBuilder()
    def mat(name, color):
        return b.material(name, tuple(color) + (1,), metallic=0.0, roughness=0.8)
    sphere_map = b.material("sphere-mapped mirror", metallic=1.0, roughness=0.05, extensions={"OBSCURA_texgen": {
        "s": {"mode": "SPHERE_MAP"}, "t": {"mode": "SPHERE_MAP"}, "generated": "sphereMap", "combine": "REPLACE"}})
    cube_map = b.material("cube-mapped mirror", metallic=1.0, roughness=0.05, extensions={"OBSCURA_texgen": {
        "s": {"mode": "REFLECTION_MAP"}, "t": {"mode": "REFLECTION_MAP"}, "r": {"mode": "REFLECTION_MAP"},
        "generated": "cubeMap", "combine": "REPLACE"}})
    traced = b.material("ray-traced mirror", metallic=1.0, roughness=0.05, extensions={"OBSCURA_texgen": {
        "generated": "rayTraced", "combine": "REPLACE"}})
    b.node("floor", b.mesh("floor", shapes.plane(14, 1), mat("floor", (0.55, 0.55, 0.5))))
    ball = shapes.sphere(0.55, 64, 32)
    b.node("sphere-mapped ball", b.mesh("mirror ball sphere map", ball, sphere_map), translation=(-1.3, 0.6, 0))
    middle = b.node("cube-mapped ball", b.mesh("mirror ball cube map", ball, cube_map), translation=(0, 0.6, 0))
    b.node("ray-traced ball", b.mesh("mirror ball ray traced", ball, traced), translation=(1.3, 0.6, 0))
    # Coloured neighbours, some close in front of the balls (where parallax matters), some far.
    b.node("red box", b.mesh("red box", shapes.box(0.5), mat("red", (0.9, 0.1, 0.08))), translation=(-0.65, 0.25, 1.0),
           rotation=quat_axis_angle((0, 1, 0), 0.5))
    b.node("green torus", b.mesh("green torus", shapes.torus(0.26, 0.09), mat("green", (0.1, 0.8, 0.15))),
           translation=(0.65, 0.38, 0.95), rotation=quat_axis_angle((1, 0, 0), 0.9))
    b.node("blue pillar", b.mesh("blue pillar", shapes.box(1.0), mat("blue", (0.1, 0.2, 0.9))),
           translation=(0.0, 0.9, -1.6), scale=(0.6, 1.8, 0.6))
    b.node("yellow ball", b.mesh("yellow ball", shapes.sphere(0.45), mat("yellow", (0.95, 0.8, 0.1))),
           translation=(-2.6, 0.45, 0.6))
    b.node("magenta box", b.mesh("magenta box", shapes.box(0.7), mat("magenta", (0.8, 0.1, 0.7))),
           translation=(2.6, 0.35, 0.7), rotation=quat_axis_angle((0, 1, 0), -0.4))
    b.node("white pillar", b.mesh("white pillar", shapes.box(1.0), mat("white", (0.9, 0.9, 0.9))),
           translation=(0.0, 1.2, 6.5), scale=(3.0, 2.4, 0.3))
    b.light("directional", intensity=2.5, rotation=quat_axis_angle((0.6, 1.0, 0.0), -0.9))
    b.environment({"source": {"scene": {"node": middle}}, "sphereMap": {"size": 512}, "cubeMap": {"size": 256},
                   "samples": 2})
    b.perspective_camera((0, 2.3, 5.2), (0, 0.45, 0), yfov=0.42, aspect=16 / 9)
    b.save(path)


if __name__ == "__main__":
    scene_env_mirror()
