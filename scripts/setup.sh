#!/usr/bin/env bash
# Installs every Debian package the project needs. Idempotent: runs apt-get only
# when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libmujoco-dev libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libtinyxml2-dev
  googletest libgtest-dev libbenchmark-dev libalglib-dev
  python3-matplotlib python3-numpy python3-pandas python3-yaml python3-dev pybind11-dev python3-pytest
  parallel slurm-wlm munge
  libglfw3-dev libgl-dev xvfb xauth libgl1-mesa-dri ffmpeg
  clang libclang-rt-14-dev llvm
  liblcm-dev liblcm-bin patch
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd="sudo"; fi
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
