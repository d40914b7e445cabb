#!/usr/bin/env bash
# Installs the Debian 12 packages inbetween needs (as root), then configures
# and builds it in ./build. Safe to run again: it only installs what is missing.
set -euo pipefail
cd "$(dirname "$0")"

packages=(build-essential cmake pkg-config
          nlohmann-json3-dev libtinyxml2-dev libglm-dev libcli11-dev catch2
          libopenimageio-dev libeigen3-dev libnanoflann-dev libsimdjson-dev libosmesa6-dev libegl-dev libgl-dev
          libegl-mesa0 libgl1-mesa-dri librsvg2-bin python3-jsonschema
          clang libclang-rt-14-dev slurm-wlm munge help2man dpkg-dev
          chromium-headless-shell)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup.sh: missing packages: ${missing[*]} (run as root to install them)" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
