#!/usr/bin/env bash
# Installs the Debian 12 packages vprbench needs, only those that are missing.
#   scripts/install-deps.sh          build + run
#   scripts/install-deps.sh --test   also what the tests use (scikit-learn oracles, clang for fuzzing,
#                                    clang-format for the style check, slurm-wlm and munge for the Slurm
#                                    integration test: scripts/slurm-local.sh)
set -euo pipefail

build_packages=(build-essential cmake ninja-build pkg-config libopencv-dev libopenblas-dev libvlfeat-dev
  libcli11-dev nlohmann-json3-dev libarchive-dev libmatio-dev libgeographiclib-dev libfaiss-dev libcurl4-openssl-dev libgtest-dev libgmock-dev libbenchmark-dev libplplot-dev plplot-driver-cairo libmimalloc-dev
  pybind11-dev python3-dev python3-numpy libonnx-dev libprotobuf-dev libtorch-dev libjpeg62-turbo-dev libpng-dev)
test_packages=(python3-pytest python3-pandas python3-pil python3-torch python3-torchvision python3-onnx python3-opencv python3-scipy python3-h5py python3-sklearn python3-skimage clang-14 libclang-rt-14-dev clang-format-14
  slurm-wlm munge)

wanted=("${build_packages[@]}")
if [[ "${1:-}" == "--test" ]]; then wanted+=("${test_packages[@]}"); fi

missing=()
for package in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#wanted[@]} packages present"
  exit 0
fi

as_root=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
