#!/usr/bin/env bash
# Installs periskin's build and test dependencies from Debian 12 packages.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libbullet-dev libeigen3-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  nlohmann-json3-dev liburdfdom-dev libassimp-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libpng-dev
  libopencv-dev libglfw3-dev libimgui-dev xvfb xauth xdotool
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib
  clang-14 libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "periskin: all ${#packages[@]} packages already installed"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "periskin: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
