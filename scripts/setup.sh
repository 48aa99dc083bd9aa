#!/usr/bin/env bash
# Installs the Debian 12 packages the harness needs, skipping those already installed.
# Idempotent: a second run with everything present does no network work.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libhdf5-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-scipy python3-h5py python3-matplotlib python3-pytest python3-skimage
  python3-distributed
  libcgal-demo
  clang libclang-rt-14-dev libomp-dev
  clang-format flake8
  chromium
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install packages" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
