#!/usr/bin/env bash
# README command 1: installs what is missing, builds, renders the showcase to showcase.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/install-packages.sh"
bash "$root/tools/build.sh"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$root/build/xdg-runtime}"
mkdir -p "$XDG_RUNTIME_DIR"
"$root/build/bin/obscura-render" "$root/scenes/showcase.gltf" -o "$root/showcase.png" --width 1280 --height 720
echo "wrote $root/showcase.png"
