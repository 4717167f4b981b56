#!/usr/bin/env bash
# Writes tests/data/compressed/: scenes/gltf_plain.gltf (and an instanced twin of it) re-encoded
# by glTF Transform and gltfpack, the two tools users' compressed glTF files come from, and
# corpus.json (per file: its uncompressed source, how close it must render, the extensions it uses).
# tests/loader/compressed_corpus_test.cpp renders each file against its source. The output is
# committed, so the tests need no network; rerun this only to change the corpus:
#   bash tools/dev/make-compressed-corpus.sh          (needs node and npm; installs the two tools
#                                                  at the versions below into a temporary folder)
# Then: python3 tools/dev/scenegen/generate_test_data.py (its corrupt-stream cases read these files)
# It also writes scenes/effect_compressed_texgen.glb and effect_compressed_texture_shading.glb
# (effects on decoded meshes; their goldens in tests/golden).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="$root/tests/data/compressed"
gltf_transform_version=4.5.1
gltfpack_version=1.3.0

tools="${OBSCURA_CORPUS_TOOLS:-$(mktemp -d)}"
if [ ! -x "$tools/node_modules/.bin/gltf-transform" ] || [ ! -x "$tools/node_modules/.bin/gltfpack" ]; then
  (cd "$tools" && npm install --no-audit --no-fund "@gltf-transform/cli@$gltf_transform_version" "gltfpack@$gltfpack_version" >/dev/null)
fi
gt="$tools/node_modules/.bin/gltf-transform"
pack="$tools/node_modules/.bin/gltfpack"

rm -rf "$out"
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The sources: the plain scene, and a twin where the sphere and the torus appear three times
# each (different translation, rotation and scale), which `gltf-transform instance` and
# `gltfpack -mi` turn into EXT_mesh_gpu_instancing. Both as .glb (textures embedded).
plain="$work/plain.glb"
"$gt" copy "$root/scenes/gltf_plain.gltf" "$plain" >/dev/null
python3 - "$root/scenes/gltf_plain.gltf" "$work/instanced_source.gltf" <<'EOF'
import json, os, shutil, sys
src, dst = sys.argv[1], sys.argv[2]
doc = json.load(open(src))
copies = [  # (mesh node name, translation, rotation quaternion x y z w, scale)
    ("sphere", [-1.7, 0.45, 1.6], [0, 0, 0, 1], [0.6, 0.6, 0.6]),
    ("sphere", [-2.6, 0.3, -1.2], [0, 0.382683, 0, 0.92388], [0.45, 0.45, 0.45]),
    ("torus", [1.0, 0.35, 1.7], [0.0, 0.0, 0.258819, 0.965926], [0.55, 0.55, 0.55]),
    ("torus", [-0.6, 1.5, -1.5], [0.5, 0.5, 0.5, 0.5], [0.7, 0.5, 0.7]),
]
by_name = {n["name"]: n for n in doc["nodes"]}
for name, t, r, s in copies:
    doc["nodes"].append({"name": name + " copy", "mesh": by_name[name]["mesh"], "translation": t, "rotation": r, "scale": s})
    doc["scenes"][0]["nodes"].append(len(doc["nodes"]) - 1)
json.dump(doc, open(dst, "w"))
shutil.copytree(os.path.join(os.path.dirname(src), "textures"), os.path.join(os.path.dirname(dst), "textures"))
EOF
"$gt" copy "$work/instanced_source.gltf" "$out/instanced_source.glb" >/dev/null
cp "$plain" "$out/plain_source.glb"

# glTF Transform
"$gt" draco "$plain" "$out/gt_draco_edgebreaker.glb" --method edgebreaker >/dev/null
"$gt" draco "$plain" "$out/gt_draco_sequential.glb" --method sequential >/dev/null
"$gt" draco "$root/tests/data/box.gltf" "$out/gt_draco_box.glb" >/dev/null # small: the corrupt-stream cases start from it
"$gt" meshopt "$plain" "$out/gt_meshopt_high.glb" --level high >/dev/null
"$gt" meshopt "$plain" "$out/gt_meshopt_medium.glb" --level medium >/dev/null
"$gt" quantize "$plain" "$out/gt_quantize.glb" >/dev/null
"$gt" webp "$plain" "$work/webp_lossy.glb" --quality 90 >/dev/null
"$gt" meshopt "$work/webp_lossy.glb" "$out/gt_webp_lossy_meshopt.glb" >/dev/null
"$gt" webp "$plain" "$out/gt_webp_lossless.glb" --lossless true >/dev/null
"$gt" instance "$out/instanced_source.glb" "$out/gt_instance.glb" --min 2 >/dev/null
"$gt" meshopt "$root/tests/data/strips_and_fans.gltf" "$out/gt_meshopt_strips.glb" >/dev/null # INDICES mode
"$gt" weld "$plain" "$work/welded.glb" >/dev/null
"$gt" dedup "$work/welded.glb" "$out/gt_weld_dedup.gltf" >/dev/null # external .bin and textures

# gltfpack (its own vertex quantization unless -noq; -c meshopt, -cc meshopt with filters)
"$pack" -i "$plain" -o "$out/pack_quantized.glb" >/dev/null
"$pack" -i "$plain" -o "$out/pack_c.glb" -c >/dev/null
"$pack" -i "$plain" -o "$out/pack_cc.glb" -cc >/dev/null
"$pack" -i "$plain" -o "$out/pack_cc_float_positions.glb" -cc -vpf >/dev/null
"$pack" -i "$plain" -o "$out/pack_c_noq.glb" -c -noq >/dev/null
"$pack" -i "$root/tests/data/strips_and_fans.gltf" -o "$out/pack_c_strips_lines.glb" -c >/dev/null # INDICES (lines)
"$pack" -i "$out/instanced_source.glb" -o "$out/pack_cc_instanced.glb" -cc -mi >/dev/null

# Effects on decoded meshes: two effect scenes compressed (Draco; meshopt with octahedral
# normals), their OBSCURA_* extensions put back (the tools drop extensions they do not know).
restore_obscura() { # SOURCE.gltf COMPRESSED.glb OUT.glb
  python3 - "$@" <<'EOF'
import json, struct, sys
src, packed, dst = sys.argv[1:4]
source = json.load(open(src))
data = open(packed, "rb").read()
n = struct.unpack("<I", data[12:16])[0]
doc = json.loads(data[20:20 + n])
at = (20 + n + 3) & ~3
binc = data[at + 8:at + 8 + struct.unpack("<I", data[at:at + 4])[0]]
by_name = {m["name"]: m for m in source["materials"]}
for m in doc.get("materials", []):
    ext = {k: v for k, v in by_name[m["name"]].get("extensions", {}).items() if k.startswith("OBSCURA_")}
    if ext:
        m.setdefault("extensions", {}).update(ext)
root = {k: v for k, v in source.get("extensions", {}).items() if k.startswith("OBSCURA_")}
if root:
    doc.setdefault("extensions", {}).update(root)
doc["extensionsUsed"] = sorted(set(doc.get("extensionsUsed", [])) | {e for e in source["extensionsUsed"] if e.startswith("OBSCURA_")})
doc["asset"]["generator"] += "; OBSCURA_* extensions restored by tools/make-compressed-corpus.sh"
js = json.dumps(doc).encode()
js += b" " * ((4 - len(js) % 4) % 4)
binc += b"\0" * ((4 - len(binc) % 4) % 4)
open(dst, "wb").write(struct.pack("<4sII", b"glTF", 2, 28 + len(js) + len(binc)) + struct.pack("<I4s", len(js), b"JSON") + js +
                      struct.pack("<I4s", len(binc), b"BIN\0") + binc)
EOF
}
"$gt" draco "$root/scenes/texgen_object_linear_contours.gltf" "$work/contours_draco.glb" >/dev/null
restore_obscura "$root/scenes/texgen_object_linear_contours.gltf" "$work/contours_draco.glb" "$root/scenes/effect_compressed_texgen.glb"
"$pack" -i "$root/scenes/effect_texture_shading.gltf" -o "$work/shading_meshopt.glb" -cc -kn -km >/dev/null
restore_obscura "$root/scenes/effect_texture_shading.gltf" "$work/shading_meshopt.glb" "$root/scenes/effect_compressed_texture_shading.glb"

python3 - "$out" <<'EOF'
import json, os, struct, sys
out = sys.argv[1]
def doc_of(path):
    data = open(path, "rb").read()
    if data[:4] == b"glTF":
        n = struct.unpack("<I", data[12:16])[0]
        return json.loads(data[20:20 + n])
    return json.loads(data)
# identical: the same vertices, textures and matrices; rounding: the same values, but the
# instance transforms are multiplied on the GPU (the source's nodes have them pre-multiplied);
# lossy: quantized vertices or lossy WebP.
kinds = {"gt_webp_lossless.glb": "identical", "gt_weld_dedup.gltf": "identical", "gt_instance.glb": "rounding"}
cases = []
for name in sorted(os.listdir(out)):
    if not name.endswith((".glb", ".gltf")) or name.endswith("_source.glb"):
        continue
    doc = doc_of(os.path.join(out, name))
    source = ("instanced_source.glb" if "instance" in name else
              "../strips_and_fans.gltf" if "strips" in name else "../box.gltf" if "box" in name else "plain_source.glb")
    filters = sorted({v["extensions"]["EXT_meshopt_compression"].get("filter", "NONE")
                      for v in doc.get("bufferViews", []) if "EXT_meshopt_compression" in v.get("extensions", {})})
    modes = sorted({v["extensions"]["EXT_meshopt_compression"]["mode"]
                    for v in doc.get("bufferViews", []) if "EXT_meshopt_compression" in v.get("extensions", {})})
    cases.append({"file": name, "source": source, "kind": kinds.get(name, "lossy"),
                  "extensionsUsed": sorted(doc.get("extensionsUsed", [])),
                  "extensionsRequired": sorted(doc.get("extensionsRequired", [])),
                  "meshoptModes": modes, "meshoptFilters": filters})
json.dump(cases, open(os.path.join(out, "corpus.json"), "w"), indent=1)
EOF
du -sh "$out"
ls -l "$out"
