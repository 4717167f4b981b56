#!/usr/bin/env bash
# The container's contents without docker: a Debian 12 root file system with only the packages
# of tools/runtime-packages.txt (mmdebstrap, as the Dockerfile's image: apt's dependencies, no
# recommends), the installed obscura-render copied in, and examples/render-tests/suite run in it
# under chroot with validation on. Needs root, network access to Debian's mirror and mmdebstrap
# (apt-get install mmdebstrap); about 3 minutes and 500 MB in a temporary folder.
# usage: bash tests/runners/check-runtime-root.sh INSTALLED_OBSCURA_RENDER
#   e.g. cmake --install build --prefix /tmp/obscura --strip
#        bash tests/runners/check-runtime-root.sh /tmp/obscura/bin/obscura-render
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
program="${1:?usage: check-runtime-root.sh INSTALLED_OBSCURA_RENDER}"
command -v mmdebstrap >/dev/null || { echo "check-runtime-root: needs mmdebstrap (apt-get install mmdebstrap)" >&2; exit 2; }
packages="$(grep -v '^\s*#' "$root/tools/runtime-packages.txt" | grep -v '^\s*$' | paste -sd, -)"
rootfs="$(mktemp -d /tmp/obscura-runtime-root.XXXXXX)"
trap 'rm -rf "$rootfs"' EXIT
mmdebstrap --variant=apt --aptopt='APT::Install-Recommends "false"' --include="$packages" bookworm "$rootfs"
cp "$program" "$rootfs/usr/local/bin/obscura-render"
mkdir -p "$rootfs/work"
cp -r "$root/examples/render-tests/suite" "$rootfs/work/suite"
chroot "$rootfs" obscura-render --version
chroot "$rootfs" obscura-render --suite /work/suite --out-dir /work/out --validation
echo "check-runtime-root: the example suite passes on Debian 12 with only tools/runtime-packages.txt"
