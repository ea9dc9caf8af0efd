#!/usr/bin/env bash
# Install every Debian package relayfleet needs, when it is missing.
# Idempotent and non-interactive; needs root (or sudo) only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbox2d-dev libeigen3-dev libopencv-dev libosmesa6-dev libpng-dev libyaml-cpp-dev
  libboost-dev catch2 libcli11-dev nlohmann-json3-dev
  ffmpeg parallel
  bsdutils util-linux  # script and setpriv, which the CLI and batch tests run
  clang-14 libclang-rt-14-dev llvm-14 ccache
  python3 python3-numpy python3-scipy python3-matplotlib
  python3-dev pybind11-dev python3-pytest python3-pandas  # the Python module and its tests
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install packages" >&2; exit 1; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
