#!/usr/bin/env bash
# The README gallery, made from scenes/ by the built binaries:
#   bash tools/dev/make-gallery.sh            regenerates docs/gallery/ and the README's gallery section
#   bash tools/dev/make-gallery.sh --check DIR renders the gallery again into DIR and compares it with
#                                         the committed images (obscura-render --expect's metric,
#                                         default tolerance); exit 4 when one no longer matches,
#                                         report in DIR/index.html. tests/CMakeLists.txt runs this.
# Obscura's pictures: obscura-render, 384 pixels wide, the scene's camera and aspect ratio.
# Mesa GL's pictures (obscura-gl-picture, tools/dev/gallery, on tools/gl_reference) of the scenes GL can draw, beside
# Obscura's of the same scene in the same colour handling (legacy: GL 2.1 has no sRGB) and with
# GL's lighting equation, and the PSNR between the two measured by obscura-render --expect.
# The bench's accuracy plots (docs/bench/*.svg) are shown as they are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bin="${OBSCURA_BIN_DIR:-$root/build/bin}"
gallery="$root/docs/gallery"
width=384
# The height follows the camera's aspect ratio.
size_args="--width $width"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$root/build/xdg-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"

# name | scene | obscura-render options | GL picture (gl or -) | sentence
entries=(
  "showcase|showcase.gltf||-|The showcase, every technique on one floor: a sphere-mapped chrome teapot (left), a bump-mapped mirror reflecting a cube map (right), a contoured gold torus (front), behind it a texture-shaded ball (green), a Phong-mapped ball (blue) and a teapot in Seeliger skin. The floor shows no moire or crawling at the default settings (1 sample): its checker texture is sampled trilinear (glTF LINEAR_MIPMAP_LINEAR, mipmaps made at upload)."
  "texgen_object_linear_contours|texgen_object_linear_contours.gltf||gl|Contouring: OBJECT_LINEAR texgen turns the height above a plane into the coordinate of a generated stripe texture, so the stripes are height lines fixed to the objects."
  "texgen_eye_linear_world|texgen_eye_linear_world.gltf||gl|EYE_LINEAR texgen with its planes given in world space: the bricks stay in the world, whatever the objects do."
  "texgen_projective|texgen_projective.gltf||gl|Projective texturing: OBJECT_LINEAR s, t, r, q and a texture matrix (bias x the projector's projection x its view) make a slide projector; q divides."
  "texgen_texture_environment|texgen_texture_environment.gltf||gl|The texture environment: MODULATE (top left), REPLACE (top right), DECAL (bottom left) and ADD (bottom right) combine the texgen texture with the lit colour by GL's formulas."
  "texgen_sphere_map_chrome|texgen_sphere_map_chrome.gltf||gl|SPHERE_MAP texgen: chrome from one image of the analytic sky as a mirror ball would show it, built by a compute pass and rebuilt when the camera turns."
  "texgen_cube_reflection_normal|texgen_cube_reflection_normal.gltf||gl|REFLECTION_MAP (left) and NORMAL_MAP (right) texgen into a cube map of a coloured room (six face images)."
  "effect_sphere_cube_rim|effect_sphere_cube_rim.gltf||-|Sphere map (left) against cube map (right) of the same six room faces: the sphere map squeezes every direction behind the ball into its rim, so the grid lines smear and wobble towards the left ball's silhouette; the cube map keeps them sharp to the edge."
  "effect_bump_mapping|effect_bump_mapping.gltf||-|Blinn bump mapping: the normal perturbed by a height texture's derivatives (central differences) lights the studs on a flat plate and a ball without adding geometry."
  "effect_texture_shading|effect_texture_shading.gltf||-|Texture shading: the Phong lighting looked up in a table indexed by s = N.L and t = V.R, per vertex (left, the original technique: the coarse mesh shows) and per pixel (right: a round highlight)."
  "effect_phong_map|effect_phong_map.gltf||-|The Phong map: the specular highlight for every normal precomputed into a generated sphere-map-shaped texture, looked up by SPHERE_MAP texgen and added over the diffuse colour."
  "effect_skin_seeliger|effect_skin_seeliger.gltf||-|Seeliger's law for skin (left), C = s / (s + t) from a texture-shading table, beside a Lambertian copy (right): Seeliger keeps its brightness towards the silhouette where Lambert darkens."
  "scene_env_mirror|scene_env_mirror.gltf||-|The scene as its own environment: a sphere map (left ball) and a cube map (middle) rendered from the scene, and per-pixel ray tracing (right), the truth both approximate; the maps lack the parallax of the near objects."
)
# Obscura's lighting per pixel against GL's fixed-function equation per vertex (--lighting gl),
# both in legacy colour, beside Mesa GL's picture: one row.
lighting_scene="effect_gouraud_lighting.gltf"
render_help="$("$bin/obscura-render" --help 2>/dev/null || true)"
if grep -q -- "--lighting" <<<"$render_help" && [ -f "$root/scenes/$lighting_scene" ]; then
  entries+=(
    "lighting_per_pixel|$lighting_scene|--color legacy|-|-"
    "lighting_gl|$lighting_scene|--color legacy --lighting gl|-|-"
  )
fi

# Plain glTF files (no OBSCURA_* extension; tests/data/pbr and scenes/gltf_plain.gltf) in their
# default mode, pbr (glTF's BRDF with the image-based light), beside the OpenGL equation per pixel
# (fragment) and per vertex (gl): one row a file.
plain_files=("../tests/data/pbr/box_textured_lit.gltf" "../tests/data/pbr/metal_rough_spheres.gltf"
             "../tests/data/pbr/all_textures.gltf" "../tests/data/pbr/alpha_modes.gltf"
             "../tests/data/pbr/punctual_lights.gltf" "gltf_plain.gltf")
if grep -q -- "pbr" <<<"$render_help"; then
  for f in "${plain_files[@]}"; do
    n="plain_$(basename "$f" .gltf)"
    entries+=("$n|$f||-|-" "$n.fragment|$f|--lighting fragment|-|-" "$n.gl|$f|--lighting gl|-|-")
  done
fi

field() { local IFS='|'; read -r -a f <<<"$1"; echo "${f[$2]}"; }

gl_lighting=""
grep -q -- "--lighting" <<<"$render_help" && gl_lighting="--lighting gl"
legacy_options="--color legacy${gl_lighting:+ $gl_lighting}"

add_line() { # folder, options, scene, picture name
  local list="$1/gallery${2:+-${2//[^a-z]/}}.list"
  [ -f "$list" ] || echo "# options: $2" >"$list"
  echo "$root/scenes/$3 $4.png $gallery/$4.png" >>"$list"
}

# One obscura-render list per option set, of "SCENE OUT.png EXPECTED.png" lines; the pictures
# beside GL's are rendered in legacy colour (and GL lighting) as NAME.legacy.png.
write_lists() {
  rm -f "$1"/gallery*.list
  for e in "${entries[@]}"; do
    add_line "$1" "$(field "$e" 2)" "$(field "$e" 1)" "$(field "$e" 0)"
    [ "$(field "$e" 3)" = gl ] && add_line "$1" "$legacy_options" "$(field "$e" 1)" "$(field "$e" 0).legacy"
  done
  return 0
}

# Runs obscura-render over every list; extra arguments are added to each run.
run_lists() {
  local dir="$1"; shift
  local worst=0
  for list in "$dir"/gallery*.list; do
    local opts suffix
    opts="$(head -1 "$list" | sed 's/^# options: //')"
    suffix="$(basename "$list" .list)"
    set +e
    # shellcheck disable=SC2086
    "$bin/obscura-render" --list "$list" --out-dir "$dir" $size_args $opts "$@" \
      --junit "$dir/$suffix.xml" --html "$dir/$suffix.html"
    local rc=$?
    set -e
    [ "$rc" -gt "$worst" ] && worst=$rc
  done
  return "$worst"
}

if [ "${1:-}" = "--check" ]; then
  dir="${2:?--check needs an output folder}"
  mkdir -p "$dir"
  write_lists "$dir"
  run_lists "$dir"
  exit $?
fi

mkdir -p "$gallery"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
write_lists "$work"
run_lists "$work" --update

# Mesa GL's pictures, of the size of Obscura's, and the PSNR between Obscura (legacy) and GL.
declare -A psnr
for e in "${entries[@]}"; do
  name="$(field "$e" 0)"; scene="$(field "$e" 1)"
  [ "$(field "$e" 3)" = gl ] || continue
  height="$(python3 -c "import struct,sys;print(struct.unpack('>I',open(sys.argv[1],'rb').read(24)[20:24])[0])" "$gallery/$name.legacy.png")"
  "$bin/obscura-gl-picture" "$root/scenes/$scene" -o "$gallery/$name.gl.png" --width "$width" --height "$height" --color legacy
  # shellcheck disable=SC2086
  line="$("$bin/obscura-render" "$root/scenes/$scene" -o "$work/$name.png" --expect "$gallery/$name.gl.png" \
          $size_args $legacy_options 2>&1 || true)"
  psnr[$name]="$(echo "$line" | sed -n 's/.*PSNR \([0-9.]*\) dB.*/\1/p' | head -1)"
  [ -n "${psnr[$name]}" ] || { echo "make-gallery: no PSNR for $scene: $line" >&2; exit 1; }
done

# The two lightings against GL's picture of the same scene.
lighting_psnr_gl="" lighting_psnr_fragment=""
if [ -f "$gallery/lighting_gl.png" ]; then
  height="$(python3 -c "import struct,sys;print(struct.unpack('>I',open(sys.argv[1],'rb').read(24)[20:24])[0])" "$gallery/lighting_gl.png")"
  "$bin/obscura-gl-picture" "$root/scenes/$lighting_scene" -o "$gallery/lighting.gl.png" --width "$width" --height "$height" --color legacy
  measure() { # obscura-render options...; prints the PSNR against GL's picture
    { "$bin/obscura-render" "$root/scenes/$lighting_scene" -o "$work/lighting.png" --expect "$gallery/lighting.gl.png" \
        $size_args "$@" 2>&1 || true; } | sed -n 's/.*PSNR \([0-9.]*\) dB.*/\1/p' | head -1
  }
  lighting_psnr_gl="$(measure --color legacy --lighting gl)"
  lighting_psnr_fragment="$(measure --color legacy)"
fi

# The README section between its markers.
section="$work/section.md"
{
  echo "<!-- gallery: made by tools/dev/make-gallery.sh from scenes/; do not edit by hand -->"
  echo "Each picture is \`obscura-render\` at $width pixels wide with the scene's camera (\`scenes/\`)."
  echo "Where Mesa's OpenGL fixed function can draw the scene, GL's picture (OSMesa, \`tools/gl_reference\`,"
  echo "\`obscura-gl-picture\`; maps that Obscura builds with compute passes are given to GL as their CPU twins"
  echo "from \`tools/cpu_reference/map_reference.h\`) stands beside Obscura's of the same scene"
  echo "in GL 2.1's colour handling (\`--color legacy\`${gl_lighting:+, \`$gl_lighting\`}), with the PSNR between the two"
  echo "(\`obscura-render --expect\`'s metric)."
  echo
  for e in "${entries[@]}"; do
    name="$(field "$e" 0)"; scene="$(field "$e" 1)"; sentence="$(field "$e" 4)"
    [ "$sentence" = - ] && continue
    echo "**\`$scene\`$( [ -n "$(field "$e" 2)" ] && echo " \`$(field "$e" 2)\`")**: $sentence"
    echo
    if [ -f "$gallery/$name.gl.png" ]; then
      echo "| Obscura | Obscura, \`--color legacy\`${gl_lighting:+ \`$gl_lighting\`} | Mesa GL (OSMesa) |"
      echo "|---|---|---|"
      echo "| ![$name](docs/gallery/$name.png) | ![$name, legacy](docs/gallery/$name.legacy.png) | ![$name, GL](docs/gallery/$name.gl.png) |"
      echo
      echo "PSNR Obscura (legacy) against GL: ${psnr[$name]:-?} dB."
    else
      echo "![$name](docs/gallery/$name.png)"
    fi
    echo
  done
  if [ -f "$gallery/lighting_gl.png" ]; then
    echo "**\`$lighting_scene\`, lighting**: coarse spheres (16 x 8) and a coarse floor near a point light:"
    echo "texture shading per vertex (left sphere), plastic, and a textured sphere. Obscura lights plain glTF"
    echo "materials per pixel by default (left); \`--lighting gl\` evaluates OpenGL 2.1's fixed-function equation"
    echo "at the vertices and interpolates it, as GL does (middle): the highlights break up along the mesh."
    echo "Right, Mesa GL. PSNR against GL: ${lighting_psnr_gl} dB with \`--lighting gl\`, ${lighting_psnr_fragment} dB per pixel"
    echo "(all three in legacy colour)."
    echo
    echo "| Obscura, per pixel | Obscura, \`--lighting gl\` | Mesa GL (OSMesa) |"
    echo "|---|---|---|"
    echo "| ![per pixel](docs/gallery/lighting_per_pixel.png) | ![GL lighting](docs/gallery/lighting_gl.png) | ![Mesa GL](docs/gallery/lighting.gl.png) |"
    echo
  fi
  if [ -f "$gallery/plain_box_textured_lit.png" ]; then
    echo "**Plain glTF files**, equivalents of the Khronos sample assets (\`tests/data/pbr/\`, made by"
    echo "\`tools/dev/scenegen/generate_pbr_samples.py\`) and \`scenes/gltf_plain.gltf\`: a file that uses no \`OBSCURA_*\`"
    echo "extension is lit by glTF's own BRDF with image-based light from the analytic sky (\`pbr\`, the default for"
    echo "such files), beside the OpenGL lighting equation per pixel (\`--lighting fragment\`) and per vertex"
    echo "(\`--lighting gl\`). BoxTextured gives no metallic or roughness factor, so glTF's defaults (metal 1, rough 1) apply."
    echo
    echo "| file | \`pbr\` (default) | \`--lighting fragment\` | \`--lighting gl\` |"
    echo "|---|---|---|---|"
    for f in "${plain_files[@]}"; do
      n="plain_$(basename "$f" .gltf)"
      echo "| \`$(basename "$f")\` | ![$n](docs/gallery/$n.png) | ![$n fragment](docs/gallery/$n.fragment.png) | ![$n gl](docs/gallery/$n.gl.png) |"
    done
    echo
  fi
  echo "The bench's accuracy plots (\`obscura-bench\`, [docs/bench/report.md](docs/bench/report.md)): error against"
  echo "time, one point per setting, the Pareto front in red."
  echo
  for plot in environment texture_shading bump stripes msaa image_based_light; do
    [ -f "$root/docs/bench/$plot.svg" ] && echo "![$plot](docs/bench/$plot.svg)"
  done
  echo
} >"$section"
python3 - "$root/README.md" "$section" <<'PY'
import sys
readme, section = sys.argv[1], sys.argv[2]
text = open(readme).read()
begin, end = "<!-- gallery begin -->", "<!-- gallery end -->"
if begin not in text or end not in text:
    sys.exit("make-gallery: README.md has no gallery markers")
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
open(readme, "w").write(head + begin + "\n" + open(section).read() + end + tail)
PY
echo "make-gallery: wrote $gallery and the README's gallery section"
