#!/usr/bin/env bash
# Obscura's pbr mode against Blender's Cycles (a path tracer, on the CPU), as Khronos' glTF Render
# Fidelity project compares real-time viewers with path tracers: the same glTF file, camera and
# environment (Obscura's analytic sky), environment light only (the file's lights are removed:
# the glTF importer converts KHR_lights_punctual's units by its own rule). Not part of CI (Blender
# is 167 Debian packages); docs/lighting.md gives its results.
#   bash tools/dev/blender/compare.sh [SCENE.gltf ...]     default: the pbr samples of tests/data/pbr
# Needs: apt-get install --no-install-recommends blender python3-numpy (the importer and the sky use numpy);
# the built obscura-render.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
here="$root/tools/dev/blender"
bin="${OBSCURA_BIN_DIR:-$root/build/bin}"
width="${WIDTH:-256}" height="${HEIGHT:-256}" samples="${SAMPLES:-512}"
command -v blender >/dev/null || { echo "compare.sh: blender is not installed (apt-get install blender)" >&2; exit 2; }
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$root/build/xdg-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"
out="${OUT:-$root/build/blender-compare}"
mkdir -p "$out"
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=("$root/tests/data/pbr/metal_rough_spheres.gltf" "$root/tests/data/pbr/box_textured_lit.gltf"
                                   "$root/tests/data/pbr/all_textures.gltf")
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .gltf)"
  # The same file without its lights, beside the original so its relative URIs resolve.
  copy="$(dirname "$scene")/.blender-compare-$name.gltf"
  python3 - "$scene" "$copy" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
doc.get("extensions", {}).pop("KHR_lights_punctual", None)
for n in doc.get("nodes", []):
    n.get("extensions", {}).pop("KHR_lights_punctual", None)
doc["extensionsUsed"] = [e for e in doc.get("extensionsUsed", []) if e != "KHR_lights_punctual"]
json.dump(doc, open(sys.argv[2], "w"))
PY
  trap 'rm -f "$copy"' EXIT
  for bg in "" "0,0,0,1" "1,1,1,1"; do
    suffix="${bg:+.bg${bg%%,*}}"
    "$bin/obscura-render" "$copy" -o "$out/$name.obscura$suffix.png" --float-output "$out/$name.obscura$suffix.hdr" \
      --width "$width" --height "$height" --lighting pbr ${bg:+--background "$bg"} >/dev/null
  done
  start=$(date +%s)
  blender -b --factory-startup --python "$here/render_cycles.py" -- "$copy" "$out/$name.cycles.hdr" "$width" "$height" \
    "$samples" >"$out/$name.blender.log" 2>&1 || { echo "compare.sh: Blender failed, see $out/$name.blender.log" >&2; exit 1; }
  seconds=$(( $(date +%s) - start ))
  rm -f "$copy"
  echo "$name (${width}x${height}, Cycles $samples samples, ${seconds} s): $(python3 "$here/compare_images.py" \
    "$out/$name.obscura.hdr" "$out/$name.cycles.hdr" "$out/$name.obscura.bg0.hdr" "$out/$name.obscura.bg1.hdr")"
done
