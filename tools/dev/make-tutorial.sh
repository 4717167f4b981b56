#!/usr/bin/env bash
# The pictures of docs/tutorial.md, made by the commands the tutorial shows (run from the
# repository root after a build): each preset of obscura-scene applied to a sample, rendered
# by obscura-render. The scenes go to a scratch folder, the pictures to docs/tutorial/ (or to the
# folder given, where tests/presets compares them with the committed ones).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
pictures="$(realpath -m "${1:-$root/docs/tutorial}")"
cd "$root"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/tutorial" "$pictures"
cd "$work"
ln -s "${OBSCURA_BUILD_DIR:-$root/build}" build
ln -s "$root/tests" tests
ln -s "$root/scenes" scenes
set -x
# The commands of docs/tutorial.md, in its order.
build/bin/obscura-render tests/data/pbr/all_textures.gltf -o tutorial/sample.png --width 400
build/bin/obscura-scene apply tests/data/pbr/all_textures.gltf -o tutorial/chrome.gltf --preset chrome-sphere
build/bin/obscura-render tutorial/chrome.gltf -o tutorial/chrome.png --width 400 --background 0.05,0.05,0.05,1
build/bin/obscura-scene apply tests/data/compressed/gt_draco_edgebreaker.glb -o tutorial/chrome_cube.glb --preset chrome-cube --mesh sphere --mesh torus
build/bin/obscura-render tutorial/chrome_cube.glb -o tutorial/chrome_cube.png --width 400
build/bin/obscura-scene apply tests/data/pbr/all_textures.gltf -o tutorial/contours.gltf --preset contours --plane 0,1,0,0 --spacing 0.1 --line-width 0.25
build/bin/obscura-render tutorial/contours.gltf -o tutorial/contours.png --width 400
build/bin/obscura-scene apply tests/data/pbr/all_textures.gltf -o tutorial/shading.gltf --preset texture-shading --diffuse 0.8,0.8,0.8 --specular 0.9,0.9,0.9 --shininess 40
build/bin/obscura-render tutorial/shading.gltf -o tutorial/shading.png --width 400
build/bin/obscura-scene apply tests/data/pbr/all_textures.gltf -o tutorial/skin.gltf --preset skin
build/bin/obscura-render tutorial/skin.gltf -o tutorial/skin.png --width 400
build/bin/obscura-scene apply tests/data/pbr/all_textures.gltf -o tutorial/phong_map.gltf --preset phong-map --shininess 40
build/bin/obscura-render tutorial/phong_map.gltf -o tutorial/phong_map.png --width 400
build/bin/obscura-scene apply tests/data/pbr/all_textures.gltf -o tutorial/bump.gltf --preset bump --height scenes/textures/height_studs.png
build/bin/obscura-render tutorial/bump.gltf -o tutorial/bump.png --width 400
build/bin/obscura-scene apply tests/data/pbr/all_textures.gltf -o tutorial/projective.gltf --preset projective --projector-position 1,2,3 --projector-fov 35
build/bin/obscura-render tutorial/projective.gltf -o tutorial/projective.png --width 400
set +x
rm -f "$pictures"/*.png
cp tutorial/*.png "$pictures/"
echo "pictures in $pictures"
